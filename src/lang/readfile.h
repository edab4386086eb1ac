/* readfile.h: the files a script touches: reading sources, resolving
 * includes, saving and loading TSV tables (saves go through outfile.h).
 * A read or a save that a signal ended (Ctrl-C on a FIFO) fails with why
 * "interrupted". */
#ifndef DPS_READFILE_H
#define DPS_READFILE_H

#include <stddef.h>

#include "core/table.h"

/* Scripts larger than this are refused. */
#define DPS_MAX_SOURCE (64u << 20)

/* When 0, every read and write here fails with "file access is off": the
 * fuzz harness runs scripts that must not touch the file system. */
extern int dps_file_access;

/* Read a whole file: 0 and a malloc'd NUL-terminated text; -1 and why. */
int dps_read_file(const char *path, char **text, size_t *len, char *why, size_t nwhy);
/* name relative to the directory of `from` (a path or NULL: the cwd). */
void dps_resolve_path(const char *from, const char *name, char *out, size_t n);
char *dps_realpath(const char *path, char *out, size_t n);
/* Write t as TSV under the writer's policy (outfile.h); Ctrl-C while the
 * rows are written stops it, the old file whole. */
int dps_save_tsv(const dps_table *t, const char *path, char *why, size_t nwhy);
/* Read a TSV table (a header of names, then numbers). */
int dps_load_tsv(const char *path, dps_table **out, char *why, size_t nwhy);

#endif
