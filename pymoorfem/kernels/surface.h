/* The wetted part of an element near the free surface: the submerged part of its circular section.
 *
 * A section of radius R whose centre lies at the height g = z − ζ above the free surface and whose axis t
 * makes the angle φ with the vertical is cut by the (locally horizontal) surface along a chord at the
 * distance g / sin φ from its centre: its submerged fraction is that of a disc below a chord,
 *
 *     σ = f(u),   u = −g / h,   h = R sin φ = R √(1 − t_z²),   f(u) = (acos(−u) + u √(1 − u²)) / π,
 *
 * 1 below g = −h, 0 above g = +h and C¹ in between (f' = (2/π) √(1 − u²)): the section's position relative
 * to the surface over its vertical extent, as MoorDyn's partial submergence of a rod's section (Rod.cpp) and
 * its line segments' submergence over their diameter (Line.cpp, calcSubSeg), but smooth. Integrated along a
 * straight cylinder, σ is its exact submerged volume; for a vertical element (h = 0) it is the step of its
 * centreline crossing the surface. Buoyancy, added mass, Froude–Krylov and drag act on the wetted part.
 *
 * An element near the surface is integrated with moment-fitted weights at its own quadrature points:
 * s_q = w'_q / w_q with Σ_q w'_q P_m(ξ_q) = I_m = ∫ σ(ξ) P_m(ξ) dξ for the Legendre polynomials P_m, m < n_q
 * (the integrals on the sub-intervals where the element is wholly wet, dry or in the band |g| < h, the band's
 * with a Gauss rule mapped by ξ = c + r sin(π τ/2), which resolves the (1 − u)^{3/2} ends of f).
 *
 * The buoyancy is conservative: it is the gradient of the potential of the buoyancy the dry part does not
 * have, Π = B ∫ e(g, h) |J| dr with e = 0 (wet), g (dry), h E(g/h) in the band, E(v) = ∫_{−1}^{v} f(w) dw
 * (∂e/∂g = 1 − σ: the dry part's missing buoyancy; ∂e/∂h = E − v f(v): the buoyancy couple of the tilted
 * section, whose centre of buoyancy is off its axis; it acts through ∂h/∂x_a, i.e. the tangent).
 *
 * The derivatives by the element's nodal positions (the waterplane stiffness of the tangent) are central
 * differences of these integrals, exact to O(ε²) (the integrals are C¹ in the positions).
 *
 * An element whose nodal g bound it below the band (mid + Λ·half-range + R < 0, Λ the Lebesgue constant of
 * the element's interpolation) is wholly wet; above it, wholly dry.
 *
 * Symbols: ξ ∈ [−1, 1] the element's reference coordinate; φ_a its shape functions; w_q, ξ_q its Gauss
 * weights and points; M the inverse transpose of the Legendre Vandermonde matrix V_mq = P_m(ξ_q);
 * B = ρ_w g A_d the buoyancy per unit length [N/m]. */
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
    int64_t n_band;            /* points of the Gauss rule of the sub-intervals (band: sine-mapped) */
    const double *xi_band;     /* (n_band,) its points on [−1, 1] */
    const double *w_band;      /* (n_band,) its weights */
} WetRule;
/* <<< python */

typedef enum { WET_ALL = 0, WET_NONE = 1, WET_CUT = 2 } WetState;

/* the wetted part of an element: the wetted fractions of its quadrature points, and for an element near the
 * surface their derivatives and the buoyancy couple (per unit B and element measure |J| dr/dξ) */
typedef struct {
    WetState state;
    double s[WET_MAX];                     /* s_q */
    double ds[WET_MAX * 3 * WET_MAX];      /* ∂s_q/∂x_{b,j} at [q (3 n_nodes) + 3 b + j] [1/m] (WET_CUT) */
    double couple[3 * WET_MAX];            /* ∫ (∂e/∂h) ∂h/∂x_{a,i} dξ at [3 a + i] [-] (WET_CUT) */
    double dcouple[9 * WET_MAX * WET_MAX]; /* its derivative by x_{b,j} at [(a n_nodes + b) 9 + 3 i + j] [1/m] */
    double dry;                            /* ∫ e dξ [m] (0 when wholly wet) */
} WetPart;

/* the wetted part of an element of nodal positions x[3 a + i] [m], free-surface elevations ζ_a above its nodes
 * [m] (NULL: 0) and section radius R [m] */
void wet_part(const WetRule *rule, const double *x, const double *zeta, double radius, WetPart *out);
/* WET_ALL or WET_NONE when the nodal heights g_a = z_a − ζ_a [m] of an element of section radius R [m] keep it
 * wholly below or above the surface (its height between the nodes is within Λ of their range), else
 * WET_CUT (wet_part decides) */
WetState wet_bound(const WetRule *rule, const double *g, double radius);
/* the wetted part of an element that wet_bound found wholly wet or dry (``state``), of nodal heights g */
void wet_uniform(const WetRule *rule, WetState state, const double *g, WetPart *out);

#endif
