/*
 * fmu_host.c -- a small FMI 2.0 / 3.0 Co-Simulation host for the FMU tests and the overhead
 * benchmark.  dlopen()s the binary (RTLD_LOCAL, like most hosts), no Python in the process: the
 * FMU starts its own interpreter.
 *
 *   fmu_host VERSION LIBRARY RESOURCES TOKEN [options]
 *     VERSION     2 or 3
 *     RESOURCES   FMI 2: file URI of resources/; FMI 3: native path
 *     -x VR=X0    a surge input: position VR follows X0 + A sin(w t) (repeatable)
 *     -v VR       its velocity A w cos(w t) (same order as -x)
 *     -o VR       an output to print (repeatable)
 *     -n N -h H   N steps of size H from t = 0 (default 10, 0.1)
 *     -s K        state test: save the state after step K, run to N, restore, run again, and
 *                 check bit-identical outputs; then serialize it, deserialize into a second
 *                 instance and check again.  Prints STATE_OK.
 *     -i M        run M instances interleaved with the same inputs; prints INSTANCES_OK if all
 *                 agree bit for bit.
 *     -b          benchmark: time N steps of SetReal + DoStep + GetReal, print US_PER_STEP.
 *   Output: "OUT t y..." after initialisation and every step (%.17g), "LOG status category: msg"
 *   for every log message, "FAIL ..." and exit 1 on an unexpected status.
 */
#define _POSIX_C_SOURCE 200809L
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fmi2FunctionTypes.h"
#include "fmi3FunctionTypes.h"

#define MAXV 64
#define MAXI 8
#define AMP 2.0
#define PERIOD 5.0

static int version;
static void *lib;

static void *sym(const char *name)
{
    void *p = dlsym(lib, name);
    if (!p) {
        printf("FAIL missing symbol %s\n", name);
        exit(1);
    }
    return p;
}

static void log2cb(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...)
{
    va_list ap;
    (void)env; (void)name;
    printf("LOG %d %s: ", (int)status, category);
    va_start(ap, message);
    vprintf(message, ap);
    va_end(ap);
    printf("\n");
}

static void log3cb(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category, fmi3String message)
{
    (void)env;
    printf("LOG %d %s: %s\n", (int)status, category, message);
}

static fmi2CallbackFunctions callbacks2 = {log2cb, calloc, free, NULL, NULL};

/* ---- a version-neutral view of the functions used ---- */
static void *instantiate(const char *name, const char *resources, const char *token)
{
    if (version == 2) {
        fmi2InstantiateTYPE *f = (fmi2InstantiateTYPE *)sym("fmi2Instantiate");
        return f(name, fmi2CoSimulation, token, resources, &callbacks2, fmi2False, fmi2False);
    } else {
        fmi3InstantiateCoSimulationTYPE *f = (fmi3InstantiateCoSimulationTYPE *)sym("fmi3InstantiateCoSimulation");
        return f(name, token, resources, fmi3False, fmi3False, fmi3False, fmi3False, NULL, 0, NULL, log3cb, NULL);
    }
}

static int initialize(void *c)
{
    int st;
    if (version == 2) {
        st = ((fmi2SetupExperimentTYPE *)sym("fmi2SetupExperiment"))(c, fmi2False, 0.0, 0.0, fmi2False, 0.0);
        if (st == 0)
            st = ((fmi2EnterInitializationModeTYPE *)sym("fmi2EnterInitializationMode"))(c);
        return st;
    }
    return ((fmi3EnterInitializationModeTYPE *)sym("fmi3EnterInitializationMode"))(c, fmi3False, 0.0, 0.0,
                                                                                  fmi3False, 0.0);
}

static int exit_init(void *c)
{
    if (version == 2)
        return ((fmi2ExitInitializationModeTYPE *)sym("fmi2ExitInitializationMode"))(c);
    return ((fmi3ExitInitializationModeTYPE *)sym("fmi3ExitInitializationMode"))(c);
}

