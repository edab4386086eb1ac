/* print.h: tables for people (aligned columns) and for programs (TSV). */
#ifndef DPS_PRINT_H
#define DPS_PRINT_H

#include <stdio.h>

#include "core/table.h"

enum {
	TABLE_ALL = 0,     /* every row */
	TABLE_ELIDE = 1,   /* long tables: first and last rows, a count between */
};

/* Rows [from, to) of t, right-aligned under a header. */
void table_print(FILE *f, const dps_table *t, size_t from, size_t to, int mode);
/* Header of names separated by tabs, then rows, every number with %.15g. */
void table_print_tsv(FILE *f, const dps_table *t);

#endif
