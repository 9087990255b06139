/*
 * md_bench.c -- time MoorDyn_Step from a C host: N calls after WARMUP calls, clock_gettime.
 *
 * Usage: md_bench INPUT N [DT]
 * Prints "BENCH ndof n seconds_total us_per_call".
 */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "MoorDyn2.h"

int main(int argc, char** argv)
{
    double x[64] = {0}, xd[64] = {0}, f[64], t = 0.0, dt = 0.01, secs;
    unsigned int ndof = 0, npoints = 0, i, k = 0;
    long n, s;
    struct timespec a, b;
    MoorDyn sys;
    if (argc < 3) {
        fprintf(stderr, "usage: %s INPUT N [DT]\n", argv[0]);
        return 2;
    }
    n = atol(argv[2]);
    if (argc > 3) dt = atof(argv[3]);
    sys = MoorDyn_Create(argv[1]);
    if (!sys) return 3;
    MoorDyn_NCoupledDOF(sys, &ndof);
    if (ndof > 64) return 4;
    MoorDyn_GetNumberPoints(sys, &npoints);
    for (i = 1; i <= npoints; ++i) {
        int type;
        MoorDynPoint p = MoorDyn_GetPoint(sys, i);
        MoorDyn_GetPointType(p, &type);
        if (type == -1 && k + 3 <= ndof) { MoorDyn_GetPointPos(p, x + k); k += 3; }
    }
    if (MoorDyn_Init(sys, x, xd)) return 5;
    for (s = 0; s < 1000; ++s)
        if (MoorDyn_Step(sys, x, xd, f, &t, &dt)) return 5;
    clock_gettime(CLOCK_MONOTONIC, &a);
    for (s = 0; s < n; ++s)
        if (MoorDyn_Step(sys, x, xd, f, &t, &dt)) return 5;
    clock_gettime(CLOCK_MONOTONIC, &b);
    secs = (double)(b.tv_sec - a.tv_sec) + 1e-9 * (double)(b.tv_nsec - a.tv_nsec);
    printf("BENCH %u %ld %.6f %.4f\n", ndof, n, secs, 1e6 * secs / (double)n);
    MoorDyn_Close(sys);
    return 0;
}
