"""The one helper module of the Python tests.

- Raw ctypes bindings of the FMU's C ABI (`Lib`, `Instance`), for tests that call every function
  the way a careless or hostile importer could: NULL pointers, wrong states, garbage values
  (fmpy's wrappers refuse some of these calls before the FMU sees them; fmpy's native logger
  proxy is used only to format the variadic log messages).
- `Slave`: an fmpy FMU2Slave with its variables by name and a logger that records every
  message, for the tests that use the FMU as an importer would."""

import ctypes
from ctypes import (CFUNCTYPE, POINTER, byref, c_char_p, c_double, c_int, c_size_t, c_uint,
                    c_void_p, Structure)

OK, WARNING, DISCARD, ERROR, FATAL = range(5)

Logger = CFUNCTYPE(None, c_void_p, c_char_p, c_int, c_char_p, c_char_p)
Alloc = CFUNCTYPE(c_void_p, c_size_t, c_size_t)
FreeMem = CFUNCTYPE(None, c_void_p)
StepFinished = CFUNCTYPE(None, c_void_p, c_int)


class Callbacks(Structure):
    _fields_ = [("logger", Logger), ("allocateMemory", Alloc), ("freeMemory", FreeMem),
                ("stepFinished", StepFinished), ("componentEnvironment", c_void_p)]


P = c_void_p
VR = POINTER(c_uint)
REAL = POINTER(c_double)
INT = POINTER(c_int)

SIGNATURES = {
    "fmi2GetTypesPlatform": ([], c_char_p),
    "fmi2GetVersion": ([], c_char_p),
    "fmi2SetDebugLogging": ([P, c_int, c_size_t, POINTER(c_char_p)], c_int),
    "fmi2Instantiate": ([c_char_p, c_int, c_char_p, c_char_p, POINTER(Callbacks), c_int, c_int], P),
    "fmi2FreeInstance": ([P], None),
    "fmi2SetupExperiment": ([P, c_int, c_double, c_double, c_int, c_double], c_int),
    "fmi2EnterInitializationMode": ([P], c_int),
    "fmi2ExitInitializationMode": ([P], c_int),
    "fmi2Terminate": ([P], c_int),
    "fmi2Reset": ([P], c_int),
    "fmi2GetReal": ([P, VR, c_size_t, REAL], c_int),
    "fmi2GetInteger": ([P, VR, c_size_t, INT], c_int),
    "fmi2GetBoolean": ([P, VR, c_size_t, INT], c_int),
    "fmi2GetString": ([P, VR, c_size_t, POINTER(c_char_p)], c_int),
    "fmi2SetReal": ([P, VR, c_size_t, REAL], c_int),
    "fmi2SetInteger": ([P, VR, c_size_t, INT], c_int),
    "fmi2SetBoolean": ([P, VR, c_size_t, INT], c_int),
    "fmi2SetString": ([P, VR, c_size_t, POINTER(c_char_p)], c_int),
    "fmi2GetFMUstate": ([P, POINTER(c_void_p)], c_int),
    "fmi2SetFMUstate": ([P, c_void_p], c_int),
    "fmi2FreeFMUstate": ([P, POINTER(c_void_p)], c_int),
    "fmi2SerializedFMUstateSize": ([P, c_void_p, POINTER(c_size_t)], c_int),
    "fmi2SerializeFMUstate": ([P, c_void_p, ctypes.c_char_p, c_size_t], c_int),
    "fmi2DeSerializeFMUstate": ([P, ctypes.c_char_p, c_size_t, POINTER(c_void_p)], c_int),
    "fmi2GetDirectionalDerivative": ([P, VR, c_size_t, VR, c_size_t, REAL, REAL], c_int),
    "fmi2EnterEventMode": ([P], c_int),
    "fmi2NewDiscreteStates": ([P, c_void_p], c_int),
    "fmi2EnterContinuousTimeMode": ([P], c_int),
    "fmi2CompletedIntegratorStep": ([P, c_int, INT, INT], c_int),
    "fmi2SetTime": ([P, c_double], c_int),
    "fmi2SetContinuousStates": ([P, REAL, c_size_t], c_int),
    "fmi2GetDerivatives": ([P, REAL, c_size_t], c_int),
    "fmi2GetEventIndicators": ([P, REAL, c_size_t], c_int),
    "fmi2GetContinuousStates": ([P, REAL, c_size_t], c_int),
    "fmi2GetNominalsOfContinuousStates": ([P, REAL, c_size_t], c_int),
    "fmi2SetRealInputDerivatives": ([P, VR, c_size_t, INT, REAL], c_int),
    "fmi2GetRealOutputDerivatives": ([P, VR, c_size_t, INT, REAL], c_int),
    "fmi2DoStep": ([P, c_double, c_double, c_int], c_int),
    "fmi2CancelStep": ([P], c_int),
    "fmi2GetStatus": ([P, c_int, INT], c_int),
    "fmi2GetRealStatus": ([P, c_int, REAL], c_int),
    "fmi2GetIntegerStatus": ([P, c_int, INT], c_int),
    "fmi2GetBooleanStatus": ([P, c_int, INT], c_int),
    "fmi2GetStringStatus": ([P, c_int, POINTER(c_char_p)], c_int),
}

