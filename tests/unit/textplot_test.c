/* textplot_test.c: the text printer on hand-made grids: SGR only where the
 * look changes and reset at line ends, none without ansi, ASCII
 * replacement, trailing blanks trimmed; the colour-by-default policy. */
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
	return check_done();
}
