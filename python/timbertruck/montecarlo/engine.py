"""The engine: the run's cases in chunks, serially in-process or on Dask (an embedded local
cluster, or a running one by address), resumable, with cases.csv in case order at the end."""

from __future__ import annotations

import csv
import hashlib
import json
import os
import pathlib
import platform
import sys
import tempfile
import threading
import time
import zipfile

from .. import vbi
from .cases import approach_times, chunks, make_cases
from .plan import Plan, Refused
from .report import plot, write_report
from .statistics import statistics, write_statistics
from .worker import columns, run_chunk


def _payload(o):
    def blob(p):
        if not p:
            return None, None
        b = pathlib.Path(p).read_bytes()
        return b, hashlib.sha256(b).hexdigest()

    p = {"system": platform.system(), "machine": platform.machine(), "effects": tuple(o.effects)}
    # The bridge, the master and the modes serve the coupled cases only (spans > 0).
    coupled = any(s > 0 for s in o.span_list)
    for k, path in (("truck", o.fmu), ("bridge", o.bridge_fmu), ("master", o.master), ("modes", o.bridge_modes)):
        p[k], p[f"{k}_sha"] = blob(path if k == "truck" or coupled else None)
    return p


def _package_zip(folder):
    """This package as a zip that a Dask worker puts on its sys.path."""
    here = pathlib.Path(__file__).resolve().parent.parent
    z = folder / "timbertruck.zip"
    with zipfile.ZipFile(z, "w") as f:
        for p in sorted(here.rglob("*.py")):
            f.write(p, f"timbertruck/{p.relative_to(here).as_posix()}")
    return str(z)


def read_done(path, names):
    """Rows already in cases.csv with the columns `names` (a torn last line from an
    interrupted run is dropped)."""
    done = {}
    if not path.is_file():
        return done
    text = path.read_text()
    lines = text.splitlines(keepends=True)
    if lines and not lines[-1].endswith("\n"):
        lines = lines[:-1]
    rows = list(csv.DictReader(lines))
    for r in rows:
        if None not in r and all(r.get(k) is not None for k in names):
            done[r["case_id"]] = r
    return done


class Progress:
    def __init__(self, total, done, quiet):
        self.total, self.done, self.quiet = total, done, quiet
        self.start_done, self.t0, self.last = done, time.monotonic(), 0.0

    def add(self, n):
        self.done += n
        now = time.monotonic()
        if self.quiet or (now - self.last < 0.2 and self.done < self.total):
            return
        self.last = now
        rate = (self.done - self.start_done) / max(now - self.t0, 1e-9)
        left = (self.total - self.done) / rate if rate > 0 else float("inf")
        width = 30
        fill = int(width * self.done / max(self.total, 1))
        print(
            f"\r[{'#' * fill}{'.' * (width - fill)}] {self.done}/{self.total} cases, {rate:.1f} cases/s, {left:.0f} s left   ",
            end="",
            file=sys.stderr,
            flush=True,
        )

    def close(self):
        if not self.quiet:
            print(file=sys.stderr)


def connect(o):
    """The Dask client of --scheduler (local: an embedded cluster)."""
    from dask.distributed import Client, LocalCluster

    if o.scheduler == "local":
        # Workers as threads of this process: the FMU's doStep and the native master release
        # the GIL, so two threads keep two cores busy without starting, importing and feeding
        # worker processes (a process cluster took 0.82 of the serial time on 2 cores, this one
        # 0.65). A cluster by address has its own worker processes.
        # The event loop that the workers' results pass through shares this process's two
        # cores with the workers, so its housekeeping is kept to what such a cluster uses:
        # - no worker profiler: without a dashboard nobody sees its samples, and taking them
        #   (every 10 ms) cost the loop 0.13 s of CPU in a 5 s run;
        # - its three servers' ticks (a check that the loop is not blocked, for a warning)
        #   every second, not every 20 ms, and the system monitor (the dashboard's CPU and
        #   network figures) every 10 s, not 0.5 s;
        # - the workers' memory (pause and spill) checked every second, not every 0.1 s: a
        #   worker holds a few chunks' rows.
        # Idle, the loop then used 0.03 s of CPU in 5 s, not 0.17 s.
        import dask

        with dask.config.set(
            {
                "distributed.worker.profile.enabled": False,
                "distributed.admin.tick.interval": "1s",
                "distributed.admin.system-monitor.interval": "10s",
                "distributed.worker.memory.monitor-interval": "1s",
            }
        ):
            cluster = LocalCluster(n_workers=o.workers, threads_per_worker=1, processes=False, dashboard_address=None, silence_logs=40)
        return Client(cluster), cluster
    timeout = o.connect_timeout
    try:
        return Client(o.scheduler, timeout=f"{timeout}s"), None
    except (OSError, TimeoutError) as e:
        raise Refused(
            f"cannot reach the Dask scheduler at {o.scheduler} within {timeout:g} s ({e}); start one with "
            f"`target/venv/bin/dask scheduler` and workers with `target/venv/bin/dask worker {o.scheduler}`"
        ) from e


