/* cmd_atlas.c: the atlas over (mu, lambda) (core/atlas.h): the grid and
 * its checks, the checkpoint (checkpoint.h) read, skipped and appended
 * to, the final table in grid order, the warnings naming failed cells. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config.h"
#include "core/atlas.h"
#include "core/continuation.h"
#include "core/procs.h"
#include "lang/cmd_shared.h"
#include "lang/checkpoint.h"
#include "lang/interp.h"

/* Most cells of one atlas (41 x 41 x 2 is 3362): the table stays far
 * below DPS_TABLE_MAX_CELLS, a grid this large runs for days. */
#define ATLAS_CELLS_MAX 100000
/* Cells a warning names before "and N more". */
#define ATLAS_NAMED 3
/* The chaos column's seeds when chaos_psi0 is not given: 0.25, 0.5 .. 3. */
#define ATLAS_CHAOS_SEEDS 12

enum { A_MU, A_LAMBDA, A_MODE, A_CHECKPOINT, A_DS, A_MAXSTEPS, A_RESTOL, A_CHAOS, A_CHAOS_PSI0, A_CHAOS_TEND,
       A_CHAOS_MIN };

/* List argument i as rods: each in [DPS_RODS_MIN, DPS_RODS_MAX], none
 * twice (a cell is named by its values).  The array, or NULL after an error. */
static double *rods_list(dps_call *c, int i, size_t *n)
{
	const char *name = c->b->params[i].name;
	double *x = analysis_doubles(c, i, n);
	if (x && *n == 0) {
		call_error(c, i, "%s needs at least one value", name);
		free(x);
		return NULL;
	}
	for (size_t k = 0; x && k < *n; k++) {
		if (!(x[k] >= DPS_RODS_MIN && x[k] <= DPS_RODS_MAX)) {
			call_error(c, i, "%s = %g (element %zu) is outside the supported range [%g, %g], where the model is "
			           "verified", name, x[k], k + 1, DPS_RODS_MIN, DPS_RODS_MAX);
			free(x);
			return NULL;
		}
		for (size_t j = 0; j < k; j++)
			if (x[j] == x[k]) {
				call_error(c, i, "%s has %g twice (elements %zu and %zu)", name, x[k], j + 1, k + 1);
				free(x);
				return NULL;
			}
	}
	return x;
}

/* The modes: both when not given, else 1 and 2 at most once each. */
static int modes_of(dps_call *c, int modes[2], size_t *n)
{
	if (!c->given[A_MODE]) {
		modes[0] = 1, modes[1] = 2, *n = 2;
		return 0;
	}
	const dps_list *l = call_list(c, A_MODE);
	if (l->n == 0 || l->n > 2)
		return call_error(c, A_MODE, "mode must be 1, 2 or [1, 2] (it has %zu values)", l->n);
	for (size_t k = 0; k < l->n; k++) {
		const double m = l->v[k].num;
		if (m != 1 && m != 2)
			return call_error(c, A_MODE, "mode must be 1 or 2 (it is %g)", m);
		modes[k] = (int)m;
	}
	if (l->n == 2 && modes[0] == modes[1])
		return call_error(c, A_MODE, "mode has %d twice", modes[0]);
	*n = l->n;
	return 0;
}

/* Everything a cell's row depends on, hashed: the grid in order, the
 * follower's, the resonances' and the chaos column's options, the
 * tolerances, the integrator and the version (a new dps may compute
 * otherwise).  Not the threads: they change nothing. */
static uint64_t atlas_key(const double *mu, size_t nmu, const double *lam, size_t nlam,
                          const int *modes, size_t nmodes, const dps_atlas_opts *o, const dps_tol *tol,
                          int integrator)
{
	const double ds = o->ds;
	const size_t maxsteps = o->maxsteps;
	uint64_t h = dps_hash(DPS_HASH_START, "atlas " PACKAGE_VERSION, sizeof "atlas " PACKAGE_VERSION);
	const double sizes[3] = {(double)nmu, (double)nlam, (double)nmodes};
	const double opts[5] = {ds, (double)maxsteps, tol->rtol, tol->atol, integrator};
	h = dps_hash(h, sizes, sizeof sizes);
	h = dps_hash(h, mu, nmu * sizeof *mu);
	h = dps_hash(h, lam, nlam * sizeof *lam);
	h = dps_hash(h, modes, nmodes * sizeof *modes);
	h = dps_hash(h, opts, sizeof opts);
	const double chaos[5] = {o->restol, (double)o->nchaos_E, (double)o->nchaos_psi0, o->chaos_tend, o->chaos_min};
	h = dps_hash(h, chaos, sizeof chaos);
	h = dps_hash(h, o->chaos_E, o->nchaos_E * sizeof *o->chaos_E);
	return dps_hash(h, o->chaos_psi0, o->nchaos_psi0 * sizeof *o->chaos_psi0);
}

