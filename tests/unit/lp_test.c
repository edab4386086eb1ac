/* lp_test.c: Lindstedt-Poincare (Sect. 3.2.2) against the paper: the secular
 * coefficients of Eqs. (40)-(41), the NNM amplitudes of Fig. 9 at A1 = 0.3,
 * the linear limit, Eq. (42) and the error statuses. */
#include <math.h>

#include "core/approx.h"
#include "check.h"

/* Eqs. (40)-(41) as printed, mu = 1, lambda = 4/3, written as the cubic
 * forms w[0] A^3 + w[1] A^2 B + w[2] A B^2 + w[3] B^3 over A (resp. B). */
static void paper_coefficients(double w1[4], double w2[4])
{
	const double s7 = sqrt(7.0), d1 = 896.0 * sqrt(14.0), d2 = 896.0 * sqrt(2.0);
	w1[0] = 3.0 * -79.0 / d1;
	w1[1] = 3.0 * 15.0 * (4.0 * s7 - 3.0) / d1;
	w1[2] = 3.0 * 15.0 * (9.0 - 20.0 * s7) / d1;
	w1[3] = 3.0 * 245.0 / d1;
	w2[0] = 3.0 * 5.0 / d2;
	w2[1] = 3.0 * 3.0 * (4.0 * s7 - 83.0) / d2;
	w2[2] = 3.0 * 15.0 * (77.0 - 4.0 * s7) / d2;
	w2[3] = 3.0 * -2191.0 / d2;
}

static void test_coefficients(void)
{
	const dps_rods r = {1.0, 4.0 / 3.0};
	dps_lp_coef c;
	double w1[4], w2[4];
	paper_coefficients(w1, w2);
	check(dps_lp_coefficients(&r, &c) == DPS_OK, "dps_lp_coefficients accepts mu = 1, lambda = 4/3");
	static const char *const term[4] = {"A^3", "A^2 B", "A B^2", "B^3"};
	for (int i = 0; i < 4; i++) {
		check(fabs(c.w1[i] - w1[i]) <= 1e-10, "Omega11 coefficient of %s/A = %.12f, Eq. (40) %.12f (1e-10)",
		      term[i], c.w1[i], w1[i]);
		check(fabs(c.w2[i] - w2[i]) <= 1e-10, "Omega21 coefficient of %s/B = %.12f, Eq. (41) %.12f (1e-10)",
		      term[i], c.w2[i], w2[i]);
	}
	check(fabs(c.omega0[0] - 3.0 * sqrt(14.0) / 14.0) <= 1e-14 && fabs(c.omega0[1] - 1.5 * sqrt(2.0)) <= 1e-14,
	      "Omega10 = 3 sqrt(14)/14, Omega20 = 3 sqrt(2)/2 (Eq. 19)");
}

static void test_paper_numbers(void)
{
	const dps_rods r = {1.0, 4.0 / 3.0};
	/* Fig. 9 at A1 = 0.3 from Eqs. (40)-(41); printed to 8 digits */
	static const struct { int mode; double A2, omega; } ref[2] = {
		{1, 0.45075135, 0.79540304},
		{2, -0.43195571, 1.67714881},
	};
	for (int m = 0; m < 2; m++) {
		/* continued from the linear mode */
		double A1[30];
		for (int i = 0; i < 30; i++)
			A1[i] = 0.01 * (i + 1);
		dps_control ctl = {0};
		dps_table *t;
		dps_status st = dps_lp(&r, ref[m].mode, A1, 30, &ctl, &t);
		check(st == DPS_OK && t->nrows == 30, "paper LP NNM%d followed from A1 = 0.01 to 0.3 (%s)",
		      ref[m].mode, dps_status_string(st));
		if (st != DPS_OK)
			continue;
		const double A2 = dps_table_get(t, 29, 1), w = dps_table_get(t, 29, 2);
		check(fabs(A2 - ref[m].A2) <= 5e-9, "paper LP NNM%d at A1 = 0.3 gives A2 = %.8f (printed %.8f, Eqs. 40-41)",
		      ref[m].mode, A2, ref[m].A2);
		check(fabs(w - ref[m].omega) <= 5e-9, "paper LP NNM%d at A1 = 0.3 gives omega = %.8f (printed %.8f)",
		      ref[m].mode, w, ref[m].omega);
		check(fabs(dps_table_get(t, 29, 5) - dps_table_get(t, 29, 6)) <= 1e-12,
		      "NNM%d: Omega1 = Omega2 at the root (1e-12)", ref[m].mode);
		/* the same point asked alone, from the linear guess */
		dps_table *t1;
		st = dps_lp(&r, ref[m].mode, &A1[29], 1, &ctl, &t1);
		check(st == DPS_OK && fabs(dps_table_get(t1, 0, 1) - A2) <= 1e-14,
		      "NNM%d at A1 = 0.3 alone gives the same A2 (1e-14)", ref[m].mode);
		if (st == DPS_OK)
			dps_table_free(t1);
		dps_table_free(t);
	}
}

