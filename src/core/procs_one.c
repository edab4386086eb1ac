/* procs_one.c: procs.h without MPI: one process, rank 0, that has every
 * result already. */
#include <stdlib.h>

#include "core/procs.h"

int dps_procs_init(int *argc, char ***argv)
{
	(void)argc;
	(void)argv;
	return 0;
}

void dps_procs_end(void)
{
}

int dps_procs_rank(void)
{
	return 0;
}

int dps_procs_size(void)
{
	return 1;
}

_Noreturn void dps_procs_abort(int status)
{
	exit(status);
}

int dps_procs_share_table(dps_table **t, size_t ncols, const char *const *names)
{
	(void)t;
	(void)ncols;
	(void)names;
	return 0;
}
