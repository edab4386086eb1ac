/* poincare.c: Poincare sections at a fixed energy E (Sec. 3.2, Fig. 2c):
 * orbits from rest with phi0 from Eq. (8), a point at each dphi = 0
 * crossing from + to -, located by the integrator's root finder. */
#include <math.h>
#include <stdio.h>

#include "core/integrate.h"

/* The most time an orbit may take per requested point, in linear periods
 * of mode 1 (2 pi/omega1, Eq. 15).  Regular orbits cross every period or
 * so; an orbit that spins or lingers stops at crossings times this. */
#define POINCARE_PERIODS_PER_POINT 20.0

static const char *const poincare_cols[] = {"orbit", "psi", "dpsi", "t", "phi", "E", "dphi"};
#define POINCARE_NCOLS 7

dps_status dps_poincare(const dps_rods *r, double E, const double *psi0, size_t n,
                        size_t crossings, const dps_tol *tol, dps_control *ctl,
                        dps_table **out)
{
	*out = NULL;
	dps_control_begin(ctl);
	if (dps_rods_check(r) != DPS_OK || dps_tol_check(tol) != DPS_OK || n == 0
	    || crossings == 0 || !isfinite(E))
		return DPS_EPARAM;
	if ((double)n * (double)crossings * POINCARE_NCOLS > (double)DPS_TABLE_MAX_CELLS)
		return DPS_ENOMEM;
	/* every phi0 first, so a bad psi0 fails before any work */
	for (size_t i = 0; i < n; i++) {
		double p;
		dps_status st = dps_phi0_from_energy(r, E, psi0[i], &p);
		if (st != DPS_OK) {
			if (ctl)
				snprintf(ctl->note, sizeof ctl->note, "orbit %zu: psi0 = %.8g: %s", i + 1,
				         psi0[i], dps_status_string(st));
			return st;
		}
	}
	dps_linear lm;
	dps_linear_modes(r, &lm);
	const double tmax = (double)crossings * POINCARE_PERIODS_PER_POINT * 2.0 * DPS_PI / lm.omega[0];

	dps_integ *in;
	dps_status st = dps_integ_new_kind(r, tol, dps_integrator_of(ctl), &in);
	if (st != DPS_OK)
		return st;
	dps_table *t = dps_table_new(POINCARE_NCOLS, poincare_cols);
	if (!t) {
		dps_integ_free(in, ctl);
		return DPS_ENOMEM;
	}
	size_t short_orbits = 0, first_short = 0;
	for (size_t i = 0; i < n && st == DPS_OK; i++) {
		double y[4] = {0, psi0[i], 0, 0}, tc;
		dps_phi0_from_energy(r, E, psi0[i], &y[DPS_PHI]);
		st = dps_integ_start(in, y, DPS_EVENT_DPHI_DOWN);
		size_t k = 0;
		while (st == DPS_OK && k < crossings) {
			int found;
			st = dps_integ_until_event(in, tmax, &tc, y, &found, ctl);
			if (st != DPS_OK || !found)
				break;
			const double row[POINCARE_NCOLS] = {(double)(i + 1), y[DPS_PSI], y[DPS_DPSI], tc,
			                                    y[DPS_PHI], dps_energy(r, y), y[DPS_DPHI]};
			if (dps_table_add_row(t, row) != 0)
				st = DPS_ENOMEM;
			k++;
		}
		if (st == DPS_OK && k < crossings && short_orbits++ == 0)
			first_short = i + 1;
		if (ctl && ctl->progress)
			ctl->progress(ctl->ud, i + 1, n);
	}
	dps_integ_free(in, ctl);
	if (st != DPS_OK && st != DPS_EINTERRUPTED && st != DPS_EINTEGRATOR) {
		dps_table_free(t);
		return st;
	}
	if (st == DPS_OK && short_orbits && ctl)
		snprintf(ctl->note, sizeof ctl->note,
		         "%zu of %zu orbits (first: %zu) stopped at t = %.6g before %zu crossings",
		         short_orbits, n, first_short, tmax, crossings);
	*out = t;
	return st;
}
