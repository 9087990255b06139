/*
 * pymoorfem -- MoorDyn-compatible C API: the legacy (v1) functions.
 *
 * One process-wide system: MoorDynInit() creates and initialises it (closing
 * any previous one), MoorDynStep() advances it, MoorDynClose() releases it.
 * The coupled state layout is the v2 one (see MoorDyn2.h).
 */
#ifndef __MOORDYN_H__
#define __MOORDYN_H__

#include "MoorDynAPI.h"
#include "MoorDyn2.h"

#ifdef __cplusplus
extern "C"
{
#endif

	/** Create and initialise the system; MOORDYN_UNHANDLED_ERROR if the file
	 * cannot be loaded */
	int DECLDIR MoorDynInit(const double x[], const double xd[], const char* infilename);

	/** Advance the system by *dt (see MoorDyn_Step()) */
	int DECLDIR MoorDynStep(const double x[], const double xd[], double f[], double* t, double* dt);

	/** Release the system; MOORDYN_INVALID_VALUE if there is none */
	int DECLDIR MoorDynClose(void);

	/** Start external wave kinematics; the number of points, 0 on error */
	int DECLDIR externalWaveKinInit();

	/** Coordinates [m] of the external wave-kinematics points */
	void DECLDIR getWaveKinCoordinates(double r_out[]);

	/** Set the external wave kinematics at time t_in [s] */
	void DECLDIR setWaveKin(const double U_in[], const double Ud_in[], double t_in);

	/** Fairlead tension [N] of line (1-based); -1 without a system */
	double DECLDIR GetFairTen(int line);

	/** FAST-style tensions [N] (see MoorDyn_GetFASTtens()) */
	int DECLDIR GetFASTtens(int* numLines, float FairHTen[], float FairVTen[], float AnchHTen[], float AnchVTen[]);

	/** Position [m] of point (1-based) */
	int DECLDIR GetPointPos(int point, double pos[3]);

	/** Net force [N] on point (1-based) */
	int DECLDIR GetPointForce(int point, double force[3]);

	/** Position [m] of node NodeNum (0..N) of line LineNum (1-based) */
	int DECLDIR GetNodePos(int LineNum, int NodeNum, double pos[3]);

	/** No-op kept for compatibility: outputs are written by MoorDynStep() */
	void DECLDIR AllOutput(double t, double dt);

	/** Windows console pop-up control; no effect here */
	void DECLDIR SetDisableConsole(int disable);

#ifdef __cplusplus
}
#endif

#endif /* __MOORDYN_H__ */
