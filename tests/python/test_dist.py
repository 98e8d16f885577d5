"""The release as a user gets it (`cargo xtask dist`, which `cargo xtask test` builds once and
names in TIMBERTRUCK_DIST): the Linux wheel installed by pip into a fresh venv with cargo,
rustc and zig off PATH; the Linux archive unpacked into an empty folder; the Windows archive
under Wine; one version everywhere; auditwheel on the wheel; SHA256SUMS.

The figures of the installed product are compared with those of the developers' build (the same
binaries, so the same bytes), and the Windows command's with the Linux command's."""

import hashlib
import json
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tarfile
import tomllib
import zipfile

import numpy as np
import pytest

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[1]
VERSION = tomllib.loads((ROOT / "Cargo.toml").read_text())["package"]["version"]
LINUX_WHEEL = f"timbertruck-{VERSION}-py3-none-manylinux2014_x86_64.whl"
WINDOWS_WHEEL = f"timbertruck-{VERSION}-py3-none-win_amd64.whl"
LINUX_ARCHIVE = f"timbertruck-{VERSION}-x86_64-linux.tar.gz"
WINDOWS_ARCHIVE = f"timbertruck-{VERSION}-x86_64-windows.zip"
FMUS = ["TimberTruck.fmu", "Bridge.fmu", "fmi3/TimberTruck.fmu", "fmi3/Bridge.fmu"]
DOCS = ["README.md", "CHANGELOG.md", "LICENSE-MIT", "LICENSE-APACHE", "examples/three_span_bridge.py", "examples/two_girder_grillage.py"]
# The developers' tools a user does not have.
DEV_TOOLS = ("cargo", "rustc", "rustup", "zig", "cargo-zigbuild")


@pytest.fixture(scope="module")
def dist() -> pathlib.Path:
    d = os.environ.get("TIMBERTRUCK_DIST")
    if not d:
        pytest.skip("no release built: `cargo xtask test` builds it (`cargo xtask dist`) and names it in TIMBERTRUCK_DIST")
    return pathlib.Path(d)


def user_path(*first) -> str:
    """PATH without any folder that holds a developer tool."""
    keep = [p for p in os.environ.get("PATH", "").split(os.pathsep)
            if p and not any(os.path.exists(os.path.join(p, t)) for t in DEV_TOOLS)]
    return os.pathsep.join([*map(str, first), *keep])


def user_env(*first, **extra) -> dict:
    env = {k: v for k, v in os.environ.items() if not k.startswith(("TIMBERTRUCK_", "CARGO", "RUSTUP", "VIRTUAL_ENV"))}
    env.update(PATH=user_path(*first), **extra)
    return env