# Functions whose first argument is the component and which return a status.
COMPONENT_FUNCTIONS = [n for n, (args, res) in SIGNATURES.items() if args and args[0] is P and res is c_int]


def read_description(path):
    """The parts of a model description (a modelDescription.xml, or the folder of an extracted
    FMU) that the fuzz drivers use, read with the standard library: fmpy's reader imports lxml
    and numpy, 5.6 s of every run under valgrind. Attribute names as fmpy's (the test of the
    memcheck runs compares the two): modelVariables (name, valueReference, in document order),
    guid and instantiationToken (each standard's one identifier), numberOfContinuousStates,
    numberOfEventIndicators."""
    import os
    import types
    import xml.etree.ElementTree as ET
    if os.path.isdir(path):
        path = os.path.join(path, "modelDescription.xml")
    root = ET.parse(path).getroot()
    fmi2 = root.get("fmiVersion", "").startswith("2.")
    structure = root.find("ModelStructure")
    if fmi2:
        variables = root.find("ModelVariables").findall("ScalarVariable")
        states = len(structure.findall("Derivatives/Unknown"))
        indicators = int(root.get("numberOfEventIndicators", "0"))
    else:
        variables = list(root.find("ModelVariables"))
        states = len(structure.findall("ContinuousStateDerivative"))
        indicators = len(structure.findall("EventIndicator"))
    return types.SimpleNamespace(
        modelVariables=[types.SimpleNamespace(name=v.get("name"), valueReference=int(v.get("valueReference")))
                        for v in variables],
        # fmpy gives each standard's identifier under both names.
        guid=root.get("guid") or root.get("instantiationToken"),
        instantiationToken=root.get("instantiationToken") or root.get("guid"),
        numberOfContinuousStates=states, numberOfEventIndicators=indicators)


class Lib:
    def __init__(self, path):
        self.dll = ctypes.CDLL(path)
        for name, (args, res) in SIGNATURES.items():
            f = getattr(self.dll, name)
            f.argtypes = args
            f.restype = res
        self.f = self.dll


def vr_array(vrs):
    return (c_uint * len(vrs))(*vrs)


def real_array(values):
    return (c_double * len(values))(*values)


class Instance:
    """One instance with a logger that records (status, category, message)."""

    def __init__(self, lib, md, name="abi", resource="file:///tmp/resources", logging_on=False, fmu_type=1,
                 guid=None):
        self.lib = lib
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        # guid None: the model's own; False: a NULL pointer.
        guid = md.guid if guid is None else (None if guid is False else guid)
        self.messages = []

        def log(env, instance, status, category, message):
            self.messages.append((status, (category or b"").decode(), (message or b"").decode()))

        self._log = Logger(log)
        self.cb = Callbacks()
        self.cb.logger = self._log
        self.cb.allocateMemory = Alloc(0)
        self.cb.freeMemory = FreeMem(0)
        from fmpy.logging import addLoggerProxy
        addLoggerProxy(byref(self.cb))
        self.c = lib.f.fmi2Instantiate(name.encode() if name is not None else None, fmu_type,
                                       guid.encode() if guid is not None else None,
                                       resource.encode() if resource is not None else None,
                                       byref(self.cb), 0, int(logging_on))

    def call(self, fname, *args):
        return getattr(self.lib.f, fname)(self.c, *args)

    def last_error(self):
        errs = [m for s, _, m in self.messages if s >= ERROR]
        return errs[-1] if errs else ""

    def set_real(self, vrs, values):
        return self.call("fmi2SetReal", vr_array(vrs), len(vrs), real_array(values))

    def get_real(self, vrs):
        out = (c_double * len(vrs))()
        s = self.call("fmi2GetReal", vr_array(vrs), len(vrs), out)
        return s, list(out)

    def refs(self, names):
        return [self.vr[n] for n in names]

    def set(self, **values):
        return self.set_real(self.refs(values), list(values.values()))

    def get(self, *names):
        s, v = self.get_real(self.refs(names))
        assert s == OK, self.last_error()
        return v

    def ready(self, stop=None, **params):
        assert self.call("fmi2SetupExperiment", 0, 0.0, 0.0, int(stop is not None), stop or 0.0) == OK
        if params:
            assert self.set(**params) == OK, self.last_error()
        assert self.call("fmi2EnterInitializationMode") == OK
        assert self.call("fmi2ExitInitializationMode") == OK, self.last_error()
        return self

    def step(self, t, h):
        return self.call("fmi2DoStep", t, h, 1)

    def free(self):
        if self.c:
            self.lib.f.fmi2FreeInstance(self.c)
            self.c = None


