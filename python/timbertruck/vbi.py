"""Vehicle–bridge helpers of the bridge study and the Monte Carlo: the simply supported beam
the bridge FMUs model (its defaults read from the Bridge FMU), the span rule for a family of
concrete slab bridges, Trafikverket's dynamic amplification (report eq. 1, from the
`timbertruck` command), the native master's history files and the midspan dynamic
amplification of a run.

What is defined in Rust stays there: the beam's defaults (Bridge.fmu's start values), the
static midspan deflection (the master's `w_mid_static` column), eq. 1 (`timbertruck
trafikverket`) and the force statistics (the master's window statistics).

SI units; deflections downward positive, forces positive in compression.
"""

from __future__ import annotations

import math
import pathlib
import subprocess
import zipfile
from dataclasses import dataclass, field

import numpy as np

SCHEMES = ("jacobi", "gauss-seidel", "iterated")
# Bridge.fmu's effects of the beam (`sections` = 0), in the order of effect1..effect4: the
# moment and the shear at x_out, the reactions (the master's history names them so).
BEAM_EFFECTS = ("M_out", "V_out", "R_left", "R_right")
MAX_EFFECTS = 8  # effect1..effect8


def beam_section_names(L: float, n: int) -> list:
    """Bridge.fmu's names of the beam's moments at n sections k·L/(n + 1) (`sections` = n)."""
    return [f"M_x{_short(round(k * L / (n + 1), 3))}" for k in range(1, n + 1)]


def _short(x: float) -> str:
    # Rust's `{}` of an f64: the shortest text that reads back, without a trailing ".0"
    t = repr(float(x))
    return t[:-2] if t.endswith(".0") else t


def axle_offsets(fmu_path) -> list:
    """s1..s4 (m behind the vehicle front) from the truck FMU's own description."""
    from fmpy import read_model_description

    v = {x.name: x for x in read_model_description(fmu_path).modelVariables}
    return [float(v[f"s{i}"].start) for i in range(1, 5)]


