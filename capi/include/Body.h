/*
 * pymoorfem -- MoorDyn-compatible C API: rigid body handle.
 *
 * Body types: -1 coupled, 0 free, 1 fixed, 2 coupled-pinned.
 * Angles are XYZ Euler angles [rad].
 */
#ifndef MOORDYN_BODY_H
#define MOORDYN_BODY_H

#include "MoorDynAPI.h"

#ifdef __cplusplus
extern "C"
{
#endif

	/** Opaque body handle, owned by the system; invalid after MoorDyn_Close() */
	typedef struct __MoorDynBody* MoorDynBody;

	/** Body ID as given in the input file */
	int DECLDIR MoorDyn_GetBodyID(MoorDynBody b, int* id);

	/** Body type: -1 coupled, 0 free, 1 fixed, 2 coupled-pinned */
	int DECLDIR MoorDyn_GetBodyType(MoorDynBody b, int* t);

	/** Position and angles r[6] [m, rad] and their rates rd[6] */
	int DECLDIR MoorDyn_GetBodyState(MoorDynBody b, double r[6], double rd[6]);

	/** Position [m] */
	int DECLDIR MoorDyn_GetBodyPos(MoorDynBody b, double r[3]);

	/** XYZ Euler angles [rad] */
	int DECLDIR MoorDyn_GetBodyAngle(MoorDynBody b, double r[3]);

	/** Velocity [m/s] */
	int DECLDIR MoorDyn_GetBodyVel(MoorDynBody b, double rd[3]);

	/** Angular velocity [rad/s] */
	int DECLDIR MoorDyn_GetBodyAngVel(MoorDynBody b, double rd[3]);

	/** Net force and moment [N, N m] */
	int DECLDIR MoorDyn_GetBodyForce(MoorDynBody b, double f[6]);

	/** Mass matrix [kg, kg m, kg m^2] */
	int DECLDIR MoorDyn_GetBodyM(MoorDynBody b, double m[6][6]);

	/** Write the body to a VTK (.vtp) file */
	int DECLDIR MoorDyn_SaveBodyVTK(MoorDynBody b, const char* filename);

#ifdef __cplusplus
}
#endif

#endif /* MOORDYN_BODY_H */
