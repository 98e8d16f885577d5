"""Several trucks on one bridge: the native master (`timbertruck couple`, truck k on the bridge's
loads 4(k−1)+1..4k) against the monolithic solution of all trucks and the beam as one ODE
(coupling.monolithic_convoy), and `timbertruck bridge --trucks/--headways/--platoon`."""

import pathlib
import subprocess
import sys

import numpy as np
import pytest

import coupling as cp

from timbertruck import bridge_study as bs

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture
def run(master):
    def go(fmu_path, bridge, beam, trucks, tmp_path, h=1e-3, scheme="iterated", stats=False):
        rs, st = bs.run_native(master, fmu_path, bridge, 2, [("c", beam, trucks, h, scheme)])["c"]
        return (rs, st) if stats else rs
    return go


@pytest.mark.parametrize("n,headway", [(2, 24.0), (3, 23.0)])
def test_convoy_matches_the_monolithic_solution(run, fmu_path, our_bridge_fmu, tmp_path, n, headway):
    beam = cp.Beam()
    loads = [1.0, 0.0, 0.5]
    trucks = [(cp.Truck(load_fraction=loads[k], road_profile=2, step_x=beam.x0), -k * headway) for k in range(n)]
    rs = run(fmu_path, our_bridge_fmu, beam, trucks, tmp_path)
    mid, forces = cp.monolithic_convoy(beam, [t for t, _ in trucks], [x for _, x in trucks], rs[0].t)
    peak = np.max(np.abs(mid))
    err = np.max(np.abs(rs[0].w_mid - mid)) / peak
    ferr = max(np.max(np.abs(r.F - f)) / np.max(r.static_loads) for r, f in zip(rs, forces))
    # Two trucks on the span at once (the follower's front axle enters before the leader's rear leaves).
    on = [(r.x >= beam.x0) & (r.x <= beam.x0 + beam.L) for r in rs]
    assert np.any(on[0].any(axis=1) & on[1].any(axis=1)), "the trucks must share the span for the test to mean something"
    # The master's static reference: every truck's static loads at its positions, summed (the
    # tests' closed form).
    static = sum(cp.static_midspan(beam, r.static_loads[None, :], r.x) for r in rs)
    assert np.max(np.abs(rs[0].w_mid_static - static)) <= 1e-12 * np.max(static)
    print(f"\n{n} trucks, headway {headway} m: midspan {err:.1e} of the peak, forces {ferr:.1e} of static")
    assert err < 1e-3
    # Forces: the largest difference (3.7e-3 of static for 3 trucks) is the 1 ms sample at which
    # an axle leaves the joint's step onto a span already deflected by the trucks ahead: the deck
    # displacement under it jumps there, and the co-simulation resolves that within one step.
    assert ferr < 5e-3


def test_a_long_headway_gives_the_single_trucks_daf(run, fmu_path, our_bridge_fmu, tmp_path):
    beam, truck = cp.Beam(), cp.Truck(road_profile=2, step_x=20.0)
    rs, st = run(fmu_path, our_bridge_fmu, beam, [(truck, 0.0)], tmp_path, stats=True)
    one = bs.summarize(rs[0], st[0], 1e-3)
    # 200 m at 20 m/s: the follower arrives 10 s after the leader, when its vibration has died out.
    two = bs.summarize_convoy(*run(fmu_path, our_bridge_fmu, beam, [(truck, 0.0), (truck, -200.0)], tmp_path, stats=True), 1e-3)
    assert two["daf"] == pytest.approx(one["daf"], rel=1e-4)
    assert two["max_static_mm"] == pytest.approx(one["max_static_mm"], rel=1e-12)


def test_one_truck_through_the_convoy_code_is_todays_result(run, fmu_path, our_bridge_fmu, our_bridge, tmp_path):
    from fmpy import extract, read_model_description
    beam, truck = cp.Beam(), cp.Truck(load_fraction=0.0, tyre_liftoff=True, road_profile=1, bump_x=19.5)
    native = run(fmu_path, our_bridge_fmu, beam, [(truck, 0.0)], tmp_path)[0]
    python = cp.cosimulate((read_model_description(fmu_path), extract(fmu_path)), our_bridge, beam, truck, 1e-3, "iterated")
    np.testing.assert_array_equal(native.w_mid, python.w_mid)
    np.testing.assert_array_equal(native.F, python.F)