@dataclass(frozen=True)
class Beam:
    """Simply supported Euler–Bernoulli beam (the bridge FMUs' parameters, SI units); the
    defaults of our Bridge FMU by `Beam.from_fmu`."""

    L: float  # span, m
    EI: float  # bending stiffness, N·m²
    mu: float  # mass per length, kg/m
    zeta: float  # modal damping ratio
    x0: float = 20.0  # road coordinate of the left support (a modes file's x_m[0]), m
    modes: int = 10
    # A bridge by modes: Bridge.fmu's modes_file (then L is the path's length, modes and f1
    # the file's) and the section where the DAF is taken, m from the path's start (None: the
    # middle).
    modes_file: str = ""
    f1_hz: float | None = None
    section: float | None = None
    path_start: float = 0.0  # x_m[0] of a modes file (its coordinates along the path), m
    # the beam's effects (Bridge.fmu's `sections`): 0, M and V at the section and the
    # reactions; n, the moment at n sections (an envelope)
    sections: int = 0
    # a modes file's effects: [(name, kind, unit, at_m or None)]
    file_effects: tuple = ()

    def effect_names(self) -> list:
        """The names of the effects Bridge.fmu gives for this bridge (effect1, effect2, …)."""
        if self.modes_file:
            return [e[0] for e in self.file_effects]
        return beam_section_names(self.L, self.sections) if self.sections else list(BEAM_EFFECTS)

    def effect_kinds(self) -> dict:
        """name → (kind, unit)."""
        if self.modes_file:
            return {e[0]: (e[1], e[2]) for e in self.file_effects}
        if self.sections:
            return {n: ("moment", "N.m") for n in self.effect_names()}
        return dict(zip(BEAM_EFFECTS, [("moment", "N.m"), ("shear", "N"), ("reaction", "N"), ("reaction", "N")]))

    def envelope_sections(self) -> list:
        """[(name, section m along the path)] of the moments along the span: the beam's
        sections, or a modes file's moment effects that give `at_m`."""
        if self.modes_file:
            return [(e[0], e[3]) for e in self.file_effects if e[1] == "moment" and e[3] is not None]
        if not self.sections:
            return []
        return list(zip(self.effect_names(), [k * self.L / (self.sections + 1) for k in range(1, self.sections + 1)]))

    @classmethod
    def from_fmu(cls, bridge_fmu, **overrides) -> "Beam":
        """The bridge FMU's start values (our Bridge.fmu: the report's 10 m bridge), with
        `overrides`."""
        from fmpy import read_model_description

        v = {x.name: x for x in read_model_description(bridge_fmu).modelVariables}
        start = {k: float(v[k].start) for k in ("L", "EI", "mu", "zeta", "x0")}
        if "n_modes" in v:
            start["modes"] = int(v["n_modes"].start)
        return cls(**{**start, **overrides})

    @classmethod
    def from_modes(cls, bridge_fmu, modes_file, x0: float = 20.0, section: float | None = None) -> "Beam":
        """A bridge given by a modes file (the design's JSON) on Bridge.fmu: L the path's length,
        `section` in m along x_m (None: the middle)."""
        import json
        import os

        d = json.loads(open(modes_file).read())
        x = d["x_m"]
        at = None if section is None else section - x[0]
        effects = tuple((e["name"], e["kind"], e["unit"], e.get("at_m")) for e in d.get("effects", []))
        return cls.from_fmu(
            bridge_fmu,
            L=x[-1] - x[0],
            x0=x0,
            modes=len(d["modes"]),
            modes_file=os.path.abspath(modes_file),
            f1_hz=float(d["modes"][0]["f_hz"]),
            section=at,
            path_start=float(x[0]),
            file_effects=effects,
        )

    def omega(self) -> np.ndarray:
        j = np.arange(1, self.modes + 1)
        return (j * math.pi / self.L) ** 2 * math.sqrt(self.EI / self.mu)

    def f1(self) -> float:
        return self.f1_hz if self.f1_hz is not None else self.omega()[0] / (2 * math.pi)

    def settings(self) -> dict:
        """The beam as bridge FMU parameter values (the fixture's names; a bridge by modes adds
        modes_file, a section x_out)."""
        s = {"L": self.L, "EI": self.EI, "mu": self.mu, "zeta": self.zeta, "x0": self.x0, "n_modes": self.modes}
        # (path_start and f1_hz are read from the file; they are not settings of the FMU)
        if self.modes_file:
            s["modes_file"] = self.modes_file
        if self.section is not None:
            s["x_out"] = self.section
        if self.sections:
            s["sections"] = self.sections
        return s

    def case_settings(self) -> str:
        """The bridge part of a `timbertruck couple` case line (texts in double quotes)."""
        return " ".join(f'{k}="{v}"' if isinstance(v, str) else f"{k}={v!r}" for k, v in self.settings().items())


def slab_beam(span: float, x0: float = 20.0) -> Beam:
    """One wheel line's share of a solid reinforced-concrete slab bridge of the given span (the
    rule of the platoon and Monte Carlo studies): 7 m wide, depth 0.06·span (0.6 m at the
    report's 10 m), E = 35 GPa, 2500 kg/m³, half of its EI and mass per length; damping by
    EN 1991-2's lower bound for reinforced concrete, 1.5 + 0.07·(20 − L) % below 20 m, 1.5 %
    above; 10 modes."""
    depth, width = 0.06 * span, 7.0
    zeta = (1.5 + 0.07 * max(20.0 - span, 0.0)) / 100.0
    return Beam(L=span, EI=35e9 * width * depth**3 / 12 / 2, mu=2500.0 * width * depth / 2, zeta=zeta, x0=x0, modes=10)


