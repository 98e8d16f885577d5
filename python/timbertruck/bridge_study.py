"""`timbertruck bridge`: TimberTruck crossing a bridge FMU (by default the project's own
Bridge.fmu), coupled by the native master (`timbertruck couple`, iterated Gauss-Seidel by
default), for the report's load cases and speeds, with the lift-off tyre and the linear one;
the bridge's midspan dynamic amplification (DAF).

Usage: timbertruck-bridge --fmu TimberTruck.fmu --bridge-fmu Bridge.fmu --out DIR [options]
"""

import csv
import math
import os
import pathlib
import sys
import time

import numpy as np
from fmpy import read_model_description

from . import _cli, extras, vbi

LOADS = {"full": 1.0, "half": 0.5, "none": 0.0}
S1 = S4 = None  # set by parse() from the truck FMU
DECKS = {"smooth": 0, "joint": 2, "bump": 1}


def parse(argv):
    a = _cli.parser("timbertruck bridge", __doc__)
    _cli.add_inputs(
        a,
        "TimberTruck.fmu",
        "the bridge FMU: ours (Bridge.fmu) or any with its variable names",
        "the `timbertruck` command, the native master (default: the one on PATH)",
    )
    a.add_argument("--out", default="bridge-output", help="output folder (default bridge-output)")
    a.add_argument("--loads", default="full,half,none", help="full,half,none or load fractions in [0, 1]")
    a.add_argument("--speeds", default="5,10,15,20,25", help="m/s, > 0 (default 5,10,15,20,25)")
    a.add_argument(
        "--decks",
        default="smooth,joint,bump",
        help="smooth: level deck; joint: the report's 30 mm expansion-joint step at the entrance; "
        "bump: the report's 100 mm half-sine speed bump on the approach, ending at the entrance",
    )
    a.add_argument("--liftoff", default="both", choices=["off", "on", "both"], help="tyre model (default both)")
    a.add_argument("--step", type=float, default=1e-3, help="communication step, s (default 0.001)")
    a.add_argument("--scheme", default="iterated", choices=vbi.SCHEMES, help="coupling scheme (default iterated)")
    a.add_argument("--span", type=float, help="m (default: the bridge FMU's, for ours the report's 10 m bridge)")
    a.add_argument("--EI", type=float, help="N·m² of the beam carrying one wheel line (default: the bridge FMU's)")
    a.add_argument("--mu", type=float, help="kg/m of that beam (default: the bridge FMU's)")
    a.add_argument("--zeta", type=float, help="modal damping ratio (default: the bridge FMU's)")
    a.add_argument("--modes", type=int, help="beam modes (default: the bridge FMU's)")
    a.add_argument(
        "--bridge-modes",
        metavar="FILE",
        help="your bridge by its modes (the JSON of `timbertruck modes` or any FE program) instead of the beam, on our Bridge.fmu",
    )
    a.add_argument(
        "--section",
        type=float,
        metavar="X",
        help="where the deflections and the DAF are taken, m along x_m (default: the middle of the bridge)",
    )
    a.add_argument(
        "--determinant-length",
        type=float,
        metavar="L",
        help="m, the L of Trafikverket's eq. 1 in the report's comparison (default: the span; for a bridge by "
        "modes its path length, which is no determinant length of a continuous bridge: give yours)",
    )
    a.add_argument(
        "--envelope",
        type=int,
        nargs="?",
        const=7,
        metavar="N",
        help="the envelope of the bending moment along the span: on the beam the moment at N sections k·L/(N+1) "
        "(1 to 8, default 7) instead of its M, V and reactions; on a bridge by modes the file's moment effects "
        "that give at_m (N is not used); writes envelope.csv and envelope.png",
    )
    a.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="parallel processes (default: the CPU count)")
    a.add_argument("--trucks", type=int, default=1, help="trucks in a convoy, all at one speed (default 1; up to 8)")
    a.add_argument(
        "--headways", default="30", help="convoy headways, m, front axle to front axle (default 30; at least the truck's length, 21.7 m)"
    )
    a.add_argument(
        "--platoon",
        action="store_true",
        help="the platoon study instead: 2 trucks, gaps 5-50 m, 5-25 m/s, full and no load, 10 m and 30 m spans",
    )
    a.add_argument("--no-plots", action="store_true", help="skip the matplotlib figures")
    o = a.parse_args(argv)

    def fail(msg):
        a.error(msg)

    # The truck's axle offsets from its own description; a follower's front (s1 ahead of its
    # front axle) stays behind the leader's last axle group.
    global S1, S4
    _cli.check_inputs(a, o, need_bridge=True, need_master=True)
    if not o.no_plots:
        extras.require("matplotlib", "plots", "The figures (--no-plots skips them)", exit_code=2)
    d = vbi.Beam.from_fmu(o.bridge_fmu)
    for name, field in (("span", "L"), ("EI", "EI"), ("mu", "mu"), ("zeta", "zeta"), ("modes", "modes")):
        if getattr(o, name) is None:
            setattr(o, name, getattr(d, field))
    offsets = vbi.axle_offsets(o.fmu)
    S1, S4 = offsets[0], offsets[3]
    min_headway = S4 + S1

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
    if o.bridge_modes and not pathlib.Path(o.bridge_modes).is_file():
        fail(f"--bridge-modes {o.bridge_modes}: no such file")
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
    if o.envelope is not None and not 1 <= o.envelope <= vbi.MAX_EFFECTS:
        fail(f"--envelope {o.envelope}: 1 to {vbi.MAX_EFFECTS} sections (Bridge.fmu's effect1..effect{vbi.MAX_EFFECTS})")
    if o.determinant_length is not None and not (o.determinant_length > 0 and math.isfinite(o.determinant_length)):
        fail(f"--determinant-length: {o.determinant_length} must be > 0 m")
    if not 1 <= o.trucks <= 8:
        fail(f"--trucks: {o.trucks} must be 1 to 8 (the bridge FMU carries 32 loads)")
    headways = []
    for h in o.headways.split(","):
        try:
            hw = float(h)
        except ValueError:
            fail(f"--headways: '{h}' is not a number (m)")
        if not (math.isfinite(hw) and hw >= min_headway):
            fail(f"--headways: {h} m is shorter than a truck ({min_headway:.3f} m, front axle to front axle)")
        headways.append(hw)
    names = {v.name for v in read_model_description(o.bridge_fmu).modelVariables}
    o.bridge_has_n_modes = "n_modes" in names
    if o.envelope is not None and not o.bridge_modes and "sections" not in names:
        fail(f"--envelope on a beam needs a bridge FMU with the parameter sections (ours: Bridge.fmu); {o.bridge_fmu} has not")
    o.headways = headways if o.trucks > 1 else [0.0]
    o.loads, o.speeds, o.decks = loads, speeds, decks
    o.tyres = {"off": [False], "on": [True], "both": [False, True]}[o.liftoff]
    return o


