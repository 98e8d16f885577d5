"""Our Bridge.fmu (src/bridge, the same generic FMI layer as the truck) against the pythonfmu
fixture built with another tool chain, the static beam formulas, and through the native
coupling master (`timbertruck couple`) against the Python master of coupling.py."""

import os
import pathlib
import subprocess

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

import coupling as cp
from helpers import ERROR, OK, Instance, Lib, real_array, vr_array

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_validates(our_bridge_fmu):
    assert validate_fmu(our_bridge_fmu) == []


@pytest.mark.parametrize("scheme", ["gauss-seidel", "iterated"])
def test_same_deflections_as_the_pythonfmu_fixture(fmu_path, bridge, our_bridge, scheme):
    from fmpy import extract, read_model_description
    truck = (read_model_description(fmu_path), extract(fmu_path))
    beam, case = cp.Beam(), cp.Truck(road_profile=2, step_x=20.0)
    a = cp.cosimulate(truck, bridge, beam, case, 1e-3, scheme)
    b = cp.cosimulate(truck, our_bridge, beam, case, 1e-3, scheme)
    peak = np.max(np.abs(a.w_mid))
    err = np.max(np.abs(a.w_mid - b.w_mid)) / peak
    ferr = np.max(np.abs(a.F - b.F)) / np.max(a.static_loads)
    print(f"\n{scheme}: our bridge vs the pythonfmu fixture: midspan {err:.1e} of the peak, forces {ferr:.1e} of static")
    assert peak > 1e-4 and err < 1e-9 and ferr < 1e-9


def test_bending_moment_of_a_slow_crossing_is_the_static_one(our_bridge):
    md, unz = our_bridge
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU2Slave(guid=md.guid, unzipDirectory=unz, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="m")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.setInteger([vr["n_modes"]], [4])
    s.enterInitializationMode()
    s.exitInitializationMode()
    beam, P, v, h = cp.Beam(), 1.0e5, 0.5, 1e-3
    worst, peak = 0.0, 0.0
    for k in range(int(beam.L / v / h)):
        x = beam.x0 + v * k * h
        s.setReal([vr["F1"], vr["x1"], vr["F2"], vr["x2"]], [P, x, 0.5 * P, x - 3.0])
        s.doStep(k * h, h)
        m = s.getReal([vr["M_mid"]])[0]
        a = np.array([x, x - 3.0]) - beam.x0
        on = (a >= 0) & (a <= beam.L)
        expect = float(np.sum(np.where(on, np.array([P, 0.5 * P]) * np.minimum(a, beam.L - a) / 2, 0.0)))
        worst, peak = max(worst, abs(m - expect)), max(peak, expect)
    s.terminate()
    s.freeInstance()
    print(f"\nslow crossing, 4 modes: M_mid within {worst / peak:.2e} of the static moment's peak")
    assert peak == pytest.approx(P * beam.L / 4 + 0.5 * P * (beam.L / 2 - 3.0) / 2, rel=1e-3)
    assert worst < 0.01 * peak


def test_model_exchange_and_co_simulation_agree(our_bridge_fmu):
    start = {"F1": 1e5, "x1": 25.0, "F2": 5e4, "x2": 22.0}
    cs = simulate_fmu(our_bridge_fmu, fmi_type="CoSimulation", stop_time=0.5, output_interval=1e-3, start_values=start, output=["w_mid", "M_mid"])
    me = simulate_fmu(our_bridge_fmu, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-9, stop_time=0.5,
                      output_interval=1e-3, start_values=start, output=["w_mid", "M_mid"], record_events=False)
    peak = np.max(np.abs(cs["w_mid"]))
    assert peak > 1e-4
    assert np.max(np.abs(np.interp(cs["time"], me["time"], me["w_mid"]) - cs["w_mid"])) < 1e-5 * peak


