/* Bending stiffness of lines: the element and vertex terms of the C⁰ interior-penalty Kirchhoff rod (see
 * bending.h). */
#include <math.h>
#include <string.h>

#include "bending.h"
#include "bending_law.h"

/* the nodes of two neighbouring elements of the largest order cable.c holds (16 nodes each) */
#define MAX_PATCH_NODES 31

/* Aᵀ */
static inline Mat3 transpose3(Mat3 A)
{
    Mat3 r;
    for (int i = 0; i < 3; i++)
        for (int k = 0; k < 3; k++)
            r.m[3 * i + k] = A.m[3 * k + i];
    return r;
}

/* u vᵀ + v uᵀ */
static inline Mat3 sym_outer3(Vec3 u, Vec3 v) { return madd3(1.0, outer3(u, v), outer3(v, u)); }

/* a = Σ ψ_a x_a and b = Σ χ_a x_a of element e, summed from differences to its first node (Σψ_a = Σχ_a = 0) */
static void tangents(const LineMesh *mesh, const NodalState *s, int64_t e, const double *psi, const double *chi,
                     Vec3 *a, Vec3 *b)
{
    int64_t npe = mesh->nodes_per_element;
    const int64_t *conn = mesh->connectivity + e * npe;
    const double *x0 = s->x + 3 * conn[0];
    *a = ZERO3;
    *b = ZERO3;
    for (int64_t k = 1; k < npe; k++) {
        const double *x = s->x + 3 * conn[k];
        for (int c = 0; c < 3; c++) {
            a->c[c] += psi[k] * (x[c] - x0[c]);
            b->c[c] += chi[k] * (x[c] - x0[c]);
        }
    }
}

/* ------------------------------------------------------------------------------------ element term */
/* g = |a × b|²/|a|⁴, its gradient (g_a, g_b) and its Hessian in 3×3 blocks ([aa] = ∂²g/∂a∂a …) */
typedef struct {
    double g;
    Vec3 ga, gb;
    Mat3 aa, ab, ba, bb;
} CurvatureSquare;

static ALWAYS_INLINE CurvatureSquare curvature_square(Vec3 a, Vec3 b, bool want_hessian)
{
    CurvatureSquare r;
    double A = dot3(a, a), s = dot3(a, b), B = dot3(b, b);
    Vec3 c = cross3(a, b);
    double cc = dot3(c, c), A2 = A * A, A3 = A2 * A;
    Vec3 ca = cross3(c, a);  /* A b − s a = A (I − t tᵀ) b */
    r.g = cc / A2;
    r.gb = scale3(2.0 / A2, ca);
    r.ga = scale3(-2.0 / A3, axpy3(s, ca, scale3(cc, a)));
    if (!want_hessian)
        return r;
    Mat3 aa = outer3(a, a);
    r.bb = madd3(-2.0 / A2, aa, identity3(2.0 / A));
    Mat3 ab = madd3(-4.0 / A2, outer3(a, b), mscale3(-2.0 / A2, outer3(b, a)));
    ab = madd3(8.0 * s / A3, aa, madd3(1.0, identity3(-2.0 * s / A2), ab));
    r.ab = ab;
    r.ba = transpose3(ab);
    Mat3 H = identity3((2.0 * s * s - 2.0 * cc) / A3);
    H = madd3((8.0 * cc - 16.0 * s * s) / (A2 * A2), aa, H);
    H = madd3(-2.0 / A2, outer3(b, b), H);
    r.aa = madd3(8.0 * s / A3, sym_outer3(a, b), H);
    return r;
}

