"""Built-in roads and tyre models inside the FMU, against independent references: a fine-step
scipy solution with the exact road (sub-stepping), an event-located scipy solution of the
piecewise-linear contact problem (lift-off), |sinc| (enveloping), ISO 8608 statistics."""

import math

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from scipy.integrate import solve_ivp

import reference as ref

F = ["F1", "F2", "F3", "F4"]
ROAD = ["road1", "road2", "road3", "road4"]
OFFSETS = np.array([ref.TABLE2[f"s{i}"] for i in range(1, 5)])


def setup(slave, profile, liftoff=False, ints=None, stop=None, **params):
    s = slave()
    s.fmu.setupExperiment(startTime=0.0, stopTime=stop)
    ints = dict(ints or {})
    ints["road_profile"] = profile
    s.fmu.setInteger([s.vr[k] for k in ints], list(ints.values()))
    s.fmu.setBoolean([s.vr["tyre_liftoff"]], [liftoff])
    if params:
        s.set(**params)
    s.fmu.enterInitializationMode()
    s.fmu.exitInitializationMode()
    return s


def run_fmu(s, h, t_end, names=F):
    n = int(round(t_end / h))
    vr = s.refs(names)
    out = [s.fmu.getReal(vr)]
    for k in range(n):
        s.fmu.doStep(k * h, h)
        out.append(s.fmu.getReal(vr))
    return np.arange(n + 1) * h, np.array(out)


def reference_run(p, road_x, vx, t_end, liftoff, t_eval, damping=False, breaks=None):
    """The report's equations with the road under each axle as an exact function of time; with
    lift-off, contact loss and landing are located as solve_ivp events and the mode switched.
    `breaks`: the road coordinates where the road's slope jumps (the ends of a bump), if they are
    all known: the solve then stops wherever an axle reaches one and is free to take long steps
    between them; else its steps are at most 0.2 ms, so that it cannot step over a kink."""
    if breaks is None:
        stops, max_step = [], 2e-4
    else:
        stops, max_step = sorted({float(b + o) / vx for b in breaks for o in OFFSETS}), np.inf
    lins = {}

    def lin(mask):
        if mask not in lins:
            lins[mask] = ref.Linear(p, contact=tuple(bool(mask >> i & 1) for i in range(4)))
        return lins[mask]

    def z(t):
        return road_x(vx * t - OFFSETS)

    def zd(t, e=1e-7):
        return (z(t + e) - z(t - e)) / (2 * e) if damping else np.zeros(4)

    full = lin(15)
    x = full.at_rest(z(0.0))
    mask, t = 15, 0.0
    ts, fs = [], []
    k = full.tyre_k
    while t < t_end - 1e-12:
        L = lin(mask)

        def f(tt, s):
            return L.A @ s + L.B @ z(tt) + L.E @ zd(tt) + L.c

        events = []
        if liftoff:
            for i in range(4):
                if mask >> i & 1:
                    ev = (lambda tt, s, i=i: k[i] * (z(tt)[i] - s[ref.AXLE[i]]))
                    ev.direction = -1
                else:
                    ev = (lambda tt, s, i=i: k[i] * (z(tt)[i] - s[ref.AXLE[i]]))
                    ev.direction = 1
                ev.terminal = True
                events.append(ev)
        t_next = min([b for b in stops if b > t + 1e-12] + [t_end])
        sol = solve_ivp(f, (t, t_next), x, method="DOP853", rtol=1e-10, atol=1e-12, max_step=max_step,
                        dense_output=True, events=events or None)
        t_stop = sol.t[-1]
        sel = t_eval[(t_eval >= t) & (t_eval <= t_stop)]
        for te in sel:
            xs = sol.sol(te)
            fz = k * (z(te) - xs[ref.AXLE]) + full.tyre_c * (zd(te) - xs[10:][ref.AXLE])
            fs.append(np.where([mask >> i & 1 for i in range(4)], fz, 0.0))
            ts.append(te)
        x = sol.y[:, -1]
        if sol.status == 1:
            for i, te in enumerate(sol.t_events):
                if len(te):
                    mask ^= 1 << i
        t = t_stop
    # de-duplicate samples at event instants
    order = np.unique(np.array(ts), return_index=True)[1]
    return np.array(ts)[order], np.array(fs)[order]


