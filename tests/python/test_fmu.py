"""The packaged FMU, driven by fmpy, against an independent scipy solution of the report's
equations (reference.py)."""

import math

import numpy as np
import pytest
import scipy.linalg
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

import reference as ref

F = ["F1", "F2", "F3", "F4"]
Z = ["z1", "z2", "z3", "z4"]
X = ["x1", "x2", "x3", "x4"]


def test_fmpy_validate_finds_no_problem(fmu_path):
    assert validate_fmu(fmu_path) == []


def test_defaults_are_table_2(model_description):
    start = {v.name: float(v.start) for v in model_description.modelVariables
             if v.causality == "parameter" and v.type == "Real"}
    for name, value in ref.TABLE2.items():
        assert start[name] == pytest.approx(value, rel=1e-15), name
    for v in model_description.modelVariables:
        assert v.description, v.name
        if v.type == "Real":
            assert v.unit, v.name


def test_simulate_fmu_with_defaults_keeps_static_loads(fmu_path):
    res = simulate_fmu(fmu_path, output=F + ["F1_static", "F2_static", "F3_static", "F4_static", "x1"])
    assert res["time"][-1] == pytest.approx(8.0)
    for i, f in enumerate(F):
        static = res[f"F{i + 1}_static"][0]
        assert np.max(np.abs(res[f] - static)) < 1e-9 * static
    # x1 = Vx·t − s1 with the defaults Vx = 20, s1 = 1.365
    assert res["x1"][-1] == pytest.approx(20.0 * 8.0 - 1.365, abs=1e-9)


@pytest.mark.parametrize("load", [1.0, 0.5, 0.0])
def test_static_loads_and_weight(slave, load):
    s = slave().ready(load_fraction=load)
    p = ref.params(load_fraction=load)
    lin = ref.Linear(p)
    x0 = lin.at_rest()
    expect = lin.forces(x0, np.zeros(4))
    got = np.array(s.get("F1_static", "F2_static", "F3_static", "F4_static"))
    np.testing.assert_allclose(got, expect, rtol=1e-10)
    m1 = (p["kerb_truck"] + load * p["payload_truck"]) / 2
    m2 = (p["kerb_trailer"] + load * p["payload_trailer"]) / 2
    weight = (m1 + m2 + p["m_uf"] + p["m_ur"] + p["m_uft"] + p["m_urt"] + p["m_d"]) * p["g"]
    assert got.sum() == pytest.approx(weight, rel=1e-12)
    # The report script's formula, for comparison: it leaves out the drawbar's share.
    script = s.get("F1_static_script", "F2_static_script", "F3_static_script", "F4_static_script")
    lr, lf = p["lr"], p["lf"]
    assert script[0] == pytest.approx(m1 * lr * p["g"] / (lr + lf) + p["m_uf"] * p["g"], rel=1e-12)


PARAM_SETS = [
    {},
    {"load_fraction": 0.5},
    {"load_fraction": 0.0},
    dict(ref.SCRIPT_SUSPENSION),
    dict(ref.SCRIPT_SUSPENSION, load_fraction=0.0, Dwr=2000.0),
]


@pytest.mark.parametrize("overrides", PARAM_SETS)
def test_eigenvalues_and_frequencies_match_scipy(slave, overrides):
    s = slave().ready(**overrides)
    lin = ref.Linear(ref.params(**overrides))
    expect = scipy.linalg.eigvals(lin.A)
    re = s.get(*[f"eig_re{k:02d}" for k in range(1, 21)])
    im = s.get(*[f"eig_im{k:02d}" for k in range(1, 21)])
    got = np.array(re) + 1j * np.array(im)
    # Match as multisets: every scipy eigenvalue has a distinct FMU eigenvalue next to it.
    remaining = list(got)
    for lam in expect:
        k = int(np.argmin([abs(lam - g) for g in remaining]))
        assert abs(remaining[k] - lam) <= 1e-8 * abs(lam), (lam, remaining[k])
        remaining.pop(k)
    assert np.all(np.real(got) < 0)
    # Undamped natural frequencies: the generalized problem K φ = ω² M φ.
    K = -lin.A[10:, :10]  # M⁻¹K, similar to the symmetric form
    omega2 = np.sort(np.real(scipy.linalg.eigvals(K)))
    fn = np.sqrt(omega2) / (2 * math.pi)
    np.testing.assert_allclose(s.get(*[f"f_n{k}" for k in range(1, 11)]), fn, rtol=1e-9)


