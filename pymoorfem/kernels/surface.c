/* The wetted part of an element near the free surface (see surface.h). */
#include <math.h>
#include <string.h>

#include "surface.h"

#define SURFACE_PI 3.14159265358979323846
/* the most sub-interval ends of an element: its two ends and the band's edges found on the sampling */
#define MAX_BREAKS (4 * 8 * WET_MAX + 2)

/* an element as the integrals read it: nodal positions relative to its first node and nodal heights g_a */
typedef struct {
    const WetRule *rule;
    double x[3 * WET_MAX];   /* x_a − x_0 [m] */
    double g[WET_MAX];       /* z_a − ζ_a [m] */
    double radius;           /* R [m] */
} Element;

/* the element's geometry at ξ */
typedef struct {
    double g, h;             /* height above the surface and half-height of the section [m] */
    double t[3], jn;         /* unit tangent, |dx/dξ| [m] */
    double sin_phi;          /* √(1 − t_z²) */
    double phi[WET_MAX], dphi[WET_MAX];
} Geometry;

/* the integrals of an element (surface.h) */
typedef struct {
    double I[WET_MAX];          /* ∫ σ P_m dξ */
    double couple[3 * WET_MAX]; /* ∫ (∂e/∂h) ∂h/∂x_{a,i} dξ */
    double dry;                 /* ∫ e dξ [m] */
    bool uniform;               /* one class (wet, dry or band) over the whole element */
    int cls;                    /* that class: 0 wet, 1 dry, 2 band */
} Integrals;

/* φ_a(ξ) and dφ_a/dξ of the Lagrange element with the n nodes ``nodes`` */
static void lagrange_at(const double *nodes, int64_t n, double xi, double *phi, double *dphi)
{
    for (int64_t a = 0; a < n; a++) {
        double den = 1.0, value = 1.0, slope = 0.0;
        for (int64_t b = 0; b < n; b++) {
            if (b == a)
                continue;
            den *= nodes[a] - nodes[b];
            slope = slope * (xi - nodes[b]) + value;   /* d/dξ of the running product */
            value *= xi - nodes[b];
        }
        phi[a] = value / den;
        dphi[a] = slope / den;
    }
}

/* P_0 … P_{n−1} at ξ (Legendre) and their antiderivatives from −1 */
static void legendre(double xi, int64_t n, double *P, double *A)
{
    double p[WET_MAX + 2];
    p[0] = 1.0;
    p[1] = xi;
    for (int64_t m = 1; m <= n; m++)
        p[m + 1] = ((2.0 * m + 1.0) * xi * p[m] - m * p[m - 1]) / (m + 1.0);
    for (int64_t m = 0; m < n; m++) {
        P[m] = p[m];
        A[m] = m == 0 ? xi + 1.0 : (p[m + 1] - p[m - 1]) / (2.0 * m + 1.0);
    }
}

static void geometry_at(const Element *el, double xi, Geometry *G)
{
    int64_t nn = el->rule->n_nodes;
    lagrange_at(el->rule->xi_nodes, nn, xi, G->phi, G->dphi);
    double j[3] = {0.0, 0.0, 0.0};
    G->g = 0.0;
    for (int64_t a = 0; a < nn; a++) {
        G->g += G->phi[a] * el->g[a];
        for (int i = 0; i < 3; i++)
            j[i] += G->dphi[a] * el->x[3 * a + i];
    }
    G->jn = sqrt(j[0] * j[0] + j[1] * j[1] + j[2] * j[2]);
    double inv = G->jn > 0.0 ? 1.0 / G->jn : 0.0;
    for (int i = 0; i < 3; i++)
        G->t[i] = j[i] * inv;
    G->sin_phi = hypot(G->t[0], G->t[1]);
    G->h = el->radius * G->sin_phi;
}

