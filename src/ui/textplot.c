/* textplot.c: the text printer: a rendered grid to a FILE* as UTF-8 or
 * ASCII, with ANSI SGR colour only when the caller asks for it, emitted
 * only where the colour changes. */
#include <string.h>

#include "ui/grid.h"

static int same_look(const dps_cell *a, const dps_cell *b)
{
	return a->fg == b->fg && a->bg == b->bg && a->attr == b->attr;
}

static int is_plain(const dps_cell *c)
{
	return c->fg == DPS_COLOUR_DEFAULT && c->bg == DPS_COLOUR_DEFAULT && c->attr == 0;
}

/* SGR for a cell's look, from a reset state. */
static void put_sgr(FILE *f, const dps_cell *c)
{
	fputs("\033[0", f);
	if (c->attr & DPS_ATTR_BOLD)
		fputs(";1", f);
	if (c->attr & DPS_ATTR_FAINT)
		fputs(";2", f);
	if (c->fg != DPS_COLOUR_DEFAULT)
		fprintf(f, ";%d", 30 + c->fg - 1);
	if (c->bg != DPS_COLOUR_DEFAULT)
		fprintf(f, ";%d", 40 + c->bg - 1);
	fputc('m', f);
}

int dps_colour_default(int is_tty, const char *term, const char *no_color)
{
	if (no_color && *no_color)
		return 0;
	return is_tty && term && *term && strcmp(term, "dumb") != 0;
}

int dps_grid_print(const dps_grid *g, FILE *f, int utf8, int ansi)
{
	for (int y = 0; y < g->h; y++) {
		const dps_cell *row = &g->cells[(size_t)y * (size_t)g->w];
		int end = g->w;
		while (end > 0 && row[end - 1].ch == L' ' && (!ansi || row[end - 1].bg == DPS_COLOUR_DEFAULT))
			end--;
		dps_cell plain = {L' ', 0, 0, 0};
		const dps_cell *look = &plain;
		for (int x = 0; x < end; x++) {
			const dps_cell *c = &row[x];
			if (ansi && !same_look(c, look)) {
				put_sgr(f, c);
				look = c;
			}
			wchar_t ch = c->ch;
			if (!utf8 && (ch < 0x20 || ch >= 0x7F))
				ch = L'?';
			if (grid_utf8_put(f, ch) < 0)
				return -1;
		}
		if (ansi && !is_plain(look))
			fputs("\033[0m", f);
		fputc('\n', f);
	}
	return ferror(f) ? -1 : 0;
}

int dps_plot_print(const dps_plot *p, const dps_render_opts *o, FILE *f)
{
	dps_grid g;
	int rc = dps_plot_render(p, o, &g);
	if (rc == 0)
		rc = dps_grid_print(&g, f, o->utf8, o->colour);
	dps_grid_free(&g);
	return rc;
}
