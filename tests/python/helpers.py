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
