/* A long run through libmoordyn.so.2 that reports its own resident memory (issue 17: bounded memory).
 *
 * usage: soak_host INPUT STEPS EVERY
 * Create, Init at the file's coupled positions (read back through MoorDyn_GetPointPos of the coupled
 * points), then STEPS steps of 0.05 s with the coupled points held; every EVERY steps prints
 * "RSS <step> <kB>" (from /proc/self/statm), and after Close "CLOSED <kB>".  Exit code 0 only if every
 * call succeeded. */
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "MoorDyn2.h"

static long rss_kb(void)
{
	long pages = 0, resident = 0;
	FILE *f = fopen("/proc/self/statm", "r");
	if (!f)
		return -1;
	if (fscanf(f, "%ld %ld", &pages, &resident) != 2)
		resident = -1;
	fclose(f);
	return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

int main(int argc, char **argv)
{
	if (argc != 4) {
		fprintf(stderr, "usage: %s INPUT STEPS EVERY\n", argv[0]);
		return 2;
	}
	long steps = atol(argv[2]), every = atol(argv[3]);
	MoorDyn system = MoorDyn_Create(argv[1]);
	if (!system)
		return 1;
	unsigned int n = 0, npoints = 0;
	if (MoorDyn_NCoupledDOF(system, &n) || MoorDyn_GetNumberPoints(system, &npoints))
		return 1;
	double *x = calloc(n + 1, sizeof(double)), *xd = calloc(n + 1, sizeof(double));
	double *f = calloc(n + 1, sizeof(double));
	unsigned int k = 0;
	for (unsigned int i = 1; i <= npoints && k + 3 <= n; i++) {
		MoorDynPoint point = MoorDyn_GetPoint(system, i);
		int type = 0;
		if (!point || MoorDyn_GetPointType(point, &type))
			return 1;
		if (type == -1 && MoorDyn_GetPointPos(point, x + k) == MOORDYN_SUCCESS)
			k += 3;
	}
	if (k != n || MoorDyn_Init(system, x, xd) != MOORDYN_SUCCESS)
		return 1;
	double t = 0.0, dt = 0.05;
	for (long s = 1; s <= steps; s++) {
		if (MoorDyn_Step(system, x, xd, f, &t, &dt) != MOORDYN_SUCCESS)
			return 1;
		if (s % every == 0)
			printf("RSS %ld %ld\n", s, rss_kb());
	}
	if (MoorDyn_Close(system) != MOORDYN_SUCCESS)
		return 1;
	printf("CLOSED %ld\n", rss_kb());
	free(x);
	free(xd);
	free(f);
	return 0;
}
