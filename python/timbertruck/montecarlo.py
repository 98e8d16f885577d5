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

import argparse
import csv
import hashlib
import io
import json
import math
import os
import pathlib
import platform
import shutil
import subprocess
import sys
import tempfile
import time
import zipfile

# One thread per worker process: BLAS threads of numpy would only compete with the workers.
for _v in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

import numpy as np  # noqa: E402

from . import _cli, extras, vbi  # noqa: E402

CLASSES = "ABCDEFGH"
DEFAULTS = dict(classes="A,B,C", speeds="13.89,19.44,25", loads="0,0.5,1", realisations=20, spans="0,10,20,30", modes_spans="0",
                duration=30.0, tyre="linear", workers=os.cpu_count() or 1, scheduler="local", out="montecarlo-output")
def coupling_step(speed, node):
    """Communication step of a coupled case, s: the whole number of the truck's ISO road node
    intervals (`node`, the FMU's iso_dx, of travel) nearest to 1 ms, so that every step is the
    same sequence of internal steps (a step ending between two road nodes costs the modal
    solution of its fractions: 1.3-13x a whole-interval step, `cargo xtask bench roads`)."""
    dt = node / speed
    return dt * max(1, round(1e-3 / dt))
AXLES = range(1, 5)
# The columns of cases.csv: the case, then per axle group peak and minimum force (N), DLC and
# time without contact (s), then the midspan DAF (spans only).
CASE_COLUMNS = ["case_id", "class", "speed_m_s", "load", "realisation", "span_m"]
AXLE_COLUMNS = [f"{k}{i}" for i in AXLES for k in ("F_max", "F_min", "DLC", "t_off")]
COLUMNS = CASE_COLUMNS + AXLE_COLUMNS + ["F_static_max", "daf"]
# The options that define the results (a resumed run must have the same).
DEFINING = ("classes", "speeds", "loads", "realisations", "spans", "duration", "tyre", "section")


class Refused(Exception):
    """A bad option or input: reported before any simulation."""


def _numbers(text, name, lo=-math.inf, hi=math.inf, lo_open=False):
    try:
        vals = [float(x) for x in str(text).split(",") if x.strip()]
    except ValueError:
        raise Refused(f"--{name} {text!r}: expected comma-separated numbers")
    if not vals:
        raise Refused(f"--{name} is empty")
    for v in vals:
        if not math.isfinite(v) or v < lo or v > hi or (lo_open and v <= lo):
            raise Refused(f"--{name}: {v:g} is out of range ({'>' if lo_open else '≥'} {lo:g}{f', ≤ {hi:g}' if hi < math.inf else ''})")
    if len(set(vals)) != len(vals):
        raise Refused(f"--{name} {text!r} repeats a value")
    return vals


def parse(argv):
    a = _cli.parser("timbertruck montecarlo", __doc__)
    a.add_argument("--scheduler", default=DEFAULTS["scheduler"],
                   help="local (an embedded LocalCluster, default), serial (in-process, no Dask) or tcp://HOST:PORT (a running cluster)")
    a.add_argument("--workers", type=int, default=DEFAULTS["workers"], help="local cluster: worker processes, one thread each (default: cores)")
    a.add_argument("--classes", default=DEFAULTS["classes"], help="ISO 8608 road classes, e.g. A,B,C")
    a.add_argument("--speeds", default=DEFAULTS["speeds"], help="speeds, m/s (default 50, 70, 90 km/h)")
    a.add_argument("--loads", default=DEFAULTS["loads"], help="load fractions 0..1")
    a.add_argument("--realisations", type=int, default=DEFAULTS["realisations"], help="road realisations per cell (seeds 1..N)")
    a.add_argument("--spans", help="bridge spans, m; 0 = road only (axle loads without a bridge); default 0,10,20,30, "
                   "with --bridge-modes 0 (0 only: the modes file is the bridge)")
    a.add_argument("--bridge-modes", metavar="FILE", help="the bridge by its modes (the design's JSON; `timbertruck modes` writes it "
                   "from an OpenSees model) instead of the slab spans")
    a.add_argument("--section", type=float, help="with --bridge-modes: where the DAF is taken, m along the file's x_m (default: the middle)")
    a.add_argument("--duration", type=float, default=DEFAULTS["duration"], help="length of a road-only case after the approach, s")
    a.add_argument("--tyre", default=DEFAULTS["tyre"], choices=["linear", "liftoff"], help="the report's linear tyre or unilateral contact")
    _cli.add_inputs(a, "TimberTruck.fmu", "a bridge FMU with the fixture's variable names (ours: Bridge.fmu); needed for spans > 0",
                    "the `timbertruck` command, the native master (default: the one on PATH); needed for spans > 0")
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
    if o.scheduler not in ("local", "serial") and not o.scheduler.startswith(("tcp://", "tls://")):
        raise Refused(f"--scheduler {o.scheduler!r}: local, serial or tcp://HOST:PORT")
    if o.scheduler != "serial":
        extras.require("distributed", "dask", f"Dask runs (--scheduler {o.scheduler}; --scheduler serial runs without Dask)")
    if not o.no_plots:
        extras.require("matplotlib", "plots", "The figures (--no-plots skips them)")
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
        simulate_fmu(o.bridge_fmu, stop_time=1e-3, start_values=start, output=["w_out"],
                     logger=lambda env, name, status, category, message: said.append(message.decode()))
    except Exception:
        raise Refused(f"--bridge-modes {o.bridge_modes}: " + ("; ".join(m for m in said if "modes_file" in m) or "refused by the bridge FMU"))
    return doc


