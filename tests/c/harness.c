/* A minimal FMI 2.0 co-simulation master in C, for the same test on Linux (dlopen) and on
 * Windows (LoadLibrary, run under Wine): instantiate -> setup -> initialize -> N steps over a
 * 30 mm step in the road -> forces -> terminate -> free. Prints the final forces and the sum of
 * all forces seen, with 17 significant digits, and exits non-zero on any failed call. Then the
 * same as a Model Exchange instance, integrated by explicit Euler at 0.1 ms: `me_forces`,
 * `me_sum`.
 *
 * With BRIDGE_GUID VR_F1 VR_X1 VR_W1 after STEPS it also runs a Bridge instance of the same
 * library (picked by GUID) under a moving load: `bridge_w`, `bridge_sum`.
 *
 * usage: harness LIBRARY GUID RESOURCE_URI VR_Z1 VR_F1 STEPS [BRIDGE_GUID VR_F1 VR_X1 VR_W1]
 * (z1..z4 and F1..F4 have consecutive value references) */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
#define LOAD(p) ((void *)LoadLibraryA(p))
#define SYM(h, n) ((void *)GetProcAddress((HMODULE)(h), n))
#define UNLOAD(h) FreeLibrary((HMODULE)(h))
#else
#include <dlfcn.h>
#define LOAD(p) dlopen(p, RTLD_NOW | RTLD_LOCAL)
#define SYM(h, n) dlsym(h, n)
#define UNLOAD(h) dlclose(h)
#endif

