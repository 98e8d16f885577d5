"""The FMI 3.0 functions called the way a careless or hostile importer could, through the raw C
ABI (helpers.Lib3), for both models of the binary: every function of the call table in every
state of FMI 3.0's state machine (Instantiated, Initialization Mode, Event Mode, Continuous-Time
Mode, Step Mode, Terminated, Error) for Co-Simulation (with and without eventModeUsed) and
Model Exchange; NULL, freed and foreign instances; wrong lengths; NaN inputs; corrupted state
bytes. Each case asserts the status, that a refusal is logged with the FMI 3.0 function and
state named (no fmi2 name), and that a reset brings the instance back."""

import ctypes
import math
import os
import zipfile
from ctypes import byref, c_bool, c_char_p, c_double, c_int32, c_size_t, c_uint32, c_void_p

import pytest
from fmpy import read_model_description

from helpers import ERROR, INSTANCE_FUNCTIONS3, OK, SIGNATURES3, Instance3, Lib3, vr3

NAN, INF = float("nan"), float("inf")
# Per model: an input, an output and a (fixed) parameter, by name.
MODELS = {"TimberTruck": ("z1", "F1", "Csf"), "Bridge": ("F1", "w1", "EI")}


@pytest.fixture(scope="module")
def fmi3(fmu_path, tmp_path_factory):
    """The FMI 3.0 archives: the binary (both models) and each model's description."""
    d = tmp_path_factory.mktemp("fmi3abi")
    mds = {}
    for model in MODELS:
        path = os.path.join(os.path.dirname(fmu_path), "fmi3", f"{model}.fmu")
        with zipfile.ZipFile(path) as z:
            z.extractall(d / model)
        mds[model] = read_model_description(path)
    return Lib3(str(d / "TimberTruck" / "binaries" / "x86_64-linux" / "TimberTruck.so")), mds


@pytest.fixture
def make(fmi3):
    lib, mds = fmi3
    made = []

    def new(model="TimberTruck", kind="cs", event_mode=False, **kw):
        i = Instance3(lib, mds[model], kind=kind, event_mode=event_mode, **kw)
        i.model = model
        made.append(i)
        return i

    yield new
    for i in made:
        i.free()


def zero_args(fname):
    """Arguments of the right C types, all zero / NULL, for everything after the instance."""
    out = []
    for t in SIGNATURES3[fname][0][1:]:
        out.append(0 if t in (c_size_t, c_double, c_uint32, ctypes.c_int, c_int32) else False if t is c_bool else None)
    return out


@pytest.mark.parametrize("fname", INSTANCE_FUNCTIONS3)
def test_null_instance_is_refused(fmi3, fname):
    lib, _ = fmi3
    assert getattr(lib.f, fname)(None, *zero_args(fname)) == ERROR


@pytest.mark.parametrize("fname", INSTANCE_FUNCTIONS3)
def test_freed_and_foreign_instances_are_refused(fmi3, make, fname):
    lib, _ = fmi3
    i = make()
    c = i.c
    i.free()
    assert getattr(lib.f, fname)(c, *zero_args(fname)) == ERROR
    junk = (c_double * 64)(*range(64))
    assert getattr(lib.f, fname)(ctypes.cast(junk, c_void_p), *zero_args(fname)) == ERROR


def test_free_instance_tolerates_null_and_version(fmi3):
    lib, _ = fmi3
    lib.f.fmi3FreeInstance(None)
    assert lib.f.fmi3GetVersion() == b"3.0"


@pytest.mark.parametrize("model", MODELS)
def test_instantiation_refuses_bad_arguments(make, model):
    for kw in ({"token": "{00000000-0000-0000-0000-000000000000}"}, {"name": None}, {"name": ""}):
        for kind in ("cs", "me"):
            assert make(model, kind, **kw).c is None, (kw, kind)
    assert make(model, "me").c and make(model, "cs", event_mode=True).c


# ----- the state machine -----------------------------------------------------------------------

# The state byte of an FMU state (the shared envelope: src/fmi/fmu_state.rs), Error's value.
MODE_OFFSET, ERROR_MODE = 32, 128


def fnv1a(data, h=0xcbf29ce484222325):
    for b in data:
        h = ((h ^ b) * 0x100000001b3) & 0xFFFFFFFFFFFFFFFF
    return h


def serialized(i):
    st = c_void_p()
    assert i.call("fmi3GetFMUState", byref(st)) == OK, i.last_error()
    n = c_size_t()
    assert i.call("fmi3SerializedFMUStateSize", st, byref(n)) == OK
    buf = ctypes.create_string_buffer(n.value)
    assert i.call("fmi3SerializeFMUState", st, buf, n.value) == OK
    assert i.call("fmi3FreeFMUState", byref(st)) == OK
    return buf.raw


