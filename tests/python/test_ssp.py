"""The truck-on-bridge system as an SSP archive (tests/bridge/SystemStructure.ssd with both
FMUs), run by two masters that are not ours: fmpy's SSP runner and libcosim (libcosimpy),
whose step size is an integer number of nanoseconds."""

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import get_connections, read_ssd

import coupling as cp

BEAM, TRUCK = cp.Beam(), cp.Truck(Vx=20.0, load_fraction=1.0)
T_END = 2.62


@pytest.fixture(scope="module")
def reference():
    t = np.arange(int(round(T_END / 1e-3)) + 1) * 1e-3
    mid, _ = cp.monolithic(BEAM, TRUCK, t)
    return t, mid


def test_the_ssd_matches_both_model_descriptions(truck_on_bridge_ssp, fmu_path, bridge_fmu):
    ssd = read_ssd(truck_on_bridge_ssp, validate=True)  # against the SSP 1.0 schemas
    mds = {"Truck": read_model_description(fmu_path), "Bridge": read_model_description(bridge_fmu)}
    for c in ssd.system.elements:
        variables = {v.name: v for v in mds[c.name].modelVariables}
        for k in c.connectors:
            assert k.name in variables, (c.name, k.name)
            assert variables[k.name].causality == k.kind, (c.name, k.name, variables[k.name].causality)
    wired = {(a.parent.name, a.name, b.parent.name, b.name) for a, b in get_connections(ssd.system)}
    expected = set()
    for i in range(1, 5):
        expected |= {("Truck", f"F{i}", "Bridge", f"F{i}"), ("Truck", f"x{i}", "Bridge", f"x{i}"),
                     ("Bridge", f"w{i}", "Truck", f"z{i}")}
    assert wired == expected
    # the parameters in the SSD are the ones the Python masters and the reference use
    values = {p.name: float(p.value) for p in cp.ssp_parameter_set(truck_on_bridge_ssp).parameters}
    assert values == {"Truck.Vx": TRUCK.Vx, "Truck.load_fraction": TRUCK.load_fraction, "Bridge.L": BEAM.L,
                      "Bridge.EI": BEAM.EI, "Bridge.mu": BEAM.mu, "Bridge.zeta": BEAM.zeta, "Bridge.x0": BEAM.x0,
                      "Bridge.n_modes": BEAM.modes}


def jacobi(model_description, unzipped, bridge, h):
    return cp.cosimulate((model_description, unzipped), bridge, BEAM, TRUCK, h, "jacobi", t_end=T_END)


def test_fmpy_ssp_runner(truck_on_bridge_ssp, model_description, unzipped, bridge, reference):
    """fmpy's runner is a Jacobi master: it must give what our Jacobi master gives, and both
    carry Jacobi's first-order error against the monolithic solution."""
    res = simulate_ssp(truck_on_bridge_ssp, stop_time=T_END, step_size=1e-3,
                       parameter_set=cp.ssp_parameter_set(truck_on_bridge_ssp))
    # fmpy records the outputs after each step against the time at the step's start
    mid = np.concatenate([[0.0], res["Bridge.w_mid"]])
    ours = jacobi(model_description, unzipped, bridge, 1e-3)
    n = min(len(mid), len(ours.w_mid))
    assert n >= len(ours.w_mid) - 1
    peak = np.max(np.abs(ours.w_mid))
    assert np.max(np.abs(mid[:n] - ours.w_mid[:n])) < 1e-9 * peak
    t, exact = reference
    err = np.max(np.abs(mid[:n] - exact[:n])) / np.max(np.abs(exact))
    assert 1e-4 < err < 1e-2, err


def libcosim_run(ssp, step_ns, t_end):
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    log_output_level(CosimLogLevel.WARNING)
    ex = CosimExecution.from_ssp_file(ssp, step_size=step_ns)
    b = ex.slave_index_from_instance_name("Bridge")
    tr = ex.slave_index_from_instance_name("Truck")
    bv = {v.name.decode(): v.reference for v in ex.slave_variables(b)}
    tv = {v.name.decode(): v.reference for v in ex.slave_variables(tr)}
    obs = CosimObserver.create_time_series(buffer_size=100000)
    ex.add_observer(obs)
    obs.start_time_series(b, bv["w_mid"], CosimVariableType.REAL)
    obs.start_time_series(tr, tv["F1"], CosimVariableType.REAL)
    n = int(t_end * 1e9) // step_ns
    assert ex.simulate_until(n * step_ns)
    times, steps, mid = obs.time_series_real_samples(b, bv["w_mid"], from_step=0, sample_count=n + 10)
    _, _, f1 = obs.time_series_real_samples(tr, tv["F1"], from_step=0, sample_count=n + 10)
    return np.array(times) * 1e-9, np.array(mid), np.array(f1), n


