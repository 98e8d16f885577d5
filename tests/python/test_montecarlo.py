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
    # The load effects' columns: the reactions' static extremes from statics written here,
    # the dynamic extremes from the history's effect columns, the DAF their ratio.
    a = np.where((r.x >= b.x0) & (r.x <= b.x0 + b.L), r.x - b.x0, np.nan)
    for name, share in (("R_left", (b.L - a) / b.L), ("R_right", a / b.L)):
        st = np.nansum(share * r.static_loads[None, :], axis=1)
        assert float(row[f"{name}_max_static"]) == pytest.approx(np.max(st), rel=1e-12), name
        assert float(row[f"{name}_max_dynamic"]) == np.max(r.effects[name][0])
        assert float(row[f"{name}_daf"]) == float(row[f"{name}_max_dynamic"]) / float(row[f"{name}_max_static"])
    assert set(r.effects) == {"M_out", "V_out", "R_left", "R_right"}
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


def test_chunks_cancelled_with_a_lost_payload_run_again_on_a_fresh_one(fmu_path, tmp_path):
    """A scattered value has no task to recompute it from: when the scheduler loses the payload
    with a dying worker, the chunks still waiting for it are cancelled (dask/distributed#3149).
    Here the loss is made on purpose, the payload's key cancelled after the first chunk arrives:
    the rest are run again on the payload scattered afresh, and the rows are serial's."""
    from dask.distributed import Client, LocalCluster

    from timbertruck.montecarlo import engine

    roads = ["--classes", "A", "--speeds", "20", "--loads", "0,1", "--realisations", "40", "--spans", "0", "--duration", "5"]
    o = mc.parse(["--fmu", fmu_path, "--out", str(tmp_path / "mc"), "--quiet", "--no-plots", *roads])
    approach = mc.approach_times(o.fmu, o.load_list)
    plan = mc.Plan.of(o, next(iter(approach.values()))[1])
    cases = mc.make_cases(plan, {k: a for k, (a, _) in approach.items()}, engine.vbi.axle_offsets(o.fmu)[3])
    payload = engine._payload(plan)
    parts = mc.chunks(cases, target=0.01)  # small chunks: many left waiting at the loss
    assert len(parts) >= 8, len(parts)
    expect = {r["case_id"]: r for part in parts for r in mc.run_chunk(payload, part)}
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=False, dashboard_address=None) as cluster, Client(cluster) as client:
        scatters = []
        scatter = client.scatter

        def counted(*a, **k):
            f = scatter(*a, **k)  # a dict scatters as a dict of futures, one a value
            scatters.append(f)
            return f

        client.scatter = counted
        got = {}

        def take(rows):
            if not got:
                client.cancel([scatters[0]["truck"]], force=True)
            got.update((r["case_id"], r) for r in rows)

        engine.run_on(client, payload, parts, take)
    assert len(scatters) == 2, scatters
    assert got == expect


# A road-only grid of several chunks (20 s cases).
ROADS = ["--classes", "A,C", "--speeds", "15,25", "--loads", "0,1", "--realisations", "24", "--spans", "0", "--duration", "20"]


def road_cases(fmu_path, grid=ROADS):
    """The cases of a road-only `grid`, in the run's order."""
    o = mc.parse(["--fmu", fmu_path, *grid])
    approach = mc.approach_times(fmu_path, o.load_list)
    o.iso_dx = approach[0.0][1]
    return mc.make_cases(o, {k: a for k, (a, _) in approach.items()}, 0.0)