void bending_element(const Lines *lines, int64_t cable, const NodalState *state, int64_t e, double cK,
                     double *Re, double *Ke)
{
    const LineMesh *mesh = &lines->mesh;
    BendingLaw law = bending_law(lines, cable);
    int64_t npe = mesh->nodes_per_element, nq = mesh->n_quad;
    for (int64_t q = 0; q < nq; q++) {
        const double *psi = mesh->dphi_dr + (e * nq + q) * npe;
        const double *chi = mesh->d2phi_dr2 + (e * nq + q) * npe;
        Vec3 a, b;
        tangents(mesh, state, e, psi, chi, &a, &b);
        CurvatureSquare g = curvature_square(a, b, cK != 0.0);
        /* ∫ W(|κ|) |J| dr with |κ|² = g/|J|²: ∂/∂y = w S/(2|J|) ∂g/∂y (S = M/|κ|; EI for a constant EI) and
         * ∂²/∂y∂z = w/(2|J|) (S ∂²g/∂y∂z + (M' − S)/(2g) ∂g/∂y ∂g/∂z) */
        double J = mesh->J_norm[e * nq + q];
        Moment m = moment_at(&law, law.n == 0 ? 0.0 : sqrt(g.g) / J);  /* a constant EI needs no |κ| */
        double w = mesh->weight_r[e * nq + q] / (2.0 * J), k = w * m.secant;
        for (int64_t i = 0; i < npe; i++)
            for (int c = 0; c < 3; c++)
                Re[3 * i + c] += k * (psi[i] * g.ga.c[c] + chi[i] * g.gb.c[c]);
        if (cK == 0.0)
            continue;
        double k2 = (g.g > 0.0 && m.stiffness != m.secant) ? w * (m.stiffness - m.secant) / (2.0 * g.g) : 0.0;
        for (int64_t i = 0; i < npe; i++)
            for (int64_t j = 0; j < npe; j++) {
                double pp = psi[i] * psi[j], pc = psi[i] * chi[j], cp = chi[i] * psi[j], cc = chi[i] * chi[j];
                double *K = Ke + (i * npe + j) * 9;
                for (int m9 = 0; m9 < 9; m9++)
                    K[m9] += cK * k * (pp * g.aa.m[m9] + pc * g.ab.m[m9] + cp * g.ba.m[m9] + cc * g.bb.m[m9]);
                if (k2 == 0.0)
                    continue;
                Vec3 gi = axpy3(psi[i], g.ga, scale3(chi[i], g.gb)), gj = axpy3(psi[j], g.ga, scale3(chi[j], g.gb));
                for (int r = 0; r < 3; r++)
                    for (int c = 0; c < 3; c++)
                        K[3 * r + c] += cK * k2 * gi.c[r] * gj.c[c];
            }
    }
}

static double element_bending_energy(const Lines *lines, int64_t cable, const NodalState *state, int64_t e)
{
    const LineMesh *mesh = &lines->mesh;
    BendingLaw law = bending_law(lines, cable);
    double energy = 0.0;
    int64_t npe = mesh->nodes_per_element, nq = mesh->n_quad;
    for (int64_t q = 0; q < nq; q++) {
        Vec3 a, b;
        tangents(mesh, state, e, mesh->dphi_dr + (e * nq + q) * npe, mesh->d2phi_dr2 + (e * nq + q) * npe, &a, &b);
        double J = mesh->J_norm[e * nq + q];
        energy += mesh->weight_r[e * nq + q] * J * moment_energy(&law, sqrt(curvature_square(a, b, false).g) / J);
    }
    return energy;
}

/* ∂/∂a and ∂/∂b of u = dt/dr = ((a × b) × a)/|a|³ */
static void tangent_rate_jacobian(Vec3 a, Vec3 b, Mat3 *Ua, Mat3 *Ub)
{
    double A = dot3(a, a), n = sqrt(A), n3 = A * n, sab = dot3(a, b);
    *Ub = mscale3(1.0 / n3, madd3(-1.0, outer3(a, a), identity3(A)));
    *Ua = madd3(3.0 * sab / (n3 * A), outer3(a, a), madd3(-1.0 / n3, sym_outer3(a, b), identity3(-sab / n3)));
}

/* P A of element e of cable k: the mean of its vertices' [N] */
static double element_pressure_force(const Lines *lines, int64_t k, int64_t e)
{
    const double *f = lines->sections.vertex_pressure_force + k;  /* vertex of element e's start: e + k */
    return 0.5 * (f[e] + f[e + 1]);
}

