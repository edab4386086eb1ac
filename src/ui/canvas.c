/* canvas.c: pixel layers of a plot area and their composition into cells.
 * Braille bits follow the Unicode dot numbering (dots 7 and 8 were added
 * last, hence the odd bit order); an empty cell is a space, never U+2800. */
#include <math.h>
#include <stdlib.h>

#include "ui/canvas.h"

static const unsigned char braille_bit[4][2] = {
	{0x01, 0x08}, {0x02, 0x10}, {0x04, 0x20}, {0x40, 0x80}
};

int canvas_init(canvas *c, int w, int h, int utf8)
{
	size_t n = (size_t)(w > 0 ? w : 0) * (size_t)(h > 0 ? h : 0);
	c->w = w, c->h = h;
	c->utf8 = utf8;
	c->sx = utf8 ? 2 : 1;
	c->sy = utf8 ? 4 : 1;
	c->dots = calloc(n + 1, 1);
	c->glyph = calloc(n + 1, sizeof *c->glyph);
	c->line_colour = calloc(n + 1, 1);
	c->mark = calloc(n + 1, sizeof *c->mark);
	c->mark_colour = calloc(n + 1, 1);
	c->count = calloc(n + 1, sizeof *c->count);
	c->count_colour = calloc(n + 1, 1);
	c->heat = malloc(2 * n + 1);
	c->grid = calloc(n + 1, 1);
	if (!c->dots || !c->glyph || !c->line_colour || !c->mark || !c->mark_colour
	    || !c->count || !c->count_colour || !c->heat || !c->grid)
		return -1;
	for (size_t i = 0; i < 2 * n; i++)
		c->heat[i] = -1;
	return 0;
}

void canvas_free(canvas *c)
{
	free(c->dots);
	free(c->glyph);
	free(c->line_colour);
	free(c->mark);
	free(c->mark_colour);
	free(c->count);
	free(c->count_colour);
	free(c->heat);
	free(c->grid);
	c->grid = NULL;
	c->dots = NULL, c->glyph = NULL, c->line_colour = NULL, c->mark = NULL;
	c->mark_colour = NULL, c->count = NULL, c->count_colour = NULL, c->heat = NULL;
}

void canvas_pixel(canvas *c, int px, int py, canvas_pen *pen)
{
	/* a polyline's joints would otherwise count twice in the dash phase */
	if (pen->drawn && px == pen->last_x && py == pen->last_y)
		return;
	pen->drawn = 1, pen->last_x = px, pen->last_y = py;
	unsigned k = pen->phase++ % 8;
	if (!(pen->pattern >> k & 1))
		return;
	if (px < 0 || py < 0 || px >= c->w * c->sx || py >= c->h * c->sy)
		return;
	int cx = px / c->sx, cy = py / c->sy;
	size_t i = (size_t)cy * (size_t)c->w + (size_t)cx;
	if (c->utf8)
		c->dots[i] |= braille_bit[py % 4][px % 2];
	else
		c->glyph[i] = pen->glyph;
	/* Reference lines use the default colour and must not recolour data. */
	if (pen->colour != DPS_COLOUR_DEFAULT || !c->line_colour[i])
		c->line_colour[i] = pen->colour;
}

/* Clip the parametric segment p + t d, t in [0, 1], against one side
 * (Liang-Barsky): den = -d or d along the axis, num = distance inside. */
static int clip_side(double den, double num, double *t0, double *t1)
{
	if (den == 0)
		return num >= 0;
	double t = num / den;
	if (den < 0) {
		if (t > *t1)
			return 0;
		if (t > *t0)
			*t0 = t;
	} else {
		if (t < *t0)
			return 0;
		if (t < *t1)
			*t1 = t;
	}
	return 1;
}

/* A clipped end as a pixel index in [-1, n]: within [-0.5, n - 0.5] in
 * exact arithmetic, and kept near when rounding disagrees (as it does by
 * far more than a pixel for a segment between two points 1e300 pixels
 * away, whose position near the canvas their own precision does not fix). */
static int clipped_index(double v, int n)
{
	return !(v > -1) ? -1 : v >= n ? n : (int)lround(v);
}

void canvas_line(canvas *c, double x0, double y0, double x1, double y1, canvas_pen *pen)
{
	double dx = x1 - x0, dy = y1 - y0, t0 = 0, t1 = 1;
	/* not finite, or so far apart (beyond 1e307 pixels) that dx overflows */
	if (!isfinite(dx) || !isfinite(dy))
		return;
	double xmax = c->w * c->sx - 0.5, ymax = c->h * c->sy - 0.5;
	if (!clip_side(-dx, x0 + 0.5, &t0, &t1) || !clip_side(dx, xmax - x0, &t0, &t1)
	    || !clip_side(-dy, y0 + 0.5, &t0, &t1) || !clip_side(dy, ymax - y0, &t0, &t1))
		return;
	int ax = clipped_index(x0 + t0 * dx, c->w * c->sx), ay = clipped_index(y0 + t0 * dy, c->h * c->sy);
	int bx = clipped_index(x0 + t1 * dx, c->w * c->sx), by = clipped_index(y0 + t1 * dy, c->h * c->sy);
	int sx = ax < bx ? 1 : -1, sy = ay < by ? 1 : -1;
	int ddx = abs(bx - ax), ddy = -abs(by - ay), err = ddx + ddy;
	for (;;) {
		canvas_pixel(c, ax, ay, pen);
		if (ax == bx && ay == by)
			break;
		int e2 = 2 * err;
		if (e2 >= ddy)
			err += ddy, ax += sx;
		if (e2 <= ddx)
			err += ddx, ay += sy;
	}
}

