/* readfile.h: reading the files a script is made of (the script, its
 * includes, the tables load reads) and resolving their paths.  A read that
 * a signal ended (Ctrl-C on a FIFO) fails with why "interrupted". */
#ifndef DPS_READFILE_H
#define DPS_READFILE_H

#include <stddef.h>

/* Scripts larger than this are refused. */
#define DPS_MAX_SOURCE (64u << 20)

/* When 0, every read here and every save (tsv.h) fails with "file access
 * is off": the fuzz harness runs scripts that must not touch the file
 * system. */
extern int dps_file_access;

/* Read a whole file: 0 and a malloc'd NUL-terminated text; -1 and why. */
int dps_read_file(const char *path, char **text, size_t *len, char *why, size_t nwhy);
/* name relative to the directory of `from` (a path or NULL: the cwd);
 * ~ and ~/... are in $HOME. */
void dps_resolve_path(const char *from, const char *name, char *out, size_t n);
char *dps_realpath(const char *path, char *out, size_t n);

#endif