/* The chaos column's arguments into o (chaos_E, chaos_psi0 malloc'd,
 * NULL without chaos=).  0, or -1 after a located error. */
static int chaos_args(dps_call *c, dps_atlas_opts *o)
{
	o->restol = call_num(c, A_RESTOL);
	if (!(o->restol >= 0 && o->restol < 1))
		return call_error(c, A_RESTOL, "restol must be in [0, 1) (it is %g)", o->restol);
	o->chaos_tend = call_num(c, A_CHAOS_TEND);
	o->chaos_min = call_num(c, A_CHAOS_MIN);
	if (!c->given[A_CHAOS])
		return 0;
	if (!(o->chaos_tend > 0))   /* numbers are finite (call.c) */
		return call_error(c, A_CHAOS_TEND, "chaos_tend must be > 0 (it is %g)", o->chaos_tend);
	/* an empty list is refused before (call.c) */
	if (!(o->chaos_E = analysis_doubles(c, A_CHAOS, &o->nchaos_E)))
		return -1;
	if (!c->given[A_CHAOS_PSI0]) {
		double *psi0 = malloc(ATLAS_CHAOS_SEEDS * sizeof *psi0);
		if (!psi0)
			return call_error(c, -1, "out of memory");
		for (size_t k = 0; k < ATLAS_CHAOS_SEEDS; k++)
			psi0[k] = 0.25 * (double)(k + 1);
		o->chaos_psi0 = psi0;
		o->nchaos_psi0 = ATLAS_CHAOS_SEEDS;
	} else if (analysis_angles(c, A_CHAOS_PSI0)
	           || !(o->chaos_psi0 = analysis_doubles(c, A_CHAOS_PSI0, &o->nchaos_psi0))) {
		return -1;
	}
	if ((double)o->nchaos_E * (double)o->nchaos_psi0 * o->chaos_tend > ANALYSIS_LYAP_WORK_MAX)
		return call_error(c, A_CHAOS_TEND, "%zu x %zu orbits a cell to chaos_tend = %g is more than the limit "
		                  "of %.0f time units", o->nchaos_E, o->nchaos_psi0, o->chaos_tend, ANALYSIS_LYAP_WORK_MAX);
	return 0;
}

/* The index of x in v[0..n), or n. */
static size_t index_of(const double *v, size_t n, double x)
{
	size_t k = 0;
	while (k < n && v[k] != x)
		k++;
	return k;
}

/* Each row into the checkpoint as its cell is done. */
static int log_row(void *ud, size_t cell, const double row[DPS_ATLAS_NCOLS])
{
	(void)cell;
	return dps_checkpoint_append(ud, row);
}

/* The cells whose rows the checkpoint has: at[cell] its row, SIZE_MAX for
 * the others.  0, or -1 after an error naming the first row that is no
 * cell of this grid, or a cell twice. */
static int match_rows(dps_call *c, const dps_table *done, const double *mu, size_t nmu, const double *lam,
                      size_t nlam, const int *modes, size_t nmodes, size_t *at)
{
	const char *path = call_str(c, A_CHECKPOINT);
	for (size_t i = 0; i < done->nrows; i++) {
		const double m = dps_table_get(done, i, DPS_ATLAS_MU), l = dps_table_get(done, i, DPS_ATLAS_LAMBDA),
		             md = dps_table_get(done, i, DPS_ATLAS_MODE);
		const size_t a = index_of(mu, nmu, m), b = index_of(lam, nlam, l);
		const size_t k = nmodes == 2 ? (size_t)(md == 2) : 0;
		if (a == nmu || b == nlam || md != modes[k])
			return call_error(c, A_CHECKPOINT, "the checkpoint '%s' has a row (line %zu) for mu = %g, lambda = "
			                  "%g, mode %g, which is no cell of this atlas", path, i + 3, m, l, md);
		const size_t cell = (a * nlam + b) * nmodes + k;
		if (at[cell] != SIZE_MAX)
			return call_error(c, A_CHECKPOINT, "the checkpoint '%s' has two rows (lines %zu and %zu) for mu = "
			                  "%g, lambda = %g, mode %g", path, at[cell] + 3, i + 3, m, l, md);
		at[cell] = i;
	}
	return 0;
}

