"""Vehicle–bridge helpers of the product commands (`cargo xtask bridge`, `cargo xtask
montecarlo`): the simply supported beam the bridge FMUs model, the span rule for a family of
concrete slab bridges, Trafikverket's dynamic amplification (report eq. 1), the native
master's history files and the midspan dynamic amplification of a run.

SI units; deflections downward positive, forces positive in compression.
"""

from __future__ import annotations

import math
import zipfile
from dataclasses import dataclass, field

import numpy as np

SCHEMES = ("jacobi", "gauss-seidel", "iterated")


def axle_offsets(fmu_path) -> list:
    """s1..s4 (m behind the vehicle front) from the truck FMU's own description."""
    from fmpy import read_model_description
    v = {x.name: x for x in read_model_description(fmu_path).modelVariables}
    return [float(v[f"s{i}"].start) for i in range(1, 5)]


@dataclass(frozen=True)
class Beam:
    """Simply supported Euler–Bernoulli beam (the bridge FMUs' parameters, SI units)."""
    L: float = 10.0          # span, m (the report's bridge, section 4.5)
    EI: float = 2.2e9        # N·m²: half of a 7 m wide, 0.6 m thick concrete slab, E = 35 GPa
    mu: float = 5250.0       # kg/m: the same half slab at 2500 kg/m³
    zeta: float = 0.022      # EN 1991-2 lower bound for reinforced concrete: 1.5 + 0.07·(20 − L) %
    x0: float = 20.0         # road coordinate of the left support, m
    modes: int = 10

    def omega(self) -> np.ndarray:
        j = np.arange(1, self.modes + 1)
        return (j * math.pi / self.L) ** 2 * math.sqrt(self.EI / self.mu)

    def f1(self) -> float:
        return self.omega()[0] / (2 * math.pi)

    def static_midspan(self, loads, positions) -> np.ndarray:
        """Closed-form midspan deflection (m, downward) of point loads (N) at road coordinates
        (m), arrays of shape (..., 4): P·a·(3L² − 4a²)/(48·EI), a the distance to the nearer
        support; zero off the span."""
        a = np.asarray(positions) - self.x0
        a = np.where(a > self.L / 2, self.L - a, a)
        on = (np.asarray(positions) >= self.x0) & (np.asarray(positions) <= self.x0 + self.L)
        d = np.where(on, a * (3 * self.L ** 2 - 4 * a ** 2) / (48 * self.EI), 0.0)
        return np.sum(np.asarray(loads) * d, axis=-1)

    def settings(self) -> dict:
        """The beam as bridge FMU parameter values (the fixture's names)."""
        return {"L": self.L, "EI": self.EI, "mu": self.mu, "zeta": self.zeta, "x0": self.x0, "n_modes": self.modes}


def slab_beam(span: float, x0: float = 20.0) -> Beam:
    """One wheel line's share of a solid reinforced-concrete slab bridge of the given span (the
    rule of the platoon and Monte Carlo studies): 7 m wide, depth 0.06·span (0.6 m at the
    report's 10 m), E = 35 GPa, 2500 kg/m³, half of its EI and mass per length; damping by
    EN 1991-2's lower bound for reinforced concrete, 1.5 + 0.07·(20 − L) % below 20 m, 1.5 %
    above; 10 modes."""
    depth, width = 0.06 * span, 7.0
    zeta = (1.5 + 0.07 * max(20.0 - span, 0.0)) / 100.0
    return Beam(L=span, EI=35e9 * width * depth ** 3 / 12 / 2, mu=2500.0 * width * depth / 2, zeta=zeta, x0=x0, modes=10)


def trafikverket_daf(v, L):
    """Trafikverket's dynamic amplification (report eq. 1) as a fraction, v in m/s, L the
    determinant length in m: (180 + 8·(v_kmh − 10)) / (20 + L) per cent."""
    return (180.0 + 8.0 * (np.asarray(v) * 3.6 - 10.0)) / (20.0 + np.asarray(L)) / 100.0


