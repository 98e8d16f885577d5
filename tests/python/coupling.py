"""TimberTruck coupled with a bridge FMU: Python co-simulation masters (fmpy), the monolithic
reference solution of truck + beam (scipy) and the bridge's dynamic amplification.

Wiring (the design's coupling contract): truck F1..F4 (N, compression) and x1..x4 (m, road
coordinate) → bridge F1..F4, x1..x4; bridge w1..w4 (m, deck displacement under each axle,
upward) → truck z1..z4. The beam is one wheel line's share of the bridge (half the deck's EI
and mass per length), so the truck's half-vehicle forces go in unscaled.

Masters, for a communication step h from t_k to t_k+1 = t_k + h:
- jacobi: both FMUs get the other's outputs at t_k and step in parallel;
- gauss-seidel: the truck steps on the deck displacement at t_k, the bridge then steps on the
  truck's forces and positions at t_k+1;
- iterated: Gauss-Seidel repeated with fmi2GetFMUstate/fmi2SetFMUstate rollback until the
  deck displacement at t_k+1 that the truck assumed equals the one the bridge returns (Aitken
  relaxation of the fixed point); the truck gets the deck displacement as a ramp from t_k to
  t_k+1 (fmi2SetRealInputDerivatives), the bridge the step's mean force at the mean position
  (trapezoidal) and, after its step, the end positions, at which it returns the deck
  displacement (direct feedthrough x_i → w_i), so the converged scheme is of second order.
"""

from __future__ import annotations

import itertools
import math
import pathlib
import shutil
import subprocess
import sys
import zipfile
from dataclasses import dataclass, field, replace

import numpy as np
from scipy.integrate import solve_ivp

import reference as ref
from helpers import Slave

# The product's beam, history reader and truck settings (the installed timbertruck package).
from timbertruck import vbi  # noqa: E402
from timbertruck.vbi import SCHEMES, Result, Truck, history_result, read_history, read_window_stats  # noqa: E402,F401

# The report's bridge (section 4.5): one wheel line's half of a 7 m × 0.6 m concrete slab,
# E = 35 GPa, 2500 kg/m³, ζ 2.2 %; the tests' own statement of it (Bridge.fmu's defaults are
# checked against it in test_bridge_fmu.py).
REPORT_BEAM = dict(L=10.0, EI=2.2e9, mu=5250.0, zeta=0.022, x0=20.0, modes=10)


def Beam(**overrides) -> vbi.Beam:
    return vbi.Beam(**{**REPORT_BEAM, **overrides})


def static_midspan(beam: vbi.Beam, loads, positions) -> np.ndarray:
    """The tests' closed form of the midspan deflection (m, downward) of point loads (N) at
    road coordinates (m), arrays of shape (..., 4): P·a·(3L² − 4a²)/(48·EI), a the distance to
    the nearer support; zero off the span."""
    a = np.asarray(positions) - beam.x0
    a = np.where(a > beam.L / 2, beam.L - a, a)
    on = (np.asarray(positions) >= beam.x0) & (np.asarray(positions) <= beam.x0 + beam.L)
    d = np.where(on, a * (3 * beam.L ** 2 - 4 * a ** 2) / (48 * beam.EI), 0.0)
    return np.sum(np.asarray(loads) * d, axis=-1)
BRIDGE_DIR = pathlib.Path(__file__).resolve().parents[1] / "bridge"


def build_bridge(out_dir) -> str:
    """Builds the bridge fixture (tests/bridge/Bridge.py) with pythonfmu into out_dir."""
    exe = shutil.which("pythonfmu", path=str(pathlib.Path(sys.executable).parent)) or shutil.which("pythonfmu")
    if not exe:
        raise RuntimeError("pythonfmu is not installed (tests/python/requirements.txt)")
    r = subprocess.run([exe, "build", "-f", str(BRIDGE_DIR / "Bridge.py"), "-d", str(out_dir)], capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"pythonfmu build failed:\n{r.stdout}\n{r.stderr}")
    return str(pathlib.Path(out_dir) / "Bridge.fmu")


def build_ssp(truck_fmu, bridge_fmu, out, ssd: str | None = None) -> str:
    """The product's SSP writer; by default with the fixture's tests/bridge/SystemStructure.ssd."""
    return vbi.build_ssp(truck_fmu, bridge_fmu, out, ssd if ssd is not None else (BRIDGE_DIR / "SystemStructure.ssd").read_text())


def convoy_ssd(n: int, headway: float, beam: Beam = None, truck: Truck = None) -> str:
    return vbi.convoy_ssd(n, headway, beam or Beam(), truck or Truck(), ref.TABLE2["s4"])


