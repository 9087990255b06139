/* External and inertial loads at a quadrature point (see loads.h). */
#include <math.h>

#include "loads.h"

/* ρ₀A ü plus, on the wetted fraction s, the added mass M_a = m_n (I − t⊗t) + m_t t⊗t on the relative
 * acceleration ü − a_f and MoorDyn's Froude–Krylov force −m_d a_f (loads.h); *wet_part = ∂f_φ/∂s */
ALWAYS_INLINE PointLoad inertia(Vec3 aq, Vec3 af, Vec3 t, double jn, double m, double m_n, double m_t, double m_d,
                                double wet, double dm, Coefficients c, Vec3 *wet_part)
{
    PointLoad r;
    Vec3 ar = axpy3(-1.0, af, aq);
    double ta = dot3(t, ar);
    double dmt = m_t - m_n;
    r.f_phi = axpy3(dm * (m + wet * m_n), aq, scale3(dm * wet * dmt * ta, t));
    r.f_phi = axpy3(-dm * wet * (m_n + m_d), af, r.f_phi);
    *wet_part = axpy3(dm * m_n, ar, axpy3(-dm * m_d, af, scale3(dm * dmt * ta, t)));
    if (c.cK == 0.0 && c.cC == 0.0 && c.cM == 0.0) {   /* the residual alone (its tangent is never read) */
        r.G_pp = ZERO9;
        r.G_px = ZERO9;
        return r;
    }
    Mat3 tt = outer3(t, t);
    r.G_pp = mscale3(c.cM * dm, madd3(wet * dmt, tt, identity3(m + wet * m_n)));
    if (dmt == 0.0 || c.cK == 0.0 || wet == 0.0) {
        r.G_px = ZERO9;
        return r;
    }
    /* ∂/∂t of (t·a_r) t, projected by (I − t⊗t)/|j|: t_c a_d + (t·a_r) δ_cd − 2 (t·a_r) t_c t_d */
    Mat3 S = madd3(-2.0 * ta, tt, madd3(1.0, outer3(t, ar), identity3(ta)));
    r.G_px = mscale3(c.cK * dm * wet * dmt / jn, S);
    return r;
}

/* Eq. 21 along the seabed normal: F = k δ − c v_n s(δ) for the penetration δ and the velocity v_n along
 * the normal, rounded off over ``smoothing`` δ_s so that Newton does not cycle between contact states:
 * the damping is phased in by the C¹ step s(δ) = 3u² − 2u³, u = min(δ/δ_s, 1), and the spring is the C¹
 * blend k (δ + δ_s/2)²/(2δ_s) for |δ| < δ_s/2 (exactly k δ deeper than δ_s/2). */
ALWAYS_INLINE SeabedNormal seabed_normal(double pen, double vn, double k, double c, double smoothing)
{
    SeabedNormal r = {0.0, 0.0, 0.0};
    double h = 0.5 * smoothing;
    if (pen <= -h || (smoothing == 0.0 && pen <= 0.0))
        return r;
    double fk, dk, s, ds;
    if (pen < h) {
        double d = pen + h;
        fk = k * d * d / (2.0 * smoothing);
        dk = k * d / smoothing;
    } else {
        fk = k * pen;
        dk = k;
    }
    if (pen <= 0.0) {
        s = 0.0;
        ds = 0.0;
    } else if (smoothing > 0.0 && pen < smoothing) {
        double u = pen / smoothing;
        s = u * u * (3.0 - 2.0 * u);
        ds = 6.0 * u * (1.0 - u) / smoothing;
    } else {
        s = 1.0;
        ds = 0.0;
    }
    r.force = fk - c * vn * s;
    r.d_penetration = dk - c * vn * ds;
    r.d_velocity = -c * s;
    return r;
}

/* the cell of ``axis`` (n values) holding v, as (i0, i1, f): v ≈ (1 − f) axis[i0] + f axis[i1], clamped
 * outside (i0 = i1, f = 0) */
static ALWAYS_INLINE void axis_cell(const double *axis, int64_t n, double v, int64_t *i0, int64_t *i1, double *f)
{
    if (n == 1 || v <= axis[0]) {
        *i0 = *i1 = 0;
        *f = 0.0;
        return;
    }
    if (v >= axis[n - 1]) {
        *i0 = *i1 = n - 1;
        *f = 0.0;
        return;
    }
    int64_t lo = 0, hi = n - 1;
    while (hi - lo > 1) {
        int64_t mid = (lo + hi) / 2;
        if (axis[mid] <= v)
            lo = mid;
        else
            hi = mid;
    }
    *i0 = lo;
    *i1 = hi;
    *f = (v - axis[lo]) / (axis[hi] - axis[lo]);
}

