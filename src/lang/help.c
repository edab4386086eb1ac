/* help.c: `help` and `help NAME`, generated from the built-in table and a
 * few topics about the language itself. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lang/command.h"
#include "lang/help.h"
#include "lang/lex.h"
#include "lang/scriptpath.h"
#include "lang/vars.h"

static const struct {
	const char *name;
	const char *text;
} topics[] = {
	{.name = "language",
	 .text = "Statements end at a newline or ';'.  # starts a comment.\n"
	 "  x = expr    x += 1 (also -= *= /=)     help variables: what commands read\n"
	 "  print a, b      printf \"%.3f\\n\", x\n"
	 "  if c { } else if c { } else { }     for x in list-or-table { }     while c { }\n"
	 "  def f(a, b=2) { return a + b }      break   continue   return\n"
	 "  assert cond, \"message\"        include \"file.dps\"    save t \"file.tsv\"\n"
	 "  help [name]    show    quit [status]\n"
	 "Values: numbers, strings, lists [1, 2], ranges a:h:b (b included), tables, functions.\n"
	 "Operators, loosest first: : or and not == != < <= > >= + - * / % -x ^ (or **)\n"
	 "call index .col.  Lists compute element-wise; x[1] is the first, x[-1] the last,\n"
	 "x[x > 0] the elements where a comparison holds; t.col is a column, t[i] a row,\n"
	 "t[t.A1 > 0.3] the rows where it holds.  _ is the last result printed.\n"},
	{.name = "variables",
	 .text = "mu      m2/m1, the mass ratio (default 1)          Eq. (5), from 1e-3 to 1e3\n"
	 "lambda  l2/l1, the length ratio (default 1)        Eq. (5), from 1e-3 to 1e3\n"
	 "rtol    relative tolerance of the integrator (default 1e-13)\n"
	 "atol    absolute tolerance of the integrator (default 1e-13)\n"
	 "digits  significant digits of a printed table (default 10, 1 to 17)\n"
	 "ascii   1: plots drawn in ASCII, not braille (default 0; dps --ascii sets 1)\n"
	 "args    the script's arguments (numbers where they read as numbers)\n"
	 "_       the last result printed\n"
	 "pi e nan inf   constants: they cannot be assigned to\n"
	 "A command takes mu, lambda (rtol, atol if it integrates) for one call only:\n"
	 "linear lambda=4/3, t = nnm(mode=1, A1=0.3, mu=2) leave the variables alone.\n"
	 "A new variable one slip away (lamda, Lambda) is warned of; show lists them all.\n"
	 "mu and lambda may also be written with the Greek letters.\n"},
	{.name = "ranges",
	 .text = "a:h:b is the list a, a+h, ..., up to b inclusive (b counts when within 1e-9 |h|);\n"
	 "a:b steps by 1.  A zero step, or a step pointing away from b, is an error.\n"
	 "0.1:0.1:0.7 has 7 elements.  At most 10000000 elements.\n"},
	{.name = "tables",
	 .text = "Commands return tables.  t.col is a column (a list), t[i] the i-th row (1-based),\n"
	 "t[2:5] rows 2 to 5, len(t) the number of rows, columns(t) the names.\n"
	 "t[t.A1 > 0.3] the rows where a condition holds.\n"
	 "table(A1=list, A2=list) builds one; save t \"f.tsv\" writes it, every digit;\n"
	 "load(\"f.tsv\") reads it back, or a CSV file; # lines are comments, ~/ is $HOME.\n"
	 "digits = 6 prints 6 significant digits.\n"
	 "With --tsv every printed table goes to stdout as TSV; in a script, a simulate\n"
	 "or poincare statement of its own at top level streams its rows, none kept (not\n"
	 "as _ either); poincare writes each orbit once it and those before it are done.\n"},
	{.name = "limits",
	 .text = "Each is a located error, checked before the memory is taken:\n"
	 "  a script or included file: 64 MiB      names: 255 characters\n"
	 "  brackets ( [ { open at once: 256       nested blocks and expressions: 200\n"
	 "  evaluation depth: 1000 (a chain 1+1+...+1 is as deep as it is long)\n"
	 "  nested calls of functions: 200         nested includes: 64 (cycles are errors)\n"
	 "  list or range: 10000000 elements, counting those of the lists inside (each time)\n"
	 "  lists inside lists: 1000 deep          printf width or precision: 10000\n"
	 "  string: 64 MiB, never a NUL byte (%c takes 1 to 255)\n"
	 "  table: 134217728 cells; a command's table: 10000000 rows (1e10 streamed, --tsv)\n"
	 "  simulate: tend <= 1e7   poincare: crossings <= 1000000   amplitudes: |A| < pi\n"
	 "  mu, lambda: 1e-3 to 1e3 (where the model is verified)\n"
	 "  starting angles: |phi0|, |psi0| <= 1000 rad   starting velocities: <= 1000\n"
	 "Division by zero follows IEEE: 1/0 = inf, -1/0 = -inf, 0/0 = nan, x % 0 = nan.\n"},
	{.name = "lab",
	 .text = "A lab sheet to work through: dps lab/normal-modes.dps (in the source tree,\n"
	 "src/dps scripts/lab/normal-modes.dps); dps -i lab/normal-modes.dps stays at the\n"
	 "prompt afterwards with its variables.  Each step says what to read and to type,\n"
	 "then checks its numbers with assert:\n"
	 "  1. mu, lambda and the linear modes, Eqs. 13-20   help variables, help linear\n"
	 "  2. both NNMs at one amplitude, A1 = 0.3          help fscan, help nnm, help simulate\n"
	 "  3. a Poincare map going chaotic as E rises       help poincare, help plot\n"},
	/* read from the disk when asked: DPS_PATH and the installed scripts */
	{.name = "scripts"},
};

