/* tsv.h: tables in TSV files, as `save` writes them and load() reads them:
 * a header line of column names, then one line of numbers a row. */
#ifndef DPS_TSV_H
#define DPS_TSV_H

#include <stddef.h>

#include "core/table.h"

/* Write t under the writer's policy (outfile.h); Ctrl-C while the rows are
 * written stops it, the old file whole.  0, or -1 and why. */
int dps_save_tsv(const dps_table *t, const char *path, char *why, size_t nwhy);
/* Read a table (a header of names, then numbers): 0 and *out, or -1 and why. */
int dps_load_tsv(const char *path, dps_table **out, char *why, size_t nwhy);

#endif