# ----- the grid ------------------------------------------------------------------------------

def approach_time(fmu_path, load):
    """Seconds until the truck's slowest mode has decayed to e^-7 (≈ 0.1 %) of its start:
    7/min|Re λ| of the FMU's eigenvalues at this load, rounded up to 0.5 s; and the FMU's ISO
    road node spacing (iso_dx), m."""
    from fmpy import extract
    from fmpy.fmi2 import FMU2Slave
    md, v = _variables(fmu_path)
    d = extract(fmu_path)
    try:
        f = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="eig")
        f.instantiate()
        f.setupExperiment(startTime=0.0)
        f.setReal([v["load_fraction"].valueReference], [load])
        f.enterInitializationMode()
        f.exitInitializationMode()
        re = f.getReal([v[f"eig_re{k:02d}"].valueReference for k in range(1, 21)])
        iso_dx = f.getReal([v["iso_dx"].valueReference])[0]
        f.terminate()
        f.freeInstance()
    finally:
        shutil.rmtree(d, ignore_errors=True)
    slowest = min(-r for r in re)
    return math.ceil(2.0 * 7.0 / slowest) / 2.0, iso_dx


def case_id(cls, speed, load, span, r):
    return f"{cls}_v{speed:g}_l{load:g}_s{span:g}_r{r}"


def make_cases(o, approach, s4):
    """The grid in its order: class, speed, load, span, realisation. A case carries its end
    time and, with a span, its bridge (the slab rule, its left support where the approach
    ends: s4 is the truck's last axle group behind its front) and its communication step."""
    cases = []
    for cls in o.class_list:
        for v in o.speed_list:
            for load in o.load_list:
                for span in o.span_list:
                    a = approach[load]
                    c = dict(cls=cls, speed=v, load=load, span=span, approach=a, duration=o.duration, liftoff=o.tyre == "liftoff",
                             node=o.iso_dx)
                    if span > 0:
                        beam = (vbi.Beam.from_modes(o.bridge_fmu, o.bridge_modes, x0=v * a, section=o.section) if o.bridge_modes
                                else vbi.slab_beam(span, x0=v * a))
                        c.update(beam=beam, t_end=a + (span + s4) / v + 0.1, h=coupling_step(v, o.iso_dx))
                    else:
                        c.update(t_end=a + o.duration)
                    for r in range(1, o.realisations + 1):
                        cases.append(dict(c, case_id=case_id(cls, v, load, span, r), realisation=r))
    return cases


# ----- on a worker ---------------------------------------------------------------------------

_UNPACKED = {}


def _cache_dir():
    d = pathlib.Path(tempfile.gettempdir()) / f"timbertruck-mc-{os.getuid() if hasattr(os, 'getuid') else 0}"
    d.mkdir(parents=True, exist_ok=True)
    return d


