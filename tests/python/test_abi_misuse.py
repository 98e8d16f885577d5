"""Every exported function, called the way a careless or hostile importer could. Each case
asserts the exact status, that the logger got a message naming the problem, and that the
instance still works afterwards where the standard lets the importer go on."""

import ctypes
import math
from ctypes import byref, c_char_p, c_double, c_int, c_size_t, c_void_p

import pytest

from helpers import COMPONENT_FUNCTIONS, DISCARD, ERROR, OK, SIGNATURES, real_array, vr_array

NAN, INF = float("nan"), float("inf")


def zero_args(fname):
    """Arguments of the right C types, all zero / NULL, for everything after the component."""
    args = []
    for t in SIGNATURES[fname][0][1:]:
        args.append(None if t not in (c_int, c_size_t, c_double, ctypes.c_uint) else 0)
    return args


@pytest.mark.parametrize("fname", COMPONENT_FUNCTIONS)
def test_null_component_is_refused(lib, fname):
    assert getattr(lib.f, fname)(None, *zero_args(fname)) == ERROR


@pytest.mark.parametrize("fname", COMPONENT_FUNCTIONS)
def test_freed_component_is_refused(lib, inst, fname):
    # A pointer to freed memory cannot be made safe in general; this checks the common case of
    # a component used right after fmi2FreeInstance (the magic word is cleared first).
    i = inst()
    c = i.c
    i.free()
    assert getattr(lib.f, fname)(c, *zero_args(fname)) == ERROR


def test_free_instance_tolerates_null(lib):
    lib.f.fmi2FreeInstance(None)


def test_inquiry_functions(lib):
    assert lib.f.fmi2GetVersion() == b"2.0"
    assert lib.f.fmi2GetTypesPlatform() == b"default"


# ----- fmi2Instantiate ------------------------------------------------------------------------

def test_instantiate_refuses_bad_arguments(lib, model_description, inst):
    assert inst(guid="{00000000-0000-0000-0000-000000000000}").c is None
    assert inst(fmu_type=2).c is None
    assert inst(name=None).c is None
    assert inst(name="").c is None
    assert inst(guid=False).c is None
    i = inst(fmu_type=2)
    assert "fmuType = 2 is neither" in i.last_error()
    assert inst(fmu_type=0).c is not None  # Model Exchange
    i = inst(guid="{bad}")
    # Refused with the GUIDs this binary serves listed (a stale description is told which).
    assert "fmuGUID {bad} is none of this binary's FMUs" in i.last_error()
    assert f"TimberTruck {model_description.guid}" in i.last_error() and "Bridge {" in i.last_error()
    assert lib.f.fmi2Instantiate(b"x", 1, model_description.guid.encode(), b"file:///tmp", None, 0, 0) is None


@pytest.mark.parametrize("uri,expect", [
    ("file:///tmp/with%20space/resources", "/tmp/with space/resources"),
    ("file:///tmp/raw space/resources", "/tmp/raw space/resources"),
    ("file:///C:/Program%20Files/TimberTruck/resources", "C:/Program Files/TimberTruck/resources"),
    ("file:/tmp/one-slash", "/tmp/one-slash"),
    ("file://localhost/tmp/host", "/tmp/host"),
    ("file:///tmp/%E2%82%AC%25", "/tmp/€%"),
])
def test_resource_uri_forms(inst, uri, expect):
    i = inst(resource=uri, logging_on=True)
    assert i.c
    assert any(f"resources: {expect}" in m for _, _, m in i.messages), i.messages
    i.ready()
    assert i.step(0.0, 1e-3) == OK


@pytest.mark.parametrize("uri", ["http://example.org/resources", "file://server/share", "file:///bad%zz", None])
def test_unusable_resource_uri_is_a_warning_not_a_failure(inst, uri):
    i = inst(resource=uri, logging_on=True)
    assert i.c
    assert any(s == 1 and "resource" in m for s, _, m in i.messages), i.messages
    i.ready()
    assert i.step(0.0, 1e-3) == OK


# ----- call sequence ---------------------------------------------------------------------------

