/* poincare_test.c: Poincare points (dphi = 0 from + to -) against the
 * independent long-double integration, their energy, and the statuses. */
#include <math.h>
#include <signal.h>
#include <string.h>

#include "core/dps_core.h"
#include "check.h"
#include "integrator.h"
#include "reference.h"

/* Tester's F-core: at E = Emax and psi0 = pi the start is the upright
 * equilibrium (pi, pi) (Eq. 8 there, written out in reference.h, is
 * Emax); the points dps found came from rounding, with no warning.  They
 * are now named in the note; an orbit off the equilibrium is not. */
static void check_equilibrium_start(const dps_tol *tol)
{
	const dps_rods r = {1, 1};
	const ld top[4] = {DPS_PI, DPS_PI, 0, 0};
	const double Etop = (double)ref_energy(r.mu, r.lambda, top), psi0 = DPS_PI, off = 0.5;
	dps_control ctl = {.integrator = test_integrator()};
	dps_table *t = NULL;
	dps_status st = dps_poincare(&r, Etop, &psi0, 1, 3, 1, tol, &ctl, &t);
	const int named = strstr(ctl.note, "equilibrium") != NULL;
	dps_table_free(t);
	st = st == DPS_OK ? dps_poincare(&r, 0.0, &off, 1, 3, 1, tol, &ctl, &t) : st;
	check(st == DPS_OK && named && !strstr(ctl.note, "equilibrium"),
	      "poincare from rest at (pi, pi), E = %g: the note names the equilibrium; from psi0 = 0.5 at E = 0 it "
	      "does not (\"%s\")", Etop, ctl.note);
	dps_table_free(t);
}

