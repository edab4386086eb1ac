/* poincare.c: Poincare sections at a fixed energy E (Sec. 3.2, Fig. 2c):
 * orbits from rest with phi0 from Eq. (8), a point at each dphi = 0
 * crossing from + to -, located by the integrator's root finder. */
#include <math.h>
#include <stdlib.h>

#include "core/integrate.h"
#include "core/parallel.h"

/* The most time an orbit may take per requested point, in linear periods
 * of mode 1 (2 pi/omega1, Eq. 15).  Regular orbits cross every period or
 * so; an orbit that spins or lingers stops at crossings times this. */
#define POINCARE_PERIODS_PER_POINT 20.0

/* The orbits of one section, the same for every worker, whose state is an
 * integrator (spec).  phi0[i] is NAN for a psi0 that Eq. (8) cannot start
 * at energy E. */
typedef struct {
	dps_integ_spec spec;
	double E, tmax;
	const double *psi0, *phi0;
	size_t crossings;
	int wrap;
} poincare_job;

static const char *const poincare_cols[] = {"orbit", "psi", "dpsi", "t", "phi", "E", "dphi", "psi0"};
#define POINCARE_NCOLS 8
/* What an orbit tells besides its points: how many it found, and the time
 * it wound past DPS_ANGLE_MAX (NAN when it did not). */
enum { POINCARE_INFO_POINTS, POINCARE_INFO_WOUND, POINCARE_NINFO };

/* Orbit i from rest: its points until `crossings` of them or tmax. */
static dps_status poincare_orbit(const void *ud, void *state, size_t i, dps_table *rows, double *info,
                                 dps_control *wctl)
{
	const poincare_job *j = ud;
	dps_integ *in = state;
	info[POINCARE_INFO_POINTS] = 0;
	if (isnan(j->phi0[i]))
		return DPS_OK;   /* skipped: no start at this energy */
	double y[4] = {j->phi0[i], j->psi0[i], 0, 0}, tc;
	dps_status st = dps_integ_start(in, y, DPS_EVENT_DPHI_DOWN);
	size_t k = 0;
	while (st == DPS_OK && k < j->crossings) {
		int found;
		st = dps_integ_until_event(in, j->tmax, &tc, y, &found, wctl);
		if (st != DPS_OK || !found)
			break;
		if (isnan(info[POINCARE_INFO_WOUND])
		    && (fabs(y[DPS_PHI]) > DPS_ANGLE_MAX || fabs(y[DPS_PSI]) > DPS_ANGLE_MAX))
			info[POINCARE_INFO_WOUND] = tc;
		const double row[POINCARE_NCOLS] = {
			(double)(i + 1),
			j->wrap ? dps_angle_wrap(y[DPS_PSI]) : y[DPS_PSI],
			y[DPS_DPSI],
			tc,
			j->wrap ? dps_angle_wrap(y[DPS_PHI]) : y[DPS_PHI],
			dps_energy(j->spec.r, y),
			y[DPS_DPHI],
			j->psi0[i]};
		if (dps_table_add_row(rows, row) != 0)
			st = DPS_ENOMEM;
		k++;
		if (wctl->progress)   /* a long orbit moves the bar crossing by crossing */
			wctl->progress(wctl->ud, k, j->crossings);
	}
	info[POINCARE_INFO_POINTS] = (double)k;
	return st;
}

/* Whether y (at rest) is an equilibrium of Eqs. (6)-(7): nothing moves. */
static int at_equilibrium(const dps_rods *r, const double y[4])
{
	double d[4];
	dps_rhs(r, y, d);
	return d[DPS_DPHI] == 0 && d[DPS_DPSI] == 0;
}

/* What the caller should know of a finished section of n orbits, info
 * their numbers: psi0 skipped, orbits that stopped short, orbits that
 * wound past DPS_ANGLE_MAX. */
