/* model_test.c: the model and its linear modes against the paper's numbers
 * (Eqs. 8-20) and against the generalized eigenproblem det(K - w^2 M) = 0. */
#include <math.h>

#include "core/dps_core.h"
#include "check.h"

/* Eqs. (13)-(14) linearized: M = [[6mu+2, 3 la mu], [3, 2 la]], K = diag(6mu+3, 3).
 * w^2 solves det(K - w^2 M) = 0, a quadratic a w^4 - b w^2 + c = 0. */
static void eigen_reference(double mu, double la, double w2[2], double ratio[2])
{
	long double M11 = 6.0L * mu + 2, M12 = 3.0L * la * mu, M21 = 3, M22 = 2.0L * la;
	long double K1 = 6.0L * mu + 3, K2 = 3;
	long double a = M11 * M22 - M12 * M21, b = K1 * M22 + K2 * M11, c = K1 * K2;
	long double d = sqrtl(b * b - 4 * a * c);
	long double lo = 2 * c / (b + d), hi = (b + d) / (2 * a);
	w2[0] = (double)lo;
	w2[1] = (double)hi;
	/* first row: (K1 - w^2 M11) A1 - w^2 M12 A2 = 0 */
	ratio[0] = (double)((K1 - lo * M11) / (lo * M12));
	ratio[1] = (double)((K1 - hi * M11) / (hi * M12));
}

