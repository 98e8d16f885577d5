"""8 threads, each with its own instances, run the same cases at once through the C ABI; the
results are bit-identical to a serial run. ctypes releases the GIL during each foreign call,
so the FMU code really runs concurrently."""

import math
import struct
import threading
from ctypes import byref, c_double, c_int, c_size_t, c_void_p, create_string_buffer

from helpers import ERROR, OK, Instance, vr_array


def case(lib, md, seed):
    """A run with state rollback, serialization and refused calls; returns every force bit."""
    i = Instance(lib, md, name=f"thread{seed}")
    assert i.c
    load = [1.0, 0.5, 0.0][seed % 3]
    vx = 5.0 + 2.5 * seed
    i.ready(load_fraction=load, Vx=vx)
    zv, fv = i.refs(["z1", "z2", "z3", "z4"]), i.refs(["F1", "F2", "F3", "F4"])
    z, f = vr_array(zv), vr_array(fv)
    out = (c_double * 4)()
    bits = []
    h = 1e-3
    state = c_void_p()
    for k in range(3000):
        t = k * h
        x = vx * t - 10.0
        bump = 0.1 * math.sin(math.pi * x / 0.5) if 0.0 <= x <= 0.5 else 0.0
        zs = (c_double * 4)(bump, 0.5 * bump, 0.0, bump)
        assert i.call("fmi2SetReal", z, 4, zs) == OK
        assert i.step(t, h) == OK
        assert i.call("fmi2GetReal", f, 4, out) == OK
        bits.append(struct.pack("4d", *out))
        if k == 1000:
            assert i.call("fmi2GetFMUstate", byref(state)) == OK
        if k % 500 == 0:
            assert i.call("fmi2GetReal", vr_array([10 ** 6]), 1, out) == ERROR
            assert i.step(t + 7.0, h) == ERROR
    n = c_size_t()
    assert i.call("fmi2SerializedFMUstateSize", state, byref(n)) == OK
    buf = create_string_buffer(n.value)
    assert i.call("fmi2SerializeFMUstate", state, buf, n.value) == OK
    other = c_void_p()
    assert i.call("fmi2DeSerializeFMUstate", buf.raw, n.value, byref(other)) == OK
    assert i.call("fmi2SetFMUstate", other) == OK
    for k in range(1001, 1501):
        assert i.step(k * h, h) == OK
        assert i.call("fmi2GetReal", f, 4, out) == OK
        bits.append(struct.pack("4d", *out))
    i.call("fmi2FreeFMUstate", byref(state))
    i.call("fmi2FreeFMUstate", byref(other))
    assert i.call("fmi2Terminate") == OK
    i.free()
    return b"".join(bits)


def test_eight_threads_match_a_serial_run(lib, model_description):
    seeds = list(range(8))
    serial = {s: case(lib, model_description, s) for s in seeds}
    # Each thread runs its case twice, overlapping the others.
    in_threads(seeds, lambda s: case(lib, model_description, s), serial, repeat=2)


def in_threads(seeds, run, serial, repeat=1):
    """Runs `run(seed)` in one thread per seed, `repeat` times each; every result must equal
    the serial one."""
    results, errors = {}, []

    def work(s):
        try:
            for _ in range(repeat):
                assert run(s) == serial[s], f"thread {s} differs from the serial run"
            results[s] = True
        except BaseException as e:  # reported below
            errors.append((s, repr(e)))

    threads = [threading.Thread(target=work, args=(s,)) for s in seeds]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors, errors
    assert sorted(results) == seeds


def me_case(lib, md, seed):
    """A Model Exchange run (Heun's method, lift-off events handled, a state rollback); returns
    every force bit."""
    import helpers
    from test_abi_misuse import EventInfo
    i = Instance(lib, md, name=f"me{seed}", fmu_type=0)
    assert i.c
    assert i.call("fmi2SetInteger", vr_array([i.vr["road_profile"]]), 1, (c_int * 1)(1)) == OK
    i.ready(load_fraction=[1.0, 0.5, 0.0][seed % 3], Vx=15.0 + seed, bump_x=2.0 - 1.365)
    info = EventInfo()
    assert i.call("fmi2NewDiscreteStates", byref(info)) == OK
    assert i.call("fmi2EnterContinuousTimeMode") == OK
    x, d, d2, z = (c_double * 20)(), (c_double * 20)(), (c_double * 20)(), (c_double * 4)()
    f, out = vr_array(i.refs(["F1", "F2", "F3", "F4"])), (c_double * 4)()
    assert i.call("fmi2GetContinuousStates", x, 20) == OK
    bits, h, state = [], 2e-4, c_void_p()
    zprev = None
    for k in range(2500):
        t = k * h
        assert i.call("fmi2GetDerivatives", d, 20) == OK
        xp = (c_double * 20)(*[x[j] + h * d[j] for j in range(20)])
        assert i.call("fmi2SetTime", t + h) == OK
        assert i.call("fmi2SetContinuousStates", xp, 20) == OK
        assert i.call("fmi2GetDerivatives", d2, 20) == OK
        for j in range(20):
            x[j] += 0.5 * h * (d[j] + d2[j])
        assert i.call("fmi2SetContinuousStates", x, 20) == OK
        assert i.call("fmi2GetEventIndicators", z, 4) == OK
        if zprev is not None and any((a > 0) != (b > 0) for a, b in zip(zprev, z)):
            assert i.call("fmi2EnterEventMode") == OK
            assert i.call("fmi2NewDiscreteStates", byref(info)) == OK
            assert i.call("fmi2EnterContinuousTimeMode") == OK
            assert i.call("fmi2GetEventIndicators", z, 4) == OK
        zprev = list(z)
        assert i.call("fmi2GetReal", f, 4, out) == OK
        bits.append(struct.pack("4d", *out))
        if k == 1000:
            assert i.call("fmi2GetFMUstate", byref(state)) == OK
    assert i.call("fmi2SetFMUstate", state) == OK
    assert i.call("fmi2GetReal", f, 4, out) == OK
    bits.append(struct.pack("4d", *out))
    i.call("fmi2FreeFMUstate", byref(state))
    i.free()
    return b"".join(bits)


def test_eight_model_exchange_threads_match_a_serial_run(lib, model_description):
    seeds = list(range(8))
    serial = {s: me_case(lib, model_description, s) for s in seeds}
    assert len(set(serial.values())) == len(seeds), "the cases differ from each other"
    in_threads(seeds, lambda s: me_case(lib, model_description, s), serial)