static fmi2SetRealTYPE *set2;
static fmi2GetRealTYPE *get2;
static fmi2DoStepTYPE *step2;
static fmi3SetFloat64TYPE *set3;
static fmi3GetFloat64TYPE *get3;
static fmi3DoStepTYPE *step3;

static int set_real(void *c, const unsigned *vr, size_t n, const double *v)
{
    return version == 2 ? set2(c, vr, n, v) : set3(c, vr, n, v, n);
}

static int get_real(void *c, const unsigned *vr, size_t n, double *v)
{
    return version == 2 ? get2(c, vr, n, v) : get3(c, vr, n, v, n);
}

static int do_step(void *c, double t, double h)
{
    if (version == 2)
        return step2(c, t, h, fmi2True);
    {
        fmi3Boolean ev, term, early;
        fmi3Float64 last;
        return step3(c, t, h, fmi3True, &ev, &term, &early, &last);
    }
}

static int get_state(void *c, void **s)
{
    if (version == 2)
        return ((fmi2GetFMUstateTYPE *)sym("fmi2GetFMUstate"))(c, s);
    return ((fmi3GetFMUStateTYPE *)sym("fmi3GetFMUState"))(c, s);
}

static int set_state(void *c, void *s)
{
    if (version == 2)
        return ((fmi2SetFMUstateTYPE *)sym("fmi2SetFMUstate"))(c, s);
    return ((fmi3SetFMUStateTYPE *)sym("fmi3SetFMUState"))(c, s);
}

static int free_state(void *c, void **s)
{
    if (version == 2)
        return ((fmi2FreeFMUstateTYPE *)sym("fmi2FreeFMUstate"))(c, s);
    return ((fmi3FreeFMUStateTYPE *)sym("fmi3FreeFMUState"))(c, s);
}

static int serialize(void *c, void *s, char **data, size_t *size)
{
    int st;
    if (version == 2) {
        st = ((fmi2SerializedFMUstateSizeTYPE *)sym("fmi2SerializedFMUstateSize"))(c, s, size);
        if (st)
            return st;
        *data = malloc(*size);
        return ((fmi2SerializeFMUstateTYPE *)sym("fmi2SerializeFMUstate"))(c, s, *data, *size);
    }
    st = ((fmi3SerializedFMUStateSizeTYPE *)sym("fmi3SerializedFMUStateSize"))(c, s, size);
    if (st)
        return st;
    *data = malloc(*size);
    return ((fmi3SerializeFMUStateTYPE *)sym("fmi3SerializeFMUState"))(c, s, (fmi3Byte *)*data, *size);
}

static int deserialize(void *c, const char *data, size_t size, void **s)
{
    if (version == 2)
        return ((fmi2DeSerializeFMUstateTYPE *)sym("fmi2DeSerializeFMUstate"))(c, data, size, s);
    return ((fmi3DeserializeFMUStateTYPE *)sym("fmi3DeserializeFMUState"))(c, (const fmi3Byte *)data, size, s);
}

static void free_instance(void *c)
{
    if (version == 2)
        ((fmi2FreeInstanceTYPE *)sym("fmi2FreeInstance"))(c);
    else
        ((fmi3FreeInstanceTYPE *)sym("fmi3FreeInstance"))(c);
}

/* ---- the scenario ---- */
static unsigned xvr[MAXV], vvr[MAXV], ovr[MAXV];
static double x0v[MAXV];
static size_t nx, nv, no;

