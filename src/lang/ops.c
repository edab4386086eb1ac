/* ops.c: the operators on values (ops.h): arithmetic and comparisons,
 * ranges, indexing, columns.  Every error is located where the operator
 * or operand stands. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lang/lex.h"
#include "lang/ops.h"

/* ------------------------------------------------------------------ */
/* Arithmetic                                                           */

static double num_op(int op, double x, double y)
{
	switch (op) {
	case T_PLUS: return x + y;
	case T_MINUS: return x - y;
	case T_STAR: return x * y;
	case T_SLASH: return x / y;       /* IEEE: 1/0 = inf, 0/0 = nan */
	case T_PERCENT: return fmod(x, y);
	case T_CARET: return pow(x, y);
	case T_EQ: return x == y;
	case T_NE: return x != y;
	case T_LT: return x < y;
	case T_LE: return x <= y;
	case T_GT: return x > y;
	case T_GE: return x >= y;
	}
	return NAN;
}

/* The text of a value inside a string concatenation. */
static int append_text(value v, char **buf, size_t *len)
{
	char tmp[64];
	const char *s;
	size_t n;
	if (v.kind == V_STR) {
		s = as_str(v)->s;
		n = as_str(v)->len;
	} else {
		format_number(tmp, sizeof tmp, v.num);
		s = tmp;
		n = strlen(tmp);
	}
	char *nb = realloc(*buf, *len + n + 1);
	if (!nb)
		return -1;
	memcpy(nb + *len, s, n);
	*len += n;
	nb[*len] = '\0';
	*buf = nb;
	return 0;
}

int ops_binary(dps_interp *in, int op, value a, value b, dps_loc loc, value *out)
{
	if (a.kind == V_NUM && b.kind == V_NUM) {
		*out = value_num(num_op(op, a.num, b.num));
		return 0;
	}
	/* strings: + concatenates (numbers are formatted), comparisons compare */
	if ((a.kind == V_STR || b.kind == V_STR) && (a.kind == V_STR || a.kind == V_NUM)
	    && (b.kind == V_STR || b.kind == V_NUM)) {
		if (op == T_PLUS) {
			double bytes = (double)(a.kind == V_STR ? as_str(a)->len : 0)
			             + (double)(b.kind == V_STR ? as_str(b)->len : 0);
			if (bytes > DPS_MAX_STRING)
				return dps_fail(in, loc, "the string would be longer than the limit of %u bytes", DPS_MAX_STRING);
			if (dps_charge(in, loc, bytes))
				return -1;
			char *buf = NULL;
			size_t len = 0;
			if (append_text(a, &buf, &len) || append_text(b, &buf, &len)) {
				free(buf);
				return dps_fail_oom(in, loc);
			}
			*out = value_str(buf, len);
			free(buf);
			return out->o ? 0 : dps_fail_oom(in, loc);
		}
		if (a.kind == V_STR && b.kind == V_STR && op >= T_EQ && op <= T_GE) {
			int c = strcmp(as_str(a)->s, as_str(b)->s);
			*out = value_num(num_op(op, c, 0));
			return 0;
		}
		if (op == T_EQ || op == T_NE) {
			*out = value_num(op == T_NE);
			return 0;
		}
	}
	if (a.kind == V_LIST || b.kind == V_LIST) {
		size_t na = a.kind == V_LIST ? as_list(a)->n : 0;
		size_t nb = b.kind == V_LIST ? as_list(b)->n : 0;
		if (a.kind == V_LIST && b.kind == V_LIST && na != nb)
			return dps_fail(in, loc, "%s on lists of different lengths (%zu and %zu)", dps_tok_describe(op), na,
			                nb);
		if ((a.kind != V_LIST && a.kind != V_NUM) || (b.kind != V_LIST && b.kind != V_NUM))
			goto bad;
		size_t n = a.kind == V_LIST ? na : nb;
		/* each level charges its own elements: in all, what is touched */
		if (dps_charge(in, loc, (double)n))
			return -1;
		value r = value_list(n);
		if (!r.o)
			return dps_fail_oom(in, loc);
		for (size_t i = 0; i < n; i++) {
			value x = a.kind == V_LIST ? as_list(a)->v[i] : a;
			value y = b.kind == V_LIST ? as_list(b)->v[i] : b;
			value z;
			if (ops_binary(in, op, x, y, loc, &z) || list_push(r, z)) {
				value_unref(r);
				return in->err.msg[0] ? -1 : dps_fail_oom(in, loc);
			}
		}
		*out = r;
		return 0;
	}
	if (op == T_EQ || op == T_NE) {
		*out = value_num(value_equal(a, b) == (op == T_EQ));
		return 0;
	}
bad:
	return dps_fail(in, loc, "%s needs numbers, lists or strings, not %s and %s", dps_tok_describe(op),
	                value_kind_article(a), value_kind_article(b));
}

