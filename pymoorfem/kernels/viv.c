/* MoorDyn's cross-flow VIV lift (see viv.h). Its derivatives are carried as dual numbers over the point's
 * local variables: j = x' (slots 0–2), the height z (3), ẋ (4–6) and ẍ (7–9). */
#include <math.h>

#include "viv.h"

#define VIV_SLOTS 10
#define SLOT_J 0
#define SLOT_Z 3
#define SLOT_V 4
#define SLOT_A 7
/* below this fraction of |v_n| the line's cross-flow motion counts as rest: the phase of (L2) keeps its
 * value but its derivatives are damped (atan2 has none at the origin) */
#define REST_FRACTION 1e-9
#define PHASE_NEWTON_STEPS 50
#define VIV_TWO_PI 6.28318530717958647692

typedef struct {
    double v, d[VIV_SLOTS];
} Dual;

typedef struct {
    Dual c[3];
} DualVec;

static Dual constant(double v)
{
    Dual r;
    r.v = v;
    for (int i = 0; i < VIV_SLOTS; i++)
        r.d[i] = 0.0;
    return r;
}

static Dual variable(double v, int slot)
{
    Dual r = constant(v);
    r.d[slot] = 1.0;
    return r;
}

/* a x + b y */
static Dual combine(double a, Dual x, double b, Dual y)
{
    Dual r;
    r.v = a * x.v + b * y.v;
    for (int i = 0; i < VIV_SLOTS; i++)
        r.d[i] = a * x.d[i] + b * y.d[i];
    return r;
}

static Dual mul(Dual x, Dual y)
{
    Dual r;
    r.v = x.v * y.v;
    for (int i = 0; i < VIV_SLOTS; i++)
        r.d[i] = x.d[i] * y.v + x.v * y.d[i];
    return r;
}

/* f(x) with f(x.v) = value and f'(x.v) = slope */
static Dual chain(Dual x, double value, double slope)
{
    Dual r;
    r.v = value;
    for (int i = 0; i < VIV_SLOTS; i++)
        r.d[i] = slope * x.d[i];
    return r;
}

static Dual dot(DualVec a, DualVec b)
{
    return combine(1.0, combine(1.0, mul(a.c[0], b.c[0]), 1.0, mul(a.c[1], b.c[1])), 1.0, mul(a.c[2], b.c[2]));
}

static DualVec cross(DualVec a, DualVec b)
{
    DualVec r;
    r.c[0] = combine(1.0, mul(a.c[1], b.c[2]), -1.0, mul(a.c[2], b.c[1]));
    r.c[1] = combine(1.0, mul(a.c[2], b.c[0]), -1.0, mul(a.c[0], b.c[2]));
    r.c[2] = combine(1.0, mul(a.c[0], b.c[1]), -1.0, mul(a.c[1], b.c[0]));
    return r;
}

static DualVec scaled(Dual s, DualVec a)
{
    DualVec r;
    for (int i = 0; i < 3; i++)
        r.c[i] = mul(s, a.c[i]);
    return r;
}

static DualVec variables(Vec3 x, int slot)
{
    DualVec r;
    for (int i = 0; i < 3; i++)
        r.c[i] = variable(x.c[i], slot + i);
    return r;
}

/* atan2(y, x), its derivatives damped below the radius ``rest`` */
static Dual phase_of(Dual y, Dual x, double rest)
{
    Dual r;
    double den = x.v * x.v + y.v * y.v + rest * rest;
    r.v = atan2(y.v, x.v);
    for (int i = 0; i < VIV_SLOTS; i++)
        r.d[i] = (x.v * y.d[i] - y.v * x.d[i]) / den;
    return r;
}

/* the flow quantities of (L1–L3) at a point */
typedef struct {
    DualVec lift_direction;   /* t × v_n [m/s] */
    Dual speed;               /* |v_n| [m/s] */
    Dual motion_phase;        /* φ_ẏ [rad] */
    double cross_velocity, cross_acceleration;   /* ẏ, ÿ */
} Flow;

