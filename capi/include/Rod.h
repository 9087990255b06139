/*
 * pymoorfem -- MoorDyn-compatible C API: rod handle.
 *
 * Rod types: -2 coupled, -1 coupled-pinned, 0 free, 1 pinned, 2 fixed.
 * pymoorfem has no rods yet: MoorDyn_GetRod() returns NULL unless the backend
 * provides them.
 */
#ifndef MOORDYN_ROD_H
#define MOORDYN_ROD_H

#include "MoorDynAPI.h"

#ifdef __cplusplus
extern "C"
{
#endif

	/** Opaque rod handle, owned by the system; invalid after MoorDyn_Close() */
	typedef struct __MoorDynRod* MoorDynRod;

	/** Rod ID as given in the input file */
	int DECLDIR MoorDyn_GetRodID(MoorDynRod rod, int* id);

	/** Rod type: -2 coupled, -1 coupled-pinned, 0 free, 1 pinned, 2 fixed */
	int DECLDIR MoorDyn_GetRodType(MoorDynRod rod, int* t);

	/** Net force and moment [N, N m] */
	int DECLDIR MoorDyn_GetRodForce(MoorDynRod rod, double f[6]);

	/** Mass matrix */
	int DECLDIR MoorDyn_GetRodM(MoorDynRod rod, double m[6][6]);

	/** Number of segments N */
	int DECLDIR MoorDyn_GetRodN(MoorDynRod rod, unsigned int* n);

	/** Number of nodes, N + 1 */
	int DECLDIR MoorDyn_GetRodNumberNodes(MoorDynRod rod, unsigned int* n);

	/** Position [m] of node i (0..N) */
	int DECLDIR MoorDyn_GetRodNodePos(MoorDynRod rod, unsigned int i, double pos[3]);

	/** Velocity [m/s] of node i (0..N) */
	int DECLDIR MoorDyn_GetRodNodeVel(MoorDynRod rod, unsigned int i, double vel[3]);

	/** Write the rod to a VTK (.vtp) file */
	int DECLDIR MoorDyn_SaveRodVTK(MoorDynRod rod, const char* filename);

#ifdef __cplusplus
}
#endif

#endif /* MOORDYN_ROD_H */
