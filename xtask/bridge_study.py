"""`cargo xtask bridge`: TimberTruck crossing a bridge FMU (by default the project's own
Bridge.fmu), coupled by the native master (`cargo xtask couple`, iterated Gauss-Seidel by
default; `--engine python` runs the Python master of tests/python/coupling.py instead), for the
report's load cases and speeds, with the lift-off tyre and the linear one; the bridge's
midspan dynamic amplification (DAF).

Usage: bridge_study.py --fmu TimberTruck.fmu --bridge-fmu Bridge.fmu --out DIR [options]
"""

import argparse
import csv
import math
import os
import pathlib
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "python"))

import numpy as np  # noqa: E402
from fmpy import extract, read_model_description  # noqa: E402

import coupling as cp  # noqa: E402

LOADS = {"full": 1.0, "half": 0.5, "none": 0.0}
DECKS = {"smooth": 0, "joint": 2, "bump": 1}


def parse(argv):
    d = cp.Beam()
    a = argparse.ArgumentParser(prog="cargo xtask bridge", description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    a.add_argument("--fmu", required=True, help="TimberTruck.fmu")
    a.add_argument("--bridge-fmu", help="the bridge FMU: ours (target/fmu/Bridge.fmu, passed by cargo xtask bridge) or any "
                                        "with its variable names; 'fixture': tests/bridge/Bridge.py built with pythonfmu into OUT")
    a.add_argument("--engine", default="native", choices=["native", "python"],
                   help="coupling master: native (cargo xtask couple, default) or python (tests/python/coupling.py)")
    a.add_argument("--xtask", help="the xtask binary that runs the native master (passed by cargo xtask bridge)")
    a.add_argument("--out", default="bridge-output", help="output folder (default bridge-output)")
    a.add_argument("--loads", default="full,half,none", help="full,half,none or load fractions in [0, 1]")
    a.add_argument("--speeds", default="5,10,15,20,25", help="m/s, > 0 (default 5,10,15,20,25)")
    a.add_argument("--decks", default="smooth,joint,bump",
                   help="smooth: level deck; joint: the report's 30 mm expansion-joint step at the entrance; "
                        "bump: the report's 100 mm half-sine speed bump on the approach, ending at the entrance")
    a.add_argument("--liftoff", default="both", choices=["off", "on", "both"], help="tyre model (default both)")
    a.add_argument("--step", type=float, default=1e-3, help="communication step, s (default 0.001)")
    a.add_argument("--scheme", default="iterated", choices=cp.SCHEMES, help="coupling scheme (default iterated)")
    a.add_argument("--span", type=float, default=d.L, help=f"m (default {d.L}, the report's bridge)")
    a.add_argument("--EI", type=float, default=d.EI, help=f"N·m² of the beam carrying one wheel line (default {d.EI:g})")
    a.add_argument("--mu", type=float, default=d.mu, help=f"kg/m of that beam (default {d.mu:g})")
    a.add_argument("--zeta", type=float, default=d.zeta, help=f"modal damping ratio (default {d.zeta})")
    a.add_argument("--modes", type=int, default=d.modes, help=f"beam modes (default {d.modes})")
    a.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="parallel processes (default: the CPU count)")
    a.add_argument("--no-plots", action="store_true", help="skip the matplotlib figures")
    o = a.parse_args(argv)

    def fail(msg):
        a.error(msg)

    loads = []
    for s in o.loads.split(","):
        if s in LOADS:
            loads.append((s, LOADS[s]))
        else:
            try:
                f = float(s)
            except ValueError:
                fail(f"--loads: '{s}' is neither full, half, none nor a number")
            if not 0.0 <= f <= 1.0:
                fail(f"--loads: '{s}' is outside [0, 1]")
            loads.append((s, f))
    speeds = []
    for s in o.speeds.split(","):
        try:
            v = float(s)
        except ValueError:
            fail(f"--speeds: '{s}' is not a number (m/s)")
        if not (v > 0 and math.isfinite(v)):
            fail(f"--speeds: '{s}' must be > 0 m/s")
        speeds.append(v)
    decks = o.decks.split(",")
    for s in decks:
        if s not in DECKS:
            fail(f"--decks: '{s}' is not one of {', '.join(DECKS)}")
    for name in ("step", "span", "EI", "mu"):
        v = getattr(o, name)
        if not (v > 0 and math.isfinite(v)):
            fail(f"--{name}: {v} must be > 0")
    if not 0.0 <= o.zeta < 1.0:
        fail(f"--zeta: {o.zeta} must be in [0, 1)")
    if o.modes < 1:
        fail(f"--modes: {o.modes} must be at least 1")
    if o.jobs < 1:
        fail(f"--jobs: {o.jobs} must be at least 1")
    o.loads, o.speeds, o.decks = loads, speeds, decks
    o.tyres = {"off": [False], "on": [True], "both": [False, True]}[o.liftoff]
    return o