typedef void *fmi2Component;
typedef unsigned int fmi2ValueReference;
typedef int fmi2Status;
typedef struct {
    void (*logger)(void *, const char *, fmi2Status, const char *, const char *, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

typedef fmi2Component (*Instantiate)(const char *, int, const char *, const char *, const fmi2CallbackFunctions *, int, int);
typedef fmi2Status (*Setup)(fmi2Component, int, double, double, int, double);
typedef fmi2Status (*Simple)(fmi2Component);
typedef void (*Free)(fmi2Component);
typedef fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference *, size_t, double *);
typedef fmi2Status (*SetReal)(fmi2Component, const fmi2ValueReference *, size_t, const double *);
typedef fmi2Status (*DoStep)(fmi2Component, double, double, int);
typedef struct { int newDiscreteStatesNeeded, terminateSimulation, nominalsChanged, valuesChanged, nextEventTimeDefined; double nextEventTime; } fmi2EventInfo;
typedef fmi2Status (*NewDiscreteStates)(fmi2Component, fmi2EventInfo *);
typedef fmi2Status (*SetTime)(fmi2Component, double);
typedef fmi2Status (*States)(fmi2Component, double *, size_t);
typedef fmi2Status (*SetStates)(fmi2Component, const double *, size_t);

static void logger(void *env, const char *name, fmi2Status status, const char *category, const char *message, ...) {
    va_list ap;
    (void)env;
    printf("log [%s] %d %s: ", name, status, category);
    va_start(ap, message);
    vprintf(message, ap);
    va_end(ap);
    printf("\n");
}

#define CHECK(call)                                                    \
    do {                                                               \
        fmi2Status s_ = (call);                                        \
        if (s_ != 0) {                                                 \
            printf("FAILED: %s returned %d\n", #call, s_);             \
            return 2;                                                  \
        }                                                              \
    } while (0)

int main(int argc, char **argv) {
    if (argc != 7 && argc != 11) {
        fprintf(stderr, "usage: %s LIBRARY GUID RESOURCE_URI VR_Z1 VR_F1 STEPS [BRIDGE_GUID VR_F1 VR_X1 VR_W1]\n", argv[0]);
        return 1;
    }
    void *lib = LOAD(argv[1]);
    if (!lib) {
        printf("FAILED: cannot load %s\n", argv[1]);
        return 2;
    }
    Instantiate instantiate = (Instantiate)SYM(lib, "fmi2Instantiate");
    Setup setup = (Setup)SYM(lib, "fmi2SetupExperiment");
    Simple enter = (Simple)SYM(lib, "fmi2EnterInitializationMode");
    Simple exit_init = (Simple)SYM(lib, "fmi2ExitInitializationMode");
    Simple terminate = (Simple)SYM(lib, "fmi2Terminate");
    Free free_instance = (Free)SYM(lib, "fmi2FreeInstance");
    GetReal get_real = (GetReal)SYM(lib, "fmi2GetReal");
    SetReal set_real = (SetReal)SYM(lib, "fmi2SetReal");
    DoStep do_step = (DoStep)SYM(lib, "fmi2DoStep");
    if (!instantiate || !setup || !enter || !exit_init || !terminate || !free_instance || !get_real || !set_real || !do_step) {
        printf("FAILED: a function is missing\n");
        return 2;
    }
    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    fmi2Component c = instantiate("harness", 1, argv[2], argv[3], &cb, 0, 0);
    if (!c) {
        printf("FAILED: fmi2Instantiate returned NULL\n");
        return 2;
    }
    unsigned vz = (unsigned)atoi(argv[4]), vf = (unsigned)atoi(argv[5]);
    int steps = atoi(argv[6]);
    fmi2ValueReference z[4] = {vz, vz + 1, vz + 2, vz + 3}, f[4] = {vf, vf + 1, vf + 2, vf + 3};
    double h = 1e-3, zs[4], fs[4] = {0}, sum = 0.0;
    CHECK(setup(c, 0, 0.0, 0.0, 0, 0.0));
    CHECK(enter(c));
    CHECK(exit_init(c));
    for (int k = 0; k < steps; k++) {
        double t = k * h;
        /* the expansion-joint step, reached by each axle group in turn */
        for (int i = 0; i < 4; i++) zs[i] = (t >= 0.1 + 0.15 * i) ? 0.03 : 0.0;
        CHECK(set_real(c, z, 4, zs));
        CHECK(do_step(c, t, h, 1));
        CHECK(get_real(c, f, 4, fs));
        sum += fs[0] + fs[1] + fs[2] + fs[3];
    }
    CHECK(terminate(c));
    free_instance(c);
    printf("forces %.17g %.17g %.17g %.17g\n", fs[0], fs[1], fs[2], fs[3]);
    printf("sum %.17g\n", sum);

    NewDiscreteStates new_discrete = (NewDiscreteStates)SYM(lib, "fmi2NewDiscreteStates");
    Simple enter_ct = (Simple)SYM(lib, "fmi2EnterContinuousTimeMode");
    SetTime set_time = (SetTime)SYM(lib, "fmi2SetTime");
    States get_states = (States)SYM(lib, "fmi2GetContinuousStates");
    States get_der = (States)SYM(lib, "fmi2GetDerivatives");
    SetStates set_states = (SetStates)SYM(lib, "fmi2SetContinuousStates");
    if (!new_discrete || !enter_ct || !set_time || !get_states || !get_der || !set_states) {
        printf("FAILED: a Model Exchange function is missing\n");
        return 2;
    }
    c = instantiate("harness-me", 0, argv[2], argv[3], &cb, 0, 0);
    if (!c) {
        printf("FAILED: fmi2Instantiate (Model Exchange) returned NULL\n");
        return 2;
    }
    fmi2EventInfo info;
    double x[20], dx[20], dt = 1e-4;
    sum = 0.0;
    CHECK(setup(c, 0, 0.0, 0.0, 0, 0.0));
    CHECK(enter(c));
    CHECK(exit_init(c));
    CHECK(new_discrete(c, &info));
    CHECK(enter_ct(c));
    CHECK(get_states(c, x, 20));
    for (int k = 0; k < 10 * steps; k++) {
        double t = k * dt;
        for (int i = 0; i < 4; i++) zs[i] = (t >= 0.1 + 0.15 * i) ? 0.03 : 0.0;
        CHECK(set_real(c, z, 4, zs));
        CHECK(get_der(c, dx, 20));
        for (int i = 0; i < 20; i++) x[i] += dt * dx[i];
        CHECK(set_time(c, t + dt));
        CHECK(set_states(c, x, 20));
        CHECK(get_real(c, f, 4, fs));
        sum += fs[0] + fs[1] + fs[2] + fs[3];
    }
    CHECK(terminate(c));
    free_instance(c);
    printf("me_forces %.17g %.17g %.17g %.17g\n", fs[0], fs[1], fs[2], fs[3]);
    printf("me_sum %.17g\n", sum);

    if (argc == 11) {
        c = instantiate("harness-bridge", 1, argv[7], argv[3], &cb, 0, 0);
        if (!c) {
            printf("FAILED: fmi2Instantiate (Bridge) returned NULL\n");
            return 2;
        }
        fmi2ValueReference fx[2] = {(unsigned)atoi(argv[8]), (unsigned)atoi(argv[9])}, w = (unsigned)atoi(argv[10]);
        double load[2], wv = 0.0;
        sum = 0.0;
        CHECK(setup(c, 0, 0.0, 0.0, 0, 0.0));
        CHECK(enter(c));
        CHECK(exit_init(c));
        for (int k = 0; k < steps; k++) {
            load[0] = 1e5;
            load[1] = 20.0 + 5.0 * k / steps; /* onto the span, to midspan */
            CHECK(set_real(c, fx, 2, load));
            CHECK(do_step(c, k * h, h, 1));
            CHECK(get_real(c, &w, 1, &wv));
            sum += wv;
        }
        CHECK(terminate(c));
        free_instance(c);
        printf("bridge_w %.17g\n", wv);
        printf("bridge_sum %.17g\n", sum);
    }
    UNLOAD(lib);
    return 0;
}