def bump_case(vx):
    start = vx * 0.5 - ref.TABLE2["s1"]
    return start, (lambda x: ref.bump(x, start))


@pytest.mark.parametrize("h", [1e-4, 1e-3, 1e-2])
def test_builtin_bump_is_independent_of_the_communication_step(slave, h):
    vx, t_end = 25.0, 1.6
    start, road_x = bump_case(vx)
    s = setup(slave, 1, Vx=vx, bump_x=start)
    t, f = run_fmu(s, h, t_end)
    p = ref.params(Vx=vx)
    tr, fr = reference_run(p, road_x, vx, t_end, False, t, breaks=(start, start + 0.5))
    static = ref.Linear(p).forces(ref.Linear(p).at_rest(), np.zeros(4))
    err = np.max(np.abs(f - fr), axis=0) / static
    assert np.all(err < 5e-3), f"h = {h}: largest difference {err} of the static load"
    # the bump is really felt: the front axle force rises well above static
    assert f[:, 0].max() > 2.0 * static[0]


# Jumps placed off the sampling instants (a sample exactly at a jump compares two sides of it).
def test_tyre_damping_acts_on_the_rate_of_the_builtin_road(slave):
    vx, t_end, h = 25.0, 1.6, 1e-3
    # The bump's edges off the sampling instants: the road rate jumps there, and a sample at a
    # kink compares the rate on one side with the rate on the other.
    start = vx * 0.5 - ref.TABLE2["s1"] + 0.0101
    road_x = lambda x: ref.bump(x, start)
    over = dict(Vx=vx, bump_x=start, Dwf=2000.0, Dwtr=1000.0)
    s = setup(slave, 1, **over)
    t, f = run_fmu(s, h, t_end)
    p = ref.params(**{k: v for k, v in over.items() if k != "bump_x"})
    tr, fr = reference_run(p, road_x, vx, t_end, False, t, damping=True, breaks=(start, start + 0.5))
    static = ref.Linear(p).forces(ref.Linear(p).at_rest(), np.zeros(4))
    err = np.max(np.abs(f - fr), axis=0) / static
    # The FMU follows the road linearly between nodes 5 mm apart, so its road rate is a chord
    # slope: off the true rate by up to ½·max|z''|·Δx·Vx, times the tyre damping.
    curvature = 0.1 * math.pi ** 2 / 0.5 ** 2
    chord = np.array([2000.0, 0.0, 0.0, 1000.0]) * 0.5 * curvature * 0.005 * vx / static
    assert np.all(err < 5e-3 + chord), (err, chord)
    assert np.any(err[[0, 3]] > 0)  # the damped axles see it


def test_profile_file_from_the_resources_folder(slave):
    s = slave()
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.setInteger([s.vr["road_profile"]], [6])
    s.fmu.setString([s.vr["profile_file"]], ["expansion_joint.csv"])
    s.fmu.enterInitializationMode()
    s.fmu.exitInitializationMode()
    t, r = run_fmu(s, 1e-3, 1.2, names=["road1"])
    assert r[0, 0] == 0.0 and r[-1, 0] == pytest.approx(0.03)


@pytest.mark.parametrize("kind,params", [(2, {"step_x": 20.0 * 1.0 - 1.365 + 0.0101}), (3, {"plank_x": 10.0101}),
                                         (4, {"sine_wavelength": 10.0, "sine_amplitude": 0.01})])
def test_other_builtin_roads_match_the_reference(slave, kind, params):
    vx, t_end, h = 20.0, 2.0, 1e-3
    s = setup(slave, kind, Vx=vx, **params)
    t, f = run_fmu(s, h, t_end)
    if kind == 2:
        road_x, breaks = (lambda x: ref.step(x, params["step_x"])), (params["step_x"],)
    elif kind == 3:
        road_x, breaks = (lambda x: np.where((x >= 10.0101) & (x < 10.3101), 0.03, 0.0)), (10.0101, 10.3101)
    else:
        road_x, breaks = (lambda x: 0.01 * np.sin(2 * np.pi * x / 10.0)), ()
    p = ref.params(Vx=vx)
    tr, fr = reference_run(p, road_x, vx, t_end, False, t, breaks=breaks)
    static = ref.Linear(p).forces(ref.Linear(p).at_rest(), np.zeros(4))
    err = np.max(np.abs(f - fr), axis=0) / static
    # Jumps (step, plank) are ramped over one 5 mm road node in the FMU: allow 1 %.
    assert np.all(err < (1e-2 if kind in (2, 3) else 5e-3)), err