void pressure_element(const Lines *lines, int64_t cable, const NodalState *state, int64_t e, double cK,
                      double *Re, double *Ke)
{
    const LineMesh *mesh = &lines->mesh;
    double PA = element_pressure_force(lines, cable, e);
    int64_t npe = mesh->nodes_per_element, nq = mesh->n_quad;
    for (int64_t q = 0; q < nq; q++) {
        const double *phi = mesh->phi + q * npe;
        const double *psi = mesh->dphi_dr + (e * nq + q) * npe;
        const double *chi = mesh->d2phi_dr2 + (e * nq + q) * npe;
        Vec3 a, b;
        tangents(mesh, state, e, psi, chi, &a, &b);
        double n = sqrt(dot3(a, a)), k = mesh->weight_r[e * nq + q] * PA;
        Vec3 u = scale3(1.0 / (n * n * n), cross3(cross3(a, b), a));
        for (int64_t i = 0; i < npe; i++)
            for (int c = 0; c < 3; c++)
                Re[3 * i + c] += k * phi[i] * u.c[c];
        if (cK == 0.0)
            continue;
        Mat3 Ua, Ub;
        tangent_rate_jacobian(a, b, &Ua, &Ub);
        for (int64_t i = 0; i < npe; i++)
            for (int64_t j = 0; j < npe; j++) {
                double *K = Ke + (i * npe + j) * 9;
                for (int m = 0; m < 9; m++)
                    K[m] += cK * k * phi[i] * (psi[j] * Ua.m[m] + chi[j] * Ub.m[m]);
            }
    }
}

/* ------------------------------------------------------------------------------------ vertex terms */
/* one side of a vertex: the end ξ = −1 (end 0) or +1 (end 1) of an element, or the prescribed tangent t₀ of a
 * cantilevered end (inside = false) */
typedef struct {
    bool inside;
    double weight;            /* its share of {κ} */
    double sign;              /* ∂[t]/∂t of this side: +1 on R, −1 on L */
    int64_t element;
    const double *psi, *chi;  /* ψ_a, χ_a at the element end */
    double n, J;              /* |a|, |J| */
    Vec3 t, kappa;            /* unit tangent, curvature per unit reference length [1/m] */
    Mat3 T, Ka, Kb;           /* ∂t/∂a, ∂κ/∂a, ∂κ/∂b */
    Vec3 a, b;
} Side;

static Side element_side(const LineMesh *mesh, const NodalState *s, int64_t e, int end, double weight, double sign)
{
    Side r;
    int64_t npe = mesh->nodes_per_element;
    r.inside = true;
    r.weight = weight;
    r.sign = sign;
    r.element = e;
    r.psi = mesh->dphi_dr_ends + (2 * e + end) * npe;
    r.chi = mesh->d2phi_dr2_ends + (2 * e + end) * npe;
    r.J = mesh->J_ends[2 * e + end];
    tangents(mesh, s, e, r.psi, r.chi, &r.a, &r.b);
    Vec3 a = r.a, b = r.b;
    double A = dot3(a, a), sab = dot3(a, b);
    r.n = sqrt(A);
    double n3 = A * r.n, n5 = n3 * A;
    r.t = scale3(1.0 / r.n, a);
    r.kappa = scale3(1.0 / (n3 * r.J), cross3(cross3(a, b), a));
    Mat3 P = madd3(-1.0, outer3(r.t, r.t), identity3(1.0));
    r.T = mscale3(1.0 / r.n, P);
    r.Kb = mscale3(1.0 / (r.n * r.J), P);
    Mat3 Ka = madd3(-1.0 / n3, sym_outer3(a, b), identity3(-sab / n3));
    r.Ka = mscale3(1.0 / r.J, madd3(3.0 * sab / n5, outer3(a, a), Ka));
    return r;
}