def deck_truck(beam, load, v, deck, liftoff):
    """The truck of a case: the joint's step at the entrance, the bump ending there."""
    return vbi.Truck(
        Vx=v, load_fraction=load, tyre_liftoff=liftoff, road_profile=DECKS[deck], step_x=beam.x0, bump_x=beam.x0 - 0.5, bump_width=0.5
    )


def summarize_convoy(results, stats, h):
    """The figures of one coupled run of several trucks: DAF against the static loads of all
    trucks passing at the same positions; forces and time off the deck, the worst truck."""
    each = [summarize(r, st, h) for r, st in zip(results, stats)]
    return {
        **each[0],
        "max_force_on_span_kN": [max(e["max_force_on_span_kN"][i] for e in each) for i in range(4)],
        "time_off_deck_ms": [max(e["time_off_deck_ms"][i] for e in each) for i in range(4)],
    }


def summarize(r, stats, h):
    """The figures of one coupled run: the midspan deflections and DAF (the static reference
    is the master's, of all trucks on the bridge), and per axle group the master's statistics
    while it is on the span (the FMU's definition of the time without contact)."""
    on = [stats.get(i) for i in range(1, 5)]
    dyn, stat = vbi.section(r)
    return {
        "max_dynamic_mm": 1e3 * float(np.max(dyn)),
        "max_static_mm": 1e3 * float(np.max(stat)),
        "daf": vbi.daf(r),
        # per load effect: (dynamic extreme, static extreme, DAF), and the histories' extremes
        "effects": vbi.effect_figures(r),
        "effect_range": {n: (float(np.max(d)), float(np.max(st)), float(np.min(d)), float(np.min(st))) for n, (d, st) in r.effects.items()},
        "max_force_on_span_kN": [1e-3 * s["F_max"] if s else 0.0 for s in on],
        "time_off_deck_ms": [1e3 * s["t_off"] if s else 0.0 for s in on],
        "iterations": max(r.iterations, default=1),
    }


