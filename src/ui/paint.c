/* paint.c: a plot's data onto the canvas of its area (series, reference
 * lines and the grid, a heatmap and its contours) and its frame onto the
 * grid (the box with its ticks and labels, the titles, the colour bar). */
#include <math.h>
#include <signal.h>
#include <string.h>

#include "ui/contour.h"
#include "ui/grid.h"
#include "ui/paint.h"
#include "ui/scale.h"
#include "ui/style.h"

/* Data to canvas pixels. */
typedef struct {
	const geometry *G;
	canvas *c;
	canvas_pen pen;
	const volatile sig_atomic_t *interrupt;   /* may be NULL */
} painter;

/* Polled every POLL_EVERY points or lines, and per heatmap row. */
#define POLL_EVERY 256

static int stopped(const painter *P)
{
	return P->interrupt && *P->interrupt;
}

/* Axis coordinates (log10 of the data on a log axis) to pixels. */
static double pixel_u(const painter *P, double u)
{
	return scale_frac(u, P->G->xmin, P->G->xmax) * (P->c->w * P->c->sx - 1);
}

static double pixel_v(const painter *P, double v)
{
	return scale_frac(v, P->G->ymax, P->G->ymin) * (P->c->h * P->c->sy - 1);
}

/* Data to pixels: not a number for a value <= 0 on a log axis, which
 * point_at has left out already and a line never reaches. */
static double pixel_x(const painter *P, double x)
{
	return pixel_u(P, axis_u(x, P->G->xlog));
}

static double pixel_y(const painter *P, double y)
{
	return pixel_v(P, axis_u(y, P->G->ylog));
}

static void paint_segment(void *ud, double xa, double ya, double xb, double yb)
{
	painter *P = ud;
	canvas_line(P->c, pixel_x(P, xa), pixel_y(P, ya), pixel_x(P, xb), pixel_y(P, yb), &P->pen);
}

/* The cell of a pixel, or 0 when it is outside the area. */
static int pixel_cell(const painter *P, double px, double py, int *cx, int *cy)
{
	px = round(px), py = round(py);
	if (!(px >= 0 && px < P->c->w * P->c->sx && py >= 0 && py < P->c->h * P->c->sy))
		return 0;
	*cx = (int)px / P->c->sx, *cy = (int)py / P->c->sy;
	return 1;
}

/* Point i of s: 1, or 0 when there is none, it is not finite, or it is
 * <= 0 on a log axis (so that a line breaks there). */
static int point_at(const geometry *G, const dps_series *s, size_t i, double *x, double *y)
{
	if (i >= s->n)
		return 0;
	*x = series_x(s, i), *y = series_y(s, i);
	return isfinite(*x) && isfinite(*y) && (!G->xlog || *x > 0) && (!G->ylog || *y > 0);
}

/* Spaced markers along a line: one every MARK_GAP cells of its length
 * (a row counts as two columns, cells being about twice as tall as wide),
 * the first a little further in for each series so that those of lines
 * that cross do not sit together. */
#define MARK_GAP 10.0

static void mark_along(painter *P, double *to_next, double xa, double ya, double xb, double yb,
                       const series_look *look)
{
	double ax = pixel_x(P, xa), ay = pixel_y(P, ya), bx = pixel_x(P, xb), by = pixel_y(P, yb);
	double dx = (bx - ax) / P->c->sx, dy = 2 * (by - ay) / P->c->sy, len = hypot(dx, dy);
	if (!isfinite(len))
		return;
	/* a segment far longer than the area is marked at most this far along */
	double limit = 2 * (P->c->w + 2.0 * P->c->h);
	for (double at = *to_next; at <= len && at <= limit; at += MARK_GAP) {
		int cx, cy;
		double f = len > 0 ? at / len : 0;
		if (pixel_cell(P, ax + f * (bx - ax), ay + f * (by - ay), &cx, &cy))
			canvas_mark(P->c, cx, cy, look->marker, look->colour);
	}
	double left = len - *to_next;
	*to_next = left < 0 ? -left : MARK_GAP - fmod(left, MARK_GAP);
}