def sealed(blob):
    return blob[:-8] + fnv1a(blob[:-8]).to_bytes(8, "little")


def in_state(make, model, kind, state):
    """An instance of `kind` ("cs", "cs+event", "me") in `state` (FMI 3.0's names)."""
    i = make(model, "me" if kind == "me" else "cs", event_mode=kind == "cs+event")
    assert i.c, i.messages
    if state == "Instantiated":
        return i
    assert i.enter_init() == OK, i.last_error()
    if state == "InitializationMode":
        return i
    assert i.call("fmi3ExitInitializationMode") == OK, i.last_error()
    if state == "EventMode" or (state == "StepMode" and kind == "cs"):
        return i
    if state == "StepMode":
        assert i.call("fmi3EnterStepMode") == OK, i.last_error()
        return i
    if state == "ContinuousTimeMode":
        assert i.update() == OK and i.call("fmi3EnterContinuousTimeMode") == OK, i.last_error()
        return i
    if state == "Terminated":
        assert i.call("fmi3Terminate") == OK, i.last_error()
        return i
    if state == "Error":
        # No finite input can make the model fail, so Error is reached through a serialized
        # state whose state byte says Error (checksum recomputed).
        blob = serialized(i)
        forged = sealed(blob[:MODE_OFFSET] + bytes([ERROR_MODE]) + blob[MODE_OFFSET + 1:])
        st = c_void_p()
        assert i.call("fmi3DeserializeFMUState", forged, len(forged), byref(st)) == OK, i.last_error()
        assert i.call("fmi3SetFMUState", st) == OK, i.last_error()
        i.call("fmi3FreeFMUState", byref(st))
        return i
    raise ValueError(state)


STATES = {
    "cs": ["Instantiated", "InitializationMode", "StepMode", "Terminated", "Error"],
    "cs+event": ["Instantiated", "InitializationMode", "EventMode", "StepMode", "Terminated", "Error"],
    "me": ["Instantiated", "InitializationMode", "EventMode", "ContinuousTimeMode", "Terminated", "Error"],
}
GET = {"InitializationMode", "EventMode", "ContinuousTimeMode", "StepMode", "Terminated", "Error"}
ME_READ = {"InitializationMode", "EventMode", "ContinuousTimeMode", "Terminated", "Error"}
ANY = {"Instantiated"} | GET


