/* atlas.c: the atlas over the rods (atlas.h): each (mu, lambda, mode) cell
 * an item of the parallel map (parallel.h), its family followed by the
 * follower of nnmcont and nnmfolds (family.h) and summed up in one row. */
#include <math.h>

#include "core/atlas.h"
#include "core/control.h"
#include "core/family.h"
#include "core/integrate.h"
#include "core/lyapunov.h"
#include "core/parallel.h"

const char *const dps_atlas_columns[DPS_ATLAS_NCOLS] = {
	"mu", "lambda", "mode", "omega1", "omega2", "rho", "b", "end", "k", "A1_end", "E_end",
	"A1_fold", "E_fold", "A1_stab", "E_stab", "mult", "err", "p", "q", "chaos"};

const char *dps_atlas_end_string(dps_atlas_end e)
{
	static const char *const s[DPS_ATLAS_NEND] = {
		[DPS_ATLAS_FAILED_START] = "failed: Newton found no orbit at the linear mode",
		[DPS_ATLAS_SEPARATRIX] = "separatrix energy",
		[DPS_ATLAS_PERIOD] = "period blow-up",
		[DPS_ATLAS_RESONANCE] = "internal resonance",
		[DPS_ATLAS_AMPLITUDE] = "amplitude pi",
		[DPS_ATLAS_LOST] = "lost (step too small)",
		[DPS_ATLAS_STEPS] = "step limit",
		[DPS_ATLAS_FAILED_INTEGRATOR] = "failed: the integrator failed",
	};
	return (int)e >= 0 && e < DPS_ATLAS_NEND ? s[e] : "unknown";
}

static dps_atlas_end end_of(dps_fam_end why)
{
	switch (why) {
	case DPS_FAM_ENERGY: return DPS_ATLAS_SEPARATRIX;
	case DPS_FAM_PERIOD: return DPS_ATLAS_PERIOD;
	case DPS_FAM_HARMONIC: return DPS_ATLAS_RESONANCE;
	case DPS_FAM_AMPLITUDE: return DPS_ATLAS_AMPLITUDE;
	case DPS_FAM_STEP: return DPS_ATLAS_LOST;
	default: return DPS_ATLAS_STEPS;   /* DPS_FAM_LIMIT: FOLD_A1 and DONE are shooting's */
	}
}

int dps_resonance_near(double rho, double restol, int *p, int *q)
{
	if (!(rho > 0) || !(restol >= 0))
		return 0;
	for (int order = 2; order <= DPS_RESONANCE_ORDER; order++) {
		int best = 0;
		double dist = INFINITY;
		for (int b = 1; b < order; b++) {
			const double d = fabs((double)(order - b) / b - rho);
			/* b grows, so p = order - b falls: a tie keeps the smaller p */
			if (d <= restol * rho && d <= dist) {
				best = b;
				dist = d;
			}
		}
		if (best) {
			*p = order - best;
			*q = best;
			return 1;
		}
	}
	return 0;
}

/* The chaotic share of the cell's seeds (dps_atlas_opts), from the
 * Lyapunov map of its rods on this worker's thread; its RHS evaluations
 * into wctl.  DPS_OK with *share nan when there is nothing to count or
 * the map fails; only an interruption or memory is passed on. */
static dps_status chaos_share(const dps_rods *r, const dps_atlas_opts *o, const dps_tol *tol,
                              dps_control *wctl, double *share)
{
	*share = NAN;
	if (o->nchaos_E == 0)
		return DPS_OK;
	dps_control lctl = {.interrupt = wctl->interrupt, .integrator = wctl->integrator, .threads = 1};
	dps_table *t = NULL;
	dps_status st = dps_lyapunov(r, o->chaos_E, o->nchaos_E, o->chaos_psi0, o->nchaos_psi0, o->chaos_tend, tol,
	                             &lctl, &t);
	wctl->rhs_evals += lctl.rhs_evals;
	if (st == DPS_OK) {
		size_t seeds = 0, above = 0;
		for (size_t i = 0; i < t->nrows; i++) {
			const double lam = dps_table_get(t, i, 3);
			seeds += !isnan(lam);
			above += lam > o->chaos_min;
		}
		if (seeds)
			*share = (double)above / (double)seeds;
	}
	dps_table_free(t);
	return st == DPS_EINTERRUPTED || st == DPS_ENOMEM ? st : DPS_OK;
}

typedef struct {
	const dps_atlas_cell *cells;
	const dps_atlas_opts *o;
	const dps_tol *tol;
} atlas_job;

/* The first event of the kinds [lo, hi] along the family: its row, or -1. */
static long first_event(const dps_table *ev, int lo, int hi)
{
	for (size_t i = 0; i < ev->nrows; i++) {
		const double k = dps_table_get(ev, i, DPS_CONT_EV_KIND);
		if (k >= lo && k <= hi)
			return (long)i;
	}
	return -1;
}