def unpacked(data: bytes, sha: str, kind: str) -> str:
    """The FMU (kind 'fmu': its extracted folder; 'file': the bytes as an executable file)
    from its content, once per worker process and machine (keyed by the SHA-256)."""
    key = (sha, kind)
    if key in _UNPACKED:
        return _UNPACKED[key]
    if hashlib.sha256(data).hexdigest() != sha:
        raise RuntimeError(f"{kind} content does not match its hash {sha}")
    final = _cache_dir() / f"{sha}.{kind}"
    if not final.exists():
        tmp = pathlib.Path(tempfile.mkdtemp(dir=_cache_dir()))
        if kind == "fmu":
            with zipfile.ZipFile(io.BytesIO(data)) as z:
                z.extractall(tmp / "x")
            src = tmp / "x"
        else:
            src = tmp / "x"
            src.write_bytes(data)
            src.chmod(0o755)
        try:
            os.replace(src, final)  # atomic: another process may have won the race
        except OSError:
            if not final.exists():
                raise
        shutil.rmtree(tmp, ignore_errors=True)
    _UNPACKED[key] = str(final)
    return str(final)


def _set_up(fmu, vr, c):
    """A road-only case on an instantiated FMU2Slave, initialized; returns its end time."""
    t_end = c["t_end"]
    fmu.setupExperiment(startTime=0.0, stopTime=t_end)
    fmu.setInteger([vr["road_profile"], vr["iso_class"], vr["road_seed"]], [5, CLASSES.index(c["cls"]) + 1, c["realisation"]])
    fmu.setBoolean([vr["tyre_liftoff"]], [c["liftoff"]])
    fmu.setReal([vr["Vx"], vr["load_fraction"], vr["stats_start"]], [c["speed"], c["load"], c["approach"]])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    return t_end


def _road_only(fmu, vr, c, statics):
    """One road-only case: one doStep; the statistics outputs `statics` (reset afterwards)."""
    t_end = _set_up(fmu, vr, c)
    fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=t_end)
    vals = fmu.getReal(statics)
    fmu.terminate()
    fmu.reset()
    return vals


_DESCRIPTIONS = {}


def _description(path):
    """The model description of an unpacked FMU, parsed once per worker (~30 ms a time)."""
    if path not in _DESCRIPTIONS:
        from fmpy import read_model_description
        _DESCRIPTIONS[path] = read_model_description(path)
    return _DESCRIPTIONS[path]


def _road_only_chunk(truck_path, cases):
    from fmpy.fmi2 import FMU2Slave
    md = _description(truck_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    # cases.csv column ← the FMU's statistics output
    pairs = [(f"{k}{i}", f) for i in AXLES for k, f in (("F_max", f"F{i}_max"), ("F_min", f"F{i}_min"), ("DLC", f"DLC{i}"), ("t_off", f"t_off{i}"))]
    names = [p[0] for p in pairs]
    wanted = [vr[p[1]] for p in pairs] + [vr[f"F{i}_static"] for i in AXLES]
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=truck_path, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="mc")
    fmu.instantiate()
    rows = []
    try:
        for c in cases:
            v = _road_only(fmu, vr, c, wanted)
            row = dict(zip(names, v[:16]))
            row["F_static_max"] = max(v[16:])
            row["daf"] = ""
            rows.append(_row(c, row))
    finally:
        fmu.freeInstance()
    return rows


def _coupled_chunk(truck_file, bridge_file, master, cases, modes_file=None):
    """Cases with a bridge: one call of the native master for the chunk (a bridge by modes
    reads the worker's copy of the file)."""
    with tempfile.TemporaryDirectory(dir=_cache_dir()) as tmp:
        tmp = pathlib.Path(tmp)
        lines = []
        for c in cases:
            truck = (f"Vx={c['speed']!r} load_fraction={c['load']!r} tyre_liftoff={int(c['liftoff'])} road_profile=5 "
                     f"iso_class={CLASSES.index(c['cls']) + 1} road_seed={c['realisation']}")
            b = c["beam"]
            settings = {k: v for k, v in b.settings().items() if k != "n_modes"}
            if "modes_file" in settings:
                settings["modes_file"] = modes_file
            bset = " ".join(f'{k}="{v}"' if isinstance(v, str) else f"{k}={v!r}" for k, v in settings.items())
            lines.append(f"{c['case_id']} | {truck} | {bset} | h={c['h']!r} t_end={c['t_end']!r} scheme=iterated stats_from={b.x0!r} stats_to={b.x0 + b.L!r}")
        (tmp / "cases.txt").write_text("\n".join(lines) + "\n")
        r = subprocess.run([master, "couple", "--cases", str(tmp / "cases.txt"), "--truck-fmu", truck_file, "--bridge-fmu", bridge_file,
                            "--out", str(tmp / "h"), "--jobs", "1", "--quiet"], capture_output=True, text=True)
        if r.returncode != 0:
            raise RuntimeError(f"the native master failed: {r.stderr.strip()[-2000:]}")
        rows = []
        for c in cases:
            res = vbi.history_result(vbi.read_history(tmp / "h" / f"{c['case_id']}.bin"))
            # The per-axle figures on the span: the master's window statistics (the FMU's
            # definition of DLC and time without contact, at the communication points).
            st = vbi.read_window_stats(tmp / "h" / f"{c['case_id']}.stats.csv")
            row = {"F_static_max": float(np.max(res.static_loads)), "daf": vbi.daf(res)}
            for i in AXLES:
                s = st[(1, i)]
                row.update({f"F_max{i}": s["F_max"], f"F_min{i}": s["F_min"], f"DLC{i}": s["DLC"], f"t_off{i}": s["t_off"]})
            rows.append(_row(c, row))
        return rows