def _import_plotting():
    """Imports matplotlib (Agg) and pyplot: about 0.6 s, done while the cases run."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot  # noqa: F401


class _Beside:
    """`fn(*args)` in a thread beside the caller; `result()` waits for it and returns its value
    or raises its error; `taken`: whether the caller has asked for it."""

    def __init__(self, fn, *args):
        self._out = None
        self._err = None
        self.taken = False

        def body():
            try:
                self._out = fn(*args)
            except BaseException as e:  # handed to the caller in result()
                self._err = e

        self._thread = threading.Thread(target=body, name=f"beside-{fn.__name__}", daemon=True)
        self._thread.start()

    def ready(self):
        """Whether `fn` has returned (or raised)."""
        return not self._thread.is_alive()

    def result(self):
        self.taken = True
        self._thread.join()
        if self._err is not None:
            raise self._err
        return self._out


# Cases a turn of the head start takes: about 20 ms of work, so that the cluster, once up, waits
# little for the last turns to come back.
HEAD_PIECE = 4


class _InThread:
    """The head start's runner without a helper process: each piece at once, in this thread."""

    depth = 1

    def __init__(self):
        self._payload, self._done = None, []

    def load(self, payload):
        self._payload = payload

    def submit(self, piece):
        self._done.append(run_chunk(self._payload, piece))

    def next(self):
        return self._done.pop(0)

    def close(self):
        pass


class _Helper:
    """A copy of this process, forked while it has one Python thread, that runs the head start's
    pieces (`submit`, then `next` for their rows in order).

    Why a process: while the embedded cluster starts, this process imports dask, which holds the
    GIL for long stretches (module code, extension loading). A case run in a thread here needs
    the GIL between its FMU calls, so beside that import it took 13 ms instead of 5.3 (59 cases
    in the 0.77 s the import then took, itself slowed from 0.35 s). The helper has a GIL of its
    own. It is forked before anything of the run is loaded, while this process has one Python
    thread, so that no lock is held by a thread it lacks (numpy's OpenBLAS pool, a native one,
    is rebuilt in the child by OpenBLAS's own fork handler). Where it is not forked (Windows,
    macOS, a process with threads already), the head start runs in this thread (`_InThread`)."""

    depth = 2  # pieces in flight, so that the helper never waits for this thread's GIL

    def __init__(self, proc, conn):
        self._proc, self._conn = proc, conn

    @classmethod
    def fork(cls):
        """The helper, or None where it cannot be forked safely: Linux only (macOS's system
        libraries are not safe across a fork, and the FMUs have no binaries for it; Windows has
        no fork)."""
        if platform.system() != "Linux" or threading.active_count() > 1:
            return None
        import multiprocessing

        try:
            ctx = multiprocessing.get_context("fork")
            here, there = ctx.Pipe()
            proc = ctx.Process(target=_helper_main, args=(there,), name="timbertruck-head-start", daemon=True)
            proc.start()
        except (OSError, ValueError):
            return None
        there.close()
        return cls(proc, here)

    def load(self, payload):
        """The run's FMUs (once, before the first piece)."""
        self._conn.send(payload)

    def submit(self, piece):
        self._conn.send(piece)

    def next(self):
        """The rows of the oldest piece submitted; raises `_HelperLost` if the helper failed."""
        try:
            kind, value = self._conn.recv()
        except (EOFError, OSError) as e:
            raise _HelperLost(f"the head start's process ended ({e!r})") from None
        if kind != "rows":
            raise _HelperLost(value)
        return value

    def close(self):
        if self._conn.closed:
            return
        try:
            self._conn.send(None)
        except OSError:
            pass
        self._conn.close()
        self._proc.join(timeout=5)
        if self._proc.is_alive():
            self._proc.kill()
            self._proc.join()


