/* lyapunov_test.c: the largest Lyapunov exponent (lyapunov.h) of a regular
 * and a chaotic orbit of mu = lambda = 1 (the maps of Fig. 3 at E = -1.9
 * and E = -0.8), and the frequency-energy rows of dps_fep. */
#include <math.h>

#include "core/frequency_energy.h"
#include "core/lyapunov.h"
#include "check.h"

static const dps_tol tol = {DPS_RTOL_DEFAULT, DPS_ATOL_DEFAULT};

static double lyap(double E, double psi0, double tend, double *dE)
{
	const dps_rods r = {1, 1};
	dps_control ctl = {0};
	dps_table *t;
	double l = NAN;
	if (dps_lyapunov(&r, &E, 1, &psi0, 1, tend, &tol, &ctl, &t) == DPS_OK) {
		l = dps_table_get(t, 0, 3);
		*dE = dps_table_get(t, 0, 4);
	}
	dps_table_free(t);
	return l;
}

int main(void)
{
	double d1, d2, d3, d4;
	const double a = lyap(-1.9, 0.2, 100, &d1), b = lyap(-1.9, 0.2, 200, &d2), c = lyap(-1.9, 0.2, 400, &d3);
	check(a > b && b > c && c < 0.015 && fmax(d1, fmax(d2, d3)) < 1e-10,
	      "E = -1.9, psi0 = 0.2 (regular, Fig. 3): lambda_max decays with tend: %.4f, %.4f, %.4f at 100, 200, 400 (< 0.015 at 400), |dE| < 1e-10",
	      a, b, c);
	const double h = lyap(-0.8, 0, 200, &d4);
	check(h > 0.1 && d4 < 1e-9,
	      "E = -0.8, psi0 = 0 (chaotic, Fig. 3): lambda_max = %.4f > 0.1 at tend = 200, |dE| %.1e < 1e-9", h, d4);

	/* the grid: E outer, nan where Eq. (8) has no phi0 at rest */
	{
		const dps_rods r = {1, 1};
		const double E[] = {-1.9, -1.5}, psi0[] = {0.1, 1.5};
		dps_control ctl = {0};
		dps_table *t;
		dps_status st = dps_lyapunov(&r, E, 2, psi0, 2, 5, &tol, &ctl, &t);
		check(st == DPS_OK && t->nrows == 4 && dps_table_get(t, 1, 0) == -1.9 && dps_table_get(t, 1, 1) == 1.5
		          && isnan(dps_table_get(t, 1, 2)) && isnan(dps_table_get(t, 1, 3))
		          && isfinite(dps_table_get(t, 2, 3)),
		      "lyapunov grid: 4 rows, E outer; psi0 = 1.5 at E = -1.9 has no phi0 (Eq. 8): nan");
		dps_table_free(t);
	}

	/* fep, mu = lambda = 1: omega falls with E from 0.85569 and 2.29517
	 * (Eq. 17); rho = omega_NNM1(E)/omega of mode 2 rises from 0.373 past
	 * 2/5, 1/2 and 3/5 by E = -1.54, and rho = omega_NNM2(E)/omega of
	 * mode 1, its inverse at each E, falls past 5/2, 2 and 5/3 there: the
	 * same resonances, labelled on both families at the same rows */
	{
		const dps_rods r = {1, 1};
		double E[10];
		for (int i = 0; i < 10; i++)
			E[i] = -1.99 + 0.05 * i;
		dps_control ctl = {0};
		dps_table *t;
		dps_status st = dps_fep(&r, E, 10, 0, &tol, &ctl, &t, NULL, NULL);
		int ok = st == DPS_OK && t->nrows == 20, labels = 0, mono = 1;
		double w0 = ok ? dps_table_get(t, 0, 2) : NAN, inv = 0;
		for (size_t i = 0; ok && i < 20; i++) {
			const double rho = dps_table_get(t, i, 4), p = dps_table_get(t, i, 5), q = dps_table_get(t, i, 6);
			if (i % 10 && dps_table_get(t, i, 2) >= dps_table_get(t, i - 1, 2))
				mono = 0;
			if (i < 10)
				inv = fmax(inv, fabs(rho * dps_table_get(t, i + 10, 4) - 1));
			if (p != 0) {
				const double prev = i % 10 ? dps_table_get(t, i - 1, 4) : NAN;
				labels++;
				ok &= i >= 10 ? prev < p / q && rho >= p / q : prev > p / q && rho <= p / q;
				ok &= i >= 10 || (dps_table_get(t, i + 10, 5) == q && dps_table_get(t, i + 10, 6) == p);
			}
		}
		check(ok && labels == 6 && mono && inv < 1e-12 && fabs(w0 - 0.85569) < 1e-3,
		      "fep mu = lambda = 1, E = -1.99 ... -1.54: 20 rows, omega falls with E in both families (omega1 %.5f at E = -1.99), "
		      "rho of mode 1 the inverse of mode 2's at each E (to %.1e), three labels on each, p:q on one where q:p on the other",
		      w0, inv);
		dps_table_free(t);
	}
	return check_done();
}
