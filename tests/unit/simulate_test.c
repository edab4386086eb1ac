/* simulate_test.c: dps_simulate conserves the energy (1)-(2) at every
 * level from Emin to Emax over tau = 1e4, follows the long-double reference
 * no worse for it, samples the requested times, refuses bad arguments and
 * honours the interrupt flag. */
#include <math.h>
#include <signal.h>
#include <string.h>

#include "core/dps_core.h"
#include "core/integrate.h"
#include "check.h"
#include "integrator.h"
#include "reference.h"

static double max_energy_drift(const dps_table *t)
{
	double E0 = dps_table_get(t, 0, 5), m = 0;
	for (size_t i = 0; i < t->nrows; i++)
		m = fmax(m, fabs(dps_table_get(t, i, 5) - E0));
	return m;
}

/* max |y(T) - y_ref(T)| of the four states against the long-double RK4
 * (reference.h) at h = 5e-4, whose own error is a few 1e-12 (measured
 * against h = 2.5e-4 over T = 1000). */
static double orbit_error(const dps_table *t, const double y0[4], double T)
{
	ld y[4] = {y0[0], y0[1], y0[2], y0[3]};
	const ld h = 5e-4L;
	for (long k = 0, n = (long)(T / (double)h + 0.5); k < n; k++) {
		ld o[4];
		ref_step(1, 1, y, h, o);
		for (int i = 0; i < 4; i++)
			y[i] = o[i];
	}
	double e = 0;
	for (int i = 0; i < 4; i++)
		e = fmax(e, (double)fabsl(dps_table_get(t, t->nrows - 1, 1 + i) - y[i]));
	return e;
}

