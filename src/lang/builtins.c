/* builtins.c: the functions every script has: math, lists, tables,
 * formatting, files. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lang/command.h"
#include "lang/format.h"
#include "lang/interp.h"
#include "lang/readfile.h"
#include "lang/tsv.h"

/* ------------------------------------------------------------------ */
/* Element-wise math                                                    */

/* Apply f to a number, or to each number of a list. */
static int map1(dps_call *c, double (*f)(double), value *out)
{
	value v = c->arg[0];
	if (v.kind == V_NUM) {
		*out = value_num(f(v.num));
		return 0;
	}
	if (v.kind != V_LIST)
		return call_error(c, 0, "needs a number or a list, not %s", value_kind_article(v));
	dps_list *l = as_list(v);
	value r = value_list(l->n);
	if (!r.o)
		return call_error(c, -1, "out of memory");
	for (size_t i = 0; i < l->n; i++) {
		if (l->v[i].kind != V_NUM) {
			value_unref(r);
			return call_error(c, 0, "element %zu is %s, not a number", i + 1, value_kind_article(l->v[i]));
		}
		list_push(r, value_num(f(l->v[i].num)));
	}
	*out = r;
	return 0;
}

static double round_half_away(double x) { return round(x); }
static double is_nan(double x) { return isnan(x); }

#define MATH1(name, f)                                   \
	static int bi_##name(dps_call *c, value *out)       \
	{                                                    \
		return map1(c, f, out);                          \
	}
MATH1(sin, sin)
MATH1(cos, cos)
MATH1(tan, tan)
MATH1(asin, asin)
MATH1(acos, acos)
MATH1(atan, atan)
MATH1(sqrt, sqrt)
MATH1(exp, exp)
MATH1(log, log)
MATH1(abs, fabs)
MATH1(floor, floor)
MATH1(ceil, ceil)
MATH1(round, round_half_away)
MATH1(isnan, is_nan)

static int bi_atan2(dps_call *c, value *out)
{
	*out = value_num(atan2(call_num(c, 0), call_num(c, 1)));
	return 0;
}

/* The numbers of a call: one list argument, or several numbers. */
static int gather(dps_call *c, double **xs, size_t *n)
{
	size_t cnt = 0;
	for (size_t i = 0; i < c->nextra; i++) {
		if (c->extra_name[i])
			return dps_fail(c->in, c->extra_loc[i], "%s: unknown argument '%s'", c->b->name, c->extra_name[i]);
		value v = c->extra[i];
		if (v.kind == V_NUM)
			cnt++;
		else if (v.kind == V_LIST)
			cnt += as_list(v)->n;
		else
			return dps_fail(c->in, c->extra_loc[i], "%s: needs numbers or lists, not %s", c->b->name,
			                value_kind_article(v));
	}
	double *x = malloc((cnt ? cnt : 1) * sizeof *x);
	if (!x)
		return call_error(c, -1, "out of memory");
	size_t k = 0;
	for (size_t i = 0; i < c->nextra; i++) {
		value v = c->extra[i];
		if (v.kind == V_NUM) {
			x[k++] = v.num;
			continue;
		}
		for (size_t j = 0; j < as_list(v)->n; j++) {
			value e = as_list(v)->v[j];
			if (e.kind != V_NUM) {
				free(x);
				return dps_fail(c->in, c->extra_loc[i], "%s: element %zu is %s, not a number", c->b->name, j + 1,
				                value_kind_article(e));
			}
			x[k++] = e.num;
		}
	}
	*xs = x;
	*n = cnt;
	return 0;
}

enum { AGG_SUM, AGG_MEAN, AGG_MIN, AGG_MAX, AGG_ALL, AGG_ANY };

static int aggregate(dps_call *c, int how, value *out)
{
	double *x;
	size_t n;
	if (gather(c, &x, &n))
		return -1;
	if (n == 0 && (how == AGG_MEAN || how == AGG_MIN || how == AGG_MAX)) {
		free(x);
		return call_error(c, -1, "needs at least one number");
	}
	double r = how == AGG_MIN ? INFINITY : how == AGG_MAX ? -INFINITY : how == AGG_ALL ? 1 : 0;
	for (size_t i = 0; i < n; i++) {
		switch (how) {
		case AGG_SUM:
		case AGG_MEAN: r += x[i]; break;
		case AGG_MIN: r = x[i] < r || isnan(x[i]) ? x[i] : r; break;
		case AGG_MAX: r = x[i] > r || isnan(x[i]) ? x[i] : r; break;
		case AGG_ALL: r = r && x[i] != 0 && !isnan(x[i]); break;
		case AGG_ANY: r = r || (x[i] != 0 && !isnan(x[i])); break;
		}
	}
	if (how == AGG_MEAN)
		r /= (double)n;
	free(x);
	*out = value_num(r);
	return 0;
}

