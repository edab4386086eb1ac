/* ranks.h: a run of several processes (core/procs.h: mpirun or srun of a
 * dps built --with-mpi) as the command line sees it.  Rank 0 is the run
 * the user sees; the others print nothing and write no file. */
#ifndef DPS_UI_RANKS_H
#define DPS_UI_RANKS_H

/* Before the options are read: starts MPI when a launcher started dps;
 * on ranks > 0 stdout goes to /dev/null and stderr to a file of its own,
 * told only if the rank fails alone.  0, or -1 after a message. */
int ranks_begin(int *argc, char ***argv);

/* The exit status rc of this rank: of one process, rc; of several, an
 * exit status other than 0 on any rank stops them all with it (rank 0's
 * messages are already out; a rank > 0 waits RANKS_GRACE_S for rank 0 to
 * stop the run first, which it does when it failed the same way, then
 * shows its own stderr and stops it).  Returns only when the run goes on
 * to exit with rc. */
int ranks_end(int rc);

#define RANKS_GRACE_S 2

#endif