static Side outer_side(Vec3 t0, double sign)
{
    Side r;
    memset(&r, 0, sizeof r);
    r.inside = false;
    r.sign = sign;
    r.t = t0;
    return r;
}

/* Σ_i w_i ∂²t_i/∂a∂a = [−(t wᵀ + w tᵀ) − (w·t) I + 3 (w·t) t tᵀ]/|a|² */
static Mat3 tangent_curvature(const Side *s, Vec3 w)
{
    double wt = dot3(w, s->t), A = s->n * s->n;
    Mat3 H = madd3(-1.0, sym_outer3(s->t, w), identity3(-wt));
    return mscale3(1.0 / A, madd3(3.0 * wt, outer3(s->t, s->t), H));
}

/* the Hessian of w·κ(a, b) for a fixed w: [aa] and [ab] = [ba] ([bb] = 0) */
static void kappa_curvature(const Side *s, Vec3 w, Mat3 *aa, Mat3 *ab)
{
    Vec3 a = s->a, b = s->b;
    double n = s->n, A = n * n, n3 = A * n, n5 = n3 * A, n7 = n5 * A;
    double aw = dot3(a, w), bw = dot3(b, w), sab = dot3(a, b);
    Mat3 aa_ = outer3(a, a);
    Mat3 m = madd3(-1.0 / n3, sym_outer3(a, w), identity3(-aw / n3));
    *ab = mscale3(1.0 / s->J, madd3(3.0 * aw / n5, aa_, m));
    Mat3 h = madd3(-1.0 / n3, sym_outer3(b, w), identity3(-bw / n3 + 3.0 * sab * aw / n5));
    h = madd3(3.0 * bw / n5 - 15.0 * sab * aw / n7, aa_, h);
    h = madd3(3.0 * aw / n5, sym_outer3(a, b), h);
    h = madd3(3.0 * sab / n5, sym_outer3(a, w), h);
    *aa = mscale3(1.0 / s->J, h);
}

/* Aᵀ M B */
static inline Mat3 sandwich3(Mat3 A, Mat3 M, Mat3 B) { return mmul3(transpose3(A), mmul3(M, B)); }

/* the gradient (by the variables y = a_L, b_L, a_R, b_R) and the Hessian of one vertex term */
typedef struct {
    double energy;
    Vec3 grad[4];
    Mat3 hess[4][4];
} VertexTerm;