def table(i):
    """name: (call, the states it is allowed in (FMI 3.0, section 2.3.1's state machine, and
    where this FMU is more lenient, FMI 2.0's rule: getters in Error, fmi3EnterEventMode in
    Event Mode), the interfaces it belongs to)."""
    inp, out, par = MODELS[i.model]
    v = i.vr
    n, nz = max(i.n_states, 1), max(i.n_indicators, 1)
    buf, x, z = (c_double * 1)(), (c_double * n)(), (c_double * nz)()
    b, size, st = c_bool(), c_size_t(), c_void_p()
    both, cs, me = {"cs", "cs+event", "me"}, {"cs", "cs+event"}, {"me"}
    # the bridge declares providesDirectionalDerivative = false
    derivatives = GET if i.model == "TimberTruck" else set()
    return {
        "fmi3EnterInitializationMode": (lambda: i.enter_init(), {"Instantiated"}, both),
        "fmi3ExitInitializationMode": (lambda: i.call("fmi3ExitInitializationMode"), {"InitializationMode"}, both),
        "fmi3EnterEventMode": (lambda: i.call("fmi3EnterEventMode"),
                               {"ContinuousTimeMode", "EventMode"} if i.kind == "me" else {"StepMode"}, me | {"cs+event"}),
        "fmi3Terminate": (lambda: i.call("fmi3Terminate"), {"EventMode", "ContinuousTimeMode", "StepMode"}, both),
        "fmi3GetFloat64 output": (lambda: i.call("fmi3GetFloat64", vr3([v[out]]), 1, buf, 1), GET, both),
        "fmi3GetFloat64 time": (lambda: i.call("fmi3GetFloat64", vr3([v["time"]]), 1, buf, 1), GET, both),
        "fmi3SetFloat64 input": (lambda: i.set64({inp: 0.0}),
                                 {"Instantiated", "InitializationMode", "EventMode", "ContinuousTimeMode", "StepMode"}, both),
        "fmi3SetFloat64 parameter": (lambda: i.set64({par: 2e5 if par == "Csf" else 1e9}), {"Instantiated", "InitializationMode"}, both),
        "fmi3GetDirectionalDerivative": (lambda: i.call("fmi3GetDirectionalDerivative", vr3([v[out]]), 1, vr3([v[inp]]), 1,
                                                        (c_double * 1)(1.0), 1, buf, 1), derivatives, both),
        "fmi3GetAdjointDerivative": (lambda: i.call("fmi3GetAdjointDerivative", vr3([v[out]]), 1, vr3([v[inp]]), 1,
                                                    (c_double * 1)(1.0), 1, buf, 1), derivatives, both),
        "fmi3DoStep": (lambda: i.step(0.0, 1e-3), {"StepMode"}, cs),
        "fmi3EnterStepMode": (lambda: i.call("fmi3EnterStepMode"), {"EventMode"}, {"cs+event"}),
        # the bridge declares maxOutputDerivativeOrder = 0
        "fmi3GetOutputDerivatives": (lambda: i.call("fmi3GetOutputDerivatives", vr3([v[out]]), 1, (c_int32 * 1)(1), buf, 1),
                                     {"StepMode", "Terminated", "Error"} if i.model == "TimberTruck" else set(), cs),
        "fmi3UpdateDiscreteStates": (lambda: i.update(), {"EventMode"}, me | {"cs+event"}),
        "fmi3EnterContinuousTimeMode": (lambda: i.call("fmi3EnterContinuousTimeMode"), {"EventMode"}, me),
        "fmi3CompletedIntegratorStep": (lambda: i.call("fmi3CompletedIntegratorStep", True, byref(b), byref(b)),
                                        {"ContinuousTimeMode"}, me),
        "fmi3SetTime": (lambda: i.call("fmi3SetTime", 0.0), {"EventMode", "ContinuousTimeMode"}, me),
        "fmi3SetContinuousStates": (lambda: i.call("fmi3SetContinuousStates", x, i.n_states), {"ContinuousTimeMode"}, me),
        "fmi3GetContinuousStates": (lambda: i.call("fmi3GetContinuousStates", x, i.n_states), ME_READ, me),
        "fmi3GetContinuousStateDerivatives": (lambda: i.call("fmi3GetContinuousStateDerivatives", x, i.n_states), ME_READ, me),
        "fmi3GetEventIndicators": (lambda: i.call("fmi3GetEventIndicators", z, i.n_indicators), ME_READ, me),
        "fmi3GetNominalsOfContinuousStates": (lambda: i.call("fmi3GetNominalsOfContinuousStates", x, i.n_states),
                                              ME_READ | {"Instantiated"}, me),
        "fmi3GetFMUState": (lambda: i.call("fmi3GetFMUState", byref(st)), ANY, both),
        "fmi3Reset": (lambda: i.call("fmi3Reset"), ANY, both),
        "fmi3SetDebugLogging": (lambda: i.call("fmi3SetDebugLogging", True, 0, None), ANY, both),
        "fmi3GetNumberOfContinuousStates": (lambda: i.call("fmi3GetNumberOfContinuousStates", byref(size)), ANY, both),
        "fmi3GetNumberOfEventIndicators": (lambda: i.call("fmi3GetNumberOfEventIndicators", byref(size)), ANY, both),
        # Configuration Mode needs structural parameters; these models have none: never.
        "fmi3EnterConfigurationMode": (lambda: i.call("fmi3EnterConfigurationMode"), set(), set()),
    }


CALLS = ["fmi3EnterInitializationMode", "fmi3ExitInitializationMode", "fmi3EnterEventMode", "fmi3Terminate",
         "fmi3GetFloat64 output", "fmi3GetFloat64 time", "fmi3SetFloat64 input", "fmi3SetFloat64 parameter",
         "fmi3GetDirectionalDerivative", "fmi3GetAdjointDerivative", "fmi3DoStep", "fmi3EnterStepMode",
         "fmi3GetOutputDerivatives", "fmi3UpdateDiscreteStates", "fmi3EnterContinuousTimeMode", "fmi3CompletedIntegratorStep",
         "fmi3SetTime", "fmi3SetContinuousStates", "fmi3GetContinuousStates", "fmi3GetContinuousStateDerivatives",
         "fmi3GetEventIndicators", "fmi3GetNominalsOfContinuousStates", "fmi3GetFMUState", "fmi3Reset", "fmi3SetDebugLogging",
         "fmi3GetNumberOfContinuousStates", "fmi3GetNumberOfEventIndicators", "fmi3EnterConfigurationMode"]
CASES = [(model, kind, state) for model in MODELS for kind, states in STATES.items() for state in states]


