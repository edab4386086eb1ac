/* eval.c: the tree-walking evaluator: statements, expressions, calls of
 * user functions and built-ins, includes.  Every runtime error is located
 * at the node that caused it. */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "lang/command.h"
#include "lang/eval.h"
#include "lang/format.h"
#include "lang/lex.h"
#include "lang/parse.h"
#include "lang/print.h"
#include "lang/readfile.h"
#include "lang/scriptpath.h"
#include "lang/scope.h"

volatile sig_atomic_t dps_interrupt_flag;

typedef enum { EX_OK, EX_ERR, EX_BREAK, EX_CONTINUE, EX_RETURN, EX_QUIT } exec_status;

typedef struct {
	value retval;          /* EX_RETURN */
	dps_loc flow_loc;      /* where a break/continue/return stood */
} flow;

static int eval(dps_interp *in, const dps_node *n, value *out);
static exec_status exec_block(dps_interp *in, const dps_node *b, flow *fl);

/* An error raised while Ctrl-C is pending (a blocked open of a FIFO that
 * the signal ended, a command stopped part way) counts as interrupted:
 * the run ends with status 130. */
int dps_fail(dps_interp *in, dps_loc loc, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	dps_error_vset(&in->err, loc, fmt, ap);
	va_end(ap);
	in->err.interrupted = dps_interrupt_flag != 0;
	return -1;
}

int dps_charge(dps_interp *in, dps_loc loc, double units)
{
	in->work_used += units;
	if (in->work_limit > 0 && in->work_used > in->work_limit)
		return dps_fail(in, loc, "work limit reached (%g units)", in->work_limit);
	return 0;
}

static int oom(dps_interp *in, dps_loc loc)
{
	return dps_fail(in, loc, "out of memory");
}

static int too_big(dps_interp *in, dps_loc loc)
{
	return dps_fail(in, loc, "the list would hold more than %d elements, counting those of the lists inside it",
	                DPS_MAX_LIST);
}

static int too_deep(dps_interp *in, dps_loc loc)
{
	return dps_fail(in, loc, "lists nested too deeply (at most %d levels)", DPS_MAX_LIST_NESTING);
}

static int interrupted(dps_interp *in, dps_loc loc)
{
	if (!dps_interrupt_flag)
		return 0;
	dps_fail(in, loc, "interrupted");
	return 1;
}

/* ------------------------------------------------------------------ */
/* Variables                                                            */

int dps_get_var(dps_interp *in, const char *name, value *out)
{
	value *v = scope_get(in->scope, name);
	if (!v && in->scope != in->globals)
		v = scope_get(in->globals, name);
	if (!v)
		return -1;
	*out = *v;
	return 0;
}

int dps_set_var(dps_interp *in, const char *name, value v)
{
	return scope_set(in->scope, name, v);
}

void dps_each_var(dps_interp *in, void (*visit)(const char *name, void *ud), void *ud)
{
	for (size_t i = 0; i < in->globals->cap; i++)
		if (in->globals->keys[i])
			visit(in->globals->keys[i], ud);
}

static value script_arg(const char *s)
{
	char *end;
	errno = 0;
	double x = strtod(s, &end);
	if (*s && *end == '\0' && errno == 0)
		return value_num(x);
	return value_strz(s);
}

dps_interp *dps_interp_new(int argc, char **argv)
{
	dps_interp *in = calloc(1, sizeof *in);
	if (!in || !(in->globals = scope_new())) {
		free(in);
		return NULL;
	}
	in->scope = in->globals;
	in->out = stdout;
	in->text = stdout;
	value args = value_list((size_t)argc);
	for (int i = 0; i < argc && args.o; i++)
		list_push(args, script_arg(argv[i]));
	static const struct { const char *name; double v; } init[] = {
		{"mu", 1}, {"lambda", 1}, {"rtol", DPS_RTOL_DEFAULT}, {"atol", DPS_ATOL_DEFAULT},
		{"pi", DPS_PI}, {"e", M_E}, {"nan", NAN}, {"inf", INFINITY},
	};
	int bad = !args.o;
	for (size_t i = 0; i < sizeof init / sizeof init[0]; i++)
		bad |= scope_set(in->globals, init[i].name, value_num(init[i].v));
	bad |= scope_set(in->globals, "args", args);
	if (bad) {
		dps_interp_free(in);
		return NULL;
	}
	return in;
}

void dps_interp_free(dps_interp *in)
{
	if (!in)
		return;
	scope_free(in->globals);
	free(in->included);
	free(in);
}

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

