/* extreme_test.c: NNM rows at the extreme rods and small amplitudes (issue
 * 12, tester's A1-A2).  Where one rod's angle is hundreds of times the
 * other's (mu <= 0.01, lambda >= 300: psi ~ 667 phi on NNM1), an absolute
 * tolerance scaled by the larger amplitude left phi's error uncontrolled
 * and A2 came out up to 3e-8 wrong with no warning.  Each row of dps_nnm
 * is compared here with the quarter-period condition solved independently
 * (reference.h: long-double RK4, Newton with a difference Jacobian) at n
 * and 2n steps, extrapolated; the reference's own error (the difference of
 * the two over 15) must be below REF_OK, or the case is not a check.  A row
 * must equal the reference to ROW_TOL relative in A2 and omega, or carry
 * the row_err warning (dps_control.row_err above DPS_ROW_ERR_WARN) with an
 * estimate not below the real error. */
#include <math.h>
#include <stdio.h>

#include "core/dps_core.h"
#include "check.h"
#include "integrator.h"
#include "reference.h"

static const dps_tol tol = {DPS_RTOL_DEFAULT, DPS_ATOL_DEFAULT};

/* Digits printed: 10 significant, so 1e-10 relative is the last one. */
#define ROW_TOL 1e-10
#define REF_OK 1e-12
#define REF_STEPS 1200
/* near a fold the reference is good to this only (rows off by ~1e-10 are
 * what is checked there) */
#define REF_FOLD_OK 1e-11

static double worst_all;

static void check_rod(double mu, double la, int mode, const double *A1, size_t n)
{
	const dps_rods r = {mu, la};
	dps_control ctl = {.integrator = test_integrator()};
	dps_table *t = NULL;
	const dps_status st = dps_nnm(&r, mode, A1, n, &tol, &ctl, &t);
	double worst = 0, worst_at = 0, ref_err = 0;
	for (size_t i = 0; st == DPS_OK && i < n; i++) {
		const double A2 = dps_table_get(t, i, 1), w = dps_table_get(t, i, 2);
		ld a1 = A2, t1 = 0.5L * DPS_PI / w, a2 = a1, t2 = t1;
		const int ok = ref_nnm_quarter(mu, la, A1[i], &a1, &t1, REF_STEPS)
		               && ref_nnm_quarter(mu, la, A1[i], &a2, &t2, 2 * REF_STEPS);
		const ld ar = a2 + (a2 - a1) / 15, tr = t2 + (t2 - t1) / 15, wr = 0.5L * DPS_PI / tr;
		ref_err = fmax(ref_err, ok ? (double)fmaxl(fabsl((a2 - a1) / 15 / ar), fabsl((t2 - t1) / 15 / tr)) : 1);
		const double e = fmax((double)fabsl((A2 - ar) / ar), (double)fabsl((w - wr) / wr));
		if (e > worst) {
			worst = e;
			worst_at = A1[i];
		}
	}
	const int warned = ctl.row_err > DPS_ROW_ERR_WARN;
	worst_all = fmax(worst_all, worst);
	check(st == DPS_OK && ref_err < REF_OK && (worst <= ROW_TOL || (warned && ctl.row_err >= worst)),
	      "mu = %g, lambda = %g, mode %d, A1 = %.10g .. %.10g: A2 and omega equal the reference (its own error %.0e) to "
	      "%.1e (worst at A1 = %.10g); row_err %.1e%s",
	      mu, la, mode, A1[0], A1[n - 1], ref_err, worst, worst_at, ctl.row_err, warned ? ", warned" : "");
	dps_table_free(t);
}

/* Near a fold in A1, A1 held makes the reference's Newton as ill
 * conditioned as dps's; with A2 held it is not.  A1(A2) by the reference
 * (A2 held, n steps), and the secant on A2 to A1(A2) = a from the guess
 * *A2, *tq; 1 when both converged. */
static int ref_at_fold(ld mu, ld la, ld a, ld *A2, ld *tq, int n)
{
	ld x0 = *A2, x1 = *A2 * (1 + 1e-7L), t0 = *tq, t1 = *tq, a0 = a, a1 = a;
	if (!ref_nnm_quarter_fix(mu, la, &a0, &x0, 1, &t0, n) || !ref_nnm_quarter_fix(mu, la, &a1, &x1, 1, &t1, n))
		return 0;
	for (int it = 0; it < 30; it++) {
		if (a1 == a0)
			break;
		ld x2 = x1 - (a1 - a) * (x1 - x0) / (a1 - a0), a2 = a1, t2 = t1;
		if (!ref_nnm_quarter_fix(mu, la, &a2, &x2, 1, &t2, n))
			return 0;
		x0 = x1, a0 = a1, t0 = t1;
		x1 = x2, a1 = a2, t1 = t2;
		if (fabsl(x1 - x0) <= 1e-16L * fabsl(x1)) {
			*A2 = x1;
			*tq = t1;
			return 1;
		}
	}
	return 0;
}

/* dps_nnm's row at A1 = a, near the fold of mode `mode`, against
 * ref_at_fold at 2 and 4 REF_STEPS extrapolated: to ROW_TOL, or
 * warned with an estimate not below the error. */