def case_line(name, beam, trucks, h, scheme, s4):
    """One line of a `timbertruck couple` case file; trucks: [(Truck, x_start)]; s4: the
    truck's last axle group behind its front, m. The force statistics are taken on the span."""
    tv = " ; ".join(" ".join(f"{k}={float(x)}" for k, x in t.values().items()) + f" x_start={xs}" for t, xs in trucks)
    bv = beam.case_settings()
    t_end = vbi.passage_time(beam, trucks[0][0], s4) - trucks[-1][1] / trucks[0][0].Vx
    return f"{name} | {tv} | {bv} | h={h} t_end={t_end} scheme={scheme} stats_from={beam.x0} stats_to={beam.x0 + beam.L}"


def run_native(master, fmu, bridge_fmu, jobs, runs):
    """runs: [(name, beam, [(Truck, x_start)], h, scheme)] in one run of the native master;
    returns {name: ([Result per truck], [{axle: window statistics} per truck])}."""
    import subprocess
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        s4 = vbi.axle_offsets(fmu)[3]
        (tmp / "cases.txt").write_text("\n".join(case_line(*r, s4) for r in runs) + "\n")
        r = subprocess.run(
            [
                master,
                "couple",
                "--cases",
                str(tmp / "cases.txt"),
                "--truck-fmu",
                fmu,
                "--bridge-fmu",
                bridge_fmu,
                "--out",
                str(tmp / "h"),
                "--jobs",
                str(jobs),
            ],
            stdout=subprocess.PIPE,
        )
        if r.returncode != 0:
            sys.exit(f"the native master failed ({r.returncode})")
        out = {}
        for name, _, trucks, _, _ in runs:
            hist = vbi.read_history(tmp / "h" / f"{name}.bin")
            st = vbi.read_window_stats(tmp / "h" / f"{name}.stats.csv")
            out[name] = (
                [vbi.history_result(hist, k) for k in range(len(trucks))],
                [{i: st[(k + 1, i)] for i in range(1, 5)} for k in range(len(trucks))],
            )
        return out


def convoy(truck, n, headway):
    """n copies of `truck`, the k-th starting k·headway behind the first."""
    return [(truck, -k * headway) for k in range(n)]


def native(o, beam, cases, out):
    """All cases in one run of the native master."""
    runs = [
        (f"c{k:04d}", beam, convoy(deck_truck(beam, lf, v, d, lo), o.trucks, hw), o.step, o.scheme)
        for k, (ln, lf, v, d, lo, hw) in enumerate(cases)
    ]
    res = run_native(o.master, o.fmu, o.bridge_fmu, o.jobs, runs)
    rows = []
    for (name, *_), (ln, lf, v, d, lo, hw) in zip(runs, cases):
        rs, st = res[name]
        summary = summarize(rs[0], st[0], o.step) if len(rs) == 1 else summarize_convoy(rs, st, o.step)
        rows.append(
            dict(load=ln, load_fraction=lf, speed=v, deck=d, tyre="lift-off" if lo else "linear", trucks=len(rs), headway=hw, **summary)
        )
    return rows


def main(argv=None) -> int:
    """The command: the exit status (the console script's `sys.exit(main())`)."""
    run(parse(sys.argv[1:] if argv is None else argv))
    return 0