def trafikverket_daf(master, v, L):
    """Trafikverket's dynamic amplification (report eq. 1) as a fraction, for speeds `v` (m/s)
    and determinant lengths `L` (m), scalars or 1-D arrays: an array of shape (len(v), len(L))
    (scalars for scalars), computed by the `timbertruck` command `master` (the one definition:
    `bridge::trafikverket_amplification`)."""
    vs, ls = np.atleast_1d(np.asarray(v, float)), np.atleast_1d(np.asarray(L, float))
    out = subprocess.run(
        [str(master), "trafikverket", "--speeds", ",".join(map(repr, vs.tolist())), "--lengths", ",".join(map(repr, ls.tolist()))],
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    d = np.array([float(line.split(",")[2]) for line in out.strip().splitlines()[1:]]).reshape(len(vs), len(ls))
    return float(d[0, 0]) if np.ndim(v) == 0 and np.ndim(L) == 0 else d


@dataclass(frozen=True)
class Truck:
    """What a coupled run sets on TimberTruck (FMU variable names)."""

    Vx: float = 20.0
    load_fraction: float = 1.0
    tyre_liftoff: bool = False
    road_profile: int = 0  # 0 smooth deck, 1 speed bump (at bump_x), 2 step (at step_x)
    step_x: float = 20.0
    step_height: float = 0.03
    bump_x: float = 19.5
    bump_width: float = 0.5
    bump_height: float = 0.1

    def values(self):
        return {
            "Vx": self.Vx,
            "load_fraction": self.load_fraction,
            "tyre_liftoff": self.tyre_liftoff,
            "road_profile": self.road_profile,
            "step_x": self.step_x,
            "step_height": self.step_height,
            "bump_x": self.bump_x,
            "bump_width": self.bump_width,
            "bump_height": self.bump_height,
        }


def passage_time(beam: Beam, truck: Truck, s4: float, after: float = 0.1) -> float:
    """From the start (front of the truck at x = 0) until the last axle group (s4 behind the
    front) leaves the span, plus `after`."""
    return (beam.x0 + beam.L + s4) / truck.Vx + after


def build_ssp(truck_fmu, bridge_fmu, out, ssd: str) -> str:
    """Packs the SSD text with the two FMUs into an SSP archive (OMSimulator, libcosim, fmpy)."""
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd)
        z.write(truck_fmu, "resources/TimberTruck.fmu")
        z.write(bridge_fmu, "resources/Bridge.fmu")
    return str(out)


