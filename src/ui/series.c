/* series.c: the functions that make plot series: series(x, y),
 * series(t, "xcol", "ycol") (split by="col" into one per value of a
 * column) and rods(phi, psi). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lang/cmd_shared.h"
#include "lang/eval.h"
#include "ui/pieces.h"
#include "ui/plot_table.h"
#include "ui/style.h"

/* A table column by name as a malloc'd array; an error at loc when the
 * table has no such column. */
static int column(dps_call *c, dps_loc loc, const dps_table *t, const char *name, double **out)
{
	long j = dps_table_col(t, name);
	if (j < 0)
		return dps_fail(c->in, loc, "%s: the table has no column '%s'", c->b->name, name);
	double *x = malloc((t->nrows ? t->nrows : 1) * sizeof *x);
	if (!x)
		return call_error(c, -1, "out of memory");
	for (size_t i = 0; i < t->nrows; i++)
		x[i] = dps_table_get(t, i, (size_t)j);
	*out = x;
	return 0;
}

/* A row of a table and its value in the column that groups the rows. */
typedef struct {
	double key;
	size_t row;
} keyed_row;

/* By key (nan after every number, all nans one group), then by row. */
static int keyed_row_cmp(const void *pa, const void *pb)
{
	const keyed_row *a = pa, *b = pb;
	int na = isnan(a->key), nb = isnan(b->key);
	if (na != nb)
		return na - nb;
	if (!na && a->key != b->key)
		return a->key < b->key ? -1 : 1;
	return (a->row > b->row) - (a->row < b->row);
}

/* A group of rows: sorted[begin..end), in row order from first. */
typedef struct {
	size_t begin, end, first;
} row_group;

/* Groups in the order of their first row. */
static int row_group_cmp(const void *pa, const void *pb)
{
	size_t a = ((const row_group *)pa)->first, b = ((const row_group *)pb)->first;
	return (a > b) - (a < b);
}

/* The points (x, y) split by the value of g, one series per value, in the
 * order of first appearance, labelled "NAME value": a list, or VNONE on
 * no memory.  Sorting keeps it O(n log n) (a million distinct values are
 * a million series, made in a second). */
static value split_by(const double *x, const double *y, const double *g, size_t n, const char *name,
                      dps_plot_style style)
{
	keyed_row *sorted = malloc((n ? n : 1) * sizeof *sorted);
	row_group *groups = malloc((n ? n : 1) * sizeof *groups);
	value list = value_list(4);
	if (!sorted || !groups || !list.o)
		goto fail;
	for (size_t i = 0; i < n; i++)
		sorted[i] = (keyed_row){g[i], i};
	qsort(sorted, n, sizeof *sorted, keyed_row_cmp);
	size_t ngroups = 0;
	for (size_t i = 0; i < n; i++)
		if (i == 0 || keyed_row_cmp(&(keyed_row){sorted[i - 1].key, 0}, &(keyed_row){sorted[i].key, 0}) != 0)
			groups[ngroups++] = (row_group){i, n, sorted[i].row};
	for (size_t k = 0; k + 1 < ngroups; k++)
		groups[k].end = groups[k + 1].begin;
	qsort(groups, ngroups, sizeof *groups, row_group_cmp);
	for (size_t k = 0; k < ngroups; k++) {
		size_t m = groups[k].end - groups[k].begin;
		double *gx = malloc(m * sizeof *gx), *gy = malloc(m * sizeof *gy);
		if (!gx || !gy) {
			free(gx);
			free(gy);
			goto fail;
		}
		for (size_t i = 0; i < m; i++) {
			size_t row = sorted[groups[k].begin + i].row;
			gx[i] = x[row];
			gy[i] = y[row];
		}
		char lab[128];
		snprintf(lab, sizeof lab, "%s %g", name, sorted[groups[k].begin].key);
		value s = piece_series_new(gx, gy, m, lab, style);
		if (!s.o || list_push(list, s))
			goto fail;
	}
	free(sorted);
	free(groups);
	return list;
fail:
	free(sorted);
	free(groups);
	value_unref(list);
	return VNONE;
}

static int parse_style(dps_call *c, dps_plot_style *style)
{
	static const char *const names[] = {"lines", "points", "dots", "density"};
	const char *s = call_str(c, SERIES_STYLE);
	for (int k = 0; k < 4; k++)
		if (strcmp(s, names[k]) == 0) {
			*style = (dps_plot_style)k;
			return 0;
		}
	return call_error(c, SERIES_STYLE, "style must be lines, points, dots or density, not %s", s);
}

