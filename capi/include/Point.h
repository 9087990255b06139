/*
 * pymoorfem -- MoorDyn-compatible C API: point (connection) handle.
 *
 * Point types: -1 coupled, 0 free, 1 fixed.
 */
#ifndef MOORDYN_POINT_H
#define MOORDYN_POINT_H

#include "MoorDynAPI.h"
#include "Line.h"

#ifdef __cplusplus
extern "C"
{
#endif

	/** Opaque point handle, owned by the system; invalid after MoorDyn_Close() */
	typedef struct __MoorDynPoint* MoorDynPoint;

	/** Point ID as given in the input file */
	int DECLDIR MoorDyn_GetPointID(MoorDynPoint point, int* id);

	/** Point type: -1 coupled, 0 free, 1 fixed */
	int DECLDIR MoorDyn_GetPointType(MoorDynPoint point, int* t);

	/** Position [m] */
	int DECLDIR MoorDyn_GetPointPos(MoorDynPoint point, double pos[3]);

	/** Velocity [m/s] */
	int DECLDIR MoorDyn_GetPointVel(MoorDynPoint point, double v[3]);

	/** Net force [N] */
	int DECLDIR MoorDyn_GetPointForce(MoorDynPoint point, double f[3]);

	/** Mass matrix [kg] */
	int DECLDIR MoorDyn_GetPointM(MoorDynPoint point, double m[3][3]);

	/** Number of attached line ends */
	int DECLDIR MoorDyn_GetPointNAttached(MoorDynPoint point, unsigned int* n);

	/** Attachment i (0-based): the line and its end, 0 = A (bottom), 1 = B (top) */
	int DECLDIR MoorDyn_GetPointAttached(MoorDynPoint point, unsigned int i, MoorDynLine* l, int* e);

	/** Write the point to a VTK (.vtp) file */
	int DECLDIR MoorDyn_SavePointVTK(MoorDynPoint point, const char* filename);

#ifdef __cplusplus
}
#endif

#endif /* MOORDYN_POINT_H */
