/* cmd_session.c: show, the state of a session at a glance: the settings
 * the commands read (vars.h) and the user's variables, with their values. */
#include <stdlib.h>
#include <string.h>

#include "lang/command.h"
#include "lang/escape.h"
#include "lang/interp.h"
#include "lang/scope.h"
#include "lang/vars.h"

#define SHOW_LIST_MAX 8   /* a longer list is shown by its length */

/* One line "NAME = VALUE" for people; strings escaped (escape.h). */
static void show_value(FILE *f, const char *name, value v, const char *note)
{
	char num[64];
	fprintf(f, "%-8s = ", name);
	switch (v.kind) {
	case V_NUM:
		format_number(num, sizeof num, v.num);
		fprintf(f, note ? "%-12s" : "%s", num);
		break;
	case V_STR: {
		size_t n = dps_escape(NULL, 0, as_str(v)->s, as_str(v)->len) + 1;
		char *s = malloc(n);
		if (s) {
			dps_escape(s, n, as_str(v)->s, as_str(v)->len);
			fprintf(f, "\"%s\"", s);
		}
		free(s);
		break;
	}
	case V_LIST:
		if (as_list(v)->n <= SHOW_LIST_MAX && as_list(v)->depth == 0)
			value_print(f, v);
		else
			fprintf(f, "a list of %zu elements", as_list(v)->n);
		break;
	case V_TABLE: {
		const dps_table *t = as_table(v);
		fprintf(f, "a table of %zu rows:", t->nrows);
		for (size_t j = 0; j < t->ncols; j++) {
			size_t n = dps_escape(NULL, 0, t->names[j], strlen(t->names[j])) + 1;
			char *s = malloc(n);
			if (s) {
				dps_escape(s, n, t->names[j], strlen(t->names[j]));
				fprintf(f, " %s", s);
			}
			free(s);
		}
		break;
	}
	default:
		fputs(value_kind_article(v), f);
	}
	if (note)
		fprintf(f, "  # %s", note);
	fputc('\n', f);
}

static int cmp_name(const void *a, const void *b)
{
	return strcmp(*(const char *const *)a, *(const char *const *)b);
}

static int is_start_var(const char *name)
{
	for (size_t i = 0; dps_start_var_at(i); i++)
		if (strcmp(dps_start_var_at(i)->name, name) == 0)
			return 1;
	return 0;
}

static int cmd_show(dps_call *c, value *out)
{
	dps_interp *in = c->in;
	FILE *f = in->text;
	*out = VNONE;
	for (size_t i = 0; dps_start_var_at(i); i++) {
		const dps_start_var *sv = dps_start_var_at(i);
		value v;
		if (sv->kind == DPS_VAR_SETTING && dps_get_var(in, sv->name, &v) == 0)
			show_value(f, sv->name, v, sv->help);
	}
	/* the plot options' defaults (set width=100) */
	const char *name;
	value v;
	for (size_t i = 0; in->ui_setting && in->ui_setting(in->ui, i, &name, &v); i++)
		show_value(f, name, v, "a default of plot's options (unset to drop)");
	/* the user's variables (and args), sorted; the constants are not news */
	const dps_scope *g = in->globals;
	const char **names = malloc((g->n ? g->n : 1) * sizeof *names);
	if (!names)
		return call_error(c, -1, "out of memory");
	size_t n = 0;
	for (size_t i = 0; i < g->cap; i++)
		if (g->keys[i] && !is_start_var(g->keys[i]))
			names[n++] = g->keys[i];
	qsort(names, n, sizeof *names, cmp_name);
	for (size_t i = 0; i < n; i++)
		show_value(f, names[i], *scope_get(in->globals, names[i]), NULL);
	free(names);
	return 0;
}

const dps_builtin dps_session_commands[] = {
	{.name = "show", .is_command = 1, .fn = cmd_show,
	 .summary = "the settings (mu, lambda, tolerances, digits, ascii) and your variables",
	 .help = "Prints one line a variable: the settings the commands read first, the defaults `set` gave the "
	         "plot options, then every other variable in name order (args, _ for the last result, yours); a "
	         "long list or a table is given by its size.",
	 .example = "show"},
	{0},
};
