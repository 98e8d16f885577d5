"""An independent reference for the FMU: the report's equations of motion (appendix B.1,
equations 7-17) written out term by term in Python, with gravity, in absolute coordinates,
and solved with scipy. Nothing here is taken from the Rust code."""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import solve_ivp

# Table 2 of the report (appendix A), typed from the report.
TABLE2 = dict(
    Csf=200e3, Dsf=12e3, Csr=600e3, Dsr=36e3,
    Csft=500e3, Dsft=26e3, Csrt=750e3, Dsrt=39e3,
    Csd=6.0e6, Dsd=5.0e4,
    Cwf=8.5e5, Cwr=2.55e6, Cwtf=1.70e6, Cwtr=2.55e6,
    Dwf=0.0, Dwr=0.0, Dwtf=0.0, Dwtr=0.0,
    m_uf=250.0, m_ur=750.0, m_uft=500.0, m_urt=500.0, m_d=125.0,
    lf=4.528, lr=0.942, lft=3.965, lrt=2.985, a1=3.867, a2=5.565, lfd=1.1025, lrd=0.8525,
    # appendix B.2 script: masses from kerb, payload and load fraction
    kerb_truck=12000.0, payload_truck=20000.0, kerb_trailer=11000.0, payload_trailer=31000.0,
    load_fraction=1.0, g=9.81,
    s1=1.365, s2=5.47 + 1.365, s3=11.95 + 1.365, s4=18.9 + 1.365,
)

# The suspension set of the appendix B.2 script (lines 10-19).
SCRIPT_SUSPENSION = dict(
    Csf=240000 / 2, Dsf=12000 / 2, Csr=3 * 300000 / 2, Dsr=3 * 12000 / 2,
    Csft=2 * 240000 / 2, Dsft=2 * 13000 / 2, Csrt=3 * 300000 / 2, Dsrt=3 * 13000 / 2,
)

COORDS = ["y", "y1", "y2", "phi1", "Y", "y3", "y4", "phi2", "w", "phi3"]
AXLE = [1, 2, 5, 6]  # indices of y1..y4 in COORDS


def params(**overrides) -> dict:
    p = dict(TABLE2)
    p.update(overrides)
    return p


def rhs(p: dict, q, qd, z, zd):
    """Generalized accelerations from equations 7-17 (with gravity on every mass)."""
    y, y1, y2, phi1, Y, y3, y4, phi2, w, phi3 = q
    yd, y1d, y2d, phi1d, Yd, y3d, y4d, phi2d, wd, phi3d = qd
    g = p["g"]
    m1 = (p["kerb_truck"] + p["load_fraction"] * p["payload_truck"]) / 2
    m2 = (p["kerb_trailer"] + p["load_fraction"] * p["payload_trailer"]) / 2
    lf, lr, lft, lrt = p["lf"], p["lr"], p["lft"], p["lrt"]
    a1, a2, lfd, lrd = p["a1"], p["a2"], p["lfd"], p["lrd"]
    Iy = m1 * (lf**2 + lr**2) / 2
    Iyt = m2 * (lft**2 + lrt**2) / 2
    Iyd = p["m_d"] * (lfd**2 + lrd**2) / 2
    Csf, Dsf, Csr, Dsr = p["Csf"], p["Dsf"], p["Csr"], p["Dsr"]
    Csft, Dsft, Csrt, Dsrt = p["Csft"], p["Dsft"], p["Csrt"], p["Dsrt"]
    Csd, Dsd = p["Csd"], p["Dsd"]

    # eq. 7
    ydd = (-Csf * (y - lf * phi1 - y1) - Dsf * (yd - lf * phi1d - y1d)
           - Csr * (y + lr * phi1 - y2) - Dsr * (yd + lr * phi1d - y2d)
           - Csd * (y + a1 * phi1 - w + lfd * phi3) - Dsd * (yd + a1 * phi1d - wd + lfd * phi3d)) / m1 - g
    # eq. 8
    Ydd = (-Csft * (Y - lft * phi2 - y3) - Dsft * (Yd - lft * phi2d - y3d)
           - Csrt * (Y + lrt * phi2 - y4) - Dsrt * (Yd + lrt * phi2d - y4d)
           - Csd * (Y - a2 * phi2 - w - lrd * phi3) - Dsd * (Yd - a2 * phi2d - wd - lrd * phi3d)) / m2 - g
    # eq. 9
    phi1dd = (-Csf * (y1 + lf * phi1 - y) * lf - Dsf * (y1d + lf * phi1d - yd) * lf
              + Csr * (y2 - y - lr * phi1) * lr + Dsr * (y2d - yd - lr * phi1d) * lr
              - Csd * (y + a1 * phi1 - w + lfd * phi3) * a1
              - Dsd * (yd + a1 * phi1d - wd + lfd * phi3d) * a1) / Iy
    # eq. 10
    phi2dd = (-Csft * (y3 + lft * phi2 - Y) * lft - Dsft * (y3d + lft * phi2d - Yd) * lft
              + Csrt * (y4 - Y - lrt * phi2) * lrt + Dsrt * (y4d - Yd - lrt * phi2d) * lrt
              + Csd * (Y - a2 * phi2 - w - lrd * phi3) * a2
              + Dsd * (Yd - a2 * phi2d - wd - lrd * phi3d) * a2) / Iyt
    # eqs. 11-14 (tyre damping acts on the rate of the road height)
    y1dd = (Csf * (y - lf * phi1 - y1) + Dsf * (yd - lf * phi1d - y1d)
            + p["Cwf"] * (z[0] - y1) + p["Dwf"] * (zd[0] - y1d)) / p["m_uf"] - g
    y2dd = (Csr * (y + lr * phi1 - y2) + Dsr * (yd + lr * phi1d - y2d)
            + p["Cwr"] * (z[1] - y2) + p["Dwr"] * (zd[1] - y2d)) / p["m_ur"] - g
    y3dd = (Csft * (Y - lft * phi2 - y3) + Dsft * (Yd - lft * phi2d - y3d)
            + p["Cwtf"] * (z[2] - y3) + p["Dwtf"] * (zd[2] - y3d)) / p["m_uft"] - g
    y4dd = (Csrt * (Y + lrt * phi2 - y4) + Dsrt * (Yd + lrt * phi2d - y4d)
            + p["Cwtr"] * (z[3] - y4) + p["Dwtr"] * (zd[3] - y4d)) / p["m_urt"] - g
    # eqs. 16, 17
    wdd = (Csd * (y + a1 * phi1 - w + lfd * phi3) + Dsd * (yd + a1 * phi1d - wd + lfd * phi3d)
           + Csd * (Y - a2 * phi2 - w - lrd * phi3) + Dsd * (Yd - a2 * phi2d - wd - lrd * phi3d)) / p["m_d"] - g
    phi3dd = (Csd * lrd * (Y - a2 * phi2 - w - lrd * phi3) + Dsd * lrd * (Yd - a2 * phi2d - wd - lrd * phi3d)
              - Csd * lfd * (y + a1 * phi1 - w + lfd * phi3)
              - Dsd * lfd * (yd + a1 * phi1d - wd + lfd * phi3d)) / Iyd
    return np.array([ydd, y1dd, y2dd, phi1dd, Ydd, y3dd, y4dd, phi2dd, wdd, phi3dd])