def make_in_state(inst, state, fmu_type=1):
    i = inst(fmu_type=fmu_type)
    if state == "Instantiated":
        return i
    i.call("fmi2SetupExperiment", 0, 0.0, 0.0, 0, 0.0)
    i.call("fmi2EnterInitializationMode")
    if state == "InitializationMode":
        return i
    assert i.call("fmi2ExitInitializationMode") == OK
    if state in ("StepComplete", "EventMode"):
        return i
    if state == "ContinuousTimeMode":
        assert i.call("fmi2NewDiscreteStates", byref(EventInfo())) == OK
        assert i.call("fmi2EnterContinuousTimeMode") == OK
        return i
    if state == "Terminated":
        assert i.call("fmi2Terminate") == OK
        return i
    if state == "Error":
        # No finite input can make the state overflow, so the Error state is reached through a
        # serialized state whose mode byte says Error (with its checksum recomputed).
        st, blob = serialized(i)
        forged = with_checksum(blob[:32] + bytes([ERROR_MODE_BYTE]) + blob[33:])
        out = c_void_p()
        assert i.call("fmi2DeSerializeFMUstate", forged, len(forged), byref(out)) == OK, i.last_error()
        assert i.call("fmi2SetFMUstate", out) == OK
        return i
    raise ValueError(state)


# The mode byte of the Error state in a serialized FMU state (src/fmi/mod.rs, Mode::Error).
ERROR_MODE_BYTE = 128

CS_STATES = ["Instantiated", "InitializationMode", "StepComplete", "Terminated", "Error"]
ME_STATES = ["Instantiated", "InitializationMode", "EventMode", "ContinuousTimeMode", "Terminated", "Error"]
ALL_STATES = set(CS_STATES) | set(ME_STATES)
READ = {"InitializationMode", "StepComplete", "EventMode", "ContinuousTimeMode", "Terminated", "Error"}
ME_READ = {"InitializationMode", "EventMode", "ContinuousTimeMode", "Terminated", "Error"}


class EventInfo(ctypes.Structure):
    _fields_ = [("newDiscreteStatesNeeded", c_int), ("terminateSimulation", c_int),
                ("nominalsOfContinuousStatesChanged", c_int), ("valuesOfContinuousStatesChanged", c_int),
                ("nextEventTimeDefined", c_int), ("nextEventTime", c_double)]


