/* gauss.h: Gaussian elimination with partial pivoting for the core's small
 * dense systems (internal): the continuation's 3 x 3 Newton system and the
 * determinant of a monodromy matrix. */
#ifndef DPS_GAUSS_H
#define DPS_GAUSS_H

/* A x = b for the n x n row-major A (overwritten by its elimination); b
 * (may be NULL: the determinant alone) is overwritten by x, and *det (may
 * be NULL) receives det A.  -1 when a pivot is exactly zero (A singular;
 * *det is then 0 and b is left half-eliminated). */
int dps_gauss(int n, double *A, double *b, double *det);

#endif