class Linear:
    """ẋ = A x + B z + E ż + c for x = [q; q̇] in absolute coordinates, read off `rhs` (which
    is affine, so unit perturbations give the matrices exactly)."""

    def __init__(self, p: dict, contact=(True, True, True, True)):
        """`contact[i]` false: tyre i is off the road and carries nothing."""
        self.p = p
        p = dict(p)
        for i, (k, c) in enumerate([("Cwf", "Dwf"), ("Cwr", "Dwr"), ("Cwtf", "Dwtf"), ("Cwtr", "Dwtr")]):
            if not contact[i]:
                p[k], p[c] = 0.0, 0.0
        zero10, zero4 = np.zeros(10), np.zeros(4)
        base = rhs(p, zero10, zero10, zero4, zero4)
        acc_q = np.column_stack([rhs(p, e, zero10, zero4, zero4) - base for e in np.eye(10)])
        acc_qd = np.column_stack([rhs(p, zero10, e, zero4, zero4) - base for e in np.eye(10)])
        acc_z = np.column_stack([rhs(p, zero10, zero10, e, zero4) - base for e in np.eye(4)])
        acc_zd = np.column_stack([rhs(p, zero10, zero10, zero4, e) - base for e in np.eye(4)])
        self.A = np.block([[np.zeros((10, 10)), np.eye(10)], [acc_q, acc_qd]])
        self.B = np.vstack([np.zeros((10, 4)), acc_z])
        self.E = np.vstack([np.zeros((10, 4)), acc_zd])
        self.c = np.concatenate([np.zeros(10), base])
        q = self.p
        self.tyre_k = np.array([q["Cwf"], q["Cwr"], q["Cwtf"], q["Cwtr"]])
        self.tyre_c = np.array([q["Dwf"], q["Dwr"], q["Dwtf"], q["Dwtr"]])

    def at_rest(self, z0=np.zeros(4)):
        """Static equilibrium: accelerations zero with q̇ = 0."""
        acc_q = self.A[10:, :10]
        q0 = np.linalg.solve(acc_q, -(self.c[10:] + self.B[10:] @ z0))
        return np.concatenate([q0, np.zeros(10)])

    def forces(self, x, z, zd=np.zeros(4)):
        """Tyre contact forces, positive in compression."""
        return self.tyre_k * (z - x[AXLE]) + self.tyre_c * (zd - x[10:][AXLE])

    def step(self, x, z, zd, h):
        """Advances over h with inputs z + zd·τ, by an adaptive 8th-order Runge-Kutta solve."""
        def f(t, s):
            return self.A @ s + self.B @ (z + zd * t) + self.E @ zd + self.c
        sol = solve_ivp(f, (0.0, h), x, method="DOP853", rtol=1e-12, atol=1e-13)
        assert sol.success, sol.message
        return sol.y[:, -1]


