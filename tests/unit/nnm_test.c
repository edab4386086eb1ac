/* nnm_test.c: NNM shooting (Sec. 3.2.1) against the paper's values and an
 * independent long-double integration, periodicity, the linear limit, the
 * end of a branch, and fscan. */
#include <math.h>
#include <signal.h>
#include <string.h>

#include "core/dps_core.h"
#include "check.h"
#include "integrator.h"
#include "reference.h"

#define REF_STEP 5e-4L

static const dps_tol tol = {DPS_RTOL_DEFAULT, DPS_ATOL_DEFAULT};

/* The branch over A1 = 0.01 ... 0.7 against the reference's shooting on
 * the first phi = 0 crossing (Sec. 3.2.1), from each of its A2; a family
 * that reaches Esep before 0.7 ends there (end = 1). */
static void check_against_reference(double mu, double la, int mode, int end)
{
	const double A1[] = {0.01, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7};
	const size_t n = sizeof A1 / sizeof A1[0];
	const dps_rods r = {mu, la};
	dps_control ctl = {.integrator = test_integrator()};
	dps_table *t;
	dps_status st = dps_nnm(&r, mode, A1, n, &tol, &ctl, &t);
	dps_levels lv;
	dps_levels_of(&r, &lv);
	const size_t k = t ? t->nrows : 0;
	const double Elast = k ? dps_table_get(t, k - 1, 4) : NAN;
	check(end ? st == DPS_EBRANCH && k > 1 && k < n && strstr(ctl.note, "separatrix energy") && Elast < lv.Esep
	          : st == DPS_OK && k == n,
	      "mu = %g, lambda = %g, mode %d: branch followed over A1 = 0.01 ... 0.7%s (%zu rows; %s%s%s)", mu,
	      la, mode, end ? " up to Esep" : "", k, dps_status_string(st), ctl.note[0] ? ": " : "", ctl.note);
	double wA2 = 0, wom = 0, wret = 0, wdE = 0, wfull = 0, whalf = 0;
	int sign_ok = 1;
	for (size_t i = 0; i < k; i++) {
		ld A2 = dps_table_get(t, i, 1), tau;
		sign_ok &= mode == 1 ? A2 > 0 : A2 < 0;
		ld ref = ref_nnm(mu, la, A1[i], A2, A2 * (1 + 1e-7L), REF_STEP, &tau);
		ld om = 2 * DPS_PI / (4 * tau);
		wA2 = fmax(wA2, (double)fabsl((A2 - ref) / ref));
		wom = fmax(wom, (double)fabsl((dps_table_get(t, i, 2) - om) / om));
		wret = fmax(wret, dps_table_get(t, i, 5));
		wdE = fmax(wdE, dps_table_get(t, i, 6));
		/* the row's orbit (A1, A2, period) by the reference over the whole
		 * period: back at its start, and at T/2 as far from -(A1, A2) at
		 * rest as return_err says (dps checks the return at T/2 by the
		 * orbit's symmetry) */
		const ld T = dps_table_get(t, i, 3), y0[4] = {A1[i], A2, 0, 0};
		const long m = (long)ceill(T / 2 / REF_STEP);
		const ld h = T / 2 / m;
		ld y[4] = {y0[0], y0[1], 0, 0}, half = 0, full = 0;
		for (long j = 0; j < 2 * m; j++) {
			ld yn[4];
			ref_step(mu, la, y, h, yn);
			for (int c = 0; c < 4; c++)
				y[c] = yn[c];
			if (j + 1 == m)
				for (int c = 0; c < 4; c++)
					half = fmaxl(half, fabsl(y[c] + y0[c]));
		}
		for (int c = 0; c < 4; c++)
			full = fmaxl(full, fabsl(y[c] - y0[c]));
		wfull = fmax(wfull, (double)full);
		whalf = fmax(whalf, fabs(dps_table_get(t, i, 5) - (double)half));
	}
	check(wA2 < 1e-9 && wom < 1e-9,
	      "mu = %g, lambda = %g, mode %d: A2 and omega equal the long-double RK4 reference to 1e-9 (worst %.1e, %.1e)",
	      mu, la, mode, wA2, wom);
	check(sign_ok, "mu = %g, lambda = %g, mode %d: A2 keeps the sign of b%d (%s)", mu, la, mode, mode,
	      mode == 1 ? "in phase" : "out of phase");
	check(wret < 1e-8 && wdE < 1e-10,
	      "mu = %g, lambda = %g, mode %d: each orbit at rest at -(A1, A2) after half a period (worst %.1e) with |dE| %.1e",
	      mu, la, mode, wret, wdE);
	/* measured worst: DOP853 4.8e-13 and 2.0e-13, CVODE 2.1e-11 and 6.3e-12 */
	const int cv = test_integrator() == DPS_INTEGRATOR_CVODE;
	check(wfull < (cv ? 1e-10 : 5e-12) && whalf < (cv ? 3e-11 : 2e-12),
	      "mu = %g, lambda = %g, mode %d: by the reference each row's orbit is back at its start after the period "
	      "(worst %.1e) and return_err is its distance from -(A1, A2) at T/2 (to %.1e)",
	      mu, la, mode, wfull, whalf);
	dps_table_free(t);
}