def test_liftoff_against_event_located_reference(slave):
    """No load over the bump at 25 m/s: the linear tyre pulls the wheel down with tensile
    'contact' forces; with lift-off the axle flies and lands, located in time."""
    vx, t_end, h = 25.0, 1.6, 1e-3
    start, road_x = bump_case(vx)
    s_lin = setup(slave, 1, liftoff=False, Vx=vx, bump_x=start, load_fraction=0.0)
    _, f_lin = run_fmu(s_lin, h, t_end)
    # Table 2, no load, 25 m/s: about −78 kN of "contact" force on the truck front axle.
    assert f_lin.min() < -50e3, f"the linear tyre's most tensile force is {f_lin.min() / 1e3:.1f} kN"
    s = setup(slave, 1, liftoff=True, Vx=vx, bump_x=start, load_fraction=0.0)
    n = int(round(t_end / h))
    f, contact = [], []
    for k in range(n + 1):
        f.append(s.get(*F))
        contact.append(s.fmu.getBoolean(s.refs(["contact1", "contact2", "contact3", "contact4"])))
        if k < n:
            s.fmu.doStep(k * h, h)
    f, contact = np.array(f), np.array(contact, dtype=bool)
    t = np.arange(n + 1) * h
    assert f.min() >= -1e-6 * 1e5, "a force in flight or contact must not be tensile"
    assert not contact.all(), "some axle group must leave the road"
    assert np.all(f[~contact] == 0.0)
    p = ref.params(Vx=vx, load_fraction=0.0)
    tr, fr = reference_run(p, road_x, vx, t_end, True, t, breaks=(start, start + 0.5))
    static = ref.Linear(p).forces(ref.Linear(p).at_rest(), np.zeros(4))
    err = np.max(np.abs(f - fr), axis=0) / static
    assert np.all(err < 2e-2), f"largest difference {err} of the static load"
    # The flights, in time, agree with the reference to within a communication step.
    ref_contact = fr > 0
    mismatch = np.mean(ref_contact != contact, axis=0)
    assert np.all(mismatch < 0.01), mismatch


@pytest.mark.parametrize("lam,gain", [(0.24, 0.0), (0.48, 0.6366), (1.0, 0.9079)])
def test_enveloping_gain_is_sinc(slave, lam, gain):
    lc, vx = 0.24, 5.0
    s = setup(slave, 4, Vx=vx, sine_wavelength=lam, sine_amplitude=0.01, contact_length=lc)
    t, r = run_fmu(s, 1e-4, 2 * lam / vx + 0.01, names=ROAD)
    amp = np.max(np.abs(r[:, 0]))
    assert amp == pytest.approx(0.01 * gain, abs=2e-5), (amp, gain)


def test_iso_road_rms_and_reproducibility(slave):
    vx, h, t_end = 25.0, 5e-3, 40.0
    a = setup(slave, 5, ints={"iso_class": 1, "road_seed": 11}, stop=t_end, Vx=vx)
    _, ra = run_fmu(a, h, t_end, names=["road1"])
    # ISO 8608 class A, Gd(n) = 16e-6 m³·(n/0.1)^-2 over 0.011-2.83 cycles/m: the mean square
    # is ∫Gd dn. A realisation's cosines have fixed amplitudes and random phases, so the
    # mean square of 1 km of road has that expectation for any window. One seed's rms
    # scatters by 4 % (measured), so the mean square of 16 by 2 %: 5 % is 2.5 σ (the seeds are
    # fixed, so the test is deterministic; measured +0.9 %). A spectrum off by a factor √2 in
    # amplitude would be off by 50 %.
    ms = [np.mean(ra ** 2)]
    for seed in range(12, 27):
        r = setup(slave, 5, ints={"iso_class": 1, "road_seed": seed}, stop=t_end, Vx=vx)
        ms.append(np.mean(run_fmu(r, h, t_end, names=["road1"])[1] ** 2))
    expected = 16e-6 * 0.1 ** 2 * (1 / 0.011 - 1 / 2.83)
    print(f"\nISO class A, 16 seeds: rms {np.sqrt(np.mean(ms)) * 1e3:.4f} mm, ∫Gd dn gives {np.sqrt(expected) * 1e3:.4f} mm; "
          f"per seed {np.std(np.sqrt(ms)) / np.sqrt(expected):.3f} scatter")
    assert np.mean(ms) == pytest.approx(expected, rel=0.05)
    b = setup(slave, 5, ints={"iso_class": 1, "road_seed": 11}, stop=t_end, Vx=vx)
    _, rb = run_fmu(b, h, t_end, names=["road1"])
    assert np.array_equal(ra, rb), "the same seed must give the same road"
    c = setup(slave, 5, ints={"iso_class": 1, "road_seed": 12}, stop=t_end, Vx=vx)
    _, rc = run_fmu(c, h, t_end, names=["road1"])
    assert not np.array_equal(ra, rc)