def _row(c, figures):
    row = {"case_id": c["case_id"], "class": c["cls"], "speed_m_s": c["speed"], "load": c["load"],
           "realisation": c["realisation"], "span_m": c["span"]}
    row.update(figures)
    return {k: _fmt(row[k]) for k in COLUMNS}


def _fmt(v):
    # repr: the shortest text that reads back to the same double (bit-for-bit comparisons).
    return repr(float(v)) if isinstance(v, (float, np.floating)) else str(v)


def run_chunk(payload, cases):
    """What a worker runs: a chunk of cases of one kind. `payload` holds the FMUs' and the
    master's bytes and hashes; they are unpacked once per worker."""
    if platform.system() != payload["system"] or platform.machine() != payload["machine"]:
        raise RuntimeError(f"this worker is {platform.system()} {platform.machine()}; the run was prepared on "
                           f"{payload['system']} {payload['machine']} (the FMU binaries and the native master must match)")
    truck = unpacked(payload["truck"], payload["truck_sha"], "fmu")
    road = [c for c in cases if c["span"] == 0]
    bridge = [c for c in cases if c["span"] > 0]
    rows = _road_only_chunk(truck, road) if road else []
    if bridge:
        tf = unpacked(payload["truck"], payload["truck_sha"], "file")
        bf = unpacked(payload["bridge"], payload["bridge_sha"], "file")
        master = unpacked(payload["master"], payload["master_sha"], "file")
        modes = unpacked(payload["modes"], payload["modes_sha"], "file") if payload["modes"] else None
        rows += _coupled_chunk(tf, bf, master, bridge, modes)
    return rows


# ----- the client ----------------------------------------------------------------------------

def _payload(o):
    def blob(p):
        if not p:
            return None, None
        b = pathlib.Path(p).read_bytes()
        return b, hashlib.sha256(b).hexdigest()
    p = {"system": platform.system(), "machine": platform.machine()}
    for k, path in (("truck", o.fmu), ("bridge", o.bridge_fmu), ("master", o.master), ("modes", o.bridge_modes)):
        p[k], p[f"{k}_sha"] = blob(path)
    return p


def _package_zip(folder):
    """This package as a zip that a Dask worker puts on its sys.path."""
    here = pathlib.Path(__file__).resolve().parent
    z = folder / "timbertruck.zip"
    with zipfile.ZipFile(z, "w") as f:
        for p in sorted(here.glob("*.py")):
            f.write(p, f"timbertruck/{p.name}")
    return str(z)


def cost(c):
    """Estimated seconds of a case, to balance the chunks (a rough figure; only ratios
    matter): ~0.2 µs per internal step of the road-only FMU (one per ISO road node, the FMU's
    iso_dx), ~12 µs per coupled 1 ms step (both FMUs, the iterated master)."""
    return c["t_end"] * c["speed"] / c["node"] * 2e-7 if c["span"] == 0 else c["t_end"] / c["h"] * 12e-6


