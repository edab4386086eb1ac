/* branch_test.c: the bifurcation points of dps_bif (branch.h) against a
 * direct scan of the Floquet multipliers along the family: its orbits by
 * shooting (dps_nnm_to, not the continuation), the monodromy matrix over
 * the period (dps_floquet_nnm) and the fundamental matrix over half of it
 * (dps_monodromy).  Each point is where the scan's test function changes
 * sign, to 1e-6 in A1, and the scan finds no sign change that dps_bif
 * misses.  Every orbit of a branch (dps_branch) returns to its start after
 * its period, by the long-double RK4 of reference.h. */
#include <math.h>
#include <stdlib.h>

#include "core/branch.h"
#include "core/family.h"
#include "core/floquet.h"
#include "check.h"
#include "reference.h"

static const dps_tol tol = {DPS_RTOL_DEFAULT, DPS_ATOL_DEFAULT};

/* The scan's spacing near a point (linear interpolation: ~h^2 off) and
 * over the whole family. */
#define FINE 1e-4
#define COARSE 0.005
#define MAXSCAN 400

/* At the orbits A1[0..n) by shooting: z = tr M - 2 of the monodromy
 * matrix and the half map's zh = -tr P - 2 (P over T/2, S = -I).  The
 * number of orbits found. */
static size_t scan(const dps_rods *r, int mode, const double *A1, size_t n, double *z, double *zh)
{
	dps_table *f = NULL;
	dps_status st = dps_floquet_nnm(r, mode, A1, n, NAN, &tol, NULL, &f);
	if ((st != DPS_OK && st != DPS_EBRANCH) || !f)
		return 0;
	size_t m = f->nrows;
	for (size_t i = 0; i < m; i++) {
		const double y0[4] = {dps_table_get(f, i, 0), dps_table_get(f, i, 1), 0, 0};
		double P[16];
		z[i] = dps_table_get(f, i, 9);
		if (dps_monodromy(r, y0, 0.5 * dps_table_get(f, i, 3), &tol, NULL, P, NULL) != DPS_OK) {
			m = i;
			break;
		}
		zh[i] = -(P[0] + P[5] + P[10] + P[15]) - 2.0;
	}
	dps_table_free(f);
	return m;
}

/* The test function of a point of type `type` and multiplier p:q: z -
 * 2 cos(2 pi p/q), or zh for -1. */
static double test_fn(int type, int p, int q, double z, double zh)
{
	return type == DPS_BIF_DOUBLING ? zh : z - 2.0 * cos(2.0 * DPS_PI * p / q);
}

static int changes(double a, double b)
{
	return (a > 0) != (b > 0);
}

/* Family `mode` of (mu, la): each point of dps_bif within 1e-6 in A1 of
 * the fine scan's root, and as many points of each p:q as the coarse scan
 * has sign changes (counting to A1 = A1end). */
static void check_family(double mu, double la, int mode, double A1end, size_t expect)
{
	const dps_rods r = {mu, la};
	const dps_cont_opts o = {.mode = mode, .by = DPS_CONT_STEPS, .Eend = NAN, .ds = 0.02,
	                         .maxsteps = 2000, .qmax = 5};
	dps_table *t = NULL;
	dps_status st = dps_bif(&r, &o, &tol, NULL, &t);
	if (st != DPS_OK) {
		check(0, "mu = %g, lambda = %g, mode %d: dps_bif failed (%s)", mu, la, mode, dps_status_string(st));
		return;
	}
	double worst = 0, A1[MAXSCAN], z[MAXSCAN], zh[MAXSCAN];
	for (size_t i = 0; i < t->nrows; i++) {
		const double a = dps_table_get(t, i, DPS_BIF_A1);
		const int type = (int)dps_table_get(t, i, DPS_BIF_TYPE);
		const int p = (int)dps_table_get(t, i, DPS_BIF_P), q = (int)dps_table_get(t, i, DPS_BIF_Q);
		const double k0 = floor(a / FINE) - 2;
		for (int k = 0; k < 6; k++)
			A1[k] = (k0 + k) * FINE;
		const size_t m = scan(&r, mode, A1, 6, z, zh);
		double root = INFINITY;
		for (size_t k = 0; k + 1 < m; k++) {
			const double g0 = test_fn(type, p, q, z[k], zh[k]), g1 = test_fn(type, p, q, z[k + 1], zh[k + 1]);
			if (changes(g0, g1))
				root = A1[k] - g0 * (A1[k + 1] - A1[k]) / (g1 - g0);
		}
		worst = fmax(worst, fabs(root - a));
	}
	/* the coarse scan: sign changes of every test function */
	size_t n = 0;
	for (; n < MAXSCAN && (n + 1) * COARSE < A1end; n++)
		A1[n] = (n + 1) * COARSE;
	size_t missed = 0, found = 0;
	const size_t m = scan(&r, mode, A1, n, z, zh);
	for (int q = 2; q <= 5; q++)
		for (int p = 1; 2 * p <= q; p++) {
			if (p == 2 && q == 4)
				continue;
			const int type = q == 2 ? DPS_BIF_DOUBLING : DPS_BIF_RESONANCE;
			size_t crossings = 0, rows = 0;
			for (size_t k = 0; k + 1 < m; k++)
				crossings += changes(test_fn(type, p, q, z[k], zh[k]), test_fn(type, p, q, z[k + 1], zh[k + 1]));
			for (size_t i = 0; i < t->nrows; i++)
				rows += dps_table_get(t, i, DPS_BIF_P) == p && dps_table_get(t, i, DPS_BIF_Q) == q
				        && dps_table_get(t, i, DPS_BIF_A1) < A1[m - 1];
			missed += crossings != rows;
			found += rows;
		}
	check(t->nrows == expect && worst < 1e-6 && missed == 0 && m > 0,
	      "mu = %g, lambda = %g, NNM%d: %zu bifurcation points (%zu expected), each within %.1e of a direct "
	      "scan of the multipliers at spacing %g (1e-6 asked); the scan at spacing %g finds the same %zu "
	      "crossings of -1 and p:q up to q = 5 (%zu test functions disagree)",
	      mu, la, mode, t->nrows, expect, worst, FINE, COARSE, found, missed);
	dps_table_free(t);
}