def dlc(slave, iso_class, vx, load, t_end=60.0, h=2e-3, seed=3):
    s = setup(slave, 5, ints={"iso_class": iso_class, "road_seed": seed}, stop=t_end, Vx=vx, load_fraction=load)
    static = np.array(s.get("F1_static", "F2_static", "F3_static", "F4_static"))
    _, f = run_fmu(s, h, t_end)
    settle = int(5.0 / h)
    return np.std(f[settle:], axis=0) / static


def test_dlc_scales_with_the_square_root_of_gd_and_of_speed(slave):
    base = dlc(slave, 2, 20.0, 1.0)
    # Class D has Gd(n0) 16× class B's: with the same seed and the linear tyre, exactly 4×.
    np.testing.assert_allclose(dlc(slave, 4, 20.0, 1.0) / base, 4.0, rtol=1e-9)
    # Speed: close to √(Vx) where the band limits do not matter.
    ratio = dlc(slave, 2, 25.0, 1.0) / dlc(slave, 2, 12.5, 1.0)
    assert np.all(np.abs(ratio / math.sqrt(2.0) - 1.0) < 0.2), ratio


def test_dlc_table(slave, capsys):
    rows = []
    for load in (1.0, 0.0):
        for kmh in (50, 70, 90):
            for cls in (1, 2, 3, 4):
                d = dlc(slave, cls, kmh / 3.6, load, t_end=40.0)
                rows.append((load, kmh, "ABCD"[cls - 1], d))
    with capsys.disabled():
        print("\nDLC = std(F)/F_static, ISO 8608 road, seed 3, linear tyre, 35 s after 5 s settling")
        print("load  km/h class   F1     F2     F3     F4")
        for load, kmh, cls, d in rows:
            print(f"{load:4.1f} {kmh:5d}   {cls}   " + " ".join(f"{v:6.3f}" for v in d))
    table = {(load, kmh, cls): np.asarray(d) for load, kmh, cls, d in rows}
    for load in (1.0, 0.0):
        for kmh in (50, 70, 90):
            # Linear model, same seed: DLC scales with √Gd(n0), a factor 2 per class (design notes).
            for a, b in zip("ABC", "BCD"):
                np.testing.assert_allclose(table[(load, kmh, b)] / table[(load, kmh, a)], 2.0, rtol=1e-9)
            # The unloaded truck's axle loads vary more, relative to their static values.
            assert np.all(table[(0.0, kmh, "C")] > table[(1.0, kmh, "C")])
        # Faster is rougher (DLC grows with speed on the same road).
        assert np.all(table[(load, 90, "C")] > table[(load, 50, "C")])


def test_profile_file_errors_name_the_file_and_line(slave, tmp_path):
    good = tmp_path / "road.csv"
    good.write_text("# x, height\n0, 0\n10, 0\n10.5, 0.02\n11, 0\n100, 0\n")
    s = slave()
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.setInteger([s.vr["road_profile"]], [6])
    s.fmu.setString([s.vr["profile_file"]], [str(good)])
    s.fmu.enterInitializationMode()
    s.fmu.exitInitializationMode()
    for k in range(1000):
        s.fmu.doStep(k * 1e-3, 1e-3)
    assert s.fmu.getString([s.vr["profile_file"]])[0].decode() == str(good)
    for name, text, needle in [("missing.csv", None, "cannot be read"),
                               ("order.csv", "0,0\n2,0\n1,0\n", "line 3"),
                               ("text.csv", "0,0\n1,zero\n", "line 2")]:
        path = tmp_path / name
        if text is not None:
            path.write_text(text)
        b = slave()
        b.fmu.setupExperiment(startTime=0.0)
        b.fmu.setInteger([b.vr["road_profile"]], [6])
        b.fmu.setString([b.vr["profile_file"]], [str(path)])
        b.fmu.enterInitializationMode()
        with pytest.raises(FMICallException):
            b.fmu.exitInitializationMode()
        msg = [m for st, _, m in b.messages if st == 3][-1]
        assert name in msg and needle in msg, msg


