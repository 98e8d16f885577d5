"""Random sequences of FMI calls with random arguments against the raw C ABI.

usage: python fuzz_driver.py LIBRARY MODEL_DESCRIPTION_DIR FIRST_SEED SECONDS [SEED ...]

Runs one sequence per seed (the listed seeds, else FIRST_SEED, FIRST_SEED+1, ... until SECONDS
have passed). Any crash kills this process, which the calling test reports with the seed.
Every status must be a valid fmi2Status; a successful fmi2GetReal must return finite numbers."""

import ctypes
import math
import os
import random
import sys
import time
from ctypes import byref, c_char_p, c_double, c_int, c_size_t, c_void_p, create_string_buffer


import helpers

VALUES = [0.0, 1e-3, -1e-3, 0.03, 0.1, 1.0, -1.0, 25.0, 1e3, -1e3, 1e4, 1e300, -1e300, 5e-324,
          float("nan"), float("inf"), float("-inf"), 2e5, 6e6, 0.5, 2.0]
STEPS = [1e-3, 1e-2, 1e-4, 0.1, 1.0, 0.0, -1e-3, float("nan"), float("inf"), 1e-9, 3.7e-3]


def run_sequence(lib, md, seed, ops=300):
    rnd = random.Random(seed)
    nvars = len(md.modelVariables)
    live, calls = [], 0
    times = {}

    def value():
        return rnd.choice(VALUES) if rnd.random() < 0.8 else rnd.uniform(-1e6, 1e6)

    def vrs(n):
        return [rnd.randrange(nvars) if rnd.random() < 0.9 else rnd.randrange(2 ** 32) for _ in range(n)]

    def check(status):
        assert status in (0, 1, 2, 3, 4), f"seed {seed}: invalid status {status}"
        return status

    for _ in range(ops):
        calls += 1
        if not live or rnd.random() < 0.05:
            guid = md.guid if rnd.random() < 0.9 else "{" + "%032x" % rnd.getrandbits(128) + "}"
            uri = rnd.choice(["file:///tmp/r", "file:///C:/a%20b", "http://x", "file:///bad%zz", None])
            inst = helpers.Instance(lib, md, name=rnd.choice(["a", "b c", "%s%n"]), resource=uri,
                                logging_on=rnd.random() < 0.5, fmu_type=rnd.choice([1, 1, 1, 0]), guid=guid)
            if inst.c:
                live.append(inst)
                times[id(inst)] = 0.0
                inst.states = []
            continue
        i = rnd.choice(live)
        op = rnd.randrange(22)
        n = rnd.randrange(0, 6)
        if op == 0:
            check(i.call("fmi2SetupExperiment", rnd.randrange(2), value(), rnd.choice([0.0, 0.0, value()]),
                         rnd.randrange(2), value()))
        elif op == 1:
            check(i.call("fmi2EnterInitializationMode"))
        elif op == 2:
            check(i.call("fmi2ExitInitializationMode"))
        elif op in (3, 4):
            v = vrs(n)
            vals = [value() for _ in v]
            check(i.call("fmi2SetReal", helpers.vr_array(v), n, helpers.real_array(vals) if rnd.random() < 0.95 else None))
        elif op in (5, 6):
            v = vrs(n)
            out = (c_double * max(n, 1))()
            s = check(i.call("fmi2GetReal", helpers.vr_array(v), n, out))
            if s == 0:
                assert all(math.isfinite(x) for x in out[:n]), f"seed {seed}: non-finite output {list(out[:n])}"
        elif op in (7, 8, 9):
            t = times[id(i)] if rnd.random() < 0.9 else value()
            h = rnd.choice(STEPS)
            if check(i.step(t, h)) == 0:
                times[id(i)] = t + h
        elif op == 10:
            v = vrs(n)
            orders = (c_int * max(n, 1))(*[rnd.choice([1, 1, 1, 0, 2, -1]) for _ in range(n)])
            check(i.call("fmi2SetRealInputDerivatives", helpers.vr_array(v), n, orders, helpers.real_array([value() for _ in v])))
        elif op == 11:
            v = vrs(n)
            orders = (c_int * max(n, 1))(*[rnd.choice([1, 2, 0, 3]) for _ in range(n)])
            out = (c_double * max(n, 1))()
            check(i.call("fmi2GetRealOutputDerivatives", helpers.vr_array(v), n, orders, out))
        elif op == 12:
            st = c_void_p(rnd.choice(i.states) if i.states and rnd.random() < 0.3 else None)
            if check(i.call("fmi2GetFMUstate", byref(st))) == 0 and st.value not in i.states:
                i.states.append(st.value)
        elif op == 13 and i.states:
            s = check(i.call("fmi2SetFMUstate", c_void_p(rnd.choice(i.states))))
            if s == 0:
                times[id(i)] = time_of(i)
        elif op == 14 and i.states:
            key = rnd.choice(i.states)
            st = c_void_p(key)
            if check(i.call("fmi2FreeFMUstate", byref(st))) == 0:
                i.states.remove(key)
        elif op == 15:
            key = rnd.choice(i.states) if i.states and rnd.random() < 0.8 else rnd.getrandbits(48)
            size = c_size_t()
            if check(i.call("fmi2SerializedFMUstateSize", c_void_p(key), byref(size))) == 0:
                buf = create_string_buffer(size.value)
                check(i.call("fmi2SerializeFMUstate", c_void_p(key), buf, size.value))
                blob = bytearray(buf.raw)
                for _ in range(rnd.randrange(3)):
                    if blob:
                        blob[rnd.randrange(len(blob))] = rnd.randrange(256)
                if rnd.random() < 0.3:
                    blob = blob[: rnd.randrange(len(blob) + 1)]
                out = c_void_p()
                if check(i.call("fmi2DeSerializeFMUstate", bytes(blob), len(blob), byref(out))) == 0:
                    i.states.append(out.value)
        elif op == 16:
            blob = bytes(rnd.getrandbits(8) for _ in range(rnd.randrange(0, 600)))
            out = c_void_p()
            if check(i.call("fmi2DeSerializeFMUstate", blob, len(blob), byref(out))) == 0:
                i.states.append(out.value)
        elif op == 17:
            check(i.call("fmi2Terminate"))
        elif op == 18:
            check(i.call("fmi2Reset"))
            times[id(i)] = 0.0
        elif op == 19:
            kind = rnd.randrange(-1, 5)
            r = (c_double * 1)()
            b = (c_int * 1)()
            check(i.call("fmi2GetRealStatus", kind, r))
            check(i.call("fmi2GetBooleanStatus", kind, b))
            check(i.call("fmi2GetStatus", kind, b))
            check(i.call("fmi2CancelStep"))
        elif op == 20:
            cats = [rnd.choice([b"logAll", b"logEvents", b"logStatusError", b"%s%s%n", b""]) for _ in range(n)]
            arr = (c_char_p * max(n, 1))(*cats)
            check(i.call("fmi2SetDebugLogging", rnd.randrange(2), n, arr))
        elif op == 21:
            if rnd.random() < 0.3:
                i.free()
                live.remove(i)
            else:
                fname = rnd.choice(["fmi2GetInteger", "fmi2SetBoolean", "fmi2GetString", "fmi2SetTime",
                                    "fmi2EnterEventMode", "fmi2GetDirectionalDerivative"])
                args = []
                for t in helpers.SIGNATURES[fname][0][1:]:
                    args.append(0 if t in (c_int, c_size_t, c_double, ctypes.c_uint) else None)
                check(i.call(fname, *args))
    # FUZZ_DROP_INSTANCES=1 drops them unfreed: the memcheck test's proof that it sees a leak
    if os.environ.get("FUZZ_DROP_INSTANCES") != "1":
        for i in live:
            i.free()
    return calls


def time_of(i):
    r = (c_double * 1)()
    return r[0] if i.call("fmi2GetRealStatus", 2, r) == 0 else 0.0


def run_seeds(run, first, seconds, listed):
    """`run(seed)` for the listed seeds, else from `first` on until `seconds` have passed;
    prints each seed before it runs (the calling test names the one a crash stopped) and the
    totals. Shared by fuzz_driver3.py."""
    start = time.monotonic()
    sequences = calls = 0
    seeds = iter(listed) if listed else iter(range(first, first + 10 ** 9))
    for seed in seeds:
        if not listed and time.monotonic() - start > seconds:
            break
        print(f"seed {seed}", file=sys.stderr, flush=True)
        calls += run(seed)
        sequences += 1
    print(f"sequences {sequences} calls {calls}")


def main():
    lib_path, md_dir, first, seconds = sys.argv[1], sys.argv[2], int(sys.argv[3]), float(sys.argv[4])
    lib = helpers.Lib(lib_path)
    md = helpers.read_description(md_dir)
    run_seeds(lambda seed: run_sequence(lib, md, seed), first, seconds, [int(s) for s in sys.argv[5:]])


if __name__ == "__main__":
    main()
