/* Small dense LU with partial pivoting (the condensed border of a mooring system: 3 unknowns per free
 * point, 6 per free body). Matrices are row-major n × n. */
#ifndef PYMOORFEM_DENSE_H
#define PYMOORFEM_DENSE_H

#include <stdint.h>

/* >>> python */
/* LU of A in place (L unit lower, U upper, the row interchanges in piv). Returns 0, or 1 if singular. */
int dense_lu(double *A, int64_t n, int64_t *piv);
/* overwrite b with A⁻¹ b from dense_lu's factors */
void dense_solve(const double *A, int64_t n, const int64_t *piv, double *b);
/* <<< python */

#endif
