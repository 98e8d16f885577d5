"""Random sequences of FMI 3.0 calls with random arguments against the raw C ABI (the fmi3
twin of fuzz_driver.py), on both models of the binary.

usage: python fuzz_driver3.py LIBRARY DESCRIPTIONS_DIR FIRST_SEED SECONDS [SEED ...]

DESCRIPTIONS_DIR holds TimberTruck.xml and Bridge.xml (the FMI 3.0 descriptions). Runs one
sequence per seed (the listed seeds, else FIRST_SEED, FIRST_SEED+1, ... until SECONDS have
passed). A crash kills this process, which the calling test reports with the seed. Every
status must be a valid fmi3Status; a successful fmi3GetFloat64 must return finite numbers."""

import ctypes
import math
import os
import random
import sys
from ctypes import byref, c_bool, c_char_p, c_double, c_int32, c_size_t, c_void_p, create_string_buffer


import helpers
from fuzz_driver import run_seeds

VALUES = [0.0, 1e-3, -1e-3, 0.03, 0.1, 1.0, -1.0, 25.0, 1e3, -1e3, 1e4, 1e300, -1e300, 5e-324,
          float("nan"), float("inf"), float("-inf"), 2e5, 6e6, 0.5, 2.0]
STEPS = [1e-3, 1e-2, 1e-4, 0.1, 1.0, 0.0, -1e-3, float("nan"), float("inf"), 1e-9, 3.7e-3]


