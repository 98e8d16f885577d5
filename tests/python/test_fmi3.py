"""The FMI 3.0 archives (target/fmu/fmi3/TimberTruck.fmu, Bridge.fmu): the same models through
the FMI 3.0 layer. fmpy validates them; fmpy and fmusim simulate them in Co-Simulation and
Model Exchange and equal the FMI 2.0 archives on the report's cases (linear tyre and lift-off);
the variables keep their names, value references, units and meaning; time and the event
indicators are Float64 variables; FMU states round-trip; directional and adjoint derivatives
agree; misuse is refused with the problem named.

The two standards run the same model code, and every importer here drives them through the
same sequence of model evaluations, so the outputs agree to rounding: 0 measured; the bound
is 1e-12 of the static load (the issue's)."""

import ctypes
import os
import pathlib
import shutil
import tempfile

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Model, FMU3Slave
from fmpy.validation import validate_fmu

import importers

FORCES = [f"F{i}" for i in range(1, 5)]


@pytest.fixture(scope="session")
def fmi3_truck(fmu_path):
    path = os.path.join(os.path.dirname(fmu_path), "fmi3", "TimberTruck.fmu")
    assert os.path.isfile(path), f"{path} is missing: run `cargo xtask fmu`"
    return path


@pytest.fixture(scope="session")
def fmi3_bridge(fmu_path):
    path = os.path.join(os.path.dirname(fmu_path), "fmi3", "Bridge.fmu")
    assert os.path.isfile(path), f"{path} is missing: run `cargo xtask fmu`"
    return path


@pytest.fixture(scope="session")
def unzipped3(fmi3_truck):
    d = tempfile.mkdtemp(prefix="timbertruck-fmi3-")
    extract(fmi3_truck, d)
    yield d
    shutil.rmtree(d, ignore_errors=True)


def test_both_validate_and_keep_the_fmi2_variables(fmu_path, our_bridge_fmu, fmi3_truck, fmi3_bridge):
    for two, three in ((fmu_path, fmi3_truck), (our_bridge_fmu, fmi3_bridge)):
        assert validate_fmu(three) == [], three
        md2, md3 = read_model_description(two), read_model_description(three)
        assert md3.fmiVersion == "3.0" and md3.instantiationToken == md2.guid
        assert md3.modelExchange and md3.coSimulation
        v3 = {v.name: v for v in md3.modelVariables}
        types = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean", "String": "String"}
        for v in md2.modelVariables:
            w = v3[v.name]
            assert (w.valueReference, w.type, w.causality, w.variability, w.description) == \
                (v.valueReference, types[v.type], v.causality, v.variability, v.description), v.name
            assert str(w.start) == str(v.start), (v.name, v.start, w.start)
            if v.type == "Real":
                # unit, display unit and nominal from the Float64 variable's declared type; a
                # variable without a unit (the bridge's load effects) has none in either
                t = w.declaredType
                if v.unit is None:
                    assert t is None and v.name.startswith("effect"), v.name
                    continue
                assert (t.unit, t.displayUnit, t.nominal) == (v.unit, v.displayUnit, v.nominal), (v.name, t)
        n = len(md2.modelVariables)
        assert v3["time"].causality == "independent" and v3["time"].valueReference == n
        assert [e.variable.valueReference for e in md3.eventIndicators] == list(range(n + 1, n + 1 + len(md3.eventIndicators)))
    assert len(read_model_description(fmi3_truck).eventIndicators) == 4
    import zipfile
    for three in (fmi3_truck, fmi3_bridge):
        with zipfile.ZipFile(three) as z:
            page = z.read("documentation/index.html").decode()
            assert "This archive is FMI 3.0" in page and "<!--VARIABLES-->" not in page
            assert {"binaries/x86_64-linux/", "binaries/x86_64-windows/"} <= {n.rsplit("/", 1)[0] + "/" for n in z.namelist()}


# The report's cases: no, half and full load over the bump and the step at 20 m/s, linear tyre
# and lift-off.
CASES = [(road, load, liftoff) for road in (1, 2) for load in (0.0, 0.5, 1.0) for liftoff in (False, True)]