class _HelperLost(RuntimeError):
    """The helper process failed; its pieces go to the cluster (which reports a real error)."""


def _helper_main(conn):
    """The helper's loop: the payload, then pieces until None (or the parent's end)."""
    import signal
    import traceback

    # Ctrl-C is the parent's to handle: the helper ends when the parent closes the pipe.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    payload = None
    while True:
        try:
            msg = conn.recv()
        except (EOFError, OSError):
            return
        if msg is None:
            return
        if isinstance(msg, dict):
            payload = msg
            continue
        try:
            conn.send(("rows", run_chunk(payload, msg)))
        except BaseException:  # reported to the parent, which hands the piece to the cluster
            conn.send(("error", traceback.format_exc()))
            return


def _head_start(starting, runner, parts, take):
    """While the embedded cluster starts (dask's import, its scheduler and workers: about 0.35 s,
    the time of some 65 cases), `runner` (a `_Helper`, or `_InThread`) runs cases from the front
    of the run, HEAD_PIECE at a time, and `take`s their rows; at most a quarter of the run's
    cases, so that the cluster runs the rest whatever its start costs. Returns the chunks left
    for the cluster (the first one shortened by the cases taken from it); a piece the helper
    lost goes back to the front of them."""
    left = sum(len(p) for p in parts) // 4
    rest = list(parts)
    flying, up = [], False
    while True:
        while not up and len(flying) < runner.depth and rest and left > 0:
            if starting.ready():
                up = True
                break
            piece = rest[0][: min(HEAD_PIECE, left)]
            runner.submit(piece)
            flying.append(piece)
            left -= len(piece)
            rest[0] = rest[0][len(piece) :]
            if not rest[0]:
                rest.pop(0)
        if not flying:
            return rest
        try:
            rows = runner.next()
        except _HelperLost:
            return flying + rest
        flying.pop(0)
        take(rows)


# How many times a run scatters its payload again after losing it (see `run_on`).
RESCATTERS = 5


def run_on(client, payload, parts, take):
    """Runs the chunks `parts` on the cluster of `client` and `take`s their rows as they arrive.

    The payload (the FMUs' bytes) is scattered to every worker once. A chunk whose worker dies
    is run again elsewhere (`retries`), but a scattered value has no task to recompute it from:
    when the scheduler loses it with a worker, every chunk still waiting for it is cancelled
    (dask/distributed#3149, "scatter resiliency to node death"). Such chunks are submitted
    again on the payload scattered afresh, at most `RESCATTERS` times a run."""
    from concurrent.futures import CancelledError

    from dask.distributed import as_completed

    def scatter():
        # a fresh key each time: the lost one may linger in the scheduler's state
        return client.scatter(payload, broadcast=True, hash=False)

    data, lost = scatter(), 0
    waiting = {}

    def submit(part):
        fut = client.submit(run_chunk, data, part, pure=False, retries=3)
        waiting[fut] = (part, data)
        return fut

    done = as_completed([submit(part) for part in parts])
    for fut in done:
        part, on = waiting.pop(fut)
        try:
            rows = fut.result()
        except CancelledError:
            if on is data:
                # the first chunk to meet the loss scatters again; the others follow it
                lost += 1
                if lost > RESCATTERS:
                    raise
                data = scatter()
            done.add(submit(part))
            continue
        take(rows)


def run(options):
    """Runs the plan of `options` (as `parse` returns them); returns the rows of cases.csv."""
    local = getattr(options, "scheduler", "serial") == "local"
    # The head start's helper is forked first, while this process has one thread (see _Helper).
    helper = _Helper.fork() if local else None
    if not getattr(options, "no_plots", False):
        # The plots' imports beside the simulation (the FMU's doStep releases the GIL;
        # report.plot's own import then finds them done): serially on the idle core; beside a
        # local cluster's two workers they take 0.6 s of CPU, half of that in wall time, where
        # after the run they would take all of it.
        threading.Thread(target=_import_plotting, name="import-matplotlib", daemon=True).start()
    # The embedded cluster starts (dask's import and its scheduler and workers, about 0.35 s
    # alone) while the run is prepared: the approach times load the FMU, the payload reads and
    # hashes it. A cluster by address is reached when the run has cases for it.
    starting = _Beside(connect, options) if local else None
    try:
        return _run(options, starting, helper)
    finally:
        if helper is not None:
            helper.close()
        if starting is not None and not starting.taken:
            # Started but not used (nothing to run, or a refusal): closed again.
            try:
                client, cluster = starting.result()
                client.close()
                cluster.close()
            except Exception:  # it failed to start: nothing to close
                pass


