/*
 * macros_host.c -- a host that uses the macros, types and constants of MoorDyn's public headers
 * (MoorDynAPI.h, Config.h, MoorDyn2.h and the per-object headers) the way MoorDyn's own test
 * programs do, compiled as C and as C++ by test_host_macros.py.  It prints one "KEY value" line
 * per item; the test checks each against MoorDyn's meaning.  Nothing here calls the library.
 */
#include <stdio.h>
#include <string.h>

#include "Config.h"
#include "MoorDyn2.h"
#include "MoorDyn.h"

/* PARAM_UNUSED must silence -Wunused-parameter (the test compiles with -Werror) */
static int probe(int used, int ignored PARAM_UNUSED)
{
	printf("FUNC %s\n", __FUNC_NAME__);
	printf("PRETTY %s\n", __PRETTY_FUNC_NAME__);
	return used;
}

#ifdef CALL_DEPRECATED
/* DEPRECATED must make the compiler warn when the function is used */
static DEPRECATED int old_probe(void) { return 1; }
#endif

int main(void)
{
	/* the handle types are distinct opaque pointers, NULL-able */
	MoorDyn system = NULL;
	MoorDynLine line = NULL;
	MoorDynPoint point = NULL;
	MoorDynBody body = NULL;
	MoorDynRod rod = NULL;
	MoorDynWaves waves = NULL;
	MoorDynSeafloor seafloor = NULL;
	/* the types MoorDyn2.h brings in for its prototypes */
	size_t size = sizeof(uint64_t);
	void *buffer = malloc(size);   /* <stdlib.h> comes with MoorDyn2.h, as in MoorDyn */

	printf("HANDLES %d\n", system == NULL && line == NULL && point == NULL && body == NULL && rod == NULL &&
	                       waves == NULL && seafloor == NULL);
	printf("SIZE %u\n", (unsigned)size);
	free(buffer);
	probe(1, 2);
	printf("XSTR %s\n", XSTR(MOORDYN_INVALID_VALUE));
	printf("STR %s\n", STR(MOORDYN_INVALID_VALUE));
	printf("DECLDIR [%s]\n", XSTR(DECLDIR));
	printf("CODES %d %d %d %d %d %d %d %d %d\n", MOORDYN_SUCCESS, MOORDYN_INVALID_INPUT_FILE,
	       MOORDYN_INVALID_OUTPUT_FILE, MOORDYN_INVALID_INPUT, MOORDYN_NAN_ERROR, MOORDYN_MEM_ERROR,
	       MOORDYN_INVALID_VALUE, MOORDYN_NON_IMPLEMENTED, MOORDYN_UNHANDLED_ERROR);
	printf("LEVELS %d %d %d %d %d\n", MOORDYN_DBG_LEVEL, MOORDYN_MSG_LEVEL, MOORDYN_WRN_LEVEL,
	       MOORDYN_ERR_LEVEL, MOORDYN_NO_OUTPUT);
	printf("VERSION %d %d %s\n", MOORDYN_MAJOR_VERSION, MOORDYN_MINOR_VERSION, MOORDYN_VERSION_STRING);
	printf("VERSION_NUMBER %.1f\n", (double)MOORDYN_VERSION);
#if MOORDYN_MAJOR_VERSION == 2 && MOORDYN_MINOR_VERSION >= 7
	printf("VERSION_TEST 1\n");
#endif
#ifdef MOORDYN_SINGLEPRECISSION
	printf("SINGLE 1\n");
#else
	printf("SINGLE 0\n");
#endif
#ifdef USE_VTK
	printf("VTK 1\n");
#else
	printf("VTK 0\n");
#endif
#ifdef CALL_DEPRECATED
	old_probe();
#endif
	return 0;
}