def run(o):
    """The study of parsed options; returns its rows (daf.csv's; the platoon's for --platoon)."""
    out = pathlib.Path(o.out)
    out.mkdir(parents=True, exist_ok=True)
    if o.bridge_modes:
        beam = vbi.Beam.from_modes(o.bridge_fmu, o.bridge_modes, section=o.section)
        if o.envelope is not None and not beam.envelope_sections():
            sys.exit(f"--envelope: {o.bridge_modes} has no moment effects with at_m (their sections along x_m)")
    else:
        beam = vbi.Beam(L=o.span, EI=o.EI, mu=o.mu, zeta=o.zeta, modes=o.modes, section=o.section, sections=o.envelope or 0)
    if o.platoon:
        return platoon(o, out, beam if o.bridge_modes else None)
    cases = [(ln, lf, v, d, lo, hw) for d in o.decks for ln, lf in o.loads for v in o.speeds for lo in o.tyres for hw in o.headways]
    t0 = time.time()
    rows = native(o, beam, cases, out)
    print(f"\n{len(cases)} coupled runs in {time.time() - t0:.2f} s (native master)", file=sys.stderr)
    write_csv(out / "daf.csv", rows, beam)
    envelope = write_envelope(out / "envelope.csv", rows, beam) if o.envelope is not None else None
    write_report(out / "daf.md", rows, beam, o, envelope)
    # the same system as an SSP archive, to open in OMSimulator, libcosim or fmpy
    # (a convoy: its first headway)
    if beam.modes_file:
        # (the SSP's parameter set has the beam's numbers only, not the modes file)
        print("no TruckOnBridge.ssp for a bridge by modes", file=sys.stderr)
    else:
        ssd = vbi.convoy_ssd(o.trucks, o.headways[0], beam, vbi.Truck(), S4, o.bridge_has_n_modes)
        vbi.build_ssp(o.fmu, o.bridge_fmu, out / "TruckOnBridge.ssp", ssd)
    if not o.no_plots:
        plot(out, rows, o)
        if envelope:
            plot_envelope(out, envelope, beam)
    print(f"wrote {out / 'daf.md'}, {out / 'daf.csv'}" + ("" if beam.modes_file else f" and {out / 'TruckOnBridge.ssp'}"))
    return rows


PLATOON = dict(
    spans=[10.0, 30.0], gaps=[5.0, 10.0, 20.0, 30.0, 40.0, 50.0], speeds=[5.0, 10.0, 15.0, 20.0, 25.0], loads=[("full", 1.0), ("none", 0.0)]
)