def run(fmu, kind, road, load, liftoff, **extra):
    sv = {"road_profile": road, "load_fraction": load, "tyre_liftoff": liftoff, "Vx": 20.0}
    kw = dict(solver="CVode", relative_tolerance=1e-10) if kind == "ModelExchange" else {}
    kw.update(extra)
    return simulate_fmu(fmu, fmi_type=kind, stop_time=2.5, output_interval=1e-3, start_values=sv, output=FORCES + ["y", "contact4"], **kw)


@pytest.mark.parametrize("kind", ["CoSimulation", "ModelExchange"])
@pytest.mark.parametrize("road,load,liftoff", CASES)
def test_fmpy_runs_fmi3_as_fmi2(fmu_path, fmi3_truck, kind, road, load, liftoff):
    a, b = run(fmu_path, kind, road, load, liftoff), run(fmi3_truck, kind, road, load, liftoff)
    assert len(a) == len(b) and np.array_equal(a["time"], b["time"])
    static = np.max(a["F2"][:1])
    err = max(np.max(np.abs(a[n] - b[n])) for n in FORCES) / static
    assert err <= 1e-12, err
    assert np.array_equal(a["contact4"], b["contact4"])
    if liftoff and road == 1 and load == 0.0:
        assert not np.all(a["contact4"]), "the case lifts a wheel off"


@pytest.mark.parametrize("road,load,liftoff", [c for c in CASES if c[2]])
def test_fmpy_with_event_mode_runs_fmi3_as_fmi2(fmu_path, fmi3_truck, road, load, liftoff):
    """Co-Simulation with eventModeUsed: a step that meets a lift-off or landing asks for Event
    Mode (fmpy then enters it, updates the discrete states and re-enters Step Mode, and samples
    the outputs there once more); the forces are the FMI 2.0 run's."""
    a = run(fmu_path, "CoSimulation", road, load, liftoff)
    b = run(fmi3_truck, "CoSimulation", road, load, liftoff, use_event_mode=True)
    # each event adds a second sample at its step's end: drop the repeated times
    keep = np.concatenate([[True], np.diff(b["time"]) > 0])
    events = int(np.count_nonzero(~keep))
    b = b[keep]
    assert np.array_equal(a["time"], b["time"])
    err = max(np.max(np.abs(a[n] - b[n])) for n in FORCES) / np.max(a["F2"][:1])
    assert err <= 1e-12, err
    changes = int(np.count_nonzero(np.diff(a["contact4"].astype(int))))
    print(f"\nroad {road} load {load}: {events} steps asked for Event Mode, {changes} changes of the rear contact flag")
    if changes:
        assert events >= changes, "every step with a contact change asks for Event Mode"


