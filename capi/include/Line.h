/*
 * pymoorfem -- MoorDyn-compatible C API: mooring line handle.
 *
 * Node indices run 0..N, where N is the number of segments (MoorDyn's
 * convention; pymoorfem reports the nodes of its finite-element mesh).
 * Node 0 is end A (anchor side), node N is end B (fairlead side).
 * Every function returns MOORDYN_SUCCESS or a negative error code.
 */
#ifndef MOORDYN_LINE_H
#define MOORDYN_LINE_H

#include "MoorDynAPI.h"

#ifdef __cplusplus
extern "C"
{
#endif

	/** Opaque line handle, owned by the system; invalid after MoorDyn_Close() */
	typedef struct __MoorDynLine* MoorDynLine;

	/** Line ID as given in the input file */
	int DECLDIR MoorDyn_GetLineID(MoorDynLine l, int* id);

	/** Number of segments N */
	int DECLDIR MoorDyn_GetLineN(MoorDynLine l, unsigned int* n);

	/** Number of nodes, N + 1 */
	int DECLDIR MoorDyn_GetLineNumberNodes(MoorDynLine l, unsigned int* n);

	/** Unstretched length [m] */
	int DECLDIR MoorDyn_GetLineUnstretchedLength(MoorDynLine l, double* ul);

	/** Set the unstretched length [m] */
	int DECLDIR MoorDyn_SetLineUnstretchedLength(MoorDynLine l, double ul);

	/** Set the rate of change of the unstretched length [m/s] (winch) */
	int DECLDIR MoorDyn_SetLineUnstretchedLengthVel(MoorDynLine l, double v);

	/** Whether the axial stiffness is constant (1) or a curve (0) */
	int DECLDIR MoorDyn_IsLineConstantEA(MoorDynLine l, int* b);

	/** Constant axial stiffness EA [N] */
	int DECLDIR MoorDyn_GetLineConstantEA(MoorDynLine l, double* EA);

	/** Set the constant axial stiffness EA [N] */
	int DECLDIR MoorDyn_SetLineConstantEA(MoorDynLine l, double EA);

	/** Whether pressure bending is enabled */
	int DECLDIR MoorDyn_IsLinePressBend(MoorDynLine l, int* b);

	/** Enable (1) or disable (0) pressure bending */
	int DECLDIR MoorDyn_SetLinePressBend(MoorDynLine l, int b);

	/** Set the N+1 internal pressures [Pa] */
	int DECLDIR MoorDyn_SetLinePressInt(MoorDynLine l, const double* p);

	/** Position [m] of node i */
	int DECLDIR MoorDyn_GetLineNodePos(MoorDynLine l, unsigned int i, double pos[3]);

	/** Velocity [m/s] of node i */
	int DECLDIR MoorDyn_GetLineNodeVel(MoorDynLine l, unsigned int i, double vel[3]);

	/** Net force [N] on node i */
	int DECLDIR MoorDyn_GetLineNodeForce(MoorDynLine l, unsigned int i, double f[3]);

	/** Tension vector [N] at node i (see MoorDyn's definition) */
	int DECLDIR MoorDyn_GetLineNodeTen(MoorDynLine l, unsigned int i, double t[3]);

	/** Bending-stiffness force [N] on node i */
	int DECLDIR MoorDyn_GetLineNodeBendStiff(MoorDynLine l, unsigned int i, double f[3]);

	/** Weight plus buoyancy [N] on node i */
	int DECLDIR MoorDyn_GetLineNodeWeight(MoorDynLine l, unsigned int i, double f[3]);

	/** Drag force [N] on node i */
	int DECLDIR MoorDyn_GetLineNodeDrag(MoorDynLine l, unsigned int i, double f[3]);

	/** Froude-Krylov force [N] on node i */
	int DECLDIR MoorDyn_GetLineNodeFroudeKrilov(MoorDynLine l, unsigned int i, double f[3]);

	/** Seabed contact force [N] on node i */
	int DECLDIR MoorDyn_GetLineNodeSeabedForce(MoorDynLine l, unsigned int i, double f[3]);

	/** Curvature [1/m] at node i */
	int DECLDIR MoorDyn_GetLineNodeCurv(MoorDynLine l, unsigned int i, double* c);

	/** Mass matrix (including added mass) [kg] of node i */
	int DECLDIR MoorDyn_GetLineNodeM(MoorDynLine l, unsigned int i, double m[3][3]);

	/** Fairlead tension [N]: the norm of the tension at node N */
	int DECLDIR MoorDyn_GetLineFairTen(MoorDynLine l, double* t);

	/** Maximum tension norm [N] over the nodes 0..N-1 */
	int DECLDIR MoorDyn_GetLineMaxTen(MoorDynLine l, double* t);

	/** Write the line to a VTK (.vtp) file */
	int DECLDIR MoorDyn_SaveLineVTK(MoorDynLine l, const char* filename);

#ifdef __cplusplus
}
#endif

#endif /* MOORDYN_LINE_H */
