"""The figures and report.html of a Monte Carlo run."""

from __future__ import annotations

import math
import os

import numpy as np

from .. import vbi
from .plan import AXLES
from .statistics import STAT_COLUMNS


def plot(out, rows, stats, master=None, by_modes=False):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figs = []
    spans = sorted({s["span_m"] for s in stats if s["span_m"] > 0})
    classes = sorted({s["class"] for s in stats})
    speeds = sorted({s["speed_m_s"] for s in stats})
    loads = sorted({s["load"] for s in stats})

    def per_class(draw, xlabel, ylabel, title, name):
        """One panel per road class, drawn by draw(ax, cls); saved as `name`."""
        width, height = 4.5 * len(classes), 3.8
        fig, axes = plt.subplots(1, len(classes), figsize=(width, height), sharey=True, squeeze=False)
        # Fixed margins, inches (tight_layout measured every text at 0.2 s a figure): the
        # y label and ticks at the left, the x label below, the suptitle and titles above.
        fig.subplots_adjust(left=0.75 / width, right=1 - 0.15 / width, bottom=0.55 / height, top=1 - 0.62 / height, wspace=0.06)
        for ax, cls in zip(axes[0], classes):
            draw(ax, cls)
            ax.set_title(f"ISO 8608 class {cls}")
            ax.set_xlabel(xlabel)
            ax.grid(alpha=0.3)
        axes[0][0].set_ylabel(ylabel)
        axes[0][-1].legend(fontsize=7)
        fig.suptitle(title, fontsize=10)
        figs.append(name)
        fig.savefig(out / name, dpi=110)
        plt.close(fig)

    def fractiles(ax, sel, x, label):
        """The median and the 5–95 % fractiles of the DAF statistics `sel` at x."""
        ax.errorbar(
            x,
            [s["p50"] for s in sel],
            yerr=[[s["p50"] - s["p5"] for s in sel], [s["p95"] - s["p50"] for s in sel]],
            marker="o",
            capsize=3,
            label=label,
        )

    def daf(cls, **match):
        return [s for s in stats if s["class"] == cls and s["quantity"] == "daf" and all(s[k] == v for k, v in match.items())]

    def daf_by_speed(ax, cls):
        for load in loads:
            sel = sorted(daf(cls, load=load), key=lambda s: s["speed_m_s"])
            if sel:
                fractiles(ax, sel, [3.6 * s["speed_m_s"] for s in sel], f"load {load:g}")

    def daf_by_span(ax, cls):
        for v in speeds:
            for load in loads:
                sel = sorted(daf(cls, speed_m_s=v, load=load), key=lambda s: s["span_m"])
                if sel:
                    fractiles(ax, sel, [s["span_m"] for s in sel], f"{v * 3.6:.0f} km/h, load {load:g}")
            if master:
                Lf = np.linspace(min(spans), max(spans), 50)
                ax.plot(Lf, 1 + vbi.trafikverket_daf(master, v, Lf)[0], "k--", lw=0.8)

    def peak_loads(ax, cls):
        for v in speeds:
            for load in loads:
                x = [
                    max(float(r[f"F_max{i}"]) for i in AXLES) / 1e3
                    for r in rows
                    if r["class"] == cls and float(r["speed_m_s"]) == v and float(r["load"]) == load and float(r["span_m"]) == 0
                ]
                if x:
                    # Empirical distribution: readable for 5 realisations and for 5000.
                    x = np.sort(x)
                    ax.step(x, np.arange(1, len(x) + 1) / len(x), where="post", label=f"{v * 3.6:.0f} km/h, load {load:g}")

    if spans and by_modes:
        # One bridge: the DAF at its section against speed. No eq. 1 line: a continuous
        # bridge's determinant length is the engineer's choice, not its length.
        per_class(
            daf_by_speed,
            "speed, km/h",
            "DAF at the section",
            "DAF at the bridge's section over the realisations: median, 5–95 % bars",
            "daf_vs_speed.png",
        )
    elif spans:
        per_class(
            daf_by_span,
            "span, m",
            "midspan DAF",
            "Midspan DAF over the realisations: median, 5–95 % bars; dashed: Trafikverket eq. 1 at each speed",
            "daf_vs_span.png",
        )
    per_class(
        peak_loads,
        "kN",
        "fraction of realisations ≤ x",
        "Peak axle-group load (the largest of the four groups' peaks), road only: empirical distribution",
        "peak_load_distribution.png",
    )
    return figs