/* Issue 12, section 3: A2 and omega to 1e-9 relative at every amplitude
 * from 1e-8 up with the default tolerances (the absolute one scales with
 * the amplitude), against the linear limit (Eqs. 15-16: the O(A1^2)
 * correction is below 1e-11 up to A1 = 1e-6) and against the reference's
 * quarter-period solution (RK4 of 600 and 1200 steps, extrapolated). */
static void check_small_amplitudes(double mu, double la, int mode)
{
	const double A1[] = {1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3};
	const size_t n = sizeof A1 / sizeof A1[0];
	const dps_rods r = {mu, la};
	dps_control ctl = {.integrator = test_integrator()};
	dps_table *t;
	dps_status st = dps_nnm(&r, mode, A1, n, &tol, &ctl, &t);
	ld om, b;
	ref_linear(mu, la, mode, &om, &b);
	double wlin = 0, wref = 0, wret = 0;
	for (size_t i = 0; st == DPS_OK && i < n; i++) {
		const double A2 = dps_table_get(t, i, 1), w = dps_table_get(t, i, 2);
		if (A1[i] <= 1e-6)
			wlin = fmax(wlin, fmax((double)fabsl((A2 / A1[i] - b) / b), (double)fabsl((w - om) / om)));
		ld a1 = A2, t1 = 0.5L * DPS_PI / w, a2 = a1, t2 = t1;
		ref_nnm_quarter(mu, la, A1[i], &a1, &t1, 600);
		ref_nnm_quarter(mu, la, A1[i], &a2, &t2, 1200);
		const ld ar = a2 + (a2 - a1) / 15, tr = t2 + (t2 - t1) / 15, wr = 0.5L * DPS_PI / tr;
		wref = fmax(wref, fmax((double)fabsl((A2 - ar) / ar), (double)fabsl((w - wr) / wr)));
		wret = fmax(wret, dps_table_get(t, i, 5) / A1[i]);
	}
	check(st == DPS_OK && wlin < 1e-9 && wref < 1e-9 && wret < 1e-8,
	      "mu = %g, lambda = %g, mode %d, A1 = 1e-8 ... 1e-3: omega and A2/A1 equal the linear omega%d, b%d to %.1e "
	      "(A1 <= 1e-6) and the reference to %.1e; return_err/A1 %.1e",
	      mu, la, mode, mode, mode, wlin, wref, wret);
	dps_table_free(t);
}

static void check_paper(int mode, double A2p, double omp)
{
	const dps_rods r = {1, 4.0 / 3.0};
	const double A1 = 0.3;
	dps_control ctl = {.integrator = test_integrator()};
	dps_table *t;
	dps_status st = dps_nnm(&r, mode, &A1, 1, &tol, &ctl, &t);
	double A2 = st == DPS_OK ? dps_table_get(t, 0, 1) : NAN, om = st == DPS_OK ? dps_table_get(t, 0, 2) : NAN;
	check(fabs(A2 - A2p) < 5e-9 && fabs(om - omp) < 5e-9,
	      "mu = 1, lambda = 4/3, A1 = 0.3: NNM%d has A2 = %.8f, omega = %.8f (paper: %.8f, %.8f)",
	      mode, A2, om, A2p, omp);
	dps_table_free(t);
}