def drive(s, lin, profile, vx, h, t_end, interpolate=False):
    """Runs the FMU and the reference side by side with the same inputs; returns the largest
    force difference of each axle group relative to its static load."""
    p = lin.p
    offsets = np.array([p["s1"], p["s2"], p["s3"], p["s4"]])
    x = lin.at_rest(profile(-offsets))
    static = lin.forces(lin.at_rest(), np.zeros(4))
    zv, fv = s.refs(Z), s.refs(F)
    worst = np.zeros(4)
    n = int(round(t_end / h))
    for k in range(n + 1):
        t = k * h
        pos = vx * t - offsets  # every axle meets the same road, (s_i − s1)/Vx later
        z = profile(pos)
        s.fmu.setReal(zv, list(z))
        zd = (profile(pos + vx * h) - z) / h if interpolate else np.zeros(4)
        if interpolate:
            # the input rate over the coming step also acts now, through the tyre damping
            s.fmu.setRealInputDerivatives(zv, [1, 1, 1, 1], list(zd))
        fmu_f = np.array(s.fmu.getReal(fv))
        worst = np.maximum(worst, np.abs(fmu_f - lin.forces(x, z, zd)) / static)
        if k == n:
            break
        s.fmu.doStep(t, h)
        x = lin.step(x, z, zd, h)
    np.testing.assert_allclose(s.get(*X), vx * n * h - offsets, atol=1e-9)
    return worst


ROAD_CASES = [
    # (road, load fraction, speed m/s, simulated time s)
    ("bump", 1.0, 25.0, 2.0),
    ("bump", 0.0, 10.0, 3.0),
    ("step", 0.5, 20.0, 2.5),
    ("step", 0.0, 5.0, 5.5),
]


def road(kind, vx, s1):
    # The report's timing: the front axle reaches the bump at 0.5 s, the step at 1.0 s.
    if kind == "bump":
        start = vx * 0.5 - s1
        return lambda x: ref.bump(x, start)
    at = vx * 1.0 - s1
    return lambda x: ref.step(x, at)


@pytest.mark.parametrize("h", [1e-3, 1e-2])
@pytest.mark.parametrize("kind,load,vx,t_end", ROAD_CASES)
def test_forces_match_scipy_for_held_inputs(slave, kind, load, vx, t_end, h):
    lin = ref.Linear(ref.params(load_fraction=load, Vx=vx))
    s = slave().linear().ready(load_fraction=load, Vx=vx)
    worst = drive(s, lin, road(kind, vx, lin.p["s1"]), vx, h, t_end)
    print(f"\n{kind} load {load} {vx} m/s h {h}: {worst.max():.2e} of the static load")
    # Both sides are exact for held inputs (matrix exponentials, the reference's by scipy's
    # expm): what differs is rounding, 7e-14 to 2.5e-12 of the static load measured.
    assert np.all(worst < 1e-11), f"largest difference {worst} of the static load"


def test_linearly_varying_inputs_are_integrated_exactly(slave):
    """With fmi2SetRealInputDerivatives the FMU follows a piecewise-linear input exactly,
    even at a coarse step; tyre damping makes the input rate matter too."""
    vx, h = 25.0, 5e-3
    over = dict(Vx=vx, Dwf=3000.0, Dwtr=1500.0)
    lin = ref.Linear(ref.params(**over))
    s = slave().linear().ready(**over)
    worst = drive(s, lin, road("bump", vx, lin.p["s1"]), vx, h, 1.5, interpolate=True)
    print(f"\nramp inputs: {worst.max():.2e} of the static load")
    # exact on both sides for ramps as well: rounding, 8e-13 measured
    assert np.all(worst < 1e-11), worst


def test_direct_feedthrough(slave):
    s = slave().ready()
    f0 = s.get(*F)
    s.set(z2=0.004)
    f1 = s.get(*F)
    assert f1[1] - f0[1] == pytest.approx(ref.TABLE2["Cwr"] * 0.004, rel=1e-9)
    assert f1[0] == f0[0] and f1[2] == f0[2] and f1[3] == f0[3]
    assert s.get("road2")[0] == 0.004  # road2 = built-in road (flat) + z2, also direct


