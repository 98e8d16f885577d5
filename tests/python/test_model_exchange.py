"""Model Exchange: the same archive's ME interface, integrated by fmpy's CVode and by our own
ctypes master (scipy's DOP853 between events), against the exact Co-Simulation result; the
directional derivatives against central differences and the model's modal analysis."""

import ctypes
import math
from ctypes import byref, c_double, c_int

import numpy as np
import pytest
from fmpy import simulate_fmu
from scipy.integrate import solve_ivp

from helpers import OK, real_array, vr_array
from test_abi_misuse import EventInfo

F = ["F1", "F2", "F3", "F4"]
CONTACT = ["contact1", "contact2", "contact3", "contact4"]
ROADS = {"bump": 1, "step": 2}
STOP = 3.0


def cs_run(fmu_path, road, load, liftoff, stop=STOP, h=1e-3):
    return simulate_fmu(fmu_path, fmi_type="CoSimulation", stop_time=stop, step_size=h, output_interval=h,
                        start_values={"road_profile": ROADS[road], "load_fraction": load, "tyre_liftoff": liftoff},
                        output=F + CONTACT + ["F1_static", "F2_static", "F3_static", "F4_static"])


def me_run(fmu_path, road, load, liftoff, stop=STOP, h=1e-3):
    return simulate_fmu(fmu_path, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-8,
                        stop_time=stop, output_interval=h, record_events=False,
                        start_values={"road_profile": ROADS[road], "load_fraction": load, "tyre_liftoff": liftoff},
                        output=F + CONTACT)


def statics(res):
    return np.array([res[f"F{i}_static"][0] for i in range(1, 5)])


def on_grid(res, t, name):
    return np.interp(t, res["time"], res[name].astype(float))


@pytest.mark.parametrize("road", ["bump", "step"])
@pytest.mark.parametrize("load", [1.0, 0.5, 0.0])
def test_cvode_matches_exact_co_simulation_linear_tyre(fmu_path, road, load):
    cs = cs_run(fmu_path, road, load, False)
    me = me_run(fmu_path, road, load, False)
    f0 = statics(cs)
    worst = max(np.max(np.abs(on_grid(me, cs["time"], f) - cs[f])) / f0[i] for i, f in enumerate(F))
    dyn = max(np.max(np.abs(cs[f] - f0[i])) / f0[i] for i, f in enumerate(F))
    print(f"\n{road} load {load}: ME (CVode 1e-8) vs CS: {worst:.2e} of the static load (dynamic part {dyn:.2f})")
    assert dyn > 0.05, "the road must excite the truck for the comparison to mean something"
    # CVode's global error at rtol 1e-8 on forces whose dynamic part reaches 6× the static
    # load: 1.3e-7 to 2.7e-6 of the static load measured.
    assert worst < 1e-5


def transitions(t, flags):
    f = np.asarray(flags, dtype=float)
    k = np.nonzero(np.diff(f) != 0)[0]
    return t[k + 1]


def test_cvode_locates_lift_off_and_landing(fmu_path):
    # Unloaded, 20 m/s over the report's bump: the truck's front axle group leaves the road.
    cs = cs_run(fmu_path, "bump", 0.0, True)
    me = me_run(fmu_path, "bump", 0.0, True)
    f0 = statics(cs)
    n_events = 0
    for i, (f, c) in enumerate(zip(F, CONTACT)):
        a, b = transitions(cs["time"], cs[c]), transitions(me["time"], me[c])
        assert len(a) == len(b), (c, a, b)
        n_events += len(a)
        if len(a):
            # Samples are 1 ms apart: a transition moves by at most one sample.
            assert np.max(np.abs(a - b)) <= 1e-3 + 1e-9, (c, a, b)
        peak_cs, peak_me = np.max(cs[f]), np.max(me[f])
        assert abs(peak_me - peak_cs) <= 0.01 * peak_cs, (f, peak_cs, peak_me)
        assert np.min(me[f]) >= 0.0, "a unilateral tyre never pulls"
    assert n_events >= 2, "the case must lift a wheel off and land it"
    print(f"\nlift-off: {n_events} contact changes, ME and CS within one 1 ms sample")