static void vertex_term(const Side *side, const BendingLaw *law, double h_bar, double sigma, bool want_hessian,
                        VertexTerm *out)
{
    Vec3 v = axpy3(-1.0, side[0].t, side[1].t);
    Vec3 m = ZERO3;
    for (int s = 0; s < 2; s++)
        if (side[s].inside)
            m = axpy3(side[s].weight, side[s].kappa, m);
    VertexEnergy E;
    vertex_energy(law, m, v, h_bar, sigma, want_hessian, &E);
    out->energy = E.energy;
    for (int s = 0; s < 2; s++) {
        const Side *S = &side[s];
        out->grad[2 * s] = out->grad[2 * s + 1] = ZERO3;
        if (!S->inside)
            continue;
        out->grad[2 * s] = axpy3(S->weight, matvec3(transpose3(S->Ka), E.Em), scale3(S->sign, matvec3(S->T, E.Ev)));
        out->grad[2 * s + 1] = scale3(S->weight, matvec3(transpose3(S->Kb), E.Em));
    }
    if (!want_hessian)
        return;
    for (int y = 0; y < 4; y++)
        for (int z = 0; z < 4; z++)
            out->hess[y][z] = ZERO9;
    for (int s = 0; s < 2; s++) {
        const Side *S = &side[s];
        if (!S->inside)
            continue;
        Mat3 ma_s = mscale3(S->weight, S->Ka), mb_s = mscale3(S->weight, S->Kb), va_s = mscale3(S->sign, S->T);
        for (int u = 0; u < 2; u++) {
            const Side *U = &side[u];
            if (!U->inside)
                continue;
            /* ∂m/∂a = w Ka, ∂m/∂b = w Kb, ∂v/∂a = sign T (∂v/∂b = 0) */
            Mat3 ma_u = mscale3(U->weight, U->Ka), mb_u = mscale3(U->weight, U->Kb), va_u = mscale3(U->sign, U->T);
            Mat3 *aa = &out->hess[2 * s][2 * u], *ba = &out->hess[2 * s + 1][2 * u];
            Mat3 *ab = &out->hess[2 * s][2 * u + 1], *bb = &out->hess[2 * s + 1][2 * u + 1];
            *aa = madd3(1.0, sandwich3(ma_s, E.Emm, ma_u), *aa);
            *aa = madd3(1.0, sandwich3(ma_s, E.Emv, va_u), *aa);
            *aa = madd3(1.0, sandwich3(va_s, E.Emv, ma_u), *aa);
            *aa = madd3(1.0, sandwich3(va_s, E.Evv, va_u), *aa);
            *ba = madd3(1.0, sandwich3(mb_s, E.Emm, ma_u), *ba);
            *ba = madd3(1.0, sandwich3(mb_s, E.Emv, va_u), *ba);
            *ab = madd3(1.0, sandwich3(ma_s, E.Emm, mb_u), *ab);
            *ab = madd3(1.0, sandwich3(va_s, E.Emv, mb_u), *ab);
            *bb = madd3(1.0, sandwich3(mb_s, E.Emm, mb_u), *bb);
        }
        Mat3 faa, fab;
        kappa_curvature(S, E.Em, &faa, &fab);
        out->hess[2 * s][2 * s] = madd3(S->weight, faa, madd3(S->sign, tangent_curvature(S, E.Ev), out->hess[2 * s][2 * s]));
        out->hess[2 * s][2 * s + 1] = madd3(S->weight, fab, out->hess[2 * s][2 * s + 1]);
        out->hess[2 * s + 1][2 * s] = madd3(S->weight, transpose3(fab), out->hess[2 * s + 1][2 * s]);
    }
}

/* the sides of vertex i (0 … n_el) of cable k and the h̄ of its penalty; false when it has no term (a pinned end) */
static bool vertex_sides(const Lines *lines, int64_t k, const NodalState *state, int64_t i, Side side[2],
                         double *h_bar)
{
    const LineMesh *mesh = &lines->mesh;
    const Section *sec = &lines->sections.properties[k];
    int64_t e0 = mesh->first_element[k], n_el = mesh->first_element[k + 1] - e0;
    if (i == 0) {
        if (sec->clamped_a == 0)
            return false;
        side[0] = outer_side(vec3(sec->tangent_a_x, sec->tangent_a_y, sec->tangent_a_z), -1.0);
        side[1] = element_side(mesh, state, e0, 0, 1.0, 1.0);
        *h_bar = 0.5 * mesh->element_length[e0];
    } else if (i == n_el) {
        if (sec->clamped_b == 0)
            return false;
        side[0] = element_side(mesh, state, e0 + n_el - 1, 1, 1.0, -1.0);
        side[1] = outer_side(vec3(sec->tangent_b_x, sec->tangent_b_y, sec->tangent_b_z), 1.0);
        *h_bar = 0.5 * mesh->element_length[e0 + n_el - 1];
    } else {
        side[0] = element_side(mesh, state, e0 + i - 1, 1, 0.5, -1.0);
        side[1] = element_side(mesh, state, e0 + i, 0, 0.5, 1.0);
        *h_bar = 0.5 * (mesh->element_length[e0 + i - 1] + mesh->element_length[e0 + i]);
    }
    return true;
}

/* R += ∂E/∂x and ab += cK ∂²E/∂x² of one vertex term, through the shape-function coefficients of its
 * variables at the 2p + 1 (or p + 1 at an end) nodes it reaches */
