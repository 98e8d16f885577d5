"""The plan of a Monte Carlo run: the command line, every option checked before any simulation,
and the frozen [`Plan`] the engine, the workers' cases and the report read."""

from __future__ import annotations

import dataclasses
import json
import math
import os
import pathlib

from .. import _cli, extras, vbi

CLASSES = "ABCDEFGH"
DEFAULTS = dict(
    classes="A,B,C",
    speeds="13.89,19.44,25",
    loads="0,0.5,1",
    realisations=20,
    spans="0,10,20,30",
    modes_spans="0",
    duration=30.0,
    tyre="linear",
    workers=os.cpu_count() or 1,
    scheduler="local",
    connect_timeout=20.0,
    out="montecarlo-output",
)
AXLES = range(1, 5)
# The options that define the results (a resumed run must have the same).
DEFINING = ("classes", "speeds", "loads", "realisations", "spans", "duration", "tyre", "section")


class Refused(Exception):
    """A bad option or input: reported before any simulation."""


def _numbers(text, name, lo=-math.inf, hi=math.inf, lo_open=False):
    try:
        vals = [float(x) for x in str(text).split(",") if x.strip()]
    except ValueError:
        raise Refused(f"--{name} {text!r}: expected comma-separated numbers") from None
    if not vals:
        raise Refused(f"--{name} is empty")
    for v in vals:
        if not math.isfinite(v) or v < lo or v > hi or (lo_open and v <= lo):
            raise Refused(f"--{name}: {v:g} is out of range ({'>' if lo_open else '≥'} {lo:g}{f', ≤ {hi:g}' if hi < math.inf else ''})")
    if len(set(vals)) != len(vals):
        raise Refused(f"--{name} {text!r} repeats a value")
    return vals


def parse(argv):
    from . import __doc__ as doc

    a = _cli.parser("timbertruck montecarlo", doc)
    a.add_argument(
        "--scheduler",
        default=DEFAULTS["scheduler"],
        help="local (an embedded LocalCluster, default; a few cases run while it starts, on Linux in a forked copy of this process), serial (in-process, no Dask) or tcp://HOST:PORT (a running cluster)",
    )
    a.add_argument(
        "--connect-timeout",
        type=float,
        default=DEFAULTS["connect_timeout"],
        metavar="S",
        help="a cluster by address: how long to try to reach its scheduler before giving up, s (default 20)",
    )
    a.add_argument(
        "--workers", type=int, default=DEFAULTS["workers"], help="local cluster: workers, one thread each, in this process (default: cores)"
    )
    a.add_argument("--classes", default=DEFAULTS["classes"], help="ISO 8608 road classes, e.g. A,B,C")
    a.add_argument("--speeds", default=DEFAULTS["speeds"], help="speeds, m/s (default 50, 70, 90 km/h)")
    a.add_argument("--loads", default=DEFAULTS["loads"], help="load fractions 0..1")
    a.add_argument("--realisations", type=int, default=DEFAULTS["realisations"], help="road realisations per cell (seeds 1..N)")
    a.add_argument(
        "--spans",
        help="bridge spans, m; 0 = road only (axle loads without a bridge); default 0,10,20,30, "
        "with --bridge-modes 0 (0 only: the modes file is the bridge)",
    )
    a.add_argument(
        "--bridge-modes",
        metavar="FILE",
        help="the bridge by its modes (the design's JSON; `timbertruck modes` writes it from an OpenSees model) instead of the slab spans",
    )
    a.add_argument(
        "--section", type=float, help="with --bridge-modes: where the DAF is taken, m along the file's x_m (default: the middle)"
    )
    a.add_argument("--duration", type=float, default=DEFAULTS["duration"], help="length of a road-only case after the approach, s")
    a.add_argument("--tyre", default=DEFAULTS["tyre"], choices=["linear", "liftoff"], help="the report's linear tyre or unilateral contact")
    _cli.add_inputs(
        a,
        "TimberTruck.fmu",
        "a bridge FMU with the fixture's variable names (ours: Bridge.fmu); needed for spans > 0",
        "the `timbertruck` command, the native master (default: the one on PATH); needed for spans > 0",
    )
    a.add_argument("--out", default=DEFAULTS["out"], help="output directory (a rerun resumes)")
    a.add_argument("--no-plots", action="store_true", help="skip the figures")
    a.add_argument("--quiet", action="store_true", help="no progress bar")
    o = a.parse_args(argv)
    if o.fmu is None:
        a.error("--fmu is required")
    validate(o)
    return o


