/* integrators_test.c: DOP853 (the default) against CVODE Adams on the NNM
 * and Poincare workloads: the same branch, the same points, to the 1e-9 of
 * the reference tests; and DOP853's events exact on its dense output. */
#include <math.h>

#include "core/dps_core.h"
#include "core/integrate.h"
#include "check.h"
#include "reference.h"

static const dps_tol tol = {DPS_RTOL_DEFAULT, DPS_ATOL_DEFAULT};

static dps_table *nnm_with(dps_integrator k, const dps_rods *r, int mode, const double *A1,
                           size_t n, long *evals)
{
	dps_control ctl = {.integrator = k};
	dps_table *t;
	dps_status st = dps_nnm(r, mode, A1, n, &tol, &ctl, &t);
	*evals = ctl.rhs_evals;
	/* a family that ends early (NNM2 of mu = 2, lambda = 0.5 at Esep) keeps its rows */
	if (st != DPS_OK && st != DPS_EBRANCH) {
		dps_table_free(t);
		return NULL;
	}
	return t;
}

static void nnm_both(double mu, double la, int mode)
{
	const double A1[] = {0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7};
	const size_t n = sizeof A1 / sizeof A1[0];
	const dps_rods r = {mu, la};
	long ed, ec;
	dps_table *d = nnm_with(DPS_INTEGRATOR_DOP853, &r, mode, A1, n, &ed);
	dps_table *c = nnm_with(DPS_INTEGRATOR_CVODE, &r, mode, A1, n, &ec);
	double wA2 = 0, wom = 0, wret = 0;
	const int same = d && c && d->nrows == c->nrows && d->nrows > 0;
	for (size_t i = 0; same && i < d->nrows; i++) {
		double a = dps_table_get(d, i, 1), b = dps_table_get(c, i, 1);
		wA2 = fmax(wA2, fabs((a - b) / b));
		a = dps_table_get(d, i, 2), b = dps_table_get(c, i, 2);
		wom = fmax(wom, fabs((a - b) / b));
		wret = fmax(wret, dps_table_get(d, i, 5));
	}
	check(same && wA2 < 1e-9 && wom < 1e-9 && wret < 1e-9,
	      "mu = %g, lambda = %g, NNM%d: DOP853 and CVODE give the same %zu rows, A2 and omega equal to 1e-9 "
	      "(worst %.1e, %.1e; DOP853 orbit returns to %.1e; RHS evaluations %ld and %ld)",
	      mu, la, mode, same ? d->nrows : 0, wA2, wom, wret, ed, ec);
	dps_table_free(d);
	dps_table_free(c);
}

static void poincare_both(double E, const double *psi0, size_t n, size_t crossings)
{
	const dps_rods eq = {1, 1};
	dps_table *t[2];
	for (int k = 0; k < 2; k++) {
		dps_control ctl = {.integrator = k ? DPS_INTEGRATOR_CVODE : DPS_INTEGRATOR_DOP853};
		if (dps_poincare(&eq, E, psi0, n, crossings, 0, &tol, &ctl, &t[k]) != DPS_OK) {
			dps_table_free(t[k]);
			t[k] = NULL;
		}
	}
	int ok = t[0] && t[1] && t[0]->nrows == n * crossings && t[1]->nrows == n * crossings;
	double wp = 0, wt = 0, wp5 = 0, wt5 = 0, wdphi = 0, wref = 0;
	for (size_t i = 0; ok && i < n; i++) {
		double phi0;
		dps_phi0_from_energy(&eq, E, psi0[i], &phi0);
		ld y[4] = {phi0, psi0[i], 0, 0}, tr = 0;
		for (size_t k = 0; k < crossings; k++) {
			size_t row = i * crossings + k;
			double dp = 0, dt = fabs(dps_table_get(t[0], row, 3) - dps_table_get(t[1], row, 3));
			for (int c = 1; c <= 2; c++)
				dp = fmax(dp, fabs(dps_table_get(t[0], row, c) - dps_table_get(t[1], row, c)));
			wp = fmax(wp, dp);
			wt = fmax(wt, dt);
			wdphi = fmax(wdphi, fabs(dps_table_get(t[0], row, 6)));
			if (k < 5) {
				wp5 = fmax(wp5, dp);
				wt5 = fmax(wt5, dt);
				ref_until_event(1, 1, y, &tr, 2, 5e-4L, 1e3L);
				wref = fmax(wref, (double)fmaxl(fabsl(dps_table_get(t[0], row, 3) - tr),
				                                fmaxl(fabsl(dps_table_get(t[0], row, 1) - y[1]),
				                                       fabsl(dps_table_get(t[0], row, 2) - y[3]))));
			}
		}
	}
	check(ok && wp5 < 1e-9 && wt5 < 1e-9,
	      "E = %g, %zu orbits: DOP853 and CVODE give the same first 5 points (psi, dpsi) and "
	      "crossing times to 1e-9 (worst %.1e, %.1e)", E, n, wp5, wt5);
	/* further on CVODE's phase drift dominates (1.3e-9 in t at crossing 50
	 * of E = -1.9 against the reference, DOP853 stays near 1e-11) */
	check(ok && wp < 1e-8 && wt < 1e-8,
	      "E = %g: and all %zu points of each orbit to 1e-8 (worst %.1e, %.1e)", E, crossings,
	      wp, wt);
	check(ok && wdphi < 1e-12 && wref < 1e-10,
	      "E = %g: DOP853 locates each crossing on its dense output: |dphi| <= %.1e there, and the "
	      "first 5 points equal the long-double RK4 reference to %.1e", E, wdphi, wref);
	dps_table_free(t[0]);
	dps_table_free(t[1]);
}

