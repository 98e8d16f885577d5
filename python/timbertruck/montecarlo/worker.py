"""What a worker runs: a chunk of cases through the FMUs (road only: the truck FMU's own
statistics; with a bridge: one call of the native master), its inputs unpacked once per worker
process and machine."""

from __future__ import annotations

import atexit
import hashlib
import io
import os
import pathlib
import platform
import shutil
import subprocess
import tempfile
import threading
import zipfile

import numpy as np

from .. import vbi
from .plan import AXLES, CLASSES

# The columns of cases.csv: the case, then per axle group peak and minimum force (N), DLC and
# time without contact (s), then the midspan DAF (spans only).
CASE_COLUMNS = ["case_id", "class", "speed_m_s", "load", "realisation", "span_m"]
AXLE_COLUMNS = [f"{k}{i}" for i in AXLES for k in ("F_max", "F_min", "DLC", "t_off")]
COLUMNS = CASE_COLUMNS + AXLE_COLUMNS + ["F_static_max", "daf"]
EFFECT_FIGURES = ("max_dynamic", "max_static", "daf")


def columns(effects=()):
    """cases.csv's columns: COLUMNS, then per load effect of the bridge NAME_max_dynamic,
    NAME_max_static and NAME_daf (the design's definition; empty for road-only cases)."""
    return COLUMNS + [f"{n}_{k}" for n in effects for k in EFFECT_FIGURES]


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
    t_end = c.t_end
    fmu.setupExperiment(startTime=0.0, stopTime=t_end)
    fmu.setInteger([vr["road_profile"], vr["iso_class"], vr["road_seed"]], [5, CLASSES.index(c.cls) + 1, c.realisation])
    fmu.setBoolean([vr["tyre_liftoff"]], [c.liftoff])
    fmu.setReal([vr["Vx"], vr["load_fraction"], vr["stats_start"]], [c.speed, c.load, c.approach])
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


_SLAVES = threading.local()


def slave(truck_path):
    """This thread's instance of the unpacked truck FMU at `truck_path`, made once and reset
    between cases: loading the library and instantiating cost about 4 ms, a chunk holds about
    40 cases, and a worker runs many chunks. Freed at exit, or by `_drop` when a chunk fails
    (its state is then unknown)."""
    held = getattr(_SLAVES, "held", None)
    if held is None:
        held = _SLAVES.held = {}
    if truck_path not in held:
        from fmpy.fmi2 import FMU2Slave

        md = _description(truck_path)
        fmu = FMU2Slave(guid=md.guid, unzipDirectory=truck_path, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="mc")
        fmu.instantiate()
        atexit.register(fmu.freeInstance)
        held[truck_path] = fmu
    return held[truck_path]


def _drop(truck_path):
    fmu = getattr(_SLAVES, "held", {}).pop(truck_path, None)
    if fmu is not None:
        atexit.unregister(fmu.freeInstance)
        fmu.freeInstance()