def ssp_parameter_set(ssp):
    """The SSD's component parameter bindings as one fmpy ParameterSet with 'Component.name'
    names: fmpy's simulate_ssp applies only a parameter set it is given."""
    from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd
    ps = ParameterSet()
    ps.parameters = []
    for c in read_ssd(ssp).system.elements:
        for b in c.parameterBindings:
            for values in b.parameterValues:
                for p in values.parameters:
                    ps.parameters.append(Parameter(name=f"{c.name}.{p.name}", type=p.type, value=p.value))
    return ps


def summary(r: Result, beam: vbi.Beam, h: float) -> dict:
    """The tests' own figures of a coupled run (one truck): the midspan DAF against the closed
    form above with the run's static loads, the largest force and the time without contact of
    each axle group while on the span."""
    on = (r.x >= beam.x0) & (r.x <= beam.x0 + beam.L)
    return {"daf": float(np.max(r.w_mid) / np.max(static_midspan(beam, r.static_loads[None, :], r.x))),
            "max_dynamic_mm": 1e3 * float(np.max(r.w_mid)),
            "max_force_on_span_kN": [1e-3 * float(np.max(r.F[on[:, i], i])) for i in range(4)],
            "time_off_deck_ms": [1e3 * h * float(np.count_nonzero(~r.contact[on[:, i], i])) for i in range(4)]}


def passage_time(beam: Beam, truck: Truck, after: float = 0.1) -> float:
    return vbi.passage_time(beam, truck, ref.TABLE2["s4"], after)


TF, TX, TZ = [f"F{i}" for i in range(1, 5)], [f"x{i}" for i in range(1, 5)], [f"z{i}" for i in range(1, 5)]
BF, BX, BW = TF, TX, [f"w{i}" for i in range(1, 5)]


def cosimulate(truck_fmu, bridge_fmu, beam: Beam, truck: Truck, h: float, scheme: str, t_end: float | None = None,
               tol: float = 1e-10, max_iter: int = 50) -> Result:
    """Runs the coupled pair with one of SCHEMES. truck_fmu and bridge_fmu are (model
    description, unzip directory). tol: deck displacement change (m) that ends the iteration."""
    if scheme not in SCHEMES:
        raise ValueError(f"unknown scheme {scheme!r}: one of {SCHEMES}")
    t_end = passage_time(beam, truck) if t_end is None else t_end
    tr, br = Slave(*truck_fmu, "truck"), Slave(*bridge_fmu, "bridge")
    try:
        tr.init_with(truck.values())
        br.init_with({"L": beam.L, "EI": beam.EI, "mu": beam.mu, "zeta": beam.zeta, "x0": beam.x0, "n_modes": beam.modes})
        tF, tX, tZ, tC = tr.refs(TF), tr.refs(TX), tr.refs(TZ), tr.refs([f"contact{i}" for i in range(1, 5)])
        bF, bX, bW, bM = br.refs(BF), br.refs(BX), br.refs(BW), br.refs(["w_mid"])
        static = np.array(tr.fmu.getReal(tr.refs([f"F{i}_static" for i in range(1, 5)])))
        n = int(round(t_end / h))
        F, X, mid, iters = [tr.fmu.getReal(tF)], [tr.fmu.getReal(tX)], [br.fmu.getReal(bM)[0]], []
        C = [tr.fmu.getBoolean(tC)]
        w = br.fmu.getReal(bW)
        for k in range(n):
            t = k * h
            f0, x0 = F[-1], X[-1]
            if scheme == "jacobi":
                tr.fmu.setReal(tZ, w)
                br.fmu.setReal(bF + bX, f0 + x0)
                tr.fmu.doStep(t, h)
                br.fmu.doStep(t, h)
                f1, x1 = tr.fmu.getReal(tF), tr.fmu.getReal(tX)
                w = br.fmu.getReal(bW)
            elif scheme == "gauss-seidel":
                tr.fmu.setReal(tZ, w)
                tr.fmu.doStep(t, h)
                f1, x1 = tr.fmu.getReal(tF), tr.fmu.getReal(tX)
                br.fmu.setReal(bF + bX, f1 + x1)
                br.fmu.doStep(t, h)
                w = br.fmu.getReal(bW)
            else:
                f1, x1, w, it = _iterated_step(tr, br, (tF, tX, tZ, bF, bX, bW), t, h, w, f0, x0, tol, max_iter)
                iters.append(it)
            F.append(f1)
            X.append(x1)
            mid.append(br.fmu.getReal(bM)[0])
            C.append(tr.fmu.getBoolean(tC))
        return Result(np.arange(n + 1) * h, np.array(mid), np.array(F), np.array(X), np.array(C, dtype=bool), iters,
                      static)
    finally:
        tr.close()
        br.close()