def _run(options, starting, helper=None):
    """`run`'s body; `starting`: the embedded cluster being started, if any; `helper`: the
    process that runs its head start, if any."""
    approach = approach_times(options.fmu, options.load_list)
    o = Plan.of(options, next(iter(approach.values()))[1])
    approach = {k: a for k, (a, _) in approach.items()}
    out = pathlib.Path(o.out)
    out.mkdir(parents=True, exist_ok=True)
    signature = o.signature()
    signature["fmu_sha"] = hashlib.sha256(pathlib.Path(o.fmu).read_bytes()).hexdigest()
    if any(s > 0 for s in o.span_list):
        signature["bridge_fmu_sha"] = hashlib.sha256(pathlib.Path(o.bridge_fmu).read_bytes()).hexdigest()
    if o.bridge_modes:
        signature["bridge_modes_sha"] = hashlib.sha256(pathlib.Path(o.bridge_modes).read_bytes()).hexdigest()
    sig_path = out / "run.json"
    csv_path = out / "cases.csv"
    if sig_path.is_file() and csv_path.is_file():
        old = json.loads(sig_path.read_text())
        if old != signature:
            diff = ", ".join(k for k in signature if old.get(k) != signature[k])
            raise Refused(f"{out} holds a run with other {diff}: give another --out (or delete it) to start afresh")
    sig_path.write_text(json.dumps(signature, indent=1) + "\n")
    cases = make_cases(o, approach, vbi.axle_offsets(o.fmu)[3])
    names = columns(o.effects)
    done = read_done(csv_path, names)
    todo = [c for c in cases if c.case_id not in done]
    prog = Progress(len(cases), len(cases) - len(todo), o.quiet)
    t0 = time.perf_counter()
    fresh = not csv_path.is_file() or not done
    with open(csv_path, "w" if fresh else "a", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=names, lineterminator="\n")
        if fresh:
            w.writeheader()
        elif not csv_path.read_text().endswith("\n"):
            fh.write("\n")

        def take(rows):
            for r in rows:
                if r["case_id"] not in done:
                    done[r["case_id"]] = r
                    w.writerow(r)
            fh.flush()
            prog.add(len(rows))

        if todo:
            payload = _payload(o)
            parts = chunks(todo)
            if o.scheduler == "serial":
                for part in parts:
                    take(run_chunk(payload, part))
            else:
                if starting is not None:
                    runner = helper or _InThread()
                    runner.load(payload)
                    parts = _head_start(starting, runner, parts, take)
                    runner.close()  # its work is done: its memory back before the cluster's
                client, cluster = starting.result() if starting else connect(o)
                try:
                    if cluster is None:
                        # A cluster's workers need not have this package: they get it as a
                        # zip. The embedded cluster's workers are this process.
                        with tempfile.TemporaryDirectory() as ztmp:
                            client.upload_file(_package_zip(pathlib.Path(ztmp)))
                    run_on(client, payload, parts, take)
                finally:
                    client.close()
                    if cluster is not None:
                        cluster.close()
    prog.close()
    wall = time.perf_counter() - t0
    # In case order: the same text whatever the engine and the interruptions.
    ordered = [done[c.case_id] for c in cases]
    tmp = csv_path.with_suffix(".tmp")
    with open(tmp, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=names, lineterminator="\n")
        w.writeheader()
        w.writerows(ordered)
    os.replace(tmp, csv_path)
    stats = statistics(ordered)
    write_statistics(out / "statistics.csv", stats)
    figures = [] if o.no_plots else plot(out, ordered, stats, o.master, by_modes=bool(o.bridge_modes))
    write_report(out / "report.html", o, stats, figures, len(todo), wall, approach)
    print(f"{len(cases)} cases ({len(todo)} run now in {wall:.1f} s): {csv_path}, {out / 'statistics.csv'}, {out / 'report.html'}")
    return ordered