static void check_near_fold(double mu, double la, int mode, double a, double A2_guess, double tq_guess)
{
	const dps_rods r = {mu, la};
	dps_control ctl = {.integrator = test_integrator()};
	dps_table *t = NULL;
	const dps_status st = dps_nnm(&r, mode, &a, 1, &tol, &ctl, &t);
	double e = 1, ref_err = 1;
	if (st == DPS_OK) {
		const double A2 = dps_table_get(t, 0, 1), w = dps_table_get(t, 0, 2);
		/* the reference from a guess of its own, on the side of the fold
		 * of the family (dps's row may be far off there, and warned) */
		ld a1 = A2_guess, t1 = tq_guess, a2 = a1, t2 = t1, a4 = a1, t4 = t1;
		if (ref_at_fold(mu, la, a, &a1, &t1, REF_STEPS) && ref_at_fold(mu, la, a, &a2, &t2, 2 * REF_STEPS)
		    && ref_at_fold(mu, la, a, &a4, &t4, 4 * REF_STEPS)) {
			/* the fold multiplies RK4's error: the extrapolation from n, 2n
			 * checked against the one from 2n, 4n */
			const ld ar = a4 + (a4 - a2) / 15, tr = t4 + (t4 - t2) / 15, wr = 0.5L * DPS_PI / tr;
			const ld ar1 = a2 + (a2 - a1) / 15, tr1 = t2 + (t2 - t1) / 15;
			ref_err = (double)fmaxl(fabsl((ar - ar1) / ar), fabsl((tr - tr1) / tr));
			e = fmax((double)fabsl((A2 - ar) / ar), (double)fabsl((w - wr) / wr));
		}
	}
	const int warned = ctl.row_err > DPS_ROW_ERR_WARN;
	worst_all = fmax(worst_all, e);
	check(st == DPS_OK && ref_err < REF_FOLD_OK && (e <= ROW_TOL || (warned && ctl.row_err >= e)),
	      "mu = %g, lambda = %g, mode %d near its fold in A1, A1 = %.10g: A2 and omega equal the reference "
	      "(A2 held; its own error %.0e) to %.1e; row_err %.1e%s",
	      mu, la, mode, a, ref_err, e, ctl.row_err, warned ? ", warned" : "");
	dps_table_free(t);
}

int main(void)
{
	/* all below the first fold in A1 (7.4e-4 at mu = 1e-3, lambda = 1e3;
	 * 3.4e-4 at lambda = 10) */
	const double A1[] = {1e-6, 2e-6, 5e-6, 1e-5, 1e-4, 3e-4};
	const size_t n = sizeof A1 / sizeof A1[0];
	const double rods[][2] = {{1e-3, 1e3}, {1e-3, 300}, {3e-3, 1e3}, {0.01, 1e3}, {1e-3, 100}, {1e-3, 10},
	                          {0.1, 1e3},  {1, 1e3},    {1e3, 1e3},  {1e3, 1e-3}, {1e-3, 1e-3}, {1e3, 1}};
	for (size_t k = 0; k < sizeof rods / sizeof rods[0]; k++)
		check_rod(rods[k][0], rods[k][1], 1, A1, n);
	const double rods2[][2] = {{1e-3, 1e3}, {1e3, 1e-3}, {1e3, 1e3}};
	for (size_t k = 0; k < sizeof rods2 / sizeof rods2[0]; k++)
		check_rod(rods2[k][0], rods2[k][1], 2, A1, n);
	/* mode 2 of mu = lambda = 1e-3: psi is 668000 phi, and the family
	 * folds at A1 = 1.5e-6 */
	const double tiny[] = {1e-9, 1e-8, 1e-7};
	check_rod(1e-3, 1e-3, 2, tiny, sizeof tiny / sizeof tiny[0]);

	/* tester's B1: the start Newton wandered at the noise and found "no
	 * orbit at the linear mode's A1" */
	const double b1a[] = {1e-4}, b1b[] = {0.01}, b1c[] = {2e-4}, b1d[] = {2.5e-4}, b1e[] = {3.5e-4};
	check_rod(0.3, 1e3, 1, b1a, 1);
	check_rod(0.03, 1e3, 1, b1b, 1);
	check_rod(1, 1e3, 1, b1c, 1);
	check_rod(1, 1e3, 1, b1d, 1);
	check_rod(1, 1e3, 1, b1e, 1);
	const double b1f[] = {1e-8, 1e-6, 1e-4};
	check_rod(0.03, 1e3, 1, b1f, 3);
	/* tester's B2: rows that depended on the grid (a start at a tiny A1
	 * took its tangent from noise: "step too small", a fold at A1 < 0) */
	const double b2a[] = {1e-14, 0.5}, b2b[] = {1e-12, 1e-8}, b2c[] = {1e-8, 1e-12};
	const double b2d[] = {1e-12, 1e-6, 1e-4, 1e-3}, b2e[] = {2.5e-5, 3e-5};
	double b2f[10];
	for (int i = 0; i < 10; i++)
		b2f[i] = 5e-6 + 1e-5 * i;
	check_rod(1, 1, 1, b2a, 2);
	check_rod(1e3, 1e3, 1, b2b, 2);
	check_rod(1e3, 1e3, 1, b2c, 2);
	check_rod(100, 1e3, 1, b2d, 4);
	check_rod(1e-3, 1e3, 1, b2e, 2);
	check_rod(1e-3, 1e3, 1, b2f, 10);
	/* tester's B3: 1e-9 and 1e-8 before the fold in A1 of mode 2 at
	 * 0.28601067398, where A2 is that much less well conditioned */
	check_near_fold(3, 0.5, 2, 0.286010673, -1.897, 1.078);
	check_near_fold(3, 0.5, 2, 0.28601066, -1.897, 1.078);
	printf("worst relative error of a row: %.1e\n", worst_all);
	return check_done();
}
