"""`timbertruck montecarlo` (timbertruck.montecarlo): the serial reference, a real Dask cluster on
127.0.0.1 (scheduler and two worker processes started here) with a worker killed mid-run, an
interrupted run resumed, an unreachable scheduler, bad options, the statistics against numpy
and the road-only DLC against the spectral prediction of an independent linear model."""

from __future__ import annotations

import csv
import math
import os
import pathlib
import signal
import socket
import subprocess
import sys
import time

import numpy as np
import pytest

import coupling as cp
import reference as ref

from timbertruck import montecarlo as mc

ROOT = pathlib.Path(__file__).resolve().parents[2]
PY = sys.executable
DASK = str(pathlib.Path(PY).parent / "dask")
# Road only (one doStep per case) and one span (coupled, native master).
GRID = ["--classes", "A,C", "--speeds", "15,25", "--loads", "0,1", "--realisations", "6", "--spans", "0,8", "--duration", "10"]


MASTER = None


@pytest.fixture(scope="module", autouse=True)
def _master(master):
    global MASTER
    MASTER = master


def cli(fmu_path, bridge, out, *extra, grid=GRID):
    return [PY, "-m", "timbertruck.montecarlo", "--fmu", fmu_path, "--bridge-fmu", bridge, "--master", MASTER, "--out", str(out), "--no-plots",
            "--quiet", *grid, *extra]


def read(path):
    with open(path) as fh:
        return list(csv.DictReader(fh))