def test_event_mode_in_co_simulation(fmi3_truck, unzipped3):
    """eventModeUsed: Event Mode after initialization, fmi3DoStep refused there, Step Mode by
    fmi3EnterStepMode; eventHandlingNeeded exactly on the steps where a wheel leaves or meets
    the road; fmi3UpdateDiscreteStates has nothing left to do."""
    md = read_model_description(fmi3_truck)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    said = []
    s = slave(md, unzipped3, said, eventModeUsed=True)
    try:
        s.setInt32([vr["road_profile"]], [1])
        s.setBoolean([vr["tyre_liftoff"]], [True])
        s.setFloat64([vr["load_fraction"]], [0.0])
        s.enterInitializationMode()
        s.exitInitializationMode()
        with pytest.raises(FMICallException):
            s.doStep(0.0, 1e-3)
        assert any("fmi3DoStep: not allowed in state EventMode (allowed in: StepMode)" in m for m in said), said
        assert s.updateDiscreteStates() == (False, False, False, False, False, 0.0)
        s.enterStepMode()
        contact = [vr[f"contact{i}"] for i in range(1, 5)]
        before, asked, changed = s.getBoolean(contact), [], []
        for k in range(2500):
            event, stop, early, last = s.doStep(k * 1e-3, 1e-3)
            assert not stop and not early and last == pytest.approx((k + 1) * 1e-3, abs=1e-15)
            now = s.getBoolean(contact)
            asked.append(event)
            changed.append(now != before)
            before = now
            if event:
                s.enterEventMode()
                assert s.updateDiscreteStates()[0] is False
                s.enterStepMode()
        # a step's contact flags change where it met an event (a wheel can leave and land in one
        # step and show no change, never the reverse)
        assert sum(changed) > 0 and all(a for a, c in zip(asked, changed) if c), (sum(asked), sum(changed))
        with pytest.raises(FMICallException):
            s.enterStepMode()
        assert any("fmi3EnterStepMode: not allowed in state StepMode (allowed in: EventMode)" in m for m in said), said
    finally:
        s.terminate()
        s.freeInstance()
    # without eventModeUsed there is no Event Mode to enter, and no step asks for it
    said.clear()
    s = slave(md, unzipped3, said)
    try:
        s.setInt32([vr["road_profile"]], [1])
        s.setBoolean([vr["tyre_liftoff"]], [True])
        s.setFloat64([vr["load_fraction"]], [0.0])
        s.enterInitializationMode()
        s.exitInitializationMode()
        assert not any(s.doStep(k * 1e-3, 1e-3)[0] for k in range(2500))
        with pytest.raises(FMICallException):
            s.enterEventMode()
        assert any("eventModeUsed = false: it has no Event Mode" in m for m in said), said
    finally:
        s.freeInstance()


@pytest.mark.skipif(importers.binary("fmusim") is None, reason=importers.skip_reason("fmusim"))
@pytest.mark.parametrize("interface", ["cs", "me"])
@pytest.mark.parametrize("road,load,liftoff", [(1, 0.0, True), (2, 1.0, False)])
def test_fmusim_runs_fmi3_as_fmi2(fmu_path, fmi3_truck, tmp_path, interface, road, load, liftoff):
    sv = {"road_profile": road, "load_fraction": load, "tyre_liftoff": liftoff, "Vx": 20.0}
    (tmp_path / "2").mkdir()
    (tmp_path / "3").mkdir()
    a = importers.fmusim(fmu_path, tmp_path / "2", interface, sv, 2.5, 1e-3)
    b = importers.fmusim(fmi3_truck, tmp_path / "3", interface, sv, 2.5, 1e-3)
    assert np.array_equal(a.time, b.time) and np.array_equal(a.contact, b.contact)
    static = a.force[1, 0]
    err = float(np.max(np.abs(a.force - b.force))) / static
    print(f"\nfmusim {interface} road {road} load {load} lift-off {liftoff}: FMI 3.0 vs 2.0 {err:.1e} of the static load, {len(a.time)} rows")
    assert err <= 1e-12, err
    if interface == "cs":
        # fmusim with Event Mode (it enters it where a step asks, and records the outputs there)
        (tmp_path / "e").mkdir()
        e = importers.fmusim(fmi3_truck, tmp_path / "e", interface, sv, 2.5, 1e-3, extra=["--event-mode-used"])
        keep = np.concatenate([[True], np.diff(e.time) > 0])
        assert np.array_equal(e.time[keep], a.time)
        assert float(np.max(np.abs(e.force[:, keep] - a.force))) <= 1e-12 * static
        print(f"  with --event-mode-used: {int(np.count_nonzero(~keep))} repeated event rows, the same forces")