def platoon(o, out, by_modes=None):
    """Two trucks against one: where does a platoon govern the midspan deflection, by how much?
    Gap = from the leader's last axle group to the follower's front axle group (headway =
    gap + s4 − s1); smooth deck, linear tyre, iterated master. The bridges: the 10 m and
    30 m slabs, or `by_modes`, a bridge by modes (its deflection at its section)."""
    g = dict(PLATOON, spans=[by_modes.L]) if by_modes else PLATOON
    bridges = {L: by_modes if by_modes else vbi.slab_beam(L) for L in g["spans"]}
    runs, keys = [], []
    for L in g["spans"]:
        beam = bridges[L]
        for ln, lf in g["loads"]:
            for v in g["speeds"]:
                t = vbi.Truck(Vx=v, load_fraction=lf)
                runs.append((f"s{len(runs):04d}", beam, convoy(t, 1, 0.0), o.step, o.scheme))
                keys.append((L, ln, v, None))
                for gap in g["gaps"]:
                    runs.append((f"p{len(runs):04d}", beam, convoy(t, 2, gap + S4 - S1), o.step, o.scheme))
                    keys.append((L, ln, v, gap))
    t0 = time.time()
    res = run_native(o.master, o.fmu, o.bridge_fmu, o.jobs, runs)
    print(f"\nplatoon study: {len(runs)} coupled runs in {time.time() - t0:.1f} s", file=sys.stderr)
    single = {}
    rows = []
    for (name, _beam, _trucks, _, _), (L, ln, v, gap) in zip(runs, keys):
        rs, st = res[name]
        summ = summarize(rs[0], st[0], o.step) if len(rs) == 1 else summarize_convoy(rs, st, o.step)
        if gap is None:
            single[(L, ln, v)] = summ
            continue
        one = single[(L, ln, v)]
        rows.append(
            dict(
                span=L,
                load=ln,
                speed=v,
                gap=gap,
                headway=gap + S4 - S1,
                daf=summ["daf"],
                single_daf=one["daf"],
                max_mm=summ["max_dynamic_mm"],
                single_max_mm=one["max_dynamic_mm"],
                ratio=summ["max_dynamic_mm"] / one["max_dynamic_mm"],
            )
        )
    with open(out / "platoon.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(
            [
                "span_m",
                "load",
                "speed_m_s",
                "gap_m",
                "headway_m",
                "daf_platoon",
                "daf_single",
                "max_midspan_platoon_mm",
                "max_midspan_single_mm",
                "platoon_over_single",
            ]
        )
        for r in rows:
            w.writerow(
                [
                    r["span"],
                    r["load"],
                    r["speed"],
                    r["gap"],
                    f"{r['headway']:.3f}",
                    f"{r['daf']:.6f}",
                    f"{r['single_daf']:.6f}",
                    f"{r['max_mm']:.6f}",
                    f"{r['single_max_mm']:.6f}",
                    f"{r['ratio']:.6f}",
                ]
            )
    lines = [
        "# Platoons: two trucks against one",
        "",
        "Two identical trucks at one speed on a smooth deck (linear tyre, iterated master, "
        f"{o.step * 1e3:g} ms), the gap from the leader's last axle group to the follower's front axle group "
        f"(headway = gap + {S4 - S1:.3f} m). "
        + (
            f"Bridge: the {by_modes.modes} modes of `{by_modes.modes_file}`, a {by_modes.L:g} m path, the deflections at "
            f"{section_m(by_modes):g} m along x_m. Cells: largest deflection there of the platoon over that of "
            if by_modes
            else "Bridges: one wheel line of a solid concrete slab, depth 0.06·L "
            "(see slab_beam in timbertruck.vbi). Cells: largest midspan deflection of the platoon over that of "
        )
        + "one truck (> 1: the platoon governs), and the platoon's DAF.",
        "",
    ]
    for L in g["spans"]:
        b = bridges[L]
        lines += [
            f"## the bridge by modes, {L:g} m path (f1 = {b.f1():.2f} Hz)"
            if by_modes
            else f"## {L:g} m span (f1 = {b.f1():.2f} Hz, EI {b.EI:.3g} N·m², {b.mu:g} kg/m, ζ {b.zeta:.3f})",
            "",
        ]
        for ln, _ in g["loads"]:
            lines += [
                f"### {ln} load",
                "",
                "| gap | " + " | ".join(f"{v:g} m/s" for v in g["speeds"]) + " |",
                "|---|" + "---|" * len(g["speeds"]),
            ]
            for gap in g["gaps"]:
                cells = []
                for v in g["speeds"]:
                    r = next(x for x in rows if x["span"] == L and x["load"] == ln and x["speed"] == v and x["gap"] == gap)
                    cells.append(f"{r['ratio']:.3f} (DAF {r['daf']:.3f})")
                lines.append(f"| {gap:g} m | " + " | ".join(cells) + " |")
            lines += ["", "one truck's DAF: " + ", ".join(f"{v:g} m/s {single[(L, ln, v)]['daf']:.3f}" for v in g["speeds"]), ""]
        worst = max((r for r in rows if r["span"] == L), key=lambda r: r["ratio"])
        lines += [
            f"Largest platoon effect on {'the bridge' if by_modes else f'the {L:g} m span'}: {worst['ratio']:.3f}× one truck's deflection "
            f"({worst['load']} load, {worst['speed']:g} m/s, gap {worst['gap']:g} m).",
            "",
        ]
    (out / "platoon.md").write_text("\n".join(lines))
    if not o.no_plots:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        for L in g["spans"]:
            fig, axes = plt.subplots(1, len(g["loads"]), figsize=(10, 4), sharey=True)
            for ax, (ln, _) in zip(axes, g["loads"]):
                for v in g["speeds"]:
                    pts = [(r["gap"], r["ratio"]) for r in rows if r["span"] == L and r["load"] == ln and r["speed"] == v]
                    ax.plot(*zip(*pts), marker="o", label=f"{v:g} m/s")
                ax.axhline(1.0, color="k", lw=0.8, ls="--")
                ax.set_xlabel("gap, m")
                ax.set_title(f"{L:g} m span, {ln} load")
                ax.grid(True, alpha=0.3)
            axes[0].set_ylabel("max midspan deflection, platoon / one truck")
            axes[-1].legend(fontsize=8)
            fig.tight_layout()
            fig.savefig(out / f"platoon_{L:g}m.png", dpi=120)
            plt.close(fig)
    print(f"wrote {out / 'platoon.md'} and {out / 'platoon.csv'}")
    return rows


def section_m(beam):
    """The section of the deflection columns, m along the bridge (x_m for a bridge by modes)."""
    return beam.path_start + (beam.L / 2 if beam.section is None else beam.section)