#define CHECK(expr)                                                            \
    do {                                                                       \
        int st_ = (expr);                                                      \
        if (st_ != 0) {                                                        \
            printf("FAIL %s returned %d (line %d)\n", #expr, st_, __LINE__);   \
            exit(1);                                                           \
        }                                                                      \
    } while (0)

static void inputs_at(double t, unsigned *vr, double *val, size_t *n)
{
    double w = 2.0 * 3.14159265358979323846 / PERIOD;
    size_t i, k = 0;
    for (i = 0; i < nx; ++i) {
        vr[k] = xvr[i];
        val[k++] = x0v[i] + AMP * sin(w * t);
    }
    for (i = 0; i < nv; ++i) {
        vr[k] = vvr[i];
        val[k++] = AMP * w * cos(w * t);
    }
    *n = k;
}

static void *start(const char *name, const char *resources, const char *token)
{
    unsigned vr[2 * MAXV];
    double val[2 * MAXV];
    size_t n;
    void *c = instantiate(name, resources, token);
    if (!c) {
        printf("FAIL instantiate returned NULL\n");
        exit(1);
    }
    CHECK(initialize(c));
    inputs_at(0.0, vr, val, &n);
    CHECK(set_real(c, vr, n, val));
    CHECK(exit_init(c));
    return c;
}

/* steps k0..k1-1 of size h; outputs after each step go to out[(k - k0) * no ...] when out != NULL */
static void run(void *c, int k0, int k1, double h, double *out, int print)
{
    unsigned vr[2 * MAXV];
    double val[2 * MAXV], y[MAXV];
    size_t n, j;
    int k;
    for (k = k0; k < k1; ++k) {
        double t = k * h;
        inputs_at(t, vr, val, &n);
        CHECK(set_real(c, vr, n, val));
        CHECK(do_step(c, t, h));
        CHECK(get_real(c, ovr, no, y));
        if (out)
            memcpy(out + (size_t)(k - k0) * no, y, no * sizeof(double));
        if (print) {
            printf("OUT %.17g", (k + 1) * h);
            for (j = 0; j < no; ++j)
                printf(" %.17g", y[j]);
            printf("\n");
        }
    }
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int main(int argc, char **argv)
{
    const char *resources, *token;
    int nsteps = 10, state_k = -1, ninst = 0, bench = 0, i;
    double h = 0.1;
    void *c;
    if (argc < 5) {
        fprintf(stderr, "usage: %s VERSION LIBRARY RESOURCES TOKEN [options]\n", argv[0]);
        return 2;
    }
    setvbuf(stdout, NULL, _IOLBF, 0);
    version = atoi(argv[1]);
    lib = dlopen(argv[2], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        printf("FAIL dlopen: %s\n", dlerror());
        return 1;
    }
    resources = argv[3];
    token = argv[4];
    for (i = 5; i < argc; ++i) {
        if (!strcmp(argv[i], "-x") && i + 1 < argc) {
            char *eq = strchr(argv[++i], '=');
            xvr[nx] = (unsigned)atoi(argv[i]);
            x0v[nx++] = eq ? atof(eq + 1) : 0.0;
        } else if (!strcmp(argv[i], "-v") && i + 1 < argc) {
            vvr[nv++] = (unsigned)atoi(argv[++i]);
        } else if (!strcmp(argv[i], "-o") && i + 1 < argc) {
            ovr[no++] = (unsigned)atoi(argv[++i]);
        } else if (!strcmp(argv[i], "-n") && i + 1 < argc) {
            nsteps = atoi(argv[++i]);
        } else if (!strcmp(argv[i], "-h") && i + 1 < argc) {
            h = atof(argv[++i]);
        } else if (!strcmp(argv[i], "-s") && i + 1 < argc) {
            state_k = atoi(argv[++i]);
        } else if (!strcmp(argv[i], "-i") && i + 1 < argc) {
            ninst = atoi(argv[++i]);
        } else if (!strcmp(argv[i], "-b")) {
            bench = 1;
        } else {
            fprintf(stderr, "bad option %s\n", argv[i]);
            return 2;
        }
    }
    if (version == 2) {
        set2 = (fmi2SetRealTYPE *)sym("fmi2SetReal");
        get2 = (fmi2GetRealTYPE *)sym("fmi2GetReal");
        step2 = (fmi2DoStepTYPE *)sym("fmi2DoStep");
    } else {
        set3 = (fmi3SetFloat64TYPE *)sym("fmi3SetFloat64");
        get3 = (fmi3GetFloat64TYPE *)sym("fmi3GetFloat64");
        step3 = (fmi3DoStepTYPE *)sym("fmi3DoStep");
    }

    if (ninst > 0) {                       /* several instances, interleaved */
        void *cs[MAXI];
        double y[MAXI][MAXV];
        int k, m;
        size_t j;
        if (ninst > MAXI)
            ninst = MAXI;
        for (m = 0; m < ninst; ++m) {
            char name[32];
            snprintf(name, sizeof name, "inst%d", m);
            cs[m] = start(name, resources, token);
        }
        for (k = 0; k < nsteps; ++k) {
            for (m = 0; m < ninst; ++m)
                run(cs[m], k, k + 1, h, y[m], 0);
            for (m = 1; m < ninst; ++m)
                for (j = 0; j < no; ++j)
                    if (memcmp(&y[m][j], &y[0][j], sizeof(double))) {
                        printf("FAIL instance %d differs at step %d\n", m, k);
                        return 1;
                    }
        }
        for (m = 0; m < ninst; ++m)
            free_instance(cs[m]);
        printf("INSTANCES_OK %d\n", ninst);
        return 0;
    }

    c = start("host", resources, token);
    if (bench) {
        double t0, t1;
        run(c, 0, 1000 < nsteps ? 1000 : nsteps, h, NULL, 0);   /* warm up */
        t0 = now();
        run(c, 0, nsteps, h, NULL, 0);
        t1 = now();
        printf("US_PER_STEP %.6f\n", 1e6 * (t1 - t0) / nsteps);
        free_instance(c);
        return 0;
    }
    if (state_k >= 0) {
        void *s = NULL, *s2 = NULL, *c2;
        int m = nsteps - state_k;
        double *a = calloc((size_t)m * no + 1, sizeof(double));
        double *b = calloc((size_t)m * no + 1, sizeof(double));
        double *d = calloc((size_t)m * no + 1, sizeof(double));
        char *blob = NULL;
        size_t size = 0;
        run(c, 0, state_k, h, NULL, 0);
        CHECK(get_state(c, &s));
        run(c, state_k, nsteps, h, a, 0);
        CHECK(set_state(c, s));
        run(c, state_k, nsteps, h, b, 0);
        if (memcmp(a, b, (size_t)m * no * sizeof(double))) {
            printf("FAIL restored run differs\n");
            return 1;
        }
        CHECK(serialize(c, s, &blob, &size));
        CHECK(free_state(c, &s));
        if (s != NULL) {
            printf("FAIL FreeFMUstate did not clear the pointer\n");
            return 1;
        }
        c2 = start("second", resources, token);
        CHECK(deserialize(c2, blob, size, &s2));
        CHECK(set_state(c2, s2));
        run(c2, state_k, nsteps, h, d, 0);
        if (memcmp(a, d, (size_t)m * no * sizeof(double))) {
            printf("FAIL deserialized run differs\n");
            return 1;
        }
        CHECK(free_state(c2, &s2));
        free_instance(c2);
        free_instance(c);
        free(blob); free(a); free(b); free(d);
        printf("STATE_OK %zu bytes\n", size);
        return 0;
    }
    {
        double y[MAXV];
        size_t j;
        CHECK(get_real(c, ovr, no, y));
        printf("OUT 0");
        for (j = 0; j < no; ++j)
            printf(" %.17g", y[j]);
        printf("\n");
    }
    run(c, 0, nsteps, h, NULL, 1);
    if (version == 2)
        CHECK(((fmi2TerminateTYPE *)sym("fmi2Terminate"))(c));
    else
        CHECK(((fmi3TerminateTYPE *)sym("fmi3Terminate"))(c));
    free_instance(c);
    printf("DONE\n");
    return 0;
}
