/* call.c: calls (call.h).  One binder, bind_args, matches the arguments of
 * every call to the parameters of what is called, user function and
 * built-in alike: by name, else by position, each parameter at most once;
 * a built-in's positional arguments that are not its parameters
 * (DPS_OPTIONS) are the rest, in extra[].  Then each caller supplies the
 * defaults (a user function evaluates its default expressions, a built-in
 * reads the table's), and a built-in's arguments are checked against
 * their types before it runs. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lang/call.h"
#include "lang/eval.h"
#include "lang/scope.h"
#include "lang/vars.h"

/* ------------------------------------------------------------------ */
/* Arguments                                                            */

void call_args_free(call_args *a)
{
	for (size_t i = 0; i < a->n; i++)
		value_unref(a->v[i]);
	free(a->v);
	free(a->name);
	free(a->loc);
}

int call_args_eval(dps_interp *in, const dps_node *call, call_args *a)
{
	size_t cap = call->n ? call->n : 1;
	a->n = 0;
	a->v = calloc(cap, sizeof *a->v);
	a->name = calloc(cap, sizeof *a->name);
	a->loc = calloc(cap, sizeof *a->loc);
	if (!a->v || !a->name || !a->loc) {
		call_args_free(a);
		return dps_fail_oom(in, call->loc);
	}
	for (size_t i = 0; i < call->n; i++) {
		if (eval_expr(in, call->items[i], &a->v[i])) {
			call_args_free(a);
			return -1;
		}
		a->n++;
		a->name[i] = call->names[i];
		a->loc[i] = call->names[i] ? call->name_locs[i] : call->items[i]->loc;
	}
	return 0;
}

/* ------------------------------------------------------------------ */
/* The binder                                                           */

/* The parameters of what is called, as the binder sees them. */
typedef struct {
	const char *name;              /* what is called, for messages */
	int user;                      /* a user function: messages call it "f()" */
	size_t n;                      /* parameters */
	const char *const *names;      /* a user function's parameter names, */
	const dps_name_index *index;   /* found by name through this */
	const dps_param *params;       /* a built-in's parameters */
	int positional;                /* positional arguments fill the parameters
	                                * in order (else they are the rest) */
} signature;

static long param_find(const signature *s, const char *name)
{
	if (s->user)
		return dps_name_index_find(s->index, s->names, name);
	for (size_t k = 0; k < s->n; k++)
		if (strcmp(s->params[k].name, name) == 0)
			return (long)k;
	return -1;
}

static const char *param_name(const signature *s, size_t k)
{
	return s->user ? s->names[k] : s->params[k].name;
}

static int unknown_name(dps_interp *in, const signature *s, dps_loc at, const char *name)
{
	dps_near near;
	dps_near_init(&near, name);
	for (size_t k = 0; k < s->n; k++)
		dps_near_offer(&near, param_name(s, k));
	char hint[300] = "";
	if (near.best)
		snprintf(hint, sizeof hint, "did you mean '%s'? ", near.best);
	if (s->user && near.best)
		return dps_fail(in, at, "%s() has no parameter '%s' (did you mean '%s'?)", s->name, name, near.best);
	if (s->user)
		return dps_fail(in, at, "%s() has no parameter '%s'", s->name, name);
	if (s->n == 0)
		return dps_fail(in, at, "%s: unknown argument '%s' (it takes none)", s->name, name);
	char names[200] = "";
	size_t used = 0;
	for (size_t k = 0; k < s->n && used + 2 < sizeof names; k++)
		used += (size_t)snprintf(names + used, sizeof names - used, "%s%s", k ? ", " : "", s->params[k].name);
	return dps_fail(in, at, "%s: unknown argument '%s' (%sit takes %s)", s->name, name, hint, names);
}

static int too_many(dps_interp *in, const signature *s, dps_loc at)
{
	if (s->user)
		return dps_fail(in, at, "%s() takes %zu argument%s, got more", s->name, s->n, s->n == 1 ? "" : "s");
	return dps_fail(in, at, "%s: too many arguments (it takes %zu)", s->name, s->n);
}

static int given_twice(dps_interp *in, const signature *s, dps_loc at, size_t k)
{
	if (s->user)
		return dps_fail(in, at, "%s(): '%s' is given twice", s->name, param_name(s, k));
	return dps_fail(in, at, "%s: argument '%s' is given twice", s->name, param_name(s, k));
}