def test_output_derivatives_match_the_reference_state(slave):
    vx, h = 20.0, 1e-3
    lin = ref.Linear(ref.params(Vx=vx))
    s = slave().linear().ready(Vx=vx)
    x = lin.at_rest()
    zv = s.refs(Z)
    for k in range(300):
        z = np.array([0.02 * math.sin(30 * k * h), 0.0, 0.01, 0.0])
        s.fmu.setReal(zv, list(z))
        s.fmu.doStep(k * h, h)
        x = lin.step(x, z, np.zeros(4), h)
    d1 = s.fmu.getRealOutputDerivatives(s.refs(F), [1] * 4)
    # dF/dt = Cw·(ż − ẏ_axle) with ż = 0 over a held step.
    expect = -lin.tyre_k * x[10:][ref.AXLE]
    np.testing.assert_allclose(d1, expect, rtol=1e-6, atol=1e-3)
    d2 = s.fmu.getRealOutputDerivatives(s.refs(F), [2] * 4)
    acc = lin.A @ x + lin.B @ z + lin.c
    np.testing.assert_allclose(d2, -lin.tyre_k * acc[10:][ref.AXLE], rtol=1e-6, atol=1.0)
    assert s.fmu.getRealOutputDerivatives(s.refs(["x1"]), [1])[0] == pytest.approx(vx)


def test_fmu_state_rollback_and_serialization(slave):
    s = slave().linear().ready(load_fraction=0.0, Vx=25.0)
    zv, fv = s.refs(Z), s.refs(F)

    def run(k0, n):
        out = []
        for k in range(k0, k0 + n):
            s.fmu.setReal(zv, [0.03 if k > 50 else 0.0] * 4)
            s.fmu.doStep(k * 1e-3, 1e-3)
            out.append(s.fmu.getReal(fv))
        return out

    run(0, 100)
    state = s.fmu.getFMUstate()
    first = run(100, 400)
    s.fmu.setFMUstate(state)
    assert run(100, 400) == first
    blob = s.fmu.serializeFMUstate(state)
    again = s.fmu.deSerializeFMUstate(blob)
    s.fmu.setFMUstate(again)
    assert run(100, 400) == first
    bad = bytearray(blob)
    bad[len(bad) // 2] ^= 0xFF
    with pytest.raises(FMICallException):
        s.fmu.deSerializeFMUstate(bytes(bad))
    assert any("corrupted" in m for _, _, m in s.messages)
    with pytest.raises(FMICallException):
        s.fmu.deSerializeFMUstate(blob[:-9])
    s.fmu.freeFMUstate(state)
    s.fmu.freeFMUstate(again)


def errors(s):
    return [m for st, _, m in s.messages if st == 3]


def test_misuse_gets_error_and_a_message_naming_it(slave):
    s = slave()
    with pytest.raises(FMICallException):
        s.fmu.doStep(0.0, 1e-3)
    assert "fmi2DoStep: not allowed in state Instantiated" in errors(s)[-1]
    with pytest.raises(FMICallException):
        s.set(m_ur=-750.0)
    assert "m_ur = -750" in errors(s)[-1]
    with pytest.raises(FMICallException):
        s.set(load_fraction=2.0)
    assert "load_fraction = 2" in errors(s)[-1] and "[0, 1]" in errors(s)[-1]
    with pytest.raises(FMICallException):
        s.set(Vx=-3.0)
    assert "Vx = -3" in errors(s)[-1]
    s.ready()
    with pytest.raises(FMICallException):
        s.fmu.getReal([987654])
    assert "unknown value reference 987654" in errors(s)[-1]
    with pytest.raises(FMICallException):
        s.set(Csf=1.0)
    assert "Csf is a fixed parameter" in errors(s)[-1]
    with pytest.raises(FMICallException):
        s.set(z3=float("nan"))
    assert "z3 = NaN" in errors(s)[-1]
    for h in (0.0, -1e-3):
        with pytest.raises(FMICallException):
            s.fmu.doStep(0.0, h)
        assert "communicationStepSize" in errors(s)[-1]
    with pytest.raises(FMICallException):
        s.fmu.doStep(1.0, 1e-3)
    assert "does not match the FMU time" in errors(s)[-1]
    # The instance is still usable.
    s.fmu.doStep(0.0, 1e-3)
    assert s.get("F1")[0] > 0


def test_percent_in_messages_is_harmless(slave):
    s = slave()
    # An unknown category name with printf conversions in it is echoed in the message.
    with pytest.raises(FMICallException):
        s.fmu.setDebugLogging(True, ["%s%n%d"])
    assert "%s%n%d" in errors(s)[-1]


def test_stop_time_is_respected(slave):
    s = slave().ready(stop=0.01)
    for k in range(10):
        s.fmu.doStep(k * 1e-3, 1e-3)
    with pytest.raises(FMICallException):
        s.fmu.doStep(0.01, 1e-3)
    assert "beyond stopTime" in errors(s)[-1]


def test_initialization_refuses_an_inconsistent_vehicle(slave):
    s = slave()
    s.fmu.setupExperiment(startTime=0.0)
    s.set(s2=30.0)
    s.fmu.enterInitializationMode()
    with pytest.raises(FMICallException):
        s.fmu.exitInitializationMode()
    assert "s3" in errors(s)[-1]