int main(void)
{
	const dps_rods eq = {1, 1};
	const dps_tol tol = {DPS_RTOL_DEFAULT, DPS_ATOL_DEFAULT};
	dps_control ctl = {.integrator = test_integrator()};
	dps_table *t;

	const double starts[2][4] = {{0.5, 0.7, 0, 0}, {1.0, 1.2, 0, 0}};
	for (int s = 0; s < 2; s++) {
		dps_status st = dps_simulate(&eq, starts[s], 1000, 0.5, 1, &tol, &ctl, &t);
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

	/* The exact flow keeps E (Eqs. 1-2).  Over tau = 1e4 at the defaults,
	 * DOP853 projected onto E(0) stays within 1e-10 at every level (the
	 * sampled rows come from the dense output between the projected
	 * steps); unprojected it drifted 9.6e-10 near E = 1.9.  CVODE Adams
	 * cannot project: its documented drift, up to 3e-12 per unit time
	 * (measured 3.0e-8 over 1e4 on a grid of 41 levels), is held to
	 * instead, with a margin, over tau = 1e3 (CVODE takes 4 times as long). */
	const int cvode = ctl.integrator == DPS_INTEGRATOR_CVODE;
	const double tau = cvode ? 1e3 : 1e4, bound = cvode ? 5e-12 * tau : 1e-10;
	dps_levels lv;
	dps_levels_of(&eq, &lv);
	double worst = 0, wE = 0;
	for (int k = 0; k <= 8; k++) {
		/* Emin + 0.05 to Emax: at rest, the psi0 nearest pi/2 with a phi0 */
		const double E = k == 0 ? lv.Emin + 0.05 : lv.Emin + (lv.Emax - lv.Emin) * k / 8.0;
		double y[4] = {0, 0, 0, 0};
		for (double psi0 = DPS_PI / 2; psi0 <= DPS_PI; psi0 += 0.01)
			if (dps_phi0_from_energy(&eq, E, psi0, &y[0]) == DPS_OK) {
				y[1] = psi0;
				break;
			}
		dps_status st = dps_simulate(&eq, y, tau, 10, 1, &tol, &ctl, &t);
		double dE = st == DPS_OK ? max_energy_drift(t) : INFINITY;
		if (dE > worst)
			worst = dE, wE = E;
		dps_table_free(t);
	}
	check(worst <= bound, "%s: |E(tau) - E(0)| <= %.0e over tau = %g at every level Emin..Emax (worst %.1e "
	      "at E = %g)", cvode ? "CVODE" : "DOP853", bound, tau, worst, wE);

	/* The promise scales with the energy: |E(tau) - E(0)| <= 1e-10 |Emin|/2
	 * (|Emin| = 2 here; the help and man page).  At mu = lambda = 1e3,
	 * |Emin| = 5e5, the rows between the projected steps (the dense output)
	 * were off by 5.1e-8 at E = 0, the worst of 4 levels from Emin to Emax
	 * (1.4e-12 |Emin| at most over 7 rods from 1e-3 to 1e3).  Checked here
	 * to 1e-12 |Emin|/2, which the unprojected run (4.5e-7) fails; DOP853
	 * only, CVODE's drift is promised only per unit time. */
	if (!cvode) {
		const dps_rods big = {1e3, 1e3};
		dps_levels bl;
		dps_levels_of(&big, &bl);
		const double bbound = 1e-12 * fabs(bl.Emin) / 2, E = 0;
		double y[4] = {0, 0, 0, 0}, bworst = INFINITY;
		for (double psi0 = DPS_PI / 2; psi0 <= DPS_PI; psi0 += 0.01)
			if (dps_phi0_from_energy(&big, E, psi0, &y[0]) == DPS_OK) {
				y[1] = psi0;
				break;
			}
		if (dps_simulate(&big, y, 1e4, 10, 1, &tol, &ctl, &t) == DPS_OK)
			bworst = max_energy_drift(t);
		dps_table_free(t);
		check(bworst <= bbound, "DOP853, mu = lambda = 1e3, E = 0: |E(tau) - E(0)| = %.1e <= 1e-12 |Emin|/2 = %.1e over "
		      "tau = 1e4", bworst, bbound);
	}

	/* the projection moves the state along grad E only: the orbit stays as
	 * close to the reference as without it (tau = 500, regular orbits;
	 * CVODE, which does not project, is a few times further off) */
	double err[2][2];
	const double regular[2][4] = {{0.5, 0.7, 0, 0}, {1.0, 1.2, 0, 0}};
	for (int s = 0; s < 2; s++)
		for (int project = 0; project < 2; project++) {
			dps_status st = dps_simulate(&eq, regular[s], 500, 500, project, &tol, &ctl, &t);
			err[s][project] = st == DPS_OK ? orbit_error(t, regular[s], 500) : INFINITY;
			dps_table_free(t);
		}
	for (int s = 0; s < 2; s++)
		check(err[s][1] < (cvode ? 1e-9 : 1e-10) && err[s][1] <= 1.2 * err[s][0] + 1e-11,
		      "phi0 = %g, psi0 = %g: y(500) within %.1e of the long-double reference with the projection, "
		      "%.1e without", regular[s][0], regular[s][1], err[s][1], err[s][0]);

	/* tend not a multiple of dt: the last row is tend itself */
	const double y0[4] = {0.1, -0.2, 0.3, 0};
	dps_status st = dps_simulate(&eq, y0, 1.05, 0.1, 1, &tol, &ctl, &t);
	check(st == DPS_OK && t->nrows == 12 && dps_table_get(t, 11, 0) == 1.05
	          && dps_table_get(t, 0, 3) == 0.3,
	      "tend = 1.05, dt = 0.1 gives 12 rows ending at t = 1.05, starting at y0");
	dps_table_free(t);

	/* the small-oscillation solution, Eqs. (13)-(16): mode 1 alone stays mode 1 */
	dps_linear lm;
	dps_linear_modes(&eq, &lm);
	const double a = 1e-4, y1[4] = {a, a * lm.ratio[0], 0, 0};
	double T = 2 * DPS_PI / lm.omega[0];
	st = dps_simulate(&eq, y1, T, T, 1, &tol, &ctl, &t);
	check(st == DPS_OK && fabs(dps_table_get(t, 1, 1) - a) < 1e-10,
	      "a linear mode 1 of amplitude 1e-4 returns after 2 pi/omega1 (phi err %.1e)",
	      st == DPS_OK ? fabs(dps_table_get(t, 1, 1) - a) : NAN);
	dps_table_free(t);

	st = dps_simulate(&eq, y0, 1, 0.5, 1, &tol, NULL, &t);
	check(st == DPS_OK && t->nrows == 3, "ctl may be NULL");
	dps_table_free(t);

	const dps_rods bad = {-1, 1};
	check(dps_simulate(&bad, y0, 1, 0.1, 1, &tol, &ctl, &t) == DPS_EPARAM && !t,
	      "mu = -1 is DPS_EPARAM");
	check(dps_simulate(&eq, y0, 1, 0, 1, &tol, &ctl, &t) == DPS_EPARAM, "dt = 0 is DPS_EPARAM");
	check(dps_simulate(&eq, y0, NAN, 0.1, 1, &tol, &ctl, &t) == DPS_EPARAM, "tend = nan is DPS_EPARAM");
	const dps_tol tight = {1e-16, 1e-12}, neg = {1e-10, -1};
	check(dps_simulate(&eq, y0, 1, 0.1, 1, &tight, &ctl, &t) == DPS_EPARAM,
	      "rtol = 1e-16 is DPS_EPARAM");
	check(dps_simulate(&eq, y0, 1, 0.1, 1, &neg, &ctl, &t) == DPS_EPARAM, "atol < 0 is DPS_EPARAM");
	check(dps_simulate(&eq, y0, 1e9, 1e-3, 1, &tol, &ctl, &t) == DPS_ENOMEM && !t,
	      "1e12 rows is DPS_ENOMEM before allocating");

	/* starts beyond the trusted angles and velocities (issue 13: at
	 * phi0 = 1e300 phi froze while E drifted) */
	const double far[4] = {1e300, 0, 0, 0}, wild[4] = {0, 0, 1e200, 0}, edge[4] = {1e3, -1e3, 1e3, -1e3};
	check(dps_simulate(&eq, far, 10, 1, 1, &tol, &ctl, &t) == DPS_EPARAM && !t
	          && dps_simulate(&eq, wild, 10, 1, 1, &tol, &ctl, &t) == DPS_EPARAM && !t,
	      "phi0 = 1e300 and dphi0 = 1e200 are DPS_EPARAM");
	st = dps_simulate(&eq, edge, 0.01, 0.01, 1, &tol, &ctl, &t);
	check(st == DPS_OK && t->nrows == 2, "angles and velocities of 1000 are accepted");
	dps_table_free(t);
	/* a spin past 1000 rad is noted */
	const double spin[4] = {0, 0, 0, 30};
	st = dps_simulate(&eq, spin, 200, 10, 1, &tol, &ctl, &t);
	check(st == DPS_OK && strstr(ctl.note, "passes 1000 rad"), "a spin past 1000 rad is noted: \"%s\"", ctl.note);
	dps_table_free(t);

	volatile sig_atomic_t stop = 1;
	dps_control ictl = {.interrupt = &stop, .integrator = test_integrator()};
	st = dps_simulate(&eq, y0, 1e6, 1.0, 1, &tol, &ictl, &t);
	check(st == DPS_EINTERRUPTED && ictl.t_reached < 1,
	      "a raised interrupt flag stops simulate at once (t reached %g)", ictl.t_reached);
	dps_table_free(t);
	return check_done();
}