def test_the_call_table_is_complete():
    class Dummy:
        model, kind, n_states, n_indicators = "TimberTruck", "cs", 20, 4
        vr = {"z1": 0, "F1": 1, "Csf": 2, "time": 3}
    assert sorted(table(Dummy())) == sorted(CALLS)


def back_to_work(i, kind):
    """A reset, then initialization and one step of the interface: the instance still works."""
    assert i.call("fmi3Reset") == OK, i.last_error()
    i.ready()
    if kind == "cs":
        assert i.step(0.0, 1e-3) == OK, i.last_error()
    elif kind == "cs+event":
        assert i.update() == OK and i.call("fmi3EnterStepMode") == OK and i.step(0.0, 1e-3) == OK, i.last_error()
    else:
        assert i.update() == OK and i.call("fmi3EnterContinuousTimeMode") == OK, i.last_error()
        x = (c_double * i.n_states)()
        assert i.call("fmi3GetContinuousStateDerivatives", x, i.n_states) == OK


@pytest.mark.parametrize("model,kind,state", CASES)
@pytest.mark.parametrize("what", CALLS)
def test_every_call_in_every_state(make, model, kind, state, what):
    i = in_state(make, model, kind, state)
    fn, allowed, kinds = table(i)[what]
    before = len(i.messages)
    status = fn()
    assert status in (OK, ERROR), status
    new = [m for s, _, m in i.messages[before:] if s >= ERROR]
    if kind in kinds and state in allowed:
        assert status == OK, (what, state, new)
    else:
        assert status == ERROR, f"{what} in {state} ({kind}) was accepted"
        assert new, "a refusal without a message"
        name = what.split()[0]
        assert new[-1].startswith(name + ":"), new[-1]
        # the state named where the call belongs to the interface, else why it does not
        assert (f"state {state}" in new[-1] or "eventModeUsed" in new[-1] or "Model Exchange" in new[-1]
                or "Co-Simulation" in new[-1] or "structural" in new[-1] or "not provided" in new[-1]), new[-1]
    assert not any("fmi2" in m for _, _, m in i.messages), [m for _, _, m in i.messages if "fmi2" in m]
    back_to_work(i, kind)


# ----- values and arguments --------------------------------------------------------------------

@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("kind", ["cs", "me"])
def test_wrong_lengths_and_null_arrays_are_refused(make, model, kind):
    i = make(model, kind).ready()
    inp, out, _ = MODELS[model]
    buf = (c_double * 2)()
    v = vr3([i.vr[out]])
    cases = [
        ("fmi3GetFloat64", (v, 1, buf, 2), "nValues = 2 for 1 value references"),
        ("fmi3SetFloat64", (vr3([i.vr[inp]]), 1, buf, 0), "nValues = 0 for 1 value references"),
        ("fmi3GetFloat64", (None, 1, buf, 1), "is NULL"),
        ("fmi3GetFloat64", (v, 1, None, 1), "is NULL"),
        ("fmi3SetFloat64", (None, 1, buf, 1), "is NULL"),
        ("fmi3GetDirectionalDerivative", (v, 1, vr3([i.vr[inp]]), 1, buf, 2, buf, 1), "nSeed"),
        ("fmi3GetAdjointDerivative", (v, 1, vr3([i.vr[inp]]), 1, buf, 1, buf, 2), "nSensitivity"),
        ("fmi3GetFMUState", (None,), "is NULL"),
        ("fmi3GetNumberOfContinuousStates", (None,), "is NULL"),
        ("fmi3GetNumberOfEventIndicators", (None,), "is NULL"),
    ]
    if kind == "me":
        x = (c_double * (i.n_states + 1))()
        cases += [("fmi3GetContinuousStates", (x, i.n_states + 1), str(i.n_states)),
                  ("fmi3GetNominalsOfContinuousStates", (None, i.n_states), "is NULL")]
    for fname, args, words in cases:
        before = len(i.messages)
        assert i.call(fname, *args) == ERROR, fname
        msgs = [m for s, _, m in i.messages[before:] if s >= ERROR]
        assert msgs and msgs[-1].startswith(fname) and words in msgs[-1], (fname, msgs)
    if kind == "cs":
        assert i.step(0.0, 1e-3) == OK, i.last_error()


@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("value,text", [(NAN, "nan"), (INF, "inf"), (-INF, "-inf")])
def test_non_finite_inputs_and_parameters_are_refused(make, model, value, text):
    inp, _, par = MODELS[model]
    i = make(model)
    assert i.set64({par: value}) == ERROR
    assert par in i.last_error() and text in i.last_error().lower(), i.last_error()
    i.ready()
    assert i.set64({inp: value}) == ERROR
    assert inp in i.last_error() and text in i.last_error().lower(), i.last_error()
    assert i.step(0.0, 1e-3) == OK
    s, vals = i.get64(MODELS[model][1])
    assert s == OK and all(math.isfinite(x) for x in vals)