/* ------------------------------------------------------------------ */
/* Ranges                                                               */

int ops_range_check(dps_interp *in, value v, dps_loc loc, int step)
{
	if (v.kind == V_NUM)
		return 0;
	if (step)
		return dps_fail(in, loc, "a range step must be a number, not %s", value_kind_article(v));
	return dps_fail(in, loc, "a range needs numbers, not %s", value_kind_article(v));
}

int ops_range(dps_interp *in, double a, double h, double b, dps_loc loc, dps_loc hloc, value *out)
{
	if (!isfinite(a) || !isfinite(h) || !isfinite(b))
		return dps_fail(in, loc, "a range needs finite numbers");
	if (h == 0)
		return dps_fail(in, hloc, "the range step is zero");
	if ((b - a) * h < 0)
		return dps_fail(in, hloc, "the range step %g points away from the end %g", h, b);
	/* b counts when within 1e-9 |h| (LANGUAGE.md) */
	double count = floor((b - a) / h + 1e-9) + 1;
	if (count > DPS_MAX_LIST) {
		char shown[64];
		format_count(shown, sizeof shown, count);
		return dps_fail(in, loc, "the range has %s elements, more than the limit %d", shown, DPS_MAX_LIST);
	}
	if (dps_charge(in, loc, count))
		return -1;
	size_t cnt = (size_t)count;
	value r = value_list(cnt);
	if (!r.o)
		return dps_fail_oom(in, loc);
	for (size_t k = 0; k < cnt; k++) {
		double x = a + (double)k * h;
		if (fabs(x - b) <= 1e-9 * fabs(h))
			x = b;
		else if (fabs(x) < 1e-12 * fabs(h))
			x = 0;
		list_push(r, value_num(x));
	}
	*out = r;
	return 0;
}

/* ------------------------------------------------------------------ */
/* Indexing and columns                                                 */

int ops_index_of(dps_interp *in, value iv, size_t n, dps_loc loc, size_t *at)
{
	if (iv.kind != V_NUM)
		return dps_fail(in, loc, "an index must be a number, not %s", value_kind_article(iv));
	double i = iv.num;
	if (i != floor(i) || !isfinite(i))
		return dps_fail(in, loc, "the index %g is not a whole number", i);
	/* -1 is the last, as in Python; 0 is neither end */
	if (i < 0 && -i <= (double)n)
		i += (double)n + 1;
	if (i < 1 || i > (double)n) {
		if (n == 0)
			return dps_fail(in, loc, "index %g is out of range: there is no element", iv.num);
		return dps_fail(in, loc, "index %g is out of range 1..%zu (or -%zu..-1 from the end)", iv.num, n, n);
	}
	*at = (size_t)i - 1;
	return 0;
}

/* A list of 0s and 1s as long as what it indexes picks the elements where
 * it is 1: x[x > 0], t[t.A1 > 0.3] (a comparison of lists gives one).  As
 * indices it could only repeat the first element, or name 0, no element. */
static int is_mask(const dps_list *il, size_t n)
{
	if (il->n != n || n == 0)
		return 0;
	for (size_t k = 0; k < n; k++)
		if (il->v[k].kind != V_NUM || (il->v[k].num != 0 && il->v[k].num != 1))
			return 0;
	return 1;
}

/* The positions (1-based) where mask il is 1, as a new list in *out. */
static int mask_positions(dps_interp *in, const dps_list *il, dps_loc loc, value *out)
{
	size_t count = 0;
	for (size_t k = 0; k < il->n; k++)
		count += il->v[k].num == 1;
	value r = value_list(count);
	if (!r.o)
		return dps_fail_oom(in, loc);
	for (size_t k = 0; k < il->n; k++)
		if (il->v[k].num == 1)
			list_push(r, value_num((double)(k + 1)));
	*out = r;
	return 0;
}

