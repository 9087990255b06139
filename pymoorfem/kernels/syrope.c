/* MoorDyn's Syrope rope law (see syrope.h). */
#include <math.h>
#include <string.h>

#include "materials.h"
#include "syrope.h"

/* a curve of the rope: n points of strain ε [-], tension T [N] and slow strain s [-] */
typedef struct {
    int64_t n;
    const double *strain, *tension, *slow;
} CurveView;

/* the working curve of one T_max, sampled */
typedef struct {
    int64_t n;  /* 0: none (T_max at or below the OWC's start); −1: s not increasing along it */
    double strain[SYROPE_TABLE_POINTS], tension[SYROPE_TABLE_POINTS], slow[SYROPE_TABLE_POINTS];
} WorkingCurve;

/* the mean tension T_m(s), the strain of the curve there ε_c(s), and their slopes in s */
typedef struct {
    double mean, strain, dmean, dstrain;
} CurvePoint;

/* ε_f(T) of (S1) */
static double fast_strain(const SyropeLaw *law, double tension)
{
    if (law->beta > 0.0)
        return log1p(law->beta * tension / law->alpha) / law->beta;
    return tension / law->alpha;
}

int64_t syrope_prepare(SyropeLaw *law)
{
    int64_t bad = 0;
    for (int64_t k = 0; k < law->n_owc; k++) {
        law->owc_slow[k] = law->owc_strain[k] - fast_strain(law, law->owc_tension[k]);
        if (k > 0 && bad == 0 && !(law->owc_slow[k] > law->owc_slow[k - 1]))
            bad = k;
    }
    return bad;
}

/* T/T_max at ξ of (S4) */
static double shape_at(const SyropeLaw *law, double xi)
{
    if (law->shape == SYROPE_QUADRATIC)
        return xi * (law->k2 * xi + 1.0 - law->k2);
    if (law->shape == SYROPE_EXP)
        return expm1(law->k2 * xi) / expm1(law->k2);
    return xi;
}

int64_t syrope_working_curve(const SyropeLaw *law, double tmax, double *strain, double *tension, double *slow)
{
    double emax, slope, e0 = law->owc_strain[0];
    clamped_interpolation(law->owc_tension, law->owc_strain, law->n_owc, tmax, &emax, &slope);
    double emin = (law->shape == SYROPE_LINEAR && law->k1 >= 1.0) ? emax - tmax / law->k1
                                                                  : e0 + law->k1 * (emax - e0);
    if (!(tmax > 0.0) || !(emax > emin))
        return -1;
    int64_t bad = 0, n = SYROPE_TABLE_POINTS;
    for (int64_t j = 0; j < n; j++) {
        double xi = (double)j / (double)(n - 1);
        strain[j] = j == n - 1 ? emax : emin + xi * (emax - emin);
        tension[j] = j == n - 1 ? tmax : tmax * shape_at(law, xi);
        slow[j] = strain[j] - fast_strain(law, tension[j]);
        if (j > 0 && bad == 0 && !(slow[j] > slow[j - 1]))
            bad = j;
    }
    return bad;
}

/* the working curve of T_max, kept for the next call with the same law and T_max (one per thread): every
 * point and Newton iteration of a step reads the curve of its committed T_max, which changes only when the
 * rope is loaded past it, and sampling it costs 60 transcendental functions (S1, S4). The pointer is valid
 * until the next call. */
static const WorkingCurve *working_curve(const SyropeLaw *law, double tmax)
{
    static __thread struct {
        int valid;
        double tmax;
        SyropeLaw law;
        WorkingCurve wc;
    } memo;
    if (memo.valid && memo.tmax == tmax && memcmp(&memo.law, law, sizeof(SyropeLaw)) == 0)
        return &memo.wc;
    int64_t r = syrope_working_curve(law, tmax, memo.wc.strain, memo.wc.tension, memo.wc.slow);
    memo.wc.n = r == 0 ? SYROPE_TABLE_POINTS : (r < 0 ? 0 : -1);
    memo.tmax = tmax;
    memcpy(&memo.law, law, sizeof(SyropeLaw));
    memo.valid = 1;
    return &memo.wc;
}

static CurveView owc_view(const SyropeLaw *law)
{
    CurveView c = {law->n_owc, law->owc_strain, law->owc_tension, law->owc_slow};
    return c;
}

/* the curve that holds at the slow strain s: the working curve below its top point, else the OWC */
static CurveView curve_of_slow(const SyropeLaw *law, const WorkingCurve *wc, double s)
{
    if (wc->n > 0 && s < wc->slow[wc->n - 1]) {
        CurveView c = {wc->n, wc->strain, wc->tension, wc->slow};
        return c;
    }
    return owc_view(law);
}

/* the curve that holds at rest under the strain ε */
static CurveView curve_of_strain(const SyropeLaw *law, const WorkingCurve *wc, double strain)
{
    if (wc->n > 0 && strain < wc->strain[wc->n - 1]) {
        CurveView c = {wc->n, wc->strain, wc->tension, wc->slow};
        return c;
    }
    return owc_view(law);
}

static CurvePoint point_at_slow(const SyropeLaw *law, const WorkingCurve *wc, double s)
{
    CurveView c = curve_of_slow(law, wc, s);
    CurvePoint p;
    clamped_interpolation(c.slow, c.tension, c.n, s, &p.mean, &p.dmean);
    clamped_interpolation(c.slow, c.strain, c.n, s, &p.strain, &p.dstrain);
    return p;
}

/* ṡ of (S3) at the curve point p, and ∂ṡ/∂s */
static double slow_rate(const SyropeLaw *law, CurvePoint p, double strain, double strain_rate, double *d_slow)
{
    double K = law->alpha + law->beta * p.mean, B = law->ba_slow + law->ba_fast;
    *d_slow = (law->beta * p.dmean * (strain - p.strain) - K * p.dstrain) / B;
    return (K * (strain - p.strain) + law->ba_fast * strain_rate) / B;
}