/* A chaotic orbit (E = -1, psi0 = -7 pi/8) where dphi once rises above 0
 * and falls back within a single DOP853 step (crossing 36): every crossing
 * interval of DOP853 equals CVODE's (at 1e-15) from the same previous
 * crossing. */
static void poincare_per_crossing(void)
{
	const dps_rods eq = {1, 1};
	const double psi0 = -7 * DPS_PI / 8;
	dps_control ctl = {.integrator = DPS_INTEGRATOR_DOP853};
	dps_table *t;
	dps_status st = dps_poincare(&eq, -1.0, &psi0, 1, 40, 0, &tol, &ctl, &t);
	const dps_tol tight = {1e-15, 1e-15};
	dps_integ *in;
	dps_integ_new_kind(&eq, &tight, DPS_INTEGRATOR_CVODE, &in);
	double wt = 0, wp = 0;
	for (size_t k = 1; st == DPS_OK && k < t->nrows; k++) {
		double y[4] = {dps_table_get(t, k - 1, 4), dps_table_get(t, k - 1, 1), 0,
		               dps_table_get(t, k - 1, 2)}, tc;
		int found = 0;
		dps_integ_start(in, y, DPS_EVENT_DPHI_DOWN);
		dps_integ_until_event(in, 1e3, &tc, y, &found, NULL);
		wt = fmax(wt, found ? fabs(dps_table_get(t, k, 3) - dps_table_get(t, k - 1, 3) - tc) : INFINITY);
		wp = fmax(wp, fmax(fabs(dps_table_get(t, k, 1) - y[1]), fabs(dps_table_get(t, k, 2) - y[3])));
	}
	dps_integ_free(in, NULL);
	check(st == DPS_OK && t->nrows == 40 && wt < 1e-9 && wp < 1e-9,
	      "E = -1, psi0 = -7 pi/8 (chaotic, dphi grazes 0 within one step): each of 39 crossings "
	      "from the previous one equals CVODE's at 1e-15 to 1e-9 (worst %.1e in t, %.1e in the point)", wt, wp);
	dps_table_free(t);
}

int main(void)
{
	poincare_per_crossing();
	nnm_both(1, 1, 1);
	nnm_both(1, 1, 2);
	nnm_both(1, 4.0 / 3.0, 1);
	nnm_both(1, 4.0 / 3.0, 2);
	nnm_both(2, 0.5, 2);
	const double p19[] = {-0.5, 0.1, 0.4}, p15[] = {-0.9, 0.3, 1.1};
	poincare_both(-1.9, p19, 3, 40);
	poincare_both(-1.5, p15, 3, 40);

	/* fscan: the phi = psi event of both integrators at the NNM1 root */
	const dps_rods r43 = {1, 4.0 / 3.0};
	double f[2], tau[2];
	for (int k = 0; k < 2; k++) {
		dps_control ctl = {.integrator = k ? DPS_INTEGRATOR_CVODE : DPS_INTEGRATOR_DOP853};
		dps_fscan_point(&r43, 0.3, 0.40, &tol, &ctl, &f[k], &tau[k]);
	}
	check(fabs(f[0] - f[1]) < 1e-10 && fabs(tau[0] - tau[1]) < 1e-10,
	      "fscan at A1 = 0.3, A2 = 0.4: f and tau of DOP853 and CVODE agree (%.1e, %.1e)",
	      fabs(f[0] - f[1]), fabs(tau[0] - tau[1]));
	return check_done();
}
