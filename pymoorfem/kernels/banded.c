/* Banded LU (see banded.h). */
#include <math.h>
#include <string.h>

#include "banded.h"
#include "inline.h"

/* the elimination of column j: its km entries below the pivot divided by it (the multipliers of L), then
 * the rank-one update of the columns j + 1 … ju */
static void eliminate(double *ab, int64_t ld, int64_t kv, int64_t j, int64_t km, int64_t ju)
{
    double *col = ab + ld * j;
    double inv = 1.0 / col[kv];
    for (int64_t i = 1; i <= km; i++)
        col[kv + i] *= inv;
    for (int64_t c = j + 1; c <= ju; c++) {
        double *target = ab + ld * c + (kv + j - c);
        double ajc = target[0];
        if (ajc != 0.0)
            for (int64_t i = 1; i <= km; i++)
                target[i] -= col[kv + i] * ajc;
    }
}

int band_factor_nopivot(double *ab, int64_t n, int64_t kl, int64_t ku)
{
    int64_t kv = kl + ku, ld = 2 * kl + ku + 1;
    for (int64_t j = 0; j < n; j++) {
        double *col = ab + ld * j;
        double piv = col[kv];
        int64_t km = kl < n - 1 - j ? kl : n - 1 - j;
        double colmax = 0.0;
        for (int64_t i = 1; i <= km; i++)
            if (fabs(col[kv + i]) > colmax)
                colmax = fabs(col[kv + i]);
        if (piv == 0.0 || fabs(piv) <= 1e-3 * colmax)
            return -1;
        eliminate(ab, ld, kv, j, km, j + ku < n - 1 ? j + ku : n - 1);
    }
    return 0;
}

/* swap rows j and j + p of the columns j … ju */
static void swap_rows(double *ab, int64_t ld, int64_t kv, int64_t j, int64_t p, int64_t ju)
{
    for (int64_t c = j; c <= ju; c++) {
        double *col = ab + ld * c;
        double tmp = col[kv + j + p - c];
        col[kv + j + p - c] = col[kv + j - c];
        col[kv + j - c] = tmp;
    }
}

int band_factor_pivot(double *ab, int64_t n, int64_t kl, int64_t ku, int64_t *ipiv)
{
    int64_t kv = kl + ku, ld = 2 * kl + ku + 1;
    int64_t ju = 0;
    for (int64_t j = 0; j < n; j++) {
        double *col = ab + ld * j;
        int64_t km = kl < n - 1 - j ? kl : n - 1 - j;
        int64_t p = 0;
        double best = fabs(col[kv]);
        for (int64_t i = 1; i <= km; i++)
            if (fabs(col[kv + i]) > best) {
                best = fabs(col[kv + i]);
                p = i;
            }
        ipiv[j] = j + p;
        if (best == 0.0)
            return (int)(j + 1);
        int64_t reach = j + ku + p < n - 1 ? j + ku + p : n - 1;
        if (reach > ju)
            ju = reach;
        if (p != 0)
            swap_rows(ab, ld, kv, j, p, ju);
        eliminate(ab, ld, kv, j, km, ju);
    }
    return 0;
}

/* replace the rows and columns of the ``constrained`` unknowns by the identity */
static void identity_rows(double *ab, int64_t n, int64_t kl, int64_t ku, const bool *constrained)
{
    int64_t kv = kl + ku, ld = 2 * kl + ku + 1;
    for (int64_t j = 0; j < n; j++) {
        if (!constrained[j])
            continue;
        for (int64_t i = (j - ku > 0 ? j - ku : 0); i < (j + kl + 1 < n ? j + kl + 1 : n); i++)
            ab[(kv + i - j) + ld * j] = 0.0;
        for (int64_t c = (j - kl > 0 ? j - kl : 0); c < (j + ku + 1 < n ? j + ku + 1 : n); c++)
            ab[(kv + j - c) + ld * c] = 0.0;
        ab[kv + ld * j] = 1.0;
    }
}

