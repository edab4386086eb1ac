/* fscan.c: the shooting function f(A2) of Sec. 3.2.1 (Fig. 4): from
 * (A1, A2) at rest, the value of phi at the first phi = psi crossing. */
#include <math.h>

#include "core/integrate.h"

double dps_tau_max(const dps_rods *r)
{
	dps_linear lm;
	dps_linear_modes(r, &lm);
	return DPS_TAU_MAX_PERIODS * 2.0 * DPS_PI / lm.omega[0];
}

dps_status dps_shoot(dps_integ *in, double A1, double A2, dps_event ev, double tmax,
                     dps_control *ctl, double *f, double *tau)
{
	const double y0[4] = {A1, A2, 0, 0};
	double y[4], t;
	int found;
	*f = *tau = NAN;
	dps_status st = dps_integ_start(in, y0, ev);
	if (st == DPS_OK)
		st = dps_integ_until_event(in, tmax, &t, y, &found, ctl);
	if (st != DPS_OK || !found)
		return st;
	*tau = t;
	*f = ev == DPS_EVENT_PHI_ZERO ? y[DPS_PSI] : y[DPS_PHI];
	return DPS_OK;
}

static int amplitude_ok(double A)
{
	return isfinite(A) && fabs(A) < DPS_PI;
}

dps_status dps_fscan_point(const dps_rods *r, double A1, double A2, const dps_tol *tol,
                           dps_control *ctl, double *f, double *tau)
{
	*f = *tau = NAN;
	dps_control_begin(ctl);
	if (!amplitude_ok(A1) || !amplitude_ok(A2))
		return DPS_EPARAM;
	dps_integ *in;
	dps_status st = dps_integ_new_kind(r, tol, dps_integrator_of(ctl), &in);
	if (st != DPS_OK)
		return st;
	st = dps_shoot(in, A1, A2, DPS_EVENT_PHI_EQ_PSI, dps_tau_max(r), ctl, f, tau);
	dps_integ_free(in, ctl);
	return st;
}

static const char *const fscan_cols[] = {"A2", "f", "tau"};

dps_status dps_fscan(const dps_rods *r, double A1, const double *A2, size_t n,
                     const dps_tol *tol, dps_control *ctl, dps_table **out)
{
	*out = NULL;
	dps_control_begin(ctl);
	if (n == 0 || !amplitude_ok(A1))
		return DPS_EPARAM;
	for (size_t i = 0; i < n; i++)
		if (!amplitude_ok(A2[i]))
			return DPS_EPARAM;
	if ((double)n * 3 > (double)DPS_TABLE_MAX_CELLS)
		return DPS_ENOMEM;
	dps_integ *in;
	dps_status st = dps_integ_new_kind(r, tol, dps_integrator_of(ctl), &in);
	if (st != DPS_OK)
		return st;
	dps_table *t = dps_table_new(3, fscan_cols);
	if (!t) {
		dps_integ_free(in, ctl);
		return DPS_ENOMEM;
	}
	const double tmax = dps_tau_max(r);
	for (size_t i = 0; i < n && st == DPS_OK; i++) {
		double row[3] = {A2[i], NAN, NAN};
		st = dps_shoot(in, A1, A2[i], DPS_EVENT_PHI_EQ_PSI, tmax, ctl, &row[1], &row[2]);
		if (st == DPS_OK && dps_table_add_row(t, row) != 0)
			st = DPS_ENOMEM;
		if (ctl && ctl->progress)
			ctl->progress(ctl->ud, i + 1, n);
	}
	dps_integ_free(in, ctl);
	if (st != DPS_OK) {
		dps_table_free(t);
		return st;
	}
	*out = t;
	return DPS_OK;
}