/* the seabed at (x, y): the bilinear surface of the grid (slopes and twist 0 along an axis where the point
 * is outside the grid, as MoorDyn-F), or the flat plane z = flat_z when there is no grid */
ALWAYS_INLINE SeabedPoint seabed_at(const Bathymetry *bed, double flat_z, double x, double y)
{
    SeabedPoint r = {flat_z, 0.0, 0.0, 0.0};
    if (bed->nx == 0)
        return r;
    int64_t i0, i1, j0, j1;
    double fx, fy;
    axis_cell(bed->x, bed->nx, x, &i0, &i1, &fx);
    axis_cell(bed->y, bed->ny, y, &j0, &j1, &fy);
    int64_t ny = bed->ny;
    double c00 = bed->z[i0 * ny + j0], c01 = bed->z[i0 * ny + j1];
    double c10 = bed->z[i1 * ny + j0], c11 = bed->z[i1 * ny + j1];
    double dx = bed->x[i1] - bed->x[i0], dy = bed->y[j1] - bed->y[j0];
    double at_y0 = c00 * (1.0 - fx) + c10 * fx, at_y1 = c01 * (1.0 - fx) + c11 * fx;
    r.z = at_y0 * (1.0 - fy) + at_y1 * fy;
    if (dx > 0.0)
        r.slope_x = ((c10 * (1.0 - fy) + c11 * fy) - (c00 * (1.0 - fy) + c01 * fy)) / dx;
    if (dy > 0.0)
        r.slope_y = (at_y1 - at_y0) / dy;
    if (dx > 0.0 && dy > 0.0)
        r.twist = (c11 - c10 - c01 + c00) / (dx * dy);
    return r;
}

/* MoorDyn's seabed friction (saturated damping) per unit reference length, along the seabed:
 * f = −F w/|w| with F = a |w| while a |w| ≤ s μ |F_n|, else F = μ |F_n| (MoorDyn's StatDynFricScale s: the
 * static limit s μ |F_n| held by the damping, the kinetic one beyond; s = 1 is F = min(a |w|, μ |F_n|)),
 * w = u̇ − (u̇·n) n the velocity along the seabed (or, for MoorDyn-F's split friction, its transverse or axial
 * part) and F_n the normal force [N/m]; ``a`` = μ·FricDamp / (MoorDyn's node length) [N·s/m²]. The switch is
 * rounded off (C¹) over ±FRICTION_BLEND (of μ |F_n|) about s (over ±s/2 when s is below 2 FRICTION_BLEND).
 * ``dw_dv``, ``dw_dx``, ``dw_dj`` are ∂w/∂u̇, ∂w/∂x and ∂w/∂j (through the line's tangent), ``dfn_dv``,
 * ``dfn_dx`` the gradients of F_n. Returns f_φ, G_φφ and G_φψ. */
static void friction_profile(double ratio, double scale, double *h, double *dh)
{
    double w = scale < 2.0 * FRICTION_BLEND ? 0.5 * scale : FRICTION_BLEND;
    if (ratio >= scale + w) {
        *h = 1.0;
        *dh = 0.0;
    } else if (scale == 1.0) {  /* the quadratic blend of min(r, 1) */
        double e = ratio - (1.0 - w);
        *h = ratio - e * e / (4.0 * w);
        *dh = 1.0 - e / (2.0 * w);
    } else {  /* the cubic Hermite from (s − w, s − w, slope 1) to (s + w, 1, slope 0) */
        double L = 2.0 * w, u = (ratio - (scale - w)) / L, y0 = scale - w;
        *h = (2 * u * u * u - 3 * u * u + 1) * y0 + (u * u * u - 2 * u * u + u) * L + (-2 * u * u * u + 3 * u * u);
        *dh = ((6 * u * u - 6 * u) * y0 + (3 * u * u - 4 * u + 1) * L + (-6 * u * u + 6 * u)) / L;
    }
}