/* The warnings: the cells that failed, named with their reason, and the
 * cells whose events are located to fewer digits than printed. */
static int atlas_warnings(dps_call *c, const dps_table *t, int chaos)
{
	char names[512];
	size_t failed = 0, vague = 0, k = 0, no_chaos = 0;
	double worst = 0;
	names[0] = '\0';
	for (size_t i = 0; i < t->nrows; i++) {
		const double *row = t->data + i * t->ncols;
		no_chaos += isnan(row[DPS_ATLAS_CHAOS]);
		const int end = (int)row[DPS_ATLAS_END];
		if (end == DPS_ATLAS_FAILED_START || end == DPS_ATLAS_FAILED_INTEGRATOR) {
			if (failed++ < ATLAS_NAMED && k < sizeof names)
				k += (size_t)snprintf(names + k, sizeof names - k, "%smu = %g, lambda = %g, mode %d (%s)",
				                      failed > 1 ? "; " : "", row[DPS_ATLAS_MU], row[DPS_ATLAS_LAMBDA],
				                      (int)row[DPS_ATLAS_MODE], dps_atlas_end_string((dps_atlas_end)end));
		} else if (row[DPS_ATLAS_ERR] > DPS_CONT_EVENT_ERR) {
			vague++;
			worst = fmax(worst, row[DPS_ATLAS_ERR]);
		}
	}
	if (failed && call_warn(c, -1, "%zu of %zu cells failed (end 0 or 7, nan where they have nothing): %s%s",
	                        failed, t->nrows, names, failed > ATLAS_NAMED ? "; ..." : ""))
		return -1;
	if (vague && call_warn(c, -1, "%zu of %zu cells have events located to ~%.0e only (see their err)", vague,
	                       t->nrows, worst))
		return -1;
	/* as lyapunov: a column of nothing but nan is not a result (no seed
	 * at rest has any of those energies, Eq. 8) */
	if (chaos && t->nrows && no_chaos == t->nrows
	    && call_warn(c, A_CHAOS, "chaos is nan in every cell: no seed at rest (Eq. 8) has any of those E at "
	                             "any chaos_psi0 in any cell's rods"))
		return -1;
	return 0;
}

/* The table of every cell in grid order: the checkpoint's rows (at[])
 * and the new ones (in the order of todo). */
static dps_table *atlas_merge(const dps_table *done, const size_t *at, const dps_table *fresh, size_t n)
{
	dps_table *t = dps_table_new(DPS_ATLAS_NCOLS, dps_atlas_columns);
	size_t next = 0;
	for (size_t cell = 0; t && cell < n; cell++) {
		const double *row = at[cell] != SIZE_MAX ? done->data + at[cell] * done->ncols
		                                         : fresh->data + next++ * fresh->ncols;
		if (dps_table_add_row(t, row)) {
			dps_table_free(t);
			return NULL;
		}
	}
	return t;
}