def test_the_command_writes_convoy_columns_and_the_platoon_study(master, fmu_path, our_bridge_fmu, tmp_path):
    out = tmp_path / "c"
    base = [sys.executable, "-m", "timbertruck.bridge_study", "--fmu", fmu_path, "--bridge-fmu", our_bridge_fmu,
            "--master", master, "--out", str(out)]
    r = subprocess.run(base + ["--trucks", "2", "--headways", "25,40", "--speeds", "20", "--decks", "smooth",
                               "--liftoff", "off", "--no-plots"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    rows = (out / "daf.csv").read_text().splitlines()
    assert rows[0].split(",")[5:7] == ["trucks", "headway_m"] and len(rows) == 1 + 3 * 2
    assert "2 trucks 25 m apart" in (out / "daf.md").read_text()
    bad = subprocess.run(base + ["--trucks", "2", "--headways", "10"], capture_output=True, text=True)
    assert bad.returncode != 0 and "shorter than a truck" in bad.stderr
    r = subprocess.run(base + ["--platoon"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    table = [line.split(",") for line in (out / "platoon.csv").read_text().splitlines()[1:]]
    assert len(table) == 2 * 2 * 5 * 6
    ratio = {(float(a[0]), a[1], float(a[2]), float(a[3])): float(a[9]) for a in table}
    # A 50 m gap on the 10 m span: the follower enters long after the leader left; at 25 m/s
    # the leader's free vibration has decayed to nothing.
    assert ratio[(10.0, "full", 25.0, 50.0)] == pytest.approx(1.0, abs=2e-3)
    # One cell against the monolithic solutions of one truck and of the platoon (30 m span,
    # 20 m/s, gap 5 m): the ratio of their largest midspan deflections.
    beam, truck = bs.vbi.slab_beam(30.0), cp.Truck(Vx=20.0)
    headway = 5.0 + cp.ref.TABLE2["s4"] - cp.ref.TABLE2["s1"]
    t1 = np.arange(0.0, cp.passage_time(beam, truck), 1e-3)
    t2 = np.arange(0.0, cp.passage_time(beam, truck) + headway / 20.0, 1e-3)
    one, _ = cp.monolithic(beam, truck, t1)
    two, _ = cp.monolithic_convoy(beam, [truck, truck], [0.0, -headway], t2)
    expect = two.max() / one.max()
    print(f"\nplatoon/one truck, 30 m span, 20 m/s, gap 5 m: {ratio[(30.0, 'full', 20.0, 5.0)]:.4f}, monolithic {expect:.4f}")
    assert expect > 1.1, "the case where a platoon governs"
    assert ratio[(30.0, "full", 20.0, 5.0)] == pytest.approx(expect, rel=1e-3)
    assert (out / "platoon_30m.png").stat().st_size > 10_000
    # The platoon on a bridge by modes: the 10 m slab written as a modes file (its 10 modes)
    # gives the 10 m slab's platoon: the same dynamics, so the same deflection ratios (to the
    # spline of the sines, 1e-9, below platoon.csv's six decimals: equal there); only the
    # DAF's static reference differs (modal static sum).
    from test_bridge_modes import beam_modes_file
    f = beam_modes_file(tmp_path / "slab10.json", bs.vbi.slab_beam(10.0))
    r = subprocess.run(base[:-1] + [str(tmp_path / "m"), "--platoon", "--no-plots", "--bridge-modes", f], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    by_modes = [line.split(",") for line in (tmp_path / "m" / "platoon.csv").read_text().splitlines()[1:]]
    assert len(by_modes) == 2 * 5 * 6 and {a[0] for a in by_modes} == {"10.0"}
    worst = max(abs(float(a[9]) / ratio[(10.0, a[1], float(a[2]), float(a[3]))] - 1) for a in by_modes)
    print(f"platoon on the slab's modes file against the slab: ratios within {worst:.1e}")
    assert worst <= 1.5e-6
    assert "the bridge by modes, 10 m path" in (tmp_path / "m" / "platoon.md").read_text()


def test_libcosim_runs_the_two_truck_ssp(run, fmu_path, our_bridge_fmu, tmp_path):
    """libcosim (a master that is not ours) on the SSP of two trucks on our bridge: equal to our
    native Jacobi master with the same step."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    beam, truck, headway = cp.Beam(), cp.Truck(), 24.0
    ssp = cp.build_ssp(fmu_path, our_bridge_fmu, tmp_path / "Convoy.ssp", ssd=cp.convoy_ssd(2, headway, beam, truck))
    log_output_level(CosimLogLevel.WARNING)
    ex = CosimExecution.from_ssp_file(ssp, step_size=1_000_000)
    b = ex.slave_index_from_instance_name("Bridge")
    bv = {v.name.decode(): v.reference for v in ex.slave_variables(b)}
    obs = CosimObserver.create_time_series(buffer_size=100000)
    ex.add_observer(obs)
    obs.start_time_series(b, bv["w_mid"], CosimVariableType.REAL)
    t_end = cp.passage_time(beam, truck) + headway / truck.Vx
    n = int(round(t_end * 1e3))
    assert ex.simulate_until(n * 1_000_000)
    times, _, mid = obs.time_series_real_samples(b, bv["w_mid"], from_step=0, sample_count=n + 10)
    times, mid = np.array(times) * 1e-9, np.array(mid)
    ours = run(fmu_path, our_bridge_fmu, beam, [(truck, 0.0), (truck, -headway)], tmp_path, scheme="jacobi")[0]
    k = np.rint(times / 1e-3).astype(int)
    assert len(k) >= n - 1
    peak = np.max(np.abs(ours.w_mid))
    print(f"\nlibcosim, two trucks: {np.max(np.abs(mid - ours.w_mid[k])) / peak:.1e} of the peak from our Jacobi master")
    assert np.max(np.abs(mid - ours.w_mid[k])) < 1e-9 * peak