static ALWAYS_INLINE PointLoad seabed_friction(Vec3 w, Mat3 dw_dv, Mat3 dw_dx, Mat3 dw_dj, double fn, Vec3 dfn_dv,
                                               Vec3 dfn_dx, double mu, double a, double scale, double dm,
                                               Coefficients c)
{
    PointLoad r = {ZERO3, ZERO9, ZERO9};
    double fmax = mu * fabs(fn);
    if (fmax <= 0.0 || a <= 0.0)
        return r;
    double sgn = fn > 0.0 ? 1.0 : -1.0;
    double sh = sqrt(dot3(w, w));
    double ratio = a * sh / fmax;
    double lo = scale - (scale < 2.0 * FRICTION_BLEND ? 0.5 * scale : FRICTION_BLEND);
    if (ratio <= lo) {  /* linear damping: f = −a w, smooth through w = 0 */
        r.f_phi = scale3(dm * a, w);
        r.G_pp = madd3(c.cC * dm * a, dw_dv, mscale3(c.cK * dm * a, dw_dx));
        r.G_px = mscale3(c.cK * dm * a, dw_dj);
        return r;
    }
    double h, dh;
    friction_profile(ratio, scale, &h, &dh);
    double F = fmax * h;
    double dF_ds = a * dh;              /* ∂F/∂|w| */
    double dF_dfmax = h - ratio * dh;   /* ∂F/∂F_max */
    Vec3 e = scale3(1.0 / sh, w);
    r.f_phi = scale3(dm * F, e);        /* −(−F ê) per reference length: residual sign */
    /* ∂(F ê)/∂w = F'(s) ê êᵀ + (F/s)(I − ê êᵀ);  through F_max = μ|F_n|: its gradients */
    Mat3 ee = outer3(e, e);
    Mat3 Dw = madd3(dF_ds - F / sh, ee, identity3(F / sh));
    double cz = dF_dfmax * mu * sgn;
    Mat3 Gv = madd3(cz, outer3(e, dfn_dv), mmul3(Dw, dw_dv));
    Mat3 Gx = madd3(cz, outer3(e, dfn_dx), mmul3(Dw, dw_dx));
    r.G_pp = madd3(c.cC * dm, Gv, mscale3(c.cK * dm, Gx));
    r.G_px = mscale3(c.cK * dm, mmul3(Dw, dw_dj));
    return r;
}

/* MoorDyn-F's friction of the in-plane velocity w: its axial part w_a = (w·t) t along the line's unit tangent t
 * (MoorDyn-F's node tangent q, not projected on the seabed) and its transverse part w_t = w − w_a, each
 * saturated on its own (MU_KA and MU_KT) and added; ∂t/∂j = (I − t tᵀ)/|j| */
static ALWAYS_INLINE PointLoad split_friction(Vec3 w, Mat3 dw_dv, Mat3 dw_dx, Vec3 t, double jn, double fn,
                                              Vec3 dfn_dv, Vec3 dfn_dx, Friction fr, double dm, Coefficients c)
{
    double wt = dot3(w, t);
    Mat3 tt = outer3(t, t), it = madd3(-1.0, tt, identity3(1.0));
    /* ∂w_a/∂j = (t ⊗ w + (w·t) I)(I − t tᵀ)/|j| */
    Mat3 da_dj = mscale3(1.0 / jn, mmul3(madd3(1.0, outer3(t, w), identity3(wt)), it));
    Vec3 wa = scale3(wt, t), wp = axpy3(-wt, t, w);
    PointLoad a = seabed_friction(wa, mmul3(tt, dw_dv), mmul3(tt, dw_dx), da_dj, fn, dfn_dv, dfn_dx, fr.mu_axial,
                                  fr.damping_axial, fr.static_scale, dm, c);
    PointLoad p = seabed_friction(wp, mmul3(it, dw_dv), mmul3(it, dw_dx), mscale3(-1.0, da_dj), fn, dfn_dv, dfn_dx,
                                  fr.mu, fr.damping, fr.static_scale, dm, c);
    PointLoad r;
    r.f_phi = axpy3(1.0, a.f_phi, p.f_phi);
    r.G_pp = madd3(1.0, a.G_pp, p.G_pp);
    r.G_px = madd3(1.0, a.G_px, p.G_px);
    return r;
}

/* ∂n/∂b_x (k = 0) or ∂n/∂b_y (k = 1) of n = (−b_x, −b_y, 1)/N, N = √(1 + b_x² + b_y²) */
static ALWAYS_INLINE Vec3 normal_by_slope(Vec3 n, double N, double slope, int k)
{
    Vec3 d = scale3(-slope / (N * N), n);
    d.c[k] -= 1.0 / N;
    return d;
}

