/* The weak form of cables (see cable.h). */
#include <math.h>
#include <string.h>

#include "bending.h"
#include "cable.h"
#include "viscoelastic.h"
#include "viv.h"
#include "materials.h"
#include "kinematics.h"

/* the stretch Λ = |j|/|J| (Eq. 10), |j| and the unit tangent t = j/|j| (Eq. 7) */
typedef struct {
    double stretch, jn;
    Vec3 t;
} Stretch;

/* N = N(Λ) + BA Λ̇ [N], f_ψ = N t dr and G_ψψ */
typedef struct {
    double N;
    Vec3 f_psi;
    Mat3 G_ss;
} AxialTerm;

/* the element buffers of one assembly: Re[3a + c] and Ke[(a (p+1) + b) 9 + 3c + d] */
typedef struct {
    double Re[3 * MAX_NODES_PER_ELEMENT];
    double Ke[MAX_NODES_PER_ELEMENT * MAX_NODES_PER_ELEMENT * 9];
} ElementBuffers;

static AxialLaw law_of(const LineSections *sections, int64_t cable)
{
    const Section *sec = &sections->properties[cable];
    int64_t c0 = sections->curve_start[cable], c1 = sections->curve_start[cable + 1];
    AxialLaw law = {sec->law, sec->ea, sections->curve_strain + c0, sections->curve_tension + c0, c1 - c0};
    return law;
}

static Stretch stretch_and_tangent(Vec3 j, double J)
{
    Stretch s;
    s.jn = sqrt(j.c[0] * j.c[0] + j.c[1] * j.c[1] + j.c[2] * j.c[2]);
    double inv = 1.0 / s.jn;
    s.stretch = s.jn / J;
    s.t = vec3(j.c[0] * inv, j.c[1] * inv, j.c[2] * inv);
    return s;
}

/* N [N], dN/dΛ [N] and dN/dΛ̇ [N·s] at a quadrature point */
typedef struct {
    double force, stiffness, damping;
} AxialResponse;

/* the material law plus its internal damping N(Λ) + BA Λ̇ (or + N_d(Λ̇) of a BA curve), or the viscoelastic
 * or Syrope rate law of point ``point`` (viscoelastic.h, syrope.h) over the lines' relaxation step ``h`` [s] */
static ALWAYS_INLINE AxialResponse axial_response(const Lines *lines, int64_t cable, const AxialLaw *law,
                                                  double ba, int64_t point, double stretch, double rate,
                                                  double h)
{
    AxialResponse r;
    if (law->law == LAW_VISCOELASTIC) {
        const ViscoelasticLaw *ve = &lines->rate_laws.laws[cable];
        ViscoelasticForce f = viscoelastic_force(ve, law->ea, ba, stretch - 1.0, rate,
                                                 lines->rate_laws.slow_strain[point], h);
        r.force = f.force;
        r.stiffness = f.stiffness;
        r.damping = f.damping;
        return r;
    }
    if (law->law == LAW_SYROPE) {
        SyropeForce f = syrope_force(&lines->rate_laws.syrope[cable], stretch - 1.0, rate,
                                     lines->rate_laws.slow_strain[point], lines->rate_laws.peak_tension[point], h);
        r.force = f.force;
        r.stiffness = f.stiffness;
        r.damping = f.damping;
        return r;
    }
    AxialForce f = axial_force(law, stretch);
    r.force = f.force + ba * rate;
    r.stiffness = f.stiffness;
    r.damping = ba;
    const int64_t *d0 = lines->rate_laws.damping_start;
    if (d0[cable + 1] - d0[cable] >= 2) {  /* a BA curve instead of BA */
        double value, slope;
        damping_curve(lines->rate_laws.damping_rate + d0[cable], lines->rate_laws.damping_force + d0[cable],
                      d0[cable + 1] - d0[cable], rate, &value, &slope);
        r.force = f.force + value;
        r.damping = slope;
    }
    return r;
}

/* f_ψ = N t w (Eq. 48) and G_ψψ of an axial response, with c = dN/dΛ̇:
 * ∂(N t)/∂j = (k/|J|) t tᵀ + (N/|j|)(I − t tᵀ) + (c/(|j||J|)) t ⊗ (I − t tᵀ) j̇ ;  ∂/∂j̇ = (c/|J|) t tᵀ */