static void scatter_vertex(const Lines *lines, const Side side[2], const VertexTerm *term, double cK,
                           double *R, double *ab)
{
    const LineMesh *mesh = &lines->mesh;
    int64_t npe = mesh->nodes_per_element;
    double coef[4][MAX_PATCH_NODES];
    memset(coef, 0, sizeof coef);
    int64_t offset = side[0].inside ? npe - 1 : 0;
    int64_t first = side[0].inside ? side[0].element : side[1].element;
    int64_t n_patch = (side[0].inside && side[1].inside) ? 2 * npe - 1 : npe;
    for (int s = 0; s < 2; s++) {
        if (!side[s].inside)
            continue;
        int64_t o = s == 0 ? 0 : offset;
        for (int64_t i = 0; i < npe; i++) {
            coef[2 * s][o + i] = side[s].psi[i];
            coef[2 * s + 1][o + i] = side[s].chi[i];
        }
    }
    int64_t base = mesh->connectivity[first * npe];
    for (int64_t i = 0; i < n_patch; i++)
        for (int y = 0; y < 4; y++)
            if (coef[y][i] != 0.0)
                for (int c = 0; c < 3; c++)
                    R[3 * (base + i) + c] += coef[y][i] * term->grad[y].c[c];
    if (cK == 0.0 || ab == NULL)
        return;
    int64_t kl = lines->bandwidth, kv = 2 * kl, ld = 3 * kl + 1;
    for (int64_t j = 0; j < n_patch; j++)
        for (int64_t i = 0; i < n_patch; i++) {
            Mat3 K = ZERO9;
            for (int y = 0; y < 4; y++) {
                if (coef[y][i] == 0.0)
                    continue;
                for (int z = 0; z < 4; z++)
                    if (coef[z][j] != 0.0)
                        K = madd3(coef[y][i] * coef[z][j], term->hess[y][z], K);
            }
            for (int d = 0; d < 3; d++) {
                int64_t col = 3 * (base + j) + d;
                for (int c = 0; c < 3; c++)
                    ab[(kv + 3 * (i - j) + c - d) + ld * col] += cK * K.m[3 * c + d];
            }
        }
}

/* the pressure's kink load P_v A [t] on the vertex node shared by the two sides, and its derivative */
static void pressure_kink(const Lines *lines, const Side side[2], double PA, double cK, double *R, double *ab)
{
    const LineMesh *mesh = &lines->mesh;
    int64_t npe = mesh->nodes_per_element;
    int64_t base = mesh->connectivity[side[0].element * npe], vertex = base + npe - 1;
    Vec3 jump = axpy3(-1.0, side[0].t, side[1].t);
    for (int c = 0; c < 3; c++)
        R[3 * vertex + c] += PA * jump.c[c];
    if (cK == 0.0 || ab == NULL)
        return;
    int64_t kl = lines->bandwidth, kv = 2 * kl, ld = 3 * kl + 1;
    for (int s = 0; s < 2; s++) {
        int64_t offset = s == 0 ? 0 : npe - 1;
        for (int64_t j = 0; j < npe; j++) {
            Mat3 K = mscale3(cK * PA * side[s].sign * side[s].psi[j], side[s].T);
            int64_t node = base + offset + j;
            for (int d = 0; d < 3; d++) {
                int64_t col = 3 * node + d;
                for (int c = 0; c < 3; c++)
                    ab[(kv + 3 * (vertex - node) + c - d) + ld * col] += K.m[3 * c + d];
            }
        }
    }
}

void bending_vertices(const Lines *lines, int64_t cable, const NodalState *state, double cK, bool ends_only,
                      double *R, double *ab)
{
    const Section *sec = &lines->sections.properties[cable];
    BendingLaw law = bending_law(lines, cable);
    int64_t first = lines->mesh.first_element[cable], n_el = lines->mesh.first_element[cable + 1] - first;
    VertexTerm term;
    for (int64_t i = 0; i <= n_el; i++) {
        if (ends_only && i > 1 && i < n_el - 1)
            continue;
        Side side[2];
        double h_bar;
        if (!vertex_sides(lines, cable, state, i, side, &h_bar))
            continue;
        if (sec->pressure_bending != 0 && side[0].inside && side[1].inside)
            pressure_kink(lines, side, lines->sections.vertex_pressure_force[first + cable + i], cK, R, ab);
        if (sec->ei == 0.0)
            continue;
        vertex_term(side, &law, h_bar, sec->bending_penalty, cK != 0.0 && ab != NULL, &term);
        scatter_vertex(lines, side, &term, cK, R, ab);
    }
}