/* Eq. 21 on the seabed b(x, y): by default (MoorDyn-F's contact) the force F n along the upward normal
 * n for the penetration δ = (b − z) n_z (the distance below the local tangent plane) and the normal
 * velocity v_n = u̇·n, plus the friction along the seabed (seabed_friction); with ``vertical``
 * (MoorDyn-C's contact) n = e_z and δ = b − z whatever the slope, and the friction is horizontal. On a
 * flat seabed the two are the same. Returns f_φ and G_φφ. */
ALWAYS_INLINE PointLoad seabed_contact(Vec3 xq, Vec3 vq, Vec3 t, double jn, SeabedPoint bed, bool vertical,
                                       double k, double c, double smoothing, Friction fr, double dm, Coefficients co)
{
    PointLoad r = {ZERO3, ZERO9, ZERO9};
    double sx = vertical ? 0.0 : bed.slope_x, sy = vertical ? 0.0 : bed.slope_y;
    double N = 1.0;   /* on a level seabed, n = e_z: the values of the general expressions, exactly */
    Vec3 n = vec3(-sx, -sy, 1.0);
    if (sx != 0.0 || sy != 0.0) {
        N = sqrt(1.0 + sx * sx + sy * sy);
        n = vec3(-sx / N, -sy / N, 1.0 / N);
    }
    double height = bed.z - xq.c[2];
    double pen = height * n.c[2];
    double vn = dot3(vq, n);
    SeabedNormal fn = seabed_normal(pen, vn, k, c, smoothing);
    if (fn.force == 0.0 && fn.d_penetration == 0.0)
        return r;
    r.f_phi = scale3(-dm * fn.force, n);
    bool want = co.cK != 0.0 || co.cC != 0.0;
    bool flat = sx == 0.0 && sy == 0.0 && (vertical || bed.twist == 0.0);
    /* ∂n/∂x, ∂n/∂y (columns of Dn) through the twist of the bilinear surface */
    Vec3 dn_dx = flat ? ZERO3 : scale3(bed.twist, normal_by_slope(n, N, sy, 1));
    Vec3 dn_dy = flat ? ZERO3 : scale3(bed.twist, normal_by_slope(n, N, sx, 0));
    /* ∇δ = (b_x n_z + h ∂n_z/∂x, b_y n_z + h ∂n_z/∂y, −n_z), ∇v_n = (u̇·∂n/∂x, u̇·∂n/∂y, 0) */
    Vec3 dpen = vec3(bed.slope_x * n.c[2] + height * dn_dx.c[2], bed.slope_y * n.c[2] + height * dn_dy.c[2],
                     -n.c[2]);
    Vec3 dvn = vec3(dot3(vq, dn_dx), dot3(vq, dn_dy), 0.0);
    Vec3 dfn_dx = axpy3(fn.d_penetration, dpen, scale3(fn.d_velocity, dvn));
    Vec3 dfn_dv = scale3(fn.d_velocity, n);
    Mat3 Dn = ZERO9;
    for (int i = 0; i < 3; i++) {
        Dn.m[3 * i] = dn_dx.c[i];
        Dn.m[3 * i + 1] = dn_dy.c[i];
    }
    if (want)   /* ∂(−F n) = −n ⊗ ∇F − F ∂n */
        r.G_pp = madd3(-co.cK * dm, madd3(1.0, outer3(n, dfn_dx), mscale3(fn.force, Dn)),
                       mscale3(-co.cC * dm, outer3(n, dfn_dv)));
    if ((fr.mu > 0.0 || (fr.split && fr.mu_axial > 0.0)) && fn.force != 0.0) {
        /* w = u̇ − v_n n: ∂w/∂u̇ = I − n⊗n, ∂w/∂x = −n ⊗ ∇v_n − v_n ∂n */
        Vec3 w = axpy3(-vn, n, vq);
        Mat3 dw_dv = madd3(-1.0, outer3(n, n), identity3(1.0));
        Mat3 dw_dx = madd3(-1.0, outer3(n, dvn), mscale3(-vn, Dn));
        PointLoad f = fr.split ? split_friction(w, dw_dv, dw_dx, t, jn, fn.force, dfn_dv, dfn_dx, fr, dm, co)
                               : seabed_friction(w, dw_dv, dw_dx, ZERO9, fn.force, dfn_dv, dfn_dx, fr.mu, fr.damping,
                                                 fr.static_scale, dm, co);
        r.f_phi = axpy3(1.0, f.f_phi, r.f_phi);
        if (want) {
            r.G_pp = madd3(1.0, f.G_pp, r.G_pp);
            r.G_px = madd3(1.0, f.G_px, r.G_px);
        }
    }
    return r;
}

