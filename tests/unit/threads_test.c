/* threads_test.c: poincare, fscan and lyapunov spread their orbits,
 * points and cells over threads (dps_control.threads, the one parallel map
 * of core/parallel.h) with results bit for bit those of one thread, with
 * either integrator; progress still ends at its total, for poincare
 * crossing by crossing; so does the atlas, whose rows are told as its
 * cells finish (the parallel map's done). */
#include <math.h>
#include <string.h>

#include "core/atlas.h"
#include "core/lyapunov.h"
#include "check.h"

static int same(const dps_table *a, const dps_table *b)
{
	return a && b && a->nrows == b->nrows && a->ncols == b->ncols
	       && memcmp(a->data, b->data, a->nrows * a->ncols * sizeof(double)) == 0;
}

/* The atlas's row_done: which cells were told, and (stop) ask to stop
 * at the first. */
typedef struct {
	int seen[8];
	size_t calls;
	int stop;
} cells_told;

static int tell_row(void *ud, size_t cell, const double row[DPS_ATLAS_NCOLS])
{
	cells_told *t = ud;
	(void)row;
	t->seen[cell]++;
	t->calls++;
	return t->stop;
}

/* last: the done and total of the last call, the calls, and 1 once done
 * went down */
static void count_progress(void *ud, size_t done, size_t total)
{
	size_t *last = ud;
	if (done < last[0])
		last[3] = 1;
	last[0] = done;
	last[1] = total;
	last[2]++;
}

