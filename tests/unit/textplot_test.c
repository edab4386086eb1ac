/* textplot_test.c: the text printer on hand-made grids: SGR only where the
 * look changes and reset at line ends, none without ansi, ASCII
 * replacement, trailing blanks trimmed, control characters of labels
 * spelled out; the colour-by-default policy and the size limits. */
#if !defined _XOPEN_SOURCE || _XOPEN_SOURCE < 700  /* open_memstream */
#undef _XOPEN_SOURCE
#define _XOPEN_SOURCE 700
#endif
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ui/grid.h"

#include "check.h"

static char *print(const dps_grid *g, int utf8, int ansi)
{
	char *buf = NULL;
	size_t len;
	FILE *f = open_memstream(&buf, &len);
	if (!f || dps_grid_print(g, f, utf8, ansi) != 0)
		exit(1);
	fclose(f);
	return buf;
}

int main(void)
{
	dps_grid g;
	if (grid_alloc(&g, 8, 2) != 0)
		return 1;
	grid_text(&g, 0, 0, "ab", 1, DPS_COLOUR_RED, 0);
	grid_text(&g, 2, 0, "c", 1, DPS_COLOUR_BLUE, 0);
	grid_text(&g, 3, 0, "d", 1, 0, 0);
	grid_text(&g, 0, 1, "φ⠿", 1, 0, DPS_ATTR_BOLD);

	char *s = print(&g, 1, 1);
	const char *want = "\033[0;31mab\033[0;34mc\033[0md\n\033[0;1mφ⠿\033[0m\n";
	CHECK(strcmp(s, want) == 0, "ansi output: %s", s);
	free(s);

	s = print(&g, 1, 0);
	CHECK(strcmp(s, "abcd\nφ⠿\n") == 0, "plain output: %s", s);
	free(s);

	s = print(&g, 0, 0);
	CHECK(strcmp(s, "abcd\n??\n") == 0, "ASCII output: %s", s);
	free(s);
	dps_grid_free(&g);

	/* ASCII text: the paper's symbols spelled, Latin-1 letters without
	 * their accents (tester 4: a title's ü read ?, a label's é e) */
	if (grid_alloc(&g, 24, 1) != 0)
		return 1;
	grid_text(&g, 0, 0, "φ0 ü é Ç ß ÿ À ⠿", 0, 0, 0);
	s = print(&g, 0, 0);
	CHECK(strcmp(s, "phi0 u e C s y A ?\n") == 0, "ASCII spellings: %s", s);
	free(s);
	dps_grid_free(&g);

	CHECK(dps_colour_default(1, "xterm-256color", NULL) == 1, "a terminal gets colour");
	CHECK(dps_colour_default(1, "xterm", "") == 1, "an empty NO_COLOR does not count");
	CHECK(dps_colour_default(1, "xterm", "1") == 0, "NO_COLOR=1 turns colour off");
	CHECK(dps_colour_default(0, "xterm", NULL) == 0, "not a tty: no colour");
	CHECK(dps_colour_default(1, "dumb", NULL) == 0, "TERM=dumb: no colour");
	CHECK(dps_colour_default(1, NULL, NULL) == 0, "no TERM: no colour");

	int w, h;
	dps_text_size(0, 0, &w, &h);
	CHECK(w == 80 && h == 24, "0x0 falls back to 80x24");
	dps_text_size(-5, 40, &w, &h);
	CHECK(w == 80 && h == 40, "a bad width alone falls back");
	dps_text_size(132, 50, &w, &h);
	CHECK(w == 132 && h == 50, "a given size is kept");
	dps_text_size(10000, 1000000000L, &w, &h);
	CHECK(w == DPS_TEXT_MAX && h == DPS_TEXT_MAX, "a size beyond the largest is cut to it: %dx%d", w, h);

	/* Labels come from scripts and files: control characters (an escape
	 * sequence that would retitle the window, C1 CSI, a newline that
	 * would break the plot's rows) are spelled out, in UTF-8 and ASCII;
	 * malformed or overlong UTF-8 (a hidden ESC) becomes U+FFFD or '?'. */
	static const struct { const char *label; int utf8; const char *shown; } controls[] = {
		{"a\033]0;x\007b", 1, "a\\x1b]0;x\\x07b\n"},
		{"c\302\233d\tq\n", 1, "c\\x9bd\\tq\\n\n"},
		{"e\033[31m\177", 0, "e\\x1b[31m\\x7f\n"},
		{"f\233\300\233g", 1, "f\xef\xbf\xbd\xef\xbf\xbdg\n"},
		{"h\340\200\233", 0, "h?\n"},
	};
	for (size_t i = 0; i < sizeof controls / sizeof controls[0]; i++) {
		dps_grid t;
		if (grid_alloc(&t, 24, 1) != 0)
			return 1;
		int n = grid_text(&t, 0, 0, controls[i].label, controls[i].utf8, 0, 0);
		CHECK(n == grid_text_width(controls[i].label, controls[i].utf8), "label %zu: width %d", i, n);
		s = print(&t, controls[i].utf8, 1);
		CHECK(strcmp(s, controls[i].shown) == 0 && !strchr(s, '\033'), "label %zu shown as %s", i, s);
		free(s);
		dps_grid_free(&t);
	}
	return check_done();
}