/* Series k of p.  0, or -1 when interrupted. */
static int paint_series(painter *P, const dps_plot *p, const style_census *census, size_t k, int colour)
{
	const dps_series *s = &p->series[k];
	series_look look;
	style_look(p, census, k, P->c->utf8, colour, &look);
	P->pen.colour = look.colour;
	P->pen.glyph = look.line_glyph;
	P->pen.pattern = look.pattern;
	P->pen.phase = 0;
	P->pen.drawn = 0;
	double to_next = 2 + (double)(k * 3 % (size_t)MARK_GAP);
	for (size_t i = 0; i < s->n; i++) {
		if (i % POLL_EVERY == POLL_EVERY - 1 && stopped(P))
			return -1;
		double x, y, nx, ny;
		if (!point_at(P->G, s, i, &x, &y))
			continue;
		int cx, cy, in = pixel_cell(P, pixel_x(P, x), pixel_y(P, y), &cx, &cy);
		if (look.marks == MARKS_EVERY) {
			if (in)
				canvas_mark(P->c, cx, cy, look.marker, look.colour);
			continue;
		}
		switch (s->style) {
		case DPS_STYLE_LINES:
			if (point_at(P->G, s, i + 1, &nx, &ny)) {
				paint_segment(P, x, y, nx, ny);
				if (look.marks == MARKS_SPACED)
					mark_along(P, &to_next, x, y, nx, ny, &look);
			} else if (!point_at(P->G, s, i - 1, &nx, &ny)) {   /* i - 1 wraps to none at 0 */
				paint_segment(P, x, y, x, y);   /* a lone point still shows */
			}
			break;
		case DPS_STYLE_DOTS: {
			canvas_pen dot = P->pen;
			dot.pattern = 0xFF;
			paint_segment(&(painter){P->G, P->c, dot, NULL}, x, y, x, y);
			break;
		}
		case DPS_STYLE_POINTS:   /* MARKS_EVERY */
			break;
		case DPS_STYLE_DENSITY:
			if (in)
				canvas_hit(P->c, cx, cy, look.colour);
			break;
		}
	}
	return 0;
}

/* The grid: a faint dot in every other cell along the rows of the y
 * ticks and in every cell down the columns of the x ticks, in a layer of
 * its own under the data (braille grid dots looked like data dots). */
static void paint_grid(painter *P)
{
	const geometry *G = P->G;
	canvas *c = P->c;
	int cx, cy;
	for (int k = 0; k < G->yt.n; k++)
		if (pixel_cell(P, 0, pixel_v(P, G->yt.value[k]), &cx, &cy))
			for (int x = 1; x < c->w; x += 2)
				canvas_grid(c, x, cy);
	for (int k = 0; k < G->xt.n; k++)
		if (pixel_cell(P, pixel_u(P, G->xt.value[k]), 0, &cx, &cy))
			for (int y = 0; y < c->h; y++)
				canvas_grid(c, cx, y);
}

/* Reference lines (hline=, vline=): dashed, in the default colour, drawn
 * first so data lands on top; and the optional grid.  0, or -1 when
 * interrupted. */
static int paint_reflines(painter *P, const dps_plot *p, int grid)
{
	const geometry *G = P->G;
	canvas_pen pen = {.colour = DPS_COLOUR_DEFAULT, .glyph = L'-', .pattern = P->c->utf8 ? 0x55 : 0xFF};
	if (grid)
		paint_grid(P);
	for (size_t k = 0; k < p->nhlines; k++) {
		if (k % POLL_EVERY == POLL_EVERY - 1 && stopped(P))
			return -1;
		pen.phase = 0;
		paint_segment(&(painter){G, P->c, pen, NULL}, axis_v(G->xmin, G->xlog), p->hlines[k],
		              axis_v(G->xmax, G->xlog), p->hlines[k]);
	}
	pen.glyph = L':';
	for (size_t k = 0; k < p->nvlines; k++) {
		if (k % POLL_EVERY == POLL_EVERY - 1 && stopped(P))
			return -1;
		pen.phase = 0;
		paint_segment(&(painter){G, P->c, pen, NULL}, p->vlines[k], axis_v(G->ymin, G->ylog), p->vlines[k],
		              axis_v(G->ymax, G->ylog));
	}
	return 0;
}