def trafikverket_daf(v, L):
    """Trafikverket's dynamic amplification (report eq. 1), v in m/s, L the determinant length:
    (180 + 8·(v_kmh − 10)) / (20 + L) per cent."""
    return (180.0 + 8.0 * (v * 3.6 - 10.0)) / (20.0 + L) / 100.0


def deck_truck(beam, load, v, deck, liftoff):
    """The truck of a case: the joint's step at the entrance, the bump ending there."""
    return cp.Truck(Vx=v, load_fraction=load, tyre_liftoff=liftoff, road_profile=DECKS[deck], step_x=beam.x0,
                    bump_x=beam.x0 - 0.5, bump_width=0.5)


def run_case(truck_fmu, bridge_fmu, beam, load, v, deck, liftoff, h, scheme):
    return summarize(cp.cosimulate(truck_fmu, bridge_fmu, beam, deck_truck(beam, load, v, deck, liftoff), h, scheme), beam, h)


def summarize(r, beam, h):
    """The figures of one coupled run."""
    on = (r.x >= beam.x0) & (r.x <= beam.x0 + beam.L)
    off_deck = np.sum(~r.contact & on, axis=0) * h
    return {
        "max_dynamic_mm": 1e3 * float(np.max(r.w_mid)),
        "max_static_mm": 1e3 * float(np.max(cp.static_midspan_history(r, beam))),
        "daf": cp.daf(r, beam),
        "max_force_on_span_kN": [1e-3 * float(np.max(np.where(on[:, i], r.F[:, i], 0.0))) for i in range(4)],
        "time_off_deck_ms": [1e3 * float(x) for x in off_deck],
        "iterations": max(r.iterations, default=1),
    }


_FMUS = {}


def _load(fmu, bridge_fmu):
    """Per process: both FMUs extracted once."""
    _FMUS["truck"] = (read_model_description(fmu), extract(fmu))
    _FMUS["bridge"] = (read_model_description(bridge_fmu), extract(bridge_fmu))


def _case(args):
    beam, (ln, lf, v, d, lo), h, scheme = args
    r = run_case(_FMUS["truck"], _FMUS["bridge"], beam, lf, v, d, lo, h, scheme)
    return dict(load=ln, load_fraction=lf, speed=v, deck=d, tyre="lift-off" if lo else "linear", **r)


def native(o, beam, cases, out):
    """All cases in one run of the native master; the histories back as coupling.Result."""
    import subprocess
    import tempfile
    lines = []
    for k, (ln, lf, v, d, lo) in enumerate(cases):
        t = deck_truck(beam, lf, v, d, lo)
        tv = " ".join(f"{name}={float(x)}" for name, x in t.values().items())
        bv = f"L={beam.L} EI={beam.EI} mu={beam.mu} zeta={beam.zeta} x0={beam.x0} n_modes={beam.modes}"
        lines.append(f"c{k:04d} | {tv} | {bv} | h={o.step} t_end={cp.passage_time(beam, t)} scheme={o.scheme}")
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        (tmp / "cases.txt").write_text("\n".join(lines) + "\n")
        r = subprocess.run([o.xtask, "couple", "--cases", str(tmp / "cases.txt"), "--truck-fmu", o.fmu, "--bridge-fmu",
                            o.bridge_fmu, "--out", str(tmp / "h"), "--jobs", str(o.jobs)], stdout=subprocess.PIPE)
        if r.returncode != 0:
            sys.exit(f"the native master failed ({r.returncode})")
        rows = []
        for k, (ln, lf, v, d, lo) in enumerate(cases):
            res = cp.history_result(cp.read_history(tmp / "h" / f"c{k:04d}.bin"))
            rows.append(dict(load=ln, load_fraction=lf, speed=v, deck=d, tyre="lift-off" if lo else "linear",
                             **summarize(res, beam, o.step)))
    return rows


def main(argv=None):
    o = parse(sys.argv[1:] if argv is None else argv)
    out = pathlib.Path(o.out)
    out.mkdir(parents=True, exist_ok=True)
    if o.bridge_fmu in (None, "fixture"):
        o.bridge_fmu = cp.build_bridge(out)
    beam = cp.Beam(L=o.span, EI=o.EI, mu=o.mu, zeta=o.zeta, modes=o.modes)
    cases = [(ln, lf, v, d, lo) for d in o.decks for ln, lf in o.loads for v in o.speeds for lo in o.tyres]
    work = [(beam, c, o.step, o.scheme) for c in cases]
    t0 = time.time()
    if o.engine == "native":
        if not o.xtask:
            sys.exit("--engine native needs --xtask (cargo xtask bridge passes it)")
        rows = native(o, beam, cases, out)
    elif o.jobs > 1 and len(cases) > 1:
        import multiprocessing
        with multiprocessing.get_context("spawn").Pool(min(o.jobs, len(cases)), _load, (o.fmu, o.bridge_fmu)) as pool:
            rows = []
            for k, r in enumerate(pool.imap(_case, work), 1):
                rows.append(r)
                progress(k, len(cases), r)
    else:
        _load(o.fmu, o.bridge_fmu)
        rows = []
        for k, w in enumerate(work, 1):
            rows.append(_case(w))
            progress(k, len(cases), rows[-1])
    print(f"\n{len(cases)} coupled runs in {time.time() - t0:.2f} s ({o.engine} master)", file=sys.stderr)
    write_csv(out / "daf.csv", rows)
    write_report(out / "daf.md", rows, beam, o)
    # the same system as an SSP archive, to open in OMSimulator, libcosim or fmpy
    cp.build_ssp(o.fmu, o.bridge_fmu, out / "TruckOnBridge.ssp")
    if not o.no_plots:
        plot(out, rows, o)
    print(f"wrote {out / 'daf.md'}, {out / 'daf.csv'} and {out / 'TruckOnBridge.ssp'}")
    return rows