# name: (call, states it is allowed in, interface type: "both", "me" or "cs").
def calls(i):
    z1, f1, csf = i.vr["z1"], i.vr["F1"], i.vr["Csf"]
    out = (c_double * 1)()
    x20 = (c_double * 20)()
    ind = (c_double * 4)()
    st = c_void_p()
    flag = (c_int * 1)()
    return {
        "fmi2SetupExperiment": (lambda: i.call("fmi2SetupExperiment", 0, 0.0, 0.0, 0, 0.0), {"Instantiated"}, "both"),
        "fmi2EnterInitializationMode": (lambda: i.call("fmi2EnterInitializationMode"), {"Instantiated"}, "both"),
        "fmi2ExitInitializationMode": (lambda: i.call("fmi2ExitInitializationMode"), {"InitializationMode"}, "both"),
        "fmi2Terminate": (lambda: i.call("fmi2Terminate"), {"StepComplete", "EventMode", "ContinuousTimeMode"}, "both"),
        "fmi2GetReal": (lambda: i.call("fmi2GetReal", vr_array([f1]), 1, out), READ, "both"),
        "fmi2SetReal input": (lambda: i.set_real([z1], [0.0]),
                              {"Instantiated", "InitializationMode", "StepComplete", "EventMode", "ContinuousTimeMode"}, "both"),
        "fmi2SetReal parameter": (lambda: i.set_real([csf], [2e5]), {"Instantiated", "InitializationMode"}, "both"),
        "fmi2GetDirectionalDerivative": (lambda: i.call("fmi2GetDirectionalDerivative", vr_array([f1]), 1, vr_array([z1]), 1,
                                                        real_array([1.0]), out), READ, "both"),
        "fmi2DoStep": (lambda: i.step(0.0, 1e-3), {"StepComplete"}, "cs"),
        "fmi2SetRealInputDerivatives": (lambda: i.call("fmi2SetRealInputDerivatives", vr_array([z1]), 1,
                                                       (c_int * 1)(1), real_array([0.0])),
                                        {"Instantiated", "InitializationMode", "StepComplete"}, "cs"),
        "fmi2GetRealOutputDerivatives": (lambda: i.call("fmi2GetRealOutputDerivatives", vr_array([f1]), 1,
                                                        (c_int * 1)(1), out), {"StepComplete", "Terminated", "Error"}, "cs"),
        "fmi2GetRealStatus": (lambda: i.call("fmi2GetRealStatus", 2, out), {"StepComplete", "Terminated"}, "cs"),
        "fmi2EnterEventMode": (lambda: i.call("fmi2EnterEventMode"), {"EventMode", "ContinuousTimeMode"}, "me"),
        "fmi2NewDiscreteStates": (lambda: i.call("fmi2NewDiscreteStates", byref(EventInfo())), {"EventMode"}, "me"),
        "fmi2EnterContinuousTimeMode": (lambda: i.call("fmi2EnterContinuousTimeMode"), {"EventMode"}, "me"),
        "fmi2CompletedIntegratorStep": (lambda: i.call("fmi2CompletedIntegratorStep", 1, flag, flag), {"ContinuousTimeMode"}, "me"),
        "fmi2SetTime": (lambda: i.call("fmi2SetTime", 0.0), {"EventMode", "ContinuousTimeMode"}, "me"),
        "fmi2SetContinuousStates": (lambda: i.call("fmi2SetContinuousStates", x20, 20), {"ContinuousTimeMode"}, "me"),
        "fmi2GetContinuousStates": (lambda: i.call("fmi2GetContinuousStates", x20, 20), ME_READ, "me"),
        "fmi2GetDerivatives": (lambda: i.call("fmi2GetDerivatives", x20, 20), ME_READ, "me"),
        "fmi2GetEventIndicators": (lambda: i.call("fmi2GetEventIndicators", ind, 4), ME_READ, "me"),
        "fmi2GetNominalsOfContinuousStates": (lambda: i.call("fmi2GetNominalsOfContinuousStates", x20, 20),
                                              ME_READ | {"Instantiated"}, "me"),
        "fmi2GetFMUstate": (lambda: i.call("fmi2GetFMUstate", byref(st)), ALL_STATES, "both"),
        "fmi2Reset": (lambda: i.call("fmi2Reset"), ALL_STATES, "both"),
    }


CALL_NAMES = ["fmi2SetupExperiment", "fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2Terminate",
              "fmi2GetReal", "fmi2SetReal input", "fmi2SetReal parameter", "fmi2GetDirectionalDerivative", "fmi2DoStep",
              "fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives", "fmi2GetRealStatus", "fmi2EnterEventMode",
              "fmi2NewDiscreteStates", "fmi2EnterContinuousTimeMode", "fmi2CompletedIntegratorStep", "fmi2SetTime",
              "fmi2SetContinuousStates", "fmi2GetContinuousStates", "fmi2GetDerivatives", "fmi2GetEventIndicators",
              "fmi2GetNominalsOfContinuousStates", "fmi2GetFMUstate", "fmi2Reset"]
CASES = [(1, s) for s in CS_STATES] + [(0, s) for s in ME_STATES]


def test_call_table_covers_every_case():
    class Dummy:
        vr = {"z1": 0, "F1": 4, "Csf": 30}
    assert sorted(calls(Dummy())) == sorted(CALL_NAMES)


@pytest.mark.parametrize("fmu_type,state", CASES)
@pytest.mark.parametrize("what", CALL_NAMES)
def test_call_sequence(inst, fmu_type, state, what):
    i = make_in_state(inst, state, fmu_type)
    fn, allowed, iface = calls(i)[what]
    before = len(i.messages)
    status = fn()
    mine = iface == "both" or iface == ("me" if fmu_type == 0 else "cs")
    if mine and state in allowed:
        assert status == OK, i.last_error()
    else:
        assert status == ERROR
        new = [m for s, _, m in i.messages[before:] if s == ERROR]
        expect = ("in state " + state) if mine else ("is a Model Exchange function" if iface == "me" else "is a Co-Simulation function")
        assert new and expect in new[-1], new
    # Where the standard allows going on, the instance still works: a reset brings it back.
    assert i.call("fmi2Reset") == OK
    i.ready()
    if fmu_type == 1:
        assert i.step(0.0, 1e-3) == OK
    else:
        assert i.call("fmi2NewDiscreteStates", byref(EventInfo())) == OK
        assert i.call("fmi2EnterContinuousTimeMode") == OK