int main(void)
{
	const dps_tol tol = {DPS_RTOL_DEFAULT, DPS_ATOL_DEFAULT};
	const dps_rods eq = {1, 1};
	const double psi0[] = {-0.9, -0.5, -0.1, 0.2, 0.6, 1.0, 1.3};
	const double A2[] = {0.2, 0.3, 0.35, 0.4, 0.42454241, 0.45, 0.5, 0.6, 0.7};
	const char *name[] = {"DOP853", "CVODE"};
	for (int k = 0; k < 2; k++) {
		dps_integrator integ = k ? DPS_INTEGRATOR_CVODE : DPS_INTEGRATOR_DOP853;
		dps_table *t1, *t2, *t3;
		size_t last[4] = {0, 0, 0, 0};
		dps_control c1 = {.integrator = integ, .threads = 1};
		dps_control c2 = {.integrator = integ, .threads = 2, .progress = count_progress, .ud = last};
		dps_control c3 = {.integrator = integ, .threads = 3};
		dps_status s1 = dps_poincare(&eq, -1.0, psi0, 7, 30, 1, &tol, &c1, &t1);
		dps_status s2 = dps_poincare(&eq, -1.0, psi0, 7, 30, 1, &tol, &c2, &t2);
		dps_status s3 = dps_poincare(&eq, -1.0, psi0, 7, 30, 1, &tol, &c3, &t3);
		check(s1 == DPS_OK && s2 == DPS_OK && s3 == DPS_OK && same(t1, t2) && same(t1, t3)
		          && c1.rhs_evals == c2.rhs_evals && last[0] == 7 * 30 && last[1] == 7 * 30
		          && last[2] > 7 && !last[3],
		      "%s: a Poincare section of 7 orbits at E = -1 (chaotic) on 1, 2 and 3 threads: "
		      "the same table bit for bit, the same %ld RHS evaluations; progress by crossings, "
		      "never back, %zu calls ending at 210 of 210 (7 orbits x 30)",
		      name[k], c1.rhs_evals, last[2]);
		dps_table_free(t1);
		dps_table_free(t2);
		dps_table_free(t3);

		s1 = dps_fscan(&eq, 0.3, A2, 9, &tol, &c1, &t1);
		s2 = dps_fscan(&eq, 0.3, A2, 9, &tol, &c2, &t2);
		s3 = dps_fscan(&eq, 0.3, A2, 9, &tol, &c3, &t3);
		check(s1 == DPS_OK && s2 == DPS_OK && s3 == DPS_OK && same(t1, t2) && same(t1, t3),
		      "%s: fscan of 9 points on 1, 2 and 3 threads: the same table bit for bit", name[k]);
		dps_table_free(t1);
		dps_table_free(t2);
		dps_table_free(t3);
	}

	/* lyapunov (CVODE always): a grid of 2 x 4 cells, one without phi0
	 * (psi0 = 2.5 at E = -1.5), regular and chaotic ones */
	const double E[] = {-1.5, -0.9}, lpsi[] = {-0.5, 0.2, 0.6, 2.5};
	{
		dps_table *t1, *t2, *t3;
		size_t last[4] = {0, 0, 0, 0};
		dps_control c1 = {.threads = 1};
		dps_control c2 = {.threads = 2, .progress = count_progress, .ud = last};
		dps_control c3 = {.threads = 3};
		dps_status s1 = dps_lyapunov(&eq, E, 2, lpsi, 4, 30, &tol, &c1, &t1);
		dps_status s2 = dps_lyapunov(&eq, E, 2, lpsi, 4, 30, &tol, &c2, &t2);
		dps_status s3 = dps_lyapunov(&eq, E, 2, lpsi, 4, 30, &tol, &c3, &t3);
		check(s1 == DPS_OK && s2 == DPS_OK && s3 == DPS_OK && same(t1, t2) && same(t1, t3)
		          && t1->nrows == 8 && isnan(dps_table_get(t1, 3, 3)) && !isnan(dps_table_get(t1, 4, 3))
		          && c1.rhs_evals == c2.rhs_evals && c1.rhs_evals == c3.rhs_evals && last[0] == 8
		          && last[1] == 8 && !last[3],
		      "lyapunov of 2 x 4 cells on 1, 2 and 3 threads: the same table bit for bit (the cell "
		      "without phi0 nan in its place), the same %ld RHS evaluations, progress at 8 of 8",
		      c1.rhs_evals);
		dps_table_free(t1);
		dps_table_free(t2);
		dps_table_free(t3);
	}

	/* the atlas: 4 cells of cheap families; each told once as it is done,
	 * the table in cell order whatever the threads; a row_done that says
	 * stop stops it */
	{
		const dps_atlas_cell cells[4] = {{3, 0.3, 1}, {0.1, 0.1, 1}, {3, 0.3, 2}, {1, 1, 1}};
		cells_told k1 = {.stop = 0}, k3 = {.stop = 0}, ks = {.stop = 1};
		const dps_atlas_opts o1 = {.ds = 0.02, .maxsteps = 2000, .row_done = tell_row, .ud = &k1};
		const dps_atlas_opts o3 = {.ds = 0.02, .maxsteps = 2000, .row_done = tell_row, .ud = &k3};
		const dps_atlas_opts os = {.ds = 0.02, .maxsteps = 2000, .row_done = tell_row, .ud = &ks};
		dps_control c1 = {.threads = 1}, c3 = {.threads = 3}, cs = {.threads = 1};
		dps_table *t1, *t3, *ts;
		dps_status s1 = dps_atlas(cells, 4, &o1, &tol, &c1, &t1);
		dps_status s3 = dps_atlas(cells, 4, &o3, &tol, &c3, &t3);
		dps_status ss = dps_atlas(cells, 4, &os, &tol, &cs, &ts);
		int once = k1.calls == 4 && k3.calls == 4;
		for (int i = 0; i < 4; i++)
			once = once && k1.seen[i] == 1 && k3.seen[i] == 1
			       && dps_table_get(t1, (size_t)i, DPS_ATLAS_MU) == cells[i].mu
			       && dps_table_get(t1, (size_t)i, DPS_ATLAS_MODE) == cells[i].mode;
		check(s1 == DPS_OK && s3 == DPS_OK && same(t1, t3) && t1->nrows == 4 && once && c1.rhs_evals == c3.rhs_evals,
		      "atlas of 4 cells on 1 and 3 threads: the same table bit for bit in cell order, each cell's "
		      "row told once, the same %ld RHS evaluations", c1.rhs_evals);
		check(ss == DPS_EINTERRUPTED && ks.calls == 1 && ts && ts->nrows == 1,
		      "a row_done that says stop stops the atlas after its cell (status %d, %zu rows)", ss,
		      ts ? ts->nrows : 0);
		dps_table_free(t1);
		dps_table_free(t3);
		dps_table_free(ts);
	}

	/* a psi0 without phi0 is skipped: the same rows on 1 and 2 threads */
	const double bad[] = {0.1, 0.2, 2.5, 0.3};
	dps_control c2 = {.threads = 2}, c0 = {.threads = 1};
	dps_table *t, *t0;
	dps_status sb = dps_poincare(&eq, -1.9, bad, 4, 5, 1, &tol, &c2, &t);
	dps_status s0 = dps_poincare(&eq, -1.9, bad, 4, 5, 1, &tol, &c0, &t0);
	check(sb == DPS_OK && s0 == DPS_OK && same(t, t0) && t->nrows == 15 && strcmp(c2.note, c0.note) == 0,
	      "a psi0 without phi0 is skipped alike on 1 and 2 threads (15 rows): \"%s\"", c2.note);
	dps_table_free(t);
	dps_table_free(t0);
	/* more threads than orbits */
	const double two[] = {0.1, 0.2};
	dps_control c1 = {.threads = 1};
	c2 = (dps_control){.threads = 8};
	dps_table *u1, *u2;
	dps_status s1 = dps_poincare(&eq, -1.5, two, 2, 5, 1, &tol, &c1, &u1);
	dps_status s2 = dps_poincare(&eq, -1.5, two, 2, 5, 1, &tol, &c2, &u2);
	check(s1 == DPS_OK && s2 == DPS_OK && same(u1, u2),
	      "two orbits with 8 threads asked for: the rows of one thread");
	dps_table_free(u1);
	dps_table_free(u2);
	return check_done();
}
