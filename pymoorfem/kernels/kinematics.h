/* The kinematics of a cable at a quadrature point (cable.h, Eqs. 2–14): x = Σ φ_a x_a, ẋ and ẍ likewise, and
 * the tangents j = x' = Σ ψ_a x_a and j̇, summed from differences to the element's first node (Σψ_a = 0),
 * which keeps them free of the cancellation of large coordinates. An element's assembly reads its nodes
 * once (element_nodes) for all its points (kinematics_at): the same sums as at_quadrature_point's. */
#ifndef PYMOORFEM_KINEMATICS_H
#define PYMOORFEM_KINEMATICS_H

#include "cable.h"
#include "vec3.h"

/* the largest element order + 1 the element buffers hold (checked on the Python side) */
#define MAX_NODES_PER_ELEMENT 16

/* x, ẋ, ẍ and the tangents j = x', j̇ at a quadrature point */
typedef struct {
    Vec3 x, v, a, j, jd;
} PointKinematics;

/* the kinematics at quadrature point q of element e */
static ALWAYS_INLINE PointKinematics at_quadrature_point(const LineMesh *mesh, const NodalState *s, int64_t e,
                                                         int64_t q)
{
    int64_t npe = mesh->nodes_per_element;
    const int64_t *conn = mesh->connectivity + e * npe;
    const double *phi = mesh->phi + q * npe;
    const double *psi = mesh->dphi_dr + (e * mesh->n_quad + q) * npe;
    const double *x0 = s->x + 3 * conn[0], *v0 = s->v + 3 * conn[0];
    PointKinematics k = {ZERO3, ZERO3, ZERO3, ZERO3, ZERO3};
    for (int64_t a = 0; a < npe; a++) {
        const double *x = s->x + 3 * conn[a], *v = s->v + 3 * conn[a], *acc = s->a + 3 * conn[a];
        for (int c = 0; c < 3; c++) {
            k.x.c[c] += phi[a] * x[c];
            k.v.c[c] += phi[a] * v[c];
            k.a.c[c] += phi[a] * acc[c];
            k.j.c[c] += psi[a] * (x[c] - x0[c]);
            k.jd.c[c] += psi[a] * (v[c] - v0[c]);
        }
    }
    return k;
}

/* an element's nodal values, read once for all its quadrature points: x_a, ẋ_a, ẍ_a and the differences
 * x_a − x_0, ẋ_a − ẋ_0 to its first node */
typedef struct {
    double x[3 * MAX_NODES_PER_ELEMENT], v[3 * MAX_NODES_PER_ELEMENT], a[3 * MAX_NODES_PER_ELEMENT];
    double dx[3 * MAX_NODES_PER_ELEMENT], dv[3 * MAX_NODES_PER_ELEMENT];
} NodeValues;

static ALWAYS_INLINE void element_nodes(const LineMesh *mesh, const NodalState *s, int64_t e, NodeValues *n)
{
    int64_t npe = mesh->nodes_per_element;
    const int64_t *conn = mesh->connectivity + e * npe;
    const double *x0 = s->x + 3 * conn[0], *v0 = s->v + 3 * conn[0];
    for (int64_t a = 0; a < npe; a++)
        for (int c = 0; c < 3; c++) {
            n->x[3 * a + c] = s->x[3 * conn[a] + c];
            n->v[3 * a + c] = s->v[3 * conn[a] + c];
            n->a[3 * a + c] = s->a[3 * conn[a] + c];
            n->dx[3 * a + c] = s->x[3 * conn[a] + c] - x0[c];
            n->dv[3 * a + c] = s->v[3 * conn[a] + c] - v0[c];
        }
}

/* at_quadrature_point from an element's nodal values (the same sums, term by term) */
static ALWAYS_INLINE PointKinematics kinematics_at(const LineMesh *mesh, const NodeValues *n, int64_t e, int64_t q)
{
    int64_t npe = mesh->nodes_per_element;
    const double *phi = mesh->phi + q * npe;
    const double *psi = mesh->dphi_dr + (e * mesh->n_quad + q) * npe;
    PointKinematics k = {ZERO3, ZERO3, ZERO3, ZERO3, ZERO3};
    for (int64_t a = 0; a < npe; a++)
        for (int c = 0; c < 3; c++) {
            k.x.c[c] += phi[a] * n->x[3 * a + c];
            k.v.c[c] += phi[a] * n->v[3 * a + c];
            k.a.c[c] += phi[a] * n->a[3 * a + c];
            k.j.c[c] += psi[a] * n->dx[3 * a + c];
            k.jd.c[c] += psi[a] * n->dv[3 * a + c];
        }
    return k;
}

#endif
