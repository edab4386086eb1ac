/* statements.c: each top-level statement of the given scripts timed as the
 * REPL would run it (make bench: the paper's scripts).  Issue 19 asks that
 * every command over the paper's ranges answer within 50 ms.  Each script
 * runs in an interpreter of its own (no arguments, plots off, its tables
 * and prints to /dev/null), one top-level statement at a time: a statement
 * is the text from the start of the line where the parser found it to
 * where the next one's starts (statements on one line run together), run
 * as its own source with the script's path (includes resolve as in
 * the script).  A loop or a function's definition counts as one statement,
 * as when typed at the prompt.  Printed: each statement over the limit (or
 * with -a every one), wall and CPU time (all threads), the script's line and
 * the statement's first line; then each script's total.
 * Usage: statements [-a] [-l ms] FILE.dps... */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "lang/command.h"
#include "lang/interp.h"
#include "lang/parse.h"
#include "ui/plot_table.h"

static double now_ms(clockid_t c)
{
	struct timespec ts;
	clock_gettime(c, &ts);
	return 1e3 * (double)ts.tv_sec + 1e-6 * (double)ts.tv_nsec;
}

static char *read_file(const char *path, size_t *len)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return NULL;
	size_t cap = 1 << 16, n = 0;
	char *s = malloc(cap);
	for (size_t k; s && (k = fread(s + n, 1, cap - n - 1, f)) > 0;) {
		n += k;
		if (n + 1 == cap) {
			char *t = realloc(s, cap *= 2);
			if (!t) {
				free(s);
				s = NULL;
			}
			s = t;
		}
	}
	fclose(f);
	if (s)
		s[n] = '\0';
	*len = n;
	return s;
}

/* The byte offsets where the top-level statements of src start; their
 * count, -1 on a syntax error or no memory. */
static long statement_starts(const dps_source *src, size_t *at, size_t max)
{
	dps_error e = {0};
	dps_parser *P = dps_parser_new(src, &e);
	if (!P)
		return -1;
	long n = 0;
	for (;;) {
		dps_arena *a = dps_arena_new(src);
		dps_node *stmt;
		int r = a ? dps_parse_statement(P, a, &stmt) : -1;
		/* the start of its line (its node's place may be an operator
		 * inside it); statements sharing a line run together */
		if (r > 0 && (size_t)n < max && (n == 0 || at[n - 1] != (size_t)stmt->loc.offset))
			at[n++] = (size_t)stmt->loc.offset;
		dps_arena_unref(a);
		if (r <= 0) {
			n = r < 0 ? -1 : n;
			break;
		}
	}
	dps_parser_free(P);
	return n;
}

int main(int argc, char **argv)
{
	int all = 0;
	double limit = 50;
	int i = 1;
	for (; i < argc && argv[i][0] == '-'; i++) {
		if (!strcmp(argv[i], "-a"))
			all = 1;
		else if (!strcmp(argv[i], "-l") && i + 1 < argc)
			limit = atof(argv[++i]);
		else {
			fprintf(stderr, "usage: %s [-a] [-l ms] FILE.dps...\n", argv[0]);
			return 2;
		}
	}
	dps_builtins_register(dps_plot_commands);
	FILE *null = fopen("/dev/null", "w");
	int bad = !null;
	for (; !bad && i < argc; i++) {
		size_t len;
		char *text = read_file(argv[i], &len);
		dps_source *whole = text ? dps_source_new(argv[i], argv[i], text, len) : NULL;
		static size_t at[4096];
		long n = whole ? statement_starts(whole, at, sizeof at / sizeof at[0]) : -1;
		dps_interp *in = n >= 0 ? dps_interp_new(0, NULL) : NULL;
		if (!in) {
			fprintf(stderr, "statements: %s: cannot read or parse it\n", argv[i]);
			bad = 1;
			break;
		}
		in->plot_mode = PLOT_NONE;
		in->out = in->text = null;
		double wall = 0, cpu = 0;
		int over = 0;
		for (long k = 0; k < n; k++) {
			const size_t end = k + 1 < n ? at[k + 1] : len;
			/* the lines before it blank, so that its line numbers are the script's */
			char *piece = malloc(end + 1);
			if (!piece) {
				bad = 1;
				break;
			}
			for (size_t b = 0; b < at[k]; b++)
				piece[b] = text[b] == '\n' ? '\n' : ' ';
			memcpy(piece + at[k], text + at[k], end - at[k]);
			dps_source *src = dps_source_new(argv[i], argv[i], piece, end);
			free(piece);
			if (!src) {
				bad = 1;
				break;
			}
			const double w0 = now_ms(CLOCK_MONOTONIC), c0 = now_ms(CLOCK_PROCESS_CPUTIME_ID);
			int rc = dps_run_source(in, src);
			const double w = now_ms(CLOCK_MONOTONIC) - w0, c = now_ms(CLOCK_PROCESS_CPUTIME_ID) - c0;
			wall += w;
			cpu += c;
			int line = 1;
			for (size_t b = 0; b < at[k]; b++)
				line += text[b] == '\n';
			const char *nl = strchr(text + at[k], '\n');
			const int shown = (int)((nl ? (size_t)(nl - text) : len) - at[k]);
			if (all || w > limit) {
				over += w > limit;
				printf("%s:%d: %8.1f ms wall %8.1f ms CPU%s  %.*s\n", argv[i], line, w, c, w > limit ? " >" : "  ",
				       shown > 70 ? 70 : shown, text + at[k]);
			}
			if (rc) {
				fprintf(stderr, "statements: %s:%d: the statement failed: %s\n", argv[i], line, in->err.msg);
				bad = 1;
			}
			dps_source_unref(src);
			if (bad)
				break;
		}
		printf("%s: %ld statements, %d over %.0f ms; all %.1f ms wall, %.1f ms CPU\n", argv[i], n, over, limit,
		       wall, cpu);
		dps_interp_free(in);
		dps_source_unref(whole);
		dps_sources_collect();
		free(text);
	}
	if (null)
		fclose(null);
	return bad;
}