@pytest.mark.parametrize("fmu_type", [0, 1])
def test_error_state_allows_only_diagnostics_and_reset(inst, fmu_type):
    i = make_in_state(inst, "Error", fmu_type)
    assert i.step(0.0, 1e-3) == ERROR
    assert i.call("fmi2Terminate") == ERROR
    assert i.call("fmi2EnterContinuousTimeMode") == ERROR
    s, _ = i.get_real([i.vr["F1"]])
    assert s == OK
    assert i.call("fmi2Reset") == OK
    i.ready()
    if fmu_type == 1:
        assert i.step(0.0, 1e-3) == OK


# ----- values ----------------------------------------------------------------------------------

def ready(inst, **params):
    return inst().ready(**params)


@pytest.mark.parametrize("fname", ["fmi2GetReal", "fmi2SetReal"])
def test_unknown_value_reference(inst, fname):
    i = ready(inst)
    buf = real_array([0.0])
    assert i.call(fname, vr_array([1_000_000]), 1, buf) == ERROR
    assert "unknown value reference 1000000" in i.last_error()
    assert i.step(0.0, 1e-3) == OK


@pytest.mark.parametrize("fname,ctype", [("fmi2GetInteger", c_int), ("fmi2GetBoolean", c_int),
                                         ("fmi2GetString", c_char_p), ("fmi2SetInteger", c_int),
                                         ("fmi2SetBoolean", c_int), ("fmi2SetString", c_char_p)])
def test_wrong_variable_type(inst, fname, ctype):
    i = ready(inst)
    buf = (ctype * 1)()
    assert i.call(fname, vr_array([i.vr["F1"]]), 1, buf) == ERROR
    assert "F1) is a Real variable" in i.last_error()
    assert i.call(fname, vr_array([424242]), 1, buf) == ERROR
    assert "unknown value reference 424242" in i.last_error()
    assert i.call(fname, vr_array([]), 0, buf) == OK
    assert i.step(0.0, 1e-3) == OK


def null_cases(i):
    vr1 = vr_array([i.vr["F1"]])
    z1 = vr_array([i.vr["z1"]])
    buf = real_array([0.0])
    order = (c_int * 1)(1)
    st = c_void_p()
    assert i.call("fmi2GetFMUstate", byref(st)) == OK
    return {
        "GetReal vr": ("fmi2GetReal", (None, 1, buf)),
        "GetReal value": ("fmi2GetReal", (vr1, 1, None)),
        "SetReal vr": ("fmi2SetReal", (None, 1, buf)),
        "SetReal value": ("fmi2SetReal", (z1, 1, None)),
        "SetRealInputDerivatives order": ("fmi2SetRealInputDerivatives", (z1, 1, None, buf)),
        "GetRealOutputDerivatives value": ("fmi2GetRealOutputDerivatives", (vr1, 1, order, None)),
        "GetFMUstate": ("fmi2GetFMUstate", (None,)),
        "SetFMUstate": ("fmi2SetFMUstate", (None,)),
        "SerializedFMUstateSize": ("fmi2SerializedFMUstateSize", (st, None)),
        "SerializeFMUstate": ("fmi2SerializeFMUstate", (st, None, 100)),
        "DeSerializeFMUstate bytes": ("fmi2DeSerializeFMUstate", (None, 100, byref(c_void_p()))),
        "DeSerializeFMUstate state": ("fmi2DeSerializeFMUstate", (b"x" * 100, 100, None)),
        "GetRealStatus": ("fmi2GetRealStatus", (2, None)),
        "GetBooleanStatus": ("fmi2GetBooleanStatus", (3, None)),
        "SetDebugLogging": ("fmi2SetDebugLogging", (1, 2, None)),
        "GetInteger": ("fmi2GetInteger", (vr1, 1, None)),
    }