void canvas_mark(canvas *c, int cx, int cy, wchar_t ch, unsigned char colour)
{
	if (cx < 0 || cy < 0 || cx >= c->w || cy >= c->h)
		return;
	size_t i = (size_t)cy * (size_t)c->w + (size_t)cx;
	c->mark[i] = ch;
	c->mark_colour[i] = colour;
}

void canvas_hit(canvas *c, int cx, int cy, unsigned char colour)
{
	if (cx < 0 || cy < 0 || cx >= c->w || cy >= c->h)
		return;
	size_t i = (size_t)cy * (size_t)c->w + (size_t)cx;
	c->count[i]++;
	c->count_colour[i] = colour;
}

void canvas_heat(canvas *c, int cx, int hy, int level)
{
	if (cx < 0 || hy < 0 || cx >= c->w || hy >= 2 * c->h)
		return;
	c->heat[2 * ((size_t)(hy / 2) * (size_t)c->w + (size_t)cx) + (size_t)(hy % 2)] = (signed char)level;
}

unsigned char canvas_heat_colour(int level, int nlevels)
{
	static const unsigned char ramp[6] = {
		DPS_COLOUR_BLUE, DPS_COLOUR_CYAN, DPS_COLOUR_GREEN,
		DPS_COLOUR_YELLOW, DPS_COLOUR_RED, DPS_COLOUR_MAGENTA
	};
	int k = nlevels > 1 ? level * 6 / nlevels : 0;
	return ramp[k < 0 ? 0 : k > 5 ? 5 : k];
}

wchar_t canvas_shade(double frac, int utf8)
{
	static const wchar_t shade_utf8[4] = {L'░', L'▒', L'▓', L'█'};
	static const wchar_t shade_ascii[4] = {L'.', L':', L'=', L'%'};
	int k = (int)ceil(frac * 4) - 1;
	k = k < 0 ? 0 : k > 3 ? 3 : k;
	return utf8 ? shade_utf8[k] : shade_ascii[k];
}

/* The heat part of one cell: half blocks in colour, a shade in mono. */
static void compose_heat(const canvas *c, size_t i, dps_cell *cell, int colour, int nheat)
{
	int up = c->heat[2 * i], lo = c->heat[2 * i + 1];
	if (up < 0 && lo < 0)
		return;
	if (colour && c->utf8) {
		if (lo < 0) {
			cell->ch = L'▀', cell->fg = canvas_heat_colour(up, nheat);
		} else {
			cell->ch = L'▄', cell->fg = canvas_heat_colour(lo, nheat);
			if (up >= 0)
				cell->bg = canvas_heat_colour(up, nheat);
		}
		return;
	}
	double lev = up < 0 ? lo : lo < 0 ? up : 0.5 * (up + lo);
	cell->ch = lev < 0.5 ? L' ' : canvas_shade(lev / (nheat - 1), c->utf8);
	if (colour)
		cell->fg = canvas_heat_colour((int)lround(lev), nheat);
}

void canvas_grid(canvas *c, int cx, int cy)
{
	if (cx >= 0 && cy >= 0 && cx < c->w && cy < c->h)
		c->grid[(size_t)cy * (size_t)c->w + (size_t)cx] = 1;
}

void canvas_compose(const canvas *c, dps_grid *g, int x0, int y0, int colour, int nheat)
{
	unsigned maxcount = 0;
	for (size_t i = 0; i < (size_t)c->w * (size_t)c->h; i++)
		if (c->count[i] > maxcount)
			maxcount = c->count[i];
	for (int y = 0; y < c->h; y++) {
		for (int x = 0; x < c->w; x++) {
			if (x0 + x < 0 || x0 + x >= g->w || y0 + y < 0 || y0 + y >= g->h)
				continue;
			size_t i = (size_t)y * (size_t)c->w + (size_t)x;
			dps_cell *cell = &g->cells[(size_t)(y0 + y) * (size_t)g->w + (size_t)(x0 + x)];
			dps_cell blank = {L' ', DPS_COLOUR_DEFAULT, DPS_COLOUR_DEFAULT, 0};
			*cell = blank;
			compose_heat(c, i, cell, colour, nheat);
			unsigned char fg = 0;
			wchar_t ch = 0;
			if (c->mark[i])
				ch = c->mark[i], fg = c->mark_colour[i];
			else if (c->utf8 && c->dots[i])
				ch = (wchar_t)(0x2800 + c->dots[i]), fg = c->line_colour[i];
			else if (!c->utf8 && c->glyph[i])
				ch = c->glyph[i], fg = c->line_colour[i];
			else if (c->count[i])
				ch = canvas_shade((double)c->count[i] / maxcount, c->utf8), fg = c->count_colour[i];
			if (!ch && c->grid[i] && cell->ch == L' ') {
				cell->ch = c->utf8 ? L'·' : L'.';
				cell->attr = DPS_ATTR_FAINT;
				continue;
			}
			if (!ch)
				continue;
			/* Over a heatmap cell keep the colour behind (the upper half). */
			if (colour && cell->ch == L'▄' && cell->bg == DPS_COLOUR_DEFAULT)
				cell->bg = cell->fg;
			else if (colour && cell->ch == L'▀')
				cell->bg = cell->fg;
			cell->ch = ch;
			cell->fg = colour ? fg : DPS_COLOUR_DEFAULT;
			if (colour && cell->bg != DPS_COLOUR_DEFAULT && fg == DPS_COLOUR_DEFAULT)
				cell->fg = DPS_COLOUR_BLACK;
		}
	}
}
