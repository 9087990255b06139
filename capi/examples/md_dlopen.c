/*
 * md_dlopen.c -- load a MoorDyn library at run time with dlopen(RTLD_NOW | RTLD_LOCAL), run a
 * few steps, dlclose it, and repeat (hosts such as FMU importers do this).
 *
 * Usage: md_dlopen LIBRARY INPUT ROUNDS NSTEPS DT
 * Prints "ROUND r rc T t FAIRTEN ten1 .. tenN" per round.
 */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>

#include "MoorDyn2.h"

typedef MoorDyn (*create_t)(const char*);
typedef int (*sysuint_t)(MoorDyn, unsigned int*);
typedef MoorDynPoint (*getpoint_t)(MoorDyn, unsigned int);
typedef MoorDynLine (*getline_t)(MoorDyn, unsigned int);
typedef int (*pointint_t)(MoorDynPoint, int*);
typedef int (*pointvec_t)(MoorDynPoint, double*);
typedef int (*init_t)(MoorDyn, const double*, const double*);
typedef int (*step_t)(MoorDyn, const double*, const double*, double*, double*, double*);
typedef int (*close_t)(MoorDyn);
typedef int (*fairten_t)(MoorDynLine, double*);

#define SYM(var, type, name)                                                   \
    type var = (type)dlsym(lib, name);                                         \
    if (!var) { fprintf(stderr, "missing symbol %s\n", name); return 4; }

static int round_trip(const char* libpath, const char* input, int r, int nsteps, double dt)
{
    double x[64] = {0}, xd[64] = {0}, f[64], t = 0.0, ten;
    unsigned int ndof = 0, npoints = 0, nlines = 0, i, k = 0;
    int rc = 0, s;
    void* lib = dlopen(libpath, RTLD_NOW | RTLD_LOCAL);
    if (!lib) { fprintf(stderr, "dlopen: %s\n", dlerror()); return 3; }
    {
        SYM(create, create_t, "MoorDyn_Create");
        SYM(ncdof, sysuint_t, "MoorDyn_NCoupledDOF");
        SYM(npts, sysuint_t, "MoorDyn_GetNumberPoints");
        SYM(nlns, sysuint_t, "MoorDyn_GetNumberLines");
        SYM(getpoint, getpoint_t, "MoorDyn_GetPoint");
        SYM(getline, getline_t, "MoorDyn_GetLine");
        SYM(ptype, pointint_t, "MoorDyn_GetPointType");
        SYM(ppos, pointvec_t, "MoorDyn_GetPointPos");
        SYM(init, init_t, "MoorDyn_Init");
        SYM(step, step_t, "MoorDyn_Step");
        SYM(closef, close_t, "MoorDyn_Close");
        SYM(fairten, fairten_t, "MoorDyn_GetLineFairTen");
        MoorDyn sys = create(input);
        if (!sys) { printf("ROUND %d rc -1000\n", r); dlclose(lib); return 0; }
        ncdof(sys, &ndof);
        npts(sys, &npoints);
        nlns(sys, &nlines);
        for (i = 1; i <= npoints && ndof <= 64; ++i) {
            int type;
            MoorDynPoint p = getpoint(sys, i);
            ptype(p, &type);
            if (type == -1 && k + 3 <= ndof) { ppos(p, x + k); k += 3; }
        }
        rc = init(sys, x, xd);
        for (s = 0; s < nsteps && !rc; ++s) {
            x[0] += 0.01;      /* a small surge ramp of the first coupled DOF */
            xd[0] = 0.01 / dt;
            rc = step(sys, x, xd, f, &t, &dt);
        }
        printf("ROUND %d rc %d T %.9f FAIRTEN", r, rc, t);
        for (i = 1; i <= nlines; ++i) {
            fairten(getline(sys, i), &ten);
            printf(" %.9e", ten);
        }
        printf("\n");
        fflush(stdout);
        closef(sys);
    }
    dlclose(lib);
    return 0;
}

int main(int argc, char** argv)
{
    int r, rounds, rc;
    if (argc < 6) {
        fprintf(stderr, "usage: %s LIBRARY INPUT ROUNDS NSTEPS DT\n", argv[0]);
        return 2;
    }
    rounds = atoi(argv[3]);
    for (r = 0; r < rounds; ++r)
        if ((rc = round_trip(argv[1], argv[2], r, atoi(argv[4]), atof(argv[5]))) != 0)
            return rc;
    return 0;
}
