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
	      "mu = %g, lambda = %g, mode %d, A1 = %g .. %g: A2 and omega equal the reference (its own error %.0e) to "
	      "%.1e (worst at A1 = %g); row_err %.1e%s",
	      mu, la, mode, A1[0], A1[n - 1], ref_err, worst, worst_at, ctl.row_err, warned ? ", warned" : "");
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
	printf("worst relative error of a row: %.1e\n", worst_all);
	return check_done();
}