static const char *op_text(int op)
{
	return dps_tok_describe(op);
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

static int arith(dps_interp *in, int op, value a, value b, dps_loc loc, value *out)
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
				return oom(in, loc);
			}
			*out = value_str(buf, len);
			free(buf);
			return out->o ? 0 : oom(in, loc);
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
			return dps_fail(in, loc, "%s on lists of different lengths (%zu and %zu)", op_text(op), na, nb);
		if ((a.kind != V_LIST && a.kind != V_NUM) || (b.kind != V_LIST && b.kind != V_NUM))
			goto bad;
		size_t n = a.kind == V_LIST ? na : nb;
		/* each level charges its own elements: in all, what is touched */
		if (dps_charge(in, loc, (double)n))
			return -1;
		value r = value_list(n);
		if (!r.o)
			return oom(in, loc);
		for (size_t i = 0; i < n; i++) {
			value x = a.kind == V_LIST ? as_list(a)->v[i] : a;
			value y = b.kind == V_LIST ? as_list(b)->v[i] : b;
			value z;
			if (arith(in, op, x, y, loc, &z) || list_push(r, z)) {
				value_unref(r);
				return in->err.msg[0] ? -1 : oom(in, loc);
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
	return dps_fail(in, loc, "%s needs numbers, lists or strings, not %s and %s", op_text(op),
	                value_kind_article(a), value_kind_article(b));
}

/* ------------------------------------------------------------------ */
/* Ranges, indexing, members                                            */

static int make_range(dps_interp *in, const dps_node *n, value *out)
{
	value va, vh = value_num(1), vb;
	if (eval(in, n->a, &va))
		return -1;
	if (va.kind != V_NUM) {
		value_unref(va);
		return dps_fail(in, n->a->loc, "a range needs numbers, not %s", value_kind_article(va));
	}
	if (n->b) {
		if (eval(in, n->b, &vh))
			return -1;
		if (vh.kind != V_NUM) {
			value_unref(vh);
			return dps_fail(in, n->b->loc, "a range step must be a number, not %s", value_kind_article(vh));
		}
	}
	if (eval(in, n->c, &vb))
		return -1;
	if (vb.kind != V_NUM) {
		value_unref(vb);
		return dps_fail(in, n->c->loc, "a range needs numbers, not %s", value_kind_article(vb));
	}
	double a = va.num, h = vh.num, b = vb.num;
	if (!isfinite(a) || !isfinite(h) || !isfinite(b))
		return dps_fail(in, n->loc, "a range needs finite numbers");
	if (h == 0)
		return dps_fail(in, n->b ? n->b->loc : n->loc, "the range step is zero");
	if ((b - a) * h < 0)
		return dps_fail(in, n->b ? n->b->loc : n->loc,
		                "the range step %g points away from the end %g", h, b);
	/* b counts when within 1e-9 |h| (LANGUAGE.md) */
	double count = floor((b - a) / h + 1e-9) + 1;
	if (count > DPS_MAX_LIST)
		return dps_fail(in, n->loc, "the range has %.0f elements, more than the limit %d", count, DPS_MAX_LIST);
	if (dps_charge(in, n->loc, count))
		return -1;
	size_t cnt = (size_t)count;
	value r = value_list(cnt);
	if (!r.o)
		return oom(in, n->loc);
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

/* A 1-based index i into n elements, checked. */
static int index_of(dps_interp *in, value iv, size_t n, dps_loc loc, size_t *out)
{
	if (iv.kind != V_NUM)
		return dps_fail(in, loc, "an index must be a number, not %s", value_kind_article(iv));
	double i = iv.num;
	if (i != floor(i) || !isfinite(i))
		return dps_fail(in, loc, "the index %g is not a whole number", i);
	if (i < 1 || i > (double)n)
		return dps_fail(in, loc, "index %g is out of range 1..%zu", i, n);
	*out = (size_t)i - 1;
	return 0;
}

static int index_value(dps_interp *in, value x, value iv, dps_loc loc, value *out)
{
	if (x.kind != V_LIST && x.kind != V_TABLE && x.kind != V_STR)
		return dps_fail(in, loc, "%s cannot be indexed", value_kind_article(x));
	size_t n = x.kind == V_LIST ? as_list(x)->n : x.kind == V_TABLE ? as_table(x)->nrows : as_str(x)->len;
	if (iv.kind == V_LIST) {
		/* gather: x[[1, 3]] or a slice x[2:4] */
		dps_list *il = as_list(iv);
		if (dps_charge(in, loc, (double)il->n))
			return -1;
		if (x.kind == V_TABLE) {
			dps_table *t = as_table(x);
			dps_table *s = dps_table_new(t->ncols, (const char *const *)t->names);
			if (!s)
				return oom(in, loc);
			for (size_t k = 0; k < il->n; k++) {
				size_t i;
				if (index_of(in, il->v[k], n, loc, &i)) {
					dps_table_free(s);
					return -1;
				}
				if (dps_table_add_row(s, t->data + i * t->ncols)) {
					dps_table_free(s);
					return oom(in, loc);
				}
			}
			*out = value_table(s);
			return out->o ? 0 : oom(in, loc);
		}
		if (x.kind == V_STR)
			return dps_fail(in, loc, "a string cannot be sliced");
		value r = value_list(il->n);
		if (!r.o)
			return oom(in, loc);
		for (size_t k = 0; k < il->n; k++) {
			size_t i;
			if (index_of(in, il->v[k], n, loc, &i)) {
				value_unref(r);
				return -1;
			}
			if (list_too_big(r, as_list(x)->v[i], NULL)) {
				value_unref(r);
				return too_big(in, loc);
			}
			list_push(r, value_ref(as_list(x)->v[i]));
		}
		*out = r;
		return 0;
	}
	size_t i;
	if (index_of(in, iv, n, loc, &i))
		return -1;
	if (x.kind == V_LIST)
		*out = value_ref(as_list(x)->v[i]);
	else if (x.kind == V_STR)
		*out = value_str(as_str(x)->s + i, 1);
	else
		*out = value_row(x, i);
	return out->kind == V_NONE ? oom(in, loc) : 0;
}

static int column_names(const dps_table *t, char *buf, size_t n)
{
	size_t used = 0;
	buf[0] = '\0';
	for (size_t j = 0; j < t->ncols && used + 2 < n; j++)
		used += (size_t)snprintf(buf + used, n - used, "%s%s", j ? " " : "", t->names[j]);
	return 0;
}

static int member(dps_interp *in, value x, const dps_node *n, value *out)
{
	const dps_table *t;
	if (x.kind == V_TABLE)
		t = as_table(x);
	else if (x.kind == V_ROW)
		t = as_table(as_row(x)->table);
	else
		return dps_fail(in, n->loc, "%s has no columns (only tables and rows have '.%s')",
		                value_kind_article(x), n->str);
	long j = dps_table_col(t, n->str);
	if (j < 0) {
		char names[256];
		column_names(t, names, sizeof names);
		return dps_fail(in, n->loc, "no column '%s' (columns: %s)", n->str, names);
	}
	if (x.kind == V_ROW) {
		*out = value_num(dps_table_get(t, as_row(x)->i, (size_t)j));
		return 0;
	}
	if (dps_charge(in, n->loc, (double)t->nrows))
		return -1;
	value r = value_list(t->nrows);
	if (!r.o)
		return oom(in, n->loc);
	for (size_t i = 0; i < t->nrows; i++)
		list_push(r, value_num(dps_table_get(t, i, (size_t)j)));
	*out = r;
	return 0;
}

/* ------------------------------------------------------------------ */
/* Calls                                                                */

typedef struct {
	value *v;
	const char **name;
	dps_loc *loc;
	size_t n;
} arglist;

static void args_free(arglist *a)
{
	for (size_t i = 0; i < a->n; i++)
		value_unref(a->v[i]);
	free(a->v);
	free(a->name);
	free(a->loc);
}

static int eval_args(dps_interp *in, const dps_node *call, arglist *a)
{
	a->n = 0;
	a->v = calloc(call->n ? call->n : 1, sizeof *a->v);
	a->name = calloc(call->n ? call->n : 1, sizeof *a->name);
	a->loc = calloc(call->n ? call->n : 1, sizeof *a->loc);
	if (!a->v || !a->name || !a->loc) {
		args_free(a);
		return oom(in, call->loc);
	}
	for (size_t i = 0; i < call->n; i++) {
		if (eval(in, call->items[i], &a->v[i])) {
			args_free(a);
			return -1;
		}
		a->n++;
		a->name[i] = call->names[i];
		a->loc[i] = call->names[i] ? call->name_locs[i] : call->items[i]->loc;
	}
	return 0;
}

static int call_user(dps_interp *in, const dps_func *fn, dps_loc loc, arglist *a, value *out)
{
	const dps_node *def = fn->def;
	if (in->depth >= DPS_MAX_CALL_DEPTH)
		return dps_fail(in, loc, "recursion too deep: more than %d nested calls of functions",
		                DPS_MAX_CALL_DEPTH);
	if (interrupted(in, loc))
		return -1;
	size_t np = def->n;
	value *bound = calloc(np ? np : 1, sizeof *bound);
	char *given = calloc(np ? np : 1, 1);
	dps_scope *locals = scope_new();
	dps_scope *saved = in->scope;
	dps_arena *saved_arena = in->arena;
	in->arena = fn->arena;   /* a def in the body keeps the body's tree */
	int rc = -1;
	if (!bound || !given || !locals) {
		oom(in, loc);
		goto done;
	}
	size_t pos = 0;
	for (size_t i = 0; i < a->n; i++) {
		size_t k;
		if (a->name[i]) {
			long at = dps_name_index_find(def->params, def->names, a->name[i]);
			k = at < 0 ? np : (size_t)at;
			if (k == np) {
				dps_fail(in, a->loc[i], "%s() has no parameter '%s'", def->str, a->name[i]);
				goto done;
			}
		} else if ((k = pos++) >= np) {
			dps_fail(in, a->loc[i], "%s() takes %zu argument%s, got more", def->str, np, np == 1 ? "" : "s");
			goto done;
		}
		if (given[k]) {
			dps_fail(in, a->loc[i], "%s(): '%s' is given twice", def->str, def->names[k]);
			goto done;
		}
		given[k] = 1;
		bound[k] = value_ref(a->v[i]);
	}
	for (size_t k = 0; k < np; k++) {
		value v = bound[k];
		bound[k] = VNONE;
		if (!given[k]) {
			if (!def->items[k]) {
				dps_fail(in, loc, "%s(): missing argument '%s'", def->str, def->names[k]);
				goto done;
			}
			in->scope = locals;   /* a default may use earlier parameters */
			int bad = eval(in, def->items[k], &v);
			in->scope = saved;
			if (bad)
				goto done;
		}
		if (scope_set(locals, def->names[k], v)) {
			oom(in, loc);
			goto done;
		}
	}
	in->scope = locals;
	in->depth++;
	int saved_block = in->block_depth;
	in->block_depth = 1;
	flow fl = {VNONE, {0}};
	exec_status st = exec_block(in, def->a, &fl);
	in->block_depth = saved_block;
	in->depth--;
	in->scope = saved;
	if (st == EX_ERR)
		goto done;
	if (st == EX_BREAK || st == EX_CONTINUE) {
		dps_fail(in, fl.flow_loc, "'%s' outside a loop", st == EX_BREAK ? "break" : "continue");
		goto done;
	}
	*out = st == EX_RETURN ? fl.retval : VNONE;
	rc = 0;
done:
	in->arena = saved_arena;
	for (size_t k = 0; bound && k < np; k++)
		value_unref(bound[k]);
	free(bound);
	free(given);
	scope_free(locals);
	return rc;
}

int call_error(dps_call *c, int i, const char *fmt, ...)
{
	char msg[400];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	dps_loc loc = i >= 0 ? c->arg_loc[i] : c->loc;
	return dps_fail(c->in, loc, "%s: %s", c->b->name, msg);
}

double call_num(const dps_call *c, int i)
{
	return c->arg[i].num;
}

dps_list *call_list(const dps_call *c, int i)
{
	return as_list(c->arg[i]);
}

const char *call_str(const dps_call *c, int i)
{
	return as_str(c->arg[i])->s;
}

static const char *ptype_article(dps_ptype t)
{
	switch (t) {
	case P_NUM: return "a number";
	case P_INT: return "a whole number";
	case P_NUMLIST: return "a number or a list of numbers";
	case P_LIST: return "a list";
	case P_STR: return "a string";
	case P_TABLE: return "a table";
	default: return "a value";
	}
}

/* Check and convert argument i to its parameter's type. */
static int coerce(dps_call *c, int i)
{
	const dps_param *p = &c->b->params[i];
	value v = c->arg[i];
	int finite_only = c->b->is_command;
	switch (p->type) {
	case P_ANY:
		return 0;
	case P_NUM:
	case P_INT:
		if (v.kind != V_NUM)
			return call_error(c, i, "%s must be %s, not %s", p->name, ptype_article(p->type), value_kind_article(v));
		if (finite_only && !isfinite(v.num))
			return call_error(c, i, "%s must be finite (it is %s)", p->name, isnan(v.num) ? "nan" : "inf");
		if (p->type == P_INT && (v.num != floor(v.num) || fabs(v.num) > 1e15))
			return call_error(c, i, "%s must be a whole number (it is %g)", p->name, v.num);
		return 0;
	case P_NUMLIST:
		if (v.kind == V_NUM) {
			value l = value_list(1);
			if (!l.o)
				return oom(c->in, c->arg_loc[i]);
			list_push(l, v);
			c->arg[i] = l;
			v = l;
		}
		if (v.kind != V_LIST)
			return call_error(c, i, "%s must be %s, not %s", p->name, ptype_article(p->type), value_kind_article(v));
		for (size_t k = 0; k < as_list(v)->n; k++) {
			value e = as_list(v)->v[k];
			if (e.kind != V_NUM)
				return call_error(c, i, "%s must be a list of numbers, but element %zu is %s", p->name, k + 1,
				                  value_kind_article(e));
			if (finite_only && !isfinite(e.num))
				return call_error(c, i, "%s must be finite, but element %zu is %s", p->name, k + 1,
				                  isnan(e.num) ? "nan" : "inf");
		}
		if (as_list(v)->n == 0)
			return call_error(c, i, "%s is an empty list", p->name);
		return 0;
	case P_LIST:
		return v.kind == V_LIST ? 0 : call_error(c, i, "%s must be a list, not %s", p->name, value_kind_article(v));
	case P_STR:
		return v.kind == V_STR ? 0 : call_error(c, i, "%s must be a string, not %s", p->name, value_kind_article(v));
	case P_TABLE:
		return v.kind == V_TABLE ? 0 : call_error(c, i, "%s must be a table, not %s", p->name, value_kind_article(v));
	}
	return 0;
}

static value default_value(const dps_param *p)
{
	if (p->type == P_STR)
		return value_strz(p->def);
	return value_num(strtod(p->def, NULL));
}

static int call_builtin(dps_interp *in, const dps_builtin *b, dps_loc loc, arglist *a, value *out)
{
	/* named as when the command itself sees it, whether Ctrl-C came while
	 * its arguments were made or while it ran */
	if (dps_interrupt_flag)
		return dps_fail(in, loc, "%s: interrupted", b->name);
	int np = b->nparams;
	dps_call c = {.in = in, .b = b, .loc = loc};
	if (b->variadic) {
		c.nextra = a->n;
		c.extra = a->v;
		c.extra_name = a->name;
		c.extra_loc = a->loc;
	}
	value argv[16];
	dps_loc argl[16];
	int given[16] = {0};
	if (np > 16)
		return dps_fail(in, loc, "internal: too many parameters");
	c.arg = argv;
	c.arg_loc = argl;
	c.given = given;
	for (int k = 0; k < np; k++) {
		argv[k] = VNONE;
		argl[k] = loc;
	}
	double size = 0;
	for (size_t i = 0; i < a->n; i++)
		size += (double)value_elements(a->v[i]);
	if (dps_charge(in, loc, size))
		return -1;
	int rc = -1;
	if (!b->variadic) {
		int pos = 0;
		for (size_t i = 0; i < a->n; i++) {
			int k;
			if (a->name[i]) {
				for (k = 0; k < np && strcmp(b->params[k].name, a->name[i]) != 0; k++)
					;
				if (k == np) {
					char names[200] = "";
					size_t used = 0;
					for (int j = 0; j < np && used + 2 < sizeof names; j++)
						used += (size_t)snprintf(names + used, sizeof names - used, "%s%s", j ? ", " : "", b->params[j].name);
					if (np)
						dps_fail(in, a->loc[i], "%s: unknown argument '%s' (it takes %s)", b->name, a->name[i], names);
					else
						dps_fail(in, a->loc[i], "%s: unknown argument '%s' (it takes none)", b->name, a->name[i]);
					goto done;
				}
			} else {
				k = pos++;
				if (k >= np) {
					dps_fail(in, a->loc[i], "%s: too many arguments (it takes %d)", b->name, np);
					goto done;
				}
			}
			if (given[k]) {
				dps_fail(in, a->loc[i], "%s: argument '%s' is given twice", b->name, b->params[k].name);
				goto done;
			}
			given[k] = 1;
			argv[k] = value_ref(a->v[i]);
			argl[k] = a->loc[i];
		}
		for (int k = 0; k < np; k++) {
			if (!given[k]) {
				if (!b->params[k].def) {
					dps_fail(in, loc, "%s: missing argument '%s'", b->name, b->params[k].name);
					goto done;
				}
				argv[k] = default_value(&b->params[k]);
			}
			if (coerce(&c, k))
				goto done;
		}
	}
	*out = VNONE;
	rc = b->fn(&c, out);
	if (rc == 0 && interrupted(in, loc)) {
		value_unref(*out);
		*out = VNONE;
		rc = -1;
	}
done:
	for (int k = 0; k < np; k++)
		value_unref(argv[k]);
	return rc;
}

static int call_value(dps_interp *in, value f, dps_loc loc, arglist *a, value *out)
{
	if (f.kind == V_FUNC)
		return call_user(in, (const dps_func *)f.o, loc, a, out);
	if (f.kind == V_BUILTIN)
		return call_builtin(in, ((dps_builtinval *)f.o)->b, loc, a, out);
	return dps_fail(in, loc, "%s cannot be called", value_kind_article(f));
}

/* ------------------------------------------------------------------ */
/* Expressions                                                          */

static int lookup(dps_interp *in, const dps_node *n, value *out)
{
	value v;
	if (dps_get_var(in, n->str, &v) == 0) {
		*out = value_ref(v);
		return 0;
	}
	const dps_builtin *b = dps_builtin_find(n->str);
	if (b) {
		*out = value_builtin(b);
		return out->o ? 0 : oom(in, n->loc);
	}
	return dps_fail(in, n->loc, "unknown name '%s'", n->str);
}

static int condition(dps_interp *in, const dps_node *n, int *truth)
{
	value v;
	if (eval(in, n, &v))
		return -1;
	if (v.kind == V_LIST) {
		value_unref(v);
		return dps_fail(in, n->loc, "a list is not a condition: use all(...) or any(...)");
	}
	*truth = value_truthy(v);
	value_unref(v);
	return 0;
}

static int eval_node(dps_interp *in, const dps_node *n, value *out)
{
	value a, b;
	int t;
	switch (n->kind) {
	case N_NUM:
		*out = value_num(n->num);
		return 0;
	case N_STR:
		*out = value_str(n->str, n->len);
		return out->o ? 0 : oom(in, n->loc);
	case N_NONE:
		*out = VNONE;
		return 0;
	case N_NAME:
		return lookup(in, n, out);
	case N_LIST: {
		if (n->n > DPS_MAX_LIST)
			return dps_fail(in, n->loc, "list too long");
		if (dps_charge(in, n->loc, (double)n->n))
			return -1;
		value r = value_list(n->n);
		if (!r.o)
			return oom(in, n->loc);
		for (size_t i = 0; i < n->n; i++) {
			if (eval(in, n->items[i], &a)) {
				value_unref(r);
				return -1;
			}
			if (list_too_deep(a) || list_too_big(r, a, NULL)) {
				int deep = list_too_deep(a);
				value_unref(a);
				value_unref(r);
				return deep ? too_deep(in, n->items[i]->loc) : too_big(in, n->items[i]->loc);
			}
			list_push(r, a);
		}
		*out = r;
		return 0;
	}
	case N_RANGE:
		return make_range(in, n, out);
	case N_NEG:
		if (eval(in, n->a, &a))
			return -1;
		if (a.kind == V_NUM) {
			*out = value_num(-a.num);
			return 0;
		}
		if (a.kind != V_LIST) {
			dps_fail(in, n->loc, "'-' needs a number or a list, not %s", value_kind_article(a));
			value_unref(a);
			return -1;
		}
		t = arith(in, T_STAR, a, value_num(-1), n->loc, out);
		value_unref(a);
		return t;
	case N_NOT:
		if (condition(in, n->a, &t))
			return -1;
		*out = value_num(!t);
		return 0;
	case N_AND:
	case N_OR:
		if (condition(in, n->a, &t))
			return -1;
		if ((n->kind == N_AND) != t) {
			*out = value_num(t);
			return 0;
		}
		if (condition(in, n->b, &t))
			return -1;
		*out = value_num(t);
		return 0;
	case N_BINOP:
		if (eval(in, n->a, &a))
			return -1;
		if (eval(in, n->b, &b)) {
			value_unref(a);
			return -1;
		}
		t = arith(in, n->op, a, b, n->loc, out);
		value_unref(a);
		value_unref(b);
		return t;
	case N_INDEX:
		if (eval(in, n->a, &a))
			return -1;
		if (eval(in, n->b, &b)) {
			value_unref(a);
			return -1;
		}
		t = index_value(in, a, b, n->b->loc, out);
		value_unref(a);
		value_unref(b);
		return t;
	case N_MEMBER:
		if (eval(in, n->a, &a))
			return -1;
		t = member(in, a, n, out);
		value_unref(a);
		return t;
	case N_CALL: {
		if (eval(in, n->a, &a))
			return -1;
		arglist args;
		if (eval_args(in, n, &args)) {
			value_unref(a);
			return -1;
		}
		dps_loc loc = n->a->loc;
		t = call_value(in, a, loc, &args, out);
		args_free(&args);
		value_unref(a);
		return t;
	}
	default:
		return dps_fail(in, n->loc, "internal: not an expression");
	}
}

/* The evaluator recurses once per level of the tree: long chains like
 * 1+1+...+1 are as deep as they are long, so the depth is bounded here. */
static int eval(dps_interp *in, const dps_node *n, value *out)
{
	if (in->eval_depth >= DPS_MAX_EVAL_DEPTH)
		return dps_fail(in, n->loc, "the expression is nested too deeply (more than %d levels)",
		                DPS_MAX_EVAL_DEPTH);
	in->eval_depth++;
	int rc = eval_node(in, n, out);
	in->eval_depth--;
	return rc;
}

/* ------------------------------------------------------------------ */
/* Output                                                               */

/* A write that failed (a full disk, /dev/full) is an error of the
 * statement that wrote: nothing is reported as done that was not written.
 * The streams are flushed here, at the end of every statement that
 * prints, so that the failure is seen while its errno is known. */
static int output_check(dps_interp *in, dps_loc loc)
{
	FILE *const streams[2] = {in->out, in->text};
	for (int k = 0; k < 2; k++) {
		FILE *f = streams[k];
		errno = 0;
		if (fflush(f) == 0 && !ferror(f))
			continue;
		int e = errno;
		clearerr(f);
		const char *name = f == stdout ? "standard output" : f == stderr ? "standard error" : "the output";
		if (e)
			return dps_fail(in, loc, "cannot write to %s: %s", name, strerror(e));
		return dps_fail(in, loc, "cannot write to %s", name);
	}
	return 0;
}

/* Printing stopped part way: by Ctrl-C, or by a failed write. */
static int output_stopped(dps_interp *in, dps_loc loc)
{
	if (interrupted(in, loc))
		return -1;
	return output_check(in, loc) ? -1 : dps_fail(in, loc, "cannot write the output");
}

static int emit_table(dps_interp *in, dps_loc loc, const dps_table *t, size_t from, size_t to)
{
	int stopped;
	if (in->tsv) {
		if (in->tables_written++)
			fputc('\n', in->out);   /* a blank line between tables */
		dps_table rows = *t;
		rows.data = t->data + from * t->ncols;
		rows.nrows = to - from;
		stopped = table_print_tsv(in->out, &rows);
	} else {
		stopped = table_print(in->out, t, from, to, in->interactive ? TABLE_ELIDE : TABLE_ALL);
	}
	return stopped ? output_stopped(in, loc) : 0;
}

/* Show a value the way a statement prints it: tables to the table stream. */
static int emit_value(dps_interp *in, dps_loc loc, value v)
{
	if (v.kind == V_TABLE)
		return emit_table(in, loc, as_table(v), 0, as_table(v)->nrows);
	if (v.kind == V_ROW)
		return emit_table(in, loc, as_table(as_row(v)->table), as_row(v)->i, as_row(v)->i + 1);
	if (value_print(in->text, v))
		return output_stopped(in, loc);
	fputc('\n', in->text);
	return 0;
}

/* ------------------------------------------------------------------ */
/* Statements                                                           */

static int assign(dps_interp *in, const dps_node *n)
{
	value v;
	if (eval(in, n->b, &v))
		return -1;
	const dps_node *target = n->a;
	if (target->kind == N_NAME) {
		if (dps_builtin_find(target->str) && dps_builtin_find(target->str)->is_command) {
			value_unref(v);
			return dps_fail(in, target->loc, "'%s' is a command and cannot be assigned to", target->str);
		}
		if (dps_set_var(in, target->str, v))
			return oom(in, n->loc);
		return 0;
	}
	/* x[i] = v on a list variable */
	if (target->a->kind != N_NAME) {
		value_unref(v);
		return dps_fail(in, target->loc, "only an element of a list variable can be assigned to");
	}
	/* the list is changed where reading x would find it: a local, else the global */
	value *slot = scope_get(in->scope, target->a->str);
	if (!slot && in->scope != in->globals)
		slot = scope_get(in->globals, target->a->str);
	if (!slot) {
		value_unref(v);
		return dps_fail(in, target->a->loc, "unknown name '%s'", target->a->str);
	}
	if (slot->kind != V_LIST) {
		value_unref(v);
		return dps_fail(in, target->a->loc, "'%s' is %s, not a list", target->a->str, value_kind_article(*slot));
	}
	value iv;
	if (eval(in, target->b, &iv)) {
		value_unref(v);
		return -1;
	}
	size_t i;
	int rc = index_of(in, iv, as_list(*slot)->n, target->b->loc, &i);
	value_unref(iv);
	if (rc) {
		value_unref(v);
		return -1;
	}
	if (slot->o->refs > 1) {
		/* copy on write: other holders keep the old list */
		dps_list *old = as_list(*slot);
		value c = value_list(old->n);
		if (!c.o) {
			value_unref(v);
			return oom(in, n->loc);
		}
		for (size_t k = 0; k < old->n; k++)
			list_push(c, value_ref(old->v[k]));
		value_unref(*slot);
		*slot = c;
	}
	if (list_too_deep(v) || list_too_big(*slot, v, &as_list(*slot)->v[i])) {
		int deep = list_too_deep(v);
		value_unref(v);
		return deep ? too_deep(in, n->b->loc) : too_big(in, n->b->loc);
	}
	list_set(*slot, i, v);
	return 0;
}

static exec_status exec(dps_interp *in, const dps_node *n, flow *fl);

static exec_status exec_loop_body(dps_interp *in, const dps_node *body, flow *fl, int *stop)
{
	*stop = 1;
	if (dps_charge(in, body->loc, 1))
		return EX_ERR;
	exec_status st = exec_block(in, body, fl);
	*stop = 0;
	if (st == EX_BREAK) {
		*stop = 1;
		return EX_OK;
	}
	if (st == EX_CONTINUE)
		return EX_OK;
	if (st != EX_OK)
		*stop = 1;
	return st;
}

static exec_status exec_for(dps_interp *in, const dps_node *n, flow *fl)
{
	value it;
	if (eval(in, n->a, &it))
		return EX_ERR;
	if (it.kind != V_LIST && it.kind != V_TABLE) {
		dps_fail(in, n->a->loc, "'for' needs a list or a table, not %s", value_kind_article(it));
		value_unref(it);
		return EX_ERR;
	}
	size_t count = it.kind == V_LIST ? as_list(it)->n : as_table(it)->nrows;
	exec_status st = EX_OK;
	for (size_t i = 0; i < count; i++) {
		if (interrupted(in, n->loc)) {
			st = EX_ERR;
			break;
		}
		value v = it.kind == V_LIST ? value_ref(as_list(it)->v[i]) : value_row(it, i);
		if (dps_set_var(in, n->str, v)) {
			oom(in, n->loc);
			st = EX_ERR;
			break;
		}
		int stop;
		st = exec_loop_body(in, n->b, fl, &stop);
		if (stop)
			break;
	}
	value_unref(it);
	return st;
}

static exec_status exec_while(dps_interp *in, const dps_node *n, flow *fl)
{
	for (;;) {
		int t;
		if (interrupted(in, n->loc) || condition(in, n->a, &t))
			return EX_ERR;
		if (!t)
			return EX_OK;
		int stop;
		exec_status st = exec_loop_body(in, n->b, fl, &stop);
		if (stop)
			return st;
	}
}

static int exec_print(dps_interp *in, const dps_node *n)
{
	int pending = 0;
	for (size_t i = 0; i < n->n; i++) {
		value v;
		if (eval(in, n->items[i], &v))
			return -1;
		int rc;
		if (v.kind == V_TABLE || v.kind == V_ROW) {
			if (pending)
				fputc('\n', in->text);
			pending = 0;
			fflush(in->text);   /* before the table, which may go to another stream */
			rc = emit_value(in, n->loc, v);
		} else {
			if (pending)
				fputc(' ', in->text);
			rc = value_print(in->text, v) ? output_stopped(in, n->loc) : 0;
			pending = 1;
		}
		value_unref(v);
		if (rc)
			return -1;
	}
	if (pending || n->n == 0)
		fputc('\n', in->text);
	return 0;
}

static int exec_printf(dps_interp *in, const dps_node *n)
{
	arglist a;
	dps_node fake = *n;
	if (eval_args(in, &fake, &a))
		return -1;
	char *s = NULL;
	size_t len = 0;
	int rc = dps_format(in, n->items[0]->loc, a.v, a.n, &s, &len);
	if (rc == 0)
		fwrite(s, 1, len, in->text);
	free(s);
	args_free(&a);
	return rc;
}

static int exec_assert(dps_interp *in, const dps_node *n)
{
	int t;
	if (condition(in, n->a, &t))
		return -1;
	if (t)
		return 0;
	if (!n->b)
		return dps_fail(in, n->loc, "assertion failed");
	value m;
	if (eval(in, n->b, &m))
		return -1;
	char buf[400];
	if (m.kind == V_STR)
		snprintf(buf, sizeof buf, "%s", as_str(m)->s);
	else if (m.kind == V_NUM)
		format_number(buf, sizeof buf, m.num);
	else
		snprintf(buf, sizeof buf, "%s", value_kind_article(m));
	value_unref(m);
	return dps_fail(in, n->loc, "assertion failed: %s", buf);
}

/* A file included before: its source, and whether its syntax is known to
 * be right (then an include in a loop parses it once per run, not twice). */
typedef struct dps_included {
	const dps_source *src;
	int checked;
} included;

/* The entry of a file included before when it still holds the same text,
 * else a new one: sources are kept until exit for the diagnostics that
 * quote them, so each text is kept once.  NULL on no memory. */
static included *included_source(dps_interp *in, const char *name, const char *real, const char *text,
                                 size_t len)
{
	for (size_t i = 0; i < in->nincluded; i++) {
		const dps_source *s = in->included[i].src;
		if (strcmp(s->path, real) == 0 && strcmp(s->name, name) == 0 && s->len == len
		    && memcmp(s->text, text, len) == 0)
			return &in->included[i];
	}
	included *grown = realloc(in->included, (in->nincluded + 1) * sizeof *grown);
	if (!grown)
		return NULL;
	in->included = grown;
	const dps_source *s = dps_source_add(name, real, text, len);
	if (!s)
		return NULL;
	grown[in->nincluded] = (included){s, 0};
	return &grown[in->nincluded++];
}

static int run_checked(dps_interp *in, const dps_source *src);

static int exec_include(dps_interp *in, const dps_node *n)
{
	value p;
	if (eval(in, n->a, &p))
		return -1;
	if (p.kind != V_STR) {
		dps_fail(in, n->a->loc, "include needs a file name (a string), not %s", value_kind_article(p));
		value_unref(p);
		return -1;
	}
	char path[4096], why[400];
	/* beside the including file as it was named (so messages show short
	 * paths), else on the search path (scriptpath.h) */
	if (dps_script_find(n->loc.src->path ? n->loc.src->name : NULL, as_str(p)->s, path, sizeof path, why,
	                    sizeof why)) {
		dps_fail(in, n->a->loc, "cannot include '%s': %s", as_str(p)->s, why);
		value_unref(p);
		return -1;
	}
	value_unref(p);
	char real[4096];
	if (!dps_realpath(path, real, sizeof real))
		return dps_fail(in, n->a->loc, "cannot include '%s': %s", path, strerror(errno));
	for (int i = 0; i < in->ninclude; i++)
		if (in->includes[i]->path && strcmp(in->includes[i]->path, real) == 0)
			return dps_fail(in, n->a->loc, "include cycle: '%s' is already being included", path);
	if (in->ninclude >= (int)(sizeof in->includes / sizeof in->includes[0]))
		return dps_fail(in, n->a->loc, "includes nested too deeply");
	char *text;
	size_t len;
	if (dps_read_file(path, &text, &len, why, sizeof why))
		return dps_fail(in, n->a->loc, "cannot include '%s': %s", path, why);
	included *inc = included_source(in, path, real, text, len);
	free(text);
	if (!inc)
		return oom(in, n->loc);
	dps_error syntax = {0};
	if (!inc->checked && dps_check_source(inc->src, &syntax)) {
		in->err = syntax;
		return -1;
	}
	inc->checked = 1;
	/* the included file's own top level prints like a script's */
	int saved_block = in->block_depth;
	in->block_depth = 0;
	int rc = run_checked(in, inc->src);
	in->block_depth = saved_block;
	return rc ? -1 : 0;
}

static int exec_save(dps_interp *in, const dps_node *n)
{
	value t, p;
	if (eval(in, n->a, &t))
		return -1;
	if (eval(in, n->b, &p)) {
		value_unref(t);
		return -1;
	}
	int rc = 0;
	if (t.kind != V_TABLE)
		rc = dps_fail(in, n->a->loc, "save needs a table, not %s", value_kind_article(t));
	else if (p.kind != V_STR)
		rc = dps_fail(in, n->b->loc, "save needs a file name (a string), not %s", value_kind_article(p));
	else {
		char why[300];
		if (dps_save_tsv(as_table(t), as_str(p)->s, why, sizeof why))
			rc = dps_fail(in, n->b->loc, "cannot save '%s': %s", as_str(p)->s, why);
	}
	value_unref(t);
	value_unref(p);
	return rc;
}

static exec_status exec_node(dps_interp *in, const dps_node *n, flow *fl);

/* A statement; those that print are done only once their output is
 * written. */
static exec_status exec(dps_interp *in, const dps_node *n, flow *fl)
{
	if (dps_charge(in, n->loc, 1))
		return EX_ERR;
	exec_status st = exec_node(in, n, fl);
	switch (n->kind) {
	case N_EXPR: case N_COMMAND: case N_PRINT: case N_PRINTF: case N_HELP:
		if (st != EX_ERR && output_check(in, n->loc))
			return EX_ERR;
		break;
	default:
		break;
	}
	return st;
}

static exec_status exec_node(dps_interp *in, const dps_node *n, flow *fl)
{
	value v;
	int t;
	switch (n->kind) {
	case N_ASSIGN:
		return assign(in, n) ? EX_ERR : EX_OK;
	case N_EXPR:
		if (eval(in, n->a, &v))
			return EX_ERR;
		t = in->block_depth == 0 && v.kind != V_NONE ? emit_value(in, n->loc, v) : 0;
		value_unref(v);
		return t ? EX_ERR : EX_OK;
	case N_COMMAND: {
		const dps_builtin *b = dps_command_find(n->str);
		arglist a;
		if (eval_args(in, n, &a))
			return EX_ERR;
		t = call_builtin(in, b, n->loc, &a, &v);
		args_free(&a);
		if (t)
			return EX_ERR;
		t = v.kind != V_NONE ? emit_value(in, n->loc, v) : 0;
		value_unref(v);
		return t ? EX_ERR : EX_OK;
	}
	case N_PRINT:
		return exec_print(in, n) ? EX_ERR : EX_OK;
	case N_PRINTF:
		return exec_printf(in, n) ? EX_ERR : EX_OK;
	case N_IF: {
		if (condition(in, n->a, &t))
			return EX_ERR;
		if (t)
			return exec_block(in, n->b, fl);
		if (!n->c)
			return EX_OK;
		return n->c->kind == N_IF ? exec(in, n->c, fl) : exec_block(in, n->c, fl);
	}
	case N_FOR:
		return exec_for(in, n, fl);
	case N_WHILE:
		return exec_while(in, n, fl);
	case N_BREAK:
	case N_CONTINUE:
		fl->flow_loc = n->loc;
		return n->kind == N_BREAK ? EX_BREAK : EX_CONTINUE;
	case N_RETURN:
		fl->flow_loc = n->loc;
		fl->retval = VNONE;
		if (n->a && eval(in, n->a, &fl->retval))
			return EX_ERR;
		return EX_RETURN;
	case N_DEF:
		v = value_func(n, in->arena);
		if (!v.o || dps_set_var(in, n->str, v)) {
			oom(in, n->loc);
			return EX_ERR;
		}
		return EX_OK;
	case N_ASSERT:
		return exec_assert(in, n) ? EX_ERR : EX_OK;
	case N_INCLUDE:
		return exec_include(in, n) ? EX_ERR : (in->quit ? EX_QUIT : EX_OK);
	case N_HELP:
		if (dps_help(in->text, n->str)) {
			dps_fail(in, n->loc, "no help for '%s' (type help for the list)", n->str);
			return EX_ERR;
		}
		return EX_OK;
	case N_QUIT:
		in->exit_code = 0;
		if (n->a) {
			if (eval(in, n->a, &v))
				return EX_ERR;
			if (v.kind != V_NUM || v.num != floor(v.num) || v.num < 0 || v.num > 255) {
				value_unref(v);
				dps_fail(in, n->a->loc, "the exit status must be a whole number from 0 to 255");
				return EX_ERR;
			}
			in->exit_code = (int)v.num;
		}
		in->quit = 1;
		return EX_QUIT;
	case N_SAVE:
		return exec_save(in, n) ? EX_ERR : EX_OK;
	case N_BLOCK:
		return exec_block(in, n, fl);
	default:
		dps_fail(in, n->loc, "internal: not a statement");
		return EX_ERR;
	}
}

static exec_status exec_block(dps_interp *in, const dps_node *b, flow *fl)
{
	in->block_depth++;
	exec_status st = EX_OK;
	for (size_t i = 0; i < b->n && st == EX_OK; i++)
		st = exec(in, b->items[i], fl);
	in->block_depth--;
	return st;
}

/* Each statement parsed into an arena of its own, dropped at once: the
 * memory is that of the longest statement, not of the source. */
int dps_check_source(const dps_source *src, dps_error *e)
{
	dps_parser *P = dps_parser_new(src, e);
	int r = P ? 1 : -1;
	while (r == 1) {
		dps_arena *a = dps_arena_new();
		dps_node *stmt;
		if (!a) {
			dps_error_set(e, (dps_loc){src, 1, 1, 0}, "out of memory");
			break;
		}
		r = dps_parse_statement(P, a, &stmt);
		dps_arena_unref(a);
	}
	dps_parser_free(P);
	return r == 0 ? 0 : 1;
}

static int run_statements(dps_interp *in, dps_parser *P, const dps_error *syntax);

/* The whole source is checked first, so that a syntax error anywhere runs
 * nothing; then it is parsed again a statement at a time, each run and its
 * tree dropped (unless a function defined in it keeps it). */
int dps_run_source(dps_interp *in, const dps_source *src)
{
	memset(&in->err, 0, sizeof in->err);
	if (dps_check_source(src, &in->err))
		return 1;
	return run_checked(in, src);
}

/* The parser has its own error: one a statement raised and got over must
 * not read as a syntax error of the next. */
static int run_checked(dps_interp *in, const dps_source *src)
{
	dps_error syntax = {0};
	dps_parser *P = dps_parser_new(src, &syntax);
	if (!P) {
		in->err = syntax;
		return 1;
	}
	in->includes[in->ninclude++] = src;
	int rc = run_statements(in, P, &syntax);
	in->ninclude--;
	dps_parser_free(P);
	return rc;
}

static int run_statements(dps_interp *in, dps_parser *P, const dps_error *syntax)
{
	dps_arena *saved = in->arena;
	flow fl = {VNONE, {0}};
	int rc = 0;
	while (!in->quit && rc == 0) {
		dps_arena *a = dps_arena_new();
		dps_node *stmt;
		int r = a ? dps_parse_statement(P, a, &stmt) : -1;
		if (r <= 0) {
			if (!a)
				dps_error_set(&in->err, (dps_loc){0}, "out of memory");
			else if (r < 0)
				in->err = *syntax;   /* only no memory, once the source is checked */
			dps_arena_unref(a);
			rc = r < 0;
			break;
		}
		/* none starts once Ctrl-C or SIGTERM has come, even when the one
		 * before ended without seeing it (loops and calls look themselves) */
		exec_status st = EX_ERR;
		if (!interrupted(in, stmt->loc)) {
			in->arena = a;
			st = exec(in, stmt, &fl);
			in->arena = saved;
		}
		if (st == EX_BREAK || st == EX_CONTINUE)
			dps_fail(in, fl.flow_loc, "'%s' outside a loop", st == EX_BREAK ? "break" : "continue");
		if (st == EX_RETURN) {
			value_unref(fl.retval);
			dps_fail(in, fl.flow_loc, "'return' outside a function");
		}
		rc = st == EX_ERR || st == EX_BREAK || st == EX_CONTINUE || st == EX_RETURN;
		dps_arena_unref(a);
	}
	return rc;
}