def test_the_embedded_local_cluster_equals_serial(fmu_path, our_bridge_fmu, serial, tmp_path):
    """The default engine: a LocalCluster of two worker threads in the command's process, each
    with its own instance of the truck FMU (the road-only cases) and its own calls of the native
    master (the spans), gives serial's cases.csv to the last character: on GRID (the spans), and
    on a road-only grid of several chunks, so that both threads run road-only cases at once."""
    out = tmp_path / "mc"
    r = subprocess.run(cli(fmu_path, our_bridge_fmu, out, "--scheduler", "local", "--workers", "2"), capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    assert (out / "cases.csv").read_text() == (serial / "cases.csv").read_text()
    cases = road_cases(fmu_path)
    assert len(mc.chunks(cases)) >= 4, "the road-only grid must give each thread several chunks"
    for scheduler in ("serial", "local"):
        r = subprocess.run(cli(fmu_path, our_bridge_fmu, tmp_path / scheduler, "--scheduler", scheduler, grid=ROADS), capture_output=True, text=True, timeout=600)
        assert r.returncode == 0, r.stderr
    assert (tmp_path / "local" / "cases.csv").read_text() == (tmp_path / "serial" / "cases.csv").read_text()


def test_the_embedded_cluster_keeps_its_housekeeping_off_the_workers_cores():
    """The embedded cluster's servers share the command's cores with its workers: no worker
    profiler, ticks every second, the system monitor every 10 s, the workers' memory still
    watched (every second). Those settings are the embedded cluster's own: the user's dask
    configuration is as it was."""
    import types

    import dask
    import distributed  # noqa: F401 (its configuration's defaults)

    from timbertruck.montecarlo import engine

    before = dask.config.get("distributed.admin.tick.interval")
    client, cluster = engine.connect(types.SimpleNamespace(scheduler="local", workers=2))
    try:
        servers = [cluster.scheduler, *cluster.workers.values()]
        assert len(servers) == 3
        for s in servers:
            pc = s.periodic_callbacks
            assert pc["tick"].callback_time >= 1000 and pc["monitor"].callback_time >= 10000, {k: v.callback_time for k, v in pc.items()}
        for w in cluster.workers.values():
            pc = w.periodic_callbacks
            assert "profile" not in pc and "profile-cycle" not in pc, list(pc)
            assert pc["memory_monitor"].callback_time == 1000, pc["memory_monitor"].callback_time
    finally:
        client.close()
        cluster.close()
    assert dask.config.get("distributed.admin.tick.interval") == before


def test_the_last_chunks_come_in_quarters_and_every_case_once_in_order(fmu_path, monkeypatch):
    """The run's last TAIL_CHUNKS chunks are split in four, so that two workers run out of work
    within a quarter chunk of each other; every case is in one chunk, in the order the chunks
    had."""
    from timbertruck.montecarlo import cases as mcc

    cases = road_cases(fmu_path)
    parts = mc.chunks(cases)
    with monkeypatch.context() as m:
        m.setattr(mcc, "_fine_tail", lambda p: p)
        coarse = mc.chunks(cases)
    assert mcc.TAIL_CHUNKS == 2 and len(coarse) >= 4 and all(len(p) >= 4 for p in coarse[-2:])
    assert [c for p in parts for c in p] == [c for p in coarse for c in p], "every case once, in order"
    assert parts[:-8] == coarse[:-2], "only the last two chunks are split"
    for k, whole in enumerate(coarse[-2:]):
        quarters = parts[len(parts) - 8 + 4 * k :][:4]
        assert [c for q in quarters for c in q] == whole
        assert max(map(len, quarters)) - min(map(len, quarters)) <= 1, [len(q) for q in quarters]
    # A chunk of fewer than four cases goes in single cases; an empty run stays empty.
    assert mcc._fine_tail([[1, 2, 3, 4, 5, 6], [7, 8], [9, 10, 11, 12, 13]]) == [[1, 2, 3, 4, 5, 6], [7], [8], [9], [10], [11, 12], [13]]
    assert mcc._fine_tail([]) == []


class _Pipelined:
    """A head-start runner with two pieces in flight, as the helper process has; `lose_at`: the
    `next` call (1-based) at which it is lost, as a helper that died."""

    depth = 2

    def __init__(self, lose_at=None):
        self.flying, self.calls, self.lose_at = [], 0, lose_at

    def submit(self, piece):
        self.flying.append(list(piece))

    def next(self):
        from timbertruck.montecarlo import engine

        self.calls += 1
        if self.calls == self.lose_at:
            raise engine._HelperLost("gone")
        return self.flying.pop(0)


class _Up:
    """The cluster starting: up after `n` questions."""

    def __init__(self, n):
        self.n, self.asked = n, 0

    def ready(self):
        self.n -= 1
        self.asked += 1
        return self.n < 0


def _chunks():
    return [list(range(10 * i, 10 * i + 10)) for i in range(8)] + [list(range(80, 85))]


@pytest.mark.parametrize("runner", ["in this thread", "two pieces in flight"])
def test_the_head_start_runs_at_most_a_quarter_of_the_cases_in_order(monkeypatch, runner):
    """While the embedded cluster starts, the head start runs cases from the front of the run,
    HEAD_PIECE at a time, at most a quarter of them; the cluster gets the rest in order, each
    case once, and no empty chunk: in this thread (no helper process) and with the helper's two
    pieces in flight."""
    from timbertruck.montecarlo import engine

    monkeypatch.setattr(engine, "run_chunk", lambda payload, cases: list(cases))
    parts = _chunks()
    before = [list(p) for p in parts]
    assert engine.HEAD_PIECE == 4
    # Pieces stay within a chunk (one realisation, one road): 4 + 4 + 2 in three turns; a
    # quarter of the 85 cases is 21 = 4 + 4 + 2 + 4 + 4 + 2 + 1, in seven turns.
    for up_after, want in [(0, 0), (3, 10), (1000, 21)]:
        taken, starting = [], _Up(up_after)
        run = engine._InThread() if runner == "in this thread" else _Pipelined()
        rest = engine._head_start(starting, run, parts, taken.extend)
        assert len(taken) == want, up_after
        # It stops when its quarter is done, without waiting for the cluster.
        assert starting.asked <= min(up_after, 7) + 1, (up_after, starting.asked)
        assert taken + [c for p in rest for c in p] == list(range(85)), up_after
        assert all(rest), up_after
    assert parts == before, "the run's chunks are left as they were"


def test_the_pieces_of_a_lost_helper_go_back_to_the_cluster_in_order():
    """A helper process that dies (or fails a piece) loses the pieces in flight: they go back to
    the front of the cluster's chunks, so that every case still runs once, in order."""
    from timbertruck.montecarlo import engine

    # Pieces of 4, 4 and 2 (the first chunk's end), then 4, 4, 2 and 1.
    for lose_at, before in [(1, 0), (2, 4), (4, 10), (7, 20)]:
        taken = []
        rest = engine._head_start(_Up(1000), _Pipelined(lose_at), _chunks(), taken.extend)
        assert len(taken) == before, lose_at
        assert taken + [c for p in rest for c in p] == list(range(85)), lose_at
        assert all(rest), lose_at


HELPER_SCRIPT = """
import sys, threading, time
from timbertruck import montecarlo as mc
from timbertruck.montecarlo import engine, worker

fmu = sys.argv[1]
o = mc.parse(["--fmu", fmu, "--classes", "B", "--speeds", "20", "--loads", "0,1", "--realisations", "2", "--spans", "0", "--duration", "5"])
approach = mc.approach_times(fmu, o.load_list)
o.iso_dx = approach[0.0][1]
cases = mc.make_cases(o, {k: a for k, (a, _) in approach.items()}, 0.0)
pieces = [cases[:2], cases[2:]]
helper = engine._Helper.fork()
assert helper is not None, "a process of one thread forks its helper"
payload = engine._payload(o)
helper.load(payload)
for p in pieces:
    helper.submit(p)
got = [helper.next(), helper.next()]
assert got == [worker.run_chunk(payload, p) for p in pieces], "the helper's rows are this process's"
assert [r["case_id"] for rows in got for r in rows] == [c.case_id for c in cases]
helper.close()

# A helper whose piece fails (a payload for another machine) reports it and is lost.
helper = engine._Helper.fork()
helper.load(dict(payload, system="Plan 9"))
helper.submit(pieces[0])
try:
    helper.next()
    raise AssertionError("a failed piece must lose the helper")
except engine._HelperLost as e:
    assert "prepared on Plan 9" in str(e), e
helper.close()

# A helper killed with a piece in flight is lost.
helper = engine._Helper.fork()
helper.load(payload)
helper.submit(pieces[0])
helper._proc.kill()
try:
    helper.next()
    raise AssertionError("a killed helper must be lost")
except engine._HelperLost:
    pass
helper.close()

# A process with a thread does not fork (a lock held by the thread would stay held in the copy).
threading.Thread(target=time.sleep, args=(2,), daemon=True).start()
assert engine._Helper.fork() is None
print("helper ok")
"""


def test_the_head_start_helper_process_runs_pieces_as_this_process_would(fmu_path):
    """The head start's helper, forked by a fresh interpreter (pytest's own process has
    threads): its rows are run_chunk's rows in this process, a piece it fails or a kill loses
    it (`_HelperLost`, whose pieces the head start hands back), and a process with threads
    keeps the head start in its own thread."""
    if sys.platform != "linux":
        pytest.skip("the helper is forked on Linux only: elsewhere the head start runs in the command's thread")
    r = subprocess.run([PY, "-c", HELPER_SCRIPT, fmu_path], capture_output=True, text=True, timeout=300, cwd=ROOT / "python")
    assert r.returncode == 0 and "helper ok" in r.stdout, r.stdout + r.stderr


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


def test_unreachable_scheduler_is_a_clear_error_within_its_timeout(fmu_path, our_bridge_fmu, tmp_path):
    # 2 s instead of the default 20 (`--connect-timeout`): the same path, without the wait.
    t0 = time.monotonic()
    r = subprocess.run(cli(fmu_path, our_bridge_fmu, tmp_path / "mc", "--scheduler", f"tcp://127.0.0.1:{free_port()}", "--connect-timeout", "2"),
                       capture_output=True, text=True, timeout=60)
    # the 2 s, the command's start (about 1 s) and a margin for a loaded host
    assert time.monotonic() - t0 < 15
    assert r.returncode == 2 and "cannot reach the Dask scheduler" in r.stderr and "within 2 s" in r.stderr, r.stderr


@pytest.mark.parametrize("option, value, words", [
    ("--classes", "A,Q", "classes are A..H"),
    ("--loads", "0,1.5", "1.5 is out of range"),
    ("--speeds", "-3", "-3 is out of range"),
    ("--duration", "0", "--duration"),
    ("--realisations", "0", "at least 1"),
    ("--spans", "nan", "out of range"),
    ("--scheduler", "udp://x", "tcp://HOST:PORT"),
    ("--connect-timeout", "0", "--connect-timeout"),
    ("--connect-timeout", "nan", "--connect-timeout"),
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


def test_a_bridge_by_modes_equals_the_slab_it_describes(fmu_path, our_bridge_fmu, tmp_path):
    """`--bridge-modes FILE`: the 10 m slab of the span rule written as a modes file (its 10
    modes, sine shapes on a 1 cm grid) against `--spans 10`. The forces on the span are the
    same dynamics (the spline of the sines, 2e-9 of the tenth mode, in the iterated scheme's
    1e-10 m tolerance: 1.4e-13 measured, so 1e-11); the DAF's static reference is the closed
    form for the slab and the 10-mode static sum for the file. That sum misses, of a load at
    midspan, the share Σ_{j>10, odd} 1/j⁴ / Σ_{odd} 1/j⁴ = 1.61e-4 (π⁴/96 the whole sum); a
    load elsewhere loses less of it. Measured 1.6e-4 on the DAF: the file's DAF is larger by
    up to that share."""
    from test_bridge_modes import beam_modes_file
    f = beam_modes_file(tmp_path / "slab10.json", vbi_slab(10.0))
    grid = ["--classes", "B", "--speeds", "20", "--loads", "1", "--realisations", "2", "--duration", "5"]
    slab, modes = tmp_path / "slab", tmp_path / "modes"
    r = subprocess.run(cli(fmu_path, our_bridge_fmu, slab, "--scheduler", "serial", grid=grid + ["--spans", "0,10"]), capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    r = subprocess.run(cli(fmu_path, our_bridge_fmu, modes, "--scheduler", "serial", "--bridge-modes", f, grid=grid), capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    a, b = read(slab / "cases.csv"), read(modes / "cases.csv")
    # (--spans 0 by default beside a modes file: the road-only cases, the same text)
    assert [x["case_id"] for x in a] == [x["case_id"] for x in b] == [f"B_v20_l1_s{s}_r{r}" for s in (0, 10) for r in (1, 2)]
    # (the slab's rows have its effects' columns, the file without effects none)
    assert [{k: x[k] for k in mc.COLUMNS} for x in a[:2]] == [{k: x[k] for k in mc.COLUMNS} for x in b[:2]]
    assert "R_left_daf" in a[0] and "R_left_daf" not in b[0]
    a, b = a[2:], b[2:]
    worst_f, worst_daf = 0.0, 0.0
    for x, y in zip(a, b):
        for k in mc.AXLE_COLUMNS:
            if k.startswith(("F_", "DLC")):
                worst_f = max(worst_f, abs(float(x[k]) - float(y[k])) / max(abs(float(x[k])), 1e-300))
        worst_daf = max(worst_daf, abs(float(x["daf"]) / float(y["daf"]) - 1))
    print(f"\nmodes file vs slab: forces and DLC {worst_f:.1e}, DAF {worst_daf:.1e}")
    truncation = 1 - sum(1 / j ** 4 for j in range(1, 10, 2)) / (math.pi ** 4 / 96)
    assert worst_f < 1e-11 and 0.5 * truncation < worst_daf <= 1.01 * truncation, (worst_f, worst_daf, truncation)
    # the modal sum falls short of the closed form: the file's DAF is the larger
    assert all(float(y["daf"]) > float(x["daf"]) for x, y in zip(a, b))
    # --section: at the middle (5 m along x_m) the default's very figures; at 2.5 m others
    report = (modes / "report.html").read_text()
    assert "DAF at the section" in report and "the middle, 5 m along x_m" in report and "10 modes of slab10.json" in report
    for section, same in (("5", True), ("2.5", False)):
        out = tmp_path / f"section{section}"
        r = subprocess.run(cli(fmu_path, our_bridge_fmu, out, "--scheduler", "serial", "--bridge-modes", f, "--section", section, grid=grid),
                           capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
        c = read(out / "cases.csv")
        assert (c == read(modes / "cases.csv")) == same, section
        assert c[:2] == read(modes / "cases.csv")[:2] and f"the DAF at {section} m along x_m" in (out / "report.html").read_text()


def vbi_slab(span):
    from timbertruck import vbi
    return vbi.slab_beam(span)


@pytest.mark.parametrize("extra,words", [
    (["--spans", "0,10"], "the modes file is the bridge"),
    (["--section", "12"], "outside the bridge's path"),
    (["--section", "-1"], "outside the bridge's path"),
])
def test_bad_modes_options_are_refused(fmu_path, our_bridge_fmu, tmp_path, extra, words):
    from test_bridge_modes import beam_modes_file
    f = beam_modes_file(tmp_path / "slab10.json", vbi_slab(10.0))
    r = subprocess.run(cli(fmu_path, our_bridge_fmu, tmp_path / "mc", "--bridge-modes", f, *extra, grid=["--realisations", "1"]),
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and words in r.stderr, r.stderr


def test_a_bad_modes_file_or_a_section_without_one_is_refused(fmu_path, our_bridge_fmu, tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"x_m": [0, 1, 1], "modes": [{"f_hz": 2, "zeta": 0.02, "shape": [0, 1, 0]}]}')
    r = subprocess.run(cli(fmu_path, our_bridge_fmu, tmp_path / "mc", "--bridge-modes", str(bad), grid=["--realisations", "1"]),
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "x_m must increase strictly" in r.stderr, r.stderr
    r = subprocess.run(cli(fmu_path, our_bridge_fmu, tmp_path / "mc", "--section", "3", grid=["--realisations", "1"]),
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "--section needs --bridge-modes" in r.stderr, r.stderr


def test_a_bridge_by_modes_on_a_real_cluster_equals_serial(fmu_path, our_bridge_fmu, cluster, tmp_path):
    """The modes file reaches the workers as bytes with the FMUs: it is deleted on the client
    once the first rows are in, and the cluster's cases.csv is still the serial run's."""
    from test_bridge_modes import beam_modes_file
    addr, _ = cluster
    grid = ["--classes", "A,B", "--speeds", "15,25", "--loads", "1", "--realisations", "6", "--duration", "5"]
    f = beam_modes_file(tmp_path / "slab10.json", vbi_slab(10.0))
    serial_out, out = tmp_path / "serial", tmp_path / "cluster"
    r = subprocess.run(cli(fmu_path, our_bridge_fmu, serial_out, "--scheduler", "serial", "--bridge-modes", f, grid=grid),
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    run = subprocess.Popen(cli(fmu_path, our_bridge_fmu, out, "--scheduler", addr, "--bridge-modes", f, grid=grid),
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while rows_written(out / "cases.csv") == 0 and run.poll() is None:
        assert time.monotonic() < deadline
        time.sleep(0.01)
    os.remove(f)
    left = 48 - rows_written(out / "cases.csv")
    stdout, stderr = run.communicate(timeout=600)
    assert run.returncode == 0, stderr
    print(f"\nthe modes file deleted with {left} of 48 cases to go")
    assert left > 0, "the run ended before the file was deleted: make the grid larger"
    assert (out / "cases.csv").read_text() == (serial_out / "cases.csv").read_text()