/* The colour level of z: values beyond the scale take its end colours. */
static int heat_level(const geometry *G, double z)
{
	double k = floor(scale_frac(z, G->zmin, G->zmax) * HEAT_LEVELS);
	return !(k > 0) ? 0 : k >= HEAT_LEVELS ? HEAT_LEVELS - 1 : (int)k;
}

/* The sample of the grid along axis (0 x, 1 y) nearest to u, in axis
 * units (log10 on a log axis, so that a logspace grid has cells of one
 * width there); -1 past half a gap beyond its ends.  An evenly spaced grid
 * on a linear axis by the plain formula. */
static long nearest_sample(const dps_heatmap *h, int axis, double u, int log)
{
	const size_t n = axis ? h->ny : h->nx;
	if (!log && !(axis ? h->ys : h->xs)) {
		double f = scale_frac(u, axis ? h->y0 : h->x0, axis ? h->y1 : h->x1) * (double)(n - 1);
		return f > -0.5 && f < (double)n - 0.5 ? lround(f) : -1;
	}
	size_t lo = 0, hi = n - 1;   /* the last sample at or below u, by halves */
	if (!(u >= axis_u(heatmap_at(h, axis, 0), log)))
		hi = 0;
	while (lo < hi) {
		size_t mid = (lo + hi + 1) / 2;
		if (axis_u(heatmap_at(h, axis, (double)mid), log) <= u)
			lo = mid;
		else
			hi = mid - 1;
	}
	const double a = axis_u(heatmap_at(h, axis, (double)lo), log);
	if (u < a)   /* before the first: within half the first gap */
		return a - u <= 0.5 * (axis_u(heatmap_at(h, axis, 1), log) - a) ? 0 : -1;
	if (lo == n - 1)   /* past the last: likewise */
		return u - a <= 0.5 * (a - axis_u(heatmap_at(h, axis, (double)(n - 2)), log)) ? (long)lo : -1;
	const double b = axis_u(heatmap_at(h, axis, (double)(lo + 1)), log);
	return (long)(u - a <= b - u ? lo : lo + 1);
}

/* Nearest-sample heat pixels, then the contour lines over them.  0, or
 * -1 when interrupted. */
static int paint_heatmap(painter *P, const dps_heatmap *hm)
{
	const geometry *G = P->G;
	canvas *c = P->c;
	for (int hy = 0; hy < 2 * c->h; hy++) {
		if (stopped(P))
			return -1;
		double y = scale_at(G->ymax, G->ymin, (hy + 0.5) / (2.0 * c->h));
		long j = nearest_sample(hm, 1, y, G->ylog);
		for (int cx = 0; cx < c->w && j >= 0; cx++) {
			double x = scale_at(G->xmin, G->xmax, (cx + 0.5) / c->w);
			long i = nearest_sample(hm, 0, x, G->xlog);
			if (i < 0)
				continue;
			double z = hm->z[(size_t)j * hm->nx + (size_t)i];
			if (isfinite(z))
				canvas_heat(c, cx, hy, heat_level(G, z));
		}
	}
	canvas_pen pen = {.colour = DPS_COLOUR_DEFAULT, .glyph = L'#', .pattern = 0xFF};
	P->pen = pen;
	if (hm->levels) {
		for (size_t k = 0; k < hm->nlevels; k++) {
			if (stopped(P))
				return -1;
			contour_level(hm, hm->levels[k], paint_segment, P);
		}
	} else if (hm->nlevels > 0) {
		ticks t;
		ticks_nice(G->zmin, G->zmax, hm->nlevels < TICKS_MAX ? (int)hm->nlevels + 2 : TICKS_MAX, &t);
		for (int k = 0; k < t.n; k++)
			if (t.value[k] > G->zmin && t.value[k] < G->zmax)
				contour_level(hm, t.value[k], paint_segment, P);
	}
	return 0;
}