def convoy_ssd(n: int, headway: float, beam: Beam, truck: Truck, s4: float, n_modes: bool = True) -> str:
    """The SSP system of n TimberTruck instances (Truck1..Truckn, truck k starting (k−1)·headway
    behind the first, x_start) on one bridge with 4n loads (our Bridge.fmu: truck k's axle group
    i on load 4(k−1)+i, its deck displacement back to z_i). `n_modes`: the bridge FMU has that
    Integer parameter (ours does; the fixture's names do not include it)."""

    def real(name, kind, unit):
        return f'<ssd:Connector name="{name}" kind="{kind}"><ssc:Real unit="{unit}"/></ssd:Connector>'

    comps, conns = [], []
    for k in range(1, n + 1):
        cons = (
            [real(f"z{i}", "input", "m") for i in range(1, 5)]
            + [real(f"F{i}", "output", "N") for i in range(1, 5)]
            + [real(f"x{i}", "output", "m") for i in range(1, 5)]
            + [real("Vx", "parameter", "m/s"), real("load_fraction", "parameter", "1"), real("x_start", "parameter", "m")]
        )
        params = [("Vx", truck.Vx, "m/s"), ("load_fraction", truck.load_fraction, "1"), ("x_start", -(k - 1) * headway, "m")]
        pv = "".join(f'<ssv:Parameter name="{a}"><ssv:Real value="{v!r}" unit="{u}"/></ssv:Parameter>' for a, v, u in params)
        comps.append(
            f'<ssd:Component name="Truck{k}" type="application/x-fmu-sharedlibrary" source="resources/TimberTruck.fmu">'
            f"<ssd:Connectors>{''.join(cons)}</ssd:Connectors><ssd:ParameterBindings><ssd:ParameterBinding>"
            f'<ssd:ParameterValues><ssv:ParameterSet version="1.0" name="Truck{k}"><ssv:Parameters>{pv}'
            "</ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>"
            "</ssd:Component>"
        )
        for i in range(1, 5):
            j = 4 * (k - 1) + i
            conns += [
                f'<ssd:Connection startElement="Truck{k}" startConnector="F{i}" endElement="Bridge" endConnector="F{j}"/>',
                f'<ssd:Connection startElement="Truck{k}" startConnector="x{i}" endElement="Bridge" endConnector="x{j}"/>',
                f'<ssd:Connection startElement="Bridge" startConnector="w{j}" endElement="Truck{k}" endConnector="z{i}"/>',
            ]
    bcons = (
        [real(f"F{j}", "input", "N") for j in range(1, 4 * n + 1)]
        + [real(f"x{j}", "input", "m") for j in range(1, 4 * n + 1)]
        + [real(f"w{j}", "output", "m") for j in range(1, 4 * n + 1)]
        + [real("w_mid", "output", "m"), real("M_mid", "output", "N.m")]
        + [
            real("L", "parameter", "m"),
            real("EI", "parameter", "N.m2"),
            real("mu", "parameter", "kg/m"),
            real("zeta", "parameter", "1"),
            real("x0", "parameter", "m"),
        ]
        + (['<ssd:Connector name="n_modes" kind="parameter"><ssc:Integer/></ssd:Connector>'] if n_modes else [])
    )
    bp = [("L", beam.L, "m"), ("EI", beam.EI, "N.m2"), ("mu", beam.mu, "kg/m"), ("zeta", beam.zeta, "1"), ("x0", beam.x0, "m")]
    bpv = "".join(f'<ssv:Parameter name="{a}"><ssv:Real value="{v!r}" unit="{u}"/></ssv:Parameter>' for a, v, u in bp)
    if n_modes:
        bpv += f'<ssv:Parameter name="n_modes"><ssv:Integer value="{beam.modes}"/></ssv:Parameter>'
    comps.append(
        '<ssd:Component name="Bridge" type="application/x-fmu-sharedlibrary" source="resources/Bridge.fmu">'
        f"<ssd:Connectors>{''.join(bcons)}</ssd:Connectors><ssd:ParameterBindings><ssd:ParameterBinding>"
        f'<ssd:ParameterValues><ssv:ParameterSet version="1.0" name="Bridge"><ssv:Parameters>{bpv}'
        "</ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>"
        "</ssd:Component>"
    )
    units = "".join(
        f'<ssc:Unit name="{u}"><ssc:BaseUnit {b}/></ssc:Unit>'
        for u, b in [
            ("m", 'm="1"'),
            ("N", 'kg="1" m="1" s="-2"'),
            ("m/s", 'm="1" s="-1"'),
            ("N.m", 'kg="1" m="2" s="-2"'),
            ("N.m2", 'kg="1" m="3" s="-2"'),
            ("kg/m", 'kg="1" m="-1"'),
            ("1", ""),
        ]
    )
    t_end = passage_time(beam, truck, s4) + (n - 1) * headway / truck.Vx
    return (
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        '<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" '
        'xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" '
        'xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="ConvoyOnBridge">'
        f'<ssd:System name="ConvoyOnBridge" description="{n} TimberTrucks, {headway:g} m apart, on a simply supported beam bridge">'
        f"<ssd:Elements>{''.join(comps)}</ssd:Elements><ssd:Connections>{''.join(conns)}</ssd:Connections></ssd:System>"
        f'<ssd:Units>{units}</ssd:Units><ssd:DefaultExperiment startTime="0.0" stopTime="{t_end:.3f}"/>'
        "</ssd:SystemStructureDescription>\n"
    )