/* the root s of (S5), g(s) = s − sⁿ − h ṡ(s) = 0: Newton, bisecting once the root is bracketed whenever a
 * Newton step leaves the bracket (g is continuous and piecewise smooth) */
static double solve_slow(const SyropeLaw *law, const WorkingCurve *wc, double strain, double strain_rate,
                         double committed, double h)
{
    double s = committed, lo = -INFINITY, hi = INFINITY;
    for (int it = 0; it < 200; it++) {
        double d, rate = slow_rate(law, point_at_slow(law, wc, s), strain, strain_rate, &d);
        double g = s - committed - h * rate, gp = 1.0 - h * d;
        if (g == 0.0)
            return s;
        if (g > 0.0)
            hi = s;
        else
            lo = s;
        double next = gp > 0.0 ? s - g / gp : NAN;
        if (!(next > lo && next < hi))
            next = (isfinite(lo) && isfinite(hi)) ? 0.5 * (lo + hi) : s - 2.0 * g;
        if (fabs(next - s) <= 1e-15 * fmax(fabs(s), 1e-3))
            return next;
        s = next;
    }
    return s;
}

/* the static law of T_max: the tension of the curve at ε, rounded off over ε_s at the working curve's
 * zero-tension strain (a C¹ slack switch, as materials.h) */
static SyropeForce rest_force(const SyropeLaw *law, const WorkingCurve *wc, double strain)
{
    CurveView c = curve_of_strain(law, wc, strain);
    SyropeForce r;
    double ds;
    clamped_interpolation(c.strain, c.tension, c.n, strain, &r.force, &r.stiffness);
    clamped_interpolation(c.strain, c.slow, c.n, strain, &r.slow, &ds);
    const double es = SLACK_SMOOTHING;
    if (c.tension[0] == 0.0 && strain < c.strain[0] + es) {
        double slope = (c.tension[1] - c.tension[0]) / (c.strain[1] - c.strain[0]), d = strain - c.strain[0] + es;
        r.force = d > 0.0 ? slope * d * d / (4.0 * es) : 0.0;
        r.stiffness = d > 0.0 ? slope * d / (2.0 * es) : 0.0;
    }
    r.damping = 0.0;
    r.mean = r.force;
    return r;
}

SyropeForce syrope_force(const SyropeLaw *law, double strain, double strain_rate, double slow_committed,
                         double tmax, double h)
{
    const WorkingCurve *wc = working_curve(law, tmax);
    if (wc->n < 0) {  /* a working curve along which the slow strain does not increase: no law */
        SyropeForce bad = {NAN, NAN, NAN, NAN, NAN};
        return bad;
    }
    if (isinf(h))
        return rest_force(law, wc, strain);
    double s = h > 0.0 ? solve_slow(law, wc, strain, strain_rate, slow_committed, h) : slow_committed;
    CurvePoint p = point_at_slow(law, wc, s);
    double d, rate = slow_rate(law, p, strain, strain_rate, &d);
    double K = law->alpha + law->beta * p.mean, B = law->ba_slow + law->ba_fast;
    double ds_de = 0.0, ds_dr = 0.0;
    if (h > 0.0) {
        double gp = 1.0 - h * d;
        ds_de = h * K / B / gp;
        ds_dr = h * law->ba_fast / B / gp;
    }
    double H, dH;
    tension_switch(strain, &H, &dH);
    SyropeForce r;
    r.force = H * p.mean + law->ba_slow * rate;                                                   /* S3 */
    r.stiffness = dH * p.mean + H * p.dmean * ds_de + law->ba_slow * (K / B + d * ds_de);
    r.damping = H * p.dmean * ds_dr + law->ba_slow * (law->ba_fast / B + d * ds_dr);
    r.slow = s;
    r.mean = p.mean;
    return r;
}

void syrope_initial_state(const SyropeLaw *law, double strain, double *slow, double *tmax)
{
    if (law->tmean0 >= 0.0) {  /* SYROPE IC: MoorDyn's state, whatever the strain */
        const WorkingCurve *wc = working_curve(law, law->tmax0);
        CurveView c = wc->n > 0 ? (CurveView){wc->n, wc->strain, wc->tension, wc->slow} : owc_view(law);
        double slope;
        clamped_interpolation(c.tension, c.slow, c.n, law->tmean0, slow, &slope);
        *tmax = wc->n > 0 ? law->tmax0 : fmax(law->tmax0, law->tmean0);
        if (wc->n < 0)
            *slow = NAN;
        return;
    }
    SyropeForce rest = syrope_force(law, strain, 0.0, 0.0, law->tmax0, INFINITY);
    *slow = rest.slow;
    *tmax = fmax(law->tmax0, rest.mean);
}

void syrope_response_at(const SyropeLaw *law, const double *strain, const double *strain_rate,
                        const double *slow, const double *tmax, int64_t n, double h, double *out)
{
    for (int64_t k = 0; k < n; k++) {
        SyropeForce f = syrope_force(law, strain[k], strain_rate[k], slow[k], tmax[k], h);
        out[5 * k] = f.force;
        out[5 * k + 1] = f.stiffness;
        out[5 * k + 2] = f.damping;
        out[5 * k + 3] = f.slow;
        out[5 * k + 4] = f.mean;
    }
}

void syrope_initial_state_at(const SyropeLaw *law, const double *strain, int64_t n, double *out)
{
    for (int64_t k = 0; k < n; k++)
        syrope_initial_state(law, strain[k], out + 2 * k, out + 2 * k + 1);
}
