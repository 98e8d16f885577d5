"""Vehicle–bridge helpers of the product commands (`cargo xtask bridge`, `cargo xtask
montecarlo`): the simply supported beam the bridge FMUs model, the span rule for a family of
concrete slab bridges, Trafikverket's dynamic amplification (report eq. 1), the native
master's history files and the midspan dynamic amplification of a run.

SI units; deflections downward positive, forces positive in compression.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np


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
