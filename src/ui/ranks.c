/* ranks.c: ranks.h.  Every rank runs the same script and reaches the
 * same results (core/parallel.h shares them), so that a script's error is
 * every rank's: rank 0 tells it, and stopping the run there stops the
 * others before they would tell it again. */
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "core/procs.h"
#include "lang/outfile.h"
#include "ui/ranks.h"

static int saved_stderr = -1;   /* ranks > 0: the stderr they were started with */

/* Whether a launcher started this process: Open MPI's mpirun, or a PMI
 * (MPICH's, Slurm's srun).  Alone, dps is one process and MPI is not
 * started: a singleton MPI_Init costs more than most commands. */
static int launched(void)
{
	static const char *const vars[] = {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"};
	for (size_t k = 0; k < sizeof vars / sizeof *vars; k++)
		if (getenv(vars[k]))
			return 1;
	return 0;
}

int ranks_begin(int *argc, char ***argv)
{
	if (!launched())
		return 0;
	if (dps_procs_init(argc, argv) != 0) {
		fputs("dps: error: MPI could not start with the thread support dps needs (MPI_THREAD_SERIALIZED)\n",
		      stderr);
		return -1;
	}
	if (dps_procs_rank() == 0)
		return 0;
	FILE *err = tmpfile();
	int null = open("/dev/null", O_WRONLY | O_CLOEXEC);
	saved_stderr = dup(STDERR_FILENO);
	if (!err || null < 0 || saved_stderr < 0 || fflush(stdout) != 0 || dup2(null, STDOUT_FILENO) < 0
	    || dup2(fileno(err), STDERR_FILENO) < 0) {
		fprintf(stderr, "dps: error: process %d of %d cannot silence its output\n", dps_procs_rank(),
		        dps_procs_size());
		dps_procs_abort(1);
	}
	close(null);
	dps_outfile_discard = 1;
	return 0;
}

/* A rank > 0 that fails alone: what it wrote on stderr, on the stderr it
 * was started with. */
static void show_stderr(void)
{
	char buf[4096];
	ssize_t k;
	fflush(stderr);
	if (lseek(STDERR_FILENO, 0, SEEK_SET) != 0)
		return;
	dprintf(saved_stderr, "dps: process %d of %d failed alone:\n", dps_procs_rank(), dps_procs_size());
	while ((k = read(STDERR_FILENO, buf, sizeof buf)) > 0)
		if (write(saved_stderr, buf, (size_t)k) != k)
			return;
}

int ranks_end(int rc)
{
	if (rc == 0 || dps_procs_size() == 1) {
		dps_procs_end();
		return rc;
	}
	fflush(stdout);
	fflush(stderr);
	if (dps_procs_rank() > 0) {
		/* the launcher stops a run that rank 0 stopped with SIGTERM,
		 * which the session would only note: here it ends this rank */
		signal(SIGTERM, SIG_DFL);
		signal(SIGINT, SIG_DFL);
		signal(SIGHUP, SIG_DFL);
		sleep(RANKS_GRACE_S);
		show_stderr();
	}
	dps_procs_abort(rc);
}