def chunks(cases, target=0.3):
    """Chunks of about `target` seconds of work (small enough to balance the workers, large
    enough that Dask's per-task cost, ~1 ms, does not matter), one kind each. Ordered by kind
    and realisation (case order within): the FMU computes a seed's road once per process and
    keeps the last two, so the cases of one realisation — every class, speed, load and span —
    share it within a chunk."""
    out, cur, total, kind = [], [], 0.0, None
    for c in sorted(cases, key=lambda c: (c["span"] > 0, c["realisation"])):
        k = c["span"] > 0
        dc = cost(c)
        if cur and (k != kind or total + dc > target):
            out.append(cur)
            cur, total = [], 0.0
        cur.append(c)
        total += dc
        kind = k
    if cur:
        out.append(cur)
    return out


def read_done(path):
    """Rows already in cases.csv (a torn last line from an interrupted run is dropped)."""
    done = {}
    if not path.is_file():
        return done
    text = path.read_text()
    lines = text.splitlines(keepends=True)
    if lines and not lines[-1].endswith("\n"):
        lines = lines[:-1]
    rows = list(csv.DictReader(lines))
    for r in rows:
        if None not in r and all(r.get(k) is not None for k in COLUMNS):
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
        print(f"\r[{'#' * fill}{'.' * (width - fill)}] {self.done}/{self.total} cases, {rate:.1f} cases/s, {left:.0f} s left   ",
              end="", file=sys.stderr, flush=True)

    def close(self):
        if not self.quiet:
            print(file=sys.stderr)


def connect(o):
    """The Dask client of --scheduler (local: an embedded cluster)."""
    from dask.distributed import Client, LocalCluster
    if o.scheduler == "local":
        cluster = LocalCluster(n_workers=o.workers, threads_per_worker=1, processes=True, dashboard_address=None,
                               silence_logs=40)
        return Client(cluster), cluster
    try:
        return Client(o.scheduler, timeout="20s"), None
    except (OSError, TimeoutError) as e:
        raise Refused(f"cannot reach the Dask scheduler at {o.scheduler} within 20 s ({e}); start one with "
                      f"`target/venv/bin/dask scheduler` and workers with `target/venv/bin/dask worker {o.scheduler}`")


def run(o):
    out = pathlib.Path(o.out)
    out.mkdir(parents=True, exist_ok=True)
    signature = {k: getattr(o, k) for k in DEFINING}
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
    approach = {load: approach_time(o.fmu, load) for load in o.load_list}
    o.iso_dx = next(iter(approach.values()))[1]
    approach = {k: a for k, (a, _) in approach.items()}
    cases = make_cases(o, approach, vbi.axle_offsets(o.fmu)[3])
    done = read_done(csv_path)
    todo = [c for c in cases if c["case_id"] not in done]
    prog = Progress(len(cases), len(cases) - len(todo), o.quiet)
    t0 = time.perf_counter()
    fresh = not csv_path.is_file() or not done
    with open(csv_path, "w" if fresh else "a", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=COLUMNS, lineterminator="\n")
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
                from dask.distributed import as_completed
                client, cluster = connect(o)
                try:
                    # The workers get this package as a zip (a cluster's workers need not have it).
                    with tempfile.TemporaryDirectory() as ztmp:
                        client.upload_file(_package_zip(pathlib.Path(ztmp)))
                    data = client.scatter(payload, broadcast=True)
                    futures = [client.submit(run_chunk, data, part, pure=False, retries=3) for part in parts]
                    for fut in as_completed(futures):
                        take(fut.result())
                finally:
                    client.close()
                    if cluster is not None:
                        cluster.close()
    prog.close()
    wall = time.perf_counter() - t0
    # In case order: the same text whatever the engine and the interruptions.
    ordered = [done[c["case_id"]] for c in cases]
    tmp = csv_path.with_suffix(".tmp")
    with open(tmp, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=COLUMNS, lineterminator="\n")
        w.writeheader()
        w.writerows(ordered)
    os.replace(tmp, csv_path)
    stats = statistics(ordered)
    write_statistics(out / "statistics.csv", stats)
    figures = [] if o.no_plots else plot(out, ordered, stats, o.master, by_modes=bool(o.bridge_modes))
    write_report(out / "report.html", o, stats, figures, len(todo), wall, approach)
    print(f"{len(cases)} cases ({len(todo)} run now in {wall:.1f} s): {csv_path}, {out / 'statistics.csv'}, {out / 'report.html'}")
    return ordered


# ----- statistics, plots, report -------------------------------------------------------------

STAT_COLUMNS = ["class", "speed_m_s", "load", "span_m", "quantity", "n", "mean", "std", "p5", "p50", "p95", "max"]


