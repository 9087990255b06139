/* The moment–curvature law of a line's bending (see bending_law.h). */
#include <math.h>

#include "bending_law.h"
#include "materials.h"

BendingLaw bending_law(const Lines *lines, int64_t cable)
{
    const LineSections *s = &lines->sections;
    BendingLaw law = {s->properties[cable].ei, NULL, NULL, 0};
    if (s->bending_start != NULL) {
        int64_t first = s->bending_start[cable];
        law.n = s->bending_start[cable + 1] - first;
        law.curvature = s->bending_curvature + first;
        law.moment = s->bending_moment + first;
    }
    return law;
}


Moment moment_at(const BendingLaw *law, double k)
{
    Moment r;
    if (law->n == 0) {
        r.moment = law->ei * k;
        r.secant = r.stiffness = law->ei;
        return r;
    }
    clamped_interpolation(law->curvature, law->moment, law->n, k, &r.moment, &r.stiffness);
    r.secant = k > 0.0 ? r.moment / k : r.stiffness;
    return r;
}

/* W(k) = ∫₀^k M(s) ds [J/m] */
double moment_energy(const BendingLaw *law, double k)
{
    if (law->n == 0)
        return 0.5 * law->ei * k * k;
    const double *x = law->curvature, *y = law->moment;
    int64_t n = law->n;
    double w = y[0] * (fmin(k, x[0]) - fmin(0.0, x[0]));  /* below the table: M = y₀ */
    for (int64_t i = 0; i + 1 < n && x[i] < k; i++) {
        double lo = fmax(x[i], 0.0), hi = fmin(x[i + 1], k);
        if (hi <= lo)
            continue;
        double slope = (y[i + 1] - y[i]) / (x[i + 1] - x[i]);
        w += (hi - lo) * (y[i] + slope * (0.5 * (lo + hi) - x[i]));
    }
    if (k > x[n - 1])
        w += y[n - 1] * (k - fmax(x[n - 1], 0.0));
    return w;
}

/* the smallest curvature k ≥ 0 [1/m] of moment M(k) = moment [N·m] (the inverse of the law), or −1 when the
 * law never reaches it (beyond an EI table's last moment, or on a constant stretch of it) */
double curvature_of_moment(const BendingLaw *law, double moment)
{
    if (law->n == 0)
        return law->ei > 0.0 ? moment / law->ei : -1.0;
    const double *x = law->curvature, *y = law->moment;
    for (int64_t i = 0; i + 1 < law->n; i++)
        if (y[i + 1] > y[i] && moment >= y[i] && moment <= y[i + 1])
            return x[i] + (moment - y[i]) * (x[i + 1] - x[i]) / (y[i + 1] - y[i]);
    return moment == 0.0 ? 0.0 : -1.0;
}

/* G(κ) = M(|κ|) κ/|κ| (the moment vector, ∂W/∂κ) and H = ∂G/∂κ = S I + (M' − S) κ̂ κ̂ᵀ */
void moment_vector(const BendingLaw *law, Vec3 kappa, Vec3 *G, Mat3 *H)
{
    double k = sqrt(dot3(kappa, kappa));
    Moment m = moment_at(law, k);
    *G = scale3(m.secant, kappa);
    if (H == NULL)
        return;
    *H = identity3(m.secant);
    if (k > 0.0 && m.stiffness != m.secant)
        *H = madd3((m.stiffness - m.secant) / (k * k), outer3(kappa, kappa), *H);
}


void vertex_energy(const BendingLaw *law, Vec3 m, Vec3 v, double h_bar, double sigma, bool want_hessian,
                          VertexEnergy *out)
{
    double c = (sigma - 1.0) * law->ei / (2.0 * h_bar);
    if (law->n == 0) {
        double EI = law->ei;
        out->energy = EI * (dot3(m, v) + sigma / (2.0 * h_bar) * dot3(v, v));
        out->Em = scale3(EI, v);
        out->Ev = scale3(EI, axpy3(sigma / h_bar, v, m));
        out->Emm = ZERO9;
        out->Emv = identity3(EI);
        out->Evv = identity3(EI * sigma / h_bar);
        return;
    }
    Vec3 kv = axpy3(1.0 / h_bar, v, m), Gv, Gm;
    Mat3 Hv, Hm;
    moment_vector(law, kv, &Gv, want_hessian ? &Hv : NULL);
    moment_vector(law, m, &Gm, want_hessian ? &Hm : NULL);
    out->energy = h_bar * (moment_energy(law, sqrt(dot3(kv, kv))) - moment_energy(law, sqrt(dot3(m, m))))
                  + c * dot3(v, v);
    out->Em = scale3(h_bar, axpy3(-1.0, Gm, Gv));
    out->Ev = axpy3(2.0 * c, v, Gv);
    if (!want_hessian)
        return;
    out->Emm = mscale3(h_bar, madd3(-1.0, Hm, Hv));
    out->Emv = Hv;
    out->Evv = madd3(1.0 / h_bar, Hv, identity3(2.0 * c));
}