/* the band's lower (side −1: g + h) or upper (side +1: g − h) edge function at ξ */
static double edge(const Element *el, double xi, int side)
{
    Geometry G;
    geometry_at(el, xi, &G);
    return G.g - side * G.h;
}

/* the root of an edge function in [lo, hi] where it changes sign (Illinois regula falsi) */
static double edge_root(const Element *el, int side, double lo, double hi, double f_lo, double f_hi)
{
    int last = 0;
    for (int it = 0; it < 100 && hi - lo > 1e-15; it++) {
        double x = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
        if (!(x > lo && x < hi))
            x = 0.5 * (lo + hi);
        double f = edge(el, x, side);
        if (f == 0.0)
            return x;
        if ((f < 0.0) == (f_lo < 0.0)) {
            lo = x;
            f_lo = f;
            if (last == -1)
                f_hi *= 0.5;
            last = -1;
        } else {
            hi = x;
            f_hi = f;
            if (last == 1)
                f_lo *= 0.5;
            last = 1;
        }
    }
    return 0.5 * (lo + hi);
}

/* the submerged fraction f(u) of a disc below a chord at u radii above its centre, and ∫_{−1}^{v} f */
static double disc_fraction(double u)
{
    u = fmin(1.0, fmax(-1.0, u));
    return (acos(-u) + u * sqrt(1.0 - u * u)) / SURFACE_PI;
}

static double disc_fraction_integral(double v)
{
    v = fmin(1.0, fmax(-1.0, v));
    double c = 1.0 - v * v, r = sqrt(c);
    return (v * acos(-v) + r - c * r / 3.0) / SURFACE_PI;
}

/* the sorted ends of the element's sub-intervals: ±1 and the edges of the band */
static int64_t breaks_of(const Element *el, double *breaks)
{
    int64_t nn = el->rule->n_nodes, ns = 8 * (nn - 1) + 8, n = 0;
    breaks[n++] = -1.0;
    for (int side = -1; side <= 1; side += 2) {
        double x0 = -1.0, f0 = edge(el, x0, side);
        for (int64_t k = 1; k <= ns; k++) {
            double x1 = -1.0 + 2.0 * (double)k / (double)ns, f1 = edge(el, x1, side);
            if ((f0 < 0.0) != (f1 < 0.0))
                breaks[n++] = edge_root(el, side, x0, x1, f0, f1);
            x0 = x1;
            f0 = f1;
        }
    }
    breaks[n++] = 1.0;
    for (int64_t i = 1; i < n; i++)   /* insertion sort: a few entries */
        for (int64_t k = i; k > 0 && breaks[k] < breaks[k - 1]; k--) {
            double s = breaks[k];
            breaks[k] = breaks[k - 1];
            breaks[k - 1] = s;
        }
    return n;
}

/* 0 wet, 1 dry, 2 in the band, at ξ */
static int class_at(const Element *el, double xi)
{
    Geometry G;
    geometry_at(el, xi, &G);
    if (G.g + G.h < 0.0)
        return 0;
    if (G.g - G.h > 0.0)
        return 1;
    return 2;
}

/* the band's terms at one point of weight dxi: σ P_m, e and the couple */
static void band_point(const Element *el, double xi, double dxi, Integrals *out)
{
    const WetRule *rule = el->rule;
    int64_t nq = rule->n_quad, nn = rule->n_nodes;
    Geometry G;
    geometry_at(el, xi, &G);
    double P[WET_MAX], A[WET_MAX];
    legendre(xi, nq, P, A);
    if (!(G.h > 0.0)) {   /* a vertical section on the surface: half wet, no extent */
        for (int64_t m = 0; m < nq; m++)
            out->I[m] += 0.5 * P[m] * dxi;
        return;
    }
    double v = G.g / G.h, sigma = disc_fraction(-v), E = disc_fraction_integral(v);
    for (int64_t m = 0; m < nq; m++)
        out->I[m] += sigma * P[m] * dxi;
    out->dry += G.h * E * dxi;
    /* ∂e/∂h ∂h/∂x_{a,i} with ∂h/∂x_{a,i} = R (−t_z / sin φ) (δ_zi − t_z t_i) φ'_a / |x'| */
    double e_h = E - v * (1.0 - sigma);
    if (!(G.sin_phi > 1e-12) || e_h == 0.0)
        return;
    double scale = e_h * el->radius * (-G.t[2] / G.sin_phi) / G.jn * dxi;
    for (int64_t a = 0; a < nn; a++)
        for (int i = 0; i < 3; i++)
            out->couple[3 * a + i] += scale * ((i == 2 ? 1.0 : 0.0) - G.t[2] * G.t[i]) * G.dphi[a];
}