double bending_energy(const Lines *lines, int64_t cable, const NodalState *state)
{
    const Section *sec = &lines->sections.properties[cable];
    BendingLaw law = bending_law(lines, cable);
    int64_t e0 = lines->mesh.first_element[cable], n_el = lines->mesh.first_element[cable + 1] - e0;
    double energy = 0.0;
    if (sec->ei == 0.0)
        return 0.0;
    for (int64_t e = e0; e < e0 + n_el; e++)
        energy += element_bending_energy(lines, cable, state, e);
    VertexTerm term;
    for (int64_t i = 0; i <= n_el; i++) {
        Side side[2];
        double h_bar;
        if (!vertex_sides(lines, cable, state, i, side, &h_bar))
            continue;
        vertex_term(side, &law, h_bar, sec->bending_penalty, false, &term);
        energy += term.energy;
    }
    return energy;
}

/* the mean stretch Λ = |a|/|J| of element e at the points of its axial term (the reduced rule of a line with
 * bending): the stretch its tension sees; at the element's ends |a|/|J| is not held by the axial energy */
static double element_stretch(const LineMesh *mesh, const NodalState *state, int64_t e)
{
    int64_t npe = mesh->nodes_per_element, nq = mesh->n_quad_reduced;
    double sum = 0.0;
    for (int64_t q = 0; q < nq; q++) {
        const double *psi = mesh->dphi_dr_reduced + (e * nq + q) * npe;
        Vec3 a, b;
        tangents(mesh, state, e, psi, psi, &a, &b);
        sum += sqrt(dot3(a, a)) / mesh->J_norm_reduced[e * nq + q];
    }
    return sum / (double)nq;
}

/* the mean curvature m = {κ} and the jump v = [t] of a vertex's sides */
static void vertex_mean_and_jump(const Side side[2], Vec3 *m, Vec3 *v)
{
    *v = axpy3(-1.0, side[0].t, side[1].t);
    *m = ZERO3;
    for (int s = 0; s < 2; s++)
        if (side[s].inside)
            *m = axpy3(side[s].weight, side[s].kappa, *m);
}

void bending_vertex_fields(const Lines *lines, int64_t cable, const NodalState *state, double *out)
{
    const LineMesh *mesh = &lines->mesh;
    const Section *sec = &lines->sections.properties[cable];
    BendingLaw law = bending_law(lines, cable);
    int64_t e0 = mesh->first_element[cable], n_el = mesh->first_element[cable + 1] - e0;
    for (int64_t i = 0; i <= n_el; i++) {
        Side side[2];
        double h_bar;
        Vec3 kappa = ZERO3, moment = ZERO3, t;
        if (vertex_sides(lines, cable, state, i, side, &h_bar)) {
            Vec3 m, v;
            vertex_mean_and_jump(side, &m, &v);
            if (side[0].inside && side[1].inside) {  /* inside: κ_v = {κ} + [t]/h̄, M = t × G(κ_v) */
                Vec3 G;
                kappa = axpy3(1.0 / h_bar, v, m);
                t = axpy3(1.0, side[0].t, side[1].t);
                t = scale3(1.0 / sqrt(dot3(t, t)), t);
                moment_vector(&law, kappa, &G, NULL);
                moment = cross3(t, G);
            } else {  /* a clamp: the moment conjugate to t₀, t₀ × ∂E/∂[t], and the law's curvature of it */
                VertexEnergy E;
                vertex_energy(&law, m, v, h_bar, sec->bending_penalty, false, &E);
                t = side[0].inside ? side[1].t : side[0].t;
                moment = cross3(t, E.Ev);
                double M = sqrt(dot3(E.Ev, E.Ev)), k = curvature_of_moment(&law, M);
                kappa = (k >= 0.0 && M > 0.0) ? scale3(k / M, E.Ev) : axpy3(sec->bending_penalty / h_bar, v, m);
            }
        } else if (i == 0) {  /* a pinned end: no curvature, no moment (the natural condition) */
            side[1] = element_side(mesh, state, e0, 0, 1.0, 1.0);
            side[0] = outer_side(side[1].t, -1.0);
            t = side[1].t;
        } else {
            side[0] = element_side(mesh, state, e0 + n_el - 1, 1, 1.0, -1.0);
            side[1] = outer_side(side[0].t, 1.0);
            t = side[0].t;
        }
        double stretch = 0.0, n_inside = 0.0;
        for (int s = 0; s < 2; s++)
            if (side[s].inside) {
                stretch += element_stretch(mesh, state, side[s].element);
                n_inside += 1.0;
            }
        double *o = out + BENDING_VERTEX_FIELDS * i;
        for (int c = 0; c < 3; c++) {
            o[c] = kappa.c[c];
            o[4 + c] = t.c[c];
            o[7 + c] = moment.c[c];
        }
        o[3] = stretch / n_inside;
    }
}