def couple(master, tmp_path, cases, jobs=2, truck=None, bridge=None):
    tmp_path.mkdir(parents=True, exist_ok=True)
    text = "\n".join(cases) + "\n"
    (tmp_path / "cases.txt").write_text(text)
    out = tmp_path / "out"
    r = subprocess.run([master, "couple", "--cases", str(tmp_path / "cases.txt"), "--truck-fmu", truck, "--bridge-fmu", bridge,
                        "--out", str(out), "--jobs", str(jobs), "--quiet"], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    return out, r.stderr


def load(path, truck=0) -> cp.Result:
    """A history of `timbertruck couple` as a coupling.Result."""
    return cp.history_result(cp.read_history(path), truck)


def case_line(name, truck: cp.Truck, beam: cp.Beam, h, scheme):
    t = " ".join(f"{k}={float(v)}" for k, v in truck.values().items())
    b = f"L={beam.L} EI={beam.EI} mu={beam.mu} zeta={beam.zeta} x0={beam.x0} n_modes={beam.modes}"
    return f"{name} | {t} | {b} | h={h} t_end={cp.passage_time(beam, truck)} scheme={scheme} stats_from={beam.x0} stats_to={beam.x0 + beam.L}"


CASES = {
    "gs_step": (cp.Truck(road_profile=2, step_x=20.0), "gauss-seidel"),
    "jacobi_smooth": (cp.Truck(load_fraction=0.5), "jacobi"),
    "it_bump_liftoff": (cp.Truck(load_fraction=0.0, tyre_liftoff=True, road_profile=1, bump_x=19.5), "iterated"),
    "it_step_full": (cp.Truck(Vx=25.0, road_profile=2, step_x=20.0), "iterated"),
}


def test_bridge_fmus_defaults_are_the_reports_bridge(our_bridge_fmu):
    assert cp.vbi.Beam.from_fmu(our_bridge_fmu) == cp.Beam()


def test_native_master_equals_the_python_master(master, fmu_path, our_bridge_fmu, our_bridge, tmp_path):
    from fmpy import extract, read_model_description
    beam, h = cp.Beam(), 1e-3
    out, log = couple(master, tmp_path, [case_line(n, t, beam, h, s) for n, (t, s) in CASES.items()], truck=fmu_path, bridge=our_bridge_fmu)
    truck = (read_model_description(fmu_path), extract(fmu_path))
    for name, (t, scheme) in CASES.items():
        ref = cp.cosimulate(truck, our_bridge, beam, t, h, scheme)
        nat = load(out / f"{name}.bin")
        peak = np.max(np.abs(ref.w_mid))
        assert len(nat.t) == len(ref.t)
        err = np.max(np.abs(nat.w_mid - ref.w_mid)) / peak
        ferr = np.max(np.abs(nat.F - ref.F)) / np.max(ref.static_loads)
        print(f"\n{name}: native vs Python master: midspan {err:.1e} of peak, forces {ferr:.1e} of static")
        assert err <= 1e-9 and ferr <= 1e-9
        np.testing.assert_array_equal(nat.contact, ref.contact)
        if scheme == "iterated":
            assert nat.iterations == ref.iterations
        np.testing.assert_allclose(nat.static_loads, ref.static_loads, rtol=1e-15)
        # The master's static reference against the tests' closed form at the same positions
        # (one formula each, rounding apart).
        st = cp.static_midspan(beam, ref.static_loads[None, :], nat.x)
        assert np.max(np.abs(nat.w_mid_static - st)) <= 1e-12 * np.max(st), name
        # Its window statistics on the span against the history: the largest force on the span.
        ws = cp.read_window_stats(out / f"{name}.stats.csv")
        for i in range(4):
            on = (nat.x[:, i] >= beam.x0) & (nat.x[:, i] <= beam.x0 + beam.L)
            assert ws[(1, i + 1)]["F_max"] == np.max(nat.F[on, i]), (name, i)
            assert ws[(1, i + 1)]["F_min"] == np.min(nat.F[on, i]), (name, i)


def test_native_master_against_the_monolithic_solution(master, fmu_path, our_bridge_fmu, tmp_path):
    beam, h = cp.Beam(), 1e-3
    truck = cp.Truck(road_profile=2, step_x=20.0)
    out, _ = couple(master, tmp_path, [case_line("m", truck, beam, h, "iterated")], truck=fmu_path, bridge=our_bridge_fmu)
    nat = load(out / "m.bin")
    mid, _ = cp.monolithic(beam, truck, nat.t)
    err = np.max(np.abs(nat.w_mid - mid)) / np.max(np.abs(mid))
    print(f"\nnative iterated master vs monolithic, joint at the entrance: {err:.2e} of the peak")
    assert err < 1e-3


def test_parallel_runs_equal_serial_ones(master, fmu_path, our_bridge_fmu, tmp_path):
    beam = cp.Beam()
    lines = [case_line(n, t, beam, 2e-3, s) for n, (t, s) in CASES.items()]
    a, _ = couple(master, tmp_path / "serial", lines, jobs=1, truck=fmu_path, bridge=our_bridge_fmu)
    b, _ = couple(master, tmp_path / "parallel", lines, jobs=4, truck=fmu_path, bridge=our_bridge_fmu)
    for n in CASES:
        assert (a / f"{n}.bin").read_bytes() == (b / f"{n}.bin").read_bytes(), n


def test_bad_case_files_fail_before_any_run(master, fmu_path, our_bridge_fmu, tmp_path):
    (tmp_path / "c.txt").write_text("a | Vx=20 | | h=0.001 t_end=1 scheme=euler\n")
    r = subprocess.run([master, "couple", "--cases", str(tmp_path / "c.txt"), "--truck-fmu", fmu_path, "--bridge-fmu",
                        our_bridge_fmu, "--out", str(tmp_path / "o")], capture_output=True, text=True, timeout=60)
    assert r.returncode != 0 and "unknown scheme 'euler'" in r.stderr
    assert not (tmp_path / "o").exists()


# ----- the C ABI of the bridge, misused --------------------------------------------------------

@pytest.fixture
def bridge_lib(our_bridge):
    md, unz = our_bridge
    return Lib(os.path.join(unz, "binaries", "linux64", "Bridge.so")), md


def test_misuse_is_refused_with_a_reason(bridge_lib):
    lib, md = bridge_lib
    i = Instance(lib, md, name="b")
    assert i.c
    assert i.set(EI=-1.0) == ERROR and "EI = -1 refused" in i.last_error()
    assert i.call("fmi2SetInteger", vr_array([i.vr["n_modes"]]), 1, (__import__("ctypes").c_int * 1)(101)) == ERROR
    assert "n_modes = 101 refused" in i.last_error()
    assert i.step(0.0, 1e-3) == ERROR and "in state Instantiated" in i.last_error()
    i.ready()
    assert i.set(F1=float("nan")) == ERROR and "F1 = NaN refused" in i.last_error()
    assert i.set(w1=0.0) == ERROR and "only inputs and parameters can be set" in i.last_error()
    assert i.set(L=12.0) == ERROR and "fixed parameter" in i.last_error()
    out = real_array([0.0])
    s = i.call("fmi2GetDirectionalDerivative", vr_array([i.vr["w1"]]), 1, vr_array([i.vr["x1"]]), 1, real_array([1.0]), out)
    assert s == ERROR and "not provided" in i.last_error()
    assert i.call("fmi2GetReal", vr_array([10 ** 6]), 1, out) == ERROR
    assert i.set(F1=1e5, x1=25.0) == OK
    assert i.step(0.0, 1e-3) == OK
    assert i.get("w1")[0] < 0.0, "a load pressing down moves the deck down: w is upward"
    i.free()
    # The truck's GUID gives a truck, the bridge's a bridge; any other is refused.
    bad = Instance(lib, md, name="x", guid="{00000000-0000-0000-0000-000000000000}")
    assert bad.c is None and "is none of this binary's FMUs" in bad.last_error()
    assert f"Bridge {md.guid}" in bad.last_error()
