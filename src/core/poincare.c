/* poincare.c: Poincare sections at a fixed energy E (Sec. 3.2, Fig. 2c):
 * orbits from rest with phi0 from Eq. (8), a point at each dphi = 0
 * crossing from + to -, located by the integrator's root finder. */
#include <math.h>
#include <stdio.h>

#include <stdlib.h>

#include "core/integrate.h"
#include "core/parallel.h"

/* The most time an orbit may take per requested point, in linear periods
 * of mode 1 (2 pi/omega1, Eq. 15).  Regular orbits cross every period or
 * so; an orbit that spins or lingers stops at crossings times this. */
#define POINCARE_PERIODS_PER_POINT 20.0

/* The orbits of one section, shared by the workers: each orbit i fills
 * its own table rows[i] and count k[i]; worker w owns in[w]. */
typedef struct {
	const dps_rods *r;
	double E, tmax;
	const double *psi0;
	size_t crossings;
	const dps_tol *tol;
	dps_integrator kind;
	dps_integ *in[DPS_THREADS_MAX];
	dps_table **rows;
	size_t *k;
} poincare_job;

static const char *const poincare_cols[] = {"orbit", "psi", "dpsi", "t", "phi", "E", "dphi"};
#define POINCARE_NCOLS 7

/* Orbit i from rest: its points until `crossings` of them or tmax. */
static dps_status poincare_orbit(void *ud, int w, size_t i, dps_control *wctl)
{
	poincare_job *j = ud;
	if (!j->in[w]) {
		dps_status st = dps_integ_new_kind(j->r, j->tol, j->kind, &j->in[w]);
		if (st != DPS_OK)
			return st;
	}
	dps_table *t = j->rows[i] = dps_table_new(POINCARE_NCOLS, poincare_cols);
	if (!t)
		return DPS_ENOMEM;
	double y[4] = {0, j->psi0[i], 0, 0}, tc;
	dps_phi0_from_energy(j->r, j->E, j->psi0[i], &y[DPS_PHI]);
	dps_status st = dps_integ_start(j->in[w], y, DPS_EVENT_DPHI_DOWN);
	size_t k = 0;
	while (st == DPS_OK && k < j->crossings) {
		int found;
		st = dps_integ_until_event(j->in[w], j->tmax, &tc, y, &found, wctl);
		if (st != DPS_OK || !found)
			break;
		const double row[POINCARE_NCOLS] = {(double)(i + 1), y[DPS_PSI], y[DPS_DPSI], tc,
		                                    y[DPS_PHI], dps_energy(j->r, y), y[DPS_DPHI]};
		if (dps_table_add_row(t, row) != 0)
			st = DPS_ENOMEM;
		k++;
	}
	j->k[i] = k;
	return st;
}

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
	poincare_job j = {.r = r, .E = E, .psi0 = psi0, .crossings = crossings, .tol = tol,
	                  .kind = dps_integrator_of(ctl)};
	j.tmax = (double)crossings * POINCARE_PERIODS_PER_POINT * 2.0 * DPS_PI / lm.omega[0];
	j.rows = calloc(n, sizeof *j.rows);
	j.k = calloc(n, sizeof *j.k);
	dps_table *t = dps_table_new(POINCARE_NCOLS, poincare_cols);
	dps_status st = DPS_ENOMEM;
	size_t fail = 0;
	if (j.rows && j.k && t)
		st = dps_parallel_for(n, dps_threads_of(ctl), poincare_orbit, &j, ctl, &fail);
	for (int w = 0; w < DPS_THREADS_MAX; w++)
		dps_integ_free(j.in[w], ctl);
	/* the orbits up to the first that failed (its points kept), in order */
	size_t short_orbits = 0, first_short = 0;
	for (size_t i = 0; j.rows && i < n; i++) {
		if (j.rows[i] && i <= fail && t) {
			for (size_t q = 0; q < j.rows[i]->nrows; q++)
				if (dps_table_add_row(t, j.rows[i]->data + q * POINCARE_NCOLS) != 0)
					st = DPS_ENOMEM;
			if (i < fail && j.k[i] < crossings && short_orbits++ == 0)
				first_short = i + 1;
		}
		dps_table_free(j.rows[i]);
	}
	free(j.rows);
	free(j.k);
	if (st != DPS_OK && st != DPS_EINTERRUPTED && st != DPS_EINTEGRATOR) {
		dps_table_free(t);
		return st;
	}
	if (st == DPS_OK && short_orbits && ctl)
		snprintf(ctl->note, sizeof ctl->note,
		         "%zu of %zu orbits (first: %zu) stopped at t = %.6g before %zu crossings",
		         short_orbits, n, first_short, j.tmax, crossings);
	*out = t;
	return st;
}