static void integrate(const Element *el, Integrals *out)
{
    const WetRule *rule = el->rule;
    int64_t nq = rule->n_quad;
    memset(out, 0, sizeof *out);
    double breaks[MAX_BREAKS];
    int64_t n = breaks_of(el, breaks);
    int first = -1;
    out->uniform = true;
    for (int64_t k = 0; k + 1 < n; k++) {
        double lo = breaks[k], hi = breaks[k + 1];
        if (!(hi > lo))
            continue;
        double c = 0.5 * (lo + hi), r = 0.5 * (hi - lo);
        int cls = class_at(el, c);
        if (first < 0)
            first = cls;
        else if (cls != first)
            out->uniform = false;
        if (cls == 0) {
            double Pa[WET_MAX], Aa[WET_MAX], Pb[WET_MAX], Ab[WET_MAX];
            legendre(lo, nq, Pa, Aa);
            legendre(hi, nq, Pb, Ab);
            for (int64_t m = 0; m < nq; m++)
                out->I[m] += Ab[m] - Aa[m];
        } else if (cls == 1) {
            for (int64_t i = 0; i < rule->n_band; i++) {
                Geometry G;
                geometry_at(el, c + r * rule->xi_band[i], &G);
                out->dry += G.g * r * rule->w_band[i];
            }
        } else {
            for (int64_t i = 0; i < rule->n_band; i++) {
                double tau = 0.5 * SURFACE_PI * rule->xi_band[i];
                band_point(el, c + r * sin(tau), r * 0.5 * SURFACE_PI * cos(tau) * rule->w_band[i], out);
            }
        }
    }
    out->cls = first < 0 ? 0 : first;
}

static void uniform(const WetRule *rule, WetState state, WetPart *out)
{
    out->state = state;
    for (int64_t q = 0; q < rule->n_quad; q++)
        out->s[q] = state == WET_ALL ? 1.0 : 0.0;
}

/* ∫ g dξ of a polynomial g of degree < 2 n_quad (the element's Gauss rule) */
static double height_integral(const WetRule *rule, const double *g)
{
    double phi[WET_MAX], dphi[WET_MAX], sum = 0.0;
    for (int64_t q = 0; q < rule->n_quad; q++) {
        lagrange_at(rule->xi_nodes, rule->n_nodes, rule->xi_quad[q], phi, dphi);
        double gq = 0.0;
        for (int64_t a = 0; a < rule->n_nodes; a++)
            gq += phi[a] * g[a];
        sum += rule->w_quad[q] * gq;
    }
    return sum;
}

static void fractions(const WetRule *rule, const double *I, double *s)
{
    int64_t nq = rule->n_quad;
    for (int64_t q = 0; q < nq; q++) {
        double w = 0.0;
        for (int64_t m = 0; m < nq; m++)
            w += rule->moments[q * nq + m] * I[m];
        s[q] = w / rule->w_quad[q];
    }
}

