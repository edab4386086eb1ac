/* interp.c: the interpreter (interp.h): its making and freeing, its
 * variables, the errors and work of a run, and the running of sources:
 * scripts, includes and what the REPL reads. */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/dps_core.h"
#include "lang/command.h"
#include "lang/eval.h"
#include "lang/parse.h"
#include "lang/readfile.h"
#include "lang/scope.h"
#include "lang/scriptpath.h"
#include "lang/vars.h"

volatile sig_atomic_t dps_interrupt_flag;

/* ------------------------------------------------------------------ */
/* Errors and work                                                      */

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

int dps_fail_oom(dps_interp *in, dps_loc loc)
{
	return dps_fail(in, loc, "out of memory");
}

int dps_fail_too_big(dps_interp *in, dps_loc loc)
{
	return dps_fail(in, loc, "the list would hold more than %d elements, counting those of the lists inside it",
	                DPS_MAX_LIST);
}

int dps_fail_too_deep(dps_interp *in, dps_loc loc)
{
	return dps_fail(in, loc, "lists nested too deeply (at most %d levels)", DPS_MAX_LIST_NESTING);
}

int dps_fail_interrupted(dps_interp *in, dps_loc loc)
{
	return dps_fail(in, loc, "interrupted");
}

int dps_fail_work_limit(dps_interp *in, dps_loc loc)
{
	return dps_fail(in, loc, "work limit reached (%g units)", in->work_limit);
}

/* ------------------------------------------------------------------ */
/* Variables                                                            */

value *dps_var_slot(dps_interp *in, const char *name)
{
	value *v = scope_get(in->scope, name);
	if (!v && in->scope != in->globals)
		v = scope_get(in->globals, name);
	return v;
}

int dps_get_var(dps_interp *in, const char *name, value *out)
{
	value *v = dps_var_slot(in, name);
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

static void offer_scope(dps_near *near, const dps_scope *s)
{
	for (size_t i = 0; i < s->cap; i++)
		if (s->keys[i])
			dps_near_offer(near, s->keys[i]);
}

const char *dps_suggest(dps_interp *in, const char *name, char *buf, size_t n)
{
	dps_near near;
	dps_near_init(&near, name);
	offer_scope(&near, in->scope);
	if (in->scope != in->globals)
		offer_scope(&near, in->globals);
	dps_builtins_offer(&near, 0);
	if (near.best)
		snprintf(buf, n, " (did you mean '%s'?)", near.best);
	else if (n)
		buf[0] = '\0';
	return buf;
}

/* ------------------------------------------------------------------ */
/* Making and freeing                                                   */

static value script_arg(const char *s)
{
	char *end;
	errno = 0;
	double x = strtod(s, &end);
	if (*s && *end == '\0' && errno == 0)
		return value_num(x);
	return value_strz(s);
}

/* A file included before: its source (a reference), and whether its
 * syntax is known to be right (then an include in a loop parses it once
 * per run, not twice). */
typedef struct dps_included {
	const dps_source *src;
	int checked;
} included;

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
	int bad = !args.o || !(in->warned = scope_new());
	for (size_t i = 0; dps_start_var_at(i); i++)
		bad |= scope_set(in->globals, dps_start_var_at(i)->name, value_num(dps_start_var_at(i)->value));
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
	if (in->ui_free)
		in->ui_free(in->ui);
	scope_free(in->globals);
	scope_free(in->warned);
	for (size_t i = 0; i < in->nincluded; i++)
		dps_source_unref(in->included[i].src);
	free(in->included);
	free(in);
}

/* ------------------------------------------------------------------ */
/* Running sources                                                      */

/* Each statement parsed into an arena of its own, dropped at once: the
 * memory is that of the longest statement, not of the source. */
