/*
 * pymoorfem -- MoorDyn-compatible C API: 3-D seafloor (bathymetry) handle.
 *
 * pymoorfem's model has a flat seabed only: MoorDyn_GetSeafloor() returns NULL
 * unless the backend provides a seafloor, and these functions then return
 * MOORDYN_INVALID_VALUE for the NULL handle.
 */
#ifndef SEAFLOOR_H
#define SEAFLOOR_H

#include "MoorDynAPI.h"

#ifdef __cplusplus
extern "C"
{
#endif

#ifndef MOORDYN_SEAFLOOR_TYPEDEF
#define MOORDYN_SEAFLOOR_TYPEDEF
	/** Opaque seafloor handle, owned by the system */
	typedef struct __MoorDynSeafloor* MoorDynSeafloor;
#endif

	/** Water depth [m] (positive) at the horizontal position (x, y) [m] */
	int DECLDIR MoorDyn_GetDepthAt(MoorDynSeafloor seafloor, double x, double y, double* depth);

	/** Average depth of the bathymetry grid [m] */
	int DECLDIR MoorDyn_GetAverageDepth(MoorDynSeafloor seafloor, double* avgDepth);

	/** Minimum depth of the bathymetry grid [m] */
	int DECLDIR MoorDyn_GetMinDepth(MoorDynSeafloor seafloor, double* minDepth);

#ifdef __cplusplus
}
#endif

#endif /* SEAFLOOR_H */
