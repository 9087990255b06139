/*
 * md_v1_host.c -- a host of the legacy (v1) MoorDyn API (MoorDyn.h): MoorDynInit, MoorDynStep,
 * GetFairTen, GetFASTtens, GetPointPos, GetPointForce, GetNodePos, MoorDynClose.
 *
 * Usage: md_v1_host INPUT [NSTEPS [DT]]
 * First prints the no-instance quirks ("QUIRK name value"), then reads the coupled point
 * positions with the v2 API, runs MoorDynInit + NSTEPS MoorDynStep calls with the coupled
 * points held still, and prints "V1 ..." result lines.  Exit status 0 unless a call fails.
 */
#include <stdio.h>
#include <stdlib.h>

#include "MoorDyn.h"

int main(int argc, char** argv)
{
    double pos[3], t = 0.0, dt = 0.1, *x, *xd, *f;
    float fh[64], fv[64], ah[64], av[64];
    unsigned int ndof = 0, npoints = 0, nlines = 0, i, k = 0;
    int nsteps = 5, n, rc, s;
    MoorDyn sys;

    if (argc < 2) {
        fprintf(stderr, "usage: %s INPUT [NSTEPS [DT]]\n", argv[0]);
        return 2;
    }
    if (argc > 2) nsteps = atoi(argv[2]);
    if (argc > 3) dt = atof(argv[3]);

    /* behaviour without an instance */
    n = 1;
    printf("QUIRK GetFairTen0 %g\n", GetFairTen(0));
    printf("QUIRK GetFairTen1 %g\n", GetFairTen(1));
    printf("QUIRK MoorDynClose %d\n", MoorDynClose());
    printf("QUIRK externalWaveKinInit %d\n", externalWaveKinInit());
    printf("QUIRK GetFASTtens %d\n", GetFASTtens(&n, fh, fv, ah, av));
    printf("QUIRK GetPointPos %d\n", GetPointPos(1, pos));
    printf("QUIRK GetPointForce %d\n", GetPointForce(1, pos));
    printf("QUIRK GetNodePos %d\n", GetNodePos(1, 0, pos));
    printf("QUIRK MoorDynStep %d\n", MoorDynStep(pos, pos, pos, &t, &dt));
    printf("QUIRK MoorDynInitMissing %d\n", MoorDynInit(pos, pos, "no/such/file.txt"));
    AllOutput(0.0, 0.1);
    SetDisableConsole(1);

    /* coupled positions from the v2 API */
    sys = MoorDyn_Create(argv[1]);
    if (!sys) return 3;
    MoorDyn_NCoupledDOF(sys, &ndof);
    MoorDyn_GetNumberPoints(sys, &npoints);
    MoorDyn_GetNumberLines(sys, &nlines);
    x = calloc(ndof + 1, sizeof(double));
    xd = calloc(ndof + 1, sizeof(double));
    f = calloc(ndof + 1, sizeof(double));
    for (i = 1; i <= npoints; ++i) {
        int type;
        MoorDynPoint p = MoorDyn_GetPoint(sys, i);
        MoorDyn_GetPointType(p, &type);
        if (type == -1 && k + 3 <= ndof) {
            MoorDyn_GetPointPos(p, x + k);
            k += 3;
        }
    }
    MoorDyn_Close(sys);
    if (k != ndof || nlines > 64) return 4;

    rc = MoorDynInit(x, xd, argv[1]);
    printf("V1 MoorDynInit %d\n", rc);
    if (rc) return 5;
    t = 0.0;
    for (s = 0; s < nsteps; ++s) {
        rc = MoorDynStep(x, xd, f, &t, &dt);
        if (rc) { printf("V1 MoorDynStep %d\n", rc); return 5; }
    }
    printf("V1 T %.9f\n", t);
    for (i = 1; i <= nlines; ++i)
        printf("V1 GetFairTen %u %.9e\n", i, GetFairTen((int)i));
    printf("V1 GetFairTenBad %g\n", GetFairTen((int)nlines + 1) == -1.0 ? -1.0 : 0.0);
    n = (int)nlines;
    printf("V1 GetFASTtens %d\n", GetFASTtens(&n, fh, fv, ah, av));
    for (i = 0; i < nlines; ++i)
        printf("V1 FASTTENS %u %.6e %.6e %.6e %.6e\n", i + 1, fh[i], fv[i], ah[i], av[i]);
    n = (int)nlines + 1;
    printf("V1 GetFASTtensTooMany %d\n", GetFASTtens(&n, fh, fv, ah, av));
    rc = GetPointPos((int)npoints, pos);
    printf("V1 GetPointPos %d %.9e %.9e %.9e\n", rc, pos[0], pos[1], pos[2]);
    printf("V1 GetPointPosBad %d\n", GetPointPos(0, pos));
    rc = GetPointForce((int)npoints, pos);
    printf("V1 GetPointForce %d %.6e %.6e %.6e\n", rc, pos[0], pos[1], pos[2]);
    rc = GetNodePos(1, 0, pos);
    printf("V1 GetNodePos %d %.9e %.9e %.9e\n", rc, pos[0], pos[1], pos[2]);
    printf("V1 GetNodePosBadLine %d\n", GetNodePos(0, 0, pos));
    printf("V1 GetNodePosBadNode %d\n", GetNodePos(1, 100000, pos));
    AllOutput(t, dt);
    printf("V1 MoorDynClose %d\n", MoorDynClose());
    printf("V1 MoorDynCloseAgain %d\n", MoorDynClose());
    printf("V1 GetFairTenClosed %g\n", GetFairTen(1));
    free(x); free(xd); free(f);
    return 0;
}
