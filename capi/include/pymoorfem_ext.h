/*
 * pymoorfem -- extensions to MoorDyn's C API (our own prefix, PMF_, never a MoorDyn_ name).
 *
 * The coupled stiffness, damping and mass of a system at its current state (after MoorDyn_Init: the
 * static equilibrium): K = -df/dx, C = -df/dxd, M = -df/dxdd of the coupled forces f with respect to the
 * coupled DOFs x, in MoorDyn's coupled order (MoorDyn_NCoupledDOF of them: every coupled body's 6, then
 * every coupled point's 3), every internal unknown condensed exactly from the consistent tangent; C and
 * M with the internal unknowns following the coupled DOFs statically.
 */
#ifndef PYMOORFEM_EXT_H
#define PYMOORFEM_EXT_H

#include "MoorDyn2.h"

#ifdef __cplusplus
extern "C"
{
#endif

	/** Coupled stiffness K = -df/dx [N/m, N/rad, N m/m, N m/rad]
	 * @param system The MoorDyn system, initialised
	 * @param K NCoupledDOF x NCoupledDOF doubles, written row by row: K[i*n + j] = -d f_i / d x_j
	 * @return MOORDYN_SUCCESS, MOORDYN_INVALID_VALUE (NULL system or K), or the error's code
	 */
	int DECLDIR PMF_GetCoupledStiffness(MoorDyn system, double* K);

	/** Coupled damping C = -df/dxd [N s/m, ...], row by row as PMF_GetCoupledStiffness */
	int DECLDIR PMF_GetCoupledDamping(MoorDyn system, double* C);

	/** Coupled mass M = -df/dxdd [kg, kg m, kg m^2], row by row as PMF_GetCoupledStiffness */
	int DECLDIR PMF_GetCoupledMass(MoorDyn system, double* M);

#ifdef __cplusplus
}
#endif

#endif /* PYMOORFEM_EXT_H */
