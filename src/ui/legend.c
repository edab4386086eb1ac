/* legend.c: the legend: one entry per labelled series, a sample of its
 * look then its label, inside the plot area in the emptiest corner when
 * that covers no data, else below the plot, entries side by side. */
#include <stdio.h>

#include "ui/canvas.h"
#include "ui/grid.h"
#include "ui/legend.h"
#include "ui/style.h"

#define LEGEND_SAMPLE 3

static int has_label(const dps_series *s)
{
	return s->label && *s->label;
}

static int legend_entries(const dps_plot *p, int utf8, int *width)
{
	int n = 0;
	*width = 0;
	for (size_t k = 0; k < p->nseries; k++) {
		if (!has_label(&p->series[k]))
			continue;
		int w = LEGEND_SAMPLE + 1 + grid_text_width(p->series[k].label, utf8);
		if (w > *width)
			*width = w;
		n++;
	}
	return n;
}

/* The sample of series k: its dash pattern, marker or shades, and its
 * marker in the middle column when it has marks. */
static void legend_sample(dps_grid *g, int x, int y, const dps_plot *p, const style_census *sc, size_t k,
                          int utf8, int colour)
{
	const dps_series *s = &p->series[k];
	series_look look;
	style_look(p, sc, k, utf8, colour, &look);
	unsigned char fg = colour ? look.colour : 0;
	for (int i = 0; i < LEGEND_SAMPLE; i++) {
		wchar_t ch = L' ';
		if (i == 1 && look.marks != MARKS_NONE) {
			ch = look.marker;
		} else if (s->style == DPS_STYLE_LINES) {
			if (!utf8) {
				ch = look.line_glyph;
			} else {
				unsigned pat = look.pattern, bits = 0;
				bits |= (pat >> (2 * i) & 1) ? 0x02 : 0;
				bits |= (pat >> (2 * i + 1) & 1) ? 0x10 : 0;
				ch = bits ? (wchar_t)(0x2800 + bits) : L' ';
			}
		} else if (s->style == DPS_STYLE_DOTS && i == 1) {
			ch = utf8 ? L'⠶' : look.line_glyph;
		} else if (s->style == DPS_STYLE_DENSITY && look.marks == MARKS_NONE) {
			ch = canvas_shade((i + 1) / 4.0, utf8);
		}
		grid_put(g, x + i, y, ch, fg, 0);
	}
}

static void legend_entry(dps_grid *g, int x, int y, const dps_plot *p, const style_census *sc, size_t k,
                         int utf8, int colour)
{
	legend_sample(g, x, y, p, sc, k, utf8, colour);
	grid_put(g, x + LEGEND_SAMPLE, y, L' ', 0, 0);
	grid_text(g, x + LEGEND_SAMPLE + 1, y, p->series[k].label, utf8, 0, 0);
}

/* Non-blank cells of the inner area in a rectangle (grid dots are blank). */
static int cells_used(const dps_grid *g, int x0, int y0, int w, int h)
{
	int n = 0;
	for (int y = y0; y < y0 + h; y++)
		for (int x = x0; x < x0 + w; x++)
			n += g->cells[y * g->w + x].ch != L' ' && !(g->cells[y * g->w + x].attr & DPS_ATTR_FAINT);
	return n;
}

/* The legend inside, in the emptiest corner; 0 when it would cover data
 * or touch it (or does not fit), so the caller puts it below the plot.
 * The corner checked is one cell wider than the entries on the sides
 * towards the data (a blank column either side, a blank row on the
 * inner side): a legend right against a curve reads as part of it (at
 * 40 columns a time history's labels sat on its lines). */
static int legend_inside(dps_grid *g, const dps_plot *p, const style_census *sc, const geometry *G, int utf8,
                         int colour)
{
	int lw, n = legend_entries(p, utf8, &lw);
	int bw = lw + 2, bh = n + 1;
	if (bw > G->pw || bh > G->ph)
		return 0;
	int xs[2] = {G->left + 1, G->right - bw}, ys[2] = {G->top + 1, G->bottom - bh};
	int best = -1, best_used = 0;
	static const int order[4][2] = {{1, 0}, {0, 0}, {1, 1}, {0, 1}};  /* TR TL BR BL */
	for (int k = 0; k < 4; k++) {
		int used = cells_used(g, xs[order[k][0]], ys[order[k][1]], bw, bh);
		if (best < 0 || used < best_used)
			best = k, best_used = used;
	}
	if (best_used > 0)
		return 0;
	/* the entries in the rows nearest the frame: a bottom corner's blank
	 * row is its first */
	int x = xs[order[best][0]], y = ys[order[best][1]] + order[best][1];
	for (int r = ys[order[best][1]]; r < ys[order[best][1]] + bh; r++)   /* no grid dots in it */
		for (int cx = x; cx < x + bw; cx++)
			grid_put(g, cx, r, L' ', 0, 0);
	for (size_t k = 0; k < p->nseries; k++) {
		if (!has_label(&p->series[k]))
			continue;
		legend_entry(g, x + 1, y++, p, sc, k, utf8, colour);
	}
	return 1;
}

int legend_rows_below(const dps_plot *p, int utf8, int w, int h)
{
	int lw, n = legend_entries(p, utf8, &lw);
	int per_row = (w + 3) / (lw + 3);
	if (per_row < 1)
		per_row = 1;
	int rows = (n + per_row - 1) / per_row, most = h / 4 > 1 ? h / 4 : 1;
	return rows < most ? rows : most;
}

/* The entries side by side in the rows below the plot; those that do not
 * fit in them are dropped, and the last place that fits says how many
 * ("(+12 more)") so that a missing orbit is not taken for none. */
static void legend_below(dps_grid *g, const dps_plot *p, const style_census *sc, const geometry *G, int utf8,
                         int colour)
{
	int lw, n = legend_entries(p, utf8, &lw), shown = 0;
	int x = 0, y = G->legend_row;
	for (size_t k = 0; k < p->nseries; k++) {
		if (!has_label(&p->series[k]))
			continue;
		if (x > 0 && x + lw > g->w)
			x = 0, y++;
		int last_place = y == g->h - 1 && !(x + 2 * lw + 3 <= g->w);
		if (y >= g->h || (last_place && shown + 1 < n)) {
			if (y < g->h) {
				char note[32];
				snprintf(note, sizeof note, "(+%d more)", n - shown);
				grid_text(g, x, y, note, utf8, 0, 0);
			}
			break;
		}
		legend_entry(g, x, y, p, sc, k, utf8, colour);
		shown++;
		x += lw + 3;
	}
}

int legend_draw(dps_grid *g, const dps_plot *p, const geometry *G, int utf8, int colour, int below)
{
	int lw;
	if (legend_entries(p, utf8, &lw) == 0)
		return 1;
	style_census sc;
	style_census_take(p, &sc);
	if (below) {
		legend_below(g, p, &sc, G, utf8, colour);
		return 1;
	}
	return legend_inside(g, p, &sc, G, utf8, colour);
}