def headline(stats, daf_name="midspan DAF"):
    """What an engineer asks first, as HTML: per class the largest 95 % fractile of the
    midspan DAF (a bridge by modes: at its section; over speeds, loads and spans) and of the
    DLC (over the axle groups too)."""
    import html

    lines = []
    for cls in sorted({s["class"] for s in stats}):
        parts = []
        effects = sorted({s["quantity"] for s in stats if s["quantity"].endswith("_daf")})
        picks = [(daf_name, lambda s: s["quantity"] == "daf")]
        picks += [(f"DAF of {q[:-4]}", lambda s, q=q: s["quantity"] == q) for q in effects]
        picks.append(("DLC", lambda s: s["quantity"].startswith("DLC")))
        for what, pick in picks:
            sel = [s for s in stats if s["class"] == cls and pick(s) and math.isfinite(s["p95"])]
            if sel:
                w = max(sel, key=lambda s: s["p95"])
                where = f"{w['speed_m_s'] * 3.6:.0f} km/h, load {w['load']:g}" + (
                    f", {w['span_m']:g} m span" if w["span_m"] > 0 else ", road only"
                )
                parts.append(
                    f"{what} <b>{w['p95']:.3f}</b> (95 % fractile; {html.escape(where)}{', ' + w['quantity'] if what == 'DLC' else ''})"
                )
        lines.append(f"<li>Class {html.escape(cls)}: " + "; ".join(parts) + "</li>")
    return "<h2>Largest figures</h2><ul>" + "".join(lines) + "</ul>\n"


def bridges(o):
    """The sentence of the report that says what the bridges were."""
    import html

    if not o.bridge_modes:
        return "Bridges: a reinforced-concrete slab per span (7 m wide, depth 0.06·L, E = 35 GPa, one wheel line's half; damping by EN 1991-2)."
    d = o.modes_doc
    at = f"{o.section:g} m along x_m" if o.section is not None else f"the middle, {(d['x_m'][0] + d['x_m'][-1]) / 2:g} m along x_m"
    return (
        f"Bridge: the {len(d['modes'])} modes of {html.escape(os.path.basename(o.bridge_modes))} "
        f"({html.escape(str(d.get('source', '')))}), {d['x_m'][-1] - d['x_m'][0]:g} m of path; the DAF at {at}; "
        f"the static reference the modal static sum of the same modes."
    )


def write_report(path, o, stats, figures, n_run, wall, approach):
    import html

    rows = "".join(
        "<tr>"
        + "".join(f"<td>{html.escape(f'{s[k]:.4g}' if isinstance(s[k], float) else str(s[k]))}</td>" for k in STAT_COLUMNS)
        + "</tr>\n"
        for s in stats
    )
    head = "".join(f"<th>{k}</th>" for k in STAT_COLUMNS)
    imgs = "".join(f'<p><img src="{f}" alt="{f}" style="max-width:100%"></p>\n' for f in figures)
    ap = ", ".join(f"load {k:g}: {v:g} s" for k, v in approach.items())
    path.write_text(f"""<!DOCTYPE html><html><head><meta charset="utf-8"><title>TimberTruck Monte Carlo</title>
<style>body{{font-family:sans-serif;margin:2em}} table{{border-collapse:collapse;font-size:80%}} td,th{{border:1px solid #ccc;padding:2px 6px;text-align:right}}</style>
</head><body>
<h1>TimberTruck on ISO 8608 roads: Monte Carlo</h1>
{headline(stats, "DAF at the section" if o.bridge_modes else "midspan DAF")}{imgs}<h2>The runs</h2>
<p>Classes {html.escape(o.classes)}; speeds {html.escape(o.speeds)} m/s; loads {html.escape(o.loads)}; spans {html.escape(o.spans)} m (0: road only);
{o.realisations} road realisations per cell; {o.tyre} tyre; road-only cases {o.duration:g} s after an approach ({ap}).
{bridges(o)}
{n_run} cases run in this call in {wall:.1f} s.</p>
<p>DAF: the largest dynamic deflection at the section (a slab's middle) over the largest static one there; DLC: standard deviation of an axle group's force over its static load;
peak axle load: the largest of the four groups' largest forces (on the span for bridges).</p>
<h2>Statistics per cell</h2><table><tr>{head}</tr>
{rows}</table><p>Data: cases.csv (one row per case), statistics.csv.</p></body></html>
""")
