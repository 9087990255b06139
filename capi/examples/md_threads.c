/*
 * md_threads.c -- NTHREADS pthreads, each with its own MoorDyn system from the same input file,
 * stepping concurrently.  Thread j moves every coupled DOF by a constant velocity (j+1)*V.
 *
 * Usage: md_threads INPUT NTHREADS NSTEPS DT V
 * Prints "THREAD j rc T t FORCES f1 .. fn" per thread (rc = first failing code, 0 if none).
 */
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>

#include "MoorDyn2.h"

struct job {
    const char* path;
    int id, nsteps, rc;
    double dt, v, t, f[64];
    unsigned int ndof;
};

static void* run(void* arg)
{
    struct job* j = (struct job*)arg;
    double x[64] = {0}, xd[64] = {0};
    unsigned int npoints = 0, i, k = 0;
    int s;
    MoorDyn sys = MoorDyn_Create(j->path);
    if (!sys) { j->rc = -1000; return NULL; }
    if ((j->rc = MoorDyn_NCoupledDOF(sys, &j->ndof)) != 0 || j->ndof > 64) goto done;
    MoorDyn_GetNumberPoints(sys, &npoints);
    for (i = 1; i <= npoints; ++i) {
        int type;
        MoorDynPoint p = MoorDyn_GetPoint(sys, i);
        MoorDyn_GetPointType(p, &type);
        if (type == -1 && k + 3 <= j->ndof) { MoorDyn_GetPointPos(p, x + k); k += 3; }
    }
    for (i = 0; i < j->ndof; ++i) xd[i] = (j->id + 1) * j->v;
    if ((j->rc = MoorDyn_Init(sys, x, xd)) != 0) goto done;
    j->t = 0.0;
    for (s = 0; s < j->nsteps; ++s) {
        if ((j->rc = MoorDyn_Step(sys, x, xd, j->f, &j->t, &j->dt)) != 0) goto done;
        for (i = 0; i < j->ndof; ++i) x[i] += xd[i] * j->dt;
    }
done:
    {
        int rc = MoorDyn_Close(sys);
        if (!j->rc) j->rc = rc;
    }
    return NULL;
}

int main(int argc, char** argv)
{
    int n, i;
    unsigned int k;
    pthread_t th[16];
    struct job jobs[16];
    if (argc < 6) {
        fprintf(stderr, "usage: %s INPUT NTHREADS NSTEPS DT V\n", argv[0]);
        return 2;
    }
    n = atoi(argv[2]);
    if (n < 1 || n > 16) return 2;
    for (i = 0; i < n; ++i) {
        jobs[i].path = argv[1];
        jobs[i].id = i;
        jobs[i].nsteps = atoi(argv[3]);
        jobs[i].dt = atof(argv[4]);
        jobs[i].v = atof(argv[5]);
        jobs[i].rc = 0;
        jobs[i].ndof = 0;
        pthread_create(&th[i], NULL, run, &jobs[i]);
    }
    for (i = 0; i < n; ++i) pthread_join(th[i], NULL);
    for (i = 0; i < n; ++i) {
        printf("THREAD %d rc %d T %.9f FORCES", i, jobs[i].rc, jobs[i].t);
        for (k = 0; k < jobs[i].ndof; ++k) printf(" %.9e", jobs[i].f[k]);
        printf("\n");
    }
    return 0;
}
