/* The wetted part of an element: where its centreline lies below the free surface (thin-line limit).
 *
 * The centreline of an element is wet where g(ξ) = z(ξ) − ζ(ξ) < 0, z and ζ interpolated from the
 * element's nodes by its shape functions (ζ is sampled at the nodes, see loads.h). Buoyancy, added mass,
 * Froude–Krylov and drag act on the wetted part only (MoorDyn's submergence, Line.cpp). An element that
 * the surface cuts is integrated over its wetted part with moment-fitted weights at its own quadrature
 * points: w'_q such that Σ_q w'_q P_m(ξ_q) = ∫_wet P_m(ξ) dξ for the Legendre polynomials P_m, m < n_q
 * (exact for polynomials of degree < n_q on the wetted part, smooth in the crossings ξ_k). The wetted
 * fraction of point q is s_q = w'_q / w_q; its derivative by the nodal g_b (the waterplane stiffness of
 * the tangent) is, from the Leibniz rule and g(ξ_k) = 0,
 *
 *     ∂s_q/∂g_b = −Σ_k Σ_m M_qm P_m(ξ_k) φ_b(ξ_k) / (w_q |g'(ξ_k)|),      w'_q = Σ_m M_qm I_m.
 *
 * An element whose nodal g bound it below the surface (max g < 0 by the Lebesgue constant Λ of the
 * element's interpolation: mid + Λ·half-range < 0) is wholly wet; above it, wholly dry.
 *
 * Symbols: ξ ∈ [−1, 1] the element's reference coordinate; φ_a its shape functions; w_q, ξ_q its Gauss
 * weights and points; I_m = ∫_wet P_m dξ; M the inverse transpose of the Legendre Vandermonde matrix
 * V_mq = P_m(ξ_q). */
#ifndef PYMOORFEM_SURFACE_H
#define PYMOORFEM_SURFACE_H

#include <stdbool.h>
#include <stdint.h>

/* >>> python */
/* the largest element (nodes) and rule (points) the wetted part handles (checked on the Python side) */
#define WET_MAX 16

/* the reference element and its quadrature, as the wetted part reads them */
typedef struct {
    int64_t n_nodes;           /* p + 1 */
    int64_t n_quad;
    const double *xi_nodes;    /* (p + 1,) the nodes' ξ in [−1, 1], increasing */
    const double *xi_quad;     /* (n_quad,) Gauss points */
    const double *w_quad;      /* (n_quad,) Gauss weights */
    const double *moments;     /* (n_quad, n_quad) M: w'_q = Σ_m M[q n_quad + m] I_m */
    double lebesgue;           /* Λ = max over ξ of Σ_a |φ_a(ξ)| */
} WetRule;
/* <<< python */

typedef enum { WET_ALL = 0, WET_NONE = 1, WET_CUT = 2 } WetState;

/* the wetted fractions of an element's quadrature points and, when it is cut, their derivatives */
typedef struct {
    WetState state;
    double s[WET_MAX];                 /* s_q */
    double ds[WET_MAX * WET_MAX];      /* ∂s_q/∂g_b at [q n_nodes + b] (WET_CUT only) */
} WetPart;

/* the wetted part of an element with nodal heights g[b] = z_b − ζ_b [m] above the surface */
void wet_part(const WetRule *rule, const double *g, WetPart *out);

#endif
