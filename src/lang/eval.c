/* eval.c: the tree-walking evaluator (eval.h): expressions and
 * statements.  Operators are ops.c, calls call.c, the running of sources
 * interp.c.  Every runtime error is located at the node that caused it. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lang/call.h"
#include "lang/command.h"
#include "lang/eval.h"
#include "lang/format.h"
#include "lang/help.h"
#include "lang/lex.h"
#include "lang/ops.h"
#include "lang/print.h"
#include "lang/readfile.h"
#include "lang/scope.h"
#include "lang/tsv.h"
#include "lang/vars.h"

typedef enum { EX_OK, EX_ERR, EX_BREAK, EX_CONTINUE, EX_RETURN, EX_QUIT } exec_status;

typedef struct {
	value retval;          /* EX_RETURN */
	dps_loc flow_loc;      /* where a break/continue/return stood */
} flow;

static int eval(dps_interp *in, const dps_node *n, value *out);
static exec_status exec_block(dps_interp *in, const dps_node *b, flow *fl);

/* ------------------------------------------------------------------ */
/* Expressions                                                          */

/* With the nearest name there is, when one is near. */
static int unknown_name(dps_interp *in, dps_loc loc, const char *name)
{
	char hint[300];
	return dps_fail(in, loc, "unknown name '%s'%s", name, dps_suggest(in, name, hint, sizeof hint));
}

static int lookup(dps_interp *in, const dps_node *n, value *out)
{
	value v;
	if (in->streamed_last && strcmp(n->str, "_") == 0 && dps_var_slot(in, "_") == scope_get(in->globals, "_"))
		return dps_fail(in, n->loc, "_ is not kept after a table streamed by --tsv: assign the table to a "
		                "variable (t = simulate ..., t = poincare ...) to keep it");
	if (dps_get_var(in, n->str, &v) == 0) {
		*out = value_ref(v);
		return 0;
	}
	const dps_builtin *b = dps_builtin_find(n->str);
	if (b) {
		*out = value_builtin(b);
		return out->o ? 0 : dps_fail_oom(in, n->loc);
	}
	return unknown_name(in, n->loc, n->str);
}

/* a:h:b, each part checked as soon as it is made */
static int range(dps_interp *in, const dps_node *n, value *out)
{
	value a, h = value_num(1), b;
	if (eval(in, n->a, &a))
		return -1;
	if (ops_range_check(in, a, n->a->loc, 0)) {
		value_unref(a);
		return -1;
	}
	if (n->b) {
		if (eval(in, n->b, &h))
			return -1;
		if (ops_range_check(in, h, n->b->loc, 1)) {
			value_unref(h);
			return -1;
		}
	}
	if (eval(in, n->c, &b))
		return -1;
	if (ops_range_check(in, b, n->c->loc, 0)) {
		value_unref(b);
		return -1;
	}
	return ops_range(in, a.num, h.num, b.num, n->loc, n->b ? n->b->loc : n->loc, out);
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
		return out->o ? 0 : dps_fail_oom(in, n->loc);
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
			return dps_fail_oom(in, n->loc);
		for (size_t i = 0; i < n->n; i++) {
			if (eval(in, n->items[i], &a)) {
				value_unref(r);
				return -1;
			}
			if (list_too_deep(a) || list_too_big(r, a, NULL)) {
				int deep = list_too_deep(a);
				value_unref(a);
				value_unref(r);
				return deep ? dps_fail_too_deep(in, n->items[i]->loc) : dps_fail_too_big(in, n->items[i]->loc);
			}
			list_push(r, a);
		}
		*out = r;
		return 0;
	}
	case N_RANGE:
		return range(in, n, out);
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
		t = ops_binary(in, T_STAR, a, value_num(-1), n->loc, out);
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
		t = ops_binary(in, n->op, a, b, n->loc, out);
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
		t = ops_index(in, a, b, n->b->loc, out);
		value_unref(a);
		value_unref(b);
		return t;
	case N_MEMBER:
		if (eval(in, n->a, &a))
			return -1;
		t = ops_member(in, a, n->str, n->loc, out);
		value_unref(a);
		return t;
	case N_CALL: {
		if (eval(in, n->a, &a))
			return -1;
		call_args args;
		if (call_args_eval(in, n, &args)) {
			value_unref(a);
			return -1;
		}
		dps_loc loc = n->a->loc;
		t = call_value(in, a, loc, &args, out);
		call_args_free(&args);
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
	if (dps_fail_if_interrupted(in, loc))
		return -1;
	return output_check(in, loc) ? -1 : dps_fail(in, loc, "cannot write the output");
}