/* RK4 steps per period of the reference: a step under 6e-4 for the
 * periods here (up to 23), an error ~ h^4 far below the 1e-9 asked. */
#define REF_STEPS 40000

/* The branch at row `point` of bif of (mu, la) family `mode`: every row
 * from rest at (A1, A2) back at its start after its period within 1e-9
 * relative, and (but for its first rows, near the point) at rest at T/2
 * away from its start: not the family repeated. */
static void check_branch(double mu, double la, int mode, size_t point, size_t maxsteps)
{
	const dps_rods r = {mu, la};
	const dps_cont_opts o = {.mode = mode, .by = DPS_CONT_STEPS, .Eend = NAN, .ds = 0.02,
	                         .maxsteps = maxsteps, .qmax = 5};
	dps_table *b = NULL, *t = NULL;
	dps_status st = dps_bif(&r, &o, &tol, NULL, &b);
	if (st == DPS_OK)
		st = dps_branch(&r, &o, b, point, &tol, NULL, &t);
	if (st != DPS_OK) {
		check(0, "mu = %g, lambda = %g, mode %d: the branch at point %zu failed (%s)", mu, la, mode, point + 1,
		      dps_status_string(st));
		dps_table_free(b);
		return;
	}
	double worst = 0, apart = INFINITY;
	for (size_t i = 0; i < t->nrows; i++) {
		const ld A1 = dps_table_get(t, i, DPS_FAM_A1), A2 = dps_table_get(t, i, DPS_FAM_A2);
		const ld T = dps_table_get(t, i, DPS_FAM_PERIOD_COL), h = T / REF_STEPS;
		ld y[4] = {A1, A2, 0, 0}, half[4] = {0, 0, 0, 0};
		for (int k = 0; k < REF_STEPS; k++) {
			ld n[4];
			ref_step(mu, la, y, h, n);
			for (int j = 0; j < 4; j++)
				y[j] = n[j];
			if (k + 1 == REF_STEPS / 2)
				for (int j = 0; j < 4; j++)
					half[j] = y[j];
		}
		const double scale = fmax(fabs((double)A1), fabs((double)A2));
		double e = 0;
		for (int j = 0; j < 4; j++)
			e = fmax(e, fabs((double)(y[j] - (j == 0 ? A1 : j == 1 ? A2 : 0))));
		worst = fmax(worst, e / scale);
		if (i >= 3)
			apart = fmin(apart, hypot((double)(half[0] - A1), (double)(half[1] - A2)));
	}
	check(t->nrows > 3 && worst < 1e-9 && apart > 1e-2,
	      "mu = %g, lambda = %g, NNM%d: the %zu orbits of the branch at bif point %zu (type %g, period %g T) "
	      "return to their start after their period within %.1e relative by long-double RK4 (1e-9 asked), "
	      "and are at rest at T/2 at least %.2g from their start (not the family repeated)",
	      mu, la, mode, t->nrows, point + 1, dps_table_get(b, point, DPS_BIF_TYPE),
	      dps_table_get(b, point, DPS_BIF_Q), worst, apart);
	dps_table_free(b);
	dps_table_free(t);
}

int main(void)
{
	/* equal rods: NNM2 meets 2:5 twice, -1, 1:3, 1:4, 1:5, then +1
	 * before Esep = -1; NNM1 1:3 and 2:5 */
	check_family(1, 1, 2, 0.9, 7);
	check_family(1, 1, 1, 1.09, 2);
	check_family(1, 4.0 / 3.0, 2, 1.2, 7);
	check_family(1, 4.0 / 3.0, 1, 1.22, 4);
	/* the orbits of period 2T where NNM2 of equal rods passes -1, to the
	 * separatrix energy */
	check_branch(1, 1, 2, 1, 2000);
	/* the orbits of period 3T at the 1:3 points of both families: NNM2's
	 * to the separatrix energy, NNM1's back to its mirror image */
	check_branch(1, 1, 2, 3, 2000);
	check_branch(1, 1, 1, 0, 2000);
	return check_done();
}
