/* lyapunov.c: the largest Lyapunov exponent of orbits from rest over a grid
 * of (E, psi0), from one deviation vector integrated with the orbit and
 * renormalised on the energy surface (beyond.h). */
#include <math.h>

#include "core/beyond.h"
#include "core/variational.h"

/* The orbit and one deviation vector. */
#define LYAP_DIM (2 * DPS_NSTATE)

/* v minus its component along grad E, scaled to length 1: deviations off
 * the energy surface would measure the drift between neighbouring energy
 * shells, not the chaos within one.  Returns the length before scaling. */
static double lyap_project(const dps_rods *r, const double y[4], double v[4])
{
	double g[4], gg = 0, vg = 0, n = 0;
	dps_energy_gradient(r, y, g);
	for (int i = 0; i < 4; i++) {
		gg += g[i] * g[i];
		vg += v[i] * g[i];
	}
	for (int i = 0; i < 4; i++) {
		v[i] -= gg > 0 ? vg / gg * g[i] : 0.0;
		n += v[i] * v[i];
	}
	n = sqrt(n);
	for (int i = 0; i < 4; i++)
		v[i] /= n;
	return n;
}

/* lambda_max over [0, tend] from y0 (tend a multiple of DPS_LYAP_RENORM
 * or not: the last interval is shorter). */
static dps_status lyap_orbit(dps_integ *in, const dps_rods *r, const double y0[4], double tend,
                             dps_control *ctl, double *lam, double *dE)
{
	double Y[LYAP_DIM] = {y0[0], y0[1], y0[2], y0[3], 1, 1, 1, 1};
	double sum = 0, t = 0;
	lyap_project(r, Y, Y + DPS_NSTATE);
	while (t < tend) {
		const double h = fmin(DPS_LYAP_RENORM, tend - t);
		dps_status st = dps_integ_start(in, Y, DPS_EVENT_NONE);
		if (st == DPS_OK)
			st = dps_integ_advance(in, h, h, Y, ctl);
		if (st != DPS_OK)
			return st;
		sum += log(lyap_project(r, Y, Y + DPS_NSTATE));
		t += h;
	}
	*lam = sum / tend;
	*dE = fabs(dps_energy(r, Y) - dps_energy(r, y0));
	return DPS_OK;
}

static const char *const lyap_cols[] = {"E", "psi0", "phi0", "lambda_max", "dE"};

dps_status dps_lyapunov(const dps_rods *r, const double *E, size_t nE, const double *psi0,
                        size_t npsi, double tend, const dps_tol *tol, dps_control *ctl,
                        dps_table **out)
{
	*out = NULL;
	dps_control_begin(ctl);
	if (dps_rods_check(r) != DPS_OK || nE == 0 || npsi == 0 || !(tend > 0) || !isfinite(tend))
		return DPS_EPARAM;
	if ((double)nE * (double)npsi * 5 > (double)DPS_TABLE_MAX_CELLS)
		return DPS_ENOMEM;
	dps_integ *in;
	dps_status st = dps_integ_new_system(r, tol, DPS_INTEGRATOR_CVODE, LYAP_DIM, dps_tangent_rhs, &in);
	if (st != DPS_OK)
		return st;
	dps_table *t = dps_table_new(5, lyap_cols);
	if (!t) {
		dps_integ_free(in, ctl);
		return DPS_ENOMEM;
	}
	for (size_t i = 0; i < nE && st == DPS_OK; i++)
		for (size_t j = 0; j < npsi && st == DPS_OK; j++) {
			double row[5] = {E[i], psi0[j], NAN, NAN, NAN};
			/* Eq. (8): phi0 for this energy at rest */
			if (dps_phi0_from_energy(r, E[i], psi0[j], &row[2]) == DPS_OK) {
				const double y0[4] = {row[2], psi0[j], 0, 0};
				st = lyap_orbit(in, r, y0, tend, ctl, &row[3], &row[4]);
			} else
				row[2] = NAN;
			if (st == DPS_OK && dps_table_add_row(t, row) != 0)
				st = DPS_ENOMEM;
			if (ctl && ctl->progress)
				ctl->progress(ctl->ud, i * npsi + j + 1, nE * npsi);
		}
	dps_integ_free(in, ctl);
	if (st != DPS_OK && st != DPS_EINTERRUPTED) {
		dps_table_free(t);
		return st;
	}
	*out = t;
	return st;
}