def bump(x, start, width=0.5, height=0.1):
    """The report's half-sine speed bump (appendix D.1)."""
    s = (x - start) / width
    return np.where((s >= 0) & (s <= 1), height * np.sin(np.pi * s), 0.0)


def step(x, at, height=0.03):
    """The report's expansion-joint step (appendix D.2)."""
    return np.where(x >= at, height, 0.0)


# ----- ISO 8608 roads, from the FMU documentation's definition -------------------------------

ISO_DX = 0.02
ISO_BLOCK = 1 << 15
ISO_HALF = ISO_BLOCK // 2
ISO_BLOCK_LENGTH = ISO_BLOCK * ISO_DX
_MASK = (1 << 64) - 1


def _splitmix64(state):
    """SplitMix64 (Steele, Lea, Flood 2014): the next state and its 64-bit output."""
    state = (state + 0x9E3779B97F4A7C15) & _MASK
    z = state
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & _MASK
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & _MASK
    return state, z ^ (z >> 31)


_blocks = {}


def iso_block(seed: int, b: int):
    """Block b of the class-A road of a seed, as the FMU's documentation defines it: the sum of
    a_k·cos(2π k x'/L + φ_k) over the lines k/L (L = 2¹⁵·0.02 m) whose interval
    [(k − ½)/L, (k + ½)/L] meets 0.011–2.83 cycles/m, a_k² = 2·∫ Gd dn over that interval
    clipped to the band (Gd = 16e-6·(n/0.1)^−2 m³), φ_k = 2π·u_k for the k-th uniform draw (the
    top 53 bits) of SplitMix64 seeded with SplitMix64(seed ^ "TTROAD") ^ SplitMix64(b) (each the
    first output), at x' = j·0.02 m from the block's start (numpy's inverse real FFT)."""
    if (seed, b) not in _blocks:
        dn = 1.0 / ISO_BLOCK_LENGTH
        k_lo, k_hi = math.floor(0.011 / dn + 0.5), min(math.floor(2.83 / dn + 0.5), ISO_BLOCK // 2 - 1)
        state = _splitmix64((seed ^ 0x544454524F414400) & _MASK)[1] ^ _splitmix64(b & _MASK)[1]
        k = np.arange(k_lo, k_hi + 1)
        phases = np.empty(len(k))
        for i in range(len(k)):
            state, z = _splitmix64(state)
            phases[i] = 2.0 * math.pi * ((z >> 11) / float(1 << 53))
        lo = np.maximum((k - 0.5) * dn, 0.011)
        hi = np.minimum((k + 0.5) * dn, 2.83)
        amp = np.sqrt(np.maximum(2.0 * 16e-6 * 0.01 * (1.0 / lo - 1.0 / hi), 0.0))
        spectrum = np.zeros(ISO_BLOCK // 2 + 1, dtype=complex)
        spectrum[k] = 0.5 * amp * np.exp(1j * phases)
        _blocks[(seed, b)] = np.fft.irfft(spectrum, n=ISO_BLOCK, norm="forward")
    return _blocks[(seed, b)]


def iso_grid(iso_class: int, seed: int, j):
    """The road at grid points j (x = j·0.02 m): on the half block i (from i·L/2) block i and
    block i − 1 cross-faded, sin(πu/2¹⁵)·g_i(u) + cos(πu/2¹⁵)·g_{i−1}(u + 2¹⁴), u = j − i·2¹⁴."""
    j = np.asarray(j, dtype=np.int64)
    i = np.floor_divide(j, ISO_HALF)
    u = j - i * ISO_HALF
    out = np.empty(j.shape)
    for half in np.unique(i):
        sel = i == half
        w = math.pi * u[sel] / ISO_BLOCK
        out[sel] = np.sin(w) * iso_block(seed, int(half))[u[sel]] + np.cos(w) * iso_block(seed, int(half) - 1)[u[sel] + ISO_HALF]
    return 2.0 ** (iso_class - 1) * out


def iso_height(iso_class: int, seed: int, x):
    """The road of `iso_grid` at road coordinates x (m): linear between the grid points."""
    u = np.asarray(x, float) / ISO_DX
    k = np.floor(u)
    s = u - k
    a, b = iso_grid(iso_class, seed, k.astype(np.int64)), iso_grid(iso_class, seed, k.astype(np.int64) + 1)
    return a + s * (b - a)