STATS = [f"{k}" for i in range(1, 5) for k in (f"F{i}_max", f"F{i}_min", f"F{i}_mean", f"F{i}_std", f"DLC{i}", f"t_off{i}")]


@pytest.mark.parametrize("liftoff", [False, True])
def test_force_statistics_through_the_c_abi_against_a_1_khz_history(slave, liftoff):
    """The FMU's statistics outputs after one fmi2DoStep of 4 s against the 1 kHz history of
    F1..F4 and contact1..4 of a second instance (unladen, class E, 20 m/s: wheels leave the road).
    At 20 m/s the ISO road's 20 mm nodes are 1 ms apart: every history point is one of the
    FMU's internal samples, so its peaks bound the history's."""
    case = dict(ints={"iso_class": 5, "road_seed": 4}, stop=4.0, Vx=20.0, load_fraction=0.0, stats_start=0.5)
    one = setup(slave, 5, liftoff, **case)
    one.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=4.0)
    got = dict(zip(STATS, one.get(*STATS)))
    fine = setup(slave, 5, liftoff, **case)
    cvr = fine.refs([f"contact{i}" for i in range(1, 5)])
    F, C = [], []
    for k in range(4001):
        if k >= 500:
            F.append(fine.get("F1", "F2", "F3", "F4"))
            C.append(fine.fmu.getBoolean(cvr))
        if k < 4000:
            fine.fmu.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
    F, C = np.array(F), np.array(C, dtype=bool)
    static = np.array(fine.get("F1_static", "F2_static", "F3_static", "F4_static"))
    for i in range(4):
        f = F[:, i]
        a, b = f[:-1], f[1:]
        # The definitions, from the history: linear between samples.
        mean = np.sum(a + b) / 2 * 1e-3 / 3.5
        d_a, d_b = a - mean, b - mean
        std = np.sqrt(np.sum(d_a ** 2 + d_a * d_b + d_b ** 2) / 3 * 1e-3 / 3.5)
        with np.errstate(invalid="ignore", divide="ignore"):  # np.where evaluates every branch
            tension = np.sum(np.where((a < 0) & (b < 0), 1e-3, np.where(a < 0, 1e-3 * a / (a - b), np.where(b < 0, 1e-3 * b / (b - a), 0.0))))
        if not liftoff:
            # Every 1 ms sample is an internal sample and nothing happens between: equal.
            assert got[f"F{i + 1}_max"] == pytest.approx(f.max(), abs=1e-9 * static[i])
            assert got[f"F{i + 1}_min"] == pytest.approx(f.min(), abs=1e-9 * static[i])
            assert got[f"F{i + 1}_mean"] == pytest.approx(mean, abs=1e-9 * static[i])
            assert got[f"F{i + 1}_std"] == pytest.approx(std, rel=1e-7)
            assert got[f"t_off{i + 1}"] == pytest.approx(tension, abs=1e-9), i
        else:
            # Lift-off and landing split internal steps between the samples: close, not equal.
            rng = f.max() - f.min()
            assert abs(got[f"F{i + 1}_max"] - f.max()) < 0.01 * rng and abs(got[f"F{i + 1}_min"] - f.min()) < 0.01 * rng
            assert abs(got[f"F{i + 1}_mean"] - mean) < 2e-3 * std and abs(got[f"F{i + 1}_std"] - std) < 0.01 * std
            flights = np.count_nonzero(np.diff(C[:, i].astype(int)) == -1) + (not C[0, i])
            assert abs(got[f"t_off{i + 1}"] - np.count_nonzero(~C[:, i]) * 1e-3) <= 1e-3 * max(flights, 1), i
            assert got[f"F{i + 1}_min"] >= 0.0
        assert got[f"DLC{i + 1}"] == pytest.approx(got[f"F{i + 1}_std"] / static[i], rel=1e-14)
    assert sum(got[f"t_off{i}"] for i in range(1, 5)) > 0.01, "the case must leave the road (or pull)"