/* ds and dcouple by central differences of the integrals in each nodal coordinate */
static void differentiate(Element *el, WetPart *out)
{
    const WetRule *rule = el->rule;
    int64_t nn = rule->n_nodes, nq = rule->n_quad;
    const double *xl = el->x + 3 * (nn - 1);
    double chord = sqrt(xl[0] * xl[0] + xl[1] * xl[1] + xl[2] * xl[2]);
    double length = chord > 0.0 ? chord : el->radius;
    double eps = 1e-6 * fmax(fmin(length, el->radius), 1e-3 * length);
    if (!(eps > 0.0))
        eps = 1e-9;
    for (int64_t b = 0; b < nn; b++)
        for (int j = 0; j < 3; j++) {
            double s_p[WET_MAX], s_m[WET_MAX];
            Integrals plus, minus;
            double x0 = el->x[3 * b + j], g0 = el->g[b];
            el->x[3 * b + j] = x0 + eps;
            if (j == 2)
                el->g[b] = g0 + eps;
            integrate(el, &plus);
            el->x[3 * b + j] = x0 - eps;
            if (j == 2)
                el->g[b] = g0 - eps;
            integrate(el, &minus);
            el->x[3 * b + j] = x0;
            el->g[b] = g0;
            fractions(rule, plus.I, s_p);
            fractions(rule, minus.I, s_m);
            for (int64_t q = 0; q < nq; q++)
                out->ds[q * 3 * nn + 3 * b + j] = (s_p[q] - s_m[q]) / (2.0 * eps);
            for (int64_t a = 0; a < nn; a++)
                for (int i = 0; i < 3; i++)
                    out->dcouple[(a * nn + b) * 9 + 3 * i + j] =
                        (plus.couple[3 * a + i] - minus.couple[3 * a + i]) / (2.0 * eps);
        }
}

WetState wet_bound(const WetRule *rule, const double *g, double radius)
{
    double gmax = -INFINITY, gmin = INFINITY;
    for (int64_t a = 0; a < rule->n_nodes; a++) {
        gmax = g[a] > gmax ? g[a] : gmax;   /* fmax and fmin (a NaN is passed over), without their calls */
        gmin = g[a] < gmin ? g[a] : gmin;
    }
    double mid = 0.5 * (gmax + gmin), half = 0.5 * (gmax - gmin), r = radius > 0.0 ? radius : 0.0;
    if (mid + rule->lebesgue * half + r < 0.0)
        return WET_ALL;
    if (mid - rule->lebesgue * half - r > 0.0)
        return WET_NONE;
    return WET_CUT;
}

void wet_uniform(const WetRule *rule, WetState state, const double *g, WetPart *out)
{
    uniform(rule, state, out);
    out->dry = state == WET_NONE ? height_integral(rule, g) : 0.0;   /* (g is not read when wholly wet) */
}

void wet_part(const WetRule *rule, const double *x, const double *zeta, double radius, WetPart *out)
{
    int64_t nn = rule->n_nodes;
    Element el;
    el.rule = rule;
    el.radius = radius > 0.0 ? radius : 0.0;
    for (int64_t a = 0; a < nn; a++)
        el.g[a] = x[3 * a + 2] - (zeta != NULL ? zeta[a] : 0.0);
    out->dry = 0.0;
    WetState bound = wet_bound(rule, el.g, radius);
    if (bound != WET_CUT) {
        wet_uniform(rule, bound, el.g, out);
        return;
    }
    for (int64_t a = 0; a < nn; a++)   /* the element relative to its first node, for the integrals */
        for (int i = 0; i < 3; i++)
            el.x[3 * a + i] = x[3 * a + i] - x[i];
    Integrals base;
    integrate(&el, &base);
    if (base.uniform && base.cls != 2) {
        uniform(rule, base.cls == 0 ? WET_ALL : WET_NONE, out);
        out->dry = base.cls == 0 ? 0.0 : height_integral(rule, el.g);
        return;
    }
    out->state = WET_CUT;
    fractions(rule, base.I, out->s);
    memcpy(out->couple, base.couple, sizeof(double) * 3 * nn);
    out->dry = base.dry;
    differentiate(&el, out);
}
