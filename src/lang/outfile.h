/* outfile.h: the one writer of the files a script names (save, and the
 * plots' export= and save=), with one policy:
 *   - a regular file, or a name that does not exist yet, is replaced
 *     atomically: a temporary beside it, written, flushed to the disk, then
 *     renamed over it, so a reader never sees half a file and a failed write
 *     leaves the old one whole.  The new file keeps the old one's mode (a
 *     0600 file stays 0600); a new file gets 0666 less the umask;
 *   - a symbolic link: what it names is replaced as above, the link kept;
 *   - the file that is this run's standard output or error (/dev/stdout,
 *     /dev/fd/1, or its name) is written through that stream, after what
 *     was printed before and without truncating it (`dps ... >> log`);
 *   - a terminal, a device or a FIFO is written in place, never replaced;
 *   - a directory, and a link to nothing, are refused;
 *   - with dps_outfile_discard set, every file is /dev/null (the ranks > 0
 *     of a run of several processes, core/procs.h: rank 0 writes).
 * A blocked open or write ended by a signal (Ctrl-C on a FIFO nobody reads)
 * fails with EINTR, described as "interrupted". */
#ifndef DPS_OUTFILE_H
#define DPS_OUTFILE_H

#include <stddef.h>
#include <stdio.h>

typedef struct dps_outfile dps_outfile;

extern int dps_outfile_discard;

/* Open path under the policy: the writer, or NULL with errno set and why
 * (for messages: "it is a directory", strerror ...) filled. */
dps_outfile *dps_outfile_open(const char *path, char *why, size_t nwhy);
/* The stream to write to. */
FILE *dps_outfile_stream(dps_outfile *of);
/* Finish and free.  ok = 0: the caller failed or was stopped, nothing is
 * put in place (a temporary is removed).  0 when the file is written; -1
 * with errno set and why filled (the old file intact when it was to be
 * replaced). */
int dps_outfile_close(dps_outfile *of, int ok, char *why, size_t nwhy);

#endif
