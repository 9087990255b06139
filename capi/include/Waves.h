/*
 * pymoorfem -- MoorDyn-compatible C API: wave kinematics handle.
 */
#ifndef WAVES_H
#define WAVES_H

#include "MoorDynAPI.h"

#ifdef __cplusplus
extern "C"
{
#endif

	/** Opaque wave-kinematics handle, owned by the system */
	typedef struct __MoorDynWaves* MoorDynWaves;

#ifndef MOORDYN_SEAFLOOR_TYPEDEF
#define MOORDYN_SEAFLOOR_TYPEDEF
	/** Opaque seafloor handle, owned by the system */
	typedef struct __MoorDynSeafloor* MoorDynSeafloor;
#endif

	/** Fluid velocity U[3] [m/s], acceleration Ud[3] [m/s^2], surface
	 * elevation *zeta [m] and dynamic pressure *PDyn [Pa] at (x, y, z) [m].
	 * @p seafloor may be NULL (flat seabed). */
	int DECLDIR MoorDyn_GetWavesKin(MoorDynWaves waves,
	                                double x,
	                                double y,
	                                double z,
	                                double U[3],
	                                double Ud[3],
	                                double* zeta,
	                                double* PDyn,
	                                MoorDynSeafloor seafloor);

	/** Linear-wave number k [rad/m] solving Omega^2 = g k tanh(k h), for the
	 * angular frequency Omega [rad/s], gravity g [m/s^2] and depth h [m] */
	double DECLDIR WaveNumber(double Omega, double g, double h);

#ifdef __cplusplus
}
#endif

#endif /* WAVES_H */
