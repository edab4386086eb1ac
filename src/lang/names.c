/* names.c: the names of the language from their own tables (the lexer's
 * keywords, the command table, a new session's variables, help's topics),
 * for the editor and shell support, whose tests compare against them; and
 * the command table's parameters and columns, for the man page's test. */
#include <stdlib.h>
#include <string.h>

#include "lang/command.h"
#include "lang/lex.h"
#include "lang/help.h"
#include "lang/names.h"

typedef struct {
	const char **v;
	size_t n, cap;
	int nomem;
} name_set;

static void add_name(const char *name, void *ud)
{
	name_set *s = ud;
	if (s->n == s->cap) {
		size_t cap = s->cap ? 2 * s->cap : 64;
		const char **nv = realloc(s->v, cap * sizeof *nv);
		if (!nv) {
			s->nomem = 1;
			return;
		}
		s->v = nv;
		s->cap = cap;
	}
	s->v[s->n++] = name;
}

static int cmp_name(const void *a, const void *b)
{
	return strcmp(*(const char *const *)a, *(const char *const *)b);
}

static void print_sorted(FILE *f, const char *kind, name_set *s)
{
	if (s->n)
		qsort(s->v, s->n, sizeof s->v[0], cmp_name);
	for (size_t i = 0; i < s->n; i++)
		fprintf(f, "%s %s\n", kind, s->v[i]);
	s->n = 0;
}

int dps_names_print(FILE *f, dps_interp *in)
{
	name_set s = {0};
	for (size_t i = 0; dps_keyword(i); i++)
		add_name(dps_keyword(i), &s);
	print_sorted(f, "keyword", &s);
	for (int commands = 1; commands >= 0; commands--) {
		for (size_t g = 0; dps_builtin_groups[g]; g++)
			for (const dps_builtin *b = dps_builtin_groups[g]; b->name; b++)
				if (b->is_command == commands)
					add_name(b->name, &s);
		print_sorted(f, commands ? "command" : "function", &s);
	}
	dps_each_var(in, add_name, &s);
	print_sorted(f, "variable", &s);
	for (size_t i = 0; dps_help_topic(i); i++)
		add_name(dps_help_topic(i), &s);
	print_sorted(f, "topic", &s);
	free(s.v);
	return s.nomem ? -1 : 0;
}

static const char *ptype_name(dps_ptype t)
{
	static const char *const names[] = {
		[P_ANY] = "any", [P_NUM] = "number", [P_INT] = "integer", [P_NUMLIST] = "numbers",
		[P_LIST] = "list", [P_STR] = "string", [P_TABLE] = "table", [P_RANGE] = "range",
	};
	return names[t];
}

int dps_params_print(FILE *f)
{
	for (size_t g = 0; dps_builtin_groups[g]; g++)
		for (const dps_builtin *b = dps_builtin_groups[g]; b->name; b++) {
			const char *kind = b->is_command ? "command" : "function";
			const char *role = b->arity == DPS_OPTIONS ? "option" : "param";
			for (int i = 0; i < b->nparams; i++) {
				const dps_param *p = &b->params[i];
				fprintf(f, "%s\t%s\t%s\t%s\t%s", kind, b->name, role, p->name, ptype_name(p->type));
				if (p->def)
					fprintf(f, "\tdefault\t%s\n", p->def);
				else
					fputs(b->arity == DPS_OPTIONS ? "\tunset\n" : "\trequired\n", f);
			}
			if (b->columns)
				fprintf(f, "%s\t%s\tcolumns\t%s\n", kind, b->name, b->columns);
		}
	return ferror(f) ? -1 : 0;
}