static ALWAYS_INLINE AxialTerm axial_term(AxialResponse f, Vec3 jd, double J, Stretch s, double w,
                                          Coefficients c)
{
    AxialTerm r;
    double tjd = dot3(s.t, jd);
    r.N = f.force;
    r.f_psi = scale3(w * r.N, s.t);
    if (c.cK == 0.0 && c.cC == 0.0) {
        r.G_ss = ZERO9;
        return r;
    }
    Vec3 pjd = axpy3(-tjd, s.t, jd);
    Mat3 tt = outer3(s.t, s.t);
    Mat3 G = madd3(c.cK * f.stiffness / J - c.cK * r.N / s.jn + c.cC * f.damping / J, tt,
                   identity3(c.cK * r.N / s.jn));
    G = madd3(c.cK * f.damping / (s.jn * J), outer3(s.t, pjd), G);
    r.G_ss = mscale3(w, G);
    return r;
}

/* the axial term at quadrature point ``point`` (element e × the rule's points + q) with tangents j, j̇ */
static ALWAYS_INLINE AxialTerm axial_at(const Lines *lines, int64_t cable, const AxialLaw *law, double ba,
                                        int64_t point, Vec3 j, Vec3 jd, double J, double w, double h,
                                        Coefficients c)
{
    Stretch s = stretch_and_tangent(j, J);
    AxialResponse f = axial_response(lines, cable, law, ba, point, s.stretch, dot3(s.t, jd) / J, h);
    return axial_term(f, jd, J, s, w, c);
}

/* the water's motion at a quadrature point, interpolated from its samples at the nodes */
typedef struct {
    Vec3 U, dU_dt;   /* [m/s], [m/s²] */
} FluidSample;

/* the loads of a quadrature point and ∂f_φ/∂s, the part of f_φ on the wetted fraction */
typedef struct {
    PointLoad load;
    Vec3 wet_part;
} QuadratureLoad;

static ALWAYS_INLINE FluidSample fluid_at(const Water *water, const LineMesh *mesh, int64_t e, int64_t q)
{
    FluidSample f = {ZERO3, ZERO3};
    if (water->node_velocity == NULL)
        return f;
    int64_t npe = mesh->nodes_per_element;
    const int64_t *conn = mesh->connectivity + e * npe;
    const double *phi = mesh->phi + q * npe;
    for (int64_t a = 0; a < npe; a++) {
        const double *u = water->node_velocity + 3 * conn[a], *ud = water->node_acceleration + 3 * conn[a];
        for (int c = 0; c < 3; c++) {
            f.U.c[c] += phi[a] * u[c];
            f.dU_dt.c[c] += phi[a] * ud[c];
        }
    }
    return f;
}

/* the wetted part of element e of cable ``cable`` (surface.h): its nodes' positions, the free surface's
 * elevation above them and the section's radius */
static void element_wet_part(const Lines *lines, const NodalState *state, int64_t cable, int64_t e, WetPart *wet)
{
    int64_t npe = lines->mesh.nodes_per_element;
    const int64_t *conn = lines->mesh.connectivity + e * npe;
    const double *zeta = lines->water.node_elevation;
    double x[3 * WET_MAX], z[WET_MAX];
    double radius = lines->sections.properties[cable].wet_radius, g[WET_MAX];
    for (int64_t a = 0; lines->water.surface && a < npe; a++)   /* the heights first: most elements are far */
        g[a] = state->x[3 * conn[a] + 2] - (zeta != NULL ? zeta[conn[a]] : 0.0);
    WetState bound = lines->water.surface ? wet_bound(&lines->wet, g, radius) : WET_ALL;
    if (bound != WET_CUT) {
        wet_uniform(&lines->wet, bound, g, wet);
        return;
    }
    for (int64_t a = 0; a < npe; a++) {
        for (int i = 0; i < 3; i++)
            x[3 * a + i] = state->x[3 * conn[a] + i];
        z[a] = zeta != NULL ? zeta[conn[a]] : 0.0;
    }
    wet_part(&lines->wet, x, z, radius, wet);
}

/* the element's measure |J| dr/dξ (constant on a straight reference element) [m] */
static double element_measure(const LineMesh *mesh, int64_t e)
{
    double sum = 0.0;
    for (int64_t q = 0; q < mesh->n_quad; q++)
        sum += mesh->weight_r[e * mesh->n_quad + q] * mesh->J_norm[e * mesh->n_quad + q];
    return 0.5 * sum;
}

/* the external and inertial loads of Eqs. 19–26 at a quadrature point of wetted fraction ``wet``, summed
 * into one PointLoad; G_φφ includes the seabed spring and damper */