def progress(k, n, r):
    print(f"\r[{k}/{n}] {r['deck']} deck, {r['load']} load, {r['speed']:g} m/s, {r['tyre']}: DAF {r['daf']:.4f}     ",
          end="", file=sys.stderr, flush=True)


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["deck", "load", "load_fraction", "speed_m_s", "tyre", "max_dynamic_midspan_mm", "max_static_midspan_mm",
                    "daf", *[f"max_F{i}_on_span_kN" for i in range(1, 5)], *[f"off_deck_{i}_ms" for i in range(1, 5)],
                    "max_iterations"])
        for r in rows:
            w.writerow([r["deck"], r["load"], r["load_fraction"], r["speed"], r["tyre"], f"{r['max_dynamic_mm']:.6f}",
                        f"{r['max_static_mm']:.6f}", f"{r['daf']:.6f}", *[f"{x:.4f}" for x in r["max_force_on_span_kN"]],
                        *[f"{x:.1f}" for x in r["time_off_deck_ms"]], r["iterations"]])


def write_report(path, rows, beam, o):
    lines = [
        "# TimberTruck on a bridge: midspan dynamic amplification",
        "",
        f"Bridge: simply supported Euler-Bernoulli beam, span {beam.L:g} m, EI {beam.EI:.4g} N·m², "
        f"{beam.mu:g} kg/m, modal damping {beam.zeta:g}, {beam.modes} modes, first frequency {beam.f1():.2f} Hz. "
        "It carries one wheel line (half of the deck), the truck's half-vehicle forces unscaled.",
        f"Coupling: {o.scheme} scheme, communication step {o.step * 1e3:g} ms. "
        "DAF = largest dynamic midspan deflection / largest static one (the static axle loads at the same "
        "positions, closed-form beam deflection).",
        "Decks: smooth = level; joint = the report's 30 mm expansion-joint step at the bridge entrance; "
        "bump = the report's 100 mm × 0.5 m half-sine speed bump on the approach, ending at the entrance.",
        "",
    ]
    for d in o.decks:
        lines += [f"## {d} deck", "", "| load | " + " | ".join(f"{v:g} m/s" for v in o.speeds) + " |",
                  "|---|" + "---|" * len(o.speeds)]
        for ln, _ in o.loads:
            for tyre in (["linear", "lift-off"] if len(o.tyres) == 2 else ["lift-off" if o.tyres[0] else "linear"]):
                cells = []
                for v in o.speeds:
                    r = next(x for x in rows if x["deck"] == d and x["load"] == ln and x["speed"] == v and x["tyre"] == tyre)
                    off = max(r["time_off_deck_ms"])
                    cells.append(f"{r['daf']:.4f}" + (f" (off {off:.0f} ms)" if off > 0 else ""))
                lines.append(f"| {ln}, {tyre} | " + " | ".join(cells) + " |")
        lines += ["", "Trafikverket's dynamic amplification for comparison (report eq. 1 with L = the span): "
                  + ", ".join(f"{v:g} m/s: {1 + trafikverket_daf(v, beam.L):.3f}" for v in o.speeds), ""]
    lines += ["\"off N ms\": the most time any axle group spent without contact while on the span (lift-off tyre).", ""]
    path.write_text("\n".join(lines))


def plot(out, rows, o):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    for d in o.decks:
        fig, ax = plt.subplots(figsize=(6, 4))
        for ln, _ in o.loads:
            for tyre, style in (("linear", "--"), ("lift-off", "-")):
                pts = [(r["speed"], r["daf"]) for r in rows if r["deck"] == d and r["load"] == ln and r["tyre"] == tyre]
                if pts:
                    ax.plot(*zip(*pts), style, marker="o", label=f"{ln}, {tyre}")
        ax.set_xlabel("speed, m/s")
        ax.set_ylabel("midspan DAF")
        ax.set_title(f"{d} deck")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(out / f"daf_{d}.png", dpi=120)
        plt.close(fig)


if __name__ == "__main__":
    main()