def effect_names(rows):
    """The load effects of the runs, in the bridge's order (none for a bridge without)."""
    return list(rows[0].get("effects", {})) if rows else []


def write_csv(path, rows, beam=None):
    """daf.csv; the deflection columns (named midspan for the beam) are at section_m; then per
    load effect NAME its dynamic and static extremes and DAF (the design's definition)."""
    sec = section_m(beam) if beam is not None else float("nan")
    names = effect_names(rows)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(
            [
                "deck",
                "load",
                "load_fraction",
                "speed_m_s",
                "tyre",
                "trucks",
                "headway_m",
                "max_dynamic_midspan_mm",
                "max_static_midspan_mm",
                "daf",
                "section_m",
                *[f"max_F{i}_on_span_kN" for i in range(1, 5)],
                *[f"off_deck_{i}_ms" for i in range(1, 5)],
                "max_iterations",
                *[f"{n}_{k}" for n in names for k in ("max_dynamic", "max_static", "daf")],
            ]
        )
        for r in rows:
            w.writerow(
                [
                    r["deck"],
                    r["load"],
                    r["load_fraction"],
                    r["speed"],
                    r["tyre"],
                    r["trucks"],
                    r["headway"],
                    f"{r['max_dynamic_mm']:.6f}",
                    f"{r['max_static_mm']:.6f}",
                    f"{r['daf']:.6f}",
                    f"{sec:g}",
                    *[f"{x:.4f}" for x in r["max_force_on_span_kN"]],
                    *[f"{x:.1f}" for x in r["time_off_deck_ms"]],
                    r["iterations"],
                    *[f"{v:.9g}" for n in names for v in r["effects"][n]],
                ]
            )


def write_envelope(path, rows, beam):
    """envelope.csv: per section the extreme moments over every run, dynamic and static
    (largest and smallest); returns its rows."""
    env = []
    for name, at in beam.envelope_sections():
        hi_d, hi_s, lo_d, lo_s = (f(r["effect_range"][name][k] for r in rows) for k, f in enumerate((max, max, min, min)))
        env.append(dict(name=name, section_m=beam.path_start + at, max_dynamic=hi_d, max_static=hi_s, min_dynamic=lo_d, min_static=lo_s))
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["effect", "section_m", "max_dynamic_N.m", "max_static_N.m", "min_dynamic_N.m", "min_static_N.m"])
        for e in env:
            w.writerow(
                [e["name"], f"{e['section_m']:g}", *[f"{e[k]:.9g}" for k in ("max_dynamic", "max_static", "min_dynamic", "min_static")]]
            )
    return env


def plot_envelope(out, env, beam):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    x = [e["section_m"] for e in env]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(x, [1e-3 * e["max_dynamic"] for e in env], "-o", label="largest, dynamic")
    ax.plot(x, [1e-3 * e["max_static"] for e in env], "--o", label="largest, static")
    ax.plot(x, [1e-3 * e["min_dynamic"] for e in env], "-s", label="smallest, dynamic")
    ax.plot(x, [1e-3 * e["min_static"] for e in env], "--s", label="smallest, static")
    ax.set_xlabel("section, m" + (" along x_m" if beam.modes_file else " from the left support"))
    ax.set_ylabel("bending moment, kN·m (sagging +)")
    ax.set_title("moment envelope over every run")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "envelope.png", dpi=120)
    plt.close(fig)


def headline(rows, o, where="midspan"):
    """What an engineer asks first: the largest DAF per deck and load, where it occurs."""
    lines = [
        "## Largest amplification " + ("at the section" if where == "section" else "at midspan"),
        "",
        "| deck | load | largest DAF | at | Trafikverket eq. 1 there |",
        "|---|---|---|---|---|",
    ]
    for d in o.decks:
        for ln, _ in o.loads:
            r = max((x for x in rows if x["deck"] == d and x["load"] == ln), key=lambda x: x["daf"])
            convoy_text = f", {r['trucks']} trucks {r['headway']:g} m apart" if r["trucks"] > 1 else ""
            lines.append(
                f"| {d} | {ln} | **{r['daf']:.3f}** | {r['speed']:g} m/s, {r['tyre']} tyre{convoy_text} | {1 + r['trafikverket']:.3f} |"
            )
    lines.append("")
    if not o.no_plots:
        lines += [f"![DAF against speed, {d} deck](daf_{d}.png)" for d in o.decks] + [""]
    return lines