static void draw_box(dps_grid *g, const geometry *G, int utf8)
{
	wchar_t hl = utf8 ? L'─' : L'-', vl = utf8 ? L'│' : L'|';
	for (int x = G->left + 1; x < G->right; x++) {
		grid_put(g, x, G->top, hl, 0, 0);
		grid_put(g, x, G->bottom, hl, 0, 0);
	}
	for (int y = G->top + 1; y < G->bottom; y++) {
		grid_put(g, G->left, y, vl, 0, 0);
		grid_put(g, G->right, y, vl, 0, 0);
	}
	grid_put(g, G->left, G->top, utf8 ? L'┌' : L'+', 0, 0);
	grid_put(g, G->right, G->top, utf8 ? L'┐' : L'+', 0, 0);
	grid_put(g, G->left, G->bottom, utf8 ? L'└' : L'+', 0, 0);
	grid_put(g, G->right, G->bottom, utf8 ? L'┘' : L'+', 0, 0);
	for (int i = 0; i < G->yt.n; i++) {
		int r = G->top + 1 + (int)lround(geometry_row(G, G->yt.value[i]));
		grid_put(g, G->left, r, utf8 ? L'┤' : L'+', 0, 0);
		const char *s = G->yt.label[i];
		grid_text(g, G->left - 1 - (int)strlen(s), r, s, utf8, 0, 0);
	}
	for (int i = 0; i < G->xt.n; i++) {
		int c = G->left + 1 + (int)lround(geometry_col(G, G->xt.value[i]));
		grid_put(g, c, G->bottom, utf8 ? L'┬' : L'+', 0, 0);
		const char *s = G->xt.label[i];
		int x = c - ((int)strlen(s) - 1) / 2;
		if (x + (int)strlen(s) > g->w)  /* the last label may not fit centred */
			x = g->w - (int)strlen(s);
		grid_text(g, x < 0 ? 0 : x, G->xtick_row, s, utf8, 0, 0);
	}
}

static void draw_titles(dps_grid *g, const dps_plot *p, const geometry *G, int utf8)
{
	int mid = G->left + 1 + G->pw / 2;
	if (G->title_row >= 0) {
		int x = mid - grid_text_width(p->title, utf8) / 2;
		grid_text(g, x < 0 ? 0 : x, G->title_row, p->title, utf8, 0, DPS_ATTR_BOLD);
	}
	if (G->ylabel_row >= 0)
		grid_text(g, 0, G->ylabel_row, p->ylabel, utf8, 0, 0);
	if (G->xlabel_row >= 0) {
		int x = mid - grid_text_width(p->xlabel, utf8) / 2;
		grid_text(g, x < 0 ? 0 : x, G->xlabel_row, p->xlabel, utf8, 0, 0);
	}
}

static void draw_colour_bar(dps_grid *g, const geometry *G, int utf8, int colour)
{
	for (int r = 0; r < G->ph; r++) {
		int k = heat_level(G, scale_at(G->zmax, G->zmin, (r + 0.5) / G->ph));
		wchar_t ch = colour && utf8 ? L'█' : k == 0 ? L'_' : canvas_shade((double)k / (HEAT_LEVELS - 1), utf8);
		unsigned char fg = colour ? canvas_heat_colour(k, HEAT_LEVELS) : 0;
		grid_put(g, G->cbar_col, G->top + 1 + r, ch, fg, 0);
		grid_put(g, G->cbar_col + 1, G->top + 1 + r, ch, fg, 0);
	}
	for (int i = 0; i < G->zt.n; i++) {
		int r = (int)lround(scale_frac(G->zt.value[i], G->zmax, G->zmin) * (G->ph - 1));
		grid_text(g, G->cbar_col + 3, G->top + 1 + r, G->zt.label[i], utf8, 0, 0);
	}
}


int paint_data(const dps_plot *p, const geometry *G, canvas *c, int grid, int colour,
               const volatile sig_atomic_t *interrupt)
{
	painter P = {.G = G, .c = c, .interrupt = interrupt};
	if (paint_reflines(&P, p, grid) < 0
	    || (p->kind == DPS_PLOT_HEATMAP && p->heatmap && paint_heatmap(&P, p->heatmap) < 0))
		return -1;
	style_census census;
	style_census_take(p, &census);
	for (size_t k = 0; k < p->nseries; k++)
		if (paint_series(&P, p, &census, k, colour) < 0 || (k % POLL_EVERY == POLL_EVERY - 1 && stopped(&P)))
			return -1;
	return 0;
}

void paint_frame(dps_grid *g, const dps_plot *p, const geometry *G, int utf8, int colour)
{
	draw_box(g, G, utf8);
	draw_titles(g, p, G, utf8);
	if (G->cbar_col >= 0)
		draw_colour_bar(g, G, utf8, colour);
}
