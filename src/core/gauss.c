/* gauss.c: Gaussian elimination with partial pivoting (gauss.h). */
#include <math.h>
#include <stddef.h>

#include "core/gauss.h"

static void swap(double *x, double *y)
{
	const double t = *x;
	*x = *y;
	*y = t;
}

int dps_gauss(int n, double *A, double *b, double *det)
{
	double d = 1.0;
	for (int k = 0; k < n; k++) {
		int p = k;
		for (int i = k + 1; i < n; i++)
			if (fabs(A[n * i + k]) > fabs(A[n * p + k]))
				p = i;
		if (A[n * p + k] == 0) {
			if (det)
				*det = 0.0;
			return -1;
		}
		if (p != k) {
			for (int j = 0; j < n; j++)
				swap(&A[n * k + j], &A[n * p + j]);
			if (b)
				swap(&b[k], &b[p]);
			d = -d;
		}
		d *= A[n * k + k];
		for (int i = k + 1; i < n; i++) {
			const double m = A[n * i + k] / A[n * k + k];
			for (int j = k; j < n; j++)
				A[n * i + j] -= m * A[n * k + j];
			if (b)
				b[i] -= m * b[k];
		}
	}
	if (det)
		*det = d;
	for (int k = n - 1; b && k >= 0; k--) {
		for (int j = k + 1; j < n; j++)
			b[k] -= A[n * k + j] * b[j];
		b[k] /= A[n * k + k];
	}
	return 0;
}