NULL_CASES = ["GetReal vr", "GetReal value", "SetReal vr", "SetReal value", "SetRealInputDerivatives order",
              "GetRealOutputDerivatives value", "GetFMUstate", "SetFMUstate", "SerializedFMUstateSize",
              "SerializeFMUstate", "DeSerializeFMUstate bytes", "DeSerializeFMUstate state", "GetRealStatus",
              "GetBooleanStatus", "SetDebugLogging", "GetInteger"]


@pytest.mark.parametrize("case", NULL_CASES)
def test_null_arrays_with_n_greater_than_zero(inst, case):
    i = ready(inst)
    i.step(0.0, 1e-3)
    fname, args = null_cases(i)[case]
    assert i.call(fname, *args) == ERROR
    assert "is NULL" in i.last_error(), i.last_error()
    assert i.step(1e-3, 1e-3) == OK


@pytest.mark.parametrize("value,text", [(NAN, "NaN"), (INF, "inf"), (-INF, "-inf")])
@pytest.mark.parametrize("name", ["z1", "z4", "Csf", "load_fraction", "Vx", "x_start"])
def test_non_finite_values(inst, name, value, text):
    i = inst()
    i.call("fmi2SetupExperiment", 0, 0.0, 0.0, 0, 0.0)
    assert i.set(**{name: value}) == ERROR
    assert f"{name} = {text}" in i.last_error()
    i.ready()
    if name.startswith("z"):
        assert i.set(**{name: value}) == ERROR
        assert f"{name} = {text}" in i.last_error()
    assert i.step(0.0, 1e-3) == OK


def test_non_finite_input_derivative(inst):
    i = ready(inst)
    s = i.call("fmi2SetRealInputDerivatives", vr_array([i.vr["z2"]]), 1, (c_int * 1)(1), real_array([NAN]))
    assert s == ERROR and "derivative of z2 = NaN" in i.last_error()
    s = i.call("fmi2SetRealInputDerivatives", vr_array([i.vr["z2"]]), 1, (c_int * 1)(2), real_array([1.0]))
    assert s == ERROR and "order 2" in i.last_error()
    s = i.call("fmi2SetRealInputDerivatives", vr_array([i.vr["F1"]]), 1, (c_int * 1)(1), real_array([1.0]))
    assert s == ERROR and "not an input" in i.last_error()
    assert i.step(0.0, 1e-3) == OK


@pytest.mark.parametrize("name,value", [("m_uf", -250.0), ("m_c" if False else "m_d", 0.0), ("Csf", -5.0),
                                        ("Csf", 0.0), ("Cwtr", -1.0), ("Dsf", -1.0), ("load_fraction", -0.1),
                                        ("load_fraction", 1.5), ("load_fraction", 2.0), ("Vx", -1.0),
                                        ("kerb_truck", 0.0), ("payload_trailer", -1.0), ("lf", 0.0), ("g", -9.81)])
def test_out_of_range_parameters(inst, name, value):
    i = inst()
    assert i.set(**{name: value}) == ERROR
    assert f"parameter {name} = {value:g}" in i.last_error(), i.last_error()
    i.ready()
    assert i.step(0.0, 1e-3) == OK


@pytest.mark.parametrize("name", ["F1", "x1", "y", "m_c", "F1_static", "f_n1", "eig_re01"])
def test_outputs_and_calculated_parameters_cannot_be_set(inst, name):
    i = ready(inst)
    assert i.set(**{name: 1.0}) == ERROR
    assert f"{name} is " in i.last_error() and "only inputs and parameters can be set" in i.last_error()


def test_fixed_parameter_after_initialization(inst):
    i = ready(inst)
    assert i.set(Vx=10.0) == ERROR
    assert "Vx is a fixed parameter" in i.last_error()
    assert i.get("Vx") == [20.0]


