/* print.h: tables for people (aligned columns) and for programs (TSV). */
#ifndef DPS_PRINT_H
#define DPS_PRINT_H

#include <stdio.h>

#include "core/table.h"

enum {
	TABLE_ALL = 0,     /* every row */
	TABLE_ELIDE = 1,   /* long tables: first and last rows, a count between */
};

#define TABLE_DIGITS 10   /* significant digits by default (the setting digits) */

/* Rows [from, to) of t, right-aligned under a header, each number with
 * digits significant digits (1 to 17).  0, or -1 when Ctrl-C
 * (dps_interrupt_flag) or a failed write (ferror) stopped it part way. */
int table_print(FILE *f, const dps_table *t, size_t from, size_t to, int mode, int digits);
/* The width tables must fit, in columns (the terminal's), or 0 for no
 * limit; set by the program (NULL: no limit).  A wider table prints as
 * blocks of columns one under the other, each after the first column. */
extern int (*dps_table_width)(void);
/* Header of names separated by tabs, then rows, every number with %.15g,
 * or (exact set, for save) with as many digits as give the same double
 * back, up to 17; 0, or -1 as table_print. */
int table_print_tsv(FILE *f, const dps_table *t, int exact);
/* Its two parts, for a table streamed row by row: the header line, and
 * one row of ncols numbers. */
void table_print_tsv_header(FILE *f, const dps_table *t);
void table_print_tsv_row(FILE *f, const double *row, size_t ncols, int exact);

#endif