static int bi_sum(dps_call *c, value *out) { return aggregate(c, AGG_SUM, out); }
static int bi_mean(dps_call *c, value *out) { return aggregate(c, AGG_MEAN, out); }
static int bi_min(dps_call *c, value *out) { return aggregate(c, AGG_MIN, out); }
static int bi_max(dps_call *c, value *out) { return aggregate(c, AGG_MAX, out); }
static int bi_all(dps_call *c, value *out) { return aggregate(c, AGG_ALL, out); }
static int bi_any(dps_call *c, value *out) { return aggregate(c, AGG_ANY, out); }

static int bi_len(dps_call *c, value *out)
{
	value v = c->arg[0];
	switch (v.kind) {
	case V_LIST: *out = value_num((double)as_list(v)->n); return 0;
	case V_TABLE: *out = value_num((double)as_table(v)->nrows); return 0;
	case V_STR: *out = value_num((double)as_str(v)->len); return 0;
	case V_ROW: *out = value_num((double)as_table(as_row(v)->table)->ncols); return 0;
	default: return call_error(c, 0, "needs a list, a table or a string, not %s", value_kind_article(v));
	}
}

static int bi_append(dps_call *c, value *out)
{
	dps_list *l = call_list(c, 0);
	if (list_too_deep(c->arg[1]))
		return call_error(c, 1, "lists nested too deeply (at most %d levels)", DPS_MAX_LIST_NESTING);
	if (list_too_big(c->arg[0], c->arg[1], NULL))
		return call_error(c, 1, "the list would hold more than %d elements, counting those of the lists inside it",
		                  DPS_MAX_LIST);
	value r = value_list(l->n + 1);
	if (!r.o)
		return call_error(c, -1, "out of memory");
	for (size_t i = 0; i < l->n; i++)
		list_push(r, value_ref(l->v[i]));
	list_push(r, value_ref(c->arg[1]));
	*out = r;
	return 0;
}

/* n values from a to b evenly spaced, or (logspace) their powers of 10;
 * the ends exact. */
static int spaced(dps_call *c, int logarithmic, value *out)
{
	double a = call_num(c, 0), b = call_num(c, 1), n = call_num(c, 2);
	if (!isfinite(a) || !isfinite(b))
		return call_error(c, isfinite(a) ? 1 : 0, "needs finite ends");
	if (n < 1 || n > DPS_MAX_LIST)
		return call_error(c, 2, "n must be from 1 to %d (it is %g)", DPS_MAX_LIST, n);
	/* 10^308 is the largest power a double holds, 10^-323 the smallest */
	if (logarithmic && (fabs(a) > 308 || fabs(b) > 308))
		return call_error(c, fabs(a) > 308 ? 0 : 1, "the exponents must be within [-308, 308] (10^%g is "
		                  "beyond the numbers)", fabs(a) > 308 ? a : b);
	if (dps_charge(c->in, c->loc, n))
		return -1;
	value r = value_list((size_t)n);
	if (!r.o)
		return call_error(c, -1, "out of memory");
	for (size_t k = 0; k < (size_t)n; k++) {
		const double x = n == 1 ? a : k + 1 == (size_t)n ? b : a + (b - a) * (double)k / (n - 1);
		list_push(r, value_num(logarithmic ? pow(10.0, x) : x));
	}
	*out = r;
	return 0;
}

static int bi_linspace(dps_call *c, value *out)
{
	return spaced(c, 0, out);
}

static int bi_logspace(dps_call *c, value *out)
{
	return spaced(c, 1, out);
}

static int bi_format(dps_call *c, value *out)
{
	char *s;
	size_t len;
	if (dps_format(c->in, c->loc, c->extra, c->nextra, &s, &len))
		return -1;
	*out = value_str(s, len);
	free(s);
	return out->o ? 0 : call_error(c, -1, "out of memory");
}