def _iterated_step(tr, br, vrs, t, h, w0, f0, x0, tol, max_iter):
    tF, tX, tZ, bF, bX, bW = vrs
    st_t, st_b = tr.fmu.getFMUstate(), br.fmu.getFMUstate()
    w0 = np.array(w0)
    # First guess: the deck displacement held (robust where an axle enters the span and its
    # deck displacement jumps).
    guess = w0.copy()
    r_prev, omega = None, 0.5
    try:
        for it in range(1, max_iter + 1):
            tr.fmu.setReal(tZ, list(w0))
            tr.fmu.setRealInputDerivatives(tZ, [1] * 4, list((guess - w0) / h))
            tr.fmu.doStep(t, h)
            f1, x1 = tr.fmu.getReal(tF), tr.fmu.getReal(tX)
            br.fmu.setReal(bF + bX, [(a + b) / 2 for a, b in zip(f0, f1)] + [(a + b) / 2 for a, b in zip(x0, x1)])
            br.fmu.doStep(t, h)
            # w has direct feedthrough from x: read the deck displacement where the axles are now.
            br.fmu.setReal(bX, x1)
            w1 = np.array(br.fmu.getReal(bW))
            r = w1 - guess
            if np.max(np.abs(r)) < tol:
                return f1, x1, list(w1), it
            if it == max_iter:
                raise RuntimeError(f"t = {t:.4f} s: the coupling iteration did not converge in {max_iter} iterations "
                                   f"(residual {np.max(np.abs(r)):.3e} m)")
            # Aitken's dynamic relaxation of the fixed point guess -> w1.
            if r_prev is not None:
                dr = r - r_prev
                den = float(dr @ dr)
                if den > 0:
                    omega = -omega * float(r_prev @ dr) / den
            r_prev = r
            guess = guess + omega * r
            tr.fmu.setFMUstate(st_t)
            br.fmu.setFMUstate(st_b)
    finally:
        tr.fmu.freeFMUstate(st_t)
        br.fmu.freeFMUstate(st_b)


ROAD_DX = 0.005  # the FMU's road node spacing, m (documented: exact at the nodes, linear between)


def monolithic(beam: Beam, truck: Truck, t_eval, rtol=1e-10, road_dx=ROAD_DX):
    """Truck (the report's equations, reference.py; linear or unilateral tyre) and the beam's modes as one
    ODE: z_i = road(x_i) − v(x_i), the modal loads from the tyre forces. Integrated piecewise
    between the instants at which an axle enters or leaves the span or crosses the road step,
    where the right-hand side jumps or kinks. The FMU samples its built-in road at nodes every
    5 mm and interpolates linearly, which makes its step a ramp over one node interval; with
    road_dx > 0 the step here is that ramp too, so that a comparison sees the coupling alone
    (road_dx = 0: the exact step; the bump's 5 mm chords differ by 0.1 % of its height and are
    not modelled). Returns (midspan deflection, axle forces (n, 4))."""
    mid, forces = monolithic_convoy(beam, [truck], [0.0], t_eval, rtol, road_dx)
    return mid, forces[0]


