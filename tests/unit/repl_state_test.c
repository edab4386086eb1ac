/* repl_state_test.c: what the REPL relies on: after an error (syntax,
 * runtime, Ctrl-C) the interpreter keeps its variables and functions and
 * runs the next line; incomplete input is told apart from a syntax error,
 * also when the lines are lexed one at a time. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "lang/interp.h"
#include "lang/lex.h"

static dps_interp *in;

/* Run one REPL line as repl.c does: a "<stdin>" source parsed whole, then
 * run, the error printed, what the line did not keep freed. */
static int line(const char *text, char *msg, size_t n)
{
	dps_source *src = dps_source_new("<stdin>", NULL, text, strlen(text));
	dps_program *prog = NULL;
	dps_error syntax = {0};
	int rc = 1;
	if (dps_program_parse(src, &syntax, &prog))
		in->err = syntax;
	else
		rc = dps_program_run(in, prog);
	if (msg) {
		FILE *f = fmemopen(msg, n, "w");
		if (rc)
			dps_error_print(f, &in->err);
		fclose(f);
	}
	dps_program_free(prog);
	dps_source_unref(src);
	dps_sources_collect();
	return rc;
}

static double num(const char *name)
{
	value v;
	return dps_get_var(in, name, &v) == 0 && v.kind == V_NUM ? v.num : -999;
}

static int incomplete(const char *text)
{
	dps_error e = {0};
	dps_source *src = dps_source_new("<stdin>", NULL, text, strlen(text));
	dps_program *prog = NULL;
	int more = dps_program_parse(src, &e, &prog) && e.incomplete;
	dps_program_free(prog);
	dps_source_unref(src);
	return more;
}

int main(void)
{
	char msg[1024];
	in = dps_interp_new(0, NULL);
	in->out = in->text = fopen("/dev/null", "w");

	check(line("x = 41; def f(a) { return a + 1 }", NULL, 0) == 0, "x and f are defined");
	check(line("y = x +)", msg, sizeof msg) == 1, "a syntax error fails the line");
	check(line("y = f(x) + nosuch", msg, sizeof msg) == 1, "an unknown name fails the line");
	check(strcmp(msg, "<stdin>:1:12: error: unknown name 'nosuch'\n"
	                  "y = f(x) + nosuch\n"
	                  "           ^\n") == 0, "the runtime error is located in <stdin>: %s", msg);
	value v;
	check(dps_get_var(in, "y", &v) != 0, "the failed assignment set nothing");
	int rc = line("x = 1; q = nosuch; x = 2", NULL, 0);
	check(rc == 1 && num("x") == 1, "statements before the error ran, those after did not (x = %g)",
	      num("x"));
	rc = line("mu = -1; linear", msg, sizeof msg);
	check(rc == 1 && strstr(msg, "linear: mu must be"), "a command error: %s", msg);
	rc = line("mu = 1; z = f(x + 40)", NULL, 0);
	check(rc == 0 && num("z") == 42, "the next line runs with x and f intact (z = %g)", num("z"));

	dps_interrupt_flag = 1;   /* Ctrl-C, as the SIGINT handler leaves it */
	rc = line("while 1 { x = x + 1 }", msg, sizeof msg);
	check(rc == 1 && in->err.interrupted, "Ctrl-C stops a loop: %s", msg);
	dps_interrupt_flag = 0;   /* session_interrupt_reset() before the next line */
	rc = line("w = z", NULL, 0);
	check(rc == 0 && num("w") == 42, "after Ctrl-C the session goes on (w = %g)", num("w"));

	/* a line's text is freed once nothing holds it: a function holds the
	 * text it was defined in, for as long as an error inside it may quote it */
	check(line("def g() { l[1] = 0; return nosuch }", NULL, 0) == 0
	      && line("l = [g]; def g() { return 1 }", NULL, 0) == 0, "the first g is held by l only");
	rc = line("l[1]()", msg, sizeof msg);
	check(rc == 1 && strcmp(msg, "<stdin>:1:28: error: unknown name 'nosuch'\n"
	                             "def g() { l[1] = 0; return nosuch }\n"
	                             "                           ^\n") == 0,
	      "an error in a function that the end of its own call frees quotes the line that defined it: %s",
	      msg);

	check(incomplete("if 1 {"), "an open brace asks for more");
	check(incomplete("x = (1 +"), "an open parenthesis asks for more");
	check(incomplete("print \"abc"), "an open string at the end asks for more");
	check(!incomplete("x = 1)"), "an unmatched ')' is an error, not more input");
	check(!incomplete("else { }"), "'else' alone is an error, not more input");

	/* the REPL's line-at-a-time lexing agrees with lexing the whole text */
	static const struct {
		const char *lines[4];
		int more[4];   /* after each line: 1 when more lines are needed */
		const char *why;
	} typed[] = {
		{{"def f() {", "return 1", "}"}, {1, 1, 0}, "a block"},
		{{"x = 1 +", "", "2"}, {1, 1, 0}, "a trailing operator, a blank line"},
		{{"x = (1,", "# a comment", "2)"}, {1, 1, 0}, "an open parenthesis, a comment line"},
		{{"print \"abc", "x\""}, {1, 0}, "a string open at the end of a line, then an error"},
		{{"x = [1, 2", "]]"}, {1, 0}, "a bracket closed twice: an error for the parser"},
		{{"if 1 { print [", "1] }"}, {1, 0}, "brackets inside a block"},
	};
	for (size_t k = 0; k < sizeof typed / sizeof typed[0]; k++) {
		dps_lex_state st = {0};
		int ok = 1;
		for (size_t i = 0; i < 4 && typed[k].lines[i]; i++)
			ok &= dps_lex_line(&st, typed[k].lines[i], strlen(typed[k].lines[i])) == typed[k].more[i];
		check(ok, "line by line: %s", typed[k].why);
	}

	fclose(in->out);
	dps_interp_free(in);
	dps_sources_collect();
	return check_done();
}
