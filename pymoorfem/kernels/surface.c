/* The wetted part of an element cut by the free surface (see surface.h). */
#include <math.h>
#include <string.h>

#include "surface.h"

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

/* g(ξ) = Σ φ_a g_a and g'(ξ) */
static void height_at(const WetRule *rule, const double *g, double xi, double *value, double *slope)
{
    double phi[WET_MAX], dphi[WET_MAX];
    lagrange_at(rule->xi_nodes, rule->n_nodes, xi, phi, dphi);
    *value = 0.0;
    *slope = 0.0;
    for (int64_t a = 0; a < rule->n_nodes; a++) {
        *value += phi[a] * g[a];
        *slope += dphi[a] * g[a];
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

/* the root of g in [lo, hi], where g changes sign (safeguarded Newton) */
static double crossing(const WetRule *rule, const double *g, double lo, double hi, double g_lo, double g_hi,
                       double scale)
{
    bool wet_lo = g_lo < 0.0;
    double x = lo + (hi - lo) * g_lo / (g_lo - g_hi);
    for (int it = 0; it < 60; it++) {
        double v, d;
        height_at(rule, g, x, &v, &d);
        if (fabs(v) <= 1e-15 * scale)
            break;
        if ((v < 0.0) == wet_lo)
            lo = x;
        else
            hi = x;
        double next = d != 0.0 ? x - v / d : 0.5 * (lo + hi);
        if (!(next > lo && next < hi))
            next = 0.5 * (lo + hi);
        if (fabs(next - x) <= 1e-15)
            break;
        x = next;
    }
    return x;
}

/* s_q for the wetted intervals delimited by the crossings, and ∂s_q/∂g_b */
static void fitted_fractions(const WetRule *rule, const double *g, bool wet_start, const double *roots,
                             int64_t n_roots, WetPart *out)
{
    int64_t nq = rule->n_quad, nn = rule->n_nodes;
    double I[WET_MAX], P[WET_MAX], A[WET_MAX], phi[WET_MAX], dphi[WET_MAX];
    memset(I, 0, sizeof(I));
    memset(out->ds, 0, sizeof(double) * nq * nn);
    bool wet = wet_start;
    double start = -1.0;
    for (int64_t k = 0; k <= n_roots; k++) {
        double end = k < n_roots ? roots[k] : 1.0;
        if (wet) {
            double Pa[WET_MAX], Aa[WET_MAX];
            legendre(start, nq, Pa, Aa);
            legendre(end, nq, P, A);
            for (int64_t m = 0; m < nq; m++)
                I[m] += A[m] - Aa[m];
        }
        wet = !wet;
        start = end;
    }
    for (int64_t q = 0; q < nq; q++) {
        double w = 0.0;
        for (int64_t m = 0; m < nq; m++)
            w += rule->moments[q * nq + m] * I[m];
        out->s[q] = w / rule->w_quad[q];
    }
    double scale = 0.0;
    for (int64_t b = 0; b < nn; b++)
        scale = fmax(scale, fabs(g[b]));
    for (int64_t k = 0; k < n_roots; k++) {
        double v, slope;
        height_at(rule, g, roots[k], &v, &slope);
        if (!(fabs(slope) > 1e-12 * scale))
            continue;   /* the centreline touches the surface: no waterplane there */
        legendre(roots[k], nq, P, A);
        lagrange_at(rule->xi_nodes, nn, roots[k], phi, dphi);
        for (int64_t q = 0; q < nq; q++) {
            double mp = 0.0;
            for (int64_t m = 0; m < nq; m++)
                mp += rule->moments[q * nq + m] * P[m];
            for (int64_t b = 0; b < nn; b++)
                out->ds[q * nn + b] -= mp * phi[b] / (rule->w_quad[q] * fabs(slope));
        }
    }
}

static void uniform(const WetRule *rule, WetState state, WetPart *out)
{
    out->state = state;
    for (int64_t q = 0; q < rule->n_quad; q++)
        out->s[q] = state == WET_ALL ? 1.0 : 0.0;
}

void wet_part(const WetRule *rule, const double *g, WetPart *out)
{
    int64_t nn = rule->n_nodes;
    double gmax = g[0], gmin = g[0];
    for (int64_t b = 1; b < nn; b++) {
        gmax = fmax(gmax, g[b]);
        gmin = fmin(gmin, g[b]);
    }
    double mid = 0.5 * (gmax + gmin), half = 0.5 * (gmax - gmin);
    if (mid + rule->lebesgue * half < 0.0) {
        uniform(rule, WET_ALL, out);
        return;
    }
    if (mid - rule->lebesgue * half > 0.0) {
        uniform(rule, WET_NONE, out);
        return;
    }
    /* the crossings: sign changes of g on a fine sampling, refined */
    int64_t ns = 8 * (nn - 1);
    double roots[8 * WET_MAX];
    int64_t n_roots = 0;
    double scale = fmax(fabs(gmax), fabs(gmin)) + 1e-300;
    double x0 = -1.0, g0, d0;
    height_at(rule, g, x0, &g0, &d0);
    bool wet_start = g0 < 0.0;
    for (int64_t j = 1; j <= ns; j++) {
        double x1 = -1.0 + 2.0 * (double)j / (double)ns, g1, d1;
        height_at(rule, g, x1, &g1, &d1);
        if ((g0 < 0.0) != (g1 < 0.0))
            roots[n_roots++] = crossing(rule, g, x0, x1, g0, g1, scale);
        x0 = x1;
        g0 = g1;
    }
    if (n_roots == 0) {
        uniform(rule, wet_start ? WET_ALL : WET_NONE, out);
        return;
    }
    out->state = WET_CUT;
    fitted_fractions(rule, g, wet_start, roots, n_roots, out);
}