def _road_only_chunk(truck_path, cases, effects=()):
    md = _description(truck_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    # cases.csv column ← the FMU's statistics output
    pairs = [
        (f"{k}{i}", f)
        for i in AXLES
        for k, f in (("F_max", f"F{i}_max"), ("F_min", f"F{i}_min"), ("DLC", f"DLC{i}"), ("t_off", f"t_off{i}"))
    ]
    names = [p[0] for p in pairs]
    wanted = [vr[p[1]] for p in pairs] + [vr[f"F{i}_static"] for i in AXLES]
    fmu = slave(truck_path)
    rows = []
    try:
        for c in cases:
            v = _road_only(fmu, vr, c, wanted)
            row = dict(zip(names, v[:16]))
            row["F_static_max"] = max(v[16:])
            row["daf"] = ""
            rows.append(_row(c, row, effects))
    except BaseException:
        _drop(truck_path)
        raise
    return rows


def _coupled_chunk(truck_file, bridge_file, master, cases, modes_file=None, effects=()):
    """Cases with a bridge: one call of the native master for the chunk (a bridge by modes
    reads the worker's copy of the file)."""
    with tempfile.TemporaryDirectory(dir=_cache_dir()) as tmp:
        tmp = pathlib.Path(tmp)
        lines = []
        for c in cases:
            truck = (
                f"Vx={c.speed!r} load_fraction={c.load!r} tyre_liftoff={int(c.liftoff)} road_profile=5 "
                f"iso_class={CLASSES.index(c.cls) + 1} road_seed={c.realisation}"
            )
            b = c.beam
            settings = {k: v for k, v in b.settings().items() if k != "n_modes"}
            if "modes_file" in settings:
                settings["modes_file"] = modes_file
            bset = " ".join(f'{k}="{v}"' if isinstance(v, str) else f"{k}={v!r}" for k, v in settings.items())
            lines.append(
                f"{c.case_id} | {truck} | {bset} | h={c.h!r} t_end={c.t_end!r} scheme=iterated stats_from={b.x0!r} stats_to={b.x0 + b.L!r}"
            )
        (tmp / "cases.txt").write_text("\n".join(lines) + "\n")
        r = subprocess.run(
            [
                master,
                "couple",
                "--cases",
                str(tmp / "cases.txt"),
                "--truck-fmu",
                truck_file,
                "--bridge-fmu",
                bridge_file,
                "--out",
                str(tmp / "h"),
                "--jobs",
                "1",
                "--quiet",
            ],
            capture_output=True,
            text=True,
        )
        if r.returncode != 0:
            raise RuntimeError(f"the native master failed: {r.stderr.strip()[-2000:]}")
        rows = []
        for c in cases:
            res = vbi.history_result(vbi.read_history(tmp / "h" / f"{c.case_id}.bin"))
            # The per-axle figures on the span: the master's window statistics (the FMU's
            # definition of DLC and time without contact, at the communication points).
            st = vbi.read_window_stats(tmp / "h" / f"{c.case_id}.stats.csv")
            row = {"F_static_max": float(np.max(res.static_loads)), "daf": vbi.daf(res)}
            for i in AXLES:
                s = st[(1, i)]
                row.update({f"F_max{i}": s["F_max"], f"F_min{i}": s["F_min"], f"DLC{i}": s["DLC"], f"t_off{i}": s["t_off"]})
            figures = vbi.effect_figures(res)
            for n in effects:
                row.update(zip((f"{n}_{k}" for k in EFFECT_FIGURES), figures[n]))
            rows.append(_row(c, row, effects))
        return rows


def _row(c, figures, effects=()):
    row = {"case_id": c.case_id, "class": c.cls, "speed_m_s": c.speed, "load": c.load, "realisation": c.realisation, "span_m": c.span}
    row.update(figures)
    return {k: _fmt(row.get(k, "")) for k in columns(effects)}


def _fmt(v):
    # repr: the shortest text that reads back to the same double (bit-for-bit comparisons).
    return repr(float(v)) if isinstance(v, (float, np.floating)) else str(v)


def run_chunk(payload, cases):
    """What a worker runs: a chunk of cases of one kind. `payload` holds the FMUs' and the
    master's bytes and hashes; they are unpacked once per worker."""
    if platform.system() != payload["system"] or platform.machine() != payload["machine"]:
        raise RuntimeError(
            f"this worker is {platform.system()} {platform.machine()}; the run was prepared on "
            f"{payload['system']} {payload['machine']} (the FMU binaries and the native master must match)"
        )
    truck = unpacked(payload["truck"], payload["truck_sha"], "fmu")
    road = [c for c in cases if not c.coupled]
    bridge = [c for c in cases if c.coupled]
    effects = payload.get("effects", ())
    rows = _road_only_chunk(truck, road, effects) if road else []
    if bridge:
        tf = unpacked(payload["truck"], payload["truck_sha"], "file")
        bf = unpacked(payload["bridge"], payload["bridge_sha"], "file")
        master = unpacked(payload["master"], payload["master_sha"], "file")
        modes = unpacked(payload["modes"], payload["modes_sha"], "file") if payload["modes"] else None
        rows += _coupled_chunk(tf, bf, master, bridge, modes, effects)
    return rows
