"""No leaks and no invalid memory access over many instance life cycles: valgrind memcheck on a
C master (tests/c/lifecycle.c) that exercises every allocation path of the FMU, and on the FMI
3.0 master (tests/c/harness3.c: Co-Simulation, Model Exchange and the bridge through the fmi3
functions)."""

import os
import pathlib
import re
import shutil
import subprocess

import pytest

import helpers

HERE = pathlib.Path(__file__).resolve().parent


@pytest.fixture(scope="module")
def lifecycle(tmp_path_factory):
    exe = tmp_path_factory.mktemp("lifecycle") / "lifecycle"
    subprocess.run([shutil.which("gcc"), "-g", "-O1", "-o", str(exe), str(HERE.parent / "c" / "lifecycle.c"), "-ldl"],
                   check=True)
    return exe


def memcheck(lifecycle, unzipped, md, cycles, unload=False, bridge_md=None):
    valgrind = shutil.which("valgrind")
    assert valgrind, "valgrind is not installed: run `bash .ci/setup`"
    vr = {v.name: v.valueReference for v in md.modelVariables}
    lib = os.path.join(unzipped, "binaries", "linux64", "TimberTruck.so")
    cmd = [valgrind, "--tool=memcheck", "--leak-check=full", "--show-leak-kinds=definite,indirect,possible",
           str(lifecycle), lib, md.guid, str(vr["z1"]), str(vr["F1"]), str(vr["Csf"]), str(cycles)]
    if unload:
        cmd.append("unload")
    env = dict(os.environ)
    if bridge_md is not None:
        # The same library serves the bridge, chosen by its GUID.
        b = {v.name: v.valueReference for v in bridge_md.modelVariables}
        env["LIFECYCLE_BRIDGE"] = f"{bridge_md.guid} {b['F1']} {b['x1']} {b['w1']} {bridge_md.numberOfContinuousStates}"
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=900, env=env)
    assert r.returncode == 0, f"exit {r.returncode}\n{r.stdout}\n{r.stderr[-4000:]}"
    assert f"cycles {cycles}" in r.stdout
    report = r.stderr
    errors = int(re.search(r"ERROR SUMMARY: (\d+) errors", report).group(1))

    def lost(kind):
        m = re.search(kind + r" lost: ([\d,]+) bytes", report)
        return int(m.group(1).replace(",", "")) if m else 0

    invalid = re.findall(r"(Invalid (?:read|write|free)|Conditional jump|uninitialised)", report)
    return invalid, errors, lost("definitely") + lost("indirectly") + lost("possibly"), report


def test_instance_life_cycles_leak_nothing(lifecycle, unzipped, model_description, our_bridge):
    invalid, errors, lost, report = memcheck(lifecycle, unzipped, model_description, 25, bridge_md=our_bridge[0])
    assert not invalid, report[-4000:]
    assert errors == 0 and lost == 0, report[-4000:]


def test_unloading_the_library_loses_only_its_one_time_tables(lifecycle, unzipped, model_description):
    """Rust never runs destructors of statics: the variable table (built once per load) is not
    freed by dlclose. That is a fixed amount per load, whatever the number of instances."""
    one = memcheck(lifecycle, unzipped, model_description, 1, unload=True)
    many = memcheck(lifecycle, unzipped, model_description, 20, unload=True)
    assert not one[0] and not many[0], many[3][-4000:]
    assert many[2] == one[2], f"{one[2]} bytes lost after 1 cycle, {many[2]} after 20"
    # The one-time tables: both models' variable tables, model structure and GUIDs (the bridge's
    # are built at the first fmi2Instantiate, which compares the GUID with it): ~170 kB today.
    assert one[2] < 250_000


def test_the_fmi3_functions_leak_nothing(fmu_path, model_description, our_bridge, tmp_path):
    import zipfile
    valgrind = shutil.which("valgrind")
    assert valgrind, "valgrind is not installed: run `bash .ci/setup`"
    exe = tmp_path / "harness3"
    subprocess.run([shutil.which("gcc"), "-g", "-O1", "-o", str(exe), str(HERE.parent / "c" / "harness3.c"), "-ldl"], check=True)
    with zipfile.ZipFile(os.path.join(os.path.dirname(fmu_path), "fmi3", "TimberTruck.fmu")) as z:
        z.extractall(tmp_path / "x")
    vr = {v.name: v.valueReference for v in model_description.modelVariables}
    b = {v.name: v.valueReference for v in our_bridge[0].modelVariables}
    cmd = [valgrind, "--tool=memcheck", "--leak-check=full", "--show-leak-kinds=definite,indirect,possible", str(exe),
           str(tmp_path / "x" / "binaries" / "x86_64-linux" / "TimberTruck.so"), model_description.guid, str(tmp_path / "x" / "resources") + os.sep,
           str(vr["z1"]), str(vr["F1"]), "200", our_bridge[0].guid, str(b["F1"]), str(b["x1"]), str(b["w1"])]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=900, env=dict(os.environ, HARNESS_KEEP_LIBRARY="1"))
    assert r.returncode == 0 and "bridge_sum" in r.stdout, f"exit {r.returncode}\n{r.stdout}\n{r.stderr[-4000:]}"
    report = r.stderr
    assert int(re.search(r"ERROR SUMMARY: (\d+) errors", report).group(1)) == 0, report[-4000:]
    assert not re.findall(r"(Invalid (?:read|write|free)|Conditional jump|uninitialised)", report), report[-4000:]
    lost = [int(m.replace(",", "")) for m in re.findall(r"(?:definitely|indirectly|possibly) lost: ([\d,]+) bytes", report)]
    # the library stays loaded (no dlclose): its one-time tables are still reachable, not lost
    assert sum(lost) == 0, report[-4000:]


