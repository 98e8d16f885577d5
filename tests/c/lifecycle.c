/* The whole life of many instances, for valgrind memcheck: instantiate, set parameters,
 * initialize, step, save / serialize / deserialize / restore / free FMU states, refused calls
 * (whose error messages allocate), reset, terminate, free. One state is deliberately left to
 * fmi2FreeInstance. Each cycle also runs a Model Exchange instance: event and continuous-time
 * mode, explicit Euler steps through fmi2SetTime / fmi2SetContinuousStates /
 * fmi2GetDerivatives / fmi2GetEventIndicators, directional derivatives, a saved state, refused
 * calls. With LIFECYCLE_BRIDGE="GUID VR_F1 VR_X1 VR_WMID" in the environment each cycle also
 * runs a Bridge instance from the same library (it picks the model by GUID). Exits non-zero
 * if a call that must succeed fails.
 *
 * usage: lifecycle LIBRARY GUID VR_Z1 VR_F1 VR_CSF CYCLES [unload]
 * With `unload` the library is dlclose'd at the end, as some hosts do. */
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void *C;
typedef unsigned int VR;
typedef struct {
    void (*logger)(void *, const char *, int, const char *, const char *, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, int);
    void *componentEnvironment;
} Callbacks;

static long messages = 0;
static void logger(void *env, const char *name, int status, const char *cat, const char *msg, ...) {
    char buf[1024];
    va_list ap;
    (void)env; (void)name; (void)status; (void)cat;
    va_start(ap, msg);
    vsnprintf(buf, sizeof buf, msg, ap);
    va_end(ap);
    messages++;
}

#define F(name, ret, ...) typedef ret (*name##_t)(__VA_ARGS__); static name##_t name;
F(fmi2Instantiate, C, const char *, int, const char *, const char *, const Callbacks *, int, int)
F(fmi2FreeInstance, void, C)
F(fmi2SetupExperiment, int, C, int, double, double, int, double)
F(fmi2EnterInitializationMode, int, C)
F(fmi2ExitInitializationMode, int, C)
F(fmi2Terminate, int, C)
F(fmi2Reset, int, C)
F(fmi2GetReal, int, C, const VR *, size_t, double *)
F(fmi2SetReal, int, C, const VR *, size_t, const double *)
F(fmi2DoStep, int, C, double, double, int)
F(fmi2GetFMUstate, int, C, void **)
F(fmi2SetFMUstate, int, C, void *)
F(fmi2FreeFMUstate, int, C, void **)
F(fmi2SerializedFMUstateSize, int, C, void *, size_t *)
F(fmi2SerializeFMUstate, int, C, void *, char *, size_t)
F(fmi2DeSerializeFMUstate, int, C, const char *, size_t, void **)
F(fmi2SetDebugLogging, int, C, int, size_t, const char *const *)
typedef struct { int newDiscreteStatesNeeded, terminateSimulation, nominalsChanged, valuesChanged, nextEventTimeDefined; double nextEventTime; } EventInfo;
F(fmi2NewDiscreteStates, int, C, EventInfo *)
F(fmi2EnterEventMode, int, C)
F(fmi2EnterContinuousTimeMode, int, C)
F(fmi2CompletedIntegratorStep, int, C, int, int *, int *)
F(fmi2SetTime, int, C, double)
F(fmi2SetContinuousStates, int, C, const double *, size_t)
F(fmi2GetContinuousStates, int, C, double *, size_t)
F(fmi2GetDerivatives, int, C, double *, size_t)
F(fmi2GetEventIndicators, int, C, double *, size_t)
F(fmi2GetDirectionalDerivative, int, C, const VR *, size_t, const VR *, size_t, const double *, double *)

#define LOADSYM(name) if (!(name = (name##_t)dlsym(lib, #name))) { printf("missing %s\n", #name); return 2; }
#define MUST(call) do { if ((call) != 0) { printf("FAILED: %s (cycle %d)\n", #call, k); return 3; } } while (0)
#define MUSTNOT(call) do { if ((call) == 0) { printf("UNEXPECTED OK: %s (cycle %d)\n", #call, k); return 3; } } while (0)

