/* mpi_sched.c: the MPI scheduler's own cost per item (make bench in a
 * build --with-mpi; HACKING: where rank 0 becomes the bottleneck).  Run
 * under mpirun -n R [N [FILE]]: N items of one row of an atlas's width,
 * trivial on ranks > 0; on rank 0 each item sleeps 1 ms, so that its main
 * thread computes few and its server thread deals nearly all of them,
 * appending each row to the checkpoint FILE when given (as an atlas with
 * checkpoint= does).  The wall time of the map over the items rank 0
 * dealt bounds from above what it spends on one (with R - 1 ranks asking
 * as fast as they can, on however few cores); the CPU time of its server
 * thread is what it spends, without the time other ranks had its core. */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "core/parallel.h"
#include "core/procs.h"
#include "lang/checkpoint.h"

/* an atlas row's width (its request ~200 bytes) */
#define NCOLS 20

static size_t own;   /* the items rank 0 computed itself */

static dps_status item(const void *ud, void *state, size_t i, dps_table *rows, double *info, dps_control *wctl)
{
	(void)ud, (void)state, (void)info, (void)wctl;
	if (dps_procs_rank() == 0) {
		own++;   /* rank 0 computes on one thread: no race */
		nanosleep(&(struct timespec){0, 1000000}, NULL);
	}
	double row[NCOLS] = {(double)i};
	for (int k = 1; k < NCOLS; k++)
		row[k] = (double)k;
	return dps_table_add_row(rows, row) == 0 ? DPS_OK : DPS_ENOMEM;
}

static double seconds(struct timespec a, struct timespec b)
{
	return (double)(b.tv_sec - a.tv_sec) + 1e-9 * (double)(b.tv_nsec - a.tv_nsec);
}

/* parallel.h's done: the item's row into the checkpoint, as the atlas's */
static int log_row(void *ud, size_t i, const double *rows, size_t nrows)
{
	(void)i;
	return nrows == 1 ? dps_checkpoint_append(ud, rows) : 0;
}

int main(int argc, char **argv)
{
	if (dps_procs_init(&argc, &argv) != 0)
		return 1;
	const size_t n = argc > 1 ? strtoul(argv[1], NULL, 10) : 100000;
	static const char *const names[NCOLS] = {"i", "c1", "c2", "c3", "c4", "c5", "c6", "c7", "c8", "c9", "c10",
	                                         "c11", "c12", "c13", "c14", "c15", "c16", "c17", "c18", "c19"};
	/* a second argument: a checkpoint file rank 0 appends each row to */
	dps_checkpoint *cp = NULL;
	if (argc > 2 && dps_procs_rank() == 0) {
		char why[256];
		dps_table *had = NULL;
		remove(argv[2]);
		if (dps_checkpoint_open(argv[2], 1, "mpi_sched", NCOLS, names, &had, &cp, why, sizeof why) != 0) {
			fprintf(stderr, "mpi_sched: %s: %s\n", argv[2], why);
			dps_procs_abort(1);
		}
		dps_table_free(had);
	}
	const dps_rows_job job = {.n = n, .ncols = NCOLS, .names = names, .item = item, .done = cp ? log_row : NULL,
	                          .done_ud = cp};
	dps_control ctl = {.threads = 1};
	dps_table *t;
	size_t fail;
	struct timespec t0, t1, p0, p1, m0, m1;
	clock_gettime(CLOCK_MONOTONIC, &t0);
	clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &p0);
	clock_gettime(CLOCK_THREAD_CPUTIME_ID, &m0);
	dps_status st = dps_parallel_rows(&job, NULL, &ctl, &t, NULL, &fail);
	clock_gettime(CLOCK_THREAD_CPUTIME_ID, &m1);
	clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &p1);
	clock_gettime(CLOCK_MONOTONIC, &t1);
	char why[256];
	int bad = st != DPS_OK || !t || t->nrows != n || dps_checkpoint_close(cp, why, sizeof why) != 0;
	if (cp)
		remove(argv[2]);
	for (size_t i = 0; !bad && i < n; i++)
		bad = t->data[i * NCOLS] != (double)i || t->data[i * NCOLS + NCOLS - 1] != NCOLS - 1;
	if (dps_procs_rank() == 0) {
		const double wall = seconds(t0, t1);
		/* the CPU time of rank 0's threads but the main one: its server's
		 * (and MPI's own, if any), not counting the time other ranks had
		 * its core */
		const double cpu = seconds(p0, p1) - seconds(m0, m1);
		const size_t dealt = n - own;
		const double s = dealt ? wall / (double)dealt * 1e6 : 0;
		printf("mpi_sched: %zu items on %d ranks%s in %.3f s, %zu dealt by rank 0 (%zu its own): at most %.2f us "
		       "an item dealt%s\n", n, dps_procs_size(), cp ? ", checkpointed" : "", wall, dealt, own, s,
		       bad ? "; THE TABLE IS WRONG" : "");
		printf("mpi_sched: rank 0's server thread used %.3f s of CPU: s = %.2f us an item dealt\n", cpu,
		       dealt ? cpu / (double)dealt * 1e6 : 0);
		const double sc = dealt ? cpu / (double)dealt * 1e6 : 0;
		if (sc > 0)
			printf("mpi_sched: rank 0 keeps up with R ranks while R < c / s: cells of c = 10 ms on up to %.0f "
			       "ranks, of 0.1 s on %.0f\n", 1e4 / sc, 1e5 / sc);
	}
	dps_table_free(t);
	dps_procs_end();
	return bad;
}