static ALWAYS_INLINE QuadratureLoad point_loads(const Section *sec, const Water *water, bool has_current,
                                                PointKinematics k, FluidSample fluid, double wet, Stretch s,
                                                double J, double dm, Coefficients c)
{
    bool want_matrix = c.cK != 0.0 || c.cC != 0.0 || c.cM != 0.0;
    QuadratureLoad out;
    PointLoad r = inertia(k.a, fluid.dU_dt, s.t, s.jn, sec->mass, sec->added_mass_normal, sec->added_mass_axial,
                          sec->displaced_mass, wet, dm, c, &out.wet_part);
    r.f_phi = axpy3(-dm, vec3(sec->body_force_x, sec->body_force_y, sec->body_force_z), r.f_phi);  /* 19–20 */
    if (wet != 1.0)   /* the buoyancy of the dry part is not there */
        r.f_phi.c[2] = r.f_phi.c[2] + dm * (1.0 - wet) * sec->buoyancy;
    out.wet_part.c[2] = out.wet_part.c[2] - dm * sec->buoyancy;
    if (isfinite(sec->seabed_z)) {                                                                  /* 21 */
        SeabedPoint bed = seabed_at(&water->seabed, sec->seabed_z, k.x.c[0], k.x.c[1]);
        Friction fr = {sec->friction_coefficient, sec->friction_damping, sec->friction_axial_coefficient,
                       sec->friction_axial_damping, sec->friction_static_scale, sec->friction_split};
        PointLoad b = seabed_contact(k.x, k.v, s.t, s.jn, bed, sec->seabed_vertical != 0, sec->seabed_stiffness,
                                     sec->seabed_damping, sec->seabed_smoothing, fr, dm, c);
        r.f_phi = axpy3(1.0, b.f_phi, r.f_phi);
        if (want_matrix) {
            r.G_pp = madd3(1.0, b.G_pp, r.G_pp);
            r.G_px = madd3(1.0, b.G_px, r.G_px);
        }
    }
    if (sec->drag_normal != 0.0 || sec->drag_axial != 0.0) {                                        /* 22–26 */
        CurrentSample current = {ZERO3, ZERO3};
        if (has_current)
            current = current_at(water, k.x.c[2]);
        current.U = axpy3(1.0, fluid.U, current.U);
        PointLoad d = drag(k.v, current, s.t, s.stretch, s.jn, J, sec->drag_normal, sec->drag_axial,
                           sec->drag_on_stretched != 0, dm, c);
        out.wet_part = axpy3(1.0, d.f_phi, out.wet_part);
        r.f_phi = axpy3(wet, d.f_phi, r.f_phi);
        if (want_matrix) {
            r.G_pp = madd3(wet, d.G_pp, r.G_pp);
            r.G_px = madd3(wet, d.G_px, r.G_px);
        }
    }
    out.load.f_phi = r.f_phi;
    out.load.G_pp = want_matrix ? r.G_pp : ZERO9;   /* (the residual alone never reads them) */
    out.load.G_px = want_matrix ? r.G_px : ZERO9;
    return out;
}

/* Ke[a, b] += c_K φ_a (∂f_φ/∂s) ⊗ ∂s/∂x_b: the waterline of an element near the surface (ds of surface.h) */
static void add_waterline(double *Ke, int64_t npe, const double *phi, Vec3 wet_part, const double *ds, double cK)
{
    for (int64_t a = 0; a < npe; a++)
        for (int64_t b = 0; b < npe; b++) {
            double *K = Ke + (a * npe + b) * 9;
            for (int i = 0; i < 3; i++)
                for (int j = 0; j < 3; j++)
                    K[3 * i + j] += cK * phi[a] * wet_part.c[i] * ds[3 * b + j];
        }
}

/* Re += B c couple and Ke += c_K B c ∂couple/∂x: the buoyancy couple of the sections the surface cuts
 * (surface.h), with c the element's measure */
static void add_buoyancy_couple(const WetPart *wet, int64_t npe, double Bc, double cK, bool want_matrix,
                                ElementBuffers *buf)
{
    for (int64_t i = 0; i < 3 * npe; i++)
        buf->Re[i] += Bc * wet->couple[i];
    if (!want_matrix || cK == 0.0)
        return;
    for (int64_t k = 0; k < 9 * npe * npe; k++)
        buf->Ke[k] += cK * Bc * wet->dcouple[k];
}