@pytest.fixture(scope="module")
def venv(dist, tmp_path_factory):
    """A fresh venv with the Linux wheel and its dependencies (the pinned versions of the
    tests' requirements as constraints), made without a developer tool on PATH."""
    d = tmp_path_factory.mktemp("user") / "venv"
    env = user_env()
    for t in DEV_TOOLS:
        assert shutil.which(t, path=env["PATH"]) is None, t
    subprocess.run([sys.executable, "-m", "venv", str(d)], check=True, env=env)
    r = subprocess.run([str(d / "bin" / "python"), "-m", "pip", "install", "--quiet", "--disable-pip-version-check",
                        "-c", str(HERE / "requirements.txt"), str(dist / LINUX_WHEEL)], capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr[-3000:]
    return d


def in_venv(venv, args, cwd, check=True, **extra):
    r = subprocess.run(args, cwd=cwd, capture_output=True, text=True, env=user_env(venv / "bin", **extra), timeout=900)
    if check:
        assert r.returncode == 0, f"{args}: {r.returncode}\n{r.stdout[-2000:]}\n{r.stderr[-3000:]}"
    return r


def description(fmu) -> dict:
    with zipfile.ZipFile(fmu) as z:
        head = z.read("modelDescription.xml").decode()
        page = z.read("documentation/index.html").decode()
    return dict(re.findall(r'\b(version|generationTool|fmiVersion)="([^"]*)"', head.split("<fmiModelDescription", 1)[1].split(">", 1)[0]),
                page=page)


def test_sha256sums_list_every_file_and_match(dist):
    listed = {}
    for line in (dist / "SHA256SUMS").read_text().splitlines():
        digest, name = line.split("  ", 1)
        listed[name] = digest
    assert sorted(listed) == sorted([LINUX_ARCHIVE, WINDOWS_ARCHIVE, LINUX_WHEEL, WINDOWS_WHEEL])
    assert sorted(p.name for p in dist.iterdir()) == sorted([*listed, "SHA256SUMS"])
    for name, digest in listed.items():
        assert hashlib.sha256((dist / name).read_bytes()).hexdigest() == digest, name


def test_archives_and_wheels_hold_the_product(dist):
    top = f"timbertruck-{VERSION}-x86_64-linux/"
    with tarfile.open(dist / LINUX_ARCHIVE) as t:
        members = {m.name: m for m in t.getmembers()}
    assert sorted(members) == sorted(top + n for n in ["timbertruck", *FMUS, *DOCS])
    assert members[top + "timbertruck"].mode == 0o755 and members[top + "README.md"].mode == 0o644
    top = f"timbertruck-{VERSION}-x86_64-windows/"
    with zipfile.ZipFile(dist / WINDOWS_ARCHIVE) as z:
        assert sorted(z.namelist()) == sorted(top + n for n in ["timbertruck.exe", *FMUS, *DOCS])
    for wheel, command in ((LINUX_WHEEL, "timbertruck"), (WINDOWS_WHEEL, "timbertruck.exe")):
        with zipfile.ZipFile(dist / wheel) as z:
            names = set(z.namelist())
            bundle = {n for n in names if n.startswith("timbertruck/_bundle/")}
            assert bundle == {f"timbertruck/_bundle/{n}" for n in [command, *FMUS]}, wheel
            info = f"timbertruck-{VERSION}.dist-info/"
            assert {info + "licenses/LICENSE-MIT", info + "licenses/LICENSE-APACHE", info + "entry_points.txt"} <= names
            entry = z.read(info + "entry_points.txt").decode()
            for script in ("timbertruck =", "timbertruck-bridge =", "timbertruck-montecarlo =", "timbertruck-modes ="):
                assert script in entry, (wheel, entry)
            assert "Root-Is-Purelib: false" in z.read(info + "WHEEL").decode()
    # The archive's FMUs are the wheel's and the developers' build's, byte for byte.
    with zipfile.ZipFile(dist / LINUX_WHEEL) as w, tarfile.open(dist / LINUX_ARCHIVE) as t:
        for n in FMUS:
            a = w.read(f"timbertruck/_bundle/{n}")
            assert a == t.extractfile(f"timbertruck-{VERSION}-x86_64-linux/{n}").read(), n
            assert a == (ROOT / "target" / "fmu" / n).read_bytes(), n


def test_one_version_everywhere(dist, venv, tmp_path):
    import timbertruck
    assert timbertruck.__version__ == VERSION, "the source tree's package (python/timbertruck/_version.py)"
    assert in_venv(venv, ["timbertruck", "--version"], tmp_path).stdout.strip() == f"timbertruck {VERSION}"
    out = in_venv(venv, ["python", "-c", "import importlib.metadata as m, timbertruck; "
                         "print(timbertruck.__version__, m.version('timbertruck'))"], tmp_path).stdout.split()
    assert out == [VERSION, VERSION], "__version__ and the installed wheel's metadata"
    with zipfile.ZipFile(dist / LINUX_WHEEL) as z:
        meta = z.read(f"timbertruck-{VERSION}.dist-info/METADATA").decode()
    assert re.search(r"^Version: (.+)$", meta, re.M).group(1) == VERSION
    for n in FMUS:
        d = description(ROOT / "target" / "fmu" / n)
        assert d["version"] == VERSION and d["generationTool"] == f"TimberTruck {VERSION}", (n, d)
        assert f"Version {VERSION}," in d["page"], n


def test_auditwheel_finds_manylinux2014_and_no_external_library(dist):
    exe = pathlib.Path(sys.executable).parent / "auditwheel"
    r = subprocess.run([str(exe), "show", str(dist / LINUX_WHEEL)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    text = " ".join(r.stdout.split())
    tag = re.search(r'consistent with the following platform tag: "manylinux_(\d+)_(\d+)_x86_64"', text)
    assert tag, text
    assert (int(tag.group(1)), int(tag.group(2))) <= (2, 17), text
    assert "external shared libraries" not in text, text
    # What the binaries do link: the manylinux set only.
    linked = set(re.findall(r"(lib[\w+-]+\.so\.\d+) with versions", text))
    assert linked and linked <= {"libc.so.6", "libm.so.6", "libpthread.so.0", "libdl.so.2", "libgcc_s.so.1", "librt.so.1"}, linked


def test_fmpy_simulates_the_installed_fmus_to_the_static_loads(venv, tmp_path):
    """CS and ME of the bundled FMI 2.0 archive on a flat road: the forces stay at the static
    loads, which sum to the half vehicle's weight from its own masses."""
    script = r"""
import json, timbertruck
from fmpy import read_model_description, simulate_fmu
path = timbertruck.fmu_path("TimberTruck", fmi=2)
md = read_model_description(path)
start = {v.name: float(v.start) for v in md.modelVariables if v.start is not None and v.type == "Real"}
out = {"start": start}
for kind in ("CoSimulation", "ModelExchange"):
    r = simulate_fmu(path, fmi_type=kind, stop_time=2.0, output_interval=0.01,
                     output=["F1", "F2", "F3", "F4", "F1_static", "F2_static", "F3_static", "F4_static"])
    out[kind] = {n: [float(r[n].min()), float(r[n].max())] for n in r.dtype.names if n != "time"}
print(json.dumps(out))
"""
    out = json.loads(in_venv(venv, ["python", "-c", script], tmp_path).stdout)
    s = out["start"]
    weight = s["g"] * ((s["kerb_truck"] + s["payload_truck"] * s["load_fraction"]) / 2
                       + (s["kerb_trailer"] + s["payload_trailer"] * s["load_fraction"]) / 2
                       + s["m_uf"] + s["m_ur"] + s["m_uft"] + s["m_urt"] + s["m_d"])
    for kind in ("CoSimulation", "ModelExchange"):
        r = out[kind]
        statics = [r[f"F{i}_static"][0] for i in range(1, 5)]
        # The four static loads carry the half vehicle (equilibrium; rounding of the solve).
        assert sum(statics) == pytest.approx(weight, rel=1e-12), kind
        for i in range(1, 5):
            lo, hi = r[f"F{i}"]
            # exact steps (CS) and CVode at fmpy's default tolerance (ME) from equilibrium
            assert abs(lo - statics[i - 1]) < 1e-6 * statics[i - 1] and abs(hi - statics[i - 1]) < 1e-6 * statics[i - 1], (kind, i, lo, hi)


def developers(master, *args, cwd):
    """The same command from the developers' build (cargo's)."""
    r = subprocess.run([master, *args], cwd=cwd, capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stderr[-3000:]
    return r


STUDY = ["study", "--speeds", "15,25", "--loads", "full,none", "--roads", "bump,step", "--no-plots"]


def test_the_installed_study_equals_the_developers(venv, master, fmu_path, tmp_path):
    in_venv(venv, ["timbertruck", *STUDY, "--out", "user"], tmp_path)
    developers(master, *STUDY, "--fmu", fmu_path, "--out", "dev", cwd=tmp_path)
    user = (tmp_path / "user" / "summary.csv").read_text()
    assert user == (tmp_path / "dev" / "summary.csv").read_text()
    assert len(user.splitlines()) == 1 + 2 * 2 * 2 * 2 * 4
    # Without the plots extra the study still writes its report and says what to install.
    r = in_venv(venv, ["timbertruck", "study", "--speeds", "20", "--loads", "full", "--roads", "bump", "--out", "plots"], tmp_path)
    assert 'pip install "timbertruck[plots]"' in r.stderr, r.stderr
    assert (tmp_path / "plots" / "report.html").is_file()


def test_the_installed_montecarlo_runs_serially_and_names_the_extras(venv, tmp_path):
    grid = ["--classes", "B", "--speeds", "20", "--loads", "1", "--realisations", "3", "--duration", "5", "--spans", "0,10", "--quiet"]
    r = in_venv(venv, ["timbertruck-montecarlo", "--scheduler", "serial", *grid, "--no-plots", "--out", "mc"], tmp_path)
    rows = (tmp_path / "mc" / "cases.csv").read_text().splitlines()
    assert len(rows) == 1 + 3 * 2, r.stderr
    assert (tmp_path / "mc" / "statistics.csv").is_file() and (tmp_path / "mc" / "report.html").is_file()
    for extra, args in (("plots", ["--scheduler", "serial"]), ("dask", ["--scheduler", "local", "--no-plots"])):
        r = in_venv(venv, ["timbertruck-montecarlo", *args, *grid, "--out", "x"], tmp_path, check=False)
        assert r.returncode == 2 and f'pip install "timbertruck[{extra}]"' in r.stderr, r.stderr


def test_the_installed_modes_command_names_its_extra(venv, tmp_path):
    (tmp_path / "model.py").write_text("import openseespy.opensees as ops\n")
    r = in_venv(venv, ["timbertruck-modes", "--opensees", "model.py", "--nodes", "1:2", "--modes", "1", "--zeta", "0.02", "--out", "m.json"],
                tmp_path, check=False)
    assert r.returncode == 2 and 'pip install "timbertruck[opensees]"' in r.stderr, r.stderr


def test_the_installed_bridge_study_equals_the_developers(venv, master, fmu_path, our_bridge_fmu, tmp_path):
    args = ["--speeds", "15,25", "--loads", "full", "--no-plots"]
    # both ways in: the console script (Python first) and the command (Rust first)
    in_venv(venv, ["timbertruck-bridge", *args, "--out", "script"], tmp_path)
    in_venv(venv, ["timbertruck", "bridge", *args, "--out", "command"], tmp_path)
    dev = subprocess.run([sys.executable, "-m", "timbertruck.bridge_study", *args, "--fmu", fmu_path, "--bridge-fmu", our_bridge_fmu,
                          "--master", master, "--out", str(tmp_path / "dev")], capture_output=True, text=True)
    assert dev.returncode == 0, dev.stderr[-3000:]
    want = (tmp_path / "dev" / "daf.csv").read_text()
    assert len(want.splitlines()) > 1
    for out in ("script", "command"):
        assert (tmp_path / out / "daf.csv").read_text() == want, out


def test_a_real_cluster_from_the_wheel_alone(venv, tmp_path):
    """The dask extra installed, a scheduler and a worker started from the user's venv on
    127.0.0.1: the workers get the FMUs and the master from the client, as bytes; the rows
    equal a serial run's."""
    in_venv(venv, ["python", "-m", "pip", "install", "--quiet", "--disable-pip-version-check", "-c", str(HERE / "requirements.txt"),
                   "dask", "distributed"], tmp_path)
    import socket
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    env = user_env(venv / "bin")
    addr = f"tcp://127.0.0.1:{port}"
    work = tmp_path / "workers"
    work.mkdir()
    procs = [subprocess.Popen([str(venv / "bin" / "dask"), "scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"],
                              env=env, cwd=work, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    try:
        procs.append(subprocess.Popen([str(venv / "bin" / "dask"), "worker", addr, "--nthreads", "1", "--no-dashboard"],
                                      env=env, cwd=work, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        grid = ["--classes", "A", "--speeds", "15,25", "--loads", "1", "--realisations", "2", "--duration", "5", "--spans", "0,10",
                "--no-plots", "--quiet"]
        in_venv(venv, ["timbertruck-montecarlo", "--scheduler", addr, *grid, "--out", "cluster"], tmp_path)
        in_venv(venv, ["timbertruck-montecarlo", "--scheduler", "serial", *grid, "--out", "serial"], tmp_path)
        read = lambda p: sorted((tmp_path / p / "cases.csv").read_text().splitlines()[1:])
        assert read("cluster") == read("serial") and len(read("serial")) == 2 * 2 * 2
    finally:
        for p in procs:
            p.kill()
            p.wait()


def test_the_linux_archive_runs_from_an_empty_folder(dist, master, fmu_path, tmp_path):
    with tarfile.open(dist / LINUX_ARCHIVE) as t:
        t.extractall(tmp_path / "unpacked", filter="data")
    folder = tmp_path / "unpacked" / f"timbertruck-{VERSION}-x86_64-linux"
    env = user_env()
    r = subprocess.run(["./timbertruck", *STUDY[:-1], "--fmu", "TimberTruck.fmu", "--out", "out"], cwd=folder, capture_output=True,
                       text=True, env=env, timeout=900)
    assert r.returncode == 0, r.stderr[-3000:]
    # No Python with the package here: the plots are skipped with the reason, the rest written.
    assert "plots skipped" in r.stderr and (folder / "out" / "report.html").is_file(), r.stderr[-2000:]
    developers(master, *STUDY, "--fmu", fmu_path, "--out", str(tmp_path / "dev"), cwd=tmp_path)
    assert (folder / "out" / "summary.csv").read_text() == (tmp_path / "dev" / "summary.csv").read_text()
    # The FMU beside the command is the default.
    r = subprocess.run(["./timbertruck", "run"], cwd=folder, capture_output=True, text=True, env=env, timeout=300)
    assert r.returncode == 0 and "static contact forces sum to" in r.stdout, r.stderr


def read_history(path):
    data = pathlib.Path(path).read_bytes()
    cut = data.index(b"\n")
    names = data[:cut].decode().split(",")
    return names, np.frombuffer(data[cut + 1:], dtype="<f8").reshape(-1, len(names))


CASES = """\
joint | Vx=20 tyre_liftoff=1 road_profile=2 step_x=20 | L=10 | h=0.001 t_end=2.5 stats_from=20 stats_to=30
convoy | Vx=15 load_fraction=0.5 road_profile=1 bump_x=19.5 ; Vx=15 x_start=-30 | L=20 n_modes=8 | h=0.002 t_end=4 scheme=jacobi
"""


def test_the_windows_archive_under_wine_equals_linux(dist, tmp_path):
    """`timbertruck.exe --version`, and coupled runs of the win64 DLLs of both FMUs by the
    Windows command under Wine, against the Linux command on the .so files of the same
    archives. Debian's Wine lacks ProcessPrng (see test_win64.py): the stand-in DLL goes beside
    the command."""
    wine, cc = shutil.which("wine"), shutil.which("x86_64-w64-mingw32-gcc")
    assert wine and cc, "Wine and mingw-w64 are needed: run `bash .ci/setup`"
    with zipfile.ZipFile(dist / WINDOWS_ARCHIVE) as z:
        z.extractall(tmp_path / "win")
    folder = tmp_path / "win" / f"timbertruck-{VERSION}-x86_64-windows"
    subprocess.run([cc, "-shared", "-O1", "-o", str(folder / "bcryptprimitives.dll"), str(HERE.parent / "c" / "processprng_shim.c")], check=True)
    (folder / "cases.txt").write_text(CASES)
    env = dict(user_env(), WINEPREFIX=str(tmp_path / "prefix"), WINEDEBUG="-all", WINEDLLOVERRIDES="bcryptprimitives=n,b")
    r = subprocess.run([wine, "timbertruck.exe", "--version"], cwd=folder, capture_output=True, text=True, env=env, timeout=600)
    assert r.returncode == 0 and r.stdout.strip() == f"timbertruck {VERSION}", (r.stdout, r.stderr[-1000:])
    r = subprocess.run([wine, "timbertruck.exe", "couple", "--cases", "cases.txt", "--out", "out", "--quiet"], cwd=folder,
                       capture_output=True, text=True, env=env, timeout=600)
    assert r.returncode == 0, r.stderr[-2000:]
    with tarfile.open(dist / LINUX_ARCHIVE) as t:
        t.extractall(tmp_path / "linux", filter="data")
    linux = tmp_path / "linux" / f"timbertruck-{VERSION}-x86_64-linux"
    (linux / "cases.txt").write_text(CASES)
    r = subprocess.run(["./timbertruck", "couple", "--cases", "cases.txt", "--out", "out", "--quiet"], cwd=linux, capture_output=True,
                       text=True, env=user_env(), timeout=600)
    assert r.returncode == 0, r.stderr[-2000:]
    for case in ("joint", "convoy"):
        names_w, w = read_history(folder / "out" / f"{case}.bin")
        names_l, lin = read_history(linux / "out" / f"{case}.bin")
        assert names_w == names_l and w.shape == lin.shape and w.shape[0] > 1000
        # msvcrt's and glibc's exp and sin round differently in the last bit: 3e-16 of the
        # peak over 2500 steps was seen; the bound leaves room for a longer accumulation.
        scale = np.maximum(np.max(np.abs(lin), axis=0), 1e-300)
        assert np.all(np.abs(w - lin) <= 1e-12 * scale), case
        assert np.max(np.abs(lin[:, names_l.index("w_mid")])) > 1e-4, "the deck moved"
        stats_w = (folder / "out" / f"{case}.stats.csv")
        if stats_w.exists():
            a = np.genfromtxt(stats_w, delimiter=",", skip_header=1)
            b = np.genfromtxt(linux / "out" / f"{case}.stats.csv", delimiter=",", skip_header=1)
            assert np.allclose(a, b, rtol=1e-12, atol=0, equal_nan=True), case


def readme_block(marker, lang):
    text = (ROOT / "README.md").read_text()
    return re.search(rf"{re.escape(marker)}.*?```{lang}\n(.*?)```", text, re.S).group(1)


def test_the_readme_install_example_runs_on_the_installed_fmu(venv, tmp_path):
    code = readme_block("<!-- example: tests/python/test_dist.py runs this block", "python")
    out = in_venv(venv, ["python", "-c", code], tmp_path).stdout
    peak = float(re.search(r"truck rear axle group: ([0-9.]+) kN at most over the bump", out).group(1))
    # The rear axle group (138 kN static at full load) at least doubles on the report's bump.
    assert peak > 2 * 138.0, out


def test_the_readme_omsimulator_script_runs_on_the_archive(dist, tmp_path):
    import importers
    if importers.binary("omsimulator") is None:
        pytest.skip(importers.skip_reason("omsimulator"))
    with tarfile.open(dist / LINUX_ARCHIVE) as t:
        t.extractall(tmp_path, filter="data")
    folder = tmp_path / f"timbertruck-{VERSION}-x86_64-linux"
    lua = readme_block("**OMSimulator**", "lua")
    for system in ("oms_system_wc", "oms_system_sc"):
        (folder / "run.lua").write_text(lua.replace("oms_system_wc", system))
        (folder / "truck.csv").unlink(missing_ok=True)
        log = importers._run([importers.binary("omsimulator"), "run.lua"], folder)
        assert "error" not in log.lower(), log[-2000:]
        run = importers.read_csv(folder / "truck.csv", prefix="m.root.truck.")
        assert run.time[-1] == pytest.approx(4.0) and run.force[1].max() > 2 * 138e3, system