static int bi_str(dps_call *c, value *out)
{
	value fmt = value_strz("%s");
	if (!fmt.o)
		return call_error(c, -1, "out of memory");
	value args[2] = {fmt, c->arg[0]};
	char *s;
	size_t len;
	int rc = dps_format(c->in, c->loc, args, 2, &s, &len);
	value_unref(fmt);
	if (rc)
		return -1;
	*out = value_str(s, len);
	free(s);
	return out->o ? 0 : call_error(c, -1, "out of memory");
}

/* table(A1=list, A2=list, ...): a table from named columns of equal length */
static int bi_table(dps_call *c, value *out)
{
	if (c->nextra == 0)
		return call_error(c, -1, "needs columns, e.g. table(A1=[0.1, 0.2], A2=[0.3, 0.4])");
	if (c->nextra > 256)
		return call_error(c, -1, "at most 256 columns");
	const char *names[256] = {0};   /* set before use; -Wmaybe-uninitialized cannot see it under -O1 sanitizers */
	size_t rows = 0;
	for (size_t j = 0; j < c->nextra; j++) {
		value v = c->extra[j];
		if (!c->extra_name[j])
			return dps_fail(c->in, c->extra_loc[j], "table: column %zu needs a name (name=list)", j + 1);
		for (size_t k = 0; k < j; k++)
			if (strcmp(names[k], c->extra_name[j]) == 0)
				return dps_fail(c->in, c->extra_loc[j], "table: column '%s' is given twice", names[k]);
		names[j] = c->extra_name[j];
		size_t n = v.kind == V_NUM ? 1 : v.kind == V_LIST ? as_list(v)->n : 0;
		if (v.kind != V_NUM && v.kind != V_LIST)
			return dps_fail(c->in, c->extra_loc[j], "table: column '%s' must be a list of numbers, not %s",
			                names[j], value_kind_article(v));
		if (v.kind == V_LIST)
			for (size_t i = 0; i < n; i++)
				if (as_list(v)->v[i].kind != V_NUM)
					return dps_fail(c->in, c->extra_loc[j], "table: column '%s', element %zu is %s, not a number",
					                names[j], i + 1, value_kind_article(as_list(v)->v[i]));
		if (j == 0)
			rows = n;
		else if (n != rows)
			return dps_fail(c->in, c->extra_loc[j], "table: column '%s' has %zu values, column '%s' %zu",
			                names[j], n, names[0], rows);
	}
	if (rows * c->nextra > DPS_TABLE_MAX_CELLS)
		return call_error(c, -1, "the table would have more than %zu cells", (size_t)DPS_TABLE_MAX_CELLS);
	dps_table *t = dps_table_new(c->nextra, names);
	double row[256];
	if (!t)
		return call_error(c, -1, "out of memory");
	for (size_t i = 0; i < rows; i++) {
		for (size_t j = 0; j < c->nextra; j++) {
			value v = c->extra[j];
			row[j] = v.kind == V_NUM ? v.num : as_list(v)->v[i].num;
		}
		if (dps_table_add_row(t, row)) {
			dps_table_free(t);
			return call_error(c, -1, "out of memory");
		}
	}
	*out = value_table(t);
	return out->o ? 0 : call_error(c, -1, "out of memory");
}

static int bi_columns(dps_call *c, value *out)
{
	const dps_table *t = as_table(c->arg[0]);
	value r = value_list(t->ncols);
	if (!r.o)
		return call_error(c, -1, "out of memory");
	for (size_t j = 0; j < t->ncols; j++)
		list_push(r, value_strz(t->names[j]));
	*out = r;
	return 0;
}

static int bi_load(dps_call *c, value *out)
{
	char path[4096], why[300];
	dps_resolve_path(NULL, call_str(c, 0), path, sizeof path);
	dps_table *t;
	if (dps_load_tsv(path, &t, why, sizeof why))
		return call_error(c, 0, "cannot load '%s': %s", path, why);
	*out = value_table(t);
	return out->o ? 0 : call_error(c, -1, "out of memory");
}