class Slave:
    """An fmpy FMU2Slave with its variables by name and a logger that records every message."""

    def __init__(self, md, unzipped, name="test"):
        from fmpy.fmi2 import (FMU2Slave, calloc, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                               fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, free)
        from fmpy.logging import addLoggerProxy
        self.md = md
        self.var = {v.name: v for v in md.modelVariables}
        self.vr = {n: v.valueReference for n, v in self.var.items()}
        self.messages = []
        self.initialized = False

        def log(env, instance, status, category, message):
            self.messages.append((status, category.decode(), message.decode()))

        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(log)
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(self.callbacks))
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate(callbacks=self.callbacks, loggingOn=False)

    def refs(self, names):
        return [self.vr[n] for n in names]

    def set(self, **values):
        """Real variables by name."""
        self.fmu.setReal(self.refs(values), list(values.values()))

    def set_values(self, values: dict):
        """Variables of any type by name (Real, Integer, Boolean)."""
        for name, v in values.items():
            t = self.var[name].type
            if t == "Real":
                self.fmu.setReal(self.refs([name]), [float(v)])
            elif t == "Integer":
                self.fmu.setInteger(self.refs([name]), [int(v)])
            elif t == "Boolean":
                self.fmu.setBoolean(self.refs([name]), [bool(v)])
            else:
                raise TypeError(f"{name}: {t}")

    def get(self, *names):
        return self.fmu.getReal(self.refs(names))

    def linear(self):
        """The report's linear tyre (no lift-off)."""
        self.fmu.setBoolean([self.vr["tyre_liftoff"]], [False])
        return self

    def ready(self, stop=None, **params):
        """Set up from t = 0, set Real parameters, initialize."""
        self.fmu.setupExperiment(startTime=0.0, stopTime=stop)
        if params:
            self.set(**params)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.initialized = True
        return self

    def init_with(self, values: dict, stop=None):
        """Set up from t = 0, set variables of any type, initialize."""
        self.fmu.setupExperiment(startTime=0.0, stopTime=stop)
        self.set_values(values)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.initialized = True
        return self

    def close(self):
        if self.initialized:
            self.fmu.terminate()
        self.fmu.freeInstance()


# ----- FMI 3.0: raw ctypes bindings of the fmi3 functions --------------------------------------
# fmi3FunctionTypes.h: fmi3Boolean is C's bool, fmi3Instance and fmi3FMUState are pointers, the
# logger is not variadic.

from ctypes import c_bool, c_int32, c_uint8, c_uint32, c_uint64  # noqa: E402

Logger3 = CFUNCTYPE(None, c_void_p, c_int, c_char_p, c_char_p)
Intermediate3 = CFUNCTYPE(None, c_void_p, c_double, c_bool, c_bool, c_bool, c_bool, POINTER(c_bool), POINTER(c_double))
VR3 = POINTER(c_uint32)
F64 = POINTER(c_double)
B = POINTER(c_bool)
SZ = POINTER(c_size_t)


def _typed(ctype):
    # Get/Set of a type: (instance, vr[], nvr, values[], nValues)
    return [P, VR3, c_size_t, POINTER(ctype), c_size_t]


