/* parallel.h: the one parallel map of the core (internal): n independent
 * items (the orbits of a Poincare section, the points of an fscan, the
 * cells of a Lyapunov map), each mapped to a block of table rows, the
 * blocks gathered in item order.  Each item is computed alone from a fresh
 * start, so the table is bit for bit the same whatever ran it: any number
 * of threads here, or the processes of the MPI backend behind the same
 * call (parallel_mpi.h), which is why an item may touch nothing but what it is given:
 * it reads ud (the same in every process of an SPMD run) and its index,
 * keeps its worker's state (an integrator), and writes only its rows, its
 * info numbers and its control. */
#ifndef DPS_PARALLEL_H
#define DPS_PARALLEL_H

#include "core/dps_core.h"

/* The threads ctl asks for (ctl may be NULL): its own count, else the
 * online processors; always in [1, DPS_THREADS_MAX]. */
int dps_threads_of(const dps_control *ctl);

typedef struct {
	size_t n;                    /* items 0 .. n-1 */
	size_t ncols;                /* the columns of every row block ... */
	const char *const *names;    /* ... and their names */
	size_t ninfo;                /* numbers an item gives besides its rows (0: none) */
	/* A worker's own state, made before its first item and freed (its RHS
	 * evaluations added to wctl) after its last; both may be NULL (the
	 * state is then NULL). */
	dps_status (*worker_new)(const void *ud, void **state);
	void (*worker_free)(void *state, dps_control *wctl);
	/* Item i: its rows appended to rows (a table of the job's columns that
	 * may hold rows of earlier items: append only), its ninfo numbers into
	 * info (NAN on entry), with wctl a control of its own (the caller's
	 * interrupt flag and integrator; t_reached and note for its failure;
	 * progress as steps says).  The rows an item appended before it failed
	 * are kept. */
	dps_status (*item)(const void *ud, void *state, size_t i, dps_table *rows, double *info,
	                   dps_control *wctl);
	/* The steps of one item, for progress that moves while long items run
	 * (the crossings of a Poincare orbit).  0: an item is one step, told
	 * when it ends, and wctl->progress is NULL.  Else, when the caller
	 * asked for progress, wctl->progress is set (any thread may call it)
	 * and the item calls it with the steps it has done (of steps) as it
	 * goes; an item that ends counts as all of its steps. */
	size_t steps;
	/* May be NULL: told of each item done without failure as it is done,
	 * one call at a time, in the order the items finish (which depends on
	 * the schedule: a caller keeps a log of them, a checkpoint, and the
	 * table's order comes from *out), with its rows (nrows x ncols,
	 * row-major).  The one place where results leave as they come, for a
	 * backend of processes too (where the process that gathers calls it).
	 * Nonzero stops the job as if item i had failed with
	 * DPS_EINTERRUPTED. */
	int (*done)(void *done_ud, size_t i, const double *rows, size_t nrows);
	void *done_ud;
	/* May be NULL: the rows leave as they come instead of being gathered
	 * (a table streamed to its reader).  Told of each item done without
	 * failure once every item before it has been told, so in item order,
	 * one call at a time (from any thread; in a backend of processes, on
	 * the process that gathers), with its rows as done has them; the map
	 * then drops them, and *out holds none.  Nonzero stops the job as if
	 * item i had failed with DPS_EINTERRUPTED.  The rows of items done
	 * before their turn wait, and are bounded so: item k is handed out
	 * only when every item before k - DPS_PARALLEL_WINDOW x workers has
	 * been released (workers: the threads, or the processes). */
	int (*release)(void *release_ud, size_t i, const double *rows, size_t nrows);
	void *release_ud;
} dps_rows_job;

/* The items handed out per worker past the first one not yet released
 * (dps_rows_job.release): enough that a slow item does not idle the
 * workers at once (orbits differ in cost), few enough that the rows
 * waiting are a few items' (4 x 2 threads x a 1000-crossing orbit of
 * 64 KB: 512 KB). */
#define DPS_PARALLEL_WINDOW 4

/* Run the job's items on the threads ctl asks for (dps_threads_of), handed
 * out in increasing order, the calling thread one of the workers; in a
 * run of several processes (procs.h), every rank calling it with the same
 * job, on the ranks instead, one thread each (parallel_mpi.h), and every
 * rank returns rank 0's result (the done and release hooks and progress
 * on rank 0 alone); inside an item, on this process's threads alone.  After
 * an item fails no further items are handed out, so every item before the
 * first failing one is done.  *out receives the row blocks of the items
 * up to and including the first failing one (all n when none fails), in
 * item order (with release set, none: they left), each item's rows
 * dropped by the map as they join *out (the first item's moved there, not
 * copied), so that the map holds one copy of the table and the rows of
 * the items running; and *info (when ninfo > 0) their numbers, ninfo per
 * item, as many items; both only on DPS_OK, DPS_EINTERRUPTED and
 * DPS_EINTEGRATOR (whose rows before the failure are worth keeping), else
 * NULL.  *first_fail is the first failing item (n when none).  Returns that item's status,
 * its t_reached and note in ctl (DPS_OK when none fails); adds every
 * worker's RHS evaluations to ctl->rhs_evals; calls ctl->progress from the
 * calling thread only, with the steps done of n x steps (items done of n
 * when steps is 0), never decreasing, ending at the total when no item
 * fails.  A thread that cannot be started leaves its share to the
 * others. */
dps_status dps_parallel_rows(const dps_rows_job *job, const void *ud, dps_control *ctl,
                             dps_table **out, double **info, size_t *first_fail);

#endif