def run_sequence(lib, mds, seed, ops=300):
    rnd = random.Random(seed)
    live, calls = [], 0
    times, states = {}, {}

    def value():
        return rnd.choice(VALUES) if rnd.random() < 0.8 else rnd.uniform(-1e6, 1e6)

    def check(status):
        assert status in (0, 1, 2, 3, 4), f"seed {seed}: invalid status {status}"
        return status

    for _ in range(ops):
        calls += 1
        if not live or rnd.random() < 0.05:
            md = rnd.choice(list(mds.values()))
            token = md.instantiationToken if rnd.random() < 0.9 else "{" + "%032x" % rnd.getrandbits(128) + "}"
            inst = helpers.Instance3(lib, md, kind=rnd.choice(["cs", "cs", "me"]), event_mode=rnd.random() < 0.3,
                                     name=rnd.choice(["a", "b c", "%s%n"]), token=token,
                                     resource=rnd.choice(["/tmp/r/", "C:\\a b\\", None]), logging_on=rnd.random() < 0.5)
            if inst.c:
                live.append(inst)
                times[id(inst)] = 0.0
                states[id(inst)] = []
            continue
        i = rnd.choice(live)
        nvars = len(i.vr) + 6  # the table's, time and the event indicators, and beyond
        n = rnd.randrange(0, 6)

        def vrs(k):
            return helpers.vr3([rnd.randrange(nvars) if rnd.random() < 0.9 else rnd.randrange(2 ** 32) for _ in range(k)])

        mine = states[id(i)]
        op = rnd.randrange(24)
        if op == 0:
            check(i.call("fmi3EnterInitializationMode", rnd.random() < 0.5, value(), rnd.choice([0.0, 0.0, value()]),
                         rnd.random() < 0.5, value()))
        elif op == 1:
            check(i.call("fmi3ExitInitializationMode"))
        elif op in (2, 3):
            vals = (c_double * max(n, 1))(*[value() for _ in range(n)])
            check(i.call("fmi3SetFloat64", vrs(n), n, vals if rnd.random() < 0.95 else None, rnd.choice([n, n, n, n + 1])))
        elif op in (4, 5):
            out = (c_double * (n + 1))()
            k = rnd.choice([n, n, n, n + 1])
            if check(i.call("fmi3GetFloat64", vrs(n), n, out, k)) == 0:
                assert all(math.isfinite(x) for x in out[:n]), f"seed {seed}: non-finite output {list(out[:n])}"
        elif op in (6, 7, 8):
            t = times[id(i)] if rnd.random() < 0.9 else value()
            h = rnd.choice(STEPS)
            if check(i.step(t, h)) == 0:
                times[id(i)] = t + h
        elif op == 9:
            check(rnd.choice([i.update, lambda: i.call("fmi3EnterStepMode"), lambda: i.call("fmi3EnterEventMode"),
                              lambda: i.call("fmi3EnterContinuousTimeMode")])())
        elif op == 10:
            x = (c_double * (i.n_states + 2))(*[value() for _ in range(i.n_states + 2)])
            k = rnd.choice([i.n_states, i.n_states, 0, i.n_states + 1])
            check(i.call(rnd.choice(["fmi3SetContinuousStates", "fmi3GetContinuousStates", "fmi3GetContinuousStateDerivatives",
                                     "fmi3GetNominalsOfContinuousStates"]), x, k))
        elif op == 11:
            z = (c_double * (i.n_indicators + 2))()
            check(i.call("fmi3GetEventIndicators", z, rnd.choice([i.n_indicators, 0, i.n_indicators + 1])))
            check(i.call("fmi3SetTime", value()))
            b = c_bool()
            check(i.call("fmi3CompletedIntegratorStep", rnd.random() < 0.5, byref(b), byref(b)))
        elif op == 12:
            st = c_void_p(rnd.choice(mine) if mine and rnd.random() < 0.3 else None)
            if check(i.call("fmi3GetFMUState", byref(st))) == 0 and st.value not in mine:
                mine.append(st.value)
        elif op == 13 and mine:
            check(i.call("fmi3SetFMUState", c_void_p(rnd.choice(mine))))
        elif op == 14 and mine:
            key = rnd.choice(mine)
            st = c_void_p(key)
            if check(i.call("fmi3FreeFMUState", byref(st))) == 0:
                mine.remove(key)
        elif op == 15:
            key = rnd.choice(mine) if mine and rnd.random() < 0.8 else rnd.getrandbits(48)
            size = c_size_t()
            if check(i.call("fmi3SerializedFMUStateSize", c_void_p(key), byref(size))) == 0:
                buf = create_string_buffer(size.value)
                check(i.call("fmi3SerializeFMUState", c_void_p(key), buf, size.value))
                blob = bytearray(buf.raw)
                for _ in range(rnd.randrange(3)):
                    if blob:
                        blob[rnd.randrange(len(blob))] = rnd.randrange(256)
                if rnd.random() < 0.3:
                    blob = blob[: rnd.randrange(len(blob) + 1)]
                out = c_void_p()
                if check(i.call("fmi3DeserializeFMUState", bytes(blob), len(blob), byref(out))) == 0:
                    mine.append(out.value)
        elif op == 16:
            blob = bytes(rnd.getrandbits(8) for _ in range(rnd.randrange(0, 600)))
            out = c_void_p()
            if check(i.call("fmi3DeserializeFMUState", blob, len(blob), byref(out))) == 0:
                mine.append(out.value)
        elif op == 17:
            check(i.call("fmi3Terminate"))
        elif op == 18:
            check(i.call("fmi3Reset"))
            times[id(i)] = 0.0
        elif op == 19:
            seeds = (c_double * (n + 1))(*[value() for _ in range(n + 1)])
            out = (c_double * (n + 1))()
            fname = rnd.choice(["fmi3GetDirectionalDerivative", "fmi3GetAdjointDerivative"])
            check(i.call(fname, vrs(n), n, vrs(n), n, seeds, rnd.choice([n, n, n + 1]), out, rnd.choice([n, n, n + 1])))
        elif op == 20:
            orders = (c_int32 * (n + 1))(*[rnd.choice([1, 1, 0, 2, -1]) for _ in range(n + 1)])
            out = (c_double * (n + 1))()
            check(i.call("fmi3GetOutputDerivatives", vrs(n), n, orders, out, rnd.choice([n, n + 1])))
        elif op == 21:
            cats = [rnd.choice([b"logAll", b"logEvents", b"logStatusError", b"%s%s%n", b""]) for _ in range(n)]
            arr = (c_char_p * max(n, 1))(*cats)
            check(i.call("fmi3SetDebugLogging", rnd.random() < 0.5, n, arr))
        elif op == 22:
            ints = (c_int32 * max(n, 1))(*[rnd.choice([0, 1, 5, -1, 2 ** 31 - 1]) for _ in range(n)])
            bools = (c_bool * max(n, 1))(*[rnd.random() < 0.5 for _ in range(n)])
            texts = (c_char_p * max(n, 1))(*[rnd.choice([b"", b"x.json", b"%n", None]) for _ in range(n)])
            check(i.call(rnd.choice(["fmi3SetInt32", "fmi3GetInt32"]), vrs(n), n, ints, n))
            check(i.call(rnd.choice(["fmi3SetBoolean", "fmi3GetBoolean"]), vrs(n), n, bools, n))
            check(i.call(rnd.choice(["fmi3SetString", "fmi3GetString"]), vrs(n), n, texts, n))
        elif op == 23:
            if rnd.random() < 0.3:
                i.free()
                live.remove(i)
            else:
                fname = rnd.choice(helpers.INSTANCE_FUNCTIONS3)
                args = []
                for t in helpers.SIGNATURES3[fname][0][1:]:
                    args.append(0 if t in (c_size_t, c_double, ctypes.c_uint32, ctypes.c_int, c_int32) else
                                False if t is c_bool else None)
                check(i.call(fname, *args))
    # FUZZ_DROP_INSTANCES=1 drops them unfreed: the memcheck test's proof that it sees a leak
    if os.environ.get("FUZZ_DROP_INSTANCES") != "1":
        for i in live:
            i.free()
    return calls


def main():
    lib_path, md_dir, first, seconds = sys.argv[1], sys.argv[2], int(sys.argv[3]), float(sys.argv[4])
    lib = helpers.Lib3(lib_path)
    mds = {m: helpers.read_description(os.path.join(md_dir, f"{m}.xml")) for m in ("TimberTruck", "Bridge")}
    run_seeds(lambda seed: run_sequence(lib, mds, seed), first, seconds, [int(s) for s in sys.argv[5:]])


if __name__ == "__main__":
    main()