static void check_linear_limit(double mu, double la, int mode)
{
	const dps_rods r = {mu, la};
	dps_linear lm;
	dps_linear_modes(&r, &lm);
	const double A1[] = {1e-3, 1e-2};
	dps_control ctl = {.integrator = test_integrator()};
	dps_table *t;
	dps_status st = dps_nnm(&r, mode, A1, 2, &tol, &ctl, &t);
	double w = lm.omega[mode - 1];
	double e3 = fabs(dps_table_get(t, 0, 2) - w) / w, e2 = fabs(dps_table_get(t, 1, 2) - w) / w;
	double b3 = fabs(dps_table_get(t, 0, 1) / 1e-3 - lm.ratio[mode - 1]);
	check(st == DPS_OK && e3 < 2e-5 && e2 / e3 > 90 && e2 / e3 < 110 && b3 < 1e-3 * fabs(lm.ratio[mode - 1]),
	      "mu = %g, lambda = %g, mode %d: omega -> omega%d as A1 -> 0 (rel. %.1e at 0.01, %.1e at 0.001), A2/A1 -> b%d",
	      mu, la, mode, mode, e2, e3, mode);
	dps_table_free(t);
}

static void count_progress(void *ud, size_t done, size_t total)
{
	size_t *calls = ud;
	calls[0]++;
	calls[1] = done;
	calls[2] = total;
}

/* mu = 3, lambda = 0.5, mode 2 folds in A1 at 0.2839 and 0.2860 (an S:
 * three orbits at A1 = 0.285, A2 = -1.774, -2.048, -2.273, found by
 * continuation); in fine steps the branch must end at the first fold on
 * its own sheet, not jump to the third. */
static void check_fold(void)
{
	const dps_rods r = {3, 0.5};
	double A1[100];
	for (int i = 0; i < 100; i++)
		A1[i] = 0.005 * (i + 1);
	dps_control ctl = {.integrator = test_integrator()};
	dps_table *t = NULL;
	dps_status st = dps_nnm(&r, 2, A1, 100, &tol, &ctl, &t);
	size_t n = t ? t->nrows : 0;
	double a1 = n ? dps_table_get(t, n - 1, 0) : NAN, a2 = n ? dps_table_get(t, n - 1, 1) : NAN;
	check(st == DPS_EBRANCH && a1 <= 0.2860 && a1 > 0.28 && a2 > -1.8,
	      "mu = 3, lambda = 0.5, mode 2: the branch ends at the fold A1 = 0.2860 on its sheet "
	      "(last A1 = %g, A2 = %.6f, A2 > -1.8): \"%s\"", a1, a2, ctl.note);
	dps_table_free(t);
}