int main(void)
{
	dps_linear lm;
	const dps_rods eq = {1, 1}, r43 = {1, 4.0 / 3.0};
	dps_linear_modes(&eq, &lm);
	check(fabs(lm.omega[0] - 0.85569) < 5e-6, "mu = lambda = 1 gives omega1 = 0.85569 (Eq. 17a): %.6f", lm.omega[0]);
	check(fabs(lm.omega[1] - 2.29517) < 5e-6, "mu = lambda = 1 gives omega2 = 2.29517 (Eq. 17b): %.6f", lm.omega[1]);
	check(fabs(lm.ratio[0] - 1.43) < 5e-3, "mu = lambda = 1 gives b1 = 1.43 (Eq. 18a): %.4f", lm.ratio[0]);
	check(fabs(lm.ratio[1] + 2.1) < 5e-2, "mu = lambda = 1 gives b2 = -2.1 (Eq. 18b): %.4f", lm.ratio[1]);
	dps_linear_modes(&r43, &lm);
	check(fabs(lm.omega[0] - 3 * sqrt(14) / 14) < 1e-14, "mu = 1, lambda = 4/3 gives omega1 = 3 sqrt(14)/14 (Eq. 19a)");
	check(fabs(lm.omega[1] - 3 * sqrt(2) / 2) < 1e-14, "mu = 1, lambda = 4/3 gives omega2 = 3 sqrt(2)/2 (Eq. 19b)");
	check(fabs(lm.ratio[0] - 1.5) < 1e-14 && fabs(lm.ratio[1] + 1.5) < 1e-14,
	      "mu = 1, lambda = 4/3 gives b = +-1.5 (Eq. 20)");

	dps_levels lv;
	dps_levels_of(&eq, &lv);
	check(lv.Emin == -2 && lv.Esep == -1 && lv.Es == 1 && lv.Emax == 2,
	      "mu = lambda = 1 gives levels -2, -1, 1, 2 (Eqs. 9-12)");

	const double grid[] = {1e-3, 0.01, 0.1, 0.5, 1, 4.0 / 3.0, 2, 10, 100, 1e3};
	const size_t ng = sizeof grid / sizeof grid[0];
	double worst = 0;
	for (size_t i = 0; i < ng; i++)
		for (size_t j = 0; j < ng; j++) {
			dps_rods r = {grid[i], grid[j]};
			double w2[2], ratio[2];
			eigen_reference(r.mu, r.lambda, w2, ratio);
			dps_linear_modes(&r, &lm);
			for (int k = 0; k < 2; k++) {
				worst = fmax(worst, fabs(lm.omega[k] * lm.omega[k] - w2[k]) / w2[k]);
				worst = fmax(worst, fabs(lm.ratio[k] - ratio[k]) / fabs(ratio[k]));
			}
		}
	check(worst < 1e-12, "Eqs. (15)-(16) equal det(K - w^2 M) = 0 on mu, lambda in [1e-3, 1e3] (worst rel. %.1e)", worst);

	/* Eq. (8) at rest, inverted and back */
	double wr = 0;
	int statuses_ok = 1;
	for (double psi0 = -3; psi0 <= 3; psi0 += 0.25)
		for (double E = -1.99; E < 2; E += 0.1) {
			double phi0;
			dps_status st = dps_phi0_from_energy(&eq, E, psi0, &phi0);
			if (st == DPS_OK) {
				double y[4] = {phi0, psi0, 0, 0};
				wr = fmax(wr, fabs(dps_energy(&eq, y) - E));
				statuses_ok &= phi0 >= 0 && phi0 <= DPS_PI;
			} else {
				/* no phi0: |cos phi0| would exceed 1 */
				double c = (-2 * E - cos(psi0)) / 3;
				statuses_ok &= st == DPS_ENOPHI0 && fabs(c) > 1;
			}
		}
	check(wr < 1e-14 && statuses_ok, "phi0 from E round-trips through Eq. (8) (worst %.1e), DPS_ENOPHI0 only where |cos phi0| > 1", wr);
	double phi0;
	check(dps_phi0_from_energy(&eq, -2.5, 0, &phi0) == DPS_EENERGY, "E = -2.5 < Emin is DPS_EENERGY");
	check(dps_phi0_from_energy(&eq, 2.5, 0, &phi0) == DPS_EENERGY, "E = 2.5 > Emax is DPS_EENERGY");
	check(dps_phi0_from_energy(&eq, -1.9, 2.5, &phi0) == DPS_ENOPHI0, "E = -1.9 with psi0 = 2.5 is DPS_ENOPHI0");
	check(dps_phi0_from_energy(&eq, NAN, 0, &phi0) == DPS_EPARAM, "E = nan is DPS_EPARAM");

	/* the energy is conserved by Eqs. (6)-(7): dE/dt = grad E . f = 0 */
	const dps_rods rr = {0.5, 2};
	const double y[4] = {0.3, -0.8, 0.7, -1.1};
	double dy[4], g[4], h = 1e-6, dE = 0;
	dps_rhs(&rr, y, dy);
	for (int i = 0; i < 4; i++) {
		double yp[4] = {y[0], y[1], y[2], y[3]}, ym[4] = {y[0], y[1], y[2], y[3]};
		yp[i] += h;
		ym[i] -= h;
		g[i] = (dps_energy(&rr, yp) - dps_energy(&rr, ym)) / (2 * h);
		dE += g[i] * dy[i];
	}
	check(fabs(dE) < 1e-8, "mu = 0.5, lambda = 2: dE/dt along Eqs. (6)-(7) is %.1e", dE);
	const dps_rods bad = {1, NAN};
	check(dps_rods_check(&bad) == DPS_EPARAM && dps_rods_check(&eq) == DPS_OK, "lambda = nan is DPS_EPARAM");
	/* the checked domain is the grid above, [1e-3, 1e3]; beyond it the
	 * model loses its digits (mu = 1e300: omega1 = 0, omega2 = inf) */
	const dps_rods corners[] = {{1e-3, 1e-3}, {1e-3, 1e3}, {1e3, 1e-3}, {1e3, 1e3}};
	const dps_rods outside[] = {{1e300, 1}, {1e12, 1}, {1, 1e-4}, {1.001e3, 1}, {1, 0.999e-3}, {0, 1}, {1, INFINITY}};
	int in = 1, out = 1;
	for (size_t i = 0; i < 4; i++)
		in &= dps_rods_check(&corners[i]) == DPS_OK;
	for (size_t i = 0; i < sizeof outside / sizeof outside[0]; i++)
		out &= dps_rods_check(&outside[i]) == DPS_EPARAM;
	check(in && out, "mu, lambda in [DPS_RODS_MIN, DPS_RODS_MAX] = [%g, %g] are accepted, 1e300, 1e12, 1e-4 "
	      "and the like refused", DPS_RODS_MIN, DPS_RODS_MAX);
	return check_done();
}