/* Ke[a, b] += ψ_aψ_b G_ψψ + φ_aφ_b G_φφ + φ_aψ_b G_φψ at one quadrature point */
static ALWAYS_INLINE void add_blocks(double *Ke, int64_t npe, const double *phi, const double *psi,
                                     const Mat3 *G_ss, const Mat3 *G_pp, const Mat3 *G_px)
{
    for (int64_t a = 0; a < npe; a++)
        for (int64_t b = 0; b < npe; b++) {
            double ss = psi[a] * psi[b], pp = phi[a] * phi[b], px = phi[a] * psi[b];
            double *K = Ke + (a * npe + b) * 9;
            for (int i = 0; i < 9; i++)
                K[i] += ss * G_ss->m[i] + pp * G_pp->m[i] + px * G_px->m[i];
        }
}

/* the quadrature rule of a cable's axial term: the full one, or the reduced one of a line with bending */
typedef struct {
    int64_t n_quad;
    const double *dphi_dr, *weight_r, *J_norm;
} AxialRule;

static AxialRule axial_rule(const Lines *lines, int64_t cable)
{
    const LineMesh *m = &lines->mesh;
    if (lines->sections.properties[cable].ei != 0.0) {
        AxialRule r = {m->n_quad_reduced, m->dphi_dr_reduced, m->weight_r_reduced, m->J_norm_reduced};
        return r;
    }
    AxialRule r = {m->n_quad, m->dphi_dr, m->weight_r, m->J_norm};
    return r;
}

/* j = x' and j̇ at point q of element e of an axial rule (from differences to the element's first node) */
static ALWAYS_INLINE void rule_tangents(const LineMesh *mesh, const AxialRule *rule, const NodalState *state,
                                        int64_t e, int64_t q, Vec3 *j, Vec3 *jd)
{
    int64_t npe = mesh->nodes_per_element;
    const int64_t *conn = mesh->connectivity + e * npe;
    const double *psi = rule->dphi_dr + (e * rule->n_quad + q) * npe;
    const double *x0 = state->x + 3 * conn[0], *v0 = state->v + 3 * conn[0];
    *j = ZERO3;
    *jd = ZERO3;
    for (int64_t a = 0; a < npe; a++) {
        const double *x = state->x + 3 * conn[a], *v = state->v + 3 * conn[a];
        for (int d = 0; d < 3; d++) {
            j->c[d] += psi[a] * (x[d] - x0[d]);
            jd->c[d] += psi[a] * (v[d] - v0[d]);
        }
    }
}

/* the axial term of element e at the p Gauss points of the reduced rule (lines with bending stiffness, see
 * cable.h): Re[a] += ψ_a f_ψ, Ke[a, b] += ψ_aψ_b G_ψψ */
static void reduced_axial_term(const Lines *lines, int64_t cable, const NodalState *state, int64_t e,
                               const AxialLaw *law, Coefficients c, ElementBuffers *buf)
{
    const LineMesh *mesh = &lines->mesh;
    AxialRule rule = axial_rule(lines, cable);
    double ba = lines->sections.properties[cable].ba;
    bool want_matrix = c.cK != 0.0 || c.cC != 0.0 || c.cM != 0.0;
    int64_t npe = mesh->nodes_per_element, nq = rule.n_quad;
    for (int64_t q = 0; q < nq; q++) {
        const double *psi = rule.dphi_dr + (e * nq + q) * npe;
        double w = rule.weight_r[e * nq + q], J = rule.J_norm[e * nq + q];
        Vec3 j, jd;
        rule_tangents(mesh, &rule, state, e, q, &j, &jd);
        AxialTerm axial = axial_at(lines, cable, law, ba, e * nq + q, j, jd, J, w,
                                   lines->rate_laws.relaxation_step, c);
        for (int64_t a = 0; a < npe; a++)
            for (int d = 0; d < 3; d++)
                buf->Re[3 * a + d] += psi[a] * axial.f_psi.c[d];
        if (!want_matrix)
            continue;
        for (int64_t a = 0; a < npe; a++)
            for (int64_t b = 0; b < npe; b++) {
                double *K = buf->Ke + (a * npe + b) * 9;
                for (int i = 0; i < 9; i++)
                    K[i] += psi[a] * psi[b] * axial.G_ss.m[i];
            }
    }
}

/* what the VIV lift (viv.h) reads at a quadrature point: its kinematics and the water's velocity there */
static ALWAYS_INLINE VivKinematics viv_kinematics(const Water *water, bool has_current, PointKinematics k,
                                                  FluidSample fluid)
{
    VivKinematics v = {k.j, k.v, k.a, fluid.U, ZERO3};
    if (has_current) {
        CurrentSample current = current_at(water, k.x.c[2]);
        v.U = axpy3(1.0, current.U, v.U);
        v.dU_dz = current.dU_dz;
    }
    return v;
}

