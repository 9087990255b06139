/*
 * md_host.c -- a plain C host driving a MoorDyn system through the v2 C API.
 *
 * Compiles unchanged against pymoorfem's libmoordyn.so.2 and against MoorDyn's own library
 * (with pymoorfem's headers, which are ABI-exact):
 *
 *     cc -std=c99 -I<include> md_host.c -L<lib> -lmoordyn -Wl,-rpath,<lib> -lm -o md_host
 *
 * Usage: md_host INPUT [TMAX [DT [AMP [PERIOD [EVERY [RAMP]]]]]]
 *   Every coupled point (and the x of every coupled body) oscillates in surge,
 *   x(t) = x0 + r(t) AMP sin(2 pi t / PERIOD), starting from the positions in the input file,
 *   with the amplitude ramped linearly over RAMP periods, r(t) = min(t / (RAMP PERIOD), 1)
 *   (RAMP = 0, the default: no ramp; xd is the exact derivative).
 *   The host relies on MoorDyn_Step advancing t, as MoorDyn's own examples do.
 * Prints "STATIC FairTen1 .. FairTenN" right after MoorDyn_Init, "ROW t FairTen1 .. FairTenN"
 * and "FNORM t |f[0:3]| |f[3:6]| .." (the coupling force per 3-DOF group) every EVERY steps,
 * "WALL seconds" (the time-stepping loop, clock_gettime), then "FASTTENS i FairH FairV AnchH
 * AnchV" per line, "FORCES f1 .. fn" and "STEPS n T t".  (MoorDyn itself prints progress to
 * stdout without newlines, so readers should look for the tags anywhere in a line.)
 * Exit status: 0 on success, 2 bad usage, 3 Create failed, 4 bad coupling layout, 5 API error.
 */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "MoorDyn2.h"