/* "nnm mode=... A1=... [Eend=min(Esep,Es)]"; "plot ... [title=...]" */
static void command_usage(FILE *f, const dps_builtin *b)
{
	const int options = b->arity == DPS_OPTIONS;
	fprintf(f, "%s%s", b->name, options ? " ..." : "");
	for (int i = 0; i < b->nparams; i++) {
		const dps_param *p = &b->params[i];
		if (p->def)
			fprintf(f, " [%s=%s]", p->name, p->def);
		else if (options)
			fprintf(f, " [%s=...]", p->name);
		else
			fprintf(f, " %s=...", p->name);
	}
	fputc('\n', f);
}

/* "linspace(a, b, n)"; "min(...)"; "series(..., label=, style=)" */
static void function_usage(FILE *f, const dps_builtin *b)
{
	const int options = b->arity == DPS_OPTIONS;
	fprintf(f, "%s(%s", b->name, options ? "..." : "");
	for (int i = 0; i < b->nparams; i++) {
		if (options)
			fprintf(f, ", %s=", b->params[i].name);
		else
			fprintf(f, "%s%s", i ? ", " : "", b->params[i].name);
	}
	fputs(b->arity == DPS_VARIADIC ? "...)\n" : ")\n", f);
}

static void builtin_help(FILE *f, const dps_builtin *b)
{
	fputs("usage: ", f);
	if (b->is_command)
		command_usage(f, b);
	else
		function_usage(f, b);
	fprintf(f, "%s%s%s\n", b->summary, b->equations ? " - " : "", b->equations ? b->equations : "");
	if (b->nparams) {
		fputs("arguments:\n", f);
		for (int i = 0; i < b->nparams; i++) {
			const dps_param *p = &b->params[i];
			char def[48];
			if (p->def)
				snprintf(def, sizeof def, "(default %s)", p->def);
			else
				snprintf(def, sizeof def, "%s", b->arity == DPS_OPTIONS ? "(optional)" : "(required)");
			fprintf(f, "  %-10s %-16s %s\n", p->name, def, p->help ? p->help : "");
		}
	}
	if (b->columns)
		fprintf(f, "columns: %s\n", b->columns);
	if (b->help)
		fprintf(f, "%s\n", b->help);
	if (b->example)
		fprintf(f, "example: %s\n", b->example);
}