/* the VIV lift of point ``point`` (wetted fraction ``wet``, measure dm) added to its load */
static ALWAYS_INLINE void add_viv(const Lines *lines, int64_t cable, int64_t point, VivKinematics k, double wet,
                                  double dm, Coefficients c, QuadratureLoad *ql)
{
    const VivLines *viv = &lines->viv;
    double scale = dm * viv->active[point], phase;
    VivState state = {viv->phase[point], viv->velocity_square[point], viv->acceleration_square[point]};
    PointLoad lift = viv_load(&viv->laws[cable], state, k, lines->rate_laws.relaxation_step, scale, c, &phase);
    ql->wet_part = axpy3(1.0, lift.f_phi, ql->wet_part);
    ql->load.f_phi = axpy3(wet, lift.f_phi, ql->load.f_phi);
    if (c.cK == 0.0 && c.cC == 0.0 && c.cM == 0.0)
        return;
    ql->load.G_pp = madd3(wet, lift.G_pp, ql->load.G_pp);
    ql->load.G_px = madd3(wet, lift.G_px, ql->load.G_px);
}

/* the residual Re and, with non-zero coefficients, the blocks Ke of element e of cable ``cable`` (inlined
 * into element and element_values: with the coefficients a constant 0, the compiler drops every term that
 * only the matrix reads) */
static ALWAYS_INLINE void element_terms(const Lines *lines, int64_t cable, const NodalState *state, int64_t e,
                                        bool has_current, Coefficients c, int64_t nodes, ElementBuffers *buf)
{
    LineMesh fixed = lines->mesh;   /* with nodes_per_element a constant where the caller's ``nodes`` is one */
    fixed.nodes_per_element = nodes;
    const LineMesh *mesh = &fixed;
    const Section *sec = &lines->sections.properties[cable];
    AxialLaw law = law_of(&lines->sections, cable);
    bool want_matrix = c.cK != 0.0 || c.cC != 0.0 || c.cM != 0.0;
    bool bending = sec->ei != 0.0;  /* the axial term at the reduced rule (cable.h) */
    const AxialTerm no_axial = {0.0, ZERO3, ZERO9};
    int64_t npe = mesh->nodes_per_element;
    memset(buf->Re, 0, sizeof(double) * 3 * npe);
    if (want_matrix)
        memset(buf->Ke, 0, sizeof(double) * 9 * npe * npe);
    WetPart wet;
    element_wet_part(lines, state, cable, e, &wet);
    /* the VIV lift, when a cable has it, outside statics (viv.h) */
    const VivLines *viv = lines->viv.laws != NULL && isfinite(lines->rate_laws.relaxation_step) ? &lines->viv : NULL;
    NodeValues values;
    element_nodes(mesh, state, e, &values);
    for (int64_t q = 0; q < mesh->n_quad; q++) {
        double w = mesh->weight_r[e * mesh->n_quad + q];
        double J = mesh->J_norm[e * mesh->n_quad + q];
        double dm = w * J;
        const double *phi = mesh->phi + q * npe;
        const double *psi = mesh->dphi_dr + (e * mesh->n_quad + q) * npe;
        PointKinematics k = kinematics_at(mesh, &values, e, q);
        Stretch s = stretch_and_tangent(k.j, J);
        AxialTerm axial = bending ? no_axial : axial_at(lines, cable, &law, sec->ba, e * mesh->n_quad + q, k.j,
                                                        k.jd, J, w, lines->rate_laws.relaxation_step, c);
        FluidSample fluid = fluid_at(&lines->water, mesh, e, q);
        QuadratureLoad ql = point_loads(sec, &lines->water, has_current, k, fluid, wet.s[q], s, J, dm, c);
        if (viv && viv->laws[cable].lift != 0.0)
            add_viv(lines, cable, e * mesh->n_quad + q, viv_kinematics(&lines->water, has_current, k, fluid),
                    wet.s[q], dm, c, &ql);
        const PointLoad *load = &ql.load;
        for (int64_t a = 0; a < npe; a++)
            for (int d = 0; d < 3; d++)
                buf->Re[3 * a + d] += phi[a] * load->f_phi.c[d] + psi[a] * axial.f_psi.c[d];
        if (want_matrix)
            add_blocks(buf->Ke, npe, phi, psi, &axial.G_ss, &load->G_pp, &load->G_px);
        if (want_matrix && wet.state == WET_CUT && c.cK != 0.0)
            add_waterline(buf->Ke, npe, phi, ql.wet_part, wet.ds + q * 3 * npe, c.cK);
    }
    if (wet.state == WET_CUT)
        add_buoyancy_couple(&wet, npe, sec->buoyancy * element_measure(mesh, e), c.cK, want_matrix, buf);
    if (bending) {
        reduced_axial_term(lines, cable, state, e, &law, c, buf);
        bending_element(lines, cable, state, e, c.cK, buf->Re, buf->Ke);
    }
    if (sec->pressure_bending != 0)
        pressure_element(lines, cable, state, e, c.cK, buf->Re, buf->Ke);
}