int main(int argc, char **argv) {
    if (argc != 7 && argc != 8) { fprintf(stderr, "usage: %s LIBRARY GUID VR_Z1 VR_F1 VR_CSF CYCLES [unload]\n", argv[0]); return 1; }
    void *lib = dlopen(argv[1], RTLD_NOW);
    if (!lib) { printf("cannot load %s\n", argv[1]); return 2; }
    LOADSYM(fmi2Instantiate) LOADSYM(fmi2FreeInstance) LOADSYM(fmi2SetupExperiment)
    LOADSYM(fmi2EnterInitializationMode) LOADSYM(fmi2ExitInitializationMode) LOADSYM(fmi2Terminate)
    LOADSYM(fmi2Reset) LOADSYM(fmi2GetReal) LOADSYM(fmi2SetReal) LOADSYM(fmi2DoStep)
    LOADSYM(fmi2GetFMUstate) LOADSYM(fmi2SetFMUstate) LOADSYM(fmi2FreeFMUstate)
    LOADSYM(fmi2SerializedFMUstateSize) LOADSYM(fmi2SerializeFMUstate) LOADSYM(fmi2DeSerializeFMUstate)
    LOADSYM(fmi2SetDebugLogging) LOADSYM(fmi2NewDiscreteStates) LOADSYM(fmi2EnterEventMode)
    LOADSYM(fmi2EnterContinuousTimeMode) LOADSYM(fmi2CompletedIntegratorStep) LOADSYM(fmi2SetTime)
    LOADSYM(fmi2SetContinuousStates) LOADSYM(fmi2GetContinuousStates) LOADSYM(fmi2GetDerivatives)
    LOADSYM(fmi2GetEventIndicators) LOADSYM(fmi2GetDirectionalDerivative)
    Callbacks cb = {logger, calloc, free, NULL, NULL};
    VR z0 = (VR)atoi(argv[3]), f0 = (VR)atoi(argv[4]), csf = (VR)atoi(argv[5]);
    int cycles = atoi(argv[6]);
    VR z[4] = {z0, z0 + 1, z0 + 2, z0 + 3}, f[4] = {f0, f0 + 1, f0 + 2, f0 + 3}, bad = 999999;
    const char *cats[] = {"logAll"};
    for (int k = 0; k < cycles; k++) {
        C c = fmi2Instantiate("leak", 1, argv[2], "file:///tmp/a%20b/resources", &cb, 0, k % 2);
        if (!c) { printf("FAILED: instantiate (cycle %d)\n", k); return 3; }
        MUST(fmi2SetDebugLogging(c, 1, 1, cats));
        MUST(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0));
        double v = 2e5 + k, nan = 0.0 / 0.0, out[4], zs[4] = {0, 0, 0, 0};
        MUST(fmi2SetReal(c, &csf, 1, &v));
        MUSTNOT(fmi2SetReal(c, &csf, 1, &nan));
        MUSTNOT(fmi2GetReal(c, &bad, 1, out));
        MUST(fmi2EnterInitializationMode(c));
        MUST(fmi2ExitInitializationMode(c));
        void *s1 = NULL, *s2 = NULL, *s3 = NULL;
        for (int n = 0; n < 200; n++) {
            zs[0] = zs[1] = zs[2] = zs[3] = (n > 50) ? 0.03 : 0.0;
            MUST(fmi2SetReal(c, z, 4, zs));
            MUST(fmi2DoStep(c, n * 1e-3, 1e-3, 1));
            MUST(fmi2GetReal(c, f, 4, out));
            if (n == 100) MUST(fmi2GetFMUstate(c, &s1));
        }
        MUSTNOT(fmi2DoStep(c, 5.0, 1e-3, 1));
        size_t size = 0;
        MUST(fmi2SerializedFMUstateSize(c, s1, &size));
        char *bytes = malloc(size);
        MUST(fmi2SerializeFMUstate(c, s1, bytes, size));
        MUST(fmi2DeSerializeFMUstate(c, bytes, size, &s2));
        bytes[size / 2] ^= 1;
        MUSTNOT(fmi2DeSerializeFMUstate(c, bytes, size, &s3));
        MUSTNOT(fmi2DeSerializeFMUstate(c, bytes, size / 3, &s3));
        free(bytes);
        MUST(fmi2SetFMUstate(c, s2));
        MUST(fmi2GetFMUstate(c, &s1)); /* overwrite in place */
        MUST(fmi2FreeFMUstate(c, &s2));
        MUSTNOT(fmi2FreeFMUstate(c, &(void *){(void *)0x1234}));
        MUST(fmi2GetFMUstate(c, &s3)); /* left for fmi2FreeInstance */
        if (k % 3 == 0) {
            MUST(fmi2Reset(c));
            MUST(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0));
            MUST(fmi2EnterInitializationMode(c));
            MUST(fmi2ExitInitializationMode(c));
            MUST(fmi2DoStep(c, 0.0, 2e-3, 1));
        }
        MUST(fmi2FreeFMUstate(c, &s1));
        MUST(fmi2Terminate(c));
        fmi2FreeInstance(c);

        /* Model Exchange */
        C m = fmi2Instantiate("leak-me", 0, argv[2], "file:///tmp/a%20b/resources", &cb, 0, k % 2);
        if (!m) { printf("FAILED: instantiate ME (cycle %d)\n", k); return 3; }
        MUST(fmi2SetDebugLogging(m, 1, 1, cats));
        MUST(fmi2SetupExperiment(m, 1, 1e-6, 0.0, 1, 1.0));
        MUST(fmi2EnterInitializationMode(m));
        MUST(fmi2ExitInitializationMode(m));
        EventInfo info;
        MUST(fmi2NewDiscreteStates(m, &info));
        MUST(fmi2EnterContinuousTimeMode(m));
        double x[20], dx[20], ind[4], dd[4], one = 1.0;
        int enter = 0, term = 0;
        MUST(fmi2GetContinuousStates(m, x, 20));
        MUSTNOT(fmi2GetContinuousStates(m, x, 19));
        void *ms = NULL;
        for (int n = 0; n < 200; n++) {
            zs[0] = zs[1] = zs[2] = zs[3] = (n > 50) ? 0.03 : 0.0;
            MUST(fmi2SetReal(m, z, 4, zs));
            MUST(fmi2GetDerivatives(m, dx, 20));
            for (int i = 0; i < 20; i++) x[i] += 1e-4 * dx[i];
            MUST(fmi2SetTime(m, (n + 1) * 1e-4));
            MUST(fmi2SetContinuousStates(m, x, 20));
            MUST(fmi2GetEventIndicators(m, ind, 4));
            MUST(fmi2CompletedIntegratorStep(m, 1, &enter, &term));
            if (n == 100) {
                MUST(fmi2GetFMUstate(m, &ms));
                MUST(fmi2GetDirectionalDerivative(m, f, 4, z, 1, &one, dd));
                MUST(fmi2EnterEventMode(m));
                MUST(fmi2NewDiscreteStates(m, &info));
                MUST(fmi2EnterContinuousTimeMode(m));
            }
        }
        x[3] = nan;
        MUSTNOT(fmi2SetContinuousStates(m, x, 20));
        MUSTNOT(fmi2DoStep(m, 0.0, 1e-3, 1));
        MUST(fmi2SetFMUstate(m, ms));
        if (k % 2) MUST(fmi2FreeFMUstate(m, &ms)); /* else left for fmi2FreeInstance */
        MUST(fmi2Terminate(m));
        fmi2FreeInstance(m);
    }
    const char *bridge = getenv("LIFECYCLE_BRIDGE");
    if (bridge) {
        char bguid[64];
        unsigned bf, bx, bw, nx;
        if (sscanf(bridge, "%63s %u %u %u %u", bguid, &bf, &bx, &bw, &nx) != 5 || nx == 0) { printf("FAILED: LIFECYCLE_BRIDGE\n"); return 3; }
        for (int k = 0; k < cycles; k++) {
            C b = fmi2Instantiate("leak-bridge", k % 2, bguid, "file:///tmp/x", &cb, 0, k % 2);
            if (!b) { printf("FAILED: instantiate bridge (cycle %d)\n", k); return 3; }
            MUST(fmi2SetDebugLogging(b, 1, 1, cats));
            MUST(fmi2SetupExperiment(b, 0, 0.0, 0.0, 0, 0.0));
            MUST(fmi2EnterInitializationMode(b));
            MUST(fmi2ExitInitializationMode(b));
            double load[2] = {1e5, 20.0}, w, nanv = 0.0 / 0.0;
            VR fx[2] = {bf, bx};
            MUSTNOT(fmi2SetReal(b, &bf, 1, &nanv));
            void *bs = NULL;
            if (k % 2) { /* Co-Simulation */
                for (int n = 0; n < 200; n++) {
                    load[1] = 20.0 + 0.02 * n;
                    MUST(fmi2SetReal(b, fx, 2, load));
                    MUST(fmi2DoStep(b, n * 1e-3, 1e-3, 1));
                    MUST(fmi2GetReal(b, &bw, 1, &w));
                    if (n == 100) MUST(fmi2GetFMUstate(b, &bs));
                }
            } else { /* Model Exchange */
                EventInfo info;
                double *xs = calloc(nx, sizeof(double)), *dx = calloc(nx, sizeof(double));
                MUST(fmi2NewDiscreteStates(b, &info));
                MUST(fmi2EnterContinuousTimeMode(b));
                MUST(fmi2GetContinuousStates(b, xs, nx));
                for (int n = 0; n < 200; n++) {
                    load[1] = 20.0 + 0.002 * n;
                    MUST(fmi2SetReal(b, fx, 2, load));
                    MUST(fmi2GetDerivatives(b, dx, nx));
                    for (unsigned i = 0; i < nx; i++) xs[i] += 1e-4 * dx[i];
                    MUST(fmi2SetTime(b, (n + 1) * 1e-4));
                    MUST(fmi2SetContinuousStates(b, xs, nx));
                    MUST(fmi2GetReal(b, &bw, 1, &w));
                    if (n == 100) MUST(fmi2GetFMUstate(b, &bs));
                }
                free(xs);
                free(dx);
            }
            MUST(fmi2SetFMUstate(b, bs));
            if (k % 3) MUST(fmi2FreeFMUstate(b, &bs)); /* else left for fmi2FreeInstance */
            MUST(fmi2Terminate(b));
            fmi2FreeInstance(b);
        }
    }
    printf("cycles %d messages %ld\n", cycles, messages);
    if (argc == 8 && strcmp(argv[7], "unload") == 0) dlclose(lib);
    return 0;
}