@dataclass
class Result:
    """One truck's part of a coupled run."""

    t: np.ndarray
    w_mid: np.ndarray  # midspan deflection, m, downward
    F: np.ndarray  # (n+1, 4) axle forces, N
    x: np.ndarray  # (n+1, 4) axle positions, m
    contact: np.ndarray  # (n+1, 4) tyre on the deck (the truck's contact1..4)
    iterations: list = field(default_factory=list)
    static_loads: np.ndarray = None
    # midspan deflection of all trucks' static loads at their positions, m (the master's
    # closed form or modal static sum; NaN for a bridge without the beam's parameters)
    w_mid_static: np.ndarray = None
    # the same at the bridge's section x_out, and the dynamic deflection there (NaN for a
    # bridge without w_out)
    w_out: np.ndarray = None
    w_out_static: np.ndarray = None
    # the bridge's load effects: name → (dynamic, static) histories (the master's
    # effect:NAME and effect:NAME_static columns; none for a bridge without effects)
    effects: dict = field(default_factory=dict)


def read_history(path) -> dict:
    """A run of the native master (`timbertruck couple`): column name → values. The file is a
    line of column names, then the rows as little-endian f64 (truck k's columns are named
    `<name>@k`, e.g. `F1@2`)."""
    data = pathlib.Path(path).read_bytes()
    cut = data.index(b"\n")
    names = data[:cut].decode().split(",")
    a = np.frombuffer(data[cut + 1 :], dtype="<f8").reshape(-1, len(names))
    return {n: a[:, k] for k, n in enumerate(names)}


def history_result(h: dict, truck: int = 0) -> Result:
    """One truck (0-based) of a native history as a Result."""
    k = truck + 1

    def col(name):
        return np.stack([h[f"{name}{i}@{k}"] for i in range(1, 5)], axis=1)

    return Result(
        h["t"],
        h["w_mid"],
        col("F"),
        col("x"),
        col("contact").astype(bool),
        list(h["iterations"][1:].astype(int)),
        np.array([h[f"F{i}_static@{k}"][0] for i in range(1, 5)]),
        h["w_mid_static"],
        h["w_out"],
        h["w_out_static"],
        {n[7:]: (h[n], h[n + "_static"]) for n in h if n.startswith("effect:") and not n.endswith("_static")},
    )


def read_window_stats(path) -> dict:
    """The master's window statistics (`NAME.stats.csv`): (truck, axle) (1-based) → dict of
    F_max, F_min, DLC, t_off (None where the axle never was in the window)."""
    import csv

    out = {}
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            out[(int(r["truck"]), int(r["axle"]))] = (
                None if r["F_max"] == "" else {k: float(r[k]) for k in ("F_max", "F_min", "DLC", "t_off")}
            )
    return out


def section(result: Result):
    """The dynamic and static deflections at the bridge's section (x_out; for a bridge without
    w_out the middle)."""
    if result.w_out is not None and np.all(np.isfinite(result.w_out)) and np.all(np.isfinite(result.w_out_static)):
        return result.w_out, result.w_out_static
    return result.w_mid, result.w_mid_static


def effect_daf(dynamic, static):
    """(dynamic extreme, static extreme, DAF) of an effect over the crossing (the design's
    definition): the static extreme is its value of largest magnitude, with its sign s; the
    dynamic extreme is taken in that direction, s·max(s·E); DAF = dynamic over static
    extreme (NaN for an effect the loads never reach)."""
    dynamic, static = np.asarray(dynamic, float), np.asarray(static, float)
    k = int(np.argmax(np.abs(static)))
    st = float(static[k])
    if st == 0.0:
        return float("nan"), 0.0, float("nan")
    s = 1.0 if st > 0 else -1.0
    dyn = s * float(np.max(s * dynamic))
    return dyn, st, dyn / st


def effect_figures(result: Result) -> dict:
    """name → (dynamic extreme, static extreme, DAF) of each load effect of a run."""
    return {name: effect_daf(d, s) for name, (d, s) in result.effects.items()}


def daf(result: Result) -> float:
    """Dynamic amplification at the section: the largest dynamic deflection over the largest
    static one, the trucks' static axle loads passing at the same positions."""
    dyn, stat = section(result)
    return float(np.max(dyn) / np.max(stat))