def effect_lines(rows, o, beam, envelope):
    """daf.md's part on the load effects: the largest DAF of each, then per deck the DAF of
    each effect by load, tyre and speed; the envelope."""
    names = effect_names(rows)
    if not names:
        return []
    kinds = beam.effect_kinds()
    lines = [
        "## Load effects",
        "",
        "DAF of an effect = its dynamic extreme over the crossing, taken in the direction of its static extreme, over that "
        "static extreme (the static axle loads at the same positions through the effect's influence line); the dynamic "
        "value by the mode-acceleration method, exact in statics.",
        "",
        "| effect | kind | largest DAF | at | static extreme | dynamic extreme |",
        "|---|---|---|---|---|---|",
    ]
    for n in names:
        ok = [r for r in rows if math.isfinite(r["effects"][n][2])]
        kind, unit = kinds.get(n, ("other", ""))
        if not ok:
            lines.append(f"| {n} | {kind} | – | not reached by the loads | | |")
            continue
        r = max(ok, key=lambda x: x["effects"][n][2])
        dyn, st, d = r["effects"][n]
        lines.append(
            f"| {n} | {kind} | **{d:.3f}** | {r['deck']} deck, {r['load']}, {r['speed']:g} m/s, {r['tyre']} tyre | {st:.4g} {unit} | {dyn:.4g} {unit} |"
        )
    lines.append("")
    for d in o.decks:
        lines += [f"### {d} deck: DAF of each effect", "", "| effect | load, tyre | " + " | ".join(f"{v:g} m/s" for v in o.speeds) + " |"]
        lines.append("|---|---|" + "---|" * len(o.speeds))
        for n in names:
            for ln, _ in o.loads:
                for tyre in sorted({r["tyre"] for r in rows}):
                    cells = []
                    for v in o.speeds:
                        sel = [r for r in rows if r["deck"] == d and r["load"] == ln and r["speed"] == v and r["tyre"] == tyre]
                        cells.append(" / ".join(f"{r['effects'][n][2]:.4f}" for r in sel))
                    lines.append(f"| {n} | {ln}, {tyre} | " + " | ".join(cells) + " |")
        lines.append("")
    if envelope:
        lines += [
            "## Moment envelope",
            "",
            "The extreme bending moments (sagging positive) at each section over every run, dynamic and static, kN·m.",
            "",
            "| section | at, m | largest dynamic | largest static | smallest dynamic | smallest static |",
            "|---|---|---|---|---|---|",
        ]
        for e in envelope:
            vals = " | ".join(f"{1e-3 * e[k]:.1f}" for k in ("max_dynamic", "max_static", "min_dynamic", "min_static"))
            lines.append(f"| {e['name']} | {e['section_m']:g} | {vals} |")
        lines.append("")
        if not o.no_plots:
            lines += ["![moment envelope](envelope.png)", ""]
    if not o.no_plots:
        lines += [f"![DAF of {n} against speed](daf_effect_{n}.png)" for n in names] + [""]
    return lines