static const dps_param p_x[] = {{.name = "x", .type = P_ANY, .help = "a number or a list of numbers"}};
static const dps_param p_yx[] = {{.name = "y", .type = P_NUM}, {.name = "x", .type = P_NUM}};
static const dps_param p_any[] = {{.name = "x", .type = P_ANY}};
static const dps_param p_append[] = {
	{.name = "list", .type = P_LIST},
	{.name = "x", .type = P_ANY, .help = "the new last element"},
};
static const dps_param p_linspace[] = {
	{.name = "a", .type = P_NUM, .help = "first value"},
	{.name = "b", .type = P_NUM, .help = "last value"},
	{.name = "n", .type = P_INT, .help = "how many values"},
};
static const dps_param p_logspace[] = {
	{.name = "a", .type = P_NUM, .help = "log10 of the first value, within [-308, 308]"},
	{.name = "b", .type = P_NUM, .help = "log10 of the last value, within [-308, 308]"},
	{.name = "n", .type = P_INT, .help = "how many values"},
};
static const dps_param p_table[] = {{.name = "t", .type = P_TABLE}};
static const dps_param p_path[] = {{.name = "file", .type = P_STR, .help = "a TSV file as `save` writes it"}};

/* element-wise on a number or a list; of numbers or lists, however given */
#define M1(f, what) {.name = #f, DPS_PARAMS(p_x), .fn = bi_##f, .summary = what}
#define AGG(f, what) {.name = #f, .arity = DPS_VARIADIC, .fn = bi_##f, .summary = what}

const dps_builtin dps_math_builtins[] = {
	M1(sin, "sine (element-wise on lists)"),
	M1(cos, "cosine (element-wise on lists)"),
	M1(tan, "tangent (element-wise on lists)"),
	M1(asin, "arc sine (element-wise on lists)"),
	M1(acos, "arc cosine (element-wise on lists)"),
	M1(atan, "arc tangent (element-wise on lists)"),
	{.name = "atan2", DPS_PARAMS(p_yx), .fn = bi_atan2, .summary = "atan2(y, x): the angle of (x, y)"},
	M1(sqrt, "square root (element-wise on lists)"),
	M1(exp, "exponential (element-wise on lists)"),
	M1(log, "natural logarithm (element-wise on lists)"),
	M1(abs, "absolute value (element-wise on lists)"),
	M1(floor, "round down (element-wise on lists)"),
	M1(ceil, "round up (element-wise on lists)"),
	M1(round, "round to nearest, halves away from zero (element-wise)"),
	M1(isnan, "1 where x is nan, else 0 (element-wise)"),
	AGG(min, "the smallest of numbers or of a list"),
	AGG(max, "the largest of numbers or of a list"),
	AGG(sum, "the sum of numbers or of a list"),
	AGG(mean, "the mean of numbers or of a list"),
	AGG(all, "1 when every number is nonzero (use on comparisons of lists)"),
	AGG(any, "1 when some number is nonzero"),
	{.name = "len", DPS_PARAMS(p_any), .fn = bi_len,
	 .summary = "elements of a list, rows of a table, bytes of a string"},
	{.name = "append", DPS_PARAMS(p_append), .fn = bi_append,
	 .summary = "append(list, x): a new list with x at the end"},
	{.name = "linspace", DPS_PARAMS(p_linspace), .fn = bi_linspace,
	 .summary = "linspace(a, b, n): n evenly spaced values from a to b"},
	{.name = "logspace", DPS_PARAMS(p_logspace), .fn = bi_logspace,
	 .summary = "logspace(a, b, n): n values from 10^a to 10^b, evenly spaced in log10",
	 .example = "mu = logspace(-1, 1, 5)"},
	{.name = "format", .arity = DPS_VARIADIC, .fn = bi_format,
	 .summary = "format(fmt, ...): a string, as printf would print it"},
	{.name = "str", DPS_PARAMS(p_any), .fn = bi_str, .summary = "str(x): x as text, as print shows it"},
	{.name = "table", .arity = DPS_VARIADIC, .fn = bi_table,
	 .summary = "table(A1=list, A2=list, ...): a table from named columns",
	 .example = "t = table(A1=[0.1, 0.2], A2=[0.14, 0.29])"},
	{.name = "columns", DPS_PARAMS(p_table), .fn = bi_columns, .summary = "columns(t): the column names of a table"},
	{.name = "load", DPS_PARAMS(p_path), .fn = bi_load, .summary = "load(file): read a table from a TSV file"},
	{0},
};
