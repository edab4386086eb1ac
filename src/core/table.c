/* table.c: growable row-major tables of doubles with named columns. */
#include <stdlib.h>
#include <string.h>

#include "core/table.h"

static char *dup_string(const char *s)
{
	size_t n = strlen(s) + 1;
	char *p = malloc(n);
	if (p)
		memcpy(p, s, n);
	return p;
}

dps_table *dps_table_new(size_t ncols, const char *const *names)
{
	dps_table *t = calloc(1, sizeof *t);
	if (!t)
		return NULL;
	t->ncols = ncols;
	t->names = calloc(ncols ? ncols : 1, sizeof *t->names);
	if (!t->names) {
		free(t);
		return NULL;
	}
	for (size_t j = 0; j < ncols; j++) {
		t->names[j] = dup_string(names[j]);
		if (!t->names[j]) {
			dps_table_free(t);
			return NULL;
		}
	}
	return t;
}

void dps_table_free(dps_table *t)
{
	if (!t)
		return;
	if (t->names)
		for (size_t j = 0; j < t->ncols; j++)
			free(t->names[j]);
	free(t->names);
	free(t->data);
	free(t);
}

int dps_table_add_row(dps_table *t, const double *row)
{
	if (t->sink) {
		if (t->sink(t->sink_ud, t, row))
			return -1;
		t->streamed++;
		return 0;
	}
	if (t->nrows == t->cap) {
		size_t cap = t->cap ? 2 * t->cap : 16;
		if (t->ncols && cap > DPS_TABLE_MAX_CELLS / t->ncols) {
			cap = DPS_TABLE_MAX_CELLS / t->ncols;
			if (cap <= t->nrows)
				return -1;
		}
		size_t cells = cap * t->ncols;
		double *d = realloc(t->data, (cells ? cells : 1) * sizeof *d);
		if (!d)
			return -1;
		t->data = d;
		t->cap = cap;
	}
	if (t->ncols)
		memcpy(t->data + t->nrows * t->ncols, row, t->ncols * sizeof *row);
	t->nrows++;
	return 0;
}

double dps_table_get(const dps_table *t, size_t i, size_t j)
{
	return t->data[i * t->ncols + j];
}

long dps_table_col(const dps_table *t, const char *name)
{
	for (size_t j = 0; j < t->ncols; j++)
		if (strcmp(t->names[j], name) == 0)
			return (long)j;
	return -1;
}

dps_table *dps_table_copy(const dps_table *t)
{
	dps_table *c = dps_table_new(t->ncols, (const char *const *)t->names);
	if (!c)
		return NULL;
	for (size_t i = 0; i < t->nrows; i++)
		if (dps_table_add_row(c, t->data + i * t->ncols) != 0) {
			dps_table_free(c);
			return NULL;
		}
	return c;
}