def write_report(path, rows, beam, o, envelope=None):
    length = o.determinant_length if o.determinant_length is not None else beam.L
    tv = dict(zip(o.speeds, vbi.trafikverket_daf(o.master, o.speeds, length)[:, 0]))
    for r in rows:
        r["trafikverket"] = tv[r["speed"]]
    where = "section" if beam.modes_file else "midspan"
    if o.determinant_length is not None:
        l_text = f"L = {length:g} m, as given"
    elif beam.modes_file:
        l_text = (
            f"L = {length:g} m, the path's length: a continuous bridge's determinant length is shorter, give it with --determinant-length"
        )
    else:
        l_text = f"L = the span, {length:g} m"
    lines = [
        "# TimberTruck on a bridge: " + ("dynamic amplification at the section" if beam.modes_file else "midspan dynamic amplification"),
        "",
        *headline(rows, o, where),
        "## The runs",
        "",
        (
            f"Bridge: the modes of `{beam.modes_file}` ({beam.modes} modes, first frequency {beam.f1():.2f} Hz), a {beam.L:g} m path; "
            f"deflections and DAF at {section_m(beam):g} m along x_m. It carries the truck's half-vehicle forces unscaled."
            if beam.modes_file
            else f"Bridge: simply supported Euler-Bernoulli beam, span {beam.L:g} m, EI {beam.EI:.4g} N·m², "
            f"{beam.mu:g} kg/m, modal damping {beam.zeta:g}, {beam.modes} modes, first frequency {beam.f1():.2f} Hz; deflections and DAF at "
            f"{section_m(beam):g} m. It carries one wheel line (half of the deck), the truck's half-vehicle forces unscaled."
        ),
        f"Coupling: {o.scheme} scheme, communication step {o.step * 1e3:g} ms. "
        + (
            f"DAF = largest dynamic deflection at the section / largest static one there (the static axle loads at the same "
            f"positions, the modal static sum of the file's {beam.modes} modes)."
            if beam.modes_file
            else "DAF = largest dynamic midspan deflection / largest static one (the static axle loads at the same "
            "positions, closed-form beam deflection)."
        ),
        "Decks: smooth = level; joint = the report's 30 mm expansion-joint step at the bridge entrance; "
        "bump = the report's 100 mm × 0.5 m half-sine speed bump on the approach, ending at the entrance.",
        "",
    ]
    for d in o.decks:
        lines += [f"## {d} deck", "", "| load | " + " | ".join(f"{v:g} m/s" for v in o.speeds) + " |", "|---|" + "---|" * len(o.speeds)]
        for ln, _ in o.loads:
            for tyre in ["linear", "lift-off"] if len(o.tyres) == 2 else ["lift-off" if o.tyres[0] else "linear"]:
                for hw in o.headways:
                    cells = []
                    for v in o.speeds:
                        r = next(
                            x
                            for x in rows
                            if x["deck"] == d and x["load"] == ln and x["speed"] == v and x["tyre"] == tyre and x["headway"] == hw
                        )
                        off = max(r["time_off_deck_ms"])
                        cells.append(f"{r['daf']:.4f}" + (f" (off {off:.0f} ms)" if off > 0 else ""))
                    convoy_text = f", {o.trucks} trucks {hw:g} m apart" if o.trucks > 1 else ""
                    lines.append(f"| {ln}, {tyre}{convoy_text} | " + " | ".join(cells) + " |")
        lines += [
            "",
            f"Trafikverket's dynamic amplification for comparison (report eq. 1, {l_text}): "
            + ", ".join(f"{v:g} m/s: {1 + tv[v]:.3f}" for v in o.speeds),
            "",
        ]
    lines += ['"off N ms": the most time any axle group spent without contact while on the span (lift-off tyre).', ""]
    lines += effect_lines(rows, o, beam, envelope)
    path.write_text("\n".join(lines))


def plot(out, rows, o):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    for d in o.decks:
        fig, ax = plt.subplots(figsize=(6, 4))
        for ln, _ in o.loads:
            for tyre, style in (("linear", "--"), ("lift-off", "-")):
                pts = [
                    (r["speed"], r["daf"])
                    for r in rows
                    if r["deck"] == d and r["load"] == ln and r["tyre"] == tyre and r["headway"] == o.headways[0]
                ]
                if pts:
                    ax.plot(*zip(*pts), style, marker="o", label=f"{ln}, {tyre}")
        ax.set_xlabel("speed, m/s")
        ax.set_ylabel("DAF at the section" if o.bridge_modes else "midspan DAF")
        ax.set_title(f"{d} deck")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(out / f"daf_{d}.png", dpi=120)
        plt.close(fig)
    for n in effect_names(rows):
        fig, ax = plt.subplots(figsize=(6, 4))
        tyre = "lift-off" if True in o.tyres else "linear"
        for d in o.decks:
            for ln, _ in o.loads:
                pts = [
                    (r["speed"], r["effects"][n][2])
                    for r in rows
                    if r["deck"] == d and r["load"] == ln and r["tyre"] == tyre and r["headway"] == o.headways[0]
                ]
                if pts:
                    ax.plot(*zip(*pts), marker="o", label=f"{d}, {ln}")
        ax.set_xlabel("speed, m/s")
        ax.set_ylabel(f"DAF of {n}")
        ax.set_title(f"{n} ({tyre} tyre)")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(out / f"daf_effect_{n}.png", dpi=120)
        plt.close(fig)


if __name__ == "__main__":
    sys.exit(main())
