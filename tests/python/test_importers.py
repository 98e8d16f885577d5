"""Importer conformance: the FMU in importers we did not write — fmusim (CS at 0.1, 1 and 10 ms;
ME with CVODE at its default tolerance, 1e-6 and 1e-8, and with Euler), OMSimulator (ME and CS,
from a Lua script), the FMU Compliance Checker (ME and CS) and fmpy (CS; ME with CVode and
Euler) — over every road kind, the linear and the lift-off tyre, no, half and full load, and
speeds that put road nodes between output points, against the FMU's own exact Co-Simulation
run (fmpy, 1 ms steps): forces within 1 % of the static load outside ±3 ms of a contact change,
peaks within 1 %, time without contact within 5 ms + 5 % (`importers.agreement`).

Run with `-s` to print the figures of each case."""

import functools
import itertools

import numpy as np
import pytest
from fmpy import simulate_fmu

import importers
from importers import Run, agreement

S1, S4 = 1.365, 20.265           # the default front and rear axle group offsets, m
ROADS = {"flat": 0, "bump": 1, "step": 2, "plank": 3, "sine": 4, "iso": 5, "file": 6}
SPEEDS = [5.0, 13.89, 22.22]     # 13.89 and 22.22 m/s: road nodes fall between 1 ms outputs
LOADS = [0.0, 0.5, 1.0]
OUTPUTS = [f"F{i}" for i in range(1, 5)] + [f"contact{i}" for i in range(1, 5)]
STATICS = [f"F{i}_static" for i in range(1, 5)]


@pytest.fixture(scope="session")
def profile_file(tmp_path_factory):
    """A road for road_profile 6: a 40 mm pothole with 0.1 m ramps and a 25 mm plate."""
    path = tmp_path_factory.mktemp("road") / "road.csv"
    pts = [(-100, 0), (0, 0), (12.0, 0), (12.1, -0.04), (12.5, -0.04), (12.6, 0), (30.0, 0),
           (30.05, 0.025), (31.05, 0.025), (31.1, 0), (1000, 0)]
    path.write_text("# x (m), height (m)\n" + "".join(f"{x},{h}\n" for x, h in pts))
    return str(path)


def case_values(road, speed, load, liftoff, profile):
    """Start values of a case: the road's feature reaches the front axle group at 0.5 s."""
    x = 0.5 * speed - S1
    sv = {"road_profile": ROADS[road], "Vx": speed, "load_fraction": load, "tyre_liftoff": liftoff}
    if road == "bump":
        sv["bump_x"] = x
    elif road == "step":
        sv["step_x"] = x
    elif road == "plank":
        sv["plank_x"] = x
    elif road == "iso":
        sv.update(iso_class=4, road_seed=7)
    elif road == "file":
        sv["profile_file"] = profile
    if road in ("iso", "sine", "flat"):
        stop = 3.0
    elif road == "file":
        stop = (31.1 + S4) / speed + 0.5
    else:
        stop = 0.5 + (S4 - S1 + 1.0) / speed + 0.5
    return sv, round(stop, 3)


_reference_cache = {}


def reference(fmu_path, sv, stop, h=1e-3, set_stop_time=True):
    """The FMU's own exact Co-Simulation run through fmpy, outputs every h. `set_stop_time`:
    whether the stop time is passed to fmi2SetupExperiment, as the importer compared does."""
    key = (tuple(sorted(sv.items())), stop, h, set_stop_time)
    if key not in _reference_cache:
        r = simulate_fmu(fmu_path, fmi_type="CoSimulation", stop_time=stop, step_size=h, output_interval=h,
                         start_values=sv, output=OUTPUTS + STATICS, set_stop_time=set_stop_time)
        run = Run(r["time"], np.array([r[f"F{i}"] for i in range(1, 5)]),
                  np.array([r[f"contact{i}"] for i in range(1, 5)], dtype=float))
        _reference_cache[key] = (run, np.array([r[s][0] for s in STATICS]))
    return _reference_cache[key]


def cases(roads=ROADS, speeds=SPEEDS, loads=LOADS, tyres=(False, True)):
    return [pytest.param(r, v, l, t, id=f"{r}-{v:g}ms-load{l:g}-{'liftoff' if t else 'linear'}")
            for r, v, l, t in itertools.product(roads, speeds, loads, tyres)]


def report(what, a):
    print(f"\n{what}: force {a.force:.2e} of static, peak {a.peak:.2e}, off {np.round(a.off[1], 4)} "
          f"vs {np.round(a.off[0], 4)} s, {a.changes} contact changes")


def needs(name):
    return pytest.mark.skipif(importers.binary(name) is None, reason=importers.skip_reason(name))


# ----- fmusim ---------------------------------------------------------------------------------

FMUSIM_ME = [pytest.param(None, id="cvode-default"), pytest.param(1e-6, id="cvode-1e-6"),
             pytest.param(1e-8, id="cvode-1e-8")]