@pytest.fixture(scope="module")
def serial(fmu_path, our_bridge_fmu, tmp_path_factory):
    out = tmp_path_factory.mktemp("mc-serial")
    r = subprocess.run(cli(fmu_path, our_bridge_fmu, out, "--scheduler", "serial"), capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    return out


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def cluster(tmp_path):
    """A scheduler and two single-threaded worker processes on 127.0.0.1 (no nanny: a killed
    worker stays dead)."""
    port = free_port()
    addr = f"tcp://127.0.0.1:{port}"
    procs = [subprocess.Popen([DASK, "scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"],
                              stdout=subprocess.DEVNULL, stderr=open(tmp_path / "scheduler.log", "w"))]
    from dask.distributed import Client
    deadline = time.monotonic() + 60
    while True:
        try:
            Client(addr, timeout="2s").close()
            break
        except OSError:
            assert time.monotonic() < deadline, "the scheduler did not start"
            time.sleep(0.3)
    for k in range(2):
        procs.append(subprocess.Popen([DASK, "worker", addr, "--nthreads", "1", "--no-nanny", "--no-dashboard", "--name", f"w{k}",
                                       "--local-directory", str(tmp_path / f"w{k}")],
                                      stdout=subprocess.DEVNULL, stderr=open(tmp_path / f"w{k}.log", "w")))
    with Client(addr, timeout="10s") as c:
        c.wait_for_workers(2, timeout=60)
    yield addr, procs
    for p in procs:
        p.kill()
        p.wait()


def rows_written(path):
    try:
        return max(0, len(path.read_text().splitlines()) - 1)
    except FileNotFoundError:
        return 0


def test_serial_run_has_one_row_per_case(serial):
    rows = read(serial / "cases.csv")
    assert len(rows) == 2 * 2 * 2 * 2 * 6
    assert len({r["case_id"] for r in rows}) == len(rows)
    for r in rows:
        if float(r["span_m"]) == 0:
            assert r["daf"] == ""


def test_a_span_row_against_its_history(fmu_path, our_bridge_fmu, serial, tmp_path):
    """One coupled row of cases.csv against the same case run here through `timbertruck
    couple`, its figures computed in numpy from the history: the DAF against the tests'
    closed-form static deflection, the on-span peak, trough, DLC (time weighted, linear
    between points) and time without contact."""
    row = next(r for r in read(serial / "cases.csv") if r["case_id"] == "C_v25_l0_s8_r3")
    o = mc.parse(["--fmu", fmu_path, "--bridge-fmu", our_bridge_fmu, "--master", MASTER, *GRID])
    approach = {load: mc.approach_time(fmu_path, load) for load in o.load_list}
    o.iso_dx = approach[0.0][1]
    assert o.iso_dx == 0.02
    case = next(c for c in mc.make_cases(o, {k: a for k, (a, _) in approach.items()}, cp.ref.TABLE2["s4"]) if c["case_id"] == row["case_id"])
    b = case["beam"]
    line = (f"c | Vx=25.0 load_fraction=0.0 tyre_liftoff=0 road_profile=5 iso_class=3 road_seed=3 | L={b.L!r} EI={b.EI!r} mu={b.mu!r} "
            f"zeta={b.zeta!r} x0={b.x0!r} | h={case['h']!r} t_end={case['t_end']!r} scheme=iterated\n")
    (tmp_path / "c.txt").write_text(line)
    subprocess.run([MASTER, "couple", "--cases", str(tmp_path / "c.txt"), "--truck-fmu", fmu_path, "--bridge-fmu", our_bridge_fmu,
                    "--out", str(tmp_path / "h"), "--quiet"], check=True)
    r = cp.history_result(cp.read_history(tmp_path / "h" / "c.bin"))
    static = cp.static_midspan(b, r.static_loads[None, :], r.x)
    assert float(row["daf"]) == pytest.approx(np.max(r.w_mid) / np.max(static), rel=1e-12)
    for i in range(4):
        on = (r.x[:, i] >= b.x0) & (r.x[:, i] <= b.x0 + b.L)
        t, f = r.t[on], r.F[on, i]
        dt, T = np.diff(t), t[-1] - t[0]
        mean = np.sum((f[1:] + f[:-1]) / 2 * dt) / T
        d0, d1 = f[:-1] - mean, f[1:] - mean
        dlc = np.sqrt(np.sum((d0 * d0 + d0 * d1 + d1 * d1) / 3 * dt) / T) / r.static_loads[i]
        assert float(row[f"F_max{i + 1}"]) == np.max(f) and float(row[f"F_min{i + 1}"]) == np.min(f)
        # the estimator's sums about the static load against numpy's about the mean: rounding apart
        assert float(row[f"DLC{i + 1}"]) == pytest.approx(dlc, rel=1e-9), i
        assert float(row[f"t_off{i + 1}"]) == 0.0


def test_real_cluster_with_a_worker_killed_equals_serial(fmu_path, our_bridge_fmu, serial, cluster, tmp_path):
    addr, procs = cluster
    out = tmp_path / "mc"
    run = subprocess.Popen(cli(fmu_path, our_bridge_fmu, out, "--scheduler", addr), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while rows_written(out / "cases.csv") == 0 and run.poll() is None:
        assert time.monotonic() < deadline
        time.sleep(0.02)
    assert run.poll() is None, "the run ended before a worker could be killed: make the grid larger"
    procs[1].send_signal(signal.SIGKILL)
    killed_at = rows_written(out / "cases.csv")
    stdout, stderr = run.communicate(timeout=600)
    assert run.returncode == 0, stderr
    assert killed_at < 96, "the worker was killed after the end"
    log = (tmp_path / "scheduler.log").read_text()
    print(f"killed after {killed_at} of 96 rows;", [line for line in log.splitlines() if "w1" in line][-3:])
    assert "Remove worker" in log and "w1" in log, log[-3000:]
    assert (out / "cases.csv").read_text() == (serial / "cases.csv").read_text()


def test_an_interrupted_run_resumes(fmu_path, our_bridge_fmu, serial, tmp_path):
    out = tmp_path / "mc"
    run = subprocess.Popen(cli(fmu_path, our_bridge_fmu, out, "--scheduler", "serial"), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while rows_written(out / "cases.csv") < 10 and run.poll() is None:
        assert time.monotonic() < deadline
        time.sleep(0.01)
    run.send_signal(signal.SIGKILL)
    run.wait()
    partial = rows_written(out / "cases.csv")
    assert 0 < partial < 96, f"{partial} rows before the interruption"
    r = subprocess.run(cli(fmu_path, our_bridge_fmu, out, "--scheduler", "serial"), capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    ran = int(r.stdout.split("(")[1].split()[0])
    assert ran == 96 - partial, r.stdout
    assert (out / "cases.csv").read_text() == (serial / "cases.csv").read_text()
    # A rerun with other options does not mix them in.
    r = subprocess.run(cli(fmu_path, our_bridge_fmu, out, "--scheduler", "serial", "--tyre", "liftoff"), capture_output=True, text=True)
    assert r.returncode == 2 and "other tyre" in r.stderr, r.stderr


def test_unreachable_scheduler_is_a_clear_error_within_30_s(fmu_path, our_bridge_fmu, tmp_path):
    t0 = time.monotonic()
    r = subprocess.run(cli(fmu_path, our_bridge_fmu, tmp_path / "mc", "--scheduler", f"tcp://127.0.0.1:{free_port()}"),
                       capture_output=True, text=True, timeout=60)
    assert time.monotonic() - t0 < 30
    assert r.returncode == 2 and "cannot reach the Dask scheduler" in r.stderr, r.stderr


@pytest.mark.parametrize("option, value, words", [
    ("--classes", "A,Q", "classes are A..H"),
    ("--loads", "0,1.5", "1.5 is out of range"),
    ("--speeds", "-3", "-3 is out of range"),
    ("--duration", "0", "--duration"),
    ("--realisations", "0", "at least 1"),
    ("--spans", "nan", "out of range"),
    ("--scheduler", "udp://x", "tcp://HOST:PORT"),
])
def test_bad_options_fail_before_any_simulation(fmu_path, our_bridge_fmu, tmp_path, option, value, words):
    out = tmp_path / "mc"
    r = subprocess.run(cli(fmu_path, our_bridge_fmu, out, option, value), capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and words in r.stderr, r.stderr
    assert not (out / "cases.csv").exists()


def test_a_bridge_fmu_without_the_fixture_names_is_refused(fmu_path, tmp_path):
    # The truck is no bridge.
    r = subprocess.run(cli(fmu_path, fmu_path, tmp_path / "mc"), capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "no variable" in r.stderr and "w_mid" in r.stderr, r.stderr


def test_statistics_against_numpy(serial):
    rows = read(serial / "cases.csv")
    stats = read(serial / "statistics.csv")
    assert stats
    for s in stats:
        sel = [r for r in rows if r["class"] == s["class"] and float(r["speed_m_s"]) == float(s["speed_m_s"])
               and float(r["load"]) == float(s["load"]) and float(r["span_m"]) == float(s["span_m"])]
        q = s["quantity"]
        if q == "peak_axle_load_N":
            x = np.array([max(float(r[f"F_max{i}"]) for i in range(1, 5)) for r in sel])
        else:
            x = np.array([float(r[q]) for r in sel])
        assert int(s["n"]) == len(x) == 6
        np.testing.assert_allclose([float(s[k]) for k in ("mean", "std", "p5", "p50", "p95", "max")],
                                   [x.mean(), x.std(ddof=1), *np.percentile(x, [5, 50, 95]), x.max()], rtol=1e-12)
    assert {s["quantity"] for s in stats if float(s["span_m"]) > 0} >= {"daf", "peak_axle_load_N"}


def spectral_dlc(load, v, iso_class, band=(0.011, 2.83)):
    """DLC of each axle group predicted from the road spectrum and the frequency response of
    the report's linear model (reference.py, independent of the Rust code): σ_F² = ∫ Gd(n)
    |Σ_j H_ij(2πnV)·e^{-2πi·n·s_j}|² dn over the ISO band, Gd(n) = Gd(n0)(n/n0)^-2."""
    p = ref.params(Vx=v, load_fraction=load)
    lin = ref.Linear(p)
    x0 = lin.at_rest()
    f_static = lin.forces(x0, np.zeros(4))
    s = np.array([p[f"s{i}"] for i in range(1, 5)])
    C = np.zeros((4, 20))
    D = np.diag(lin.tyre_k)
    for i, j in enumerate(ref.AXLE):
        C[i, j] = -lin.tyre_k[i]
        C[i, 10 + j] = -lin.tyre_c[i]
    gd0 = 16e-6 * 4.0 ** (iso_class - 1)
    n = np.geomspace(*band, 6000)
    var = np.zeros(4)
    dens = []
    for nk in n:
        w = 2 * np.pi * nk * v
        H = C @ np.linalg.solve(1j * w * np.eye(20) - lin.A, lin.B + 1j * w * lin.E) + D + 1j * w * np.diag(lin.tyre_c)
        g = H @ np.exp(-2j * np.pi * nk * s)
        dens.append(gd0 * (nk / 0.1) ** -2 * np.abs(g) ** 2)
    var = np.trapezoid(np.array(dens), n, axis=0)
    return np.sqrt(var) / f_static


@pytest.mark.parametrize("load, v", [(1.0, 20.0), (0.0, 15.0)])
def test_road_only_dlc_matches_the_spectral_prediction(fmu_path, tmp_path, load, v):
    out = tmp_path / "mc"
    n = 16
    assert mc.main(["--fmu", fmu_path, "--scheduler", "serial", "--classes", "B", "--speeds", f"{v}", "--loads", f"{load}",
                    "--realisations", str(n), "--spans", "0", "--duration", "60", "--out", str(out), "--no-plots", "--quiet"]) == 0
    rows = read(out / "cases.csv")
    pred = spectral_dlc(load, v, 2)
    for i in range(4):
        d2 = np.array([float(r[f"DLC{i + 1}"]) for r in rows]) ** 2
        # The mean square over realisations estimates the variance: within 4 standard errors
        # of the sample, plus 1 % for the 20 mm road grid and the finite window.
        se = d2.std(ddof=1) / math.sqrt(n)
        print(f"load {load}, {v} m/s, axle {i + 1}: DLC {math.sqrt(d2.mean()):.5f} (± {se / 2 / math.sqrt(d2.mean()):.5f}), predicted {pred[i]:.5f}")
        assert abs(d2.mean() - pred[i] ** 2) <= 4 * se + 0.01 * pred[i] ** 2


def test_worker_side_unpacking_is_keyed_by_content(tmp_path, fmu_path):
    data = pathlib.Path(fmu_path).read_bytes()
    import hashlib
    sha = hashlib.sha256(data).hexdigest()
    a = mc.unpacked(data, sha, "fmu")
    assert a == mc.unpacked(data, sha, "fmu") and (pathlib.Path(a) / "modelDescription.xml").is_file()
    with pytest.raises(RuntimeError, match="does not match"):
        mc.unpacked(data[:-1], sha[::-1], "fmu")