def statistics(rows):
    """Per cell (class, speed, load, span) over the realisations: n, mean, sample std, the
    5/50/95 % fractiles (linear interpolation, numpy's default) and the max of the DAF (spans)
    and of the peak axle load (the largest of the four groups' peaks), N."""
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
        for i in AXLES:
            qs.append((f"DLC{i}", np.array([float(r[f"DLC{i}"]) for r in rs])))
        for name, x in qs:
            p5, p50, p95 = np.percentile(x, [5, 50, 95])
            out.append(dict(zip(STAT_COLUMNS, [key[0], key[1], key[2], key[3], name, len(x), float(np.mean(x)),
                                               float(np.std(x, ddof=1)) if len(x) > 1 else 0.0, float(p5), float(p50),
                                               float(p95), float(np.max(x))])))
    return out


def write_statistics(path, stats):
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=STAT_COLUMNS, lineterminator="\n")
        w.writeheader()
        for s in stats:
            w.writerow({k: _fmt(v) if isinstance(v, float) else v for k, v in s.items()})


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
        fig, axes = plt.subplots(1, len(classes), figsize=(4.5 * len(classes), 3.8), sharey=True, squeeze=False)
        for ax, cls in zip(axes[0], classes):
            draw(ax, cls)
            ax.set_title(f"ISO 8608 class {cls}")
            ax.set_xlabel(xlabel)
            ax.grid(alpha=0.3)
        axes[0][0].set_ylabel(ylabel)
        axes[0][-1].legend(fontsize=7)
        fig.suptitle(title, fontsize=10)
        fig.tight_layout()
        figs.append(name)
        fig.savefig(out / name, dpi=110)
        plt.close(fig)

    def fractiles(ax, sel, x, label):
        """The median and the 5–95 % fractiles of the DAF statistics `sel` at x."""
        ax.errorbar(x, [s["p50"] for s in sel], yerr=[[s["p50"] - s["p5"] for s in sel], [s["p95"] - s["p50"] for s in sel]],
                    marker="o", capsize=3, label=label)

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
                x = [max(float(r[f"F_max{i}"]) for i in AXLES) / 1e3 for r in rows
                     if r["class"] == cls and float(r["speed_m_s"]) == v and float(r["load"]) == load and float(r["span_m"]) == 0]
                if x:
                    # Empirical distribution: readable for 5 realisations and for 5000.
                    x = np.sort(x)
                    ax.step(x, np.arange(1, len(x) + 1) / len(x), where="post", label=f"{v * 3.6:.0f} km/h, load {load:g}")

    if spans and by_modes:
        # One bridge: the DAF at its section against speed. No eq. 1 line: a continuous
        # bridge's determinant length is the engineer's choice, not its length.
        per_class(daf_by_speed, "speed, km/h", "DAF at the section",
                  "DAF at the bridge's section over the realisations: median, 5–95 % bars", "daf_vs_speed.png")
    elif spans:
        per_class(daf_by_span, "span, m", "midspan DAF",
                  "Midspan DAF over the realisations: median, 5–95 % bars; dashed: Trafikverket eq. 1 at each speed", "daf_vs_span.png")
    per_class(peak_loads, "kN", "fraction of realisations ≤ x",
              "Peak axle-group load (the largest of the four groups' peaks), road only: empirical distribution",
              "peak_load_distribution.png")
    return figs


def headline(stats, daf_name="midspan DAF"):
    """What an engineer asks first, as HTML: per class the largest 95 % fractile of the
    midspan DAF (a bridge by modes: at its section; over speeds, loads and spans) and of the
    DLC (over the axle groups too)."""
    import html
    lines = []
    for cls in sorted({s["class"] for s in stats}):
        parts = []
        for what, pick in ((daf_name, lambda s: s["quantity"] == "daf"), ("DLC", lambda s: s["quantity"].startswith("DLC"))):
            sel = [s for s in stats if s["class"] == cls and pick(s)]
            if sel:
                w = max(sel, key=lambda s: s["p95"])
                where = f"{w['speed_m_s'] * 3.6:.0f} km/h, load {w['load']:g}" + (f", {w['span_m']:g} m span" if w["span_m"] > 0 else ", road only")
                parts.append(f"{what} <b>{w['p95']:.3f}</b> (95 % fractile; {html.escape(where)}{', ' + w['quantity'] if what == 'DLC' else ''})")
        lines.append(f"<li>Class {html.escape(cls)}: " + "; ".join(parts) + "</li>")
    return "<h2>Largest figures</h2><ul>" + "".join(lines) + "</ul>\n"