def fmu_records(report, library):
    """The blocks of a valgrind report (errors and loss records) with a frame in `library`: the
    Python process around the fuzz driver has its own (interned objects, PyMem arenas) that say
    nothing about the FMU."""
    blocks, cur = [], []
    for line in report.splitlines():
        body = re.sub(r"^==\d+== ?", "", line)
        if not body.strip():
            if cur:
                blocks.append(cur)
            cur = []
        else:
            cur.append(body)
    if cur:
        blocks.append(cur)
    kinds = ("Invalid ", "Conditional jump", "uninitialised", "Mismatched free", "definitely lost", "indirectly lost",
             "possibly lost", "Syscall param", "Source and destination overlap")
    return [b for b in blocks if any(k in b[0] for k in kinds) and any(library in line for line in b)]


def test_the_fuzz_drivers_read_the_descriptions_as_fmpy_does(fmu_path, tmp_path):
    """The memcheck runs' drivers read the model descriptions with helpers.read_description
    (no fmpy under valgrind): the same variables, value references, GUID or token and counts
    as fmpy's reader, for both FMUs in both standards."""
    import zipfile
    from fmpy import read_model_description
    folder = os.path.dirname(fmu_path)
    archives = [os.path.join(folder, f"{m}.fmu") for m in ("TimberTruck", "Bridge")]
    archives += [os.path.join(folder, "fmi3", f"{m}.fmu") for m in ("TimberTruck", "Bridge")]
    for a in archives:
        with zipfile.ZipFile(a) as z:
            xml = z.read("modelDescription.xml")
        path = tmp_path / (os.path.basename(os.path.dirname(a)) + "-" + os.path.basename(a) + ".xml")
        path.write_bytes(xml)
        ours = helpers.read_description(str(path))
        theirs = read_model_description(str(path))
        assert [(v.name, v.valueReference) for v in ours.modelVariables] == \
            [(v.name, v.valueReference) for v in theirs.modelVariables], a
        assert len(ours.modelVariables) > 50, a
        for k in ("guid", "instantiationToken", "numberOfContinuousStates", "numberOfEventIndicators"):
            assert getattr(ours, k) == getattr(theirs, k, None), (a, k)


@pytest.mark.parametrize("standard", ["fmi2", "fmi3"])
def test_a_fuzz_run_under_memcheck_touches_no_bad_memory_and_leaks_nothing(fmu_path, tmp_path, standard):
    """valgrind memcheck over the fixed-seed fuzz sequences of each standard (fuzz_driver.py,
    fuzz_driver3.py): random calls, arguments and corrupted states through the C ABI, every
    instance freed at the end. No error and no lost block may have a frame in the FMU's library
    (its symbols are stripped: valgrind names the library)."""
    import zipfile
    valgrind = shutil.which("valgrind")
    assert valgrind, "valgrind is not installed: run `bash .ci/setup`"
    if standard == "fmi2":
        with zipfile.ZipFile(fmu_path) as z:
            z.extractall(tmp_path / "x")
        lib = tmp_path / "x" / "binaries" / "linux64" / "TimberTruck.so"
        cmd = ["fuzz_driver.py", str(lib), str(tmp_path / "x")]
    else:
        for m in ("TimberTruck", "Bridge"):
            with zipfile.ZipFile(os.path.join(os.path.dirname(fmu_path), "fmi3", f"{m}.fmu")) as z:
                z.extractall(tmp_path / m)
                (tmp_path / f"{m}.xml").write_bytes(z.read("modelDescription.xml"))
        lib = tmp_path / "TimberTruck" / "binaries" / "x86_64-linux" / "TimberTruck.so"
        cmd = ["fuzz_driver3.py", str(lib), str(tmp_path)]
    import sys

    def run(seeds, **env):
        r = subprocess.run([valgrind, "--tool=memcheck", "--leak-check=full", "--show-leak-kinds=definite,indirect,possible",
                            "--num-callers=40", sys.executable, *cmd, "0", "0", *map(str, seeds)],
                           capture_output=True, text=True, timeout=1200, cwd=HERE, env=dict(os.environ, PYTHONMALLOC="malloc", **env))
        assert r.returncode == 0 and r.stdout.startswith(f"sequences {len(seeds)} "), f"exit {r.returncode}\n{r.stdout}\n{r.stderr[-3000:]}"
        assert "ERROR SUMMARY" in r.stderr, "valgrind wrote no report"
        return fmu_records(r.stderr, lib.name)

    bad = run(range(1000, 1012))
    assert not bad, "\n\n".join("\n".join(b) for b in bad[:5])
    # The same sequences with the instances dropped unfreed: then the filter does see the
    # FMU's lost blocks (the check can fail).
    assert run(range(1000, 1002), FUZZ_DROP_INSTANCES="1"), "a leak of the FMU's instances was not seen"