/* Parameter k has neither an argument nor a default. */
static int missing(dps_interp *in, const signature *s, dps_loc loc, size_t k)
{
	if (s->user)
		return dps_fail(in, loc, "%s(): missing argument '%s'", s->name, param_name(s, k));
	return dps_fail(in, loc, "%s: missing argument '%s'", s->name, param_name(s, k));
}

/* Bind the arguments of a to the parameters of s.  The value given for
 * parameter k moves out of a into arg[k], given[k] is set, and arg_loc[k]
 * (when arg_loc is not NULL) says where it stands; what no parameter takes
 * stays in a, in order.  arg and given start zeroed, arg_loc at the call.
 * 0, or -1 after an error at the argument at fault. */
static int bind_args(dps_interp *in, const signature *s, call_args *a, value *arg, dps_loc *arg_loc, int *given)
{
	size_t pos = 0, rest = 0, i;
	int rc = 0;
	for (i = 0; i < a->n; i++) {
		size_t k;
		if (a->name[i]) {
			long at = param_find(s, a->name[i]);
			if (at < 0) {
				rc = unknown_name(in, s, a->loc[i], a->name[i]);
				break;
			}
			k = (size_t)at;
		} else if (!s->positional) {
			a->v[rest] = a->v[i];
			a->name[rest] = a->name[i];
			a->loc[rest++] = a->loc[i];
			continue;
		} else if ((k = pos++) >= s->n) {
			rc = too_many(in, s, a->loc[i]);
			break;
		}
		if (given[k]) {
			rc = given_twice(in, s, a->loc[i], k);
			break;
		}
		given[k] = 1;
		arg[k] = a->v[i];
		if (arg_loc)
			arg_loc[k] = a->loc[i];
	}
	for (; i < a->n; i++) {   /* after an error: those not looked at stay */
		a->v[rest] = a->v[i];
		a->name[rest] = a->name[i];
		a->loc[rest++] = a->loc[i];
	}
	a->n = rest;
	return rc;
}

/* ------------------------------------------------------------------ */
/* User functions                                                       */

static int call_user(dps_interp *in, const dps_func *fn, dps_loc loc, call_args *a, value *out)
{
	const dps_node *def = fn->def;
	if (in->depth >= DPS_MAX_CALL_DEPTH)
		return dps_fail(in, loc, "recursion too deep: more than %d nested calls of functions",
		                DPS_MAX_CALL_DEPTH);
	if (dps_fail_if_interrupted(in, loc))
		return -1;
	size_t np = def->n;
	value *bound = calloc(np ? np : 1, sizeof *bound);
	int *given = calloc(np ? np : 1, sizeof *given);
	dps_scope *locals = scope_new();
	dps_scope *saved = in->scope;
	struct dps_arena *saved_arena = in->arena;
	in->arena = fn->arena;   /* a def in the body keeps the body's tree */
	int rc = -1;
	if (!bound || !given || !locals) {
		dps_fail_oom(in, loc);
		goto done;
	}
	const signature s = {.name = def->str, .user = 1, .n = np, .names = def->names, .index = def->params,
	                     .positional = 1};
	if (bind_args(in, &s, a, bound, NULL, given))
		goto done;
	for (size_t k = 0; k < np; k++) {
		value v = bound[k];
		bound[k] = VNONE;
		if (!given[k]) {
			if (!def->items[k]) {
				missing(in, &s, loc, k);
				goto done;
			}
			in->scope = locals;   /* a default may use earlier parameters */
			int bad = eval_expr(in, def->items[k], &v);
			in->scope = saved;
			if (bad)
				goto done;
		}
		if (scope_set(locals, def->names[k], v)) {
			dps_fail_oom(in, loc);
			goto done;
		}
	}
	in->scope = locals;
	in->depth++;
	rc = eval_body(in, def->a, out);
	in->depth--;
	in->scope = saved;
done:
	in->arena = saved_arena;
	for (size_t k = 0; bound && k < np; k++)
		value_unref(bound[k]);
	free(bound);
	free(given);
	scope_free(locals);
	return rc;
}

/* ------------------------------------------------------------------ */
/* Built-ins                                                            */

/* "NAME: MESSAGE" at argument i (the call when i < 0): an error, or a
 * warning as dps_warn decides. */