def test_libcosim(truck_on_bridge_ssp, model_description, unzipped, bridge, reference):
    """libcosim's fixed-step algorithm on the same SSP: a Jacobi master too."""
    times, mid, f1, n = libcosim_run(truck_on_bridge_ssp, 1_000_000, T_END)
    ours = jacobi(model_description, unzipped, bridge, 1e-3)
    k = np.rint(times / 1e-3).astype(int)
    assert len(k) >= n - 1 and np.allclose(times, k * 1e-3, atol=1e-15)
    peak = np.max(np.abs(ours.w_mid))
    assert np.max(np.abs(mid - ours.w_mid[k])) < 1e-9 * peak
    assert np.max(np.abs(f1 - ours.F[k, 0])) < 1e-9 * np.max(ours.F[:, 0])
    t, exact = reference
    assert np.max(np.abs(mid - exact[k])) / np.max(np.abs(exact)) < 1e-2


def test_libcosim_step_that_is_not_a_whole_number_of_microseconds(truck_on_bridge_ssp, model_description, unzipped,
                                                                 bridge):
    """A step of 1/3 ms is 333 333 ns in libcosim: the FMU gets h = 333333e-9 s and the
    communication points n·h, and must agree with a master that steps exactly that h."""
    step_ns = 333_333
    times, mid, _, n = libcosim_run(truck_on_bridge_ssp, step_ns, T_END)
    h = step_ns * 1e-9
    ours = cp.cosimulate((model_description, unzipped), bridge, BEAM, TRUCK, h, "jacobi", t_end=n * h)
    k = np.rint(times / h).astype(int)
    assert len(k) >= n - 1
    assert np.max(np.abs(mid - ours.w_mid[k])) < 1e-9 * np.max(np.abs(ours.w_mid))


def whole_deck_ssd():
    """The SSD with a beam for the whole deck (twice the EI and mass per length) that carries
    both wheel lines: each force connection scaled by 2 (ssc:LinearTransformation)."""
    s = (cp.BRIDGE_DIR / "SystemStructure.ssd").read_text()
    for i in range(1, 5):
        old = f'<ssd:Connection startElement="Truck" startConnector="F{i}" endElement="Bridge" endConnector="F{i}"/>'
        assert old in s
        s = s.replace(old, old[:-2] + '><ssc:LinearTransformation factor="2.0"/></ssd:Connection>')
    for old, new in (('value="2.2e9"', 'value="4.4e9"'), ('value="5250.0"', 'value="10500.0"')):
        assert s.count(old) == 1
        s = s.replace(old, new)
    return s


def test_both_wheel_lines_on_a_whole_deck_beam(truck_on_bridge_ssp, fmu_path, bridge_fmu, tmp_path):
    """A beam for the whole deck loaded by both wheel lines (forces × 2) deflects as the
    half-deck beam loaded by one: libcosim applies the connection factor. fmpy's runner
    ignores ssc:LinearTransformation, so there the whole-deck beam sees one wheel line only
    and deflects about half as much (use the half-deck beam with fmpy)."""
    whole = cp.build_ssp(fmu_path, bridge_fmu, tmp_path / "whole.ssp", whole_deck_ssd())
    _, half_mid, _, _ = libcosim_run(truck_on_bridge_ssp, 1_000_000, T_END)
    _, whole_mid, _, _ = libcosim_run(whole, 1_000_000, T_END)
    assert np.max(np.abs(whole_mid - half_mid)) < 1e-12 * np.max(half_mid)
    res = simulate_ssp(whole, stop_time=T_END, step_size=1e-3, parameter_set=cp.ssp_parameter_set(whole))
    ratio = np.max(res["Bridge.w_mid"]) / np.max(half_mid)
    assert 0.4 < ratio < 0.6, ratio