static void element(const Lines *lines, int64_t cable, const NodalState *state, int64_t e, bool has_current,
                    Coefficients c, ElementBuffers *buf)
{
    element_terms(lines, cable, state, e, has_current, c, lines->mesh.nodes_per_element, buf);
}

/* the residual Re of element e alone: element_terms specialised to zero coefficients (the same arithmetic
 * for Re, bit for bit, without the tangent's) */
static void element_values(const Lines *lines, int64_t cable, const NodalState *state, int64_t e,
                           bool has_current, ElementBuffers *buf)
{
    const Coefficients none = {0.0, 0.0, 0.0};
    switch (lines->mesh.nodes_per_element) {   /* the loops over an element's nodes unrolled for p = 1, 2, 3 */
    case 2:
        element_terms(lines, cable, state, e, has_current, none, 2, buf);
        break;
    case 3:
        element_terms(lines, cable, state, e, has_current, none, 3, buf);
        break;
    case 4:
        element_terms(lines, cable, state, e, has_current, none, 4, buf);
        break;
    default:
        element_terms(lines, cable, state, e, has_current, none, lines->mesh.nodes_per_element, buf);
    }
}

/* add element e's residual into R and its matrix (row 3a + c, column 3b + d) into the band ab */
static void scatter(const Lines *lines, int64_t e, const ElementBuffers *buf, bool want_matrix, double *R,
                    double *ab)
{
    int64_t npe = lines->mesh.nodes_per_element;
    int64_t kl = lines->bandwidth, kv = 2 * kl, ld = 3 * kl + 1;
    int64_t base = 3 * lines->mesh.connectivity[e * npe];
    for (int64_t i = 0; i < 3 * npe; i++)
        R[base + i] += buf->Re[i];
    if (!want_matrix)
        return;
    for (int64_t b = 0; b < npe; b++)
        for (int d = 0; d < 3; d++) {
            int64_t jj = 3 * b + d, col = base + jj;
            for (int64_t a = 0; a < npe; a++)
                for (int c = 0; c < 3; c++)
                    ab[(kv + 3 * a + c - jj) + ld * col] += buf->Ke[(a * npe + b) * 9 + 3 * c + d];
        }
}

void assemble_cables(const Lines *lines, const NodalState *state, double cK, double cC, double cM, double *R,
                     double *ab)
{
    Coefficients c = {cK, cC, cM};
    bool want_matrix = cK != 0.0 || cC != 0.0 || cM != 0.0;
    int64_t n_dof = 3 * lines->mesh.n_nodes;
    memset(R, 0, sizeof(double) * n_dof);
    if (want_matrix)
        memset(ab, 0, sizeof(double) * (3 * lines->bandwidth + 1) * n_dof);
    bool has_current = water_moves(&lines->water);
    ElementBuffers buf;
    const int64_t *first = lines->mesh.first_element;
    for (int64_t k = 0; k < lines->mesh.n_cables; k++) {
        for (int64_t e = first[k]; e < first[k + 1]; e++) {
            if (want_matrix)
                element(lines, k, state, e, has_current, c, &buf);
            else
                element_values(lines, k, state, e, has_current, &buf);
            scatter(lines, e, &buf, want_matrix, R, ab);
        }
        if (lines->sections.properties[k].ei != 0.0 || lines->sections.properties[k].pressure_bending != 0)
            bending_vertices(lines, k, state, cK, false, R, want_matrix ? ab : NULL);
    }
}