int (*dps_help_show)(FILE *f, const char *text, size_t len);

static int help_write(FILE *f, const char *topic)
{
	if (!topic) {
		fputs("Analysis commands (as a statement `nnm mode=1 A1=0.1:0.1:0.5` prints the table;\n"
		      "as a call `t = nnm(mode=1, A1=0.1)` returns it):\n", f);
		for (size_t g = 0; dps_builtin_groups[g]; g++)
			for (const dps_builtin *b = dps_builtin_groups[g]; b->name; b++)
				if (b->is_command)
					fprintf(f, "  %-10s %s\n", b->name, b->summary);
		fputs("Functions:\n", f);
		for (size_t g = 0; dps_builtin_groups[g]; g++)
			for (const dps_builtin *b = dps_builtin_groups[g]; b->name; b++)
				if (!b->is_command)
					fprintf(f, "  %-10s %s\n", b->name, b->summary);
		fputs("Topics: help language, help variables, help ranges, help tables, help limits,\n"
		      "help scripts (the scripts dps finds by name), help lab (a lab sheet to follow);\n"
		      "help NAME for any command.\n", f);
		return 0;
	}
	const dps_builtin *b = dps_builtin_find(topic);
	if (b) {
		builtin_help(f, b);
		return 0;
	}
	for (size_t i = 0; i < sizeof topics / sizeof topics[0]; i++)
		if (strcmp(topics[i].name, topic) == 0) {
			if (topics[i].text)
				fputs(topics[i].text, f);
			else
				dps_script_list(f);
			return 0;
		}
	for (size_t i = 0; dps_keyword(i); i++)
		if (strcmp(dps_keyword(i), topic) == 0) {
			fputs(topics[0].text, f);
			return 0;
		}
	for (size_t i = 0; dps_start_var_at(i); i++) {
		const dps_start_var *v = dps_start_var_at(i);
		if (strcmp(v->name, topic) == 0) {
			if (v->help)
				fprintf(f, "%s is a variable the commands read: %s.\n", v->name, v->help);
			else
				fprintf(f, "%s is a constant.\n", v->name);
			fputs("help variables tells of them all; show prints their values.\n", f);
			return 0;
		}
	}
	return -1;
}

const char *dps_help_suggest(const char *topic, char *buf, size_t n)
{
	dps_near near;
	dps_near_init(&near, topic);
	dps_builtins_offer(&near, 0);
	for (size_t i = 0; i < sizeof topics / sizeof topics[0]; i++)
		dps_near_offer(&near, topics[i].name);
	for (size_t i = 0; dps_keyword(i); i++)
		dps_near_offer(&near, dps_keyword(i));
	for (size_t i = 0; dps_start_var_at(i); i++)
		dps_near_offer(&near, dps_start_var_at(i)->name);
	if (near.best)
		snprintf(buf, n, "did you mean 'help %s'? ", near.best);
	else if (n)
		buf[0] = '\0';
	return buf;
}

/* The whole text first, when the ui shows it its own way. */
int dps_help(FILE *f, const char *topic)
{
	if (!dps_help_show)
		return help_write(f, topic);
	char *text = NULL;
	size_t len = 0;
	FILE *m = open_memstream(&text, &len);
	if (!m)
		return help_write(f, topic);
	int rc = help_write(m, topic);
	if (fclose(m) != 0) {
		free(text);
		return help_write(f, topic);
	}
	if (rc == 0)
		dps_help_show(f, text, len);
	free(text);
	return rc;
}

/* For completion: every help topic name in turn (NULL at the end). */
const char *dps_help_topic(size_t i)
{
	return i < sizeof topics / sizeof topics[0] ? topics[i].name : NULL;
}
