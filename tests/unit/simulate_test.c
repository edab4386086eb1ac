/* simulate_test.c: dps_simulate conserves the energy (1)-(2), samples the
 * requested times, refuses bad arguments and honours the interrupt flag. */
#include <math.h>
#include <signal.h>

#include "core/dps_core.h"
#include "check.h"
#include "integrator.h"

static double max_energy_drift(const dps_table *t)
{
	double E0 = dps_table_get(t, 0, 5), m = 0;
	for (size_t i = 0; i < t->nrows; i++)
		m = fmax(m, fabs(dps_table_get(t, i, 5) - E0));
	return m;
}

int main(void)
{
	const dps_rods eq = {1, 1};
	const dps_tol tol = {DPS_RTOL_DEFAULT, DPS_ATOL_DEFAULT};
	dps_control ctl = {.integrator = test_integrator()};
	dps_table *t;

	const double starts[2][4] = {{0.5, 0.7, 0, 0}, {1.0, 1.2, 0, 0}};
	for (int s = 0; s < 2; s++) {
		dps_status st = dps_simulate(&eq, starts[s], 1000, 0.5, &tol, &ctl, &t);
		double dE = st == DPS_OK ? max_energy_drift(t) : NAN;
		check(st == DPS_OK && dE < 1e-10,
		      "mu = lambda = 1, phi0 = %g, psi0 = %g: |E(t) - E(0)| = %.2e < 1e-10 up to t = 1000",
		      starts[s][0], starts[s][1], dE);
		if (st == DPS_OK) {
			long jc = dps_table_col(t, "E");
			check(t->nrows == 2001 && dps_table_get(t, 2000, 0) == 1000 && jc == 5,
			      "rows at t = 0, 0.5, ..., 1000 (%zu rows), column E is the sixth",
			      t->nrows);
		}
		dps_table_free(t);
	}

	/* tend not a multiple of dt: the last row is tend itself */
	const double y0[4] = {0.1, -0.2, 0.3, 0};
	dps_status st = dps_simulate(&eq, y0, 1.05, 0.1, &tol, &ctl, &t);
	check(st == DPS_OK && t->nrows == 12 && dps_table_get(t, 11, 0) == 1.05
	          && dps_table_get(t, 0, 3) == 0.3,
	      "tend = 1.05, dt = 0.1 gives 12 rows ending at t = 1.05, starting at y0");
	dps_table_free(t);

	/* the small-oscillation solution, Eqs. (13)-(16): mode 1 alone stays mode 1 */
	dps_linear lm;
	dps_linear_modes(&eq, &lm);
	const double a = 1e-4, y1[4] = {a, a * lm.ratio[0], 0, 0};
	double T = 2 * DPS_PI / lm.omega[0];
	st = dps_simulate(&eq, y1, T, T, &tol, &ctl, &t);
	check(st == DPS_OK && fabs(dps_table_get(t, 1, 1) - a) < 1e-10,
	      "a linear mode 1 of amplitude 1e-4 returns after 2 pi/omega1 (phi err %.1e)",
	      st == DPS_OK ? fabs(dps_table_get(t, 1, 1) - a) : NAN);
	dps_table_free(t);

	st = dps_simulate(&eq, y0, 1, 0.5, &tol, NULL, &t);
	check(st == DPS_OK && t->nrows == 3, "ctl may be NULL");
	dps_table_free(t);

	const dps_rods bad = {-1, 1};
	check(dps_simulate(&bad, y0, 1, 0.1, &tol, &ctl, &t) == DPS_EPARAM && !t,
	      "mu = -1 is DPS_EPARAM");
	check(dps_simulate(&eq, y0, 1, 0, &tol, &ctl, &t) == DPS_EPARAM, "dt = 0 is DPS_EPARAM");
	check(dps_simulate(&eq, y0, NAN, 0.1, &tol, &ctl, &t) == DPS_EPARAM, "tend = nan is DPS_EPARAM");
	const dps_tol tight = {1e-16, 1e-12}, neg = {1e-10, -1};
	check(dps_simulate(&eq, y0, 1, 0.1, &tight, &ctl, &t) == DPS_EPARAM,
	      "rtol = 1e-16 is DPS_EPARAM");
	check(dps_simulate(&eq, y0, 1, 0.1, &neg, &ctl, &t) == DPS_EPARAM, "atol < 0 is DPS_EPARAM");
	check(dps_simulate(&eq, y0, 1e9, 1e-3, &tol, &ctl, &t) == DPS_ENOMEM && !t,
	      "1e12 rows is DPS_ENOMEM before allocating");

	/* dphi^2 overflows: the RHS is not finite, CVODE gives up at once */
	const double wild[4] = {0, 0, 1e200, 0};
	ctl.t_reached = -1;
	st = dps_simulate(&eq, wild, 10, 1, &tol, &ctl, &t);
	check(st == DPS_EINTEGRATOR && ctl.t_reached == 0 && t && t->nrows == 1,
	      "a start whose RHS overflows is DPS_EINTEGRATOR with t_reached = %g, the row at t = 0 kept", ctl.t_reached);
	dps_table_free(t);

	volatile sig_atomic_t stop = 1;
	dps_control ictl = {.interrupt = &stop, .integrator = test_integrator()};
	st = dps_simulate(&eq, y0, 1e6, 1.0, &tol, &ictl, &t);
	check(st == DPS_EINTERRUPTED && ictl.t_reached < 1,
	      "a raised interrupt flag stops simulate at once (t reached %g)", ictl.t_reached);
	dps_table_free(t);
	return check_done();
}