static void poincare_note(const poincare_job *j, size_t n, const double *info, dps_control *ctl)
{
	size_t skipped = 0, first_skipped = 0, shorts = 0, first_short = 0, wound = 0, first_wound = 0;
	for (size_t i = 0; i < n; i++) {
		const double *in = info + i * POINCARE_NINFO;
		if (isnan(j->phi0[i])) {
			if (skipped++ == 0)
				first_skipped = i;
		} else if (in[POINCARE_INFO_POINTS] < (double)j->crossings && shorts++ == 0)
			first_short = i;
		if (!isnan(in[POINCARE_INFO_WOUND]) && wound++ == 0)
			first_wound = i;
	}
	if (skipped)
		dps_note_add(ctl, "%zu of %zu psi0 skipped, no phi0 gives E = %.8g at rest (Eq. 8) (first: orbit %zu, "
		             "psi0 = %.8g)", skipped, n, j->E, first_skipped + 1, j->psi0[first_skipped]);
	if (shorts) {
		const double y0[4] = {j->phi0[first_short], j->psi0[first_short], 0, 0};
		dps_note_add(ctl, "%zu of %zu orbits stopped at t = %.6g before %zu crossings (first: orbit %zu%s)",
		             shorts, n - skipped, j->tmax, j->crossings, first_short + 1,
		             at_equilibrium(j->spec.r, y0) ? ", at rest at an equilibrium" : "");
	}
	if (wound)
		dps_note_add(ctl, "orbits that wind past %g rad: %zu (first: orbit %zu at t = %.6g), where the angles "
		             "carry errors of about rtol x |angle|", DPS_ANGLE_MAX, wound, first_wound + 1,
		             info[first_wound * POINCARE_NINFO + POINCARE_INFO_WOUND]);
}

dps_status dps_poincare(const dps_rods *r, double E, const double *psi0, size_t n,
                        size_t crossings, int wrap, const dps_tol *tol, dps_control *ctl,
                        dps_table **out)
{
	*out = NULL;
	dps_control_begin(ctl);
	if (dps_rods_check(r) != DPS_OK || dps_tol_check(tol) != DPS_OK || n == 0
	    || crossings == 0 || !isfinite(E))
		return DPS_EPARAM;
	if ((double)n * (double)crossings * POINCARE_NCOLS > (double)DPS_TABLE_MAX_CELLS)
		return DPS_ENOMEM;
	double *phi0 = calloc(n, sizeof *phi0);
	if (!phi0)
		return DPS_ENOMEM;
	/* every phi0 first: one that Eq. (8) cannot give is skipped, all of
	 * them or a bad E fail before any work */
	size_t started = 0;
	for (size_t i = 0; i < n; i++) {
		dps_status st = dps_phi0_from_energy(r, E, psi0[i], &phi0[i]);
		if (st == DPS_OK && fabs(psi0[i]) > DPS_ANGLE_MAX)
			st = DPS_EPARAM;
		if (st == DPS_ENOPHI0)
			phi0[i] = NAN;
		else if (st != DPS_OK) {
			dps_note_add(ctl, "orbit %zu: psi0 = %.8g: %s", i + 1, psi0[i], dps_status_string(st));
			free(phi0);
			return st;
		} else
			started++;
	}
	if (started == 0) {
		dps_note_add(ctl, "no phi0 gives E = %.8g at rest with any of the %zu psi0 (Eq. 8)", E, n);
		free(phi0);
		return DPS_ENOPHI0;
	}
	dps_linear lm;
	dps_linear_modes(r, &lm);
	poincare_job j = {.spec = {.r = r, .tol = tol, .kind = dps_integrator_of(ctl)}, .E = E,
	                  .psi0 = psi0, .phi0 = phi0, .crossings = crossings, .wrap = wrap};
	j.tmax = (double)crossings * POINCARE_PERIODS_PER_POINT * 2.0 * DPS_PI / lm.omega[0];
	const dps_rows_job job = {.n = n, .ncols = POINCARE_NCOLS, .names = poincare_cols,
	                          .ninfo = POINCARE_NINFO, .worker_new = dps_integ_worker_new,
	                          .worker_free = dps_integ_worker_free, .item = poincare_orbit,
	                          .steps = crossings};
	/* the orbits up to the first that failed (its points kept), in order */
	dps_table *t;
	double *info;
	size_t fail;
	dps_status st = dps_parallel_rows(&job, &j, ctl, &t, &info, &fail);
	if (st == DPS_OK)
		poincare_note(&j, n, info, ctl);
	free(info);
	free(phi0);
	if (st != DPS_OK && st != DPS_EINTERRUPTED && st != DPS_EINTEGRATOR) {
		dps_table_free(t);
		return st;
	}
	*out = t;
	return st;
}