@pytest.mark.parametrize("kind", ["CoSimulation", "ModelExchange"])
def test_the_bridge_runs_fmi3_as_fmi2(our_bridge_fmu, fmi3_bridge, tmp_path, kind):
    from test_bridge_modes import beam_modes_file, crossing
    import coupling as cp
    f = beam_modes_file(tmp_path / "ss10.json", cp.Beam())
    # The same binary behind two ABIs under the same solver: equal whatever the output interval
    # and tolerance. In Model Exchange fmpy restarts CVode at every output point (the inputs
    # change there), and 1 ms at rtol 1e-10 took 64 s for the four runs: 10 ms at 1e-6 there.
    me = kind == "ModelExchange"
    solver = dict(interval=1e-2, rtol=1e-6) if me else {}
    for start in ({}, {"modes_file": f, "x_out": 3.3}):
        a, b = crossing(our_bridge_fmu, kind, **solver, **start), crossing(fmi3_bridge, kind, **solver, **start)
        peak = np.max(np.abs(a["w_mid"]))
        err = max(np.max(np.abs(a[n] - b[n])) for n in ("w_mid", "w_out", "w1", "w2")) / peak
        assert peak > 1e-3 and err <= 1e-12, (kind, start, err)


def slave(md, unzipped, messages, **instantiate):
    s = FMU3Slave(guid=md.instantiationToken, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="t")
    s.instantiate(logMessage=lambda env, status, category, message: messages.append(message.decode()), loggingOn=True, **instantiate)
    return s


def test_time_and_event_indicators_are_variables(fmi3_truck, unzipped3):
    md = read_model_description(fmi3_truck)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    said = []
    m = FMU3Model(guid=md.instantiationToken, unzipDirectory=unzipped3, modelIdentifier=md.modelExchange.modelIdentifier, instanceName="me")
    m.instantiate(logMessage=lambda env, status, category, message: said.append(message.decode()), loggingOn=True)
    try:
        m.setBoolean([vr["tyre_liftoff"]], [True])
        # the report's bump under the front axle group 0.5 s after the start (x1 = x_start + 20 (t − t_start) − s1)
        m.setInt32([vr["road_profile"]], [1])
        m.setFloat64([vr["bump_x"]], [0.5 * 20.0 - 1.365])
        m.enterInitializationMode(startTime=0.25)
        m.exitInitializationMode()
        assert m.getFloat64([vr["time"]]) == [0.25], "the start time of fmi3EnterInitializationMode"
        assert m.getNumberOfEventIndicators() == 4 and m.getNumberOfContinuousStates() == 20
        m.enterContinuousTimeMode()
        ind = (ctypes.c_double * 4)()
        m.getEventIndicators(ind, 4)
        # at rest on the level road, each tyre carries its static load: the indicator is 1
        assert list(ind) == pytest.approx([1.0] * 4, abs=1e-12)
        # with the states still at rest, the bump's crest under the front axle group
        # compresses its tyre only
        m.setTime(0.7625)
        assert m.getFloat64([vr["time"]]) == [0.7625]
        m.getEventIndicators(ind, 4)
        assert ind[0] > 2.0 and list(ind[1:]) == pytest.approx([1.0] * 3, abs=1e-12), list(ind)
        assert m.getFloat64([vr[f"contact_event{i}"] for i in range(1, 5)]) == list(ind)
        # in one call with the table's variables, in the order asked
        got = m.getFloat64([vr["contact_event1"], vr["Vx"], vr["time"], vr["contact_event2"]])
        assert got == [ind[0], 20.0, 0.7625, ind[1]]
        with pytest.raises(FMICallException):
            m.setFloat64([vr["time"]], [1.0])
        assert any("fmi3SetFloat64: time (the independent variable) cannot be set" in s for s in said), said
        with pytest.raises(FMICallException):
            m.setFloat64([vr["contact_event1"]], [1.0])
        assert any("contact_event1 is an event indicator" in s for s in said), said
    finally:
        m.terminate()
        m.freeInstance()


