/*
 * pymoorfem -- MoorDyn-compatible C API (v2): the mooring system.
 *
 * Drop-in for MoorDyn v2's MoorDyn2.h: same functions, types, constants and
 * semantics, implemented by pymoorfem's libmoordyn.so.2.  In short:
 *  - MoorDyn_Create() returns NULL on any error; a NULL or "" file name means
 *    "Mooring/lines.txt".
 *  - Every function given a NULL (or closed, or foreign) handle returns
 *    MOORDYN_INVALID_VALUE; handle getters return NULL instead.
 *  - Object indices of MoorDyn_Get{Line,Point,Body,Rod} start at 1.
 *  - The coupled state x, xd and the forces f hold MoorDyn_NCoupledDOF()
 *    doubles: coupled bodies (6 each), then coupled rods (6, or 3 pinned),
 *    then coupled points (3 each), in input-file order.
 *  - MoorDyn_Step() integrates from the last state over *dt, extrapolating
 *    the coupled kinematics as x + xd*tau; on success it overwrites *t with
 *    the system's internal time and leaves *dt untouched.  With *dt <= 0 it
 *    only refills f with the current forces.
 */
#ifndef __MOORDYN2_H__
#define __MOORDYN2_H__

#include <stdlib.h>   /* size_t (and malloc/free for the hosts' buffers) */
#include <stdint.h>   /* uint64_t of MoorDyn_Serialize() */
#ifdef WIN32
#include <windows.h>
#endif

#include "MoorDynAPI.h"
#include "Waves.h"
#include "Seafloor.h"
#include "Line.h"
#include "Point.h"
#include "Rod.h"
#include "Body.h"