@needs("fmusim")
@pytest.mark.parametrize("tol", FMUSIM_ME)
@pytest.mark.parametrize("road,speed,load,liftoff", cases())
def test_fmusim_me_cvode(fmu_path, tmp_path, profile_file, road, speed, load, liftoff, tol):
    sv, stop = case_values(road, speed, load, liftoff, profile_file)
    ref, f0 = reference(fmu_path, sv, stop)
    run = importers.fmusim(fmu_path, tmp_path, "me", sv, stop, 1e-3, tolerance=tol)
    a = agreement(ref, run, f0)
    report(f"fmusim ME CVODE {tol}", a)
    a.check("fmusim ME CVODE")


@needs("fmusim")
@pytest.mark.parametrize("road,speed,load,liftoff", cases(roads=["bump", "step", "plank", "iso"], speeds=[13.89], loads=[0.0, 1.0]))
def test_fmusim_me_euler(fmu_path, tmp_path, profile_file, road, speed, load, liftoff):
    # fmusim's Euler takes one step per output interval: 20 µs keeps its first-order error
    # below the bound (the model's fastest eigenvalue, about -780 1/s, allows 2.5 ms).
    sv, stop = case_values(road, speed, load, liftoff, profile_file)
    ref, f0 = reference(fmu_path, sv, stop)
    run = importers.fmusim(fmu_path, tmp_path, "me", sv, stop, 2e-5, solver="euler")
    a = agreement(ref, run, f0)
    report("fmusim ME Euler 20 µs", a)
    a.check("fmusim ME Euler")


@needs("fmusim")
@pytest.mark.parametrize("h", [1e-4, 1e-3, 1e-2])
@pytest.mark.parametrize("road,speed,load,liftoff", cases(loads=[0.0, 1.0]))
def test_fmusim_cs(fmu_path, tmp_path, profile_file, road, speed, load, liftoff, h):
    # The FMU's CS steps are exact: any communication step gives the reference's trajectory
    # (compared at the common points, every max(h, 1 ms)).
    sv, stop = case_values(road, speed, load, liftoff, profile_file)
    ref, f0 = reference(fmu_path, sv, stop)
    run = importers.fmusim(fmu_path, tmp_path, "cs", sv, stop, h)
    t = ref.time[:: max(1, round(h / 1e-3))]
    a = agreement(ref, run, f0, t)
    report(f"fmusim CS {h}", a)
    assert a.force < 1e-9 and a.peak < 1e-9 and np.all(a.off[0] == a.off[1]), a


# ----- OMSimulator ----------------------------------------------------------------------------


@needs("omsimulator")
@pytest.mark.parametrize("interface", ["me", "cs"])
@pytest.mark.parametrize("road,speed,load,liftoff", cases(speeds=[5.0, 22.22], loads=[0.0, 1.0]))
def test_omsimulator(fmu_path, tmp_path, profile_file, road, speed, load, liftoff, interface):
    sv, stop = case_values(road, speed, load, liftoff, profile_file)
    # OMSimulator announces no stop time (fmi2SetupExperiment with stopTimeDefined false).
    ref, f0 = reference(fmu_path, sv, stop, set_stop_time=False)
    run = importers.omsimulator(fmu_path, tmp_path, interface, sv, stop)
    a = agreement(ref, run, f0)
    report(f"OMSimulator {interface}", a)
    a.check(f"OMSimulator {interface}")


# ----- fmpy -------------------------------------------------------------------------------------


@pytest.mark.parametrize("solver,road,speed,load,liftoff",
                         [pytest.param("CVode", *c.values, id="CVode-" + c.id) for c in cases(roads=["bump", "step", "plank", "iso", "file"], speeds=[22.22], loads=[0.0, 1.0])]
                         + [pytest.param("Euler", *c.values, id="Euler-" + c.id) for c in cases(roads=["bump", "plank"], speeds=[22.22], loads=[0.0], tyres=[True])])
def test_fmpy_me(fmu_path, profile_file, road, speed, load, liftoff, solver):
    sv, stop = case_values(road, speed, load, liftoff, profile_file)
    ref, f0 = reference(fmu_path, sv, stop)
    # fmpy's Euler takes one step per output interval: 20 µs, as fmusim's Euler above.
    kw = dict(relative_tolerance=1e-6, output_interval=1e-3) if solver == "CVode" else dict(step_size=2e-5, output_interval=2e-5)
    r = simulate_fmu(fmu_path, fmi_type="ModelExchange", solver=solver, stop_time=stop,
                     start_values=sv, output=OUTPUTS, **kw)
    t, keep = r["time"], np.r_[r["time"][1:] != r["time"][:-1], True]
    run = Run(t[keep], np.array([r[f"F{i}"][keep] for i in range(1, 5)]),
              np.array([r[f"contact{i}"][keep] for i in range(1, 5)], dtype=float))
    a = agreement(ref, run, f0)
    report(f"fmpy ME {solver}", a)
    a.check(f"fmpy ME {solver}")


@pytest.mark.parametrize("road,speed,load,liftoff", cases(speeds=[13.89], loads=[0.0]))
def test_fmpy_cs_at_10_ms_equals_1_ms(fmu_path, profile_file, road, speed, load, liftoff):
    sv, stop = case_values(road, speed, load, liftoff, profile_file)
    ref, f0 = reference(fmu_path, sv, stop)
    coarse, _ = reference(fmu_path, sv, stop, h=1e-2)
    a = agreement(ref, coarse, f0, ref.time[::10])
    assert a.force < 1e-9 and a.peak < 1e-9, a