def test_fmu_states_round_trip_and_derivatives_agree(fmi3_truck, unzipped3):
    md = read_model_description(fmi3_truck)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    said = []
    s = slave(md, unzipped3, said)
    try:
        s.setInt32([vr["road_profile"]], [1])
        s.setBoolean([vr["tyre_liftoff"]], [True])
        s.setFloat64([vr["load_fraction"]], [0.0])
        s.enterInitializationMode(startTime=0.0)
        s.exitInitializationMode()
        forces = [vr[f] for f in FORCES]
        t = 0.0
        for _ in range(500):
            s.doStep(t, 1e-3)
            t += 1e-3
        state = s.getFMUState()
        blob = s.serializeFMUState(state)
        ahead, times = [], []
        for _ in range(400):
            times.append(t)
            s.doStep(t, 1e-3)
            t += 1e-3
            ahead.append(s.getFloat64(forces))
        copy = s.deserializeFMUState(blob)
        s.setFMUState(copy)
        again = []
        for t in times:
            s.doStep(t, 1e-3)
            again.append(s.getFloat64(forces))
        assert again == ahead, "replay from the deserialized state is bit-identical"
        s.freeFMUState(state)
        s.freeFMUState(copy)
        # adjoint = Jᵀ·seed with J from the directional derivatives (columns, unit seeds)
        unknowns, knowns = forces, [vr[f"z{i}"] for i in range(1, 5)]
        jac = np.array([s.getDirectionalDerivative(unknowns, [k], [1.0]) for k in knowns]).T
        seed = [0.3, -1.2, 2.0, 0.7]
        adj = s.getAdjointDerivative(unknowns, knowns, seed, nSensitivity=len(knowns))
        assert np.abs(jac).max() > 1e3, "∂F/∂z is the tyre stiffness"
        assert np.allclose(adj, jac.T @ seed, rtol=1e-12, atol=0.0)
    finally:
        s.terminate()
        s.freeInstance()


def test_misuse_is_refused_with_the_problem_named(fmi3_truck, unzipped3):
    md = read_model_description(fmi3_truck)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    said = []
    # a token of no FMU of this binary
    bad = FMU3Slave(guid="{00000000-0000-0000-0000-000000000000}", unzipDirectory=unzipped3, modelIdentifier="TimberTruck", instanceName="t")
    with pytest.raises(Exception):
        bad.instantiate(logMessage=lambda env, status, category, message: said.append(message.decode()))
    assert any("instantiationToken {00000000-0000-0000-0000-000000000000} is none of this binary's FMUs" in m and md.instantiationToken in m
               for m in said), said
    said.clear()
    s = slave(md, unzipped3, said)
    try:
        with pytest.raises(FMICallException):
            s.getFloat32([vr["Vx"]])
        assert any("value reference" in m and "is not a Float32" in m for m in said), said
        with pytest.raises(FMICallException):
            s.setFloat64([vr["load_fraction"]], [1.5])
        assert any("fmi3SetFloat64" in m and "load_fraction" in m and "1.5" in m for m in said), said
        with pytest.raises(FMICallException):
            s.doStep(0.0, 1e-3)
        assert any(m.startswith("fmi3DoStep: ") for m in said), said
        with pytest.raises(FMICallException):
            s.enterConfigurationMode()
        assert any("no structural parameters" in m for m in said), said
        assert any("fmi3DoStep: not allowed in state Instantiated (allowed in: StepMode)" in m for m in said), said
        s.enterInitializationMode()
        s.exitInitializationMode()
        with pytest.raises(FMICallException):
            s.getFloat64([vr["F1"], len(md.modelVariables) + 99])
        assert any(f"unknown value reference {len(md.modelVariables) + 99}" in m for m in said), said
        with pytest.raises(FMICallException):
            s.setFloat64([vr["z1"]], [float("nan")])
        assert any("z1" in m and "nan" in m.lower() for m in said), said
        # no fmi2 name in any message of an FMI 3.0 instance
        assert not any("fmi2" in m for m in said), said
    finally:
        s.freeInstance()