#define CHECK(call)                                                              \
    do {                                                                         \
        int rc_ = (call);                                                        \
        if (rc_ != MOORDYN_SUCCESS) {                                            \
            fprintf(stderr, "md_host: %s returned %d\n", #call, rc_);            \
            return 5;                                                            \
        }                                                                        \
    } while (0)

static const double PI = 3.14159265358979323846;

/* Prescribed motion: the DOFs flagged in surge[] oscillate, the others stay at x0. */
static void motion(double t, double amp, double period, double ramp, unsigned int ndof,
                   const int* surge, const double* x0, double* x, double* xd)
{
    double w = 2.0 * PI / period, r = 1.0, dr = 0.0;
    unsigned int i;
    if (ramp > 0.0 && t < ramp * period) {
        r = t / (ramp * period);
        dr = 1.0 / (ramp * period);
    }
    for (i = 0; i < ndof; ++i) {
        x[i] = x0[i] + (surge[i] ? r * amp * sin(w * t) : 0.0);
        xd[i] = surge[i] ? amp * (dr * sin(w * t) + r * w * cos(w * t)) : 0.0;
    }
}

int main(int argc, char** argv)
{
    double tmax = 1.0, dt = 0.1, amp = 1.0, period = 10.0, ramp = 0.0;
    long every = 1, step = 0, maxsteps;
    unsigned int ndof = 0, npoints = 0, nbodies = 0, nlines = 0, i, k;
    double *x0, *x, *xd, *f, t = 0.0;
    int* surge;
    struct timespec wall0, wall1;
    MoorDyn sys;

    if (argc < 2) {
        fprintf(stderr, "usage: %s INPUT [TMAX [DT [AMP [PERIOD [EVERY [RAMP]]]]]]\n", argv[0]);
        return 2;
    }
    if (argc > 2) tmax = atof(argv[2]);
    if (argc > 3) dt = atof(argv[3]);
    if (argc > 4) amp = atof(argv[4]);
    if (argc > 5) period = atof(argv[5]);
    if (argc > 6) every = atol(argv[6]);
    if (argc > 7) ramp = atof(argv[7]);
    if (dt <= 0.0 || period <= 0.0 || every < 1 || ramp < 0.0) {
        fprintf(stderr, "md_host: DT, PERIOD and EVERY must be positive, RAMP not negative\n");
        return 2;
    }

    sys = MoorDyn_Create(argv[1]);
    if (!sys) {
        fprintf(stderr, "md_host: MoorDyn_Create(%s) failed\n", argv[1]);
        return 3;
    }
    CHECK(MoorDyn_NCoupledDOF(sys, &ndof));
    CHECK(MoorDyn_GetNumberBodies(sys, &nbodies));
    CHECK(MoorDyn_GetNumberPoints(sys, &npoints));
    CHECK(MoorDyn_GetNumberLines(sys, &nlines));
    x0 = calloc(ndof + 1, sizeof(double));
    x = calloc(ndof + 1, sizeof(double));
    xd = calloc(ndof + 1, sizeof(double));
    f = calloc(ndof + 1, sizeof(double));
    surge = calloc(ndof + 1, sizeof(int));

    /* initial coupled state: coupled bodies first (6 each), then coupled points (3 each) */
    k = 0;
    for (i = 1; i <= nbodies; ++i) {
        MoorDynBody b = MoorDyn_GetBody(sys, i);
        int type;
        double r[6], rd[6];
        CHECK(MoorDyn_GetBodyType(b, &type));
        if (type != -1)
            continue;
        CHECK(MoorDyn_GetBodyState(b, r, rd));
        if (k + 6 > ndof) { k += 6; break; }
        for (int j = 0; j < 6; ++j) x0[k + j] = r[j];
        surge[k] = 1;
        k += 6;
    }
    for (i = 1; i <= npoints; ++i) {
        MoorDynPoint p = MoorDyn_GetPoint(sys, i);
        int type;
        if (!p) {
            fprintf(stderr, "md_host: MoorDyn_GetPoint(%u) returned NULL\n", i);
            return 5;
        }
        CHECK(MoorDyn_GetPointType(p, &type));
        if (type != -1)
            continue;
        if (k + 3 > ndof) { k += 3; break; }
        CHECK(MoorDyn_GetPointPos(p, x0 + k));
        surge[k] = 1;
        k += 3;
    }
    if (k != ndof) {
        fprintf(stderr, "md_host: %u coupled DOFs but found %u from bodies and points\n", ndof, k);
        return 4;
    }
    printf("NDOF %u lines %u points %u bodies %u\n", ndof, nlines, npoints, nbodies);
    motion(0.0, amp, period, ramp, ndof, surge, x0, x, xd);
    CHECK(MoorDyn_Init(sys, x, xd));
    printf("STATIC");
    for (i = 1; i <= nlines; ++i) {
        double ten;
        CHECK(MoorDyn_GetLineFairTen(MoorDyn_GetLine(sys, i), &ten));
        printf(" %.9e", ten);
    }
    printf("\n");

    printf("# t");
    for (i = 1; i <= nlines; ++i) printf(" FairTen%u", i);
    printf("\n");
    maxsteps = (long)(tmax / dt) + 10;
    clock_gettime(CLOCK_MONOTONIC, &wall0);
    while (t < tmax - 1e-9 * dt && step < maxsteps) {
        double tin = t;
        motion(t, amp, period, ramp, ndof, surge, x0, x, xd);
        CHECK(MoorDyn_Step(sys, x, xd, f, &t, &dt));
        if (!(t > tin)) {
            fprintf(stderr, "md_host: MoorDyn_Step did not advance t (%g -> %g)\n", tin, t);
            return 5;
        }
        ++step;
        if (step % every == 0) {
            printf("ROW %.6f", t);
            for (i = 1; i <= nlines; ++i) {
                double ten;
                CHECK(MoorDyn_GetLineFairTen(MoorDyn_GetLine(sys, i), &ten));
                printf(" %.9e", ten);
            }
            printf("\nFNORM %.6f", t);
            for (i = 0; i + 3 <= ndof; i += 3)
                printf(" %.9e", sqrt(f[i] * f[i] + f[i + 1] * f[i + 1] + f[i + 2] * f[i + 2]));
            printf("\n");
        }
    }
    clock_gettime(CLOCK_MONOTONIC, &wall1);
    printf("WALL %.6f\n", (double)(wall1.tv_sec - wall0.tv_sec)
                              + 1e-9 * (double)(wall1.tv_nsec - wall0.tv_nsec));
    {
        int n = (int)nlines;
        float *fh = calloc(nlines + 1, sizeof(float)), *fv = calloc(nlines + 1, sizeof(float));
        float *ah = calloc(nlines + 1, sizeof(float)), *av = calloc(nlines + 1, sizeof(float));
        CHECK(MoorDyn_GetFASTtens(sys, &n, fh, fv, ah, av));
        for (i = 0; i < nlines; ++i)
            printf("FASTTENS %u %.6e %.6e %.6e %.6e\n", i + 1, fh[i], fv[i], ah[i], av[i]);
        free(fh); free(fv); free(ah); free(av);
    }
    printf("FORCES");
    for (i = 0; i < ndof; ++i) printf(" %.9e", f[i]);
    printf("\nSTEPS %ld T %.9f\n", step, t);
    CHECK(MoorDyn_Close(sys));
    free(x0); free(x); free(xd); free(f); free(surge);
    return 0;
}