class MEMaster:
    """A Model Exchange master on the raw C ABI: scipy's DOP853 between events, state events
    from the event indicators (stepped 1 ns past the located root), time events from
    fmi2NewDiscreteStates, fmi2CompletedIntegratorStep after each output step."""

    def __init__(self, inst, stop, **params):
        self.i = inst
        self.nx, self.ni = 20, 4
        self.x = (c_double * self.nx)()
        self.d = (c_double * self.nx)()
        self.z = (c_double * self.ni)()
        i = inst
        assert i.call("fmi2SetupExperiment", 1, 1e-10, 0.0, 1, stop) == OK
        ints = {k: v for k, v in params.items() if k in ("road_profile",)}
        bools = {k: v for k, v in params.items() if k == "tyre_liftoff"}
        reals = {k: v for k, v in params.items() if k not in ints and k not in bools}
        for k, v in ints.items():
            assert i.call("fmi2SetInteger", vr_array([i.vr[k]]), 1, (c_int * 1)(v)) == OK
        for k, v in bools.items():
            assert i.call("fmi2SetBoolean", vr_array([i.vr[k]]), 1, (c_int * 1)(int(v))) == OK
        if reals:
            assert i.set(**reals) == OK, i.last_error()
        assert i.call("fmi2EnterInitializationMode") == OK
        assert i.call("fmi2ExitInitializationMode") == OK, i.last_error()
        self.t = 0.0
        self.events = {"state": 0, "time": 0}
        self.event_iteration()
        assert i.call("fmi2EnterContinuousTimeMode") == OK
        assert i.call("fmi2GetContinuousStates", self.x, self.nx) == OK
        self.state = np.array(self.x)

    def event_iteration(self):
        info = EventInfo()
        info.newDiscreteStatesNeeded = 1
        while info.newDiscreteStatesNeeded:
            assert self.i.call("fmi2NewDiscreteStates", byref(info)) == OK, self.i.last_error()
        self.next_time_event = info.nextEventTime if info.nextEventTimeDefined else math.inf

    def put(self, t, x):
        assert self.i.call("fmi2SetTime", t) == OK
        self.x[:] = x
        assert self.i.call("fmi2SetContinuousStates", self.x, self.nx) == OK

    def rhs(self, t, x):
        self.put(t, x)
        assert self.i.call("fmi2GetDerivatives", self.d, self.nx) == OK
        return np.array(self.d)

    def indicator(self, k):
        def g(t, x):
            self.put(t, x)
            assert self.i.call("fmi2GetEventIndicators", self.z, self.ni) == OK
            return self.z[k]
        g.terminal = True
        return g

    def outputs(self, t, x, names):
        self.put(t, x)
        return self.i.get(*names)

    def run(self, t_out, names):
        out = []
        k = 0
        inds = [self.indicator(j) for j in range(self.ni)]
        flag = (c_int * 1)()
        while k < len(t_out):
            t_end = min(t_out[-1], self.next_time_event)
            sol = solve_ivp(self.rhs, (self.t, t_end), self.state, method="DOP853", rtol=1e-10, atol=1e-13,
                            events=inds, dense_output=True)
            assert sol.success, sol.message
            t_stop = sol.t[-1]
            while k < len(t_out) and t_out[k] <= t_stop:
                out.append(self.outputs(t_out[k], sol.sol(t_out[k]), names))
                k += 1
            assert self.i.call("fmi2CompletedIntegratorStep", 1, flag, flag) == OK
            if sol.status == 1:  # a state event: go a nanosecond past the root
                self.events["state"] += 1
                t_stop = min(t_stop + 1e-9, t_end)
            elif t_stop >= self.next_time_event:
                self.events["time"] += 1
            else:
                break
            self.t, self.state = t_stop, sol.sol(t_stop)
            self.put(self.t, self.state)
            assert self.i.call("fmi2EnterEventMode") == OK
            self.event_iteration()
            assert self.i.call("fmi2EnterContinuousTimeMode") == OK
            assert self.i.call("fmi2GetContinuousStates", self.x, self.nx) == OK
            self.state = np.array(self.x)
        return np.array(out)


@pytest.mark.parametrize("case", [("step", 1.0, False), ("bump", 0.0, True)])
def test_own_master_with_events_matches_co_simulation(fmu_path, inst, case):
    road, load, liftoff = case
    stop = 2.5
    cs = cs_run(fmu_path, road, load, liftoff, stop=stop)
    t = cs["time"][::5]
    m = MEMaster(inst(fmu_type=0), stop, road_profile=ROADS[road], load_fraction=load, tyre_liftoff=liftoff)
    got = m.run(t, F)
    f0 = statics(cs)
    err = np.max(np.abs(got - np.stack([cs[f][::5] for f in F], axis=1)) / f0, axis=0)
    print(f"\nown ME master, {road}, load {load}, lift-off {liftoff}: {m.events}, max error / static {err.max():.2e}")
    assert m.events["time"] >= 8, "the road's breakpoints are time events"
    if liftoff:
        assert m.events["state"] >= 2
        assert err.max() < 2e-3
    else:
        assert m.events["state"] == 0
        assert err.max() < 1e-5