static int cmd_atlas(dps_call *c, value *out)
{
	dps_tol tol;
	dps_atlas_opts o = {0};
	int modes[2];
	size_t nmu = 0, nlam = 0, nmodes = 0;
	if (analysis_tol(c, &tol) || modes_of(c, modes, &nmodes) || analysis_cont_steps(c, A_DS, &o.ds, &o.maxsteps))
		return -1;
	if (chaos_args(c, &o)) {
		free((double *)o.chaos_E);
		free((double *)o.chaos_psi0);
		return -1;
	}
	double *mu = rods_list(c, A_MU, &nmu), *lam = mu ? rods_list(c, A_LAMBDA, &nlam) : NULL;
	if (!lam) {
		free(mu);
		free((double *)o.chaos_E);
		free((double *)o.chaos_psi0);
		return -1;
	}
	const double n = (double)nmu * (double)nlam * (double)nmodes;
	int rc = -1;
	dps_atlas_cell *cells = NULL;
	size_t *at = NULL, *todo = NULL;
	dps_table *done = NULL, *fresh = NULL;
	dps_checkpoint *cp = NULL;
	char why[256];
	dps_control ctl;
	analysis_control(c, &ctl);
	if (n > ATLAS_CELLS_MAX) {
		call_error(c, -1, "%zu x %zu x %zu cells are more than the limit of %d", nmu, nlam, nmodes,
		           ATLAS_CELLS_MAX);
		goto done;
	}
	cells = malloc((size_t)n * sizeof *cells);
	at = malloc((size_t)n * sizeof *at);
	todo = malloc((size_t)n * sizeof *todo);
	if (!cells || !at || !todo) {
		call_error(c, -1, "out of memory");
		goto done;
	}
	for (size_t cell = 0; cell < (size_t)n; cell++) {
		cells[cell] = (dps_atlas_cell){mu[cell / nmodes / nlam], lam[cell / nmodes % nlam], modes[cell % nmodes]};
		at[cell] = SIZE_MAX;
	}
	const char *path = call_str(c, A_CHECKPOINT);
	if (path[0]) {
		char what[160];
		snprintf(what, sizeof what, "atlas of %zu cells, mu %zu values in [%g, %g], lambda %zu in [%g, %g], mode %s",
		         (size_t)n, nmu, mu[0], mu[nmu - 1], nlam, lam[0], lam[nlam - 1],
		         nmodes == 2 ? "1 and 2" : modes[0] == 1 ? "1" : "2");
		const uint64_t key = atlas_key(mu, nmu, lam, nlam, modes, nmodes, &o, &tol, ctl.integrator);
		/* of several processes, rank 0 alone has the file (core/procs.h),
		 * and every rank its rows */
		snprintf(why, sizeof why, "process 0 could not open it");
		const int bad = dps_procs_rank() == 0
		                && dps_checkpoint_open(path, key, what, DPS_ATLAS_NCOLS, dps_atlas_columns, &done, &cp,
		                                       why, sizeof why);
		if (dps_procs_share_table(&done, DPS_ATLAS_NCOLS, dps_atlas_columns) != 0) {
			call_error(c, -1, "out of memory");
			goto done;
		}
		if (bad || !done) {
			call_error(c, A_CHECKPOINT, "cannot use the checkpoint '%s': %s", path, why);
			goto done;
		}
		if (match_rows(c, done, mu, nmu, lam, nlam, modes, nmodes, at))
			goto done;
	}
	/* the cells to compute, each charged as nnmfolds is */
	size_t ntodo = 0;
	double tau = 0;
	const double chaos_tau = 2.0 * (double)o.nchaos_E * (double)o.nchaos_psi0 * o.chaos_tend;   /* as lyapunov */
	for (size_t cell = 0; cell < (size_t)n; cell++)
		if (at[cell] == SIZE_MAX) {
			cells[ntodo] = cells[cell];
			todo[ntodo++] = cell;
			tau += 10.0 * (double)o.maxsteps * dps_tau_max(&(dps_rods){cells[cell].mu, cells[cell].lambda})
			       + chaos_tau;
		}
	if (analysis_work(c, tau, (5.0 * (double)o.maxsteps + DPS_ATLAS_NCOLS) * (double)ntodo))
		goto done;
	if (cp) {
		o.row_done = log_row;
		o.ud = cp;
	}
	dps_status st = DPS_OK;
	if (ntodo > 0)
		st = dps_atlas(cells, ntodo, &o, &tol, &ctl, &fresh);
	else
		fresh = dps_table_new(DPS_ATLAS_NCOLS, dps_atlas_columns);
	if (dps_checkpoint_close(cp, why, sizeof why)) {
		cp = NULL;
		call_error(c, A_CHECKPOINT, "cannot append to the checkpoint '%s': %s", path, why);
		goto done;
	}
	cp = NULL;
	if (st != DPS_OK || !fresh) {
		analysis_status_error(c, -1, fresh ? st : DPS_ENOMEM, &ctl);
		goto done;
	}
	dps_table *t = atlas_merge(done, at, fresh, (size_t)n);
	if (!t) {
		call_error(c, -1, "out of memory");
		goto done;
	}
	if (atlas_warnings(c, t, o.nchaos_E > 0)) {
		dps_table_free(t);
		goto done;
	}
	rc = analysis_result(c, t, out);
done:
	if (cp)
		dps_checkpoint_close(cp, why, sizeof why);   /* the error said is the first */
	free(mu);
	free(lam);
	free((double *)o.chaos_E);
	free((double *)o.chaos_psi0);
	free(cells);
	free(at);
	free(todo);
	dps_table_free(done);
	dps_table_free(fresh);
	return rc;
}