#ifdef __cplusplus
extern "C"
{
#endif

	/** Opaque mooring system handle */
	typedef struct __MoorDyn* MoorDyn;

	/** Read the input file and build the system; NULL on error */
	MoorDyn DECLDIR MoorDyn_Create(const char* infilename);

	/** Number of coupled degrees of freedom (length of x, xd and f) */
	int DECLDIR MoorDyn_NCoupledDOF(MoorDyn system, unsigned int* n);

	/** Console verbosity (MOORDYN_DBG_LEVEL .. MOORDYN_NO_OUTPUT) */
	int DECLDIR MoorDyn_SetVerbosity(MoorDyn system, int verbosity);

	/** Log file path */
	int DECLDIR MoorDyn_SetLogFile(MoorDyn system, const char* log_path);

	/** Log file verbosity (MOORDYN_DBG_LEVEL .. MOORDYN_NO_OUTPUT) */
	int DECLDIR MoorDyn_SetLogLevel(MoorDyn system, int verbosity);

	/** Log a message at the given level */
	int DECLDIR MoorDyn_Log(MoorDyn system, int level, const char* msg);

	/** Place the coupled objects at x (velocities xd) and compute the initial
	 * condition; x and xd may be NULL when there are no coupled DOFs */
	int DECLDIR MoorDyn_Init(MoorDyn system, const double* x, const double* xd);

	/** Like MoorDyn_Init() but without the initial-condition solve (use
	 * before MoorDyn_Load()) */
	int DECLDIR MoorDyn_Init_NoIC(MoorDyn system, const double* x, const double* xd);

	/** Advance the system by *dt [s]: x [m, rad] and xd [m/s, rad/s] at the
	 * start of the interval, f [N, N m] the loads on the coupled objects,
	 * *t set to the internal time on return */
	int DECLDIR MoorDyn_Step(MoorDyn system,
	                         const double* x,
	                         const double* xd,
	                         double* f,
	                         double* t,
	                         double* dt);

	/** Release the system and close its output files */
	int DECLDIR MoorDyn_Close(MoorDyn system);

	/** Wave kinematics handle, NULL if not available */
	MoorDynWaves DECLDIR MoorDyn_GetWaves(MoorDyn system);

	/** Seafloor handle, NULL unless a 3-D seafloor was given */
	MoorDynSeafloor DECLDIR MoorDyn_GetSeafloor(MoorDyn system);

	/** Start external wave kinematics (WaveKin = 1); n = number of points */
	int DECLDIR MoorDyn_ExternalWaveKinInit(MoorDyn system, unsigned int* n);

	/** Number of points where the host provides wave kinematics */
	int DECLDIR MoorDyn_ExternalWaveKinGetN(MoorDyn system, unsigned int* n);

	/** Coordinates r[3 n] [m] of those points */
	int DECLDIR MoorDyn_ExternalWaveKinGetCoordinates(MoorDyn system, double* r);

	/** Fluid velocities U[3 n] [m/s] and accelerations Ud[3 n] [m/s^2] at time t */
	int DECLDIR MoorDyn_ExternalWaveKinSet(MoorDyn system,
	                                       const double* U,
	                                       const double* Ud,
	                                       double t);

#ifndef MOORDYN_NO_DEPRECATED_INLINE
#if defined(__cplusplus) || (defined(__STDC_VERSION__) && __STDC_VERSION__ >= 199901L)
#define MOORDYN_INLINE inline
#elif defined(__GNUC__)
#define MOORDYN_INLINE __inline__
#elif defined(_MSC_VER)
#define MOORDYN_INLINE __inline
#else
#define MOORDYN_INLINE
#endif
	/** @deprecated use MoorDyn_ExternalWaveKinGetCoordinates() (header only) */
	static MOORDYN_INLINE int DEPRECATED MoorDyn_GetWaveKinCoordinates(MoorDyn system, double* r)
	{
		return MoorDyn_ExternalWaveKinGetCoordinates(system, r);
	}

	/** @deprecated use MoorDyn_ExternalWaveKinSet() (header only) */
	static MOORDYN_INLINE int DEPRECATED MoorDyn_SetWaveKin(MoorDyn system,
	                                                const double* U,
	                                                const double* Ud,
	                                                double t)
	{
		return MoorDyn_ExternalWaveKinSet(system, U, Ud, t);
	}
#endif

	/** Number of bodies */
	int DECLDIR MoorDyn_GetNumberBodies(MoorDyn system, unsigned int* n);

	/** Body b (1-based), NULL if out of range */
	MoorDynBody DECLDIR MoorDyn_GetBody(MoorDyn system, unsigned int b);

	/** Number of rods */
	int DECLDIR MoorDyn_GetNumberRods(MoorDyn system, unsigned int* n);

	/** Rod r (1-based), NULL if out of range */
	MoorDynRod DECLDIR MoorDyn_GetRod(MoorDyn system, unsigned int r);

	/** Number of points */
	int DECLDIR MoorDyn_GetNumberPoints(MoorDyn system, unsigned int* n);

	/** Point p (1-based), NULL if out of range */
	MoorDynPoint DECLDIR MoorDyn_GetPoint(MoorDyn system, unsigned int p);

	/** Number of lines */
	int DECLDIR MoorDyn_GetNumberLines(MoorDyn system, unsigned int* n);

	/** Line l (1-based), NULL if out of range */
	MoorDynLine DECLDIR MoorDyn_GetLine(MoorDyn system, unsigned int l);

	/** FAST-style tensions [N] of the first *numLines lines: horizontal and
	 * vertical at the fairlead and at the anchor */
	int DECLDIR MoorDyn_GetFASTtens(MoorDyn system,
	                                const int* numLines,
	                                float FairHTen[],
	                                float FairVTen[],
	                                float AnchHTen[],
	                                float AnchVTen[]);

	/** Detach the line from the point, which is duplicated as a free point */
	int DECLDIR MoorDyn_BreakLine(MoorDyn system, MoorDynPoint point, MoorDynLine line);

	/** Internal time step [s] */
	int DECLDIR MoorDyn_GetDt(MoorDyn system, double* dt);

	/** Set the internal time step [s] */
	int DECLDIR MoorDyn_SetDt(MoorDyn system, double dt);

	/** Courant number */
	int DECLDIR MoorDyn_GetCFL(MoorDyn system, double* cfl);

	/** Set the Courant number */
	int DECLDIR MoorDyn_SetCFL(MoorDyn system, double cfl);

	/** Name of the time scheme; either argument may be NULL; *name_len
	 * receives the length including the terminating NUL */
	int DECLDIR MoorDyn_GetTimeScheme(MoorDyn system, char* name, size_t* name_len);

	/** Select the time scheme by name */
	int DECLDIR MoorDyn_SetTimeScheme(MoorDyn system, const char* name);

	/** Save the state to a file */
	int DECLDIR MoorDyn_SaveState(MoorDyn system, const char* filepath);

	/** Load the state from a file */
	int DECLDIR MoorDyn_LoadState(MoorDyn system, const char* filepath);

	/** Serialise the system; *size in bytes; call with data NULL first */
	int DECLDIR MoorDyn_Serialize(MoorDyn system, size_t* size, uint64_t* data);

	/** Restore a state produced by MoorDyn_Serialize() */
	int DECLDIR MoorDyn_Deserialize(MoorDyn system, const uint64_t* data);

	/** Save the whole simulation to a file */
	int DECLDIR MoorDyn_Save(MoorDyn system, const char* filepath);

	/** Load a simulation saved with MoorDyn_Save() (after MoorDyn_Init_NoIC()) */
	int DECLDIR MoorDyn_Load(MoorDyn system, const char* filepath);

	/** Write the system to a VTK multiblock (.vtm) file */
	int DECLDIR MoorDyn_SaveVTK(MoorDyn system, const char* filename);

#ifdef __cplusplus
}
#endif

#endif /* __MOORDYN2_H__ */