@pytest.mark.parametrize("h", [0.0, -1e-3, NAN, INF, -INF])
def test_bad_step_size(inst, h):
    i = ready(inst)
    assert i.step(0.0, h) == ERROR
    assert "communicationStepSize" in i.last_error()
    assert i.step(0.0, 1e-3) == OK


def test_communication_point_rounding_accepted_mismatch_refused(inst):
    i = ready(inst)
    t = 0.0
    for _ in range(10):
        assert i.step(t, 0.1) == OK
        t += 0.1  # accumulates rounding: 0.1 * 10 != 1.0 exactly
    assert i.step(1.0, 0.1) == OK  # t0 + n·h computed another way
    assert i.step(1.1 + 1e-14, 0.1) == OK
    for bad in (1.3, 1.0, NAN, INF):
        assert i.step(bad, 0.1) == ERROR
        assert "does not match the FMU time" in i.last_error()
    assert i.step(1.2, 0.1) == OK


def test_status_queries(inst):
    i = ready(inst)
    i.step(0.0, 0.25)
    r = (c_double * 1)()
    assert i.call("fmi2GetRealStatus", 2, r) == OK and r[0] == 0.25
    b = (c_int * 1)()
    assert i.call("fmi2GetBooleanStatus", 3, b) == OK and b[0] == 0
    st = (c_int * 1)()
    assert i.call("fmi2GetStatus", 0, st) == DISCARD
    assert i.call("fmi2GetRealStatus", 0, r) == DISCARD
    assert i.call("fmi2CancelStep") == ERROR and "no asynchronous step" in i.last_error()


@pytest.mark.parametrize("fname", ["fmi2EnterEventMode", "fmi2EnterContinuousTimeMode", "fmi2SetTime",
                                   "fmi2GetDerivatives", "fmi2GetContinuousStates", "fmi2GetEventIndicators",
                                   "fmi2SetContinuousStates", "fmi2GetNominalsOfContinuousStates"])
def test_model_exchange_functions_refuse_on_a_co_simulation_instance(inst, fname):
    i = ready(inst)
    assert i.call(fname, *zero_args(fname)) == ERROR
    assert "is a Model Exchange function; this instance was instantiated for Co-Simulation" in i.last_error()
    assert i.step(0.0, 1e-3) == OK


def test_debug_logging_categories(inst):
    i = inst()
    cats = (c_char_p * 2)(b"logEvents", b"logAll")
    assert i.call("fmi2SetDebugLogging", 1, 2, cats) == OK
    cats = (c_char_p * 1)(b"noSuchCategory")
    assert i.call("fmi2SetDebugLogging", 1, 1, cats) == ERROR
    assert "unknown log category" in i.last_error()
    cats = (c_char_p * 1)(None)
    assert i.call("fmi2SetDebugLogging", 1, 1, cats) == ERROR


# ----- FMU state -------------------------------------------------------------------------------

def fnv1a(data, h=0xcbf29ce484222325):
    for b in data:
        h = ((h ^ b) * 0x100000001b3) & 0xFFFFFFFFFFFFFFFF
    return h


def with_checksum(blob):
    """Re-seals a serialized state after an edit (format 1: FNV-1a 64 of all but the last 8 bytes)."""
    return blob[:-8] + fnv1a(blob[:-8]).to_bytes(8, "little")

def serialized(i):
    st = c_void_p()
    assert i.call("fmi2GetFMUstate", byref(st)) == OK
    n = c_size_t()
    assert i.call("fmi2SerializedFMUstateSize", st, byref(n)) == OK
    buf = ctypes.create_string_buffer(n.value)
    assert i.call("fmi2SerializeFMUstate", st, buf, n.value) == OK
    return st, buf.raw