static Flow flow_at(const VivLaw *law, VivState s, VivKinematics k)
{
    Flow f;
    DualVec j = variables(k.j, SLOT_J), v = variables(k.v, SLOT_V), a = variables(k.a, SLOT_A);
    Dual z = variable(0.0, SLOT_Z);
    Dual jn = chain(dot(j, j), sqrt(dot3(k.j, k.j)), 0.5 / sqrt(dot3(k.j, k.j)));
    Dual inv = chain(jn, 1.0 / jn.v, -1.0 / (jn.v * jn.v));
    DualVec t = scaled(inv, j), vr;
    for (int i = 0; i < 3; i++)
        vr.c[i] = combine(1.0, combine(1.0, constant(k.U.c[i]), k.dU_dz.c[i], z), -1.0, v.c[i]);
    Dual along = dot(vr, t);
    DualVec vn;
    for (int i = 0; i < 3; i++)
        vn.c[i] = combine(1.0, vr.c[i], -1.0, mul(along, t.c[i]));
    Dual sq = dot(vn, vn);
    f.speed = chain(sq, sqrt(sq.v), sq.v > 0.0 ? 0.5 / sqrt(sq.v) : 0.0);
    f.lift_direction = cross(t, vn);
    f.motion_phase = constant(0.0);
    f.cross_velocity = f.cross_acceleration = 0.0;
    if (!(f.speed.v > 0.0))
        return f;
    DualVec y = scaled(chain(f.speed, 1.0 / f.speed.v, -1.0 / (f.speed.v * f.speed.v)), f.lift_direction);
    Dual yd = dot(v, y), ydd = dot(a, y);
    f.cross_velocity = yd.v;
    f.cross_acceleration = ydd.v;
    Dual ratio;   /* σ_ÿ/σ_ẏ */
    if (s.velocity_square > 0.0 && s.acceleration_square > 0.0)
        ratio = constant(sqrt(s.acceleration_square / s.velocity_square));
    else
        ratio = combine(VIV_TWO_PI * law->centre / law->diameter, f.speed, 0.0, f.speed);
    f.motion_phase = phase_of(combine(-1.0, ydd, 0.0, ydd), mul(ratio, yd), REST_FRACTION * ratio.v * f.speed.v);
    return f;
}

/* g(φ) = 2π (|v_n|/d) (cF + dF sin(φ_ẏ − φ)) of (L3) and dg/dφ, at the values of the flow */
static double phase_rate(const VivLaw *law, const Flow *f, double phase, double *slope)
{
    double w = VIV_TWO_PI * f->speed.v / law->diameter;
    *slope = -w * law->spread * cos(f->motion_phase.v - phase);
    return w * (law->centre + law->spread * sin(f->motion_phase.v - phase));
}

/* the root of (L4), φ − φⁿ − h g(φ) = 0, in its bracket φⁿ + h w (cF ∓ dF): Newton, bisection when a step
 * leaves the bracket; F' = 1 − h dg/dφ into *derivative */
static double solve_phase(const VivLaw *law, const Flow *f, double start, double h, double *derivative)
{
    double w = VIV_TWO_PI * f->speed.v / law->diameter, slope;
    double lo = start + h * w * (law->centre - law->spread), hi = start + h * w * (law->centre + law->spread);
    double phase = start + h * phase_rate(law, f, start, &slope);
    for (int it = 0; it < PHASE_NEWTON_STEPS; it++) {
        double residual = phase - start - h * phase_rate(law, f, phase, &slope);
        double dF = 1.0 - h * slope;
        if (residual > 0.0)
            hi = phase;
        else
            lo = phase;
        double next = dF > 0.0 ? phase - residual / dF : 0.5 * (lo + hi);
        if (!(next > lo && next < hi))
            next = 0.5 * (lo + hi);
        if (fabs(next - phase) <= 1e-14 * (1.0 + fabs(phase)) || hi - lo <= 1e-14 * (1.0 + fabs(phase))) {
            phase = next;
            break;
        }
        phase = next;
    }
    phase_rate(law, f, phase, &slope);
    *derivative = 1.0 - h * slope;
    return phase;
}