static int report(dps_call *c, int i, int warning, const char *fmt, va_list ap)
{
	char msg[400];
	vsnprintf(msg, sizeof msg, fmt, ap);
	dps_loc loc = i >= 0 ? c->arg_loc[i] : c->loc;
	if (warning)
		return dps_warn(c->in->warnings, &c->in->err, loc, "%s: %s", c->b->name, msg);
	return dps_fail(c->in, loc, "%s: %s", c->b->name, msg);
}

int call_error(dps_call *c, int i, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	int rc = report(c, i, 0, fmt, ap);
	va_end(ap);
	return rc;
}

int call_warn(dps_call *c, int i, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	int rc = report(c, i, 1, fmt, ap);
	va_end(ap);
	return rc;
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

void call_range(const dps_call *c, int i, double r[2])
{
	r[0] = call_list(c, i)->v[0].num;
	r[1] = call_list(c, i)->v[1].num;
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
	int finite_only = c->b->is_command && !p->own_check;
	switch (p->type) {
	case P_ANY:
		return 0;
	case P_NUM:
	case P_INT:
		if (v.kind != V_NUM)
			return call_error(c, i, "%s must be %s, not %s", p->name, ptype_article(p->type), value_kind_article(v));
		if (finite_only && !isfinite(v.num))
			return call_error(c, i, "%s must be finite (it is %s)", p->name, isnan(v.num) ? "nan" : "inf");
		if (p->type == P_INT && !p->own_check && (v.num != floor(v.num) || fabs(v.num) > 1e15))
			return call_error(c, i, "%s must be a whole number (it is %g)", p->name, v.num);
		return 0;
	case P_NUMLIST:
		if (v.kind == V_NUM) {
			value l = value_list(1);
			if (!l.o)
				return dps_fail_oom(c->in, c->arg_loc[i]);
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
		if (as_list(v)->n == 0 && !p->own_check)
			return call_error(c, i, "%s is an empty list", p->name);
		return 0;
	case P_LIST:
		return v.kind == V_LIST ? 0 : call_error(c, i, "%s must be a list, not %s", p->name, value_kind_article(v));
	case P_STR:
		return v.kind == V_STR ? 0 : call_error(c, i, "%s must be a string, not %s", p->name, value_kind_article(v));
	case P_TABLE:
		return v.kind == V_TABLE ? 0 : call_error(c, i, "%s must be a table, not %s", p->name, value_kind_article(v));
	case P_RANGE:
		if (v.kind != V_LIST || as_list(v)->n != 2 || as_list(v)->v[0].kind != V_NUM
		    || as_list(v)->v[1].kind != V_NUM)
			return call_error(c, i, "%s must be a list [low, high]", p->name);
		if (!isfinite(as_list(v)->v[0].num) || !isfinite(as_list(v)->v[1].num))
			return call_error(c, i, "%s must have finite ends", p->name);
		if (!(as_list(v)->v[0].num < as_list(v)->v[1].num))
			return call_error(c, i, "%s must have low < high", p->name);
		return 0;
	}
	return 0;
}

static value default_value(const dps_param *p)
{
	if (p->type == P_STR)
		return value_strz(p->def);
	return value_num(strtod(p->def, NULL));
}

/* Whether b has a parameter of this name. */
static int has_param(const dps_builtin *b, const char *name)
{
	for (int k = 0; k < b->nparams; k++)
		if (strcmp(b->params[k].name, name) == 0)
			return 1;
	return 0;
}

/* mu, lambda, rtol and atol given by name to a built-in that takes its
 * own parameters are for this call only: they move out of a into c, for
 * cmd_shared.h to read before the variables.  One the built-in does not read
 * is an error once it has run (see settings_unread).  A built-in with a
 * parameter of that name (atlas mu=LIST) takes it as that parameter.  0,
 * or -1 after an error (one given twice). */
static int take_settings(const dps_builtin *b, call_args *a, dps_call *c)
{
	static const char *const settings[] = {"mu", "lambda", "rtol", "atol"};
	const size_t ns = sizeof settings / sizeof settings[0];
	if (b->arity != DPS_FIXED)
		return 0;
	size_t rest = 0;
	int rc = 0;
	for (size_t i = 0; i < a->n; i++) {
		size_t k = ns;
		if (a->name[i] && rc == 0 && !has_param(b, a->name[i]))
			for (k = 0; k < ns && strcmp(a->name[i], settings[k]) != 0; k++)
				;
		for (size_t j = 0; k < ns && j < c->nset; j++)
			if (c->set_name[j] == settings[k]) {
				rc = dps_fail(c->in, a->loc[i], "%s: argument '%s' is given twice", b->name, settings[k]);
				k = ns;
			}
		if (k == ns) {   /* not a setting (or after an error): it stays in a */
			a->v[rest] = a->v[i];
			a->name[rest] = a->name[i];
			a->loc[rest++] = a->loc[i];
			continue;
		}
		/* four names, each once: there is room */
		c->set_name[c->nset] = settings[k];
		c->set_val[c->nset] = a->v[i];
		c->set_loc[c->nset++] = a->loc[i];
	}
	a->n = rest;
	return rc;
}

/* A setting given to a built-in that never read it would look as if it
 * mattered: `levels rtol=1e-6` (levels integrates nothing). */
static int settings_unread(dps_call *c)
{
	for (size_t k = 0; k < c->nset; k++)
		if (!c->set_used[k])
			return dps_fail(c->in, c->set_loc[k], "%s: %s does not apply (%s does not read it)", c->b->name,
			                c->set_name[k], c->b->name);
	return 0;
}

int call_builtin(dps_interp *in, const dps_builtin *b, dps_loc loc, call_args *a, value *out)
{
	/* named as when the command itself sees it, whether Ctrl-C came while
	 * its arguments were made or while it ran */
	if (dps_interrupt_flag)
		return dps_fail(in, loc, "%s: interrupted", b->name);
	int np = b->nparams;
	if (np > DPS_MAX_PARAMS)
		return dps_fail(in, loc, "internal: too many parameters");
	value argv[DPS_MAX_PARAMS];
	dps_loc argl[DPS_MAX_PARAMS];
	int given[DPS_MAX_PARAMS];
	for (int k = 0; k < np; k++) {
		argv[k] = VNONE;
		argl[k] = loc;
		given[k] = 0;
	}
	dps_call c = {.in = in, .b = b, .loc = loc, .arg = argv, .arg_loc = argl, .given = given};
	double size = 0;
	for (size_t i = 0; i < a->n; i++)
		size += (double)value_elements(a->v[i]);
	if (dps_charge(in, loc, size))
		return -1;
	int rc = -1;
	if (take_settings(b, a, &c))
		goto done;
	if (b->arity != DPS_VARIADIC) {
		const signature s = {.name = b->name, .n = (size_t)np, .params = b->params,
		                     .positional = b->arity == DPS_FIXED};
		if (bind_args(in, &s, a, argv, argl, given))
			goto done;
		for (int k = 0; k < np; k++) {
			const dps_param *p = &b->params[k];
			if (!given[k] && !p->def) {
				if (b->arity == DPS_OPTIONS)
					continue;   /* an option not set */
				missing(in, &s, loc, (size_t)k);
				goto done;
			}
			if (!given[k])
				argv[k] = default_value(p);
			if (coerce(&c, k))
				goto done;
		}
	}
	if (b->arity != DPS_FIXED) {
		c.nextra = a->n;
		c.extra = a->v;
		c.extra_name = a->name;
		c.extra_loc = a->loc;
	}
	*out = VNONE;
	rc = b->fn(&c, out);
	if (rc == 0 && settings_unread(&c)) {
		value_unref(*out);
		*out = VNONE;
		rc = -1;
	}
	in->kept_partial |= rc == 0 && c.partial;
	if (rc == 0 && !c.partial && dps_fail_if_interrupted(in, loc)) {
		value_unref(*out);
		*out = VNONE;
		rc = -1;
	}
done:
	for (int k = 0; k < np; k++)
		value_unref(argv[k]);
	for (size_t k = 0; k < c.nset; k++)
		value_unref(c.set_val[k]);
	return rc;
}

int call_value(dps_interp *in, value f, dps_loc loc, call_args *a, value *out)
{
	if (f.kind == V_FUNC)
		return call_user(in, (const dps_func *)f.o, loc, a, out);
	if (f.kind == V_BUILTIN)
		return call_builtin(in, ((dps_builtinval *)f.o)->b, loc, a, out);
	return dps_fail(in, loc, "%s cannot be called", value_kind_article(f));
}
