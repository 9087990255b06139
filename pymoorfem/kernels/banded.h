/* Banded matrices in LAPACK's general band storage, factorised and solved.
 *
 * A matrix A (n × n) with kl sub- and ku super-diagonals is stored column-major in ``ab`` with
 * ld = 2 kl + ku + 1 rows, as ab[(kl + ku + i − j) + ld j] = A[i, j]; the top kl rows hold the fill-in of
 * partial pivoting. The factorisations are unblocked LUs (as LAPACK's dgbtf2/dgbtrs): for the small
 * bandwidths of 1-D elements they are as fast as LAPACK's. */
#ifndef PYMOORFEM_BANDED_H
#define PYMOORFEM_BANDED_H

#include <stdbool.h>
#include <stdint.h>

/* >>> python */
/* LU without row interchanges, in place. Returns 0, or −1 (ab destroyed) when a pivot is small relative
 * to its column: then rebuild the matrix and use band_factor_pivot. The matrices of mooring lines are
 * dominated by their symmetric positive definite part, for which no pivoting is needed; skipping it
 * halves the work. */
int band_factor_nopivot(double *ab, int64_t n, int64_t kl, int64_t ku);
/* LU with partial pivoting, in place (dgbtf2). Returns 0, or j + 1 if U[j, j] = 0. */
int band_factor_pivot(double *ab, int64_t n, int64_t kl, int64_t ku, int64_t *ipiv);
/* LU factors of ``matrix`` (kl = ku) into ``factors``, with the rows and columns of the ``constrained``
 * unknowns replaced by the identity: without row interchanges when every pivot is large enough, else
 * with partial pivoting (then *pivoted = true). ``matrix`` is kept. Returns 0, or 1 when singular. */
int band_factor(const double *matrix, double *factors, int64_t n, int64_t kl, int64_t *ipiv,
                const bool *constrained, bool *pivoted);
/* overwrite b (n,) with A⁻¹ b from the factors in ab (``pivoted``: from band_factor_pivot) */
void band_substitute(const double *ab, int64_t n, int64_t kl, int64_t ku, const int64_t *ipiv, bool pivoted,
                     double *b);
/* <<< python */

#endif