/* φ of (L4) as a dual number: the root, and dφ = h ∂g/∂u / F' (the implicit function theorem) */
static Dual phase_after(const VivLaw *law, const Flow *f, double start, double h)
{
    if (h == 0.0)
        return constant(start);
    double derivative;
    double phase = solve_phase(law, f, start, h, &derivative);
    Dual shift = f->motion_phase;
    shift.v -= phase;
    Dual g = mul(combine(VIV_TWO_PI / law->diameter, f->speed, 0.0, f->speed),
                 combine(1.0, constant(law->centre), law->spread, chain(shift, sin(shift.v), cos(shift.v))));
    Dual r = combine(h / derivative, g, 0.0, g);
    r.v = phase;
    return r;
}

PointLoad viv_load(const VivLaw *law, VivState state, VivKinematics k, double h, double scale, Coefficients c,
                   double *phase)
{
    PointLoad r = {ZERO3, ZERO9, ZERO9};
    Flow f = flow_at(law, state, k);
    Dual ph = phase_after(law, &f, state.phase, h);
    *phase = ph.v;
    Dual amplitude = mul(combine(law->lift, f.speed, 0.0, f.speed), chain(ph, cos(ph.v), -sin(ph.v)));
    DualVec lift = scaled(amplitude, f.lift_direction);
    for (int i = 0; i < 3; i++) {
        r.f_phi.c[i] = -scale * lift.c[i].v;
        for (int d = 0; d < 3; d++) {
            r.G_px.m[3 * i + d] = -scale * c.cK * lift.c[i].d[SLOT_J + d];
            r.G_pp.m[3 * i + d] = -scale * (c.cC * lift.c[i].d[SLOT_V + d] + c.cM * lift.c[i].d[SLOT_A + d]);
        }
        r.G_pp.m[3 * i + 2] += -scale * c.cK * lift.c[i].d[SLOT_Z];
    }
    return r;
}

VivState viv_advance(const VivLaw *law, VivState state, VivKinematics k, double h, double memory)
{
    Flow f = flow_at(law, state, k);
    VivState next = state;
    double derivative;
    next.phase = h == 0.0 ? state.phase : solve_phase(law, &f, state.phase, h, &derivative);
    double keep = memory / (memory + h), take = h / (memory + h);
    next.velocity_square = keep * state.velocity_square + take * f.cross_velocity * f.cross_velocity;
    next.acceleration_square = keep * state.acceleration_square + take * f.cross_acceleration * f.cross_acceleration;
    return next;
}

void viv_lift_at(const VivLaw *law, const double *tangent, const double *relative_velocity, const double *phase,
                 int64_t n, double *out)
{
    for (int64_t k = 0; k < n; k++) {
        Vec3 t = vec3(tangent[3 * k], tangent[3 * k + 1], tangent[3 * k + 2]);
        Vec3 vr = vec3(relative_velocity[3 * k], relative_velocity[3 * k + 1], relative_velocity[3 * k + 2]);
        Vec3 vn = axpy3(-dot3(vr, t), t, vr);
        Vec3 f = scale3(law->lift * sqrt(dot3(vn, vn)) * cos(phase[k]), cross3(t, vn));
        for (int i = 0; i < 3; i++)
            out[3 * k + i] = f.c[i];
    }
}

void viv_phase_at(const VivLaw *law, const double *tangent, const double *water, const double *velocity,
                  const double *acceleration, const double *phase, const double *velocity_square,
                  const double *acceleration_square, int64_t n, double h, double *out)
{
    for (int64_t k = 0; k < n; k++) {
        VivKinematics kin;
        kin.j = vec3(tangent[3 * k], tangent[3 * k + 1], tangent[3 * k + 2]);
        kin.v = vec3(velocity[3 * k], velocity[3 * k + 1], velocity[3 * k + 2]);
        kin.a = vec3(acceleration[3 * k], acceleration[3 * k + 1], acceleration[3 * k + 2]);
        kin.U = vec3(water[3 * k], water[3 * k + 1], water[3 * k + 2]);
        kin.dU_dz = ZERO3;
        VivState s = {phase[k], velocity_square[k], acceleration_square[k]};
        Flow f = flow_at(law, s, kin);
        double derivative;
        out[k] = h == 0.0 ? phase[k] : solve_phase(law, &f, phase[k], h, &derivative);
    }
}