/* The clamp of a cantilevered end as a function of its tangent t₀ (the outer side o of the end vertex, ∂[t]/∂t₀
 * = σ_o I, {κ} = κ_u of the inner side u): g = σ_o ∂E/∂[t], ∂g/∂t₀ = ∂²E/∂[t]², and through u (weight 1, sign
 * σ_u) ∂g/∂a_u = σ_o (∂²E/∂[t]∂m ∂κ_u/∂a_u + ∂²E/∂[t]² σ_u ∂t_u/∂a_u), ∂g/∂b_u = σ_o ∂²E/∂[t]∂m ∂κ_u/∂b_u,
 * spread onto the end element's nodes by ψ_i and χ_i. */
int bending_clamp(const Lines *lines, int64_t cable, const NodalState *state, int64_t end, double cK, double *out,
                  int64_t *first_node)
{
    const LineMesh *mesh = &lines->mesh;
    const Section *sec = &lines->sections.properties[cable];
    BendingLaw law = bending_law(lines, cable);
    int64_t e0 = mesh->first_element[cable], n_el = mesh->first_element[cable + 1] - e0;
    int64_t npe = mesh->nodes_per_element;
    Side side[2];
    double h_bar;
    if (npe > 16 || !vertex_sides(lines, cable, state, end == 0 ? 0 : n_el, side, &h_bar))
        return 1;
    const Side *o = side[0].inside ? &side[1] : &side[0], *u = side[0].inside ? &side[0] : &side[1];
    Vec3 m, v;
    vertex_mean_and_jump(side, &m, &v);
    VertexEnergy E;
    vertex_energy(&law, m, v, h_bar, sec->bending_penalty, true, &E);
    Vec3 g = scale3(o->sign, E.Ev);
    Mat3 ga = mscale3(o->sign, madd3(1.0, mmul3(E.Emv, u->Ka), mmul3(E.Evv, mscale3(u->sign, u->T))));
    Mat3 gb = mscale3(o->sign, mmul3(E.Emv, u->Kb));
    memset(out, 0, sizeof(double) * BENDING_CLAMP_FIELDS);
    for (int d = 0; d < 3; d++)
        out[d] = g.c[d];
    for (int k = 0; k < 9; k++)
        out[3 + k] = cK * E.Evv.m[k];
    for (int64_t i = 0; i < npe; i++)
        for (int k = 0; k < 9; k++)
            out[12 + 9 * i + k] = cK * (u->psi[i] * ga.m[k] + u->chi[i] * gb.m[k]);
    *first_node = mesh->connectivity[u->element * npe];
    return 0;
}