def test_out_of_range_load_fraction_and_negative_mass_are_refused(make):
    i = make()
    for name, value in (("load_fraction", 1.5), ("load_fraction", -0.1), ("m_uf", -3.0)):
        assert i.set64({name: value}) == ERROR
        assert i.last_error().startswith("fmi3SetFloat64") and name in i.last_error(), i.last_error()
    i.ready()
    assert i.step(0.0, 1e-3) == OK


@pytest.mark.parametrize("model", MODELS)
def test_types_without_variables_are_refused_with_the_type_named(make, model):
    i = make(model).ready()
    vr = vr3([i.vr[MODELS[model][1]]])
    for t, ctype in (("Float32", ctypes.c_float), ("Int8", ctypes.c_int8), ("UInt64", ctypes.c_uint64)):
        buf = (ctype * 1)()
        for op in ("Get", "Set"):
            assert i.call(f"fmi3{op}{t}", vr, 1, buf, 1) == ERROR
            assert i.last_error().startswith(f"fmi3{op}{t}") and t in i.last_error(), i.last_error()
    assert i.call("fmi3GetBinary", vr, 1, (c_size_t * 1)(), (c_void_p * 1)(), 1) == ERROR
    assert i.call("fmi3GetClock", vr, 1, (c_bool * 1)()) == ERROR
    assert i.call("fmi3GetIntervalDecimal", vr, 1, (c_double * 1)(), (ctypes.c_int * 1)()) == ERROR
    assert i.step(0.0, 1e-3) == OK


@pytest.mark.parametrize("model", MODELS)
def test_unknown_value_references_are_refused(make, model):
    i = make(model).ready()
    buf = (c_double * 1)()
    for vr in (1_000_000, 2 ** 32 - 1):
        assert i.call("fmi3GetFloat64", vr3([vr]), 1, buf, 1) == ERROR
        assert f"unknown value reference {vr}" in i.last_error(), i.last_error()
        assert i.call("fmi3SetFloat64", vr3([vr]), 1, buf, 1) == ERROR
    assert i.step(0.0, 1e-3) == OK


# ----- FMU states ------------------------------------------------------------------------------

MUTATIONS = [
    (lambda b: b[:-1], "truncated"),
    (lambda b: b[:20], "too short"),
    (lambda b: b"", "too short"),
    (lambda b: b + b"\0", "truncated"),
    (lambda b: b"XXXXXXXX" + b[8:], "state"),
    (lambda b: b[:8] + bytes([9]) + b[9:], "format version 9"),
    (lambda b: b[:100] + bytes([b[100] ^ 0x10]) + b[101:], "corrupted"),
    (lambda b: b[:-8] + bytes(8), "corrupted"),
    (lambda b: bytes(len(b)), "state"),
]


@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("k", range(len(MUTATIONS)))
def test_corrupted_state_bytes_are_refused(make, model, k):
    mutation, reason = MUTATIONS[k]
    i = make(model).ready()
    assert i.step(0.0, 1e-3) == OK
    good = serialized(i)
    bad = mutation(good)
    st = c_void_p()
    assert i.call("fmi3DeserializeFMUState", bad, len(bad), byref(st)) == ERROR
    assert i.last_error().startswith("fmi3DeserializeFMUState") and reason in i.last_error(), i.last_error()
    assert not st.value
    assert i.call("fmi3DeserializeFMUState", good, len(good), byref(st)) == OK
    assert i.call("fmi3SetFMUState", st) == OK
    assert i.step(1e-3, 1e-3) == OK
    assert i.call("fmi3FreeFMUState", byref(st)) == OK and st.value is None


def test_states_of_another_instance_or_model_are_refused(make):
    a, b, bridge = make().ready(), make().ready(), make("Bridge").ready()
    st = c_void_p()
    assert a.call("fmi3GetFMUState", byref(st)) == OK
    assert b.call("fmi3SetFMUState", st) == ERROR and "not created by this instance" in b.last_error()
    assert bridge.call("fmi3SetFMUState", st) == ERROR
    blob = serialized(a)
    out = c_void_p()
    assert bridge.call("fmi3DeserializeFMUState", blob, len(blob), byref(out)) == ERROR, "a truck state into the bridge"
    assert bridge.last_error().startswith("fmi3DeserializeFMUState"), bridge.last_error()
    assert a.call("fmi3SetFMUState", c_void_p(0x1234)) == ERROR
    assert a.call("fmi3FreeFMUState", byref(st)) == OK