int main(void)
{
	check_paper(1, 0.42454241, 0.79605838);
	check_paper(2, -0.44290717, 1.78554782);

	const double rods[4][2] = {{1, 1}, {1, 4.0 / 3.0}, {0.5, 2}, {2, 0.5}};
	for (int k = 0; k < 4; k++)
		for (int mode = 1; mode <= 2; mode++) {
			/* mode 2 of mu = 2, lambda = 0.5 reaches Esep = -2 at A1 = 0.331 */
			check_against_reference(rods[k][0], rods[k][1], mode, k == 3 && mode == 2);
			check_linear_limit(rods[k][0], rods[k][1], mode);
			check_small_amplitudes(rods[k][0], rods[k][1], mode);
		}

	/* a branch that ends: mode 1 of mu = 0.5, lambda = 2 past A1 = 1 */
	{
		const dps_rods r = {0.5, 2};
		double A1[16];
		for (int i = 0; i < 16; i++)
			A1[i] = 0.9 + 0.02 * i;
		dps_control ctl = {.integrator = test_integrator()};
		dps_table *t;
		dps_status st = dps_nnm(&r, 1, A1, 16, &tol, &ctl, &t);
		size_t len = strlen(ctl.note);
		int cont = 1;
		for (size_t i = 0; i + 1 < t->nrows; i++)
			cont &= fabs(dps_table_get(t, i + 1, 1) - dps_table_get(t, i, 1)) < 0.1;
		check(st == DPS_EBRANCH && t->nrows > 0 && t->nrows < 16 && len > 0
		          && ctl.note[len - 1] != '.' && strstr(ctl.note, "A1 = ") && cont,
		      "mu = 0.5, lambda = 2: mode 1 ends with DPS_EBRANCH after %zu points, A2 continuous: \"%s\"",
		      t->nrows, ctl.note);
		dps_table_free(t);
	}

	const dps_rods eq = {1, 1};
	dps_table *t;
	dps_control ctl = {.integrator = test_integrator()};
	const double bad[] = {0.1, 0};
	check(dps_nnm(&eq, 1, bad, 2, &tol, &ctl, &t) == DPS_EPARAM && !t, "A1 = 0 is DPS_EPARAM");
	const double big = DPS_PI, nan1 = NAN, ok1 = 0.1;
	check(dps_nnm(&eq, 1, &big, 1, &tol, &ctl, &t) == DPS_EPARAM, "A1 = pi is DPS_EPARAM");
	check(dps_nnm(&eq, 1, &nan1, 1, &tol, &ctl, &t) == DPS_EPARAM, "A1 = nan is DPS_EPARAM");
	check(dps_nnm(&eq, 3, &ok1, 1, &tol, &ctl, &t) == DPS_EPARAM, "mode 3 is DPS_EPARAM");

	/* fscan: f changes sign across the NNM1 root of mu = 1, lambda = 4/3 at A1 = 0.3 */
	const dps_rods r43 = {1, 4.0 / 3.0};
	const double A2s[] = {0.40, 0.42454241, 0.45};
	dps_status st = dps_fscan(&r43, 0.3, A2s, 3, &tol, &ctl, &t);
	check(st == DPS_OK && t->nrows == 3 && dps_table_get(t, 0, 1) * dps_table_get(t, 2, 1) < 0
	          && fabs(dps_table_get(t, 1, 1)) < 1e-7
	          && fabs(2 * DPS_PI / (4 * dps_table_get(t, 1, 2)) - 0.79605838) < 1e-7,
	      "fscan at A1 = 0.3: f changes sign across A2 = 0.42454241 and nearly vanishes there");
	dps_table_free(t);
	double f, tau;
	st = dps_fscan_point(&eq, 3.14159265, 0, &tol, &ctl, &f, &tau);
	check(st == DPS_OK && isnan(f) && isnan(tau),
	      "fscan from phi = pi - 4e-9, psi = 0 (the saddle of Eq. 12): no crossing before tau_max = %.4g, f = tau = nan",
	      dps_tau_max(&eq));
	check(dps_fscan_point(&eq, 0.1, NAN, &tol, &ctl, &f, &tau) == DPS_EPARAM && isnan(f),
	      "fscan with A2 = nan is DPS_EPARAM");
	check(dps_fscan(&eq, 0.1, A2s, 0, &tol, &ctl, &t) == DPS_EPARAM && !t, "fscan of no A2 is DPS_EPARAM");
	check(fabs(dps_tau_max(&eq) - 2 * 2 * DPS_PI / 0.855695) < 1e-4, "tau_max is two linear periods of mode 1");

	size_t calls[3] = {0, 0, 0};
	const double A1p[] = {0.1, 0.2, 0.3};
	dps_control pctl = {.progress = count_progress, .ud = calls, .integrator = test_integrator()};
	st = dps_nnm(&eq, 2, A1p, 3, &tol, &pctl, &t);
	check(st == DPS_OK && calls[0] == 3 && calls[1] == 3 && calls[2] == 3 && pctl.rhs_evals > 0,
	      "nnm reports progress per point (%zu calls) and counts %ld RHS evaluations", calls[0],
	      pctl.rhs_evals);
	dps_table_free(t);

	volatile sig_atomic_t stop = 1;
	dps_control ictl = {.interrupt = &stop, .integrator = test_integrator()};
	check(dps_nnm(&eq, 1, &ok1, 1, &tol, &ictl, &t) == DPS_EINTERRUPTED, "a raised interrupt flag stops nnm");
	dps_table_free(t);
	check(dps_fscan(&eq, 0.1, A2s, 3, &tol, &ictl, &t) == DPS_EINTERRUPTED && t && t->nrows == 0,
	      "a raised interrupt flag stops fscan (no rows)");
	dps_table_free(t);
	check_fold();
	return check_done();
}
