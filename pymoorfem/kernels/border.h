/* The free objects of a system (today: free points) as the border of its Newton matrix.
 *
 * The unknowns are the lines' nodal positions (one banded block per line, ends held) followed by 3 per
 * free point. The residual of a line end slaved to a point is moved onto the point's rows, where the point
 * adds its own inertia, constant load and drag (object_terms). The Newton matrix is factorised once per
 * refresh: the banded LU of the lines with their ends held, then the border's Schur complement
 * A = blockdiag(object terms) + Σ K_bb' + K_bI Z over the slaved line-end unknowns b, with Z = −W⁻¹ K_Ib
 * (factorize_newton); a solve substitutes through both (substitute_newton).
 *
 * Symbols: W the lines' matrix with held ends; K_bI, K_Ib its rows and columns of the slaved end
 * unknowns; M = m + ρVCa a point's mass and added mass [kg]; f₀ its constant load [N]; ½ρCdA its drag
 * factor [kg/m]. */
#ifndef PYMOORFEM_BORDER_H
#define PYMOORFEM_BORDER_H

#include <stdbool.h>
#include <stdint.h>

#include "loads.h"

/* >>> python */
/* the free objects whose unknowns follow the lines' in the state vector: slaved_dof[k] is the first line
 * unknown of the k-th line end that moves with object slaved_object[k]; object p owns the unknowns
 * object_dof[p] … + 2 */
typedef struct {
    int64_t n_slaved;
    const int64_t *slaved_dof;     /* (n_slaved,) */
    const int64_t *slaved_object;  /* (n_slaved,) */
    int64_t n_objects;
    const int64_t *object_dof;     /* (n_objects,) */
    const double *mass;            /* (n_objects,) M [kg] */
    const double *load;            /* (n_objects, 3) f₀ [N] */
    const double *drag;            /* (n_objects,) ½ρ CdA [kg/m] */
} Border;

/* the arrays a step writes into (numpy arrays allocated once per problem) */
typedef struct {
    int64_t n;              /* all unknowns: the lines', then 3 per object */
    int64_t n_line_dof;
    double *matrix;         /* the lines' band Jacobian (3 kl + 1, n_line_dof), column-major */
    double *factors;        /* its LU factors, held rows and columns replaced by the identity */
    int64_t *ipiv;          /* (n_line_dof,) */
    const bool *held;       /* (n_line_dof,) prescribed or slaved line unknowns */
    double *qa, *va, *aa;   /* (n,) the α-level state */
    double *R, *dq;         /* (n,) residual [N], correction [m] */
    double *history;        /* (history_size,) residual norm per Newton iteration [N] */
    int64_t history_size;
    int64_t *counts;        /* [factorisations, residual evaluations] */
    double *object_jac;     /* (n_objects, 3, 3) the objects' own Newton blocks */
    double *Z;              /* (3 n_slaved, n_line_dof) −W⁻¹ K[:, b] per slaved line-end unknown b */
    double *A;              /* (3 n_objects, 3 n_objects) the condensed border matrix, then its LU */
    int64_t *A_piv;         /* (3 n_objects,) */
    double *b;              /* (3 n_objects,) the border's right-hand side */
    double *R_end;          /* (n_line_dof,) the residual at the lines' end nodes of the last state [N] */
} Workspace;
/* <<< python */

void object_terms(const Border *border, const Water *water, Workspace *work, double cK, double cC, double cM,
                  bool want);
int factorize_newton(const Border *border, int64_t kl, Workspace *work, bool *pivoted);
void substitute_newton(const Border *border, int64_t kl, Workspace *work, bool pivoted, const double *rhs,
                       double *dq);

#endif
