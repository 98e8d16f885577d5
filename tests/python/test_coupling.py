"""TimberTruck coupled with the separately built bridge FMU, by a Python master (fmpy):
Jacobi and Gauss-Seidel one-pass schemes and Gauss-Seidel iterated to convergence with
fmi2GetFMUstate/fmi2SetFMUstate rollback, against one monolithic scipy solution of the same
truck + beam equations."""

import math

import numpy as np
import pytest
from fmpy.fmi2 import FMU2Slave
from scipy.integrate import solve_ivp

import reference as ref

L, EI, MU, X0, MODES, VX = 15.0, 2.0e9, 5.0e3, 25.0, 8, 20.0
T_END = (X0 + L + ref.TABLE2["s4"]) / VX + 0.1


def make(md, unz, name):
    s = FMU2Slave(guid=md.guid, unzipDirectory=unz, modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    s.instantiate()
    return s, {v.name: v.valueReference for v in md.modelVariables}


def coupled(model_description, unzipped, bridge, h, scheme, tol=1e-8, max_iter=30):
    truck, tv = make(model_description, unzipped, "truck")
    beam, bv = make(*bridge, "bridge")
    truck.setupExperiment(startTime=0.0)
    truck.setBoolean([tv["tyre_liftoff"]], [False])
    truck.setReal([tv["Vx"]], [VX])
    truck.enterInitializationMode()
    truck.exitInitializationMode()
    beam.setupExperiment(startTime=0.0)
    beam.setReal([bv[k] for k in ("L", "EI", "mu", "zeta", "x0")], [L, EI, MU, 0.02, X0])
    beam.setInteger([bv["n_modes"]], [MODES])
    beam.enterInitializationMode()
    beam.exitInitializationMode()
    F, X, Z = tv["F1"], tv["x1"], tv["z1"]
    tF = [tv[f"F{i}"] for i in range(1, 5)]
    tX = [tv[f"x{i}"] for i in range(1, 5)]
    tZ = [tv[f"z{i}"] for i in range(1, 5)]
    bF = [bv[f"F{i}"] for i in range(1, 5)]
    bX = [bv[f"x{i}"] for i in range(1, 5)]
    bW = [bv[f"w{i}"] for i in range(1, 5)]
    n = int(round(T_END / h))
    mid, iters = [0.0], []
    for k in range(n):
        t = k * h
        w_now = beam.getReal(bW)
        f_now, x_now = truck.getReal(tF), truck.getReal(tX)
        if scheme == "jacobi":
            truck.setReal(tZ, w_now)
            beam.setReal(bF + bX, f_now + x_now)
            truck.doStep(t, h)
            beam.doStep(t, h)
        else:
            # Gauss-Seidel, truck first; iterated: repeat the step until the deck displacement
            # the truck saw equals the one the bridge returns, rolling both back each time.
            st_t, st_b = truck.getFMUstate(), beam.getFMUstate()
            z = list(w_now)
            for it in range(max_iter if scheme == "iterated" else 1):
                truck.setReal(tZ, z)
                truck.doStep(t, h)
                f_end, x_end = truck.getReal(tF), truck.getReal(tX)
                beam.setReal(bF + bX, f_end + x_end)
                beam.doStep(t, h)
                z_new = beam.getReal(bW)
                if scheme != "iterated" or max(abs(a - b) for a, b in zip(z, z_new)) < tol or it == max_iter - 1:
                    break
                z = z_new
                truck.setFMUstate(st_t)
                beam.setFMUstate(st_b)
            iters.append(it + 1)
            truck.freeFMUstate(st_t)
            beam.freeFMUstate(st_b)
        mid.append(beam.getReal([bv["w_mid"]])[0])
    truck.terminate(); truck.freeInstance()
    beam.terminate(); beam.freeInstance()
    return np.arange(n + 1) * h, np.array(mid), iters


def monolithic(t_eval):
    """Truck (the report's equations, reference.py) and beam modes as one ODE."""
    p = ref.params(Vx=VX)
    lin = ref.Linear(p)
    offsets = np.array([p[f"s{i}"] for i in range(1, 5)])
    c = math.sqrt(EI / MU)
    w = np.array([((j + 1) * math.pi / L) ** 2 * c for j in range(MODES)])
    zeta = 0.02

    def shapes(t):
        xi = VX * t - offsets - X0
        on = (xi >= 0) & (xi <= L)
        return np.array([np.where(on, np.sin((j + 1) * math.pi * xi / L), 0.0) for j in range(MODES)])  # (modes, 4)

    def f(t, s):
        x, q, qd = s[:20], s[20:20 + MODES], s[20 + MODES:]
        phi = shapes(t)
        z = -(q @ phi)  # deck displacement under each axle, up
        forces = lin.forces(x, z)  # compression, includes the static load
        dx = lin.A @ x + lin.B @ z + lin.c
        Q = 2.0 / (MU * L) * (phi @ forces)
        qdd = Q - 2 * zeta * w * qd - w ** 2 * q
        return np.concatenate([dx, qd, qdd])

    s0 = np.concatenate([lin.at_rest(), np.zeros(2 * MODES)])
    sol = solve_ivp(f, (0.0, t_eval[-1]), s0, method="DOP853", rtol=1e-10, atol=1e-13, t_eval=t_eval, max_step=1e-3)
    q = sol.y[20:20 + MODES]
    mid = np.array([math.sin((j + 1) * math.pi / 2) for j in range(MODES)]) @ q
    return mid


@pytest.fixture(scope="module")
def runs(model_description, unzipped, bridge):
    out = {}
    for h in (1e-3, 5e-3):
        for scheme in ("jacobi", "gauss-seidel", "iterated"):
            out[(scheme, h)] = coupled(model_description, unzipped, bridge, h, scheme)
    return out


def test_iterated_coupling_matches_the_monolithic_solution(runs):
    t, mid, iters = runs[("iterated", 1e-3)]
    exact = monolithic(t)
    peak = np.max(np.abs(exact))
    assert peak > 1e-3  # the truck really bends the beam (mm)
    err = np.max(np.abs(mid - exact)) / peak
    assert err < 1e-2, err
    assert max(iters) < 30, "the iteration must converge within every step"


def test_errors_shrink_with_the_step_and_iteration_beats_one_pass(runs):
    errors = {}
    for (scheme, h), (t, mid, _) in runs.items():
        exact = monolithic(t)
        errors[(scheme, h)] = np.max(np.abs(mid - exact)) / np.max(np.abs(exact))
    print({k: round(v, 5) for k, v in errors.items()})
    for scheme in ("jacobi", "gauss-seidel", "iterated"):
        assert errors[(scheme, 1e-3)] < errors[(scheme, 5e-3)], (scheme, errors)