def jacobian(i, unknowns, knowns):
    j = np.zeros((len(unknowns), len(knowns)))
    out = (c_double * len(unknowns))()
    for c, k in enumerate(knowns):
        s = i.call("fmi2GetDirectionalDerivative", vr_array(unknowns), len(unknowns), vr_array([k]), 1,
                   real_array([1.0]), out)
        assert s == OK, i.last_error()
        j[:, c] = list(out)
    return j


def me_ready(inst, **params):
    i = inst(fmu_type=0)
    i.ready(**params)
    assert i.call("fmi2NewDiscreteStates", byref(EventInfo())) == OK
    assert i.call("fmi2EnterContinuousTimeMode") == OK
    return i


def test_directional_derivatives_match_central_differences(inst, model_description):
    # Damped tyres, so that ∂/∂dz and the damper terms of ∂F/∂ẏ are not zero.
    i = me_ready(inst, Dwf=2e3, Dwr=3e3, Dwtf=1e3, Dwtr=4e3)
    md = model_description
    ders = [d.variable.valueReference for d in md.derivatives]
    states = [d.variable.derivative.valueReference for d in md.derivatives]
    inputs = [i.vr[n] for n in ["z1", "z2", "z3", "z4", "dz1", "dz2", "dz3", "dz4"]]
    forces = [i.vr[f] for f in F]
    rng = np.random.default_rng(7)
    x0 = rng.normal(0, 1e-3, 20)
    u0 = rng.normal(0, 1e-2, 8)
    x = (c_double * 20)(*x0)
    assert i.call("fmi2SetContinuousStates", x, 20) == OK
    assert i.set_real(inputs, list(u0)) == OK
    jx = jacobian(i, ders + forces, states)
    ju = jacobian(i, ders + forces, inputs)

    def f(xv, uv):
        x[:] = xv
        assert i.call("fmi2SetContinuousStates", x, 20) == OK
        assert i.set_real(inputs, list(uv)) == OK
        d = (c_double * 20)()
        assert i.call("fmi2GetDerivatives", d, 20) == OK
        return np.concatenate([np.array(d), i.get(*F)])

    for c in range(20):
        e = np.zeros(20)
        e[c] = 1e-6
        fd = (f(x0 + e, u0) - f(x0 - e, u0)) / 2e-6
        scale = max(np.max(np.abs(jx[:, c])), 1e-300)
        assert np.max(np.abs(fd - jx[:, c])) <= 1e-6 * scale, c
    for c in range(8):
        e = np.zeros(8)
        e[c] = 1e-6
        fd = (f(x0, u0 + e) - f(x0, u0 - e)) / 2e-6
        scale = max(np.max(np.abs(ju[:, c])), 1e-300)
        assert np.max(np.abs(fd - ju[:, c])) <= 1e-6 * scale, c
    assert np.count_nonzero(ju[:20, 4:]) > 0, "damped tyres: ẋ depends on dz"


def test_jacobian_eigenvalues_are_the_modal_analysis(inst, model_description):
    i = me_ready(inst, load_fraction=0.5)
    md = model_description
    ders = [d.variable.valueReference for d in md.derivatives]
    states = [d.variable.derivative.valueReference for d in md.derivatives]
    a = jacobian(i, ders, states)
    lam = np.linalg.eigvals(a)
    re = np.array(i.get(*[f"eig_re{k:02d}" for k in range(1, 21)]))
    im = np.array(i.get(*[f"eig_im{k:02d}" for k in range(1, 21)]))
    expect = re + 1j * im
    key = lambda z: (round(abs(z), 6), z.imag)
    for got, want in zip(sorted(lam, key=key), sorted(expect, key=key)):
        assert abs(got - want) <= 1e-8 * abs(want), (got, want)


def test_co_simulation_force_sensitivity_to_the_deck(inst):
    i = inst().ready(stop=1.0)
    z = [i.vr[n] for n in ["z1", "z2", "z3", "z4"]]
    for k in range(50):
        assert i.set_real(z, [0.01 * math.sin(k / 7 + j) for j in range(4)]) == OK
        assert i.step(k * 1e-3, 1e-3) == OK
    jac = jacobian(i, [i.vr[f] for f in F], z)
    base = [0.01 * math.sin(49 / 7 + j) for j in range(4)]
    for c in range(4):
        up, down = list(base), list(base)
        up[c] += 1e-6
        down[c] -= 1e-6
        assert i.set_real(z, up) == OK
        fu = np.array(i.get(*F))
        assert i.set_real(z, down) == OK
        fdn = np.array(i.get(*F))
        fd = (fu - fdn) / 2e-6
        assert np.max(np.abs(fd - jac[:, c])) <= 1e-6 * np.max(np.abs(jac[:, c])), c
    assert np.allclose(np.diag(jac), [8.5e5, 2.55e6, 1.7e6, 2.55e6]) and np.count_nonzero(jac - np.diag(np.diag(jac))) == 0
