"""`cargo xtask montecarlo --bench`: the road-only Monte Carlo's throughput against the FMU's
own stepping time, serially and on a 2-worker local cluster."""

from __future__ import annotations

import argparse
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time

from .. import vbi
from .cases import approach_times, make_cases
from .plan import parse
from .worker import _set_up


def bench(argv):
    """`cargo xtask montecarlo --bench`: road-only 30 s cases (classes A–C × 50/70/90 km/h ×
    loads 0/0.5/1 × 12 realisations = 324 cases) serial and on a local cluster of 2 workers,
    each as a fresh process (start-up included), against the floor measured in the same run:
    the FMU's own fmi2DoStep time for the same cases."""
    a = argparse.ArgumentParser(prog="timbertruck montecarlo --bench")
    a.add_argument("--bench", action="store_true")
    a.add_argument("--fmu", required=True)
    a.add_argument("--bridge-fmu")
    a.add_argument("--master")
    a.add_argument("--realisations", type=int, default=12)
    o = a.parse_args(argv)
    grid = [
        "--classes",
        "A,B,C",
        "--speeds",
        "13.89,19.44,25",
        "--loads",
        "0,0.5,1",
        "--realisations",
        str(o.realisations),
        "--spans",
        "0",
        "--duration",
        "30",
        "--no-plots",
        "--quiet",
    ]
    n = 27 * o.realisations
    # Floor: the doStep calls alone, in this process.
    opts = parse(["--fmu", o.fmu] + grid)
    approach = approach_times(o.fmu, opts.load_list)
    opts.iso_dx = next(iter(approach.values()))[1]
    approach = {k: a for k, (a, _) in approach.items()}
    cases = make_cases(opts, approach, vbi.axle_offsets(o.fmu)[3])
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(o.fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    d = extract(o.fmu)
    f = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="floor")
    f.instantiate()
    floor = 0.0
    for c in cases:
        t_end = _set_up(f, vr, c)
        t0 = time.perf_counter()
        f.doStep(currentCommunicationPoint=0.0, communicationStepSize=t_end)
        floor += time.perf_counter() - t0
        f.terminate()
        f.reset()
    f.freeInstance()
    shutil.rmtree(d, ignore_errors=True)
    walls, starts = {}, {}
    one = [
        "--classes",
        "A",
        "--speeds",
        "20",
        "--loads",
        "1",
        "--realisations",
        "1",
        "--spans",
        "0",
        "--duration",
        "0.01",
        "--no-plots",
        "--quiet",
    ]
    with tempfile.TemporaryDirectory() as tmp:
        for name, sched in (("serial", ["--scheduler", "serial"]), ("local", ["--scheduler", "local", "--workers", "2"])):
            for what, g, into in (("start", one, starts), ("grid", grid, walls)):
                out = pathlib.Path(tmp) / f"{name}-{what}"
                t0 = time.perf_counter()
                subprocess.run(
                    [sys.executable, "-m", "timbertruck.montecarlo", "--fmu", o.fmu, "--out", str(out)] + g + sched,
                    check=True,
                    stdout=subprocess.DEVNULL,
                )
                into[name] = time.perf_counter() - t0
    per_case = floor / n
    print(
        f"road-only Monte Carlo, {n} cases of 30 s (+ approach {', '.join(f'{v:g} s' for v in approach.values())}), linear tyre, ISO road nodes 20 mm:"
    )
    print(f"  floor: the FMU's fmi2DoStep alone {per_case * 1e3:.2f} ms per case = {1 / per_case:.0f} cases/s")
    s = walls["serial"]
    print(
        f"  serial, a fresh process: {s:.2f} s = {n / s:.0f} cases/s = {s / floor:.2f}× the floor "
        f"(start-up, a 1-case run: {starts['serial']:.2f} s)"
    )
    l2 = walls["local"]
    work_s, work_l = s - starts["serial"], l2 - starts["local"]
    print(
        f"  local cluster, 2 workers, a fresh process: {l2:.2f} s = {n / l2:.0f} cases/s; start-up (a 1-case run) {starts['local']:.2f} s"
    )
    print(
        f"  parallel efficiency (serial time / (2 × cluster time)): {s / (2 * l2) * 100:.0f} % with start-up, "
        f"{work_s / (2 * work_l) * 100:.0f} % without"
    )
    print(
        f"  a 100,000-case road-only study: {1e5 * work_s / n / 3600:.2f} core-hours, e.g. {1e5 * work_s / n / 64 / 60:.1f} min on 64 workers"
    )
