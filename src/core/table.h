/* table.h: a table of named double columns, stored row-major.  The core's
 * analyses return one; the language wraps it as a value.  The caller owns
 * a table and frees it with dps_table_free. */
#ifndef DPS_TABLE_H
#define DPS_TABLE_H

#include <stddef.h>

/* Largest table any command may build (rows x columns): refused before allocating. */
#define DPS_TABLE_MAX_CELLS ((size_t)1 << 27)

typedef struct dps_table {
	size_t ncols;
	size_t nrows;
	size_t cap;        /* rows allocated */
	char **names;      /* ncols column names, owned */
	double *data;      /* nrows * ncols, row-major, owned */
	/* A streamed table (sink set): dps_table_add_row hands each row to
	 * sink instead of keeping it, and counts it in streamed; nrows stays
	 * 0.  sink returns 0, or nonzero to refuse the row (its write failed). */
	int (*sink)(void *ud, const struct dps_table *t, const double *row);
	void *sink_ud;
	size_t streamed;
} dps_table;

/* Most rows a streamed table may be handed (none are kept: the bound is
 * one of time, 1e10 rows being hours of output). */
#define DPS_TABLE_MAX_STREAMED 1e10

/* A new empty table with these column names (copied); NULL on no memory. */
dps_table *dps_table_new(size_t ncols, const char *const *names);
void dps_table_free(dps_table *t);
/* Append one row of ncols values (or hand it to the sink); 0 on success,
 * -1 on no memory, size limit, or the sink's refusal. */
int dps_table_add_row(dps_table *t, const double *row);
/* Cell (i, j), 0-based. */
double dps_table_get(const dps_table *t, size_t i, size_t j);
/* Column index by name, or -1. */
long dps_table_col(const dps_table *t, const char *name);
/* A deep copy; NULL on no memory. */
dps_table *dps_table_copy(const dps_table *t);

#endif
