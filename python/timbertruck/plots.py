"""Plots of a `timbertruck study` folder, like the report's figures 6-17 and 19-51: forces per
case (tractor and trailer), amplification, peak force and settling time against speed per load
case, and the force along the span. Writes PNG files into OUT/plots and prints their names.

usage: python -m timbertruck.plots OUT SPAN DATA (DATA: the folder of the cases' binary histories)"""

import csv
import os
import pathlib
import sys
from concurrent.futures import ProcessPoolExecutor

import numpy as np

from timbertruck import extras

# Exit status 3 tells `timbertruck study` that the plots extra is missing (it then writes the
# report without plots and says what to install).
matplotlib = extras.require("matplotlib", "plots", "the study's plots", exit_code=3)
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

AXLES = ["truck front", "truck rear", "trailer front", "trailer rear"]
STYLES = {"FullLoad": "-", "HalfLoad": "--", "NoLoad": ":"}


def read_case(path):
    """A case's time history as written by the study for the plots: rows and columns, then the
    rows, little-endian f64; the column names in columns.txt beside it."""
    names = (path.parent / "columns.txt").read_text().split()
    a = np.fromfile(path, dtype="<f8")
    n, c = int(a[0]), int(a[1])
    assert c == len(names), f"{path}: {c} columns, {len(names)} named"
    data = a[2 : 2 + n * c].reshape(n, c)
    return {name: data[:, k] for k, name in enumerate(names)}


# Fixed margins: tight_layout took 0.1 s of every figure's 0.24 s.
WIDE = dict(left=0.06, right=0.99, bottom=0.14, top=0.91, wspace=0.2)
NARROW = dict(left=0.1, right=0.98, bottom=0.14, top=0.9)


def save(fig, plots, name, margins):
    fig.subplots_adjust(**margins)
    fig.savefig(plots / name, dpi=110)
    plt.close(fig)
    return name


# One forces figure per process, its lines given each case's data: a fresh figure spent a third
# of its time building axes and ticks again, and the PNG is the same byte for byte.
_FORCES = None


def _forces_template():
    global _FORCES
    if _FORCES is None:
        fig, ax = plt.subplots(1, 2, figsize=(11, 3.6), sharex=True)
        lines = []
        for a in ax:
            (front,) = a.plot([], [], "r-", label="front")
            (rear,) = a.plot([], [], "b--", label="rear")
            lines.append((front, rear))
            a.set_xlabel("time [s]")
            a.set_ylabel("contact force [kN]")
            a.grid(True)
            a.legend()
        fig.subplots_adjust(**WIDE)
        _FORCES = fig, ax, lines
    return _FORCES


def forces_figure(case, plots):
    """Forces of one case: tractor (F1, F2) and trailer (F3, F4)."""
    c = read_case(case)
    fig, ax, lines = _forces_template()
    for a, (front, rear), (i, j, title) in zip(ax, lines, [(1, 2, "Tractor"), (3, 4, "Trailer")]):
        front.set_data(c["time"], c[f"F{i}"] / 1e3)
        rear.set_data(c["time"], c[f"F{j}"] / 1e3)
        a.set_title(f"{title} tyre forces ({case.stem})", fontsize=9)
        a.relim()
        a.autoscale_view()
    name = f"{case.stem}_forces.png"
    fig.savefig(plots / name, dpi=110)
    return name


def speed_figure(summary, road, tyre, key, label, name, plots):
    """A summary quantity against speed, per load case: tractor and trailer."""
    fig, ax = plt.subplots(1, 2, figsize=(11, 3.8))
    for a, (pair, title) in zip(ax, [((0, 1), "Tractor"), ((2, 3), "Trailer")]):
        for load in STYLES:
            for k, color in zip(pair, ("r", "b")):
                pts = sorted(
                    (float(r["speed_m_s"]), float(r[key]))
                    for r in summary
                    if r["road"] == road and r["tyre"] == tyre and r["load"] == load and r["axle_group"] == AXLES[k]
                )
                if pts:
                    ys = [y / 1e3 if key == "peak_N" else y for _, y in pts]
                    a.plot([x for x, _ in pts], ys, color + STYLES[load] + "o", label=f"{load} {AXLES[k].split()[1]}")
        a.set_title(f"{title}: {road}, {tyre} tyre", fontsize=9)
        a.set_xlabel("speed [m/s]")
        a.set_ylabel(label)
        a.grid(True)
        a.legend(fontsize=7)
    return save(fig, plots, f"{name}_vs_speed_{road}_{tyre}.png", WIDE)


def span_figure(case, span, plots):
    """Force along the span: from where the road feature starts."""
    c = read_case(case)
    fig, ax = plt.subplots(figsize=(7, 3.6))
    for i in range(4):
        xs = c[f"x{i + 1}"]
        x0 = min(x for x, f in zip(xs, c[f"road{i + 1}"]) if f != 0.0) if any(c[f"road{i + 1}"]) else 0.0
        pts = [(x - x0, f / 1e3) for x, f in zip(xs, c[f"F{i + 1}"]) if 0.0 <= x - x0 <= span]
        ax.plot([p[0] for p in pts], [p[1] for p in pts], label=AXLES[i])
    ax.set_title(f"Force along the span ({case.stem})", fontsize=9)
    ax.set_xlabel("distance from the span start [m]")
    ax.set_ylabel("contact force [kN]")
    ax.grid(True)
    ax.legend(fontsize=7)
    return save(fig, plots, f"{case.stem}_span.png", NARROW)


def main():
    out = pathlib.Path(sys.argv[1])
    span = float(sys.argv[2])
    data = pathlib.Path(sys.argv[3])
    plots = out / "plots"
    plots.mkdir(exist_ok=True)
    summary = list(csv.DictReader(open(out / "summary.csv")))
    # Every figure is a task on every core; the summary figures first (they are listed first).
    tasks = []
    for road, tyre in sorted({(r["road"], r["tyre"]) for r in summary}):
        for key, label, name in [
            ("amplification", "amplification factor [-]", "AF"),
            ("peak_N", "peak force [kN]", "peak"),
            ("settling_time_s", "settling time [s]", "settling"),
        ]:
            tasks.append((speed_figure, (summary, road, tyre, key, label, name, plots)))
    # Force along the span for the fastest full-load case of each road.
    for case in sorted(data.glob("FullLoad_V*_linear.bin"))[-2:]:
        tasks.append((span_figure, (case, span, plots)))
    tasks += [(forces_figure, (c, plots)) for c in sorted(data.glob("*.bin"))]
    with ProcessPoolExecutor(max_workers=min(len(tasks), os.cpu_count() or 1) or 1) as pool:
        futures = [pool.submit(f, *args) for f, args in tasks]
        for fut in futures:
            print(fut.result())


if __name__ == "__main__":
    main()