SIGNATURES3 = {
    "fmi3GetVersion": ([], c_char_p),
    "fmi3SetDebugLogging": ([P, c_bool, c_size_t, POINTER(c_char_p)], c_int),
    "fmi3InstantiateModelExchange": ([c_char_p, c_char_p, c_char_p, c_bool, c_bool, c_void_p, Logger3], P),
    "fmi3InstantiateCoSimulation": ([c_char_p, c_char_p, c_char_p, c_bool, c_bool, c_bool, c_bool, VR3, c_size_t, c_void_p,
                                     Logger3, Intermediate3], P),
    "fmi3InstantiateScheduledExecution": ([c_char_p, c_char_p, c_char_p, c_bool, c_bool, c_void_p, Logger3, c_void_p, c_void_p,
                                           c_void_p], P),
    "fmi3FreeInstance": ([P], None),
    "fmi3EnterInitializationMode": ([P, c_bool, c_double, c_double, c_bool, c_double], c_int),
    "fmi3ExitInitializationMode": ([P], c_int),
    "fmi3EnterEventMode": ([P], c_int),
    "fmi3Terminate": ([P], c_int),
    "fmi3Reset": ([P], c_int),
    **{f"fmi3Get{t}": (_typed(c), c_int) for t, c in (("Float32", ctypes.c_float), ("Float64", c_double), ("Int8", ctypes.c_int8),
                                                      ("UInt8", c_uint8), ("Int16", ctypes.c_int16), ("UInt16", ctypes.c_uint16),
                                                      ("Int32", c_int32), ("UInt32", c_uint32), ("Int64", ctypes.c_int64),
                                                      ("UInt64", c_uint64), ("Boolean", c_bool), ("String", c_char_p))},
    **{f"fmi3Set{t}": (_typed(c), c_int) for t, c in (("Float32", ctypes.c_float), ("Float64", c_double), ("Int8", ctypes.c_int8),
                                                      ("UInt8", c_uint8), ("Int16", ctypes.c_int16), ("UInt16", ctypes.c_uint16),
                                                      ("Int32", c_int32), ("UInt32", c_uint32), ("Int64", ctypes.c_int64),
                                                      ("UInt64", c_uint64), ("Boolean", c_bool), ("String", c_char_p))},
    "fmi3GetBinary": ([P, VR3, c_size_t, SZ, POINTER(c_void_p), c_size_t], c_int),
    "fmi3SetBinary": ([P, VR3, c_size_t, SZ, POINTER(c_void_p), c_size_t], c_int),
    "fmi3GetClock": ([P, VR3, c_size_t, B], c_int),
    "fmi3SetClock": ([P, VR3, c_size_t, B], c_int),
    "fmi3GetNumberOfVariableDependencies": ([P, c_uint32, SZ], c_int),
    "fmi3GetVariableDependencies": ([P, c_uint32, SZ, VR3, SZ, POINTER(c_int), c_size_t], c_int),
    "fmi3GetFMUState": ([P, POINTER(c_void_p)], c_int),
    "fmi3SetFMUState": ([P, c_void_p], c_int),
    "fmi3FreeFMUState": ([P, POINTER(c_void_p)], c_int),
    "fmi3SerializedFMUStateSize": ([P, c_void_p, SZ], c_int),
    "fmi3SerializeFMUState": ([P, c_void_p, c_char_p, c_size_t], c_int),
    "fmi3DeserializeFMUState": ([P, c_char_p, c_size_t, POINTER(c_void_p)], c_int),
    "fmi3GetDirectionalDerivative": ([P, VR3, c_size_t, VR3, c_size_t, F64, c_size_t, F64, c_size_t], c_int),
    "fmi3GetAdjointDerivative": ([P, VR3, c_size_t, VR3, c_size_t, F64, c_size_t, F64, c_size_t], c_int),
    "fmi3EnterConfigurationMode": ([P], c_int),
    "fmi3ExitConfigurationMode": ([P], c_int),
    "fmi3GetIntervalDecimal": ([P, VR3, c_size_t, F64, POINTER(c_int)], c_int),
    "fmi3GetIntervalFraction": ([P, VR3, c_size_t, POINTER(c_uint64), POINTER(c_uint64), POINTER(c_int)], c_int),
    "fmi3GetShiftDecimal": ([P, VR3, c_size_t, F64], c_int),
    "fmi3GetShiftFraction": ([P, VR3, c_size_t, POINTER(c_uint64), POINTER(c_uint64)], c_int),
    "fmi3SetIntervalDecimal": ([P, VR3, c_size_t, F64], c_int),
    "fmi3SetIntervalFraction": ([P, VR3, c_size_t, POINTER(c_uint64), POINTER(c_uint64)], c_int),
    "fmi3SetShiftDecimal": ([P, VR3, c_size_t, F64], c_int),
    "fmi3SetShiftFraction": ([P, VR3, c_size_t, POINTER(c_uint64), POINTER(c_uint64)], c_int),
    "fmi3EvaluateDiscreteStates": ([P], c_int),
    "fmi3UpdateDiscreteStates": ([P, B, B, B, B, B, F64], c_int),
    "fmi3EnterContinuousTimeMode": ([P], c_int),
    "fmi3CompletedIntegratorStep": ([P, c_bool, B, B], c_int),
    "fmi3SetTime": ([P, c_double], c_int),
    "fmi3SetContinuousStates": ([P, F64, c_size_t], c_int),
    "fmi3GetContinuousStateDerivatives": ([P, F64, c_size_t], c_int),
    "fmi3GetEventIndicators": ([P, F64, c_size_t], c_int),
    "fmi3GetContinuousStates": ([P, F64, c_size_t], c_int),
    "fmi3GetNominalsOfContinuousStates": ([P, F64, c_size_t], c_int),
    "fmi3GetNumberOfEventIndicators": ([P, SZ], c_int),
    "fmi3GetNumberOfContinuousStates": ([P, SZ], c_int),
    "fmi3EnterStepMode": ([P], c_int),
    "fmi3GetOutputDerivatives": ([P, VR3, c_size_t, POINTER(c_int32), F64, c_size_t], c_int),
    "fmi3DoStep": ([P, c_double, c_double, c_bool, B, B, B, F64], c_int),
    "fmi3ActivateModelPartition": ([P, c_uint32, c_double], c_int),
}

