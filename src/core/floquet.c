/* floquet.c: Floquet multipliers of periodic orbits from the monodromy
 * matrix (the symplectic characteristic polynomial of floquet.h), and the
 * multipliers of the NNM orbits that dps_nnm finds by shooting. */
#include <math.h>

#include "core/floquet.h"
#include "core/control.h"
#include "core/gauss.h"

/* l + 1/l = z: l = (z +- sqrt(z^2 - 4))/2, on the unit circle when |z| <= 2. */
static void floquet_pair(double z, double re[2], double im[2])
{
	double q = z * z - 4.0;
	if (q <= 0) {
		re[0] = re[1] = 0.5 * z;
		im[0] = 0.5 * sqrt(-q);
		im[1] = -im[0];
	} else {
		/* the larger root first, the smaller as its reciprocal (no cancellation) */
		double big = 0.5 * (z + copysign(sqrt(q), z));
		re[0] = big;
		re[1] = 1.0 / big;
		im[0] = im[1] = 0.0;
	}
}

void dps_floquet_of(const double M[16], dps_floquet *f)
{
	double a = 0, a2 = 0;
	for (int i = 0; i < 4; i++) {
		a += M[5 * i];
		for (int k = 0; k < 4; k++)
			a2 += M[4 * i + k] * M[4 * k + i];
	}
	const double b = 0.5 * (a * a - a2);
	/* z^2 - a z + (b - 2) = 0 */
	double disc = a * a - 4.0 * (b - 2.0);
	double h = disc > 0 ? sqrt(disc) : 0.0;
	double z1 = 0.5 * (a + h), z2 = 0.5 * (a - h);
	if (fabs(z2 - 2.0) < fabs(z1 - 2.0)) {
		double t = z1;
		z1 = z2;
		z2 = t;
	}
	f->z_trivial = z1;
	/* the sum of the roots is a and the trivial root is exactly 2, so
	 * z = a - 2 carries only the error of tr M; the root of the quadratic
	 * would carry the square root of it near a double root (the pair
	 * near +1, where stability changes) */
	f->z = a - 2.0;
	floquet_pair(f->z_trivial, f->re, f->im);
	floquet_pair(f->z, f->re + 2, f->im + 2);
	double mod = hypot(f->re[2], f->im[2]);
	f->stable = fabs(mod - 1.0) <= DPS_FLOQUET_TOL;
}

/* det M, eliminated on a copy: 1 for the monodromy matrix of a periodic
 * orbit (volume is kept in canonical coordinates, and ours differ from them
 * by a change of variables that is the same at both ends). */
static double det_of(const double M[16])
{
	double a[16], d;
	for (int i = 0; i < 16; i++)
		a[i] = M[i];
	dps_gauss(4, a, NULL, &d);
	return d;
}

static const char *const floquet_cols[] = {"A1", "A2", "omega", "period", "re1", "im1",
                                           "re2", "im2", "stable", "z", "trivial_err", "det_err"};
#define FLOQUET_NCOLS 12

dps_status dps_floquet_nnm(const dps_rods *r, int mode, const double *A1, size_t n, double Eend,
                           const dps_tol *tol, dps_control *ctl, dps_table **out)
{
	*out = NULL;
	dps_table *orbits = NULL;
	dps_status st = dps_nnm_to(r, mode, A1, n, Eend, tol, ctl, &orbits);
	if (st != DPS_OK && st != DPS_EBRANCH) {
		dps_table_free(orbits);
		return st;
	}
	const dps_status branch = st;
	dps_table *t = dps_table_new(FLOQUET_NCOLS, floquet_cols);
	if (!t) {
		dps_table_free(orbits);
		return DPS_ENOMEM;
	}
	for (size_t i = 0; i < orbits->nrows && st != DPS_EINTERRUPTED; i++) {
		const double y0[4] = {dps_table_get(orbits, i, 0), dps_table_get(orbits, i, 1), 0, 0};
		const double T = dps_table_get(orbits, i, 3);
		double M[16];
		st = dps_monodromy(r, y0, T, tol, ctl, M, NULL);
		if (st != DPS_OK)
			break;
		dps_floquet f;
		dps_floquet_of(M, &f);
		double row[FLOQUET_NCOLS] = {y0[0], y0[1], dps_table_get(orbits, i, 2), T,
		                             f.re[2], f.im[2], f.re[3], f.im[3], f.stable, f.z,
		                             fabs(f.z_trivial - 2.0), fabs(det_of(M) - 1.0)};
		if (dps_table_add_row(t, row) != 0) {
			st = DPS_ENOMEM;
			break;
		}
		if (fmax(row[10], row[11]) > DPS_FLOQUET_ERR)
			dps_note_add(ctl, "the multipliers at A1 = %.8g are good to ~%.0e only (trivial_err, det_err)",
			             y0[0], fmax(row[10], row[11]));
		st = branch;
	}
	dps_table_free(orbits);
	if (st != DPS_OK && st != DPS_EBRANCH && st != DPS_EINTERRUPTED) {
		dps_table_free(t);
		return st;
	}
	*out = t;
	return st;
}
