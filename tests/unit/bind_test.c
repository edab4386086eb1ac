/* bind_test.c: the one binder of arguments (lang/call.c), for user
 * functions and built-ins alike, and the command table's key=value options
 * (DPS_OPTIONS): a test command declares them as plot's are to be, and
 * scripts call it; what its function receives, the errors, `help` and
 * dps --list-params are checked against what the table declares. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "lang/command.h"
#include "lang/help.h"
#include "lang/interp.h"
#include "lang/names.h"

/* What the test command saw in its last call. */
static struct {
	size_t nextra;
	double extra[8];
	int extra_named;        /* an extra[] with a name: never, with DPS_OPTIONS */
	int given[4];
	const char *title;      /* NULL when not set */
	double range[2], width;
	size_t nlines;
} seen;

enum { O_TITLE, O_XRANGE, O_WIDTH, O_HLINE, O_COUNT };

static const dps_param opts[] = {
	[O_TITLE] = {.name = "title", .type = P_STR, .help = "a title"},
	[O_XRANGE] = {.name = "xrange", .type = P_RANGE, .help = "[low, high]"},
	[O_WIDTH] = {.name = "width", .type = P_NUM, .def = "0", .help = "0: the terminal's"},
	[O_HLINE] = {.name = "hline", .type = P_NUMLIST, .help = "reference lines"},
};

static char title_buf[64];

static int cmd_opts(dps_call *c, value *out)
{
	memset(&seen, 0, sizeof seen);
	seen.nextra = c->nextra;
	for (size_t i = 0; i < c->nextra && i < 8; i++) {
		seen.extra[i] = c->extra[i].kind == V_NUM ? c->extra[i].num : NAN;
		seen.extra_named |= c->extra_name[i] != NULL;
	}
	for (int k = 0; k < O_COUNT; k++)
		seen.given[k] = c->given[k];
	if (c->given[O_TITLE]) {
		snprintf(title_buf, sizeof title_buf, "%s", call_str(c, O_TITLE));
		seen.title = title_buf;
	}
	if (c->given[O_XRANGE])
		call_range(c, O_XRANGE, seen.range);
	seen.width = call_num(c, O_WIDTH);
	seen.nlines = c->given[O_HLINE] ? call_list(c, O_HLINE)->n : 0;
	*out = value_num((double)c->nextra);
	return 0;
}

/* Options whose values the command checks itself (own_check), as plot's
 * width= and hline= are: the binder checks only that they are numbers. */
static const dps_param own_opts[] = {
	{.name = "size", .type = P_INT, .own_check = 1, .help = "any number"},
	{.name = "marks", .type = P_NUMLIST, .own_check = 1, .help = "any numbers"},
	{.name = "span", .type = P_RANGE, .help = "[low, high]"},
};

static struct {
	double size;
	size_t nmarks;
	double mark;   /* the first */
} own_seen;

static int cmd_own(dps_call *c, value *out)
{
	own_seen.size = c->given[0] ? call_num(c, 0) : -1;
	own_seen.nmarks = c->given[1] ? call_list(c, 1)->n : 99;
	own_seen.mark = own_seen.nmarks && c->given[1] ? call_list(c, 1)->v[0].num : -1;
	*out = VNONE;
	return 0;
}

static const dps_builtin group[] = {
	{.name = "opts", .is_command = 1, DPS_PARAMS(opts), .arity = DPS_OPTIONS, .fn = cmd_opts,
	 .summary = "a test of key=value options"},
	{.name = "own", .is_command = 1, DPS_PARAMS(own_opts), .arity = DPS_OPTIONS, .fn = cmd_own,
	 .summary = "a test of options a command checks itself"},
	{0},
};

static dps_interp *in;
static char msg[1024];

/* Run text; 0, or 1 with the error's first line in msg. */
static int run(const char *text)
{
	dps_source *src = dps_source_new("t.dps", NULL, text, strlen(text));
	int rc = dps_run_source(in, src);
	msg[0] = '\0';
	if (rc) {
		FILE *f = fmemopen(msg, sizeof msg, "w");
		dps_error_print(f, &in->err);
		fclose(f);
		msg[strcspn(msg, "\n")] = '\0';
	}
	dps_source_unref(src);
	dps_sources_collect();
	return rc;
}