@dataclass(frozen=True)
class Truck:
    """What a coupled run sets on TimberTruck (FMU variable names)."""
    Vx: float = 20.0
    load_fraction: float = 1.0
    tyre_liftoff: bool = False
    road_profile: int = 0            # 0 smooth deck, 1 speed bump (at bump_x), 2 step (at step_x)
    step_x: float = 20.0
    step_height: float = 0.03
    bump_x: float = 19.5
    bump_width: float = 0.5
    bump_height: float = 0.1

    def values(self):
        return {"Vx": self.Vx, "load_fraction": self.load_fraction, "tyre_liftoff": self.tyre_liftoff,
                "road_profile": self.road_profile, "step_x": self.step_x, "step_height": self.step_height,
                "bump_x": self.bump_x, "bump_width": self.bump_width, "bump_height": self.bump_height}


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
    real = lambda name, kind, unit: f'<ssd:Connector name="{name}" kind="{kind}"><ssc:Real unit="{unit}"/></ssd:Connector>'
    comps, conns = [], []
    for k in range(1, n + 1):
        cons = [real(f"z{i}", "input", "m") for i in range(1, 5)] + [real(f"F{i}", "output", "N") for i in range(1, 5)] \
            + [real(f"x{i}", "output", "m") for i in range(1, 5)] \
            + [real("Vx", "parameter", "m/s"), real("load_fraction", "parameter", "1"), real("x_start", "parameter", "m")]
        params = [("Vx", truck.Vx, "m/s"), ("load_fraction", truck.load_fraction, "1"), ("x_start", -(k - 1) * headway, "m")]
        pv = "".join(f'<ssv:Parameter name="{a}"><ssv:Real value="{v!r}" unit="{u}"/></ssv:Parameter>' for a, v, u in params)
        comps.append(f'<ssd:Component name="Truck{k}" type="application/x-fmu-sharedlibrary" source="resources/TimberTruck.fmu">'
                     f'<ssd:Connectors>{"".join(cons)}</ssd:Connectors><ssd:ParameterBindings><ssd:ParameterBinding>'
                     f'<ssd:ParameterValues><ssv:ParameterSet version="1.0" name="Truck{k}"><ssv:Parameters>{pv}'
                     '</ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>'
                     '</ssd:Component>')
        for i in range(1, 5):
            j = 4 * (k - 1) + i
            conns += [f'<ssd:Connection startElement="Truck{k}" startConnector="F{i}" endElement="Bridge" endConnector="F{j}"/>',
                      f'<ssd:Connection startElement="Truck{k}" startConnector="x{i}" endElement="Bridge" endConnector="x{j}"/>',
                      f'<ssd:Connection startElement="Bridge" startConnector="w{j}" endElement="Truck{k}" endConnector="z{i}"/>']
    bcons = [real(f"F{j}", "input", "N") for j in range(1, 4 * n + 1)] + [real(f"x{j}", "input", "m") for j in range(1, 4 * n + 1)] \
        + [real(f"w{j}", "output", "m") for j in range(1, 4 * n + 1)] + [real("w_mid", "output", "m"), real("M_mid", "output", "N.m")] \
        + [real("L", "parameter", "m"), real("EI", "parameter", "N.m2"), real("mu", "parameter", "kg/m"),
           real("zeta", "parameter", "1"), real("x0", "parameter", "m")] \
        + (['<ssd:Connector name="n_modes" kind="parameter"><ssc:Integer/></ssd:Connector>'] if n_modes else [])
    bp = [("L", beam.L, "m"), ("EI", beam.EI, "N.m2"), ("mu", beam.mu, "kg/m"), ("zeta", beam.zeta, "1"), ("x0", beam.x0, "m")]
    bpv = "".join(f'<ssv:Parameter name="{a}"><ssv:Real value="{v!r}" unit="{u}"/></ssv:Parameter>' for a, v, u in bp)
    if n_modes:
        bpv += f'<ssv:Parameter name="n_modes"><ssv:Integer value="{beam.modes}"/></ssv:Parameter>'
    comps.append('<ssd:Component name="Bridge" type="application/x-fmu-sharedlibrary" source="resources/Bridge.fmu">'
                 f'<ssd:Connectors>{"".join(bcons)}</ssd:Connectors><ssd:ParameterBindings><ssd:ParameterBinding>'
                 f'<ssd:ParameterValues><ssv:ParameterSet version="1.0" name="Bridge"><ssv:Parameters>{bpv}'
                 '</ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>'
                 '</ssd:Component>')
    units = "".join(f'<ssc:Unit name="{u}"><ssc:BaseUnit {b}/></ssc:Unit>' for u, b in
                    [("m", 'm="1"'), ("N", 'kg="1" m="1" s="-2"'), ("m/s", 'm="1" s="-1"'), ("N.m", 'kg="1" m="2" s="-2"'),
                     ("N.m2", 'kg="1" m="3" s="-2"'), ("kg/m", 'kg="1" m="-1"'), ("1", "")])
    t_end = passage_time(beam, truck, s4) + (n - 1) * headway / truck.Vx
    return ('<?xml version="1.0" encoding="UTF-8"?>\n'
            '<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" '
            'xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" '
            'xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="ConvoyOnBridge">'
            f'<ssd:System name="ConvoyOnBridge" description="{n} TimberTrucks, {headway:g} m apart, on a simply supported beam bridge">'
            f'<ssd:Elements>{"".join(comps)}</ssd:Elements><ssd:Connections>{"".join(conns)}</ssd:Connections></ssd:System>'
            f'<ssd:Units>{units}</ssd:Units><ssd:DefaultExperiment startTime="0.0" stopTime="{t_end:.3f}"/>'
            '</ssd:SystemStructureDescription>\n')


@dataclass
class Result:
    """One truck's part of a coupled run."""
    t: np.ndarray
    w_mid: np.ndarray        # midspan deflection, m, downward
    F: np.ndarray            # (n+1, 4) axle forces, N
    x: np.ndarray            # (n+1, 4) axle positions, m
    contact: np.ndarray      # (n+1, 4) tyre on the deck (the truck's contact1..4)
    iterations: list = field(default_factory=list)
    static_loads: np.ndarray = None


def read_history(path) -> np.ndarray:
    """A run of the native master (`cargo xtask couple`): rows of t, w_mid, iterations, then
    per truck F1..F4, x1..x4, contact1..4, F_static (the static loads in the first 4 rows)."""
    a = np.fromfile(path)
    n, c = int(a[0]), int(a[1])
    return a[3:3 + n * c].reshape(n, c)


def history_result(h: np.ndarray, truck: int = 0) -> Result:
    """One truck of a native history as a Result."""
    k = 3 + 13 * truck
    return Result(h[:, 0], h[:, 1], h[:, k:k + 4], h[:, k + 4:k + 8], h[:, k + 8:k + 12].astype(bool),
                  list(h[1:, 2].astype(int)), h[:4, k + 12].copy())


def static_midspan_history(result: Result, beam: Beam) -> np.ndarray:
    """The midspan deflection of the truck's static axle loads at the run's axle positions."""
    return beam.static_midspan(result.static_loads[None, :], result.x)


def daf(result: Result, beam: Beam) -> float:
    """Midspan dynamic amplification: the largest dynamic midspan deflection over the largest
    static one, the truck's static axle loads passing at the same positions."""
    return float(np.max(result.w_mid) / np.max(static_midspan_history(result, beam)))
