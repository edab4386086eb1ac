/* procs.h: the processes of a run (issue 17).  Built --with-mpi
 * (parallel_mpi.c), the ranks of MPI_COMM_WORLD, each running the same
 * script (SPMD) and reaching the same calls in the same order; else
 * (procs_one.c) one process, rank 0.  Rank 0 is the one whose results
 * leave (printed, saved, plotted, checkpointed); the others compute cells
 * of the parallel map (parallel.h) and keep the same values as rank 0, so
 * that every rank takes the same path through the script.  Only the main
 * thread calls these. */
#ifndef DPS_PROCS_H
#define DPS_PROCS_H

#include "core/dps_core.h"

/* Before anything else (it may take MPI's arguments out of argv), when a
 * launcher started the process (without, it is one, rank 0): 0, or -1
 * when MPI cannot start with the thread support the map needs. */
int dps_procs_init(int *argc, char ***argv);
/* At a normal exit, every rank. */
void dps_procs_end(void);
int dps_procs_rank(void);
int dps_procs_size(void);
/* Stops every rank of the run with this exit status. */
_Noreturn void dps_procs_abort(int status);
/* Rank 0's *t to every rank: on the others *t (NULL on entry) becomes a
 * copy of it, of ncols columns named names, NULL when rank 0's is NULL.
 * 0, or -1 when a copy cannot be made (no memory). */
int dps_procs_share_table(dps_table **t, size_t ncols, const char *const *names);

#endif