@pytest.mark.parametrize("mutation,reason", [
    (lambda b: b[:-1], "truncated"),
    (lambda b: b[:20], "too short"),
    (lambda b: b[:5], "too short"),
    (lambda b: b"", "too short"),
    (lambda b: b + b"\0", "truncated"),
    (lambda b: b"XXXXXXXX" + b[8:], "not a TimberTruck state"),
    (lambda b: b[:8] + bytes([9]) + b[9:], "format version 9"),
    (lambda b: b[:16] + bytes(16) + b[32:], "different TimberTruck version"),
    (lambda b: b[:100] + bytes([b[100] ^ 0x10]) + b[101:], "corrupted"),
    (lambda b: b[:-8] + bytes(8), "corrupted"),
    (lambda b: bytes(len(b)), "not a TimberTruck state"),
])
def test_bad_serialized_states_are_refused(inst, mutation, reason):
    i = ready(inst)
    i.step(0.0, 1e-3)
    st, good = serialized(i)
    bad = mutation(good)
    out = c_void_p()
    assert i.call("fmi2DeSerializeFMUstate", bad, len(bad), byref(out)) == ERROR
    assert reason in i.last_error(), i.last_error()
    assert not out.value
    # The good one still works.
    assert i.call("fmi2DeSerializeFMUstate", good, len(good), byref(out)) == OK
    assert i.call("fmi2SetFMUstate", out) == OK
    assert i.step(1e-3, 1e-3) == OK
    i.call("fmi2FreeFMUstate", byref(out))
    i.call("fmi2FreeFMUstate", byref(st))


def test_foreign_state_pointers_are_refused(inst):
    a, b = ready(inst), ready(inst)
    st = c_void_p()
    assert a.call("fmi2GetFMUstate", byref(st)) == OK
    assert b.call("fmi2SetFMUstate", st) == ERROR
    assert "not created by this instance" in b.last_error()
    bogus = c_void_p(0x1234)
    assert a.call("fmi2SetFMUstate", bogus) == ERROR
    assert a.call("fmi2FreeFMUstate", byref(c_void_p(0x1234))) == ERROR
    n = c_size_t()
    assert a.call("fmi2SerializedFMUstateSize", bogus, byref(n)) == ERROR
    assert a.call("fmi2FreeFMUstate", byref(st)) == OK
    assert st.value is None  # the standard: the pointer is set to NULL
    assert a.call("fmi2FreeFMUstate", byref(st)) == OK  # NULL is ignored


def test_serialize_into_a_small_buffer_is_refused(inst):
    i = ready(inst)
    st = c_void_p()
    i.call("fmi2GetFMUstate", byref(st))
    buf = ctypes.create_string_buffer(10)
    assert i.call("fmi2SerializeFMUstate", st, buf, 10) == ERROR
    assert "smaller than" in i.last_error()


# ----- numerical safety ------------------------------------------------------------------------

def test_nearly_free_body_is_refused_at_initialization(inst):
    i = inst()
    i.call("fmi2SetupExperiment", 0, 0.0, 0.0, 0, 0.0)
    assert i.set(Csd=1e-9) == OK  # positive, so valid on its own
    i.call("fmi2EnterInitializationMode")
    assert i.call("fmi2ExitInitializationMode") == ERROR
    assert "singular" in i.last_error() or "positive definite" in i.last_error(), i.last_error()
    # Fix it and go on.
    assert i.set(Csd=6e6) == OK
    assert i.call("fmi2ExitInitializationMode") == OK


def test_absurd_road_heights_are_refused(inst):
    i = ready(inst)
    for v in (1e300, -2e3):
        assert i.set(z1=v) == ERROR
        assert "z1 = " in i.last_error() and "within" in i.last_error()
    assert i.set(z1=999.0) == OK
    assert i.step(0.0, 1.0) == OK
    s, f = i.get_real([i.vr["F1"]])
    assert s == OK and math.isfinite(f[0])


def test_unphysical_parameters_are_refused_at_initialization(inst):
    """Masses of 1e-300 kg are positive, so accepted one by one, but the exponential of such a
    system overflows: initialization is refused with the reason, never NaN forces later."""
    i = inst()
    i.call("fmi2SetupExperiment", 0, 0.0, 0.0, 0, 0.0)
    assert i.set(m_uf=1e-300, m_ur=1e-300) == OK
    i.call("fmi2EnterInitializationMode")
    assert i.call("fmi2ExitInitializationMode") == ERROR
    assert "not finite" in i.last_error(), i.last_error()
    assert i.set(m_uf=250.0, m_ur=750.0) == OK
    assert i.call("fmi2ExitInitializationMode") == OK
    assert i.step(0.0, 1e-3) == OK