/* The setting digits (vars.h): significant digits of a table for people. */
static int table_digits(dps_interp *in, dps_loc loc, int *digits)
{
	value v;
	*digits = TABLE_DIGITS;
	if (dps_get_var(in, "digits", &v))
		return 0;
	if (v.kind != V_NUM || v.num != floor(v.num) || v.num < 1 || v.num > 17) {
		char buf[64] = "";
		if (v.kind == V_NUM)
			format_number(buf, sizeof buf, v.num);
		return dps_fail(in, loc, "digits must be a whole number from 1 to 17 (it is %s)",
		                v.kind == V_NUM ? buf : value_kind_article(v));
	}
	*digits = (int)v.num;
	return 0;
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
		stopped = table_print_tsv(in->out, &rows, 0);
	} else {
		int digits;
		if (table_digits(in, loc, &digits))
			return -1;
		stopped = table_print(in->out, t, from, to, in->interactive ? TABLE_ELIDE : TABLE_ALL, digits);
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

/* A new variable one slip from a setting the commands read (lamda,
 * Lambda) leaves the setting as it was: the physics would be wrong without
 * a word.  Said once a name.  0, or -1 when --strict made it an error. */
static int warn_near_setting(dps_interp *in, const dps_node *target)
{
	const char *near = dps_setting_near(target->str);
	if (!near || scope_get(in->warned, target->str))
		return 0;
	if (scope_set(in->warned, target->str, VNONE))
		return dps_fail_oom(in, target->loc);
	return dps_warn(in->warnings, &in->err, target->loc,
	                "'%s' is a new variable; the commands read '%s' (a typo?)", target->str, near);
}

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
		if (!dps_var_slot(in, target->str) && warn_near_setting(in, target)) {
			value_unref(v);
			return -1;
		}
		if (in->scope == in->globals && strcmp(target->str, "_") == 0)
			in->streamed_last = 0;
		if (dps_set_var(in, target->str, v))
			return dps_fail_oom(in, n->loc);
		return 0;
	}
	/* x[i] = v on a list variable */
	if (target->a->kind != N_NAME) {
		value_unref(v);
		return dps_fail(in, target->loc, "only an element of a list variable can be assigned to");
	}
	/* the list is changed where reading x would find it: a local, else the global */
	value *slot = dps_var_slot(in, target->a->str);
	if (!slot) {
		value_unref(v);
		return unknown_name(in, target->a->loc, target->a->str);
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
	int rc = ops_index_of(in, iv, as_list(*slot)->n, target->b->loc, &i);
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
			return dps_fail_oom(in, n->loc);
		}
		for (size_t k = 0; k < old->n; k++)
			list_push(c, value_ref(old->v[k]));
		value_unref(*slot);
		*slot = c;
	}
	if (list_too_deep(v) || list_too_big(*slot, v, &as_list(*slot)->v[i])) {
		int deep = list_too_deep(v);
		value_unref(v);
		return deep ? dps_fail_too_deep(in, n->b->loc) : dps_fail_too_big(in, n->b->loc);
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
		if (dps_fail_if_interrupted(in, n->loc)) {
			st = EX_ERR;
			break;
		}
		value v = it.kind == V_LIST ? value_ref(as_list(it)->v[i]) : value_row(it, i);
		if (dps_set_var(in, n->str, v)) {
			dps_fail_oom(in, n->loc);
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
		if (dps_fail_if_interrupted(in, n->loc) || condition(in, n->a, &t))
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
	call_args a;
	if (call_args_eval(in, n, &a))
		return -1;
	char *s = NULL;
	size_t len = 0;
	int rc = dps_format(in, n->items[0]->loc, a.v, a.n, &s, &len);
	if (rc == 0)
		fwrite(s, 1, len, in->text);
	free(s);
	call_args_free(&a);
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
	int rc = dps_include(in, n->loc, n->a->loc, as_str(p)->s);
	value_unref(p);
	return rc;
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
		char why[300], path[4096];
		dps_resolve_path(NULL, as_str(p)->s, path, sizeof path);
		if (dps_save_tsv(as_table(t), path, why, sizeof why))
			rc = dps_fail(in, n->b->loc, "cannot save '%s': %s", path, why);
	}
	value_unref(t);
	value_unref(p);
	return rc;
}