# fmi3 functions whose first argument is the instance and which return a status.
INSTANCE_FUNCTIONS3 = [n for n, (args, res) in SIGNATURES3.items() if args and args[0] is P and res is c_int]


class Lib3:
    def __init__(self, path):
        self.f = ctypes.CDLL(path)
        for name, (args, res) in SIGNATURES3.items():
            fn = getattr(self.f, name)
            fn.argtypes = args
            fn.restype = res


def vr3(vrs):
    return (c_uint32 * len(vrs))(*vrs)


class Instance3:
    """One FMI 3.0 instance (kind "cs" or "me"; `event_mode`: Co-Simulation with eventModeUsed)
    with a logger that records (status, category, message)."""

    def __init__(self, lib, md, kind="cs", event_mode=False, name="abi3", token=None, resource=None, logging_on=True):
        self.lib, self.kind, self.event_mode = lib, kind, event_mode
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.n_states, self.n_indicators = md.numberOfContinuousStates, md.numberOfEventIndicators
        self.messages = []

        def log(env, status, category, message):
            self.messages.append((status, (category or b"").decode(), (message or b"").decode()))

        self._log = Logger3(log)
        self._update = Intermediate3(0)
        token = (md.instantiationToken if token is None else token)
        token = token.encode() if token else None
        name = name.encode() if name is not None else None
        resource = resource.encode() if resource else None
        if kind == "me":
            self.c = lib.f.fmi3InstantiateModelExchange(name, token, resource, False, logging_on, None, self._log)
        else:
            self.c = lib.f.fmi3InstantiateCoSimulation(name, token, resource, False, logging_on, event_mode, False, None, 0, None,
                                                       self._log, self._update)

    def call(self, fname, *args):
        return getattr(self.lib.f, fname)(self.c, *args)

    def errors(self):
        return [m for s, _, m in self.messages if s >= ERROR]

    def last_error(self):
        e = self.errors()
        return e[-1] if e else ""

    def set64(self, names_values: dict):
        vrs = [self.vr[n] for n in names_values]
        return self.call("fmi3SetFloat64", vr3(vrs), len(vrs), (c_double * len(vrs))(*names_values.values()), len(vrs))

    def get64(self, *names):
        vrs = [self.vr[n] for n in names]
        out = (c_double * len(vrs))()
        s = self.call("fmi3GetFloat64", vr3(vrs), len(vrs), out, len(vrs))
        return s, list(out)

    def enter_init(self, start=0.0, stop=None):
        return self.call("fmi3EnterInitializationMode", False, 0.0, start, stop is not None, stop or 0.0)

    def ready(self, stop=None):
        """Initialized: Step Mode (CS), Event Mode (ME, and CS with eventModeUsed)."""
        assert self.enter_init(stop=stop) == OK, self.last_error()
        assert self.call("fmi3ExitInitializationMode") == OK, self.last_error()
        return self

    def update(self):
        flags = [c_bool() for _ in range(5)]
        t = c_double()
        return self.call("fmi3UpdateDiscreteStates", *[byref(f) for f in flags], byref(t))

    def step(self, t, h):
        need, term, early, last = c_bool(), c_bool(), c_bool(), c_double()
        return self.call("fmi3DoStep", t, h, True, byref(need), byref(term), byref(early), byref(last))

    def free(self):
        if self.c:
            self.lib.f.fmi3FreeInstance(self.c)
            self.c = None
