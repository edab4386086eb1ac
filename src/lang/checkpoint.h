/* checkpoint.h: a file of the rows of a long computation (the atlas),
 * each appended as soon as it is done, so that a run stopped by Ctrl-C, a
 * kill or a crash, run again with the same arguments, does only the rest.
 * The file: a first line "# dps checkpoint KEY: WHAT" (KEY, 16 hex digits,
 * a hash of every argument the rows depend on; WHAT for people), the
 * header of column names (and "check"), then a line per row in the order
 * they were done, every number as %.17g (read back bit for bit), and the
 * row's check, 16 hex digits of a hash of its text under KEY: a row edited
 * by hand, or copied from another file, is refused with its line.  Each row is one
 * checked write(2) to a descriptor opened O_APPEND (a kill of the process
 * loses none), flushed to the disk (fdatasync) at most once a second and
 * at the close (a crash of the machine loses at most that); a last line without its newline (the write
 * cut by a crash) is dropped when the file is opened again.  A file with
 * another KEY or other columns is refused, never overwritten; a file in
 * use by another run (flock) too, and a symbolic link to nothing.  This
 * is not the writer of outfile.h: that one replaces a file whole at its
 * end, this one must keep every line written before a kill. */
#ifndef DPS_CHECKPOINT_H
#define DPS_CHECKPOINT_H

#include <stddef.h>
#include <stdint.h>

#include "core/table.h"

typedef struct dps_checkpoint dps_checkpoint;

/* FNV-1a of n bytes, continuing from h (start from DPS_HASH_START). */
#define DPS_HASH_START 14695981039346656037ull
uint64_t dps_hash(uint64_t h, const void *p, size_t n);

/* Open path (a regular file or a new name) for rows of the columns
 * names[0..ncols) under key: a new file gets its first two lines (what
 * describes the arguments); an existing one is read, its rows (a table of
 * those columns, possibly empty) into *rows, and kept open to append to.
 * 0 and *cp, or -1 and why ("it was written by an atlas of other
 * arguments", "line 7 is not a row of 17 numbers", strerror ...). */
int dps_checkpoint_open(const char *path, uint64_t key, const char *what, size_t ncols,
                        const char *const *names, dps_table **rows, dps_checkpoint **cp, char *why,
                        size_t nwhy);
/* Append one row of ncols numbers: 0, or -1 with the error kept for
 * dps_checkpoint_close (and every later append refused). */
int dps_checkpoint_append(dps_checkpoint *cp, const double *row);
/* Close and free (cp may be NULL): 0, or -1 and why when an append or the
 * close failed. */
int dps_checkpoint_close(dps_checkpoint *cp, char *why, size_t nwhy);

#endif