def threaded_case(md, unzipped, seed):
    """An FMI 3.0 Co-Simulation run with a state saved, serialized and restored; every force bit."""
    import struct
    vr = {v.name: v.valueReference for v in md.modelVariables}
    said = []
    s = slave(md, unzipped, said)
    bits = []
    try:
        s.setFloat64([vr["load_fraction"], vr["Vx"]], [[1.0, 0.5, 0.0][seed % 3], 5.0 + 2.5 * seed])
        s.setInt32([vr["road_profile"]], [1])
        s.setBoolean([vr["tyre_liftoff"]], [seed % 2 == 1])
        s.enterInitializationMode()
        s.exitInitializationMode()
        forces = [vr[f] for f in FORCES]
        state = None
        for k in range(2000):
            s.doStep(k * 1e-3, 1e-3)
            bits.append(struct.pack("4d", *s.getFloat64(forces)))
            if k == 999:
                state = s.getFMUState()
        copy = s.deserializeFMUState(s.serializeFMUState(state))
        s.setFMUState(copy)
        for k in range(1000, 1500):
            s.doStep(k * 1e-3, 1e-3)
            bits.append(struct.pack("4d", *s.getFloat64(forces)))
        s.freeFMUState(state)
        s.freeFMUState(copy)
        s.terminate()
    finally:
        s.freeInstance()
    return b"".join(bits)


def test_eight_threads_match_a_serial_run(fmi3_truck, unzipped3):
    """8 threads, each with its own FMI 3.0 instances, at once (ctypes releases the GIL in each
    foreign call): bit-identical to a serial run."""
    import threading
    md = read_model_description(fmi3_truck)
    serial = {k: threaded_case(md, unzipped3, k) for k in range(8)}
    got, errors = {}, []

    def work(k):
        try:
            got[k] = threaded_case(md, unzipped3, k)
        except Exception as e:  # reported below with the thread's seed
            errors.append((k, repr(e)))

    threads = [threading.Thread(target=work, args=(k,)) for k in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors, errors
    assert got == serial
    assert len(set(serial.values())) == 8, "the cases differ"


def test_null_pointers_and_foreign_instances_are_refused(fmi3_truck, unzipped3):
    """Through the C functions themselves: NULL arrays and outputs give fmi3Error (3) with the
    argument named, a NULL or foreign instance gives fmi3Error without a crash, NULL names
    instantiate nothing."""
    from ctypes import POINTER, byref, c_bool, c_double, c_size_t, c_uint32, c_void_p
    md = read_model_description(fmi3_truck)
    said = []
    s = slave(md, unzipped3, said)
    try:
        s.enterInitializationMode()
        s.exitInitializationMode()
        lib, c = s.dll, s.component
        lib.fmi3GetFloat64.restype = lib.fmi3DoStep.restype = lib.fmi3GetNumberOfContinuousStates.restype = ctypes.c_int
        out = (c_double * 1)()
        assert lib.fmi3GetFloat64(c, None, c_size_t(1), out, c_size_t(1)) == 3
        assert any("fmi3GetFloat64: valueReferences or values is NULL" in m for m in said), said
        vrs = (c_uint32 * 1)(0)
        assert lib.fmi3GetFloat64(c, vrs, c_size_t(1), out, c_size_t(2)) == 3
        assert any("nValues = 2 for 1 value references" in m for m in said), said
        flag, last = c_bool(), c_double()
        assert lib.fmi3DoStep(c, c_double(0.0), c_double(1e-3), c_bool(True), None, byref(flag), byref(flag), byref(last)) == 3
        assert any(m.startswith("fmi3DoStep: eventHandlingNeeded") and "is NULL" in m for m in said), said
        assert lib.fmi3GetNumberOfContinuousStates(c, None) == 3
        # a NULL instance, and a pointer that is no instance of ours
        junk = (c_double * 64)()
        assert lib.fmi3GetFloat64(None, vrs, c_size_t(1), out, c_size_t(1)) == 3
        assert lib.fmi3GetFloat64(ctypes.cast(junk, c_void_p), vrs, c_size_t(1), out, c_size_t(1)) == 3
        lib.fmi3FreeInstance(None)
        lib.fmi3InstantiateCoSimulation.restype = c_void_p
        from fmpy.fmi3 import fmi3IntermediateUpdateCallback
        assert lib.fmi3InstantiateCoSimulation(None, md.instantiationToken.encode(), None, False, False, False, False, None, c_size_t(0),
                                               None, s.logMessage, fmi3IntermediateUpdateCallback()) is None
        assert any("instanceName is NULL or empty" in m for m in said), said
    finally:
        s.freeInstance()
