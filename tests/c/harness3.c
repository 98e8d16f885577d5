/* The FMI 3.0 twin of harness.c: the same runs through the fmi3 functions of the same library,
 * with the same output lines, so that its figures compare with harness.c's bit for bit.
 *
 * A minimal FMI 3.0 co-simulation master in C, for the same test on Linux (dlopen) and on
 * Windows (LoadLibrary, run under Wine): instantiate -> setup -> initialize -> N steps over a
 * 30 mm step in the road -> forces -> terminate -> free. Prints the final forces and the sum of
 * all forces seen, with 17 significant digits, and exits non-zero on any failed call. Then the
 * same as a Model Exchange instance, integrated by explicit Euler at 0.1 ms: `me_forces`,
 * `me_sum`.
 *
 * With BRIDGE_GUID VR_F1 VR_X1 VR_W1 after STEPS it also runs a Bridge instance of the same
 * library (picked by GUID) under a moving load: `bridge_w`, `bridge_sum`.
 *
 * usage: harness3 LIBRARY TOKEN RESOURCE_PATH VR_Z1 VR_F1 STEPS [BRIDGE_TOKEN VR_F1 VR_X1 VR_W1]
 * (HARNESS_KEEP_LIBRARY set: no dlclose at the end)
 * (z1..z4 and F1..F4 have consecutive value references) */
#include <stdbool.h>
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

typedef void *fmi3Instance;
typedef unsigned int fmi3ValueReference;
typedef int fmi3Status;
typedef void (*LogMessage)(void *, fmi3Status, const char *, const char *);

typedef fmi3Instance (*InstantiateCS)(const char *, const char *, const char *, bool, bool, bool, bool, const fmi3ValueReference *, size_t, void *, LogMessage, void *);
typedef fmi3Instance (*InstantiateME)(const char *, const char *, const char *, bool, bool, void *, LogMessage);
typedef fmi3Status (*EnterInit)(fmi3Instance, bool, double, double, bool, double);
typedef fmi3Status (*Simple)(fmi3Instance);
typedef void (*Free)(fmi3Instance);
typedef fmi3Status (*GetFloat64)(fmi3Instance, const fmi3ValueReference *, size_t, double *, size_t);
typedef fmi3Status (*SetFloat64)(fmi3Instance, const fmi3ValueReference *, size_t, const double *, size_t);
typedef fmi3Status (*DoStep)(fmi3Instance, double, double, bool, bool *, bool *, bool *, double *);
typedef fmi3Status (*UpdateDiscreteStates)(fmi3Instance, bool *, bool *, bool *, bool *, bool *, double *);
typedef fmi3Status (*SetTime)(fmi3Instance, double);
typedef fmi3Status (*States)(fmi3Instance, double *, size_t);
typedef fmi3Status (*SetStates)(fmi3Instance, const double *, size_t);

static void logger(void *env, fmi3Status status, const char *category, const char *message) {
    (void)env;
    printf("log %d %s: %s\n", status, category, message);
}