int main(void)
{
	check(dps_builtins_register(group) == 0, "the test command is registered");
	in = dps_interp_new(0, NULL);
	in->out = in->text = fopen("/dev/null", "w");

	/* options: positional arguments are the rest, in order, names bound */
	check(run("opts 1, title=\"T\", 2, xrange=[0, 0.5], hline=3") == 0 && seen.nextra == 2
	      && seen.extra[0] == 1 && seen.extra[1] == 2 && !seen.extra_named,
	      "positional arguments reach extra[] in order, without the named ones: %s", msg);
	check(seen.title && strcmp(seen.title, "T") == 0 && seen.range[0] == 0 && seen.range[1] == 0.5
	      && seen.nlines == 1, "each option reaches its parameter, checked and converted (hline=3: a list of one)");
	check(seen.given[O_WIDTH] == 0 && seen.width == 0, "an option not given has its default (width = 0)");
	check(run("x = opts(5)") == 0 && seen.nextra == 1 && !seen.given[O_TITLE] && !seen.given[O_XRANGE]
	      && !seen.given[O_HLINE], "an option without a default is not set, and not required");
	check(run("assert opts(7, 8, 9, width=80) == 3") == 0 && seen.width == 80,
	      "called as a function too: %s", msg);

	check(run("own size=nan, marks=[]") == 0 && isnan(own_seen.size) && own_seen.nmarks == 0,
	      "own_check: a non-finite number and an empty list reach the command: %s", msg);
	check(run("own size=2.5, marks=-inf") == 0 && own_seen.size == 2.5 && own_seen.nmarks == 1
	      && isinf(own_seen.mark) && own_seen.mark < 0,
	      "own_check: a fraction for an integer, and a non-finite number as a list of one: %s", msg);

	check(run("def f(a, b=a + 1) { return 10 * a + b }\nassert f(b=5, a=2) == 25\nassert f(3) == 34") == 0,
	      "a user function's arguments by name, by position, and a default from an earlier one: %s", msg);

	/* every error, located at the argument at fault: from the table for
	 * the options, and the same binder's for a fixed built-in and a user
	 * function */
	static const struct {
		const char *script, *error, *what;
	} bad[] = {
		{"opts 1, titel=\"T\"",
		 "t.dps:1:9: error: opts: unknown argument 'titel' (did you mean 'title'? it takes title, xrange, width, hline)",
		 "an unknown option names those there are"},
		{"opts title=1", "t.dps:1:6: error: opts: title must be a string, not a number", "an option's type"},
		{"opts xrange=[1, 0]", "t.dps:1:6: error: opts: xrange must have low < high", "a range increases"},
		{"opts xrange=[1, \"a\"]", "t.dps:1:6: error: opts: xrange must be a list [low, high]",
		 "a range is two numbers"},
		{"opts width=inf", "t.dps:1:6: error: opts: width must be finite (it is inf)",
		 "a command's number is finite"},
		{"own size=\"a\"", "t.dps:1:5: error: own: size must be a whole number, not a string",
		 "own_check still checks the type"},
		{"own marks=[1, \"a\"]", "t.dps:1:5: error: own: marks must be a list of numbers, but element 2 is a string",
		 "own_check still checks the elements' type"},
		{"own span=[0, inf]", "t.dps:1:5: error: own: span must have finite ends", "a range's ends are finite"},
		{"opts title=\"a\", title=\"b\"", "t.dps:1:17: error: opts: argument 'title' is given twice",
		 "an option given twice"},
		{"linspace(1, 2, 3, 4)", "t.dps:1:19: error: linspace: too many arguments (it takes 3)",
		 "a built-in's arguments by position"},
		{"linspace(1, 2, a=3)", "t.dps:1:16: error: linspace: argument 'a' is given twice",
		 "by position and by name"},
		{"f(1, 2, 3)", "t.dps:1:9: error: f() takes 2 arguments, got more", "too many for a user function"},
		{"f(c=1)", "t.dps:1:3: error: f() has no parameter 'c'", "a name a user function does not have"},
		{"f(1, a=2)", "t.dps:1:6: error: f(): 'a' is given twice", "given twice to a user function"},
		{"f(b=2)", "t.dps:1:1: error: f(): missing argument 'a'", "missing for a user function"},
	};
	for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
		check(run(bad[i].script) == 1 && strcmp(msg, bad[i].error) == 0, "%s: %s", bad[i].what, msg);

	/* help and the listing from the same table */
	static char text[1 << 15];
	FILE *f = fmemopen(text, sizeof text, "w");
	dps_help(f, "opts");
	fclose(f);
	check(strstr(text, "usage: opts ... [title=...] [xrange=...] [width=0] [hline=...]\n")
	      && strstr(text, "  title      (optional)       a title\n"), "help from the table:\n%s", text);
	f = fmemopen(text, sizeof text, "w");
	dps_params_print(f);
	fclose(f);
	check(strstr(text, "command\topts\toption\ttitle\tstring\tunset\n")
	      && strstr(text, "command\topts\toption\twidth\tnumber\tdefault\t0\n")
	      && strstr(text, "command\topts\toption\txrange\trange\tunset\n"),
	      "dps --list-params from the table (the man page test reads it)");

	fclose(in->out);
	dps_interp_free(in);
	dps_sources_collect();
	return check_done();
}