# ----- an ISO road is defined by its class, seed and road coordinate alone ----------------------

ISO = {"road_profile": 5, "iso_class": 3, "road_seed": 7}


def road_run(fmu, kind="CoSimulation", vx=20.0, stop=10.0, set_stop_time=True, h=0.01, **kw):
    """road1 and x1 every h (the front axle group's road and coordinate), F1..F4."""
    from fmpy import simulate_fmu
    r = simulate_fmu(fmu, fmi_type=kind, stop_time=stop, output_interval=h, set_stop_time=set_stop_time,
                     start_values=dict(ISO, Vx=vx), output=["road1", "x1"] + F, **kw)
    return r["x1"], r["road1"], np.array([r[f] for f in F])


def test_an_iso_road_is_its_class_seed_and_coordinate_alone(fmu_path, tmp_path):
    """Three speeds, three stop times and none, CS and ME, FMI 2.0 and 3.0: the heights under
    the front axle group equal the road of the documentation's definition (computed here with
    numpy from the seed) at the same coordinates, to 1e-12 m. The outputs every 10 ms fall on
    the FMU's road nodes (multiples of 20 mm at these speeds), where its road is the road
    itself. Before the fix the road was rebuilt for each run's length: 10 m/s for 10 s and 20 m/s
    for 5 s gave one road, 20 m/s for 10 s another, 10 m/s without a stop time a fourth."""
    import os
    fmi3 = os.path.join(os.path.dirname(fmu_path), "fmi3", "TimberTruck.fmu")
    runs = {
        "CS 10 m/s 10 s": road_run(fmu_path, vx=10.0, stop=10.0),
        "CS 20 m/s 5 s": road_run(fmu_path, vx=20.0, stop=5.0),
        "CS 20 m/s 10 s": road_run(fmu_path, vx=20.0, stop=10.0),
        "CS 30 m/s 30 s": road_run(fmu_path, vx=30.0, stop=30.0),
        "CS 10 m/s, no stop time": road_run(fmu_path, vx=10.0, stop=10.0, set_stop_time=False),
        "ME 20 m/s 10 s": road_run(fmu_path, "ModelExchange", vx=20.0, stop=10.0, solver="CVode"),
        "ME 30 m/s, no stop time": road_run(fmu_path, "ModelExchange", vx=30.0, stop=4.0, set_stop_time=False, solver="CVode"),
        "FMI 3.0 CS 30 m/s 30 s": road_run(fmi3, vx=30.0, stop=30.0),
        "FMI 3.0 ME 10 m/s 10 s": road_run(fmi3, "ModelExchange", vx=10.0, stop=10.0),
    }
    import importers
    if importers.binary("fmusim"):
        for kind, vx, stop in (("cs", 20.0, 7.0), ("me", 30.0, 5.0)):
            out = tmp_path / f"fmusim-{kind}.csv"
            cmd = [importers.binary("fmusim"), "--interface-type", kind, "--stop-time", repr(stop), "--output-interval", "0.01",
                   "--output-file", str(out), "--start-value", "Vx", repr(vx)]
            if kind == "cs":
                cmd += ["--set-stop-time"]
            for k, v in ISO.items():
                cmd += ["--start-value", k, str(v)]
            importers._run(cmd + [fmu_path], tmp_path)
            d = np.genfromtxt(out, delimiter=",", names=True)
            # fmusim adds rows before and after events, off the output grid: between road
            # nodes the FMU's road is linear in time between the nodes' heights, so only the
            # grid's rows are compared.
            on = np.abs(d["time"] / 0.01 - np.round(d["time"] / 0.01)) < 1e-6
            runs[f"fmusim {kind} {vx:g} m/s"] = (d["x1"][on], d["road1"][on], None)
    else:
        print(f"\n{importers.skip_reason('fmusim')}: fmusim not compared")
    common = {}
    for name, (x, road, _) in runs.items():
        assert len(x) > 300, name
        err = np.max(np.abs(road - ref.iso_height(ISO["iso_class"], ISO["road_seed"], x)))
        assert err < 1e-12, f"{name}: {err:.2e} m from the seed's road"
        for xi, ri in zip(np.round(x, 9), road):
            common.setdefault(xi, []).append(ri)
    shared = [v for v in common.values() if len(v) >= 5]
    assert len(shared) > 100, "the runs cover one stretch of road"
    assert max(np.ptp(v) for v in shared) < 1e-12


