/* parallel_mpi.h: the MPI backend of the parallel map (parallel.h), for
 * parallel.c alone (built --with-mpi).  Rank 0 hands the items out one at
 * a time as ranks ask (the cells of an atlas differ in cost by 100x) and
 * gathers their rows; its own main thread computes items too, between
 * them a thread of its own serves the other ranks.  Then rank 0's result,
 * in item order, goes to every rank. */
#ifndef DPS_PARALLEL_MPI_H
#define DPS_PARALLEL_MPI_H

#include <stdint.h>

#include "core/parallel.h"

/* Rank 0's side of one map: what it hands out and takes back. */
typedef struct {
	const dps_rows_job *job;
	void *q;
	/* the next item to hand out, job->n when no more (a failure stops it),
	 * DPS_PROCS_LATER when none may be yet (the window of rows that wait
	 * to leave is full: parallel.h's release) */
	size_t (*take)(void *q);
	/* item i done on another rank: its status, its control (t_reached,
	 * note, rhs_evals), its rows and its job->ninfo numbers */
	void (*give)(void *q, size_t i, dps_status st, const dps_control *wctl, const double *rows, size_t nrows,
	             const double *info);
	long evals;   /* out: what the other ranks' worker states spent */
} dps_procs_server;
#define DPS_PROCS_LATER SIZE_MAX

/* On rank 0, in a thread of its own: serves the other ranks until each
 * has been told there is no more and said goodbye; a rank told LATER has
 * its request answered when take hands out again.  The only MPI calls of
 * the process while it runs. */
void dps_procs_serve(dps_procs_server *s);

/* On a rank > 0: asks for items, computes them (one worker state, one
 * thread) and sends them back until rank 0 has no more. */
void dps_procs_work(const dps_rows_job *job, const void *ud, const dps_control *ctl);

/* What the map returns besides its tables. */
typedef struct {
	dps_status st;
	size_t fail;
	double t_reached;
	long evals;
	int has_info;   /* set by dps_procs_share_result */
	char note[256];
} dps_procs_result;

/* Rank 0's result, table and (job->ninfo > 0) numbers, job->ninfo for
 * each of the job's items, to every rank; on the others *t and *info are
 * made (NULL on entry).  0, or -1 when they cannot be (no memory: the
 * caller fails with DPS_ENOMEM). */
int dps_procs_share_result(dps_procs_result *r, dps_table **t, double **info, const dps_rows_job *job);

#endif
