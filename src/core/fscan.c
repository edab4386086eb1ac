/* fscan.c: the shooting function f(A2) of Sec. 3.2.1 (Fig. 4): from
 * (A1, A2) at rest, the value of phi at the first phi = psi crossing. */
#include <math.h>

#include "core/integrate.h"
#include "core/parallel.h"

double dps_tau_max(const dps_rods *r)
{
	dps_linear lm;
	dps_linear_modes(r, &lm);
	return DPS_TAU_MAX_PERIODS * 2.0 * DPS_PI / lm.omega[0];
}

/* Start (A1, A2) at rest and stop at the first phi = psi before tmax: *tau
 * is its time and *f = phi there (Fig. 4); both NAN when none comes. */
static dps_status shoot(dps_integ *in, double A1, double A2, double tmax, dps_control *ctl,
                        double *f, double *tau)
{
	const double y0[4] = {A1, A2, 0, 0};
	double y[4], t;
	int found;
	*f = *tau = NAN;
	dps_status st = dps_integ_start(in, y0, DPS_EVENT_PHI_EQ_PSI);
	if (st == DPS_OK)
		st = dps_integ_until_event(in, tmax, &t, y, &found, ctl);
	if (st != DPS_OK || !found)
		return st;
	*tau = t;
	*f = y[DPS_PHI];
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
	st = shoot(in, A1, A2, dps_tau_max(r), ctl, f, tau);
	dps_integ_free(in, ctl);
	return st;
}

static const char *const fscan_cols[] = {"A2", "f", "tau"};

/* The points of one fscan, the same for every worker, whose state is an
 * integrator (spec). */
typedef struct {
	dps_integ_spec spec;
	double A1, tmax;
	const double *A2;
} fscan_job;

/* Point i: the row A2 f tau. */
static dps_status fscan_point(const void *ud, void *state, size_t i, dps_table *rows, double *info,
                              dps_control *wctl)
{
	const fscan_job *j = ud;
	double row[3] = {j->A2[i]};
	(void)info;
	dps_status st = shoot(state, j->A1, j->A2[i], j->tmax, wctl, &row[1], &row[2]);
	if (st == DPS_OK && dps_table_add_row(rows, row) != 0)
		st = DPS_ENOMEM;
	return st;
}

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
	if (dps_rods_check(r) != DPS_OK || dps_tol_check(tol) != DPS_OK)
		return DPS_EPARAM;
	if ((double)n * 3 > (double)DPS_TABLE_MAX_CELLS)
		return DPS_ENOMEM;
	const fscan_job j = {.spec = {.r = r, .tol = tol, .kind = dps_integrator_of(ctl)}, .A1 = A1,
	                     .tmax = dps_tau_max(r), .A2 = A2};
	const dps_rows_job job = {.n = n, .ncols = 3, .names = fscan_cols,
	                          .worker_new = dps_integ_worker_new,
	                          .worker_free = dps_integ_worker_free, .item = fscan_point};
	size_t fail;
	return dps_parallel_rows(&job, &j, ctl, out, NULL, &fail);
}