static const dps_param p_atlas[] = {
	[A_MU] = {.name = "mu", .type = P_NUMLIST, .help = "m2/m1 of the cells, each in [0.001, 1000], none twice"},
	[A_LAMBDA] = {.name = "lambda", .type = P_NUMLIST,
	              .help = "l2/l1 of the cells, each in [0.001, 1000], none twice"},
	[A_MODE] = {.name = "mode", .type = P_NUMLIST, .def = "both", .help = "1, 2 or [1, 2]: the families"},
	[A_CHECKPOINT] = {.name = "checkpoint", .type = P_STR, .def = "",
	                  .help = "a file the rows are appended to as cells finish; a rerun skips them"},
	[A_DS] = {.name = "ds", .type = P_NUM, .def = "0.02", .help = "first arclength step, at most 0.1"},
	[A_MAXSTEPS] = {.name = "maxsteps", .type = P_INT, .def = "2000",
	                .help = "bound on the continuation steps of each family"},
	[A_RESTOL] = {.name = "restol", .type = P_NUM, .def = "0.02",
	              .help = "p:q is near rho when |p/q - rho| <= restol rho; in [0, 1)"},
	[A_CHAOS] = {.name = "chaos", .type = P_NUMLIST, .def = "none",
	             .help = "energies of the chaos column's seeds (Eq. 8); none: chaos is nan"},
	[A_CHAOS_PSI0] = {.name = "chaos_psi0", .type = P_NUMLIST, .def = "0.25:0.25:3",
	                  .help = "psi(0) of the seeds, rad, |psi0| <= 1000, at rest"},
	[A_CHAOS_TEND] = {.name = "chaos_tend", .type = P_NUM, .def = "100",
	                  .help = "time of each seed's orbit, as lyapunov's tend"},
	[A_CHAOS_MIN] = {.name = "chaos_min", .type = P_NUM, .def = "0.05",
	                 .help = "a seed is chaotic when its lambda_max is above this"},
};

const dps_builtin dps_atlas_commands[] = {
	{.name = "atlas", .is_command = 1, DPS_PARAMS(p_atlas), .fn = cmd_atlas,
	 .summary = "how the NNM families end and lose stability over a grid of (mu, lambda)",
	 .columns = "mu lambda mode omega1 omega2 rho b end k A1_end E_end A1_fold E_fold A1_stab E_stab mult err p q "
	            "chaos",
	 .equations = "Eqs. (11)-(12), (15)-(16)",
	 .help = "For each cell (mu outer, then lambda, then mode) one row: omega1, omega2 of Eq. (15), "
	         "rho = omega2/omega1, b = A2/A1 of the mode (Eq. 16); the family followed as by nnmcont and "
	         "nnmfolds (the same follower, ds and maxsteps, to the lower separatrix energy min(Esep, Es)) "
	         "ends at (A1_end, E_end) for the reason `end`: 1 the separatrix energy, 2 a period blow-up "
	         "(over 20 linear periods), 3 an internal resonance (phi or psi mostly in overtone k), 4 an "
	         "amplitude near pi, 5 lost (no step converges), 6 the step limit, and for a cell that fails 0 "
	         "(Newton found no orbit at the linear mode) or 7 (the integrator failed), nan where it has "
	         "nothing; (A1_fold, E_fold) is the family's first fold in A1 (where nnm ends), (A1_stab, "
	         "E_stab) the first change of its Floquet stability, mult = +1 or -1 the multiplier the "
	         "non-trivial pair passes (nnmfolds kinds 4-7), nan when there is none; err the largest "
	         "err of those events and of the family's rows, and a warning names cells where it is over "
	         "1e-9, and the cells that failed.  p:q is the lowest-order resonance near the linear ratio "
	         "rho: of p, q >= 1 with p + q <= 10 and |p/q - rho| <= restol rho, the smallest p + q (of "
	         "two, the nearer; nan nan when none).  With chaos=[E1, E2, ...], chaos is the share of the "
	         "seeds at rest at (E, psi0), each E and each chaos_psi0, that have a phi0 (Eq. 8) and whose "
	         "largest Lyapunov exponent (as lyapunov, with tend = chaos_tend) is above chaos_min (nan when "
	         "none has a phi0); without, nan.  The cells spread over threads (DPS_THREADS), or over the "
	         "processes of an MPI run (mpirun, with a dps built --with-mpi); the table does not depend "
	         "on how many.  checkpoint=\"file\" appends each cell's row to the file as it "
	         "finishes (every number to 17 digits; a killed run loses none, and the file is flushed to the "
	         "disk at least once a second); run again with the same arguments "
	         "(and tolerances), the atlas computes only the cells the file lacks and gives the same table.  "
	         "The file's first line holds a key of the arguments and each row ends with a check of its "
	         "numbers: a checkpoint of other arguments, a row changed by hand, or a file that is not one, "
	         "is refused, never overwritten.  At most 100000 cells.",
	 .example = "atlas mu=[0.5, 2] lambda=1 mode=1"},
	{0},
};
