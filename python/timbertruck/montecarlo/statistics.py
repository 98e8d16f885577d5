"""Per-cell statistics over the realisations, and statistics.csv."""

from __future__ import annotations

import csv

import numpy as np

from .plan import AXLES
from .worker import _fmt

STAT_COLUMNS = ["class", "speed_m_s", "load", "span_m", "quantity", "n", "mean", "std", "p5", "p50", "p95", "max"]


def statistics(rows):
    """Per cell (class, speed, load, span) over the realisations: n, mean, sample std, the
    5/50/95 % fractiles (linear interpolation, numpy's default) and the max of the DAF (spans),
    of each load effect's DAF (NAME_daf) and of the peak axle load (the largest of the four
    groups' peaks), N."""
    effects = [k for k in (rows[0] if rows else {}) if k.endswith("_daf")]
    cells = {}
    for r in rows:
        key = (r["class"], float(r["speed_m_s"]), float(r["load"]), float(r["span_m"]))
        cells.setdefault(key, []).append(r)
    out = []
    for key, rs in cells.items():
        peak = np.array([max(float(r[f"F_max{i}"]) for i in AXLES) for r in rs])
        qs = [("peak_axle_load_N", peak)]
        if key[3] > 0:
            qs.append(("daf", np.array([float(r["daf"]) for r in rs])))
            qs += [(k, np.array([float(r[k]) for r in rs])) for k in effects]
        for i in AXLES:
            qs.append((f"DLC{i}", np.array([float(r[f"DLC{i}"]) for r in rs])))
        for name, x in qs:
            p5, p50, p95 = np.percentile(x, [5, 50, 95])
            out.append(
                dict(
                    zip(
                        STAT_COLUMNS,
                        [
                            key[0],
                            key[1],
                            key[2],
                            key[3],
                            name,
                            len(x),
                            float(np.mean(x)),
                            float(np.std(x, ddof=1)) if len(x) > 1 else 0.0,
                            float(p5),
                            float(p50),
                            float(p95),
                            float(np.max(x)),
                        ],
                    )
                )
            )
    return out


def write_statistics(path, stats):
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=STAT_COLUMNS, lineterminator="\n")
        w.writeheader()
        for s in stats:
            w.writerow({k: _fmt(v) if isinstance(v, float) else v for k, v in s.items()})