def validate(o):
    """Every option checked before any simulation."""
    classes = [c.strip().upper() for c in o.classes.split(",") if c.strip()]
    bad = [c for c in classes if c not in CLASSES or len(c) != 1]
    if not classes or bad:
        raise Refused(f"--classes {o.classes!r}: ISO 8608 classes are A..H")
    if len(set(classes)) != len(classes):
        raise Refused(f"--classes {o.classes!r} repeats a class")
    o.class_list = classes
    o.speed_list = _numbers(o.speeds, "speeds", 0.0, 60.0, lo_open=True)
    o.load_list = _numbers(o.loads, "loads", 0.0, 1.0)
    if o.spans is None:
        o.spans = DEFAULTS["modes_spans" if o.bridge_modes else "spans"]
    o.span_list = _numbers(o.spans, "spans", 0.0, 200.0)
    o.modes_doc = None
    if o.bridge_modes:
        if any(s > 0 for s in o.span_list):
            raise Refused(f"--spans {o.spans} with --bridge-modes: the modes file is the bridge; --spans may add road-only cases (0) only")
        o.modes_doc = _check_modes(o)
        o.span_list = sorted(set(o.span_list) | {o.modes_doc["x_m"][-1] - o.modes_doc["x_m"][0]})
    elif o.section is not None:
        raise Refused("--section needs --bridge-modes (a slab's DAF is taken at its middle)")
    if o.realisations < 1:
        raise Refused(f"--realisations {o.realisations}: at least 1")
    if not (math.isfinite(o.duration) and o.duration > 0):
        raise Refused(f"--duration {o.duration}: must be > 0 s")
    if o.workers < 1:
        raise Refused(f"--workers {o.workers}: at least 1")
    if not (math.isfinite(o.connect_timeout) and o.connect_timeout > 0):
        raise Refused(f"--connect-timeout {o.connect_timeout}: must be > 0 s")
    if o.scheduler not in ("local", "serial") and not o.scheduler.startswith(("tcp://", "tls://")):
        raise Refused(f"--scheduler {o.scheduler!r}: local, serial or tcp://HOST:PORT")
    if o.scheduler != "serial":
        extras.installed("distributed", "dask", f"Dask runs (--scheduler {o.scheduler}; --scheduler serial runs without Dask)")
    if not o.no_plots:
        extras.installed("matplotlib", "plots", "The figures (--no-plots skips them)")
    for name in ("fmu", "bridge_fmu", "master"):
        p = getattr(o, name)
        if p and not pathlib.Path(p).is_file():
            raise Refused(f"--{name.replace('_', '-')} {p}: no such file")
    if any(s > 0 for s in o.span_list):
        if not o.bridge_fmu:
            raise Refused("spans > 0 need --bridge-fmu")
        if not o.master:
            raise Refused("spans > 0 need the native master (--master)")
        _check_bridge(o.bridge_fmu)
    o.effects = _effects(o)


def _effects(o):
    """The bridge's load effects that cases.csv reports: Bridge.fmu's (a modes file's own, or
    the slab's M and V at midspan and reactions); none for a bridge FMU without effect1."""
    if not any(s > 0 for s in o.span_list) or "effect1" not in _variables(o.bridge_fmu)[1]:
        return ()
    if o.modes_doc is not None:
        return tuple(e["name"] for e in o.modes_doc.get("effects", []))
    return vbi.BEAM_EFFECTS


def _variables(fmu_path):
    from fmpy import read_model_description

    md = read_model_description(fmu_path)
    return md, {v.name: v for v in md.modelVariables}


def _check_bridge(path):
    _, v = _variables(path)
    need = [f"{p}{i}" for p in "Fxw" for i in AXLES] + ["w_mid", "L", "EI", "mu", "zeta", "x0"]
    missing = [n for n in need if n not in v]
    if missing:
        raise Refused(f"--bridge-fmu {path}: no variable {', '.join(missing)} (a bridge FMU needs the fixture's names)")


def _check_modes(o):
    """The modes file and the section, checked before any simulation by the bridge FMU itself
    (the one validator; its message names the problem); the file's JSON."""
    from fmpy import simulate_fmu

    _, v = _variables(o.bridge_fmu)
    if "modes_file" not in v or "x_out" not in v:
        raise Refused(f"--bridge-modes needs a bridge FMU with modes_file and x_out (ours: Bridge.fmu); {o.bridge_fmu} has not")
    if not pathlib.Path(o.bridge_modes).is_file():
        raise Refused(f"--bridge-modes {o.bridge_modes}: no such file")
    said = []
    start = {"modes_file": str(pathlib.Path(o.bridge_modes).resolve())}
    try:
        doc = json.loads(pathlib.Path(o.bridge_modes).read_text())
        length = doc["x_m"][-1] - doc["x_m"][0]
    except (ValueError, KeyError, IndexError, TypeError):
        doc, length = None, None
    if o.section is not None:
        if length is not None and not doc["x_m"][0] <= o.section <= doc["x_m"][-1]:
            raise Refused(f"--section {o.section:g}: outside the bridge's path, {doc['x_m'][0]:g} to {doc['x_m'][-1]:g} m along x_m")
        start["x_out"] = o.section - (doc["x_m"][0] if doc else 0.0)
    try:
        simulate_fmu(
            o.bridge_fmu,
            stop_time=1e-3,
            start_values=start,
            output=["w_out"],
            logger=lambda env, name, status, category, message: said.append(message.decode()),
        )
    except Exception:
        raise Refused(
            f"--bridge-modes {o.bridge_modes}: " + ("; ".join(m for m in said if "modes_file" in m) or "refused by the bridge FMU")
        ) from None
    return doc


@dataclasses.dataclass(frozen=True)
class Plan:
    """A run's validated options (the command line's text as given, and its values), and the
    FMU's ISO road node spacing, m. Built by `Plan.of` from the parsed options."""

    fmu: str
    bridge_fmu: str | None
    master: str | None
    bridge_modes: str | None
    modes_doc: dict | None
    section: float | None
    classes: str
    speeds: str
    loads: str
    spans: str
    class_list: tuple
    speed_list: tuple
    load_list: tuple
    span_list: tuple
    realisations: int
    duration: float
    tyre: str
    workers: int
    scheduler: str
    connect_timeout: float
    out: str
    no_plots: bool
    quiet: bool
    # the bridge's load effects (their columns in cases.csv)
    effects: tuple
    iso_dx: float

    @classmethod
    def of(cls, o, iso_dx):
        """The plan of options `o` (as `parse` returns them) with the FMU's road node spacing."""
        names = {f.name for f in dataclasses.fields(cls)} - {"iso_dx"}
        values = {k: getattr(o, k) for k in names}
        for k in ("class_list", "speed_list", "load_list", "span_list"):
            values[k] = tuple(values[k])
        return cls(iso_dx=iso_dx, **values)

    def signature(self):
        """What defines the results (a resumed run must have the same)."""
        return {k: getattr(self, k) for k in DEFINING}