# ----- the FMU Compliance Checker ---------------------------------------------------------------


@functools.lru_cache
def _bump_under_axles(speed=20.0, height=0.1, width=0.5, t_front=0.5, stop=3.0, dt=1e-4):
    """z1..z4 of a half-sine bump that each axle group meets in turn (the checker sets no
    parameters, so the road comes in through the inputs)."""
    t = np.arange(0.0, stop + dt / 2, dt)
    offsets = np.array([1.365, 6.835, 13.315, 20.265])
    z = []
    for s in offsets:
        x = speed * (t - t_front) - (s - S1)
        z.append(np.where((x > 0) & (x < width), height * np.sin(np.pi * np.clip(x, 0, width) / width), 0.0))
    return t, np.array(z)


@needs("fmucheck")
def test_fmu_compliance_checker(tmp_path, fmu_path):
    """The checker validates the description and simulates ME (its forward Euler with event
    handling) and CS, with the road through the inputs z1..z4 (it sets no parameters); its ME
    result must give its CS result (the FMU's exact steps under the checker's own input
    handling) within the bounds, lift-off and landing included."""
    t, z = _bump_under_axles()
    inp = tmp_path / "input.csv"
    np.savetxt(inp, np.column_stack([t, z.T]), delimiter=",", header='"time","z1","z2","z3","z4"', comments="")
    cs, log_cs = importers.fmucheck(fmu_path, tmp_path, "cs", t[-1], 1e-5, inp, outputs=3000)
    me, log_me = importers.fmucheck(fmu_path, tmp_path, "me", t[-1], 2e-6, inp, outputs=3000)
    for log in (log_cs, log_me):
        assert "0 Error(s)" in log and "0 Warning(s)" in log, log[-2000:]
    r = simulate_fmu(fmu_path, stop_time=0.0, output=STATICS)
    f0 = np.array([r[s][0] for s in STATICS])
    a = agreement(cs, me, f0, np.arange(0.0, t[-1], 1e-3))
    report("fmuCheck ME vs its CS", a)
    assert a.changes >= 2, "the bump must lift a wheel off and land it"
    a.check("fmuCheck ME")


# ----- Bridge.fmu -------------------------------------------------------------------------------


@needs("fmusim")
@pytest.mark.parametrize("tol", FMUSIM_ME)
@pytest.mark.parametrize("speed", [5.0, 22.22])
def test_fmusim_bridge_moving_loads(our_bridge_fmu, tmp_path, tol, speed):
    """Our Bridge.fmu in fmusim's ME (CVODE) under two moving loads given through an input file
    (positions linear in time, loads that enter, cross and leave the span), against fmusim's CS
    of the same FMU at 0.1 ms (exact per-mode steps, loads held over each step): midspan
    deflection within 1 % of its peak. Measured 0.13–0.54 %: fmusim's ME holds the inputs over
    each 1 ms output interval. Without the layer's input watch (fmi2::instance::InputWatch)
    CVODE ran past the loads' entry with the loads off the span: 28–97 %."""
    stop = (10.0 + 6.0 + 2.0) / speed
    t = np.linspace(0.0, stop, 2001)
    x1, x2 = 19.0 + speed * t, 13.0 + speed * t   # the default span: x0 = 20 m to 30 m
    rows = np.column_stack([t, np.full_like(t, 1.2e5), x1, np.full_like(t, 0.9e5), x2])
    inp = tmp_path / "loads.csv"
    np.savetxt(inp, rows, delimiter=",", header='"time","F1","x1","F2","x2"', comments="")
    out = {}
    for kind, extra in [("cs", ["--output-interval", "1e-4"]), ("me", ["--output-interval", "1e-3", "--solver", "cvode"]
                                                                 + ([] if tol is None else ["--tolerance", repr(tol)]))]:
        path = tmp_path / f"bridge-{kind}.csv"
        importers._run([importers.binary("fmusim"), "--interface-type", kind, "--stop-time", repr(stop), "--set-stop-time",
                        "--input-file", str(inp), "--output-file", str(path), *extra, our_bridge_fmu], tmp_path)
        with open(path) as f:
            header = [h.strip('"') for h in f.readline().strip().split(",")]
        data = np.loadtxt(path, delimiter=",", skiprows=1)
        keep = np.r_[data[1:, 0] != data[:-1, 0], True]
        out[kind] = (data[keep, 0], data[keep, header.index("w_mid")])
    grid = np.arange(0.0, stop, 1e-3)
    w_cs = np.interp(grid, *out["cs"])
    w_me = np.interp(grid, *out["me"])
    peak = np.abs(w_cs).max()
    err = np.abs(w_me - w_cs) / peak
    print(f"\nBridge ME (CVODE {tol}) vs CS, {speed} m/s: {err.max():.2e} of the peak {peak * 1e3:.3f} mm")
    assert peak > 1e-4, "the loads must bend the deck"
    assert err.max() <= 0.01