int band_factor(const double *matrix, double *factors, int64_t n, int64_t kl, int64_t *ipiv,
                const bool *constrained, bool *pivoted)
{
    size_t size = sizeof(double) * (size_t)((3 * kl + 1) * n);
    memcpy(factors, matrix, size);
    identity_rows(factors, n, kl, kl, constrained);
    *pivoted = false;
    if (band_factor_nopivot(factors, n, kl, kl) == 0)
        return 0;
    memcpy(factors, matrix, size);
    identity_rows(factors, n, kl, kl, constrained);
    *pivoted = true;
    return band_factor_pivot(factors, n, kl, kl, ipiv) != 0 ? 1 : 0;
}

/* b[i] −= c[i] bj for i < count: one column of a triangular factor applied to b (``count`` a constant where
 * the caller's is, so that the loop unrolls; the entries are independent, so their order is the same
 * arithmetic) */
static ALWAYS_INLINE void column_update(double *restrict b, const double *restrict c, double bj, int64_t count)
{
    for (int64_t i = 0; i < count; i++)
        b[i] -= c[i] * bj;
}

/* b ← L⁻¹ P b, column by column (dgbtrs) */
static ALWAYS_INLINE void forward_substitute(const double *ab, int64_t n, int64_t kl, int64_t ku,
                                             const int64_t *ipiv, bool pivoted, double *b)
{
    int64_t kv = kl + ku, ld = 2 * kl + ku + 1;
    for (int64_t j = 0; j < n - 1; j++) {
        if (pivoted && ipiv[j] != j) {
            double tmp = b[ipiv[j]];
            b[ipiv[j]] = b[j];
            b[j] = tmp;
        }
        double bj = b[j];
        if (bj == 0.0)
            continue;
        const double *col = ab + ld * j + kv + 1;
        if (j + kl < n)
            column_update(b + j + 1, col, bj, kl);
        else
            column_update(b + j + 1, col, bj, n - 1 - j);
    }
}

/* b ← U⁻¹ b, column by column; U has ``reach`` super-diagonals (ku, or kl + ku with the fill-in of pivoting) */
static ALWAYS_INLINE void backward_substitute(const double *ab, int64_t n, int64_t kv, int64_t ld, int64_t reach,
                                              double *b)
{
    for (int64_t j = n - 1; j >= 0; j--) {
        const double *col = ab + ld * j + kv;
        b[j] /= col[0];
        double bj = b[j];
        if (bj == 0.0)
            continue;
        if (j >= reach)
            column_update(b + j - reach, col - reach, bj, reach);
        else
            column_update(b, col - j, bj, j);
    }
}

/* the substitution of band_substitute with kl = ku = k, and k a constant where the caller's is */
static ALWAYS_INLINE void substitute_symmetric_band(const double *ab, int64_t n, int64_t k, const int64_t *ipiv,
                                                    bool pivoted, double *b)
{
    forward_substitute(ab, n, k, k, ipiv, pivoted, b);
    if (pivoted)
        backward_substitute(ab, n, 2 * k, 3 * k + 1, 2 * k, b);
    else
        backward_substitute(ab, n, 2 * k, 3 * k + 1, k, b);
}

void band_substitute(const double *ab, int64_t n, int64_t kl, int64_t ku, const int64_t *ipiv, bool pivoted,
                     double *b)
{
    if (kl != ku) {
        forward_substitute(ab, n, kl, ku, ipiv, pivoted, b);
        backward_substitute(ab, n, kl + ku, 2 * kl + ku + 1, pivoted ? kl + ku : ku, b);
        return;
    }
    switch (kl) {   /* the bandwidths of elements of order 1, 2 and 3 (3 (p + 1) − 1) unrolled */
    case 5:
        substitute_symmetric_band(ab, n, 5, ipiv, pivoted, b);
        break;
    case 8:
        substitute_symmetric_band(ab, n, 8, ipiv, pivoted, b);
        break;
    case 11:
        substitute_symmetric_band(ab, n, 11, ipiv, pivoted, b);
        break;
    default:
        substitute_symmetric_band(ab, n, kl, ipiv, pivoted, b);
    }
}