static exec_status exec_node(dps_interp *in, const dps_node *n, flow *fl);

/* What a statement printed at top level is _ afterwards, as in Python's
 * REPL: `nnm mode=1 A1=0.1:0.1:0.5` then `plot _.A1, _.A2`. */
static int keep_last(dps_interp *in, dps_loc loc, value v)
{
	if (v.kind == V_NONE)
		return 0;
	in->streamed_last = 0;
	return scope_set(in->globals, "_", value_ref(v)) ? dps_fail_oom(in, loc) : 0;
}

/* A statement; those that print are done only once their output is
 * written. */
static exec_status exec(dps_interp *in, const dps_node *n, flow *fl)
{
	if (dps_charge(in, n->loc, 1))
		return EX_ERR;
	exec_status st = exec_node(in, n, fl);
	/* a command kept what it finished before Ctrl-C (call.h): the
	 * statement is done with it, and the run stops here */
	if (in->kept_partial && st != EX_ERR) {
		in->kept_partial = 0;
		dps_fail_interrupted(in, n->kind == N_ASSIGN ? n->a->loc : n->loc);
		return EX_ERR;
	}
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
		if (t == 0 && in->block_depth == 0)
			t = keep_last(in, n->loc, v);
		value_unref(v);
		return t ? EX_ERR : EX_OK;
	case N_COMMAND: {
		const dps_builtin *b = dps_command_find(n->str);
		call_args a;
		if (call_args_eval(in, n, &a))
			return EX_ERR;
		/* batch --tsv, a statement of its own at top level: its table is
		 * printed and not kept, so the command may stream it */
		in->stream_next = in->tsv && !in->interactive && in->block_depth == 0 && in->depth == 0;
		t = call_builtin(in, b, n->loc, &a, &v);
		in->stream_next = 0;
		call_args_free(&a);
		if (t)
			return EX_ERR;
		t = v.kind != V_NONE ? emit_value(in, n->loc, v) : 0;
		if (t == 0 && in->block_depth == 0)
			t = keep_last(in, n->loc, v);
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
			dps_fail_oom(in, n->loc);
			return EX_ERR;
		}
		return EX_OK;
	case N_ASSERT:
		return exec_assert(in, n) ? EX_ERR : EX_OK;
	case N_INCLUDE:
		return exec_include(in, n) ? EX_ERR : (in->quit ? EX_QUIT : EX_OK);
	case N_HELP:
		if (dps_help(in->text, n->str)) {
			char hint[300];
			dps_fail(in, n->loc, "no help for '%s' (%stype help for the list)", n->str,
			         dps_help_suggest(n->str, hint, sizeof hint));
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

int eval_expr(dps_interp *in, const dps_node *n, value *out)
{
	return eval(in, n, out);
}

int eval_body(dps_interp *in, const dps_node *body, value *out)
{
	int saved_block = in->block_depth;
	in->block_depth = 1;
	flow fl = {VNONE, {0}};
	exec_status st = exec_block(in, body, &fl);
	in->block_depth = saved_block;
	if (st == EX_ERR)
		return -1;
	if (st == EX_BREAK || st == EX_CONTINUE)
		return dps_fail(in, fl.flow_loc, "'%s' outside a loop", st == EX_BREAK ? "break" : "continue");
	*out = st == EX_RETURN ? fl.retval : VNONE;
	return 0;
}

/* None starts once Ctrl-C or SIGTERM has come, even when the one before
 * ended without seeing it (loops and calls look themselves). */
int eval_statement(dps_interp *in, const dps_node *stmt, dps_arena *a)
{
	flow fl = {VNONE, {0}};
	in->kept_partial = 0;
	if (dps_fail_if_interrupted(in, stmt->loc))
		return -1;
	dps_arena *saved = in->arena;
	in->arena = a;
	exec_status st = exec(in, stmt, &fl);
	in->arena = saved;
	if (st == EX_BREAK || st == EX_CONTINUE)
		return dps_fail(in, fl.flow_loc, "'%s' outside a loop", st == EX_BREAK ? "break" : "continue");
	if (st == EX_RETURN) {
		value_unref(fl.retval);
		return dps_fail(in, fl.flow_loc, "'return' outside a function");
	}
	return st == EX_ERR ? -1 : 0;
}
