/* branch_twin.c: is an orbit of a branch one already listed?  A branch's
 * orbits keep one time reversal, so each meets its fixed set twice a
 * period: at rest at its start and half a period on (brake orbits), or
 * through phi = psi = 0 then and half a period on.  A family of them can
 * list an orbit from either end: where family 1 of a point is a loop
 * through the point and its mirror image, family 2 on the other side is
 * its orbits from their other end (tester 5: NNM1's 2:5 of equal rods);
 * a branch joining two points of one type is found from both, and a loop
 * meets each of its orbits twice (tester 6: lambda = 0.9, NNM1's 1:4 and
 * 1:3).  Told apart by the rows at one energy, each landed there by
 * Newton: the same period, and a start equal to the other's start or to
 * its state half a period on (integrated here). */
#include <math.h>
#include <stdlib.h>

#include "core/branch.h"
#include "core/family.h"
#include "core/integrate.h"

/* Rows landed on one requested E (each to the Newton tolerance) match to
 * this, relative; one orbit's rows agree to ~1e-11, other orbits' differ
 * in the first digits or more. */
#define TWIN_SAME_E 1e-8
#define TWIN_SAME 1e-7
/* Rows this near a point or its mirror image (in A1, A2) are not
 * compared: the follower stops a branch within 0.06 of them ("back at
 * the family"), so the other branch's rows there may have no twin. */
#define TWIN_NEAR 0.12

dps_status dps_branch_keys(const dps_rods *r, const dps_tol *tol, dps_control *ctl, const dps_table *t,
                           const size_t *rows, size_t n, double *keys)
{
	dps_integ *in = NULL;
	dps_status st = dps_integ_new_kind(r, tol, DPS_INTEGRATOR_CVODE, &in);
	for (size_t i = 0; st == DPS_OK && i < n; i++) {
		const size_t row = rows ? rows[i] : i;
		double *k = keys + 2 * DPS_ORBIT_KEY * i, *h = k + DPS_ORBIT_KEY;
		const double y0[4] = {dps_table_get(t, row, DPS_FAM_A1), dps_table_get(t, row, DPS_FAM_A2),
		                      dps_table_get(t, row, DPS_BRANCH_V1), dps_table_get(t, row, DPS_BRANCH_V2)};
		const double P = dps_table_get(t, row, DPS_FAM_PERIOD_COL), half = 0.5 * P;
		k[0] = h[0] = dps_table_get(t, row, DPS_FAM_E);
		k[1] = h[1] = P;
		for (int j = 0; j < 4; j++)
			k[2 + j] = y0[j];
		st = dps_integ_start(in, y0, DPS_EVENT_NONE);
		if (st == DPS_OK)
			st = dps_integ_advance(in, half, half, h + 2, ctl);
	}
	dps_integ_free(in, ctl);
	return st;
}

/* Whether b's start is s times a's (s = 1, or -1 for the mirror image). */
static int same_start(const double *a, const double *b, double s)
{
	double size = 0, d = 0;
	for (int k = 2; k < DPS_ORBIT_KEY; k++) {
		size = fmax(size, fabs(a[k]));
		d = fmax(d, fabs(s * a[k] - b[k]));
	}
	return d <= TWIN_SAME * fmax(1.0, size);
}

int dps_branch_same_orbit(const double a[2 * DPS_ORBIT_KEY], const double b[2 * DPS_ORBIT_KEY], int mirror)
{
	if (!(fabs(a[0] - b[0]) <= TWIN_SAME_E * fmax(1.0, fabs(a[0]))) || !(fabs(a[1] - b[1]) <= TWIN_SAME * a[1]))
		return 0;
	for (double s = 1; s >= (mirror ? -1 : 1); s -= 2)
		if (same_start(a, b, s) || same_start(a + DPS_ORBIT_KEY, b, s))
			return 1;
	return 0;
}

int dps_branch_far(const double *points, size_t npoints, double A1, double A2)
{
	for (size_t i = 0; i < npoints; i++)
		for (int s = 1; s >= -1; s -= 2)
			if (hypot(A1 - s * points[2 * i], A2 - s * points[2 * i + 1]) <= TWIN_NEAR)
				return 0;
	return 1;
}

int dps_branch_listed(const double *keys, size_t n, const double b[2 * DPS_ORBIT_KEY], int mirror)
{
	for (size_t j = 0; j < n; j++)
		if (dps_branch_same_orbit(keys + 2 * DPS_ORBIT_KEY * j, b, mirror))
			return 1;
	return 0;
}

size_t dps_bif_points_like(const dps_table *bif, size_t row, double *points)
{
	size_t n = 0;
	for (size_t i = 0; i < bif->nrows; i++)
		if (dps_table_get(bif, i, DPS_BIF_TYPE) == dps_table_get(bif, row, DPS_BIF_TYPE)
		    && dps_table_get(bif, i, DPS_BIF_P) == dps_table_get(bif, row, DPS_BIF_P)
		    && dps_table_get(bif, i, DPS_BIF_Q) == dps_table_get(bif, row, DPS_BIF_Q)) {
			points[2 * n] = dps_table_get(bif, i, DPS_BIF_A1);
			points[2 * n + 1] = dps_table_get(bif, i, DPS_BIF_A2);
			n++;
		}
	return n;
}
