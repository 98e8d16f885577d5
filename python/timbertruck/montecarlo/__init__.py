"""`timbertruck montecarlo`: TimberTruck over ISO 8608 road realisations × speeds × loads ×
spans, on Dask — an embedded local cluster by default, an existing cluster by address, or
in-process (`--scheduler serial`, the reference).

A case is the truck on one ISO 8608 road realisation (road_seed = realisation; the FMU's road
is a function of the class, the seed and the road coordinate alone, so every speed, load and
span of a realisation meets the same road, and classes differ by their factor only). It first drives an approach long enough
for its free response to die out (the slowest mode decayed to e^-7 of its start), then:
- span 0 (road only): `--duration` seconds with the FMU's own force statistics (F1_max …
  t_off4, sampled at every internal step), one fmi2DoStep for the whole case;
- span L > 0: the bridge (a concrete slab of that span, `vbi.slab_beam`, or with
  `--bridge-modes FILE` the user's bridge given by its modes, with the DAF at `--section`)
  starts at the end of the approach and the truck crosses it coupled through the native iterated
  master at about 1 ms (`coupling_step`: whole road node intervals); the per-axle figures are taken while the axle group is on the span, and the
  DAF is the largest dynamic over the largest static deflection at midspan (a bridge by
  modes: at its section).

The FMUs (and, for spans, the native master) reach the workers as bytes and are unpacked once
per worker, keyed by their SHA-256. Results are appended to DIR/cases.csv as they arrive; a
rerun with the same --out resumes; at the end cases.csv is rewritten in case order, so that it
is the same text whatever the engine, the number of workers or the interruptions.
"""

from __future__ import annotations

import gc
import os
import sys

# One thread per worker process: BLAS threads of numpy would only compete with the workers.
for _v in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

from .. import extras  # noqa: E402
from .cases import Case, approach_time, approach_times, case_id, chunks, cost, coupling_step, make_cases  # noqa: E402
from .engine import connect, read_done, run  # noqa: E402
from .plan import AXLES, CLASSES, DEFAULTS, DEFINING, Plan, Refused, parse, validate  # noqa: E402
from .report import headline, plot, write_report  # noqa: E402
from .statistics import STAT_COLUMNS, statistics, write_statistics  # noqa: E402
from .worker import AXLE_COLUMNS, CASE_COLUMNS, COLUMNS, _set_up, run_chunk, unpacked  # noqa: E402

__all__ = [
    "AXLES",
    "AXLE_COLUMNS",
    "CASE_COLUMNS",
    "CLASSES",
    "COLUMNS",
    "DEFAULTS",
    "DEFINING",
    "STAT_COLUMNS",
    "Case",
    "Plan",
    "Refused",
    "_set_up",
    "approach_time",
    "approach_times",
    "case_id",
    "chunks",
    "connect",
    "cost",
    "coupling_step",
    "headline",
    "main",
    "make_cases",
    "parse",
    "plot",
    "read_done",
    "run",
    "run_chunk",
    "statistics",
    "unpacked",
    "validate",
    "write_report",
    "write_statistics",
]


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if "--bench" in argv:
        from .bench import bench

        bench(argv)
        return 0
    try:
        run(parse(argv))
    except (Refused, extras.MissingExtra) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    # The command ends here: its files are written and closed. Frozen, the objects dask and
    # its dependencies made are not walked again by the interpreter's last collections (a local
    # run ended 1.8 % sooner: 0.982 of the time, 9 pairs).
    gc.freeze()
    return 0
