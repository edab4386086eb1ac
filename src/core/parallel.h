/* parallel.h: the independent items of an analysis (the orbits of a
 * Poincare section, the points of an fscan) spread over threads (internal).
 * Each item is computed alone from a fresh start, so the results do not
 * depend on the number of threads or on which thread took which item. */
#ifndef DPS_PARALLEL_H
#define DPS_PARALLEL_H

#include "core/dps_core.h"

/* The threads ctl asks for (ctl may be NULL): its own count, else the
 * online processors; always in [1, DPS_THREADS_MAX]. */
int dps_threads_of(const dps_control *ctl);

/* Item i on worker w (0 <= w < the threads used), with the worker's own
 * control wctl (the caller's interrupt flag; its own t_reached and
 * rhs_evals; no progress).  Returns the item's status. */
typedef dps_status (*dps_item_fn)(void *ud, int w, size_t i, dps_control *wctl);

/* fn on items 0 .. n-1, handed out in increasing order to `threads` workers
 * (the calling thread is worker 0).  After an item fails no further items
 * are handed out, so every item before the first failing one is done.
 * Returns the status of the first failing item (DPS_OK when none) with its
 * index in *first_fail (n when none) and its t_reached in ctl; adds every
 * worker's RHS evaluations to ctl->rhs_evals; calls ctl->progress from the
 * calling thread only.  A thread that cannot be started leaves its share
 * to the others. */
dps_status dps_parallel_for(size_t n, int threads, dps_item_fn fn, void *ud, dps_control *ctl,
                            size_t *first_fail);

#endif