static void test_linear_limit(void)
{
	static const dps_rods rods[3] = {{1.0, 4.0 / 3.0}, {1.0, 1.0}, {0.3, 2.5}};
	for (int j = 0; j < 3; j++) {
		dps_linear lm;
		dps_linear_modes(&rods[j], &lm);
		for (int mode = 1; mode <= 2; mode++) {
			const double A1 = 1e-4;
			dps_table *t;
			dps_status st = dps_lp(&rods[j], mode, &A1, 1, NULL, &t);
			if (st != DPS_OK) {
				check(0, "LP NNM%d at mu = %g, lambda = %g: %s", mode, rods[j].mu, rods[j].lambda,
				      dps_status_string(st));
				continue;
			}
			const double dw = fabs(dps_table_get(t, 0, 2) / lm.omega[mode - 1] - 1.0);
			const double db = fabs(dps_table_get(t, 0, 1) / A1 / lm.ratio[mode - 1] - 1.0);
			check(dw < 1e-6 && db < 1e-6,
			      "mu = %g, lambda = %g, A1 = 1e-4: LP NNM%d omega/omega_k - 1 = %.1e, (A2/A1)/b_k - 1 = %.1e (1e-6)",
			      rods[j].mu, rods[j].lambda, mode, dw, db);
			dps_table_free(t);
		}
	}
}

/* q -> -q is a symmetry of Eqs. (21)-(22): A1 -> -A1 gives -A2, the same omega. */
static void test_symmetry(void)
{
	const dps_rods r = {1.0, 4.0 / 3.0};
	const double A1[2] = {0.3, -0.3};
	for (int mode = 1; mode <= 2; mode++) {
		dps_table *t;
		dps_status st = dps_lp(&r, mode, A1, 2, NULL, &t);
		check(st == DPS_OK && fabs(dps_table_get(t, 1, 1) + dps_table_get(t, 0, 1)) <= 1e-15
		          && fabs(dps_table_get(t, 1, 2) - dps_table_get(t, 0, 2)) <= 1e-15,
		      "LP NNM%d at A1 = -0.3 gives -A2 and the same omega (1e-15)", mode);
		dps_table_free(t);
	}
}

static void test_history(void)
{
	const dps_rods r = {1.0, 4.0 / 3.0};
	dps_table *t;
	dps_status st = dps_lp_history(&r, 0.3, 0.45075135, 20.0, 0.01, &t);
	check(st == DPS_OK && t->nrows == 2001, "Eq. (42) history has rows t = 0, 0.01, ..., 20");
	if (st != DPS_OK)
		return;
	check(fabs(dps_table_get(t, 0, 1) - 0.3) <= 1e-15 && fabs(dps_table_get(t, 0, 2) - 0.45075135) <= 1e-15,
	      "Eq. (42) starts at phi = A1, psi = A2");
	dps_lp_coef c;
	dps_lp_coefficients(&r, &c);
	const double X = dps_table_get(t, 1000, 3), Y = dps_table_get(t, 1000, 4);
	check(fabs(dps_table_get(t, 1000, 1) - (X + Y)) <= 1e-15
	          && fabs(dps_table_get(t, 1000, 2) - (c.b[0] * X + c.b[1] * Y)) <= 1e-15,
	      "Eq. (23): phi = X + Y, psi = b1 X + b2 Y along the history");
	dps_table_free(t);
}

static void test_errors(void)
{
	const dps_rods r = {1.0, 4.0 / 3.0}, bad = {0.0, 4.0 / 3.0}, bad2 = {1.0, -1.0};
	const double A1 = 0.3, zero = 0.0;
	dps_table *t;
	check(dps_lp(&r, 3, &A1, 1, NULL, &t) == DPS_EPARAM && !t, "LP mode 3 is refused (DPS_EPARAM)");
	check(dps_lp(&r, 1, &zero, 1, NULL, &t) == DPS_EPARAM && !t, "LP at A1 = 0 is refused (DPS_EPARAM)");
	check(dps_lp(&bad, 1, &A1, 1, NULL, &t) == DPS_EPARAM && !t, "LP with mu = 0 is refused (DPS_EPARAM)");
	check(dps_lp(&bad2, 1, &A1, 1, NULL, &t) == DPS_EPARAM && !t, "LP with lambda = -1 is refused (DPS_EPARAM)");
	check(dps_lp_history(&r, 0.3, 0.4, 1.0, 0.0, &t) == DPS_EPARAM && !t, "LP history with dt = 0 is refused");
	volatile sig_atomic_t stop = 1;
	dps_control ctl = {.interrupt = &stop};
	dps_status st = dps_lp(&r, 1, &A1, 1, &ctl, &t);
	check(st == DPS_EINTERRUPTED && t && t->nrows == 0, "a raised interrupt flag stops LP (DPS_EINTERRUPTED)");
	dps_table_free(t);
	/* far beyond the validity range the mode-2 root leaves its branch */
	double far[60];
	for (int i = 0; i < 60; i++)
		far[i] = 0.05 * (i + 1);
	ctl.interrupt = NULL;
	st = dps_lp(&r, 2, far, 60, &ctl, &t);
	check(st == DPS_OK || (st == DPS_EBRANCH && ctl.note[0] && t), "LP NNM2 to A1 = 3: %s, %zu rows%s%s",
	      dps_status_string(st), t ? t->nrows : 0, ctl.note[0] ? ", note: " : "", ctl.note);
	dps_table_free(t);
}

int main(void)
{
	test_coefficients();
	test_paper_numbers();
	test_linear_limit();
	test_symmetry();
	test_history();
	test_errors();
	return check_done();
}