/* x[[1, 3]] or a slice x[2:4]: the rows of a table, the elements of a list. */
static int gather(dps_interp *in, value x, const dps_list *il, size_t n, dps_loc loc, value *out)
{
	if (dps_charge(in, loc, (double)il->n))
		return -1;
	if (x.kind == V_TABLE) {
		dps_table *t = as_table(x);
		dps_table *s = dps_table_new(t->ncols, (const char *const *)t->names);
		if (!s)
			return dps_fail_oom(in, loc);
		for (size_t k = 0; k < il->n; k++) {
			size_t i;
			if (ops_index_of(in, il->v[k], n, loc, &i)) {
				dps_table_free(s);
				return -1;
			}
			if (dps_table_add_row(s, t->data + i * t->ncols)) {
				dps_table_free(s);
				return dps_fail_oom(in, loc);
			}
		}
		*out = value_table(s);
		return out->o ? 0 : dps_fail_oom(in, loc);
	}
	if (x.kind == V_STR)
		return dps_fail(in, loc, "a string cannot be sliced");
	value r = value_list(il->n);
	if (!r.o)
		return dps_fail_oom(in, loc);
	for (size_t k = 0; k < il->n; k++) {
		size_t i;
		if (ops_index_of(in, il->v[k], n, loc, &i)) {
			value_unref(r);
			return -1;
		}
		if (list_too_big(r, as_list(x)->v[i], NULL)) {
			value_unref(r);
			return dps_fail_too_big(in, loc);
		}
		list_push(r, value_ref(as_list(x)->v[i]));
	}
	*out = r;
	return 0;
}

int ops_index(dps_interp *in, value x, value iv, dps_loc loc, value *out)
{
	if (x.kind != V_LIST && x.kind != V_TABLE && x.kind != V_STR)
		return dps_fail(in, loc, "%s cannot be indexed", value_kind_article(x));
	size_t n = x.kind == V_LIST ? as_list(x)->n : x.kind == V_TABLE ? as_table(x)->nrows : as_str(x)->len;
	if (iv.kind == V_LIST && is_mask(as_list(iv), n)) {
		value pos;
		if (mask_positions(in, as_list(iv), loc, &pos))
			return -1;
		int rc = gather(in, x, as_list(pos), n, loc, out);
		value_unref(pos);
		return rc;
	}
	if (iv.kind == V_LIST)
		return gather(in, x, as_list(iv), n, loc, out);
	size_t i;
	if (ops_index_of(in, iv, n, loc, &i))
		return -1;
	if (x.kind == V_LIST)
		*out = value_ref(as_list(x)->v[i]);
	else if (x.kind == V_STR)
		*out = value_str(as_str(x)->s + i, 1);
	else
		*out = value_row(x, i);
	return out->kind == V_NONE ? dps_fail_oom(in, loc) : 0;
}

static void column_names(const dps_table *t, char *buf, size_t n)
{
	size_t used = 0;
	buf[0] = '\0';
	for (size_t j = 0; j < t->ncols && used + 2 < n; j++)
		used += (size_t)snprintf(buf + used, n - used, "%s%s", j ? " " : "", t->names[j]);
}

int ops_member(dps_interp *in, value x, const char *name, dps_loc loc, value *out)
{
	const dps_table *t;
	if (x.kind == V_TABLE)
		t = as_table(x);
	else if (x.kind == V_ROW)
		t = as_table(as_row(x)->table);
	else
		return dps_fail(in, loc, "%s has no columns (only tables and rows have '.%s')", value_kind_article(x),
		                name);
	long j = dps_table_col(t, name);
	if (j < 0) {
		char names[256];
		column_names(t, names, sizeof names);
		return dps_fail(in, loc, "no column '%s' (columns: %s)", name, names);
	}
	if (x.kind == V_ROW) {
		*out = value_num(dps_table_get(t, as_row(x)->i, (size_t)j));
		return 0;
	}
	if (dps_charge(in, loc, (double)t->nrows))
		return -1;
	value r = value_list(t->nrows);
	if (!r.o)
		return dps_fail_oom(in, loc);
	for (size_t i = 0; i < t->nrows; i++)
		list_push(r, value_num(dps_table_get(t, i, (size_t)j)));
	*out = r;
	return 0;
}