def monolithic_convoy(beam: Beam, trucks, starts, t_eval, rtol=1e-10, road_dx=ROAD_DX):
    """monolithic() for several trucks on the bridge at once, all at one speed: truck k with
    its own load and tyre, its front at road coordinate starts[k] at t = 0 (the FMU's x_start).
    Returns (midspan deflection, [axle forces (n, 4) per truck])."""
    vx = trucks[0].Vx
    assert all(t.Vx == vx for t in trucks), "a convoy drives at one speed"
    w = beam.omega()
    jpi = np.arange(1, beam.modes + 1) * math.pi / beam.L
    m = beam.modes
    dt_node = road_dx / vx
    parts_of = []
    for truck, x_start in zip(trucks, starts):
        p = ref.params(Vx=truck.Vx, load_fraction=truck.load_fraction)
        lin = ref.Linear(p)
        patterns = None
        # Unilateral tyre: with no tyre damping (Table 2) the contact force max(0, k·(z − y_i)) is
        # continuous, so the tyre is simply left out while it would pull: one linear model per
        # contact pattern, chosen from the sign of the linear tyre force (no events needed).
        if truck.tyre_liftoff:
            assert not np.any(lin.tyre_c), "the lift-off reference assumes no tyre damping"
            patterns = {c: ref.Linear(p, contact=c) for c in itertools.product((True, False), repeat=4)}
        offsets = np.array([p[f"s{i}"] for i in range(1, 5)])
        # the node interval [ta, tb] of each axle in which the FMU's road ramps up the step
        ta = tb = None
        if road_dx > 0:
            tb = np.ceil((truck.step_x - x_start + offsets) / vx / dt_node - 1e-9) * dt_node
            ta = tb - dt_node
        parts_of.append(dict(truck=truck, x_start=x_start, lin=lin, patterns=patterns, offsets=offsets, ta=ta, tb=tb))

    def model(P, xs, z, zd):
        """The linear model in force and its contact forces."""
        forces = P["lin"].forces(xs, z, zd)
        if P["patterns"] is None:
            return P["lin"], forces
        c = tuple(bool(f > 0.0) for f in forces)
        return P["patterns"][c], np.maximum(forces, 0.0)

    def road(P, t, x):
        truck = P["truck"]
        if truck.road_profile == 0:
            return np.zeros_like(x)
        if truck.road_profile == 1:
            return ref.bump(x, truck.bump_x, truck.bump_width, truck.bump_height)
        if truck.road_profile == 2:
            if road_dx > 0:
                return truck.step_height * np.clip((t - P["ta"]) / dt_node, 0.0, 1.0)
            return ref.step(x, truck.step_x, truck.step_height)
        raise ValueError("monolithic reference: smooth deck, bump or step only")

    def road_rate(P, t, x):
        """d/dt of road(t, x) along each axle (the tyre damping sees it)."""
        truck = P["truck"]
        if truck.road_profile == 1:
            u = (x - truck.bump_x) / truck.bump_width
            inside = (u >= 0) & (u <= 1)
            return np.where(inside, truck.bump_height * math.pi / truck.bump_width * np.cos(math.pi * u) * truck.Vx, 0.0)
        if truck.road_profile == 2 and road_dx > 0:
            return np.where((t >= P["ta"]) & (t < P["tb"]), truck.step_height / dt_node, 0.0)
        return np.zeros_like(x)

    def parts(P, t):
        x = P["x_start"] + vx * t - P["offsets"]
        xi = x - beam.x0
        on = (xi >= 0) & (xi <= beam.L)
        phi = np.where(on, np.sin(np.outer(jpi, xi)), 0.0)                           # (modes, 4)
        dphi = np.where(on, (jpi[:, None] * np.cos(np.outer(jpi, xi))) * vx, 0.0)     # d/dt along the axle
        return x, phi, dphi

    nt = len(trucks)

    def f(t, s):
        q, qd = s[20 * nt:20 * nt + m], s[20 * nt + m:]
        out, Q = [], np.zeros(m)
        for k, P in enumerate(parts_of):
            xs = s[20 * k:20 * k + 20]
            x, phi, dphi = parts(P, t)
            z = road(P, t, x) - q @ phi
            zd = road_rate(P, t, x) - (qd @ phi + q @ dphi)
            mdl, forces = model(P, xs, z, zd)
            out.append(mdl.A @ xs + mdl.B @ z + mdl.E @ zd + mdl.c)
            Q += 2.0 / (beam.mu * beam.L) * (phi @ forces)
        qdd = Q - 2 * beam.zeta * w * qd - w ** 2 * q
        return np.concatenate(out + [qd, qdd])

    if all(P["patterns"] is None for P in parts_of):
        # All tyres linear: the same equations as `f`, for all trucks at once (block-diagonal
        # matrices, the axles of every truck side by side), a few numpy calls an evaluation
        # instead of a dozen a truck. The solver's work per step is what limits this reference.
        from scipy.linalg import block_diag

        # ẋ of every truck = [A B E] [x; z; ż] + c, the trucks' blocks on the diagonal
        big = np.hstack([block_diag(*[P["lin"].A for P in parts_of]), block_diag(*[P["lin"].B for P in parts_of]), block_diag(*[P["lin"].E for P in parts_of])])
        big_c = np.concatenate([P["lin"].c for P in parts_of])
        axle = np.concatenate([20 * k + np.array(ref.AXLE) for k in range(nt)])
        tyre_k = np.concatenate([P["lin"].tyre_k for P in parts_of])
        tyre_c = np.concatenate([P["lin"].tyre_c for P in parts_of])
        back = np.concatenate([P["x_start"] - P["offsets"] for P in parts_of])
        scale = 2.0 / (beam.mu * beam.L)
        jpi_vx = jpi[:, None] * vx

        if all(P["truck"].road_profile == 2 for P in parts_of) and road_dx > 0:
            # Every truck on the step: `road` and `road_rate`'s ramps, elementwise over the axles.
            height = np.concatenate([np.full(4, P["truck"].step_height) for P in parts_of])
            ta = np.concatenate([P["ta"] for P in parts_of])
            tb = np.concatenate([P["tb"] for P in parts_of])

            def road_all(t, x):
                return height * np.clip((t - ta) / dt_node, 0.0, 1.0)

            def rate_all(t, x):
                return np.where((t >= ta) & (t < tb), height / dt_node, 0.0)
        else:
            def road_all(t, x):
                return np.concatenate([road(P, t, x[4 * k:4 * k + 4]) for k, P in enumerate(parts_of)])

            def rate_all(t, x):
                return np.concatenate([road_rate(P, t, x[4 * k:4 * k + 4]) for k, P in enumerate(parts_of)])

        def f(t, s):  # noqa: F811
            xs, q, qd = s[:20 * nt], s[20 * nt:20 * nt + m], s[20 * nt + m:]
            x = back + vx * t
            xi = x - beam.x0
            on = (xi >= 0) & (xi <= beam.L)
            arg = np.outer(jpi, xi)
            phi = np.sin(arg) * on
            dphi = (jpi_vx * np.cos(arg)) * on
            z = road_all(t, x) - q @ phi
            zd = rate_all(t, x) - (qd @ phi + q @ dphi)
            forces = tyre_k * (z - xs[axle]) + tyre_c * (zd - xs[axle + 10])
            out = big @ np.concatenate([xs, z, zd]) + big_c
            qdd = scale * (phi @ forces) - 2 * beam.zeta * w * qd - w ** 2 * q
            return np.concatenate([out, qd, qdd])

    t_eval = np.asarray(t_eval)
    marks = []
    for P in parts_of:
        truck, off, x_start = P["truck"], P["offsets"], P["x_start"]
        marks += [(beam.x0 - x_start + off) / vx, (beam.x0 + beam.L - x_start + off) / vx]
        if truck.road_profile == 1:
            marks += [(truck.bump_x - x_start + off) / vx, (truck.bump_x + truck.bump_width - x_start + off) / vx]
        if truck.road_profile == 2:
            marks += [P["ta"], P["tb"]] if road_dx > 0 else [(truck.step_x - x_start + off) / vx]
    breaks = sorted({float(b) for b in np.concatenate(marks) if 0 < b < t_eval[-1]})
    edges = [0.0] + breaks + [t_eval[-1]]
    s = np.concatenate([P["lin"].at_rest(road(P, 0.0, P["x_start"] - P["offsets"])) for P in parts_of] + [np.zeros(2 * m)])
    ys = np.empty((len(s), len(t_eval)))
    for a, b in zip(edges[:-1], edges[1:]):
        sel = (t_eval >= a) & (t_eval < b) if b < t_eval[-1] else (t_eval >= a)
        pts = np.append(t_eval[sel], b) if b < t_eval[-1] else t_eval[sel]
        sol = solve_ivp(f, (a, b), s, method="DOP853", rtol=rtol, atol=1e-13, t_eval=pts, max_step=2e-3)
        assert sol.success, sol.message
        ys[:, sel] = sol.y[:, :int(sel.sum())]
        s = sol.y[:, -1]
    mid = np.array([math.sin((j + 1) * math.pi / 2) for j in range(m)]) @ ys[20 * nt:20 * nt + m]
    # Forces just after each sample (the right-continuous value, as the FMU reports at t).
    Fs = []
    for k, P in enumerate(parts_of):
        F = np.empty((len(t_eval), 4))
        for n, t in enumerate(t_eval):
            x, phi, dphi = parts(P, t)
            q, qd = ys[20 * nt:20 * nt + m, n], ys[20 * nt + m:, n]
            F[n] = model(P, ys[20 * k:20 * k + 20, n], road(P, t, x) - q @ phi, road_rate(P, t, x) - (qd @ phi + q @ dphi))[1]
        Fs.append(F)
    return mid, Fs


def reference_static_loads(truck: Truck):
    """Static axle loads (N) from reference.py's equilibrium, and the axle offsets s1..s4 (m)."""
    p = ref.params(Vx=truck.Vx, load_fraction=truck.load_fraction)
    lin = ref.Linear(p)
    return lin.forces(lin.at_rest(), np.zeros(4)), np.array([p[f"s{i}"] for i in range(1, 5)])