void cable_end_residual(const Lines *lines, const NodalState *state, double *R)
{
    memset(R, 0, sizeof(double) * 3 * lines->mesh.n_nodes);
    bool has_current = water_moves(&lines->water);
    ElementBuffers buf;
    const int64_t *first = lines->mesh.first_element;
    for (int64_t k = 0; k < lines->mesh.n_cables; k++) {
        int64_t ends[2] = {first[k], first[k + 1] - 1};
        for (int i = 0; i < (ends[1] > ends[0] ? 2 : 1); i++) {
            element_values(lines, k, state, ends[i], has_current, &buf);
            scatter(lines, ends[i], &buf, false, R, NULL);
        }
        if (lines->sections.properties[k].ei != 0.0 || lines->sections.properties[k].pressure_bending != 0)
            bending_vertices(lines, k, state, 0.0, true, R, NULL);
    }
}

void cable_fields(const Lines *lines, int64_t cable, const NodalState *state, double *out)
{
    const LineMesh *mesh = &lines->mesh;
    const Section *sec = &lines->sections.properties[cable];
    AxialLaw law = law_of(&lines->sections, cable);
    Coefficients none = {0.0, 0.0, 0.0};
    int64_t e0 = mesh->first_element[cable];
    for (int64_t e = e0; e < mesh->first_element[cable + 1]; e++)
        for (int64_t q = 0; q < mesh->n_quad; q++) {
            double J = mesh->J_norm[e * mesh->n_quad + q];
            PointKinematics k = at_quadrature_point(mesh, state, e, q);
            Stretch s = stretch_and_tangent(k.j, J);
            AxialTerm axial = axial_at(lines, cable, &law, sec->ba, e * mesh->n_quad + q, k.j, k.jd, J, 1.0, 0.0,
                                       none);
            double *o = out + ((e - e0) * mesh->n_quad + q) * 7;
            o[0] = s.stretch;
            o[1] = axial.N;
            o[2] = strain_energy_density(&law, s.stretch);
            o[3] = 0.5 * sec->mass * dot3(k.v, k.v);
            o[4] = k.x.c[0];
            o[5] = k.x.c[1];
            o[6] = k.x.c[2];
        }
}

void segment_axial_forces(const Lines *lines, int64_t cable, const NodalState *state,
                          int64_t elements_per_segment, double *out)
{
    const LineMesh *mesh = &lines->mesh;
    const Section *sec = &lines->sections.properties[cable];
    AxialLaw law = law_of(&lines->sections, cable);
    AxialRule rule = axial_rule(lines, cable);
    Coefficients none = {0.0, 0.0, 0.0};
    int64_t e0 = mesh->first_element[cable], n_el = mesh->first_element[cable + 1] - e0;
    int64_t k = elements_per_segment, nq = rule.n_quad;
    for (int64_t seg = 0; seg < n_el / k; seg++) {
        Vec3 f = ZERO3;
        double wsum = 0.0;
        for (int64_t e = e0 + seg * k; e < e0 + seg * k + k; e++)
            for (int64_t q = 0; q < nq; q++) {
                double J = rule.J_norm[e * nq + q];
                double w = rule.weight_r[e * nq + q];
                Vec3 j, jd;
                rule_tangents(mesh, &rule, state, e, q, &j, &jd);
                AxialTerm axial = axial_at(lines, cable, &law, sec->ba, e * nq + q, j, jd, J, w, 0.0, none);
                f = axpy3(1.0, axial.f_psi, f);
                wsum += w;
            }
        for (int c = 0; c < 3; c++)
            out[3 * seg + c] = f.c[c] / wsum;
    }
}

double cable_strain_energy(const Lines *lines, int64_t cable, const NodalState *state)
{
    const LineMesh *mesh = &lines->mesh;
    AxialLaw law = law_of(&lines->sections, cable);
    AxialRule rule = axial_rule(lines, cable);
    int64_t nq = rule.n_quad;
    double energy = 0.0;
    for (int64_t e = mesh->first_element[cable]; e < mesh->first_element[cable + 1]; e++)
        for (int64_t q = 0; q < nq; q++) {
            Vec3 j, jd;
            rule_tangents(mesh, &rule, state, e, q, &j, &jd);
            double J = rule.J_norm[e * nq + q];
            energy += rule.weight_r[e * nq + q] * J * strain_energy_density(&law, stretch_and_tangent(j, J).stretch);
        }
    return energy;
}

double cable_dry_potential(const Lines *lines, int64_t cable, const NodalState *state)
{
    const LineMesh *mesh = &lines->mesh;
    double buoyancy = lines->sections.properties[cable].buoyancy;
    double energy = 0.0;
    WetPart wet;
    for (int64_t e = mesh->first_element[cable]; e < mesh->first_element[cable + 1]; e++) {
        element_wet_part(lines, state, cable, e, &wet);
        energy += buoyancy * wet.dry * element_measure(mesh, e);
    }
    return energy;
}

