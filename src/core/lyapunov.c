/* lyapunov.c: the largest Lyapunov exponent of orbits from rest over a grid
 * of (E, psi0), from one deviation vector integrated with the orbit and
 * renormalised on the energy surface (lyapunov.h), the cells spread over
 * threads by the parallel map (parallel.h). */
#include <math.h>

#include "core/lyapunov.h"
#include "core/parallel.h"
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

/* The grid of one map, the same for every worker, whose state is an
 * integrator of the orbit and its deviation (spec): cell i is
 * (E[i / npsi], psi0[i % npsi]). */
typedef struct {
	dps_integ_spec spec;
	const double *E, *psi0;
	size_t npsi;
	double tend;
} lyap_job;

/* Cell i: the row E psi0 phi0 lambda_max dE, nan past phi0 where Eq. (8)
 * has no phi0 at rest. */
static dps_status lyap_cell(const void *ud, void *state, size_t i, dps_table *rows, double *info,
                            dps_control *wctl)
{
	const lyap_job *j = ud;
	const double E = j->E[i / j->npsi], psi0 = j->psi0[i % j->npsi];
	double row[5] = {E, psi0, NAN, NAN, NAN};
	dps_status st = DPS_OK;
	(void)info;
	if (dps_phi0_from_energy(j->spec.r, E, psi0, &row[2]) == DPS_OK) {
		const double y0[4] = {row[2], psi0, 0, 0};
		st = lyap_orbit(state, j->spec.r, y0, j->tend, wctl, &row[3], &row[4]);
	} else
		row[2] = NAN;
	if (st == DPS_OK && dps_table_add_row(rows, row) != 0)
		st = DPS_ENOMEM;
	return st;
}

dps_status dps_lyapunov(const dps_rods *r, const double *E, size_t nE, const double *psi0,
                        size_t npsi, double tend, const dps_tol *tol, dps_control *ctl,
                        dps_table **out)
{
	*out = NULL;
	dps_control_begin(ctl);
	if (dps_rods_check(r) != DPS_OK || dps_tol_check(tol) != DPS_OK || nE == 0 || npsi == 0
	    || !(tend > 0) || !isfinite(tend))
		return DPS_EPARAM;
	if ((double)nE * (double)npsi * 5 > (double)DPS_TABLE_MAX_CELLS)
		return DPS_ENOMEM;
	const lyap_job j = {.spec = {.r = r, .tol = tol, .kind = DPS_INTEGRATOR_CVODE, .dim = LYAP_DIM,
	                             .rhs = dps_tangent_rhs},
	                    .E = E, .psi0 = psi0, .npsi = npsi, .tend = tend};
	const dps_rows_job job = {.n = nE * npsi, .ncols = 5, .names = lyap_cols,
	                          .worker_new = dps_integ_worker_new,
	                          .worker_free = dps_integ_worker_free, .item = lyap_cell};
	/* on interruption, the cells before the first one stopped */
	size_t fail;
	return dps_parallel_rows(&job, &j, ctl, out, NULL, &fail);
}

dps_status dps_lyapunov_orbit(const dps_rods *r, const double y0[4], double tend, const dps_tol *tol,
                              dps_control *ctl, double *lam, double *dE)
{
	*lam = *dE = NAN;
	if (dps_rods_check(r) != DPS_OK || dps_tol_check(tol) != DPS_OK || !(tend > 0) || !isfinite(tend))
		return DPS_EPARAM;
	for (int i = 0; i < DPS_NSTATE; i++)
		if (!isfinite(y0[i]))
			return DPS_EPARAM;
	dps_integ *in;
	dps_status st = dps_integ_new_system(r, tol, DPS_INTEGRATOR_CVODE, LYAP_DIM, dps_tangent_rhs, &in);
	if (st != DPS_OK)
		return st;
	st = lyap_orbit(in, r, y0, tend, ctl, lam, dE);
	dps_integ_free(in, ctl);
	return st;
}
