/* fscan.c: the shooting function f(A2) of Sec. 3.2.1 (Fig. 4): from
 * (A1, A2) at rest, the value of phi at the first phi = psi crossing. */
#include <math.h>

#include <stdlib.h>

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

/* The points of one fscan, shared by the workers: point i fills row i of
 * rows; worker w owns in[w]. */
typedef struct {
	const dps_rods *r;
	const dps_tol *tol;
	dps_integrator kind;
	double A1, tmax;
	const double *A2;
	double *rows;
	dps_integ *in[DPS_THREADS_MAX];
} fscan_job;

static dps_status fscan_one(void *ud, int w, size_t i, dps_control *wctl)
{
	fscan_job *j = ud;
	if (!j->in[w]) {
		dps_status st = dps_integ_new_kind(j->r, j->tol, j->kind, &j->in[w]);
		if (st != DPS_OK)
			return st;
	}
	double *row = j->rows + 3 * i;
	row[0] = j->A2[i];
	return shoot(j->in[w], j->A1, j->A2[i], j->tmax, wctl, &row[1], &row[2]);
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
	fscan_job j = {.r = r, .tol = tol, .kind = dps_integrator_of(ctl), .A1 = A1,
	               .tmax = dps_tau_max(r), .A2 = A2};
	j.rows = malloc(n * 3 * sizeof *j.rows);
	dps_table *t = dps_table_new(3, fscan_cols);
	dps_status st = DPS_ENOMEM;
	size_t fail;
	if (j.rows && t)
		st = dps_parallel_for(n, dps_threads_of(ctl), fscan_one, &j, ctl, &fail);
	for (int w = 0; w < DPS_THREADS_MAX; w++)
		dps_integ_free(j.in[w], ctl);
	for (size_t i = 0; i < n && st == DPS_OK; i++)
		if (dps_table_add_row(t, j.rows + 3 * i) != 0)
			st = DPS_ENOMEM;
	free(j.rows);
	if (st != DPS_OK) {
		dps_table_free(t);
		return st;
	}
	*out = t;
	return DPS_OK;
}