int dps_check_source(const dps_source *src, dps_error *e)
{
	dps_parser *P = dps_parser_new(src, e);
	int r = P ? 1 : -1;
	while (r == 1) {
		dps_arena *a = dps_arena_new(src);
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
	int rc = 0;
	while (!in->quit && rc == 0) {
		dps_arena *a = dps_arena_new(src);
		dps_node *stmt;
		int r = a ? dps_parse_statement(P, a, &stmt) : -1;
		if (r <= 0) {
			if (!a)
				dps_error_set(&in->err, (dps_loc){0}, "out of memory");
			else if (r < 0)
				in->err = syntax;   /* only no memory, once the source is checked */
			dps_arena_unref(a);
			rc = r < 0;
			break;
		}
		rc = eval_statement(in, stmt, a) != 0;
		dps_arena_unref(a);
	}
	in->ninclude--;
	dps_parser_free(P);
	return rc;
}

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

/* The statements of a source, each with the arena of its tree. */
struct dps_program {
	const dps_source *src;
	struct { dps_arena *arena; dps_node *stmt; } *v;
	size_t n, cap;
};

void dps_program_free(dps_program *p)
{
	if (!p)
		return;
	for (size_t i = 0; i < p->n; i++)
		dps_arena_unref(p->v[i].arena);
	free(p->v);
	free(p);
}

int dps_program_parse(const dps_source *src, dps_error *e, dps_program **out)
{
	dps_program *p = calloc(1, sizeof *p);
	dps_parser *P = p ? dps_parser_new(src, e) : NULL;
	int r = P ? 1 : -1;
	if (!p)
		dps_error_set(e, (dps_loc){src, 1, 1, 0}, "out of memory");
	while (r == 1) {
		if (p->n == p->cap) {
			size_t cap = p->cap ? 2 * p->cap : 4;
			void *nv = realloc(p->v, cap * sizeof *p->v);
			if (!nv) {
				dps_error_set(e, (dps_loc){src, 1, 1, 0}, "out of memory");
				r = -1;
				break;
			}
			p->v = nv;
			p->cap = cap;
		}
		dps_arena *a = dps_arena_new(src);
		if (!a) {
			dps_error_set(e, (dps_loc){src, 1, 1, 0}, "out of memory");
			r = -1;
			break;
		}
		r = dps_parse_statement(P, a, &p->v[p->n].stmt);
		if (r == 1)
			p->v[p->n++].arena = a;
		else
			dps_arena_unref(a);
	}
	dps_parser_free(P);
	if (r != 0) {
		dps_program_free(p);
		return 1;
	}
	p->src = src;
	*out = p;
	return 0;
}

int dps_program_run(dps_interp *in, const dps_program *p)
{
	memset(&in->err, 0, sizeof in->err);
	in->includes[in->ninclude++] = p->src;
	int rc = 0;
	for (size_t i = 0; i < p->n && !in->quit && rc == 0; i++)
		rc = eval_statement(in, p->v[i].stmt, p->v[i].arena) != 0;
	in->ninclude--;
	return rc;
}

/* The entry of a file included before when it still holds the same text,
 * else a new one: an include in a loop keeps its text once.  NULL on no
 * memory. */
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
	const dps_source *s = dps_source_new(name, real, text, len);
	if (!s)
		return NULL;
	grown[in->nincluded] = (included){s, 0};
	return &grown[in->nincluded++];
}

int dps_include(dps_interp *in, dps_loc stmt, dps_loc at, const char *name)
{
	char path[4096], why[400];
	/* beside the including file as it was named (so messages show short
	 * paths), else on the search path (scriptpath.h) */
	if (dps_script_find(stmt.src->path ? stmt.src->name : NULL, name, path, sizeof path, why, sizeof why))
		return dps_fail(in, at, "cannot include '%s': %s", name, why);
	char real[4096];
	if (!dps_realpath(path, real, sizeof real))
		return dps_fail(in, at, "cannot include '%s': %s", path, strerror(errno));
	for (int i = 0; i < in->ninclude; i++)
		if (in->includes[i]->path && strcmp(in->includes[i]->path, real) == 0)
			return dps_fail(in, at, "include cycle: '%s' is already being included", path);
	if (in->ninclude >= (int)(sizeof in->includes / sizeof in->includes[0]))
		return dps_fail(in, at, "includes nested too deeply");
	char *text;
	size_t len;
	if (dps_read_file(path, &text, &len, why, sizeof why))
		return dps_fail(in, at, "cannot include '%s': %s", path, why);
	included *inc = included_source(in, path, real, text, len);
	free(text);
	if (!inc)
		return dps_fail_oom(in, stmt);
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
