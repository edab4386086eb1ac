/* poincare_test.c: Poincare points (dphi = 0 from + to -) against the
 * independent long-double integration, their energy, and the statuses. */
#include <math.h>
#include <signal.h>
#include <string.h>

#include "core/dps_core.h"
#include "check.h"
#include "integrator.h"
#include "reference.h"

int main(void)
{
	const dps_tol tol = {DPS_RTOL_DEFAULT, DPS_ATOL_DEFAULT};
	const dps_rods eq = {1, 1};
	const double E = -1.5, psi0[] = {0.1, 0.5, -0.3};
	const size_t n = 3, crossings = 5;
	dps_control ctl = {.integrator = test_integrator()};
	dps_table *t;
	dps_status st = dps_poincare(&eq, E, psi0, n, crossings, &tol, &ctl, &t);
	check(st == DPS_OK && t->nrows == n * crossings && dps_table_col(t, "orbit") == 0
	          && dps_table_col(t, "psi") == 1 && dps_table_col(t, "dpsi") == 2,
	      "mu = lambda = 1, E = -1.5: %zu orbits x %zu points, columns orbit psi dpsi first", n, crossings);

	double wE = 0, wdphi = 0, wt = 0, wy = 0;
	int down = 1, orbits = 1;
	for (size_t i = 0; i < n; i++) {
		double phi0;
		dps_phi0_from_energy(&eq, E, psi0[i], &phi0);
		ld y[4] = {phi0, psi0[i], 0, 0}, tr = 0;
		for (size_t k = 0; k < crossings; k++) {
			size_t row = i * crossings + k;
			double p[4] = {dps_table_get(t, row, 4), dps_table_get(t, row, 1),
			               dps_table_get(t, row, 6), dps_table_get(t, row, 2)}, d[4];
			dps_rhs(&eq, p, d);
			down &= d[DPS_DPHI] < 0;
			orbits &= dps_table_get(t, row, 0) == (double)(i + 1);
			wE = fmax(wE, fabs(dps_table_get(t, row, 5) - E));
			wdphi = fmax(wdphi, fabs(p[2]));
			ref_until_event(1, 1, y, &tr, 2, 5e-4L, 1e3L);
			wt = fmax(wt, (double)fabsl(dps_table_get(t, row, 3) - tr));
			wy = fmax(wy, (double)fmaxl(fabsl(p[1] - y[1]), fabsl(p[3] - y[3])));
		}
	}
	check(orbits, "orbit is the 1-based index of psi0");
	check(wE < 1e-9, "each point's energy is E to 1e-9 (worst %.1e)", wE);
	check(wdphi < 1e-9 && down, "each point has dphi = 0 (worst %.1e) and phi'' < 0", wdphi);
	check(wt < 1e-9 && wy < 1e-9,
	      "crossing times and (psi, dpsi) equal the long-double RK4 reference to 1e-9 (worst %.1e, %.1e)", wt, wy);
	dps_table_free(t);

	/* at rest at the bottom no crossing ever comes: the orbit stops, noted */
	const double zero = 0;
	st = dps_poincare(&eq, -2, &zero, 1, 2, &tol, &ctl, &t);
	check(st == DPS_OK && t->nrows == 0 && strstr(ctl.note, "before 2 crossings"),
	      "E = Emin at rest: no points, and the note says so: \"%s\"", ctl.note);
	dps_table_free(t);

	const double bad_psi[] = {0.1, 2.5};
	st = dps_poincare(&eq, -1.9, bad_psi, 2, 5, &tol, &ctl, &t);
	check(st == DPS_ENOPHI0 && !t && strstr(ctl.note, "orbit 2"),
	      "psi0 = 2.5 at E = -1.9 is DPS_ENOPHI0 for the whole call: \"%s\"", ctl.note);
	check(dps_poincare(&eq, -2.5, psi0, 1, 5, &tol, &ctl, &t) == DPS_EENERGY, "E = -2.5 is DPS_EENERGY");
	check(dps_poincare(&eq, -1.5, psi0, 1, 0, &tol, &ctl, &t) == DPS_EPARAM, "crossings = 0 is DPS_EPARAM");
	const dps_rods bad = {1, 0};
	check(dps_poincare(&bad, -1.5, psi0, 1, 5, &tol, &ctl, &t) == DPS_EPARAM, "lambda = 0 is DPS_EPARAM");

	volatile sig_atomic_t stop = 1;
	dps_control ictl = {.interrupt = &stop, .integrator = test_integrator()};
	st = dps_poincare(&eq, -1.5, psi0, 3, 100000, &tol, &ictl, &t);
	check(st == DPS_EINTERRUPTED, "a raised interrupt flag stops poincare");
	dps_table_free(t);
	return check_done();
}