int main(void)
{
	const dps_tol tol = {DPS_RTOL_DEFAULT, DPS_ATOL_DEFAULT};
	check_equilibrium_start(&tol);
	const dps_rods eq = {1, 1};
	const double E = -1.5, psi0[] = {0.1, 0.5, -0.3};
	const size_t n = 3, crossings = 5;
	dps_control ctl = {.integrator = test_integrator()};
	dps_table *t;
	dps_status st = dps_poincare(&eq, E, psi0, n, crossings, 1, &tol, &ctl, &t);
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
	st = dps_poincare(&eq, -2, &zero, 1, 2, 1, &tol, &ctl, &t);
	check(st == DPS_OK && t->nrows == 0 && strstr(ctl.note, "before 2 crossings")
	          && strstr(ctl.note, "equilibrium"),
	      "E = Emin at rest: no points, and the note says so: \"%s\"", ctl.note);
	dps_table_free(t);

	/* above Es the rods spin: psi and phi in (-pi, pi] (wrap = 1), as
	 * integrated (wrap = 0), both against the reference, whose angles the
	 * test wraps itself with fmodl */
	const double spin[] = {2.0, 2.8};
	dps_table *tw, *tu;
	dps_status sw = dps_poincare(&eq, 1.5, spin, 2, 3, 1, &tol, &ctl, &tw);
	dps_status su = dps_poincare(&eq, 1.5, spin, 2, 3, 0, &tol, &ctl, &tu);
	double werr = 0, uerr = 0, wmax = 0;
	int in_range = sw == DPS_OK && su == DPS_OK && tw->nrows == 6 && tu->nrows == 6, seeds = in_range;
	for (size_t i = 0; in_range && i < 2; i++) {
		double phi0;
		dps_phi0_from_energy(&eq, 1.5, spin[i], &phi0);
		ld y[4] = {phi0, spin[i], 0, 0}, tr = 0;
		for (size_t k = 0; k < 3; k++) {
			size_t row = i * 3 + k;
			ref_until_event(1, 1, y, &tr, 2, 2.5e-4L, 1e3L);
			for (int a = 0; a < 2; a++) {
				const size_t col = a ? 4 : 1;   /* phi, psi */
				ld ref = y[a ? 0 : 1], w = fmodl(ref + 3.14159265358979323846264L, 2 * 3.14159265358979323846264L);
				w = (w <= 0 ? w + 2 * 3.14159265358979323846264L : w) - 3.14159265358979323846264L;
				const double got = dps_table_get(tw, row, col);
				in_range &= got > -DPS_PI && got <= DPS_PI;
				werr = fmax(werr, (double)fabsl(got - w));
				uerr = fmax(uerr, (double)fabsl(dps_table_get(tu, row, col) - ref));
				wmax = fmax(wmax, (double)fabsl(ref));
			}
			seeds &= dps_table_get(tw, row, 7) == spin[i] && dps_table_get(tw, row, 0) == (double)(i + 1);
		}
	}
	check(in_range && werr < 1e-9 && uerr < 1e-9 && wmax > 2 * DPS_PI,
	      "E = 1.5 > Es: psi, phi in (-pi, pi] equal the reference's wrapped angles (worst %.1e) and "
	      "with wrap = 0 its angles as integrated (worst %.1e, up to |angle| = %.3g)", werr, uerr, wmax);
	check(seeds && dps_table_col(tw, "psi0") == 7, "the psi0 column holds each orbit's seed");
	dps_table_free(tw);
	dps_table_free(tu);

	/* a psi0 that Eq. (8) cannot start is skipped, the others kept */
	const double bad_psi[] = {0.1, 2.5};
	st = dps_poincare(&eq, -1.9, bad_psi, 2, 5, 1, &tol, &ctl, &t);
	check(st == DPS_OK && t->nrows == 5 && dps_table_get(t, 4, 0) == 1 && strstr(ctl.note, "orbit 2")
	          && strstr(ctl.note, "skipped"),
	      "psi0 = 2.5 at E = -1.9 is skipped, orbit 1 kept: \"%s\"", ctl.note);
	dps_table_free(t);
	st = dps_poincare(&eq, -1.9, bad_psi + 1, 1, 5, 1, &tol, &ctl, &t);
	check(st == DPS_ENOPHI0 && !t, "with every psi0 without phi0 the call is DPS_ENOPHI0");
	const double huge_psi = 0.1 - 1e308;
	check(dps_poincare(&eq, -0.9, &huge_psi, 1, 5, 1, &tol, &ctl, &t) == DPS_EPARAM && !t,
	      "psi0 = 0.1 - 1e308, beyond DPS_ANGLE_MAX, is DPS_EPARAM");

	/* the orbit of psi0 = 2.8 spins up 23 rad in 6 crossings (above): from
	 * 158 turns further it passes 1000 rad, and the note says where */
	const double far = 2.8 + 2 * 158 * DPS_PI;
	st = dps_poincare(&eq, 1.5, &far, 1, 6, 1, &tol, &ctl, &t);
	check(st == DPS_OK && t->nrows == 6 && strstr(ctl.note, "wind past 1000 rad: 1"),
	      "an orbit winding past DPS_ANGLE_MAX is noted: \"%s\"", ctl.note);
	dps_table_free(t);

	int wraps = dps_angle_wrap(DPS_PI) == DPS_PI && dps_angle_wrap(-DPS_PI) == DPS_PI
	            && dps_angle_wrap(0) == 0 && fabs(dps_angle_wrap(7) - (7 - 2 * DPS_PI)) < 1e-15
	            && fabs(dps_angle_wrap(-7) - (2 * DPS_PI - 7)) < 1e-15;
	for (double x = -100; x < 100; x += 0.37)
		wraps &= dps_angle_wrap(x) > -DPS_PI && dps_angle_wrap(x) <= DPS_PI
		         && fabs(cos(dps_angle_wrap(x)) - cos(x)) < 1e-13 && fabs(sin(dps_angle_wrap(x)) - sin(x)) < 1e-13;
	check(wraps, "dps_angle_wrap gives the same angle in (-pi, pi]");
	check(dps_poincare(&eq, -2.5, psi0, 1, 5, 1, &tol, &ctl, &t) == DPS_EENERGY, "E = -2.5 is DPS_EENERGY");
	check(dps_poincare(&eq, -1.5, psi0, 1, 0, 1, &tol, &ctl, &t) == DPS_EPARAM, "crossings = 0 is DPS_EPARAM");
	const dps_rods bad = {1, 0};
	check(dps_poincare(&bad, -1.5, psi0, 1, 5, 1, &tol, &ctl, &t) == DPS_EPARAM, "lambda = 0 is DPS_EPARAM");

	volatile sig_atomic_t stop = 1;
	dps_control ictl = {.interrupt = &stop, .integrator = test_integrator()};
	st = dps_poincare(&eq, -1.5, psi0, 3, 100000, 1, &tol, &ictl, &t);
	check(st == DPS_EINTERRUPTED, "a raised interrupt flag stops poincare");
	dps_table_free(t);
	return check_done();
}