/* the committed state of one point of a rate law after a step (see rate_laws_commit) */
static void commit_point(const Lines *lines, int64_t cable, const Section *sec, Stretch s, double rate,
                         int64_t point, double h, double extrapolation, double *slow_out, double *peak_out)
{
    const RateLaws *rl = &lines->rate_laws;
    double strain = s.stretch - 1.0, slow0 = rl->slow_strain[point];
    if (sec->law == LAW_SYROPE) {
        const SyropeLaw *law = &rl->syrope[cable];
        double peak0 = rl->peak_tension[point];
        if (isinf(h)) {
            syrope_initial_state(law, strain, slow_out + point, peak_out + point);
            return;
        }
        SyropeForce f = syrope_force(law, strain, rate, slow0, peak0, h);
        slow_out[point] = slow0 + extrapolation * (f.slow - slow0);
        double mean = syrope_force(law, strain, rate, slow_out[point], peak0, 0.0).mean;
        peak_out[point] = mean > peak0 ? mean : peak0;
        return;
    }
    peak_out[point] = 0.0;
    if (isinf(h)) {
        slow_out[point] = viscoelastic_rest_strain(&rl->laws[cable], sec->ea, strain);
        return;
    }
    ViscoelasticForce f = viscoelastic_force(&rl->laws[cable], sec->ea, sec->ba, strain, rate, slow0, h);
    slow_out[point] = slow0 + extrapolation * (f.slow - slow0);
}

void rate_laws_commit(const Lines *lines, const NodalState *state, double h, double extrapolation,
                      double *slow_out, double *peak_out)
{
    const LineMesh *mesh = &lines->mesh;
    for (int64_t k = 0; k < mesh->n_cables; k++) {
        const Section *sec = &lines->sections.properties[k];
        for (int64_t e = mesh->first_element[k]; e < mesh->first_element[k + 1]; e++)
            for (int64_t q = 0; q < mesh->n_quad; q++) {
                int64_t point = e * mesh->n_quad + q;
                if (sec->law != LAW_VISCOELASTIC && sec->law != LAW_SYROPE) {  /* (no bending: build.py) */
                    slow_out[point] = 0.0;
                    peak_out[point] = 0.0;
                    continue;
                }
                double J = mesh->J_norm[point];
                PointKinematics pk = at_quadrature_point(mesh, state, e, q);
                Stretch s = stretch_and_tangent(pk.j, J);
                commit_point(lines, k, sec, s, dot3(s.t, pk.jd) / J, point, h, extrapolation, slow_out, peak_out);
            }
    }
}

void viv_commit(const Lines *lines, const NodalState *state, double h, double extrapolation, double *phase_out,
                double *velocity_square_out, double *acceleration_square_out)
{
    const LineMesh *mesh = &lines->mesh;
    const VivLines *viv = &lines->viv;
    bool has_current = water_moves(&lines->water);
    for (int64_t k = 0; k < mesh->n_cables; k++)
        for (int64_t e = mesh->first_element[k]; e < mesh->first_element[k + 1]; e++)
            for (int64_t q = 0; q < mesh->n_quad; q++) {
                int64_t point = e * mesh->n_quad + q;
                bool lifts = viv->laws != NULL && viv->laws[k].lift != 0.0;
                VivState s0 = {lifts && isinf(h) ? viv->start_phase[point] : 0.0, 0.0, 0.0};
                if (lifts && !isinf(h)) {
                    VivState committed = {viv->phase[point], viv->velocity_square[point],
                                          viv->acceleration_square[point]};
                    PointKinematics pk = at_quadrature_point(mesh, state, e, q);
                    VivKinematics kin = viv_kinematics(&lines->water, has_current, pk,
                                                       fluid_at(&lines->water, mesh, e, q));
                    VivState next = viv_advance(&viv->laws[k], committed, kin, h, viv->memory);
                    s0.phase = committed.phase + extrapolation * (next.phase - committed.phase);
                    s0.velocity_square = committed.velocity_square
                                         + extrapolation * (next.velocity_square - committed.velocity_square);
                    s0.acceleration_square = committed.acceleration_square
                                             + extrapolation * (next.acceleration_square - committed.acceleration_square);
                }
                phase_out[point] = s0.phase;
                velocity_square_out[point] = s0.velocity_square;
                acceleration_square_out[point] = s0.acceleration_square;
            }
}
