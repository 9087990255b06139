/* The border of free objects: their terms, the Schur complement and the solve (see border.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "banded.h"
#include "border.h"
#include "dense.h"
#include "object_water.h"

/* Move the residual of slaved line ends onto their objects, then add each object's inertia M a, constant
 * load −f₀ and the water's loads (object_water.h); with ``want`` the objects' 3×3 Newton blocks
 * c_K ∂R/∂x + c_C ∂R/∂v + c_M ∂R/∂a go to work->object_jac. */
void object_terms(const Border *border, const Water *water, Workspace *work, double cK, double cC, double cM,
                  bool want)
{
    double *R = work->R;
    for (int64_t k = 0; k < border->n_slaved; k++) {
        int64_t s = border->slaved_dof[k], u = border->object_dof[border->slaved_object[k]];
        for (int c = 0; c < 3; c++) {
            R[u + c] += R[s + c];
            R[s + c] = 0.0;
        }
    }
    for (int64_t p = 0; p < border->n_objects; p++) {
        int64_t u = border->object_dof[p];
        double M = border->mass[p];
        for (int c = 0; c < 3; c++)
            R[u + c] += M * work->aa[u + c] - border->load[3 * p + c];
        if (want)
            for (int c = 0; c < 9; c++)
                work->object_jac[9 * p + c] = c % 4 == 0 ? cM * M : 0.0;
        object_water(border, water, work, p, cK, cC, cM, want);
    }
}

/* the line unknown and the border row of the j-th slaved line-end unknown */
static int64_t slaved_unknown(const Border *border, int64_t j) { return border->slaved_dof[j / 3] + j % 3; }
static int64_t border_row(const Border *border, int64_t j) { return 3 * border->slaved_object[j / 3] + j % 3; }

/* Z[j] = −W⁻¹ K[:, b_j] for every slaved line-end unknown b_j (W the lines' matrix with their ends held) */
static void condense_columns(const Border *border, int64_t kl, Workspace *work, bool pivoted)
{
    int64_t nl = work->n_line_dof, kv = 2 * kl, ld = 3 * kl + 1;
    for (int64_t j = 0; j < 3 * border->n_slaved; j++) {
        int64_t b = slaved_unknown(border, j);
        double *z = work->Z + j * nl;
        memset(z, 0, sizeof(double) * nl);
        for (int64_t i = (b - kl > 0 ? b - kl : 0); i < (b + kl + 1 < nl ? b + kl + 1 : nl); i++)
            if (!work->held[i])
                z[i] = -work->matrix[(kv + i - b) + ld * b];
        band_substitute(work->factors, nl, kl, kl, work->ipiv, pivoted, z);
    }
}

/* the border's Schur complement A = blockdiag(object_jac) + Σ K[b, b'] + K[b, :] Z[j'], LU-factorised.
 * Returns 0, or 1 if A is singular. */
static int condense(const Border *border, int64_t kl, Workspace *work, bool pivoted)
{
    int64_t nl = work->n_line_dof, kv = 2 * kl, ld = 3 * kl + 1;
    int64_t ns3 = 3 * border->n_slaved, nb = 3 * border->n_objects;
    const double *mat = work->matrix;
    condense_columns(border, kl, work, pivoted);
    memset(work->A, 0, sizeof(double) * nb * nb);
    for (int64_t p = 0; p < border->n_objects; p++)
        for (int c = 0; c < 3; c++)
            for (int d = 0; d < 3; d++)
                work->A[(3 * p + c) * nb + 3 * p + d] = work->object_jac[9 * p + 3 * c + d];
    for (int64_t jr = 0; jr < ns3; jr++) {
        int64_t br = slaved_unknown(border, jr), rr = border_row(border, jr);
        for (int64_t jc = 0; jc < ns3; jc++) {
            int64_t bc = slaved_unknown(border, jc), rc = border_row(border, jc);
            double val = llabs(br - bc) <= kl ? mat[(kv + br - bc) + ld * bc] : 0.0;
            const double *z = work->Z + jc * nl;
            for (int64_t i = (br - kl > 0 ? br - kl : 0); i < (br + kl + 1 < nl ? br + kl + 1 : nl); i++)
                if (!work->held[i])
                    val += mat[(kv + br - i) + ld * i] * z[i];
            work->A[rr * nb + rc] += val;
        }
    }
    return dense_lu(work->A, nb, work->A_piv);
}

/* LU of the held-end line matrix, then the border's Schur complement. Returns 0, or 1 if singular. */
int factorize_newton(const Border *border, int64_t kl, Workspace *work, bool *pivoted)
{
    int status = band_factor(work->matrix, work->factors, work->n_line_dof, kl, work->ipiv, work->held, pivoted);
    work->counts[0] += 1;
    if (status == 0 && border->n_objects > 0)
        status = condense(border, kl, work, *pivoted);
    return status;
}

/* dq = J⁻¹ rhs: the lines' interiors by the banded factors, the objects by their Schur complement; line
 * ends slaved to an object move with it, prescribed ends stay put */
void substitute_newton(const Border *border, int64_t kl, Workspace *work, bool pivoted, const double *rhs,
                       double *dq)
{
    int64_t nl = work->n_line_dof, kv = 2 * kl, ld = 3 * kl + 1;
    int64_t ns3 = 3 * border->n_slaved, nb = 3 * border->n_objects;
    const double *mat = work->matrix;
    for (int64_t i = 0; i < nl; i++)
        dq[i] = work->held[i] ? 0.0 : rhs[i];
    band_substitute(work->factors, nl, kl, kl, work->ipiv, pivoted, dq);
    if (nb == 0)
        return;
    double *b = work->b;
    for (int64_t r = 0; r < nb; r++)
        b[r] = rhs[nl + r];
    for (int64_t jr = 0; jr < ns3; jr++) {
        int64_t br = slaved_unknown(border, jr);
        double acc = 0.0;
        for (int64_t i = (br - kl > 0 ? br - kl : 0); i < (br + kl + 1 < nl ? br + kl + 1 : nl); i++)
            if (!work->held[i])
                acc += mat[(kv + br - i) + ld * i] * dq[i];
        b[border_row(border, jr)] -= acc;
    }
    dense_solve(work->A, nb, work->A_piv, b);
    for (int64_t j = 0; j < ns3; j++) {
        double dB = b[border_row(border, j)];
        const double *z = work->Z + j * nl;
        for (int64_t i = 0; i < nl; i++)
            dq[i] += z[i] * dB;
    }
    for (int64_t j = 0; j < ns3; j++)
        dq[slaved_unknown(border, j)] = b[border_row(border, j)];
    for (int64_t r = 0; r < nb; r++)
        dq[nl + r] = b[r];
}