def test_a_longer_run_drives_the_same_road_and_forces(fmu_path):
    """10 s and 11 s at 30 m/s (the old road's FFT length doubled between them)."""
    x10, r10, f10 = road_run(fmu_path, vx=30.0, stop=10.0, h=1e-3)
    x11, r11, f11 = road_run(fmu_path, vx=30.0, stop=11.0, h=1e-3)
    n = len(x10)
    np.testing.assert_array_equal(x11[:n], x10)
    assert np.max(np.abs(r11[:n] - r10)) < 1e-12
    # The response depends on the road up to now only: the common 10 s are the same run.
    assert np.max(np.abs(f11[:, :n] - f10)) < 1e-9
    assert np.ptp(f10[1]) > 1e3, "the road moved the truck"


def test_different_seeds_are_different_roads(fmu_path):
    j = np.arange(-20_000, 80_000)
    assert abs(np.corrcoef(ref.iso_grid(3, 7, j), ref.iso_grid(3, 8, j))[0, 1]) < 0.2
    x, road, _ = road_run(fmu_path, vx=20.0, stop=3.0)
    from fmpy import simulate_fmu
    r = simulate_fmu(fmu_path, stop_time=3.0, output_interval=0.01, start_values=dict(ISO, road_seed=8, Vx=20.0), output=["road1", "x1"])
    assert np.max(np.abs(r["road1"] - ref.iso_height(3, 8, r["x1"]))) < 1e-12
    assert np.max(np.abs(r["road1"] - road)) > 1e-3


def test_a_realisation_is_one_road_at_every_speed_of_the_monte_carlo(fmu_path):
    """The Monte Carlo's own case set-up (its cases, `_set_up`) at two speeds of one
    realisation, stepped at 40 ms to read the road outputs: the same heights at the same
    coordinates, and class C is exactly 4× class A of the same seed."""
    import argparse

    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    from timbertruck import montecarlo as mc
    o = mc.parse(["--fmu", fmu_path, "--scheduler", "serial", "--classes", "A,C", "--speeds", "15,25", "--loads", "1",
                  "--realisations", "2", "--spans", "0", "--duration", "8", "--no-plots"])
    assert isinstance(o, argparse.Namespace)
    o.iso_dx = 0.02
    cases = mc.make_cases(o, approach={1.0: 1.0}, s4=ref.TABLE2["s4"])
    md = read_model_description(fmu_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu_path), modelIdentifier=md.coSimulation.modelIdentifier, instanceName="mc")
    fmu.instantiate()
    seen = {}
    try:
        for c in cases:
            if c["realisation"] != 2:
                continue
            t_end = mc._set_up(fmu, vr, c)
            rows, t = [], 0.0
            while t < t_end - 1e-9:
                # 40 ms: a whole number of 20 mm road nodes at both speeds, where the road
                # outputs are the road itself
                h = min(0.04, t_end - t)
                fmu.doStep(t, h)
                t += h
                rows.append(fmu.getReal([vr["x1"], vr["road1"]]))
            fmu.terminate()
            fmu.reset()
            seen[(c["cls"], c["speed"])] = np.array(rows)
    finally:
        fmu.freeInstance()
    assert sorted(seen) == [("A", 15.0), ("A", 25.0), ("C", 15.0), ("C", 25.0)]
    for (cls, v), rows in seen.items():
        assert np.max(np.abs(rows[:, 1] - ref.iso_height(1 if cls == "A" else 3, 2, rows[:, 0]))) < 1e-12, (cls, v)
    slow, fast = seen[("A", 15.0)], seen[("A", 25.0)]
    at = {round(x, 9): r for x, r in slow}
    both = [(r, at[round(x, 9)]) for x, r in fast if round(x, 9) in at]
    assert len(both) > 30 and max(abs(a - b) for a, b in both) < 1e-12
    np.testing.assert_array_equal(seen[("C", 25.0)][:, 1], 4.0 * fast[:, 1])