#define CHECK(call)                                                    \
    do {                                                               \
        fmi3Status s_ = (call);                                        \
        if (s_ != 0) {                                                 \
            printf("FAILED: %s returned %d\n", #call, s_);             \
            return 2;                                                  \
        }                                                              \
    } while (0)

int main(int argc, char **argv) {
    if (argc != 7 && argc != 11) {
        fprintf(stderr, "usage: %s LIBRARY TOKEN RESOURCE_PATH VR_Z1 VR_F1 STEPS [BRIDGE_TOKEN VR_F1 VR_X1 VR_W1]\n", argv[0]);
        return 1;
    }
    void *lib = LOAD(argv[1]);
    if (!lib) {
        printf("FAILED: cannot load %s\n", argv[1]);
        return 2;
    }
    InstantiateCS instantiate = (InstantiateCS)SYM(lib, "fmi3InstantiateCoSimulation");
    InstantiateME instantiate_me = (InstantiateME)SYM(lib, "fmi3InstantiateModelExchange");
    EnterInit enter = (EnterInit)SYM(lib, "fmi3EnterInitializationMode");
    Simple exit_init = (Simple)SYM(lib, "fmi3ExitInitializationMode");
    Simple terminate = (Simple)SYM(lib, "fmi3Terminate");
    Free free_instance = (Free)SYM(lib, "fmi3FreeInstance");
    GetFloat64 get_real = (GetFloat64)SYM(lib, "fmi3GetFloat64");
    SetFloat64 set_real = (SetFloat64)SYM(lib, "fmi3SetFloat64");
    DoStep do_step = (DoStep)SYM(lib, "fmi3DoStep");
    if (!instantiate || !instantiate_me || !enter || !exit_init || !terminate || !free_instance || !get_real || !set_real || !do_step) {
        printf("FAILED: a function is missing\n");
        return 2;
    }
    fmi3Instance c = instantiate("harness", argv[2], argv[3], false, false, false, false, NULL, 0, NULL, logger, NULL);
    if (!c) {
        printf("FAILED: fmi3InstantiateCoSimulation returned NULL\n");
        return 2;
    }
    bool event, stop, early;
    double last;
    unsigned vz = (unsigned)atoi(argv[4]), vf = (unsigned)atoi(argv[5]);
    int steps = atoi(argv[6]);
    fmi3ValueReference z[4] = {vz, vz + 1, vz + 2, vz + 3}, f[4] = {vf, vf + 1, vf + 2, vf + 3};
    double h = 1e-3, zs[4], fs[4] = {0}, sum = 0.0;
    CHECK(enter(c, false, 0.0, 0.0, false, 0.0));
    CHECK(exit_init(c));
    for (int k = 0; k < steps; k++) {
        double t = k * h;
        /* the expansion-joint step, reached by each axle group in turn */
        for (int i = 0; i < 4; i++) zs[i] = (t >= 0.1 + 0.15 * i) ? 0.03 : 0.0;
        CHECK(set_real(c, z, 4, zs, 4));
        CHECK(do_step(c, t, h, true, &event, &stop, &early, &last));
        if (event || stop || early || last != t + h) {
            printf("FAILED: fmi3DoStep's outputs %d %d %d %.17g at t = %.17g\n", event, stop, early, last, t);
            return 2;
        }
        CHECK(get_real(c, f, 4, fs, 4));
        sum += fs[0] + fs[1] + fs[2] + fs[3];
    }
    CHECK(terminate(c));
    free_instance(c);
    printf("forces %.17g %.17g %.17g %.17g\n", fs[0], fs[1], fs[2], fs[3]);
    printf("sum %.17g\n", sum);

    UpdateDiscreteStates new_discrete = (UpdateDiscreteStates)SYM(lib, "fmi3UpdateDiscreteStates");
    Simple enter_ct = (Simple)SYM(lib, "fmi3EnterContinuousTimeMode");
    SetTime set_time = (SetTime)SYM(lib, "fmi3SetTime");
    States get_states = (States)SYM(lib, "fmi3GetContinuousStates");
    States get_der = (States)SYM(lib, "fmi3GetContinuousStateDerivatives");
    SetStates set_states = (SetStates)SYM(lib, "fmi3SetContinuousStates");
    if (!new_discrete || !enter_ct || !set_time || !get_states || !get_der || !set_states) {
        printf("FAILED: a Model Exchange function is missing\n");
        return 2;
    }
    c = instantiate_me("harness-me", argv[2], argv[3], false, false, NULL, logger);
    if (!c) {
        printf("FAILED: fmi3InstantiateModelExchange returned NULL\n");
        return 2;
    }
    bool need, term, nominals, values, next_defined;
    double next, x[20], dx[20], dt = 1e-4;
    sum = 0.0;
    CHECK(enter(c, false, 0.0, 0.0, false, 0.0));
    CHECK(exit_init(c));
    CHECK(new_discrete(c, &need, &term, &nominals, &values, &next_defined, &next));
    CHECK(enter_ct(c));
    CHECK(get_states(c, x, 20));
    for (int k = 0; k < 10 * steps; k++) {
        double t = k * dt;
        for (int i = 0; i < 4; i++) zs[i] = (t >= 0.1 + 0.15 * i) ? 0.03 : 0.0;
        CHECK(set_real(c, z, 4, zs, 4));
        CHECK(get_der(c, dx, 20));
        for (int i = 0; i < 20; i++) x[i] += dt * dx[i];
        CHECK(set_time(c, t + dt));
        CHECK(set_states(c, x, 20));
        CHECK(get_real(c, f, 4, fs, 4));
        sum += fs[0] + fs[1] + fs[2] + fs[3];
    }
    CHECK(terminate(c));
    free_instance(c);
    printf("me_forces %.17g %.17g %.17g %.17g\n", fs[0], fs[1], fs[2], fs[3]);
    printf("me_sum %.17g\n", sum);

    if (argc == 11) {
        c = instantiate("harness-bridge", argv[7], argv[3], false, false, false, false, NULL, 0, NULL, logger, NULL);
        if (!c) {
            printf("FAILED: fmi3InstantiateCoSimulation (Bridge) returned NULL\n");
            return 2;
        }
        fmi3ValueReference fx[2] = {(unsigned)atoi(argv[8]), (unsigned)atoi(argv[9])}, w = (unsigned)atoi(argv[10]);
        double load[2], wv = 0.0;
        sum = 0.0;
        CHECK(enter(c, false, 0.0, 0.0, false, 0.0));
        CHECK(exit_init(c));
        for (int k = 0; k < steps; k++) {
            load[0] = 1e5;
            load[1] = 20.0 + 5.0 * k / steps; /* onto the span, to midspan */
            CHECK(set_real(c, fx, 2, load, 2));
            CHECK(do_step(c, k * h, h, true, &event, &stop, &early, &last));
            CHECK(get_real(c, &w, 1, &wv, 1));
            sum += wv;
        }
        CHECK(terminate(c));
        free_instance(c);
        printf("bridge_w %.17g\n", wv);
        printf("bridge_sum %.17g\n", sum);
    }
    /* HARNESS_KEEP_LIBRARY: leave it loaded, so that a leak check tells the library's one-time
     * tables (still reachable) from lost memory */
    if (!getenv("HARNESS_KEEP_LIBRARY")) UNLOAD(lib);
    return 0;
}