def bridges(o):
    """The sentence of the report that says what the bridges were."""
    import html
    if not o.bridge_modes:
        return "Bridges: a reinforced-concrete slab per span (7 m wide, depth 0.06·L, E = 35 GPa, one wheel line's half; damping by EN 1991-2)."
    d = o.modes_doc
    at = f"{o.section:g} m along x_m" if o.section is not None else f"the middle, {(d['x_m'][0] + d['x_m'][-1]) / 2:g} m along x_m"
    return (f"Bridge: the {len(d['modes'])} modes of {html.escape(os.path.basename(o.bridge_modes))} "
            f"({html.escape(str(d.get('source', '')))}), {d['x_m'][-1] - d['x_m'][0]:g} m of path; the DAF at {at}; "
            f"the static reference the modal static sum of the same modes.")


def write_report(path, o, stats, figures, n_run, wall, approach):
    import html
    rows = "".join("<tr>" + "".join(f"<td>{html.escape(f'{s[k]:.4g}' if isinstance(s[k], float) else str(s[k]))}</td>" for k in STAT_COLUMNS) + "</tr>\n"
                   for s in stats)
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
    grid = ["--classes", "A,B,C", "--speeds", "13.89,19.44,25", "--loads", "0,0.5,1", "--realisations", str(o.realisations),
            "--spans", "0", "--duration", "30", "--no-plots", "--quiet"]
    n = 27 * o.realisations
    # Floor: the doStep calls alone, in this process.
    opts = parse(["--fmu", o.fmu] + grid)
    approach = {load: approach_time(o.fmu, load) for load in opts.load_list}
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
    one = ["--classes", "A", "--speeds", "20", "--loads", "1", "--realisations", "1", "--spans", "0", "--duration", "0.01",
           "--no-plots", "--quiet"]
    with tempfile.TemporaryDirectory() as tmp:
        for name, sched in (("serial", ["--scheduler", "serial"]), ("local", ["--scheduler", "local", "--workers", "2"])):
            for what, g, into in (("start", one, starts), ("grid", grid, walls)):
                out = pathlib.Path(tmp) / f"{name}-{what}"
                t0 = time.perf_counter()
                subprocess.run([sys.executable, "-m", "timbertruck.montecarlo", "--fmu", o.fmu, "--out", str(out)] + g + sched, check=True, stdout=subprocess.DEVNULL)
                into[name] = time.perf_counter() - t0
    per_case = floor / n
    print(f"road-only Monte Carlo, {n} cases of 30 s (+ approach {', '.join(f'{v:g} s' for v in approach.values())}), linear tyre, ISO road nodes 20 mm:")
    print(f"  floor: the FMU's fmi2DoStep alone {per_case * 1e3:.2f} ms per case = {1 / per_case:.0f} cases/s")
    s = walls["serial"]
    print(f"  serial, a fresh process: {s:.2f} s = {n / s:.0f} cases/s = {s / floor:.2f}× the floor "
          f"(start-up, a 1-case run: {starts['serial']:.2f} s)")
    l2 = walls["local"]
    work_s, work_l = s - starts["serial"], l2 - starts["local"]
    print(f"  local cluster, 2 workers, a fresh process: {l2:.2f} s = {n / l2:.0f} cases/s; start-up (a 1-case run) {starts['local']:.2f} s")
    print(f"  parallel efficiency (serial time / (2 × cluster time)): {s / (2 * l2) * 100:.0f} % with start-up, "
          f"{work_s / (2 * work_l) * 100:.0f} % without")
    print(f"  a 100,000-case road-only study: {1e5 * work_s / n / 3600:.2f} core-hours, e.g. {1e5 * work_s / n / 64 / 60:.1f} min on 64 workers")


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if "--bench" in argv:
        bench(argv)
        return 0
    try:
        o = parse(argv)
        run(o)
    except (Refused, extras.MissingExtra) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    # Run as the package's module, so that the workers find run_chunk as
    # timbertruck.montecarlo.run_chunk (not as __main__'s).
    from timbertruck import montecarlo
    sys.exit(montecarlo.main())
