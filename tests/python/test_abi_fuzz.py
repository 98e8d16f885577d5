"""Bounded random testing of the C ABI (fuzz_driver.py for the fmi2 functions, fuzz_driver3.py
for the fmi3 functions on both models) in a child process, so that a crash is
seen as a failure with the seed that caused it. Seeds that once failed are kept in
fuzz_regressions.txt and run every time. FUZZ_SECONDS sets the time budget (default 20 s);
the sequences start at seed FUZZ_FIRST_SEED (default 1000, the same in every run, so that a
failure in CI is the same failure here; `random` picks a start from the clock)."""

import os
import pathlib
import subprocess
import sys
import time

HERE = pathlib.Path(__file__).resolve().parent


def regression_seeds():
    path = HERE / "fuzz_regressions.txt"
    return [int(line.split()[0]) for line in path.read_text().splitlines() if line.strip() and not line.startswith("#")]


def drive(unzipped, first, seconds, seeds=()):
    lib = os.path.join(unzipped, "binaries", "linux64", "TimberTruck.so")
    cmd = [sys.executable, str(HERE / "fuzz_driver.py"), lib, unzipped, str(first), str(seconds), *map(str, seeds)]
    r = subprocess.run(cmd, capture_output=True, text=True, cwd=HERE, timeout=seconds + 300)
    last_seed = [l for l in r.stderr.splitlines() if l.startswith("seed ")][-1:] or ["(none)"]
    assert r.returncode == 0, (f"the fuzz driver died ({r.returncode}) at {last_seed[0]}: add it to "
                               f"fuzz_regressions.txt\n{r.stdout}\n{r.stderr[-3000:]}")
    return r.stdout.strip()


def test_regression_seeds(unzipped):
    seeds = regression_seeds()
    assert seeds, "fuzz_regressions.txt holds no seed: the seeds that once failed must keep running"
    summary = drive(unzipped, 0, 0, seeds)
    assert summary.startswith(f"sequences {len(seeds)} "), summary


def test_random_call_sequences(unzipped):
    # Fixed seeds by default, so that a failure in CI is reproduced by running the same test;
    # FUZZ_FIRST_SEED=random (or a number) explores new sequences on request.
    seconds = float(os.environ.get("FUZZ_SECONDS", "20"))
    wanted = os.environ.get("FUZZ_FIRST_SEED", "1000")
    first = int(time.time()) % 1_000_000 * 1000 if wanted == "random" else int(wanted)
    summary = drive(unzipped, first, seconds)
    print(f"fuzz: first seed {first}, {summary}")
    assert summary.startswith("sequences ")
    assert int(summary.split()[1]) > 0, summary


def test_random_fmi3_call_sequences(fmu_path, tmp_path):
    """The fmi3 functions of both models: fixed seeds (FUZZ_FIRST_SEED as above)."""
    import zipfile
    for m in ("TimberTruck", "Bridge"):
        with zipfile.ZipFile(os.path.join(os.path.dirname(fmu_path), "fmi3", f"{m}.fmu")) as z:
            z.extractall(tmp_path / m)
            (tmp_path / f"{m}.xml").write_bytes(z.read("modelDescription.xml"))
    lib = tmp_path / "TimberTruck" / "binaries" / "x86_64-linux" / "TimberTruck.so"
    seconds = float(os.environ.get("FUZZ_SECONDS", "20"))
    wanted = os.environ.get("FUZZ_FIRST_SEED", "1000")
    first = int(time.time()) % 1_000_000 * 1000 if wanted == "random" else int(wanted)
    # Seeds that once failed run first, whatever the machine's speed: 1092, a NaN load effect
    # of Bridge.fmu read in Initialization Mode (its derived values not yet computed).
    regressions = [sys.executable, str(HERE / "fuzz_driver3.py"), str(lib), str(tmp_path), "0", "0", "1092"]
    r = subprocess.run(regressions, capture_output=True, text=True, cwd=HERE, timeout=300)
    assert r.returncode == 0 and r.stdout.startswith("sequences 1 "), f"{r.stdout}\n{r.stderr[-3000:]}"
    cmd = [sys.executable, str(HERE / "fuzz_driver3.py"), str(lib), str(tmp_path), str(first), str(seconds)]
    r = subprocess.run(cmd, capture_output=True, text=True, cwd=HERE, timeout=seconds + 300)
    last_seed = [line for line in r.stderr.splitlines() if line.startswith("seed ")][-1:] or ["(none)"]
    assert r.returncode == 0, f"the FMI 3.0 fuzz driver died ({r.returncode}) at {last_seed[0]}\n{r.stdout}\n{r.stderr[-3000:]}"
    summary = r.stdout.strip()
    print(f"fuzz (FMI 3.0): first seed {first}, {summary}")
    assert summary.startswith("sequences ") and int(summary.split()[1]) > 0, summary