/* The family's summary into row (mu .. b already there). */
static void atlas_summary(const dps_table *ev, const dps_fam_result *end, const dps_control *wctl,
                          double row[DPS_ATLAS_NCOLS])
{
	row[DPS_ATLAS_END] = end_of(end->why);
	row[DPS_ATLAS_K] = end->why == DPS_FAM_HARMONIC ? end->harmonic : NAN;
	row[DPS_ATLAS_A1_END] = end->x[0];
	row[DPS_ATLAS_E_END] = end->E;
	double err = fmax(end->err, wctl->row_err);
	const long f = first_event(ev, DPS_CONT_EV_FOLD_A1, DPS_CONT_EV_FOLD_A1);
	if (f >= 0) {
		row[DPS_ATLAS_A1_FOLD] = dps_table_get(ev, (size_t)f, DPS_CONT_EV_A1);
		row[DPS_ATLAS_E_FOLD] = dps_table_get(ev, (size_t)f, DPS_CONT_EV_E);
		err = fmax(err, dps_table_get(ev, (size_t)f, DPS_CONT_EV_ERR));
	}
	const long s = first_event(ev, DPS_CONT_EV_UNSTABLE_PLUS, DPS_CONT_EV_STABLE_MINUS);
	if (s >= 0) {
		const double k = dps_table_get(ev, (size_t)s, DPS_CONT_EV_KIND);
		row[DPS_ATLAS_A1_STAB] = dps_table_get(ev, (size_t)s, DPS_CONT_EV_A1);
		row[DPS_ATLAS_E_STAB] = dps_table_get(ev, (size_t)s, DPS_CONT_EV_E);
		row[DPS_ATLAS_MULT] = k == DPS_CONT_EV_UNSTABLE_PLUS || k == DPS_CONT_EV_STABLE_PLUS ? 1.0 : -1.0;
		err = fmax(err, dps_table_get(ev, (size_t)s, DPS_CONT_EV_ERR));
	}
	row[DPS_ATLAS_ERR] = err;
}

/* Cell i: its row, whatever became of its family; a failure of the cell
 * (no start, the integrator) is its end code, and only an interruption or
 * memory stops the atlas. */
static dps_status atlas_cell(const void *ud, void *state, size_t i, dps_table *rows, double *info,
                             dps_control *wctl)
{
	const atlas_job *j = ud;
	const dps_atlas_cell *cell = &j->cells[i];
	const dps_rods r = {cell->mu, cell->lambda};
	(void)state;
	(void)info;
	double row[DPS_ATLAS_NCOLS];
	for (int k = 0; k < DPS_ATLAS_NCOLS; k++)
		row[k] = NAN;
	dps_linear lm;
	dps_linear_modes(&r, &lm);
	row[DPS_ATLAS_MU] = cell->mu;
	row[DPS_ATLAS_LAMBDA] = cell->lambda;
	row[DPS_ATLAS_MODE] = cell->mode;
	row[DPS_ATLAS_OMEGA1] = lm.omega[0];
	row[DPS_ATLAS_OMEGA2] = lm.omega[1];
	row[DPS_ATLAS_RHO] = lm.omega[1] / lm.omega[0];
	row[DPS_ATLAS_B] = lm.ratio[cell->mode - 1];
	int p, q;
	if (dps_resonance_near(row[DPS_ATLAS_RHO], j->o->restol, &p, &q)) {
		row[DPS_ATLAS_P] = p;
		row[DPS_ATLAS_Q] = q;
	}
	const dps_cont_opts co = {.mode = cell->mode, .by = DPS_CONT_STEPS, .Eend = NAN, .ds = j->o->ds,
	                          .maxsteps = j->o->maxsteps};
	dps_table *t = NULL, *ev = NULL;
	dps_fam_result end;
	dps_status st = dps_family_follow(&r, &co, 0, j->tol, wctl, &t, &ev, &end);
	if (st == DPS_OK)
		atlas_summary(ev, &end, wctl, row);
	else if (st == DPS_ESOLVER || st == DPS_EINTEGRATOR)
		row[DPS_ATLAS_END] = st == DPS_ESOLVER ? DPS_ATLAS_FAILED_START : DPS_ATLAS_FAILED_INTEGRATOR;
	dps_table_free(t);
	dps_table_free(ev);
	if (st == DPS_ESOLVER || st == DPS_EINTEGRATOR)
		st = DPS_OK;
	if (st == DPS_OK)
		st = chaos_share(&r, j->o, j->tol, wctl, &row[DPS_ATLAS_CHAOS]);
	if (st == DPS_OK && dps_table_add_row(rows, row) != 0)
		st = DPS_ENOMEM;
	return st;
}

/* parallel.h's done, for row_done: an item's one row. */
static int atlas_done(void *ud, size_t i, const double *rows, size_t nrows)
{
	const dps_atlas_opts *o = ud;
	return nrows == 1 ? o->row_done(o->ud, i, rows) : 0;
}

dps_status dps_atlas(const dps_atlas_cell *cells, size_t n, const dps_atlas_opts *o, const dps_tol *tol,
                     dps_control *ctl, dps_table **out)
{
	*out = NULL;
	dps_control_begin(ctl);
	if (n == 0 || dps_tol_check(tol) != DPS_OK || !(o->ds > 0 && o->ds <= DPS_CONT_DS_MAX)
	    || o->maxsteps == 0 || !(o->restol >= 0)
	    || (o->nchaos_E && (!o->nchaos_psi0 || !(o->chaos_tend > 0) || !isfinite(o->chaos_tend))))
		return DPS_EPARAM;
	for (size_t i = 0; i < n; i++) {
		const dps_rods r = {cells[i].mu, cells[i].lambda};
		if (dps_rods_check(&r) != DPS_OK || (cells[i].mode != 1 && cells[i].mode != 2))
			return DPS_EPARAM;
	}
	if ((double)n * DPS_ATLAS_NCOLS > (double)DPS_TABLE_MAX_CELLS)
		return DPS_ENOMEM;
	const atlas_job j = {.cells = cells, .o = o, .tol = tol};
	dps_atlas_opts told = *o;   /* the done hook's own (mutable) copy */
	/* cells, not items of rows: a cell's row is told as soon as it is done */
	const dps_rows_job job = {.n = n, .ncols = DPS_ATLAS_NCOLS, .names = dps_atlas_columns,
	                          .item = atlas_cell, .done = o->row_done ? atlas_done : NULL,
	                          .done_ud = &told};
	size_t fail;
	return dps_parallel_rows(&job, &j, ctl, out, NULL, &fail);
}