/* marker= and color=, when given, by name. */
static int parse_look(dps_call *c, dps_colour *colour, int *marker)
{
	*colour = DPS_COLOUR_DEFAULT, *marker = 0;
	if (c->given[SERIES_MARKER] && !(*marker = style_marker_parse(call_str(c, SERIES_MARKER))))
		return call_error(c, SERIES_MARKER, "marker must be one of %s, not %s", style_marker_names,
		                  call_str(c, SERIES_MARKER));
	if (c->given[SERIES_COLOR]) {
		int k = style_colour_parse(call_str(c, SERIES_COLOR));
		if (k < 0)
			return call_error(c, SERIES_COLOR, "color must be one of %s, not %s", style_colour_names,
			                  call_str(c, SERIES_COLOR));
		*colour = (dps_colour)k;
	}
	return 0;
}

/* The look asked for on a series, or on each of a list of them (by=). */
static void give_look(value v, dps_colour colour, int marker)
{
	if (v.kind == V_LIST)
		for (size_t i = 0; i < as_list(v)->n; i++)
			piece_series_look(as_list(v)->v[i], colour, marker);
	else
		piece_series_look(v, colour, marker);
}

/* series(t, "xcol", "ycol"), split by= when given. */
static int table_series(dps_call *c, const char *label, dps_plot_style style, value *out)
{
	const dps_table *t = as_table(c->extra[0]);
	double *x = NULL, *y = NULL, *g = NULL;
	if (c->extra[1].kind != V_STR || c->extra[2].kind != V_STR)
		return dps_fail(c->in, c->extra_loc[c->extra[1].kind != V_STR ? 1 : 2],
		                "series: with a table, x and y are column names (strings)");
	if (column(c, c->extra_loc[1], t, as_str(c->extra[1])->s, &x))
		return -1;
	if (column(c, c->extra_loc[2], t, as_str(c->extra[2])->s, &y)) {
		free(x);
		return -1;
	}
	if (!c->given[SERIES_BY]) {
		*out = piece_series_new(x, y, t->nrows, label, style);
		return out->o ? 0 : call_error(c, -1, "out of memory");
	}
	const char *by = call_str(c, SERIES_BY);
	int rc = column(c, c->arg_loc[SERIES_BY], t, by, &g);
	if (rc == 0) {
		*out = split_by(x, y, g, t->nrows, label ? label : by, style);
		if (!out->o)
			rc = call_error(c, -1, "out of memory");
	}
	free(g);
	free(x);
	free(y);
	return rc;
}

static int series_made(dps_call *c, value *out);

int fn_series(dps_call *c, value *out)
{
	dps_colour colour;
	int marker;
	if (parse_look(c, &colour, &marker) || series_made(c, out))
		return -1;
	give_look(*out, colour, marker);
	return 0;
}

/* What series() makes, before its look. */
static int series_made(dps_call *c, value *out)
{
	if (c->nextra > 3)
		return dps_fail(c->in, c->extra_loc[3], "series: too many values (x, y or table, x, y)");
	const char *label = c->given[SERIES_LABEL] ? call_str(c, SERIES_LABEL) : NULL;
	dps_plot_style style = DPS_STYLE_LINES;
	if (parse_style(c, &style))
		return -1;
	if (c->nextra == 3 && c->extra[0].kind == V_TABLE)
		return table_series(c, label, style, out);
	if (c->nextra != 2)
		return call_error(c, -1, "needs x and y lists, or a table and two column names");
	double *x = NULL, *y = NULL;
	size_t n = 0, ny = 0;
	if (piece_numbers(c, c->extra_loc[0], c->extra[0], &x, &n))
		return -1;
	if (piece_numbers(c, c->extra_loc[1], c->extra[1], &y, &ny)) {
		free(x);
		return -1;
	}
	if (n != ny) {
		free(x);
		free(y);
		return call_error(c, -1, "x has %zu values but y %zu", n, ny);
	}
	*out = piece_series_new(x, y, n, label, style);
	return out->o ? 0 : call_error(c, -1, "out of memory");
}

int fn_rods(dps_call *c, value *out)
{
	dps_rods r;
	if (analysis_rods(c, &r))
		return -1;
	double *x = malloc(3 * sizeof *x), *y = malloc(3 * sizeof *y);
	if (!x || !y) {
		free(x);
		free(y);
		return call_error(c, -1, "out of memory");
	}
	dps_rods_points(call_num(c, 0), call_num(c, 1), r.lambda, x, y);
	*out = piece_series_new(x, y, 3, c->given[2] ? call_str(c, 2) : NULL, DPS_STYLE_LINES);
	return out->o ? 0 : call_error(c, -1, "out of memory");
}