/* whether the water has a current (a still profile is one row of zero velocity) */
bool water_moves(const Water *water)
{
    const double *u = water->velocity;
    return water->n > 1 || u[0] != 0.0 || u[1] != 0.0 || u[2] != 0.0;
}

/* the steady current U(z) and dU/dz, linear between table rows and constant outside */
ALWAYS_INLINE CurrentSample current_at(const Water *water, double z)
{
    int64_t n = water->n;
    const double *zs = water->z, *u = water->velocity;
    CurrentSample r = {ZERO3, ZERO3};
    if (n == 1 || z <= zs[0]) {
        r.U = vec3(u[0], u[1], u[2]);
        return r;
    }
    if (z >= zs[n - 1]) {
        r.U = vec3(u[3 * (n - 1)], u[3 * (n - 1) + 1], u[3 * (n - 1) + 2]);
        return r;
    }
    int64_t k = 0;
    while (zs[k + 1] < z)
        k++;
    double h = zs[k + 1] - zs[k];
    double w = (z - zs[k]) / h;
    const double *lo = u + 3 * k, *hi = u + 3 * (k + 1);
    for (int c = 0; c < 3; c++) {
        r.U.c[c] = (1.0 - w) * lo[c] + w * hi[c];
        r.dU_dz.c[c] = (hi[c] - lo[c]) / h;
    }
    return r;
}

/* Morison drag against the relative velocity v_r = U − u̇ (Eqs. 22–26), normal and tangential:
 * f = c_n |v_rn| v_rn + c_t |v_rt| v_rt per unit deformed length when ``stretched`` (MoorDyn's choice:
 * drag on the stretched segment), else per unit reference length (the paper's weak form). */
ALWAYS_INLINE PointLoad drag(Vec3 vq, CurrentSample current, Vec3 t, double stretch, double jn, double J,
                             double c_n, double c_t, bool stretched, double dm, Coefficients c)
{
    PointLoad r = {ZERO3, ZERO9, ZERO9};
    Vec3 vr = axpy3(-1.0, vq, current.U);
    double s = dot3(vr, t);
    Vec3 w = axpy3(-s, t, vr);
    double wn = sqrt(dot3(w, w));
    double abs_s = fabs(s);
    Vec3 f = axpy3(c_n * wn, w, scale3(c_t * abs_s * s, t));
    double meas = dm * (stretched ? stretch : 1.0);
    r.f_phi = scale3(-meas, f);
    if (c.cK == 0.0 && c.cC == 0.0)
        return r;
    Mat3 ww = wn > 0.0 ? mscale3(1.0 / wn, outer3(w, w)) : ZERO9;
    Mat3 tt = outer3(t, t);
    Mat3 Dw = mscale3(c_n, madd3(1.0, ww, identity3(wn)));                             /* ∂f/∂w */
    Mat3 Dvr = madd3(2.0 * c_t * abs_s, tt,
                     mscale3(c_n, madd3(1.0, ww, madd3(-wn, tt, identity3(wn)))));    /* ∂f/∂v_r */
    /* v_r = U(z) − u̇: ∂/∂u̇ = −Dvr, ∂/∂z = Dvr dU/dz (column z) */
    Vec3 DvrdU = matvec3(Dvr, current.dU_dz);
    r.G_pp = madd3(c.cC * meas, Dvr, mscale3(-c.cK * meas, outer3(DvrdU, vec3(0.0, 0.0, 1.0))));
    if (c.cK == 0.0)
        return r;
    /* ∂f/∂t = −(Dw t) ⊗ v_r − s Dw + c_t (2|s| t ⊗ v_r + |s| s I), then projected by (I − t⊗t)/|j| */
    Mat3 dfdt = madd3(c_t, madd3(2.0 * abs_s, outer3(t, vr), identity3(abs_s * s)),
                      madd3(-1.0, outer3(matvec3(Dw, t), vr), mscale3(-s, Dw)));
    Mat3 proj = madd3(-1.0, outer3(matvec3(dfdt, t), t), dfdt);
    r.G_px = mscale3(-c.cK * meas / jn, proj);
    if (stretched)
        r.G_px = madd3(-c.cK * dm / J, outer3(f, t), r.G_px);
    return r;
}
