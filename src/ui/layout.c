/* layout.c: dps_plot to a cell grid: ranges, title, box, ticks and their
 * labels, the plot area's canvas, the colour bar of a heatmap and a legend
 * in the emptiest corner (or below the plot when every corner has data). */
#include <math.h>
#include <signal.h>
#include <string.h>

#include "ui/canvas.h"
#include "ui/contour.h"
#include "ui/grid.h"
#include "ui/layout.h"
#include "ui/scale.h"
#include "ui/ticks.h"

#define HEAT_LEVELS 6
#define LEGEND_SAMPLE 3

/* Series look: colour, ASCII glyph, marker and dash pattern by index, so a
 * plot still reads in monochrome and in ASCII. */
static const unsigned char series_palette[6] = {
	DPS_COLOUR_RED, DPS_COLOUR_BLUE, DPS_COLOUR_GREEN,
	DPS_COLOUR_MAGENTA, DPS_COLOUR_CYAN, DPS_COLOUR_YELLOW
};
static const wchar_t series_glyph_ascii[8] = {L'*', L'+', L'o', L'x', L'#', L'%', L'@', L'='};
static const wchar_t series_marker_utf8[6] = {L'•', L'○', L'×', L'+', L'◇', L'△'};
static const unsigned char series_pattern[4] = {0xFF, 0x0F, 0x55, 0x3F};

void dps_plot_init(dps_plot *p)
{
	memset(p, 0, sizeof *p);
	p->xmin = p->xmax = p->ymin = p->ymax = NAN;
}

void dps_render_opts_init(dps_render_opts *o)
{
	memset(o, 0, sizeof *o);
	o->width = 80, o->height = 24;
	o->utf8 = 1;
	o->legend = 1;
}

static unsigned char series_colour(const dps_series *s, size_t i)
{
	return s->colour > DPS_COLOUR_DEFAULT && s->colour < DPS_NCOLOURS
	       ? (unsigned char)s->colour : series_palette[i % 6];
}

static wchar_t series_marker(size_t i, int utf8)
{
	return utf8 ? series_marker_utf8[i % 6] : series_glyph_ascii[i % 8];
}

static double series_x(const dps_series *s, size_t i)
{
	return s->x[i * (s->stride ? s->stride : 1)];
}

static double series_y(const dps_series *s, size_t i)
{
	return s->y[i * (s->stride ? s->stride : 1)];
}

/* Where everything goes for one grid size. */
typedef struct {
	int title_row, ylabel_row;      /* -1 = none */
	int top, bottom;                /* border rows */
	int left, right;                /* border columns */
	int pw, ph;                     /* inner plot area in cells */
	int xtick_row, xlabel_row, legend_row;
	int cbar_col;                   /* -1 = no colour bar */
	double xmin, xmax, ymin, ymax;
	double zmin, zmax;
	ticks xt, yt, zt;
} layout;

void plot_data_bounds(const dps_plot *p, double *x0, double *x1, double *y0, double *y1)
{
	*x0 = *y0 = INFINITY, *x1 = *y1 = -INFINITY;
	if (p->kind == DPS_PLOT_HEATMAP && p->heatmap) {
		*x0 = fmin(p->heatmap->x0, p->heatmap->x1), *x1 = fmax(p->heatmap->x0, p->heatmap->x1);
		*y0 = fmin(p->heatmap->y0, p->heatmap->y1), *y1 = fmax(p->heatmap->y0, p->heatmap->y1);
		return;
	}
	for (size_t k = 0; k < p->nseries; k++) {
		const dps_series *s = &p->series[k];
		for (size_t i = 0; i < s->n; i++) {
			double x = series_x(s, i), y = series_y(s, i);
			if (!isfinite(x) || !isfinite(y))
				continue;
			*x0 = fmin(*x0, x), *x1 = fmax(*x1, x);
			*y0 = fmin(*y0, y), *y1 = fmax(*y1, y);
		}
	}
}

/* One axis: fixed ends as given, automatic ends from the data and rounded
 * out to a tick multiple (heatmaps keep their extents). */
static void axis_range(double fixlo, double fixhi, double dlo, double dhi, int maxn, int nice,
                       double *lo, double *hi)
{
	int alo = !isfinite(fixlo), ahi = !isfinite(fixhi);
	*lo = alo ? dlo : fixlo;
	*hi = ahi ? dhi : fixhi;
	if (!isfinite(*lo) && !isfinite(*hi))
		*lo = -1, *hi = 1;
	else if (!isfinite(*lo))
		*lo = *hi - 1;
	else if (!isfinite(*hi))
		*hi = *lo + 1;
	scale_widen(lo, hi);
	if (!nice || (!alo && !ahi))
		return;
	/* one tick fewer: rounding out adds up to one (but not past DBL_MAX) */
	double s = ticks_step(*lo, *hi, maxn > 3 ? maxn - 1 : 2);
	double rlo = floor(*lo / s + 1e-9) * s + 0.0, rhi = ceil(*hi / s - 1e-9) * s + 0.0;
	if (alo && isfinite(rlo))
		*lo = rlo;
	if (ahi && isfinite(rhi))
		*hi = rhi;
}

static int yticks_max(int ph)
{
	return ph / 3 + 1 < 2 ? 2 : ph / 3 + 1;
}

/* The tick column (x) or row (y) of a value in the inner area. */
static int tick_col(const layout *L, double v)
{
	return (int)lround(scale_frac(v, L->xmin, L->xmax) * (L->pw - 1));
}

static int tick_row(const layout *L, double v)
{
	return (int)lround(scale_frac(v, L->ymax, L->ymin) * (L->ph - 1));
}

/* x labels, centred under their ticks, keep two blanks between them. */
static int xticks_fit(const layout *L, const ticks *t)
{
	for (int i = 1; i < t->n; i++) {
		int gap = tick_col(L, t->value[i]) - tick_col(L, t->value[i - 1]);
		if (gap < ((int)strlen(t->label[i]) + (int)strlen(t->label[i - 1]) + 1) / 2 + 2)
			return 0;
	}
	return 1;
}

/* y labels on distinct rows with a blank row between them. */
static int yticks_fit(const layout *L, const ticks *t)
{
	for (int i = 1; i < t->n; i++)
		if (tick_row(L, t->value[i - 1]) - tick_row(L, t->value[i]) < 2)
			return 0;
	return 1;
}

/* The most ticks up to `want` that fit; if those are fewer than two, the
 * fewest beyond `want` that give two and still fit (a narrow range).
 * Beyond TICKS_MAX every count gives the same ticks. */
static void fit_ticks(const layout *L, double lo, double hi, int want, int most,
                      int (*fits)(const layout *, const ticks *), ticks *t)
{
	want = want < TICKS_MAX ? want : TICKS_MAX;
	most = most < TICKS_MAX ? most : TICKS_MAX;
	ticks best;
	best.n = 0;
	for (int maxn = want; maxn >= 2 && best.n == 0; maxn--) {
		ticks_nice(lo, hi, maxn, t);
		if (fits(L, t))
			best = *t;
	}
	for (int maxn = want + 1; maxn <= most && best.n < 2; maxn++) {
		ticks_nice(lo, hi, maxn, t);
		if (t->n >= 2 && fits(L, t))
			best = *t;
	}
	if (best.n > 0)
		*t = best;
}

static void z_bounds(const dps_heatmap *h, double *lo, double *hi)
{
	if (h->zmin < h->zmax && isfinite(h->zmin) && isfinite(h->zmax)) {
		*lo = h->zmin, *hi = h->zmax;
		return;
	}
	*lo = INFINITY, *hi = -INFINITY;
	for (size_t i = 0; h->z && i < h->nx * h->ny; i++)
		if (isfinite(h->z[i]))
			*lo = fmin(*lo, h->z[i]), *hi = fmax(*hi, h->z[i]);
	scale_widen(lo, hi);
}

/* One y unit as long as `aspect` x units: the axis that would be drawn
 * too long is widened about its middle.  Left as it is when the widened
 * range would not be drawable (beyond DBL_MAX). */
static void keep_aspect(double aspect, layout *L)
{
	if (!(aspect > 0 && isfinite(aspect)))
		return;
	/* x and y cells per unit; a cell is about half as wide as it is tall */
	double hx = scale_half(L->xmin, L->xmax), hy = scale_half(L->ymin, L->ymax);
	double ux = L->pw / (2 * hx), uy = 2.0 * L->ph / (2 * hy);
	double *lo, *hi, half;
	if (uy > aspect * ux)
		lo = &L->ymin, hi = &L->ymax, half = L->ph / (aspect * ux);
	else
		lo = &L->xmin, hi = &L->xmax, half = 0.5 * aspect * L->pw / uy;
	double c = 0.5 * *lo + 0.5 * *hi;
	if (scale_drawable(c - half, c + half))
		*lo = c - half, *hi = c + half;
}

static void layout_compute(const dps_plot *p, int w, int h,
                           int legend_rows, layout *L)
{
	int row = 0;
	L->title_row = p->title && *p->title ? row++ : -1;
	L->ylabel_row = p->ylabel && *p->ylabel ? row++ : -1;
	L->top = row;
	int below = 1 + (p->xlabel && *p->xlabel) + legend_rows;
	L->bottom = h - 1 - below;
	L->ph = L->bottom - L->top - 1;
	if (L->ph < 1)
		L->ph = 1, L->bottom = L->top + 2;
	L->xtick_row = L->bottom + 1;
	L->xlabel_row = p->xlabel && *p->xlabel ? L->bottom + 2 : -1;
	L->legend_row = legend_rows ? L->bottom + 2 + (L->xlabel_row >= 0) : -1;

	double dx0, dx1, dy0, dy1;
	plot_data_bounds(p, &dx0, &dx1, &dy0, &dy1);
	int heat = p->kind == DPS_PLOT_HEATMAP && p->heatmap;
	int cbar_w = 0;
	if (heat) {
		z_bounds(p->heatmap, &L->zmin, &L->zmax);
		ticks_nice(L->zmin, L->zmax, yticks_max(L->ph), &L->zt);
		cbar_w = 4 + L->zt.width;
	}
	axis_range(p->ymin, p->ymax, dy0, dy1, yticks_max(L->ph), !heat, &L->ymin, &L->ymax);
	/* Twice: the y labels' width sets the area, the area the aspect, and
	 * the aspect may change the y range and so its labels. */
	for (int pass = 0; pass < 2; pass++) {
		fit_ticks(L, L->ymin, L->ymax, yticks_max(L->ph), L->ph, yticks_fit, &L->yt);
		L->left = L->yt.width + 1;
		int right_margin = 3 + cbar_w;
		L->pw = w - L->left - 2 - right_margin;
		if (L->pw < 1)
			L->pw = 1;
		L->right = L->left + L->pw + 1;
		if (pass == 0)
			axis_range(p->xmin, p->xmax, dx0, dx1, L->pw / 8 + 2, !heat, &L->xmin, &L->xmax);
		if (p->aspect > 0 && pass == 0)
			keep_aspect(p->aspect, L);
	}
	L->cbar_col = heat ? L->right + 2 : -1;
	fit_ticks(L, L->xmin, L->xmax, L->pw / 3 + 1, L->pw / 3 + 1, xticks_fit, &L->xt);
}

void dps_plot_ranges(const dps_plot *p, const dps_render_opts *o,
                     double *xmin, double *xmax, double *ymin, double *ymax)
{
	int w, h;
	dps_text_size(o->width, o->height, &w, &h);
	layout L;
	layout_compute(p, w, h, 0, &L);
	*xmin = L.xmin, *xmax = L.xmax, *ymin = L.ymin, *ymax = L.ymax;
}

/* Data to canvas pixels. */
typedef struct {
	const layout *L;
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

static double pixel_x(const painter *P, double x)
{
	return scale_frac(x, P->L->xmin, P->L->xmax) * (P->c->w * P->c->sx - 1);
}

static double pixel_y(const painter *P, double y)
{
	return scale_frac(y, P->L->ymax, P->L->ymin) * (P->c->h * P->c->sy - 1);
}

static void paint_segment(void *ud, double xa, double ya, double xb, double yb)
{
	painter *P = ud;
	canvas_line(P->c, pixel_x(P, xa), pixel_y(P, ya), pixel_x(P, xb), pixel_y(P, yb), &P->pen);
}

/* The cell of a data point, or 0 when it is outside the area. */
static int point_cell(const painter *P, double x, double y, int *cx, int *cy)
{
	double px = round(pixel_x(P, x)), py = round(pixel_y(P, y));
	if (!(px >= 0 && px < P->c->w * P->c->sx && py >= 0 && py < P->c->h * P->c->sy))
		return 0;
	*cx = (int)px / P->c->sx, *cy = (int)py / P->c->sy;
	return 1;
}

/* 0, or -1 when interrupted. */
static int paint_series(painter *P, const dps_series *s, size_t k)
{
	unsigned char colour = series_colour(s, k);
	P->pen.colour = colour;
	P->pen.glyph = series_glyph_ascii[k % 8];
	P->pen.pattern = P->c->utf8 ? series_pattern[k % 4] : 0xFF;
	P->pen.phase = 0;
	P->pen.drawn = 0;
	for (size_t i = 0; i < s->n; i++) {
		if (i % POLL_EVERY == POLL_EVERY - 1 && stopped(P))
			return -1;
		double x = series_x(s, i), y = series_y(s, i);
		if (!isfinite(x) || !isfinite(y))
			continue;
		int cx, cy;
		switch (s->style) {
		case DPS_STYLE_LINES: {
			int prev = i > 0 && isfinite(series_x(s, i - 1)) && isfinite(series_y(s, i - 1));
			int next = i + 1 < s->n && isfinite(series_x(s, i + 1)) && isfinite(series_y(s, i + 1));
			if (next)
				paint_segment(P, x, y, series_x(s, i + 1), series_y(s, i + 1));
			else if (!prev)  /* a lone point still shows */
				paint_segment(P, x, y, x, y);
			break;
		}
		case DPS_STYLE_DOTS: {
			canvas_pen dot = P->pen;
			dot.pattern = 0xFF;
			paint_segment(&(painter){P->L, P->c, dot, NULL}, x, y, x, y);
			break;
		}
		case DPS_STYLE_POINTS:
			if (point_cell(P, x, y, &cx, &cy))
				canvas_mark(P->c, cx, cy, series_marker(k, P->c->utf8), colour);
			break;
		case DPS_STYLE_DENSITY:
			if (point_cell(P, x, y, &cx, &cy))
				canvas_hit(P->c, cx, cy, colour);
			break;
		}
	}
	return 0;
}

/* Reference lines and the optional grid: dotted, in the default colour,
 * drawn first so data lands on top.  0, or -1 when interrupted. */
static int paint_reflines(painter *P, const dps_plot *p, int grid)
{
	const layout *L = P->L;
	canvas_pen pen = {.colour = DPS_COLOUR_DEFAULT, .glyph = L'-', .pattern = 0x55};
	for (int pass = 0; pass < 2; pass++) {
		int is_grid = pass == 0;
		if (is_grid && !grid)
			continue;
		size_t nh = is_grid ? (size_t)L->yt.n : p->nhlines;
		size_t nv = is_grid ? (size_t)L->xt.n : p->nvlines;
		pen.pattern = P->c->utf8 ? (is_grid ? 0x11 : 0x55) : (is_grid ? 0x11 : 0xFF);
		pen.glyph = is_grid ? L'.' : L'-';
		for (size_t k = 0; k < nh; k++) {
			if (k % POLL_EVERY == POLL_EVERY - 1 && stopped(P))
				return -1;
			double y = is_grid ? L->yt.value[k] : p->hlines[k];
			pen.phase = 0;
			paint_segment(&(painter){L, P->c, pen, NULL}, L->xmin, y, L->xmax, y);
		}
		pen.glyph = is_grid ? L'.' : L':';
		for (size_t k = 0; k < nv; k++) {
			if (k % POLL_EVERY == POLL_EVERY - 1 && stopped(P))
				return -1;
			double x = is_grid ? L->xt.value[k] : p->vlines[k];
			pen.phase = 0;
			paint_segment(&(painter){L, P->c, pen, NULL}, x, L->ymin, x, L->ymax);
		}
	}
	return 0;
}

/* The colour level of z: values beyond the scale take its end colours. */
static int heat_level(const layout *L, double z)
{
	double k = floor(scale_frac(z, L->zmin, L->zmax) * HEAT_LEVELS);
	return !(k > 0) ? 0 : k >= HEAT_LEVELS ? HEAT_LEVELS - 1 : (int)k;
}

/* Nearest-sample heat pixels, then the contour lines over them.  0, or
 * -1 when interrupted. */
static int paint_heatmap(painter *P, const dps_heatmap *hm)
{
	const layout *L = P->L;
	canvas *c = P->c;
	for (int hy = 0; hy < 2 * c->h; hy++) {
		if (stopped(P))
			return -1;
		double y = scale_at(L->ymax, L->ymin, (hy + 0.5) / (2.0 * c->h));
		double fj = scale_frac(y, hm->y0, hm->y1) * (double)(hm->ny - 1);
		for (int cx = 0; cx < c->w; cx++) {
			double x = scale_at(L->xmin, L->xmax, (cx + 0.5) / c->w);
			double fi = scale_frac(x, hm->x0, hm->x1) * (double)(hm->nx - 1);
			if (!(fi > -0.5 && fi < hm->nx - 0.5 && fj > -0.5 && fj < hm->ny - 0.5))
				continue;
			double z = hm->z[(size_t)lround(fj) * hm->nx + (size_t)lround(fi)];
			if (isfinite(z))
				canvas_heat(c, cx, hy, heat_level(L, z));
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
		ticks_nice(L->zmin, L->zmax, hm->nlevels < TICKS_MAX ? (int)hm->nlevels + 2 : TICKS_MAX, &t);
		for (int k = 0; k < t.n; k++)
			if (t.value[k] > L->zmin && t.value[k] < L->zmax)
				contour_level(hm, t.value[k], paint_segment, P);
	}
	return 0;
}

static void draw_box(dps_grid *g, const layout *L, int utf8)
{
	wchar_t hl = utf8 ? L'─' : L'-', vl = utf8 ? L'│' : L'|';
	for (int x = L->left + 1; x < L->right; x++) {
		grid_put(g, x, L->top, hl, 0, 0);
		grid_put(g, x, L->bottom, hl, 0, 0);
	}
	for (int y = L->top + 1; y < L->bottom; y++) {
		grid_put(g, L->left, y, vl, 0, 0);
		grid_put(g, L->right, y, vl, 0, 0);
	}
	grid_put(g, L->left, L->top, utf8 ? L'┌' : L'+', 0, 0);
	grid_put(g, L->right, L->top, utf8 ? L'┐' : L'+', 0, 0);
	grid_put(g, L->left, L->bottom, utf8 ? L'└' : L'+', 0, 0);
	grid_put(g, L->right, L->bottom, utf8 ? L'┘' : L'+', 0, 0);
	for (int i = 0; i < L->yt.n; i++) {
		int r = L->top + 1 + tick_row(L, L->yt.value[i]);
		grid_put(g, L->left, r, utf8 ? L'┤' : L'+', 0, 0);
		const char *s = L->yt.label[i];
		grid_text(g, L->left - 1 - (int)strlen(s), r, s, utf8, 0, 0);
	}
	for (int i = 0; i < L->xt.n; i++) {
		int c = L->left + 1 + tick_col(L, L->xt.value[i]);
		grid_put(g, c, L->bottom, utf8 ? L'┬' : L'+', 0, 0);
		const char *s = L->xt.label[i];
		int x = c - ((int)strlen(s) - 1) / 2;
		if (x + (int)strlen(s) > g->w)  /* the last label may not fit centred */
			x = g->w - (int)strlen(s);
		grid_text(g, x < 0 ? 0 : x, L->xtick_row, s, utf8, 0, 0);
	}
}

static void draw_titles(dps_grid *g, const dps_plot *p, const layout *L, int utf8)
{
	int mid = L->left + 1 + L->pw / 2;
	if (L->title_row >= 0) {
		int x = mid - grid_text_width(p->title, utf8) / 2;
		grid_text(g, x < 0 ? 0 : x, L->title_row, p->title, utf8, 0, DPS_ATTR_BOLD);
	}
	if (L->ylabel_row >= 0)
		grid_text(g, 0, L->ylabel_row, p->ylabel, utf8, 0, 0);
	if (L->xlabel_row >= 0) {
		int x = mid - grid_text_width(p->xlabel, utf8) / 2;
		grid_text(g, x < 0 ? 0 : x, L->xlabel_row, p->xlabel, utf8, 0, 0);
	}
}

static void draw_colour_bar(dps_grid *g, const layout *L, int utf8, int colour)
{
	for (int r = 0; r < L->ph; r++) {
		int k = heat_level(L, scale_at(L->zmax, L->zmin, (r + 0.5) / L->ph));
		wchar_t ch = colour && utf8 ? L'█' : k == 0 ? L'_' : canvas_shade((double)k / (HEAT_LEVELS - 1), utf8);
		unsigned char fg = colour ? canvas_heat_colour(k, HEAT_LEVELS) : 0;
		grid_put(g, L->cbar_col, L->top + 1 + r, ch, fg, 0);
		grid_put(g, L->cbar_col + 1, L->top + 1 + r, ch, fg, 0);
	}
	for (int i = 0; i < L->zt.n; i++) {
		int r = (int)lround(scale_frac(L->zt.value[i], L->zmax, L->zmin) * (L->ph - 1));
		grid_text(g, L->cbar_col + 3, L->top + 1 + r, L->zt.label[i], utf8, 0, 0);
	}
}

/* ------------------------------------------------------------------------
 * Legend.
 * ---------------------------------------------------------------------- */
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

/* The sample of series k: its dash pattern, marker or shades. */
static void legend_sample(dps_grid *g, int x, int y, const dps_series *s, size_t k, int utf8, int colour)
{
	unsigned char fg = colour ? series_colour(s, k) : 0;
	for (int i = 0; i < LEGEND_SAMPLE; i++) {
		wchar_t ch = L' ';
		switch (s->style) {
		case DPS_STYLE_LINES:
			if (!utf8) {
				ch = series_glyph_ascii[k % 8];
			} else {
				unsigned pat = series_pattern[k % 4], bits = 0;
				bits |= (pat >> (2 * i) & 1) ? 0x02 : 0;
				bits |= (pat >> (2 * i + 1) & 1) ? 0x10 : 0;
				ch = bits ? (wchar_t)(0x2800 + bits) : L' ';
			}
			break;
		case DPS_STYLE_DOTS:
			if (i == 1)
				ch = utf8 ? L'⠶' : series_glyph_ascii[k % 8];
			break;
		case DPS_STYLE_POINTS:
			if (i == 1)
				ch = series_marker(k, utf8);
			break;
		case DPS_STYLE_DENSITY:
			ch = canvas_shade((i + 1) / 4.0, utf8);
			break;
		}
		grid_put(g, x + i, y, ch, fg, 0);
	}
}

static void legend_entry(dps_grid *g, int x, int y, const dps_plot *p, size_t k, int utf8, int colour)
{
	legend_sample(g, x, y, &p->series[k], k, utf8, colour);
	grid_put(g, x + LEGEND_SAMPLE, y, L' ', 0, 0);
	grid_text(g, x + LEGEND_SAMPLE + 1, y, p->series[k].label, utf8, 0, 0);
}

/* Non-blank cells of the inner area in a rectangle. */
static int cells_used(const dps_grid *g, int x0, int y0, int w, int h)
{
	int n = 0;
	for (int y = y0; y < y0 + h; y++)
		for (int x = x0; x < x0 + w; x++)
			n += g->cells[y * g->w + x].ch != L' ';
	return n;
}

/* The legend inside, in the emptiest corner; 0 when it would cover data
 * (or does not fit), so the caller puts it below the plot. */
static int legend_inside(dps_grid *g, const dps_plot *p, const layout *L, int utf8, int colour)
{
	int lw, n = legend_entries(p, utf8, &lw);
	int bw = lw + 2, bh = n;   /* one blank column either side */
	if (bw > L->pw || bh > L->ph)
		return 0;
	int xs[2] = {L->left + 1, L->right - bw}, ys[2] = {L->top + 1, L->bottom - bh};
	int best = -1, best_used = 0;
	static const int order[4][2] = {{1, 0}, {0, 0}, {1, 1}, {0, 1}};  /* TR TL BR BL */
	for (int k = 0; k < 4; k++) {
		int used = cells_used(g, xs[order[k][0]], ys[order[k][1]], bw, bh);
		if (best < 0 || used < best_used)
			best = k, best_used = used;
	}
	if (best_used > 0)
		return 0;
	int x = xs[order[best][0]], y = ys[order[best][1]];
	for (size_t k = 0; k < p->nseries; k++) {
		if (!has_label(&p->series[k]))
			continue;
		legend_entry(g, x + 1, y++, p, k, utf8, colour);
	}
	return 1;
}

/* Rows the legend takes below the plot, entries side by side; at most a
 * quarter of the height (the entries that do not fit are left out). */
static int legend_rows_below(const dps_plot *p, int utf8, int w, int h)
{
	int lw, n = legend_entries(p, utf8, &lw);
	int per_row = (w + 3) / (lw + 3);
	if (per_row < 1)
		per_row = 1;
	int rows = (n + per_row - 1) / per_row, most = h / 4 > 1 ? h / 4 : 1;
	return rows < most ? rows : most;
}

static void legend_below(dps_grid *g, const dps_plot *p, const layout *L, int utf8, int colour)
{
	int lw;
	legend_entries(p, utf8, &lw);
	int x = 0, y = L->legend_row;
	for (size_t k = 0; k < p->nseries && y < g->h; k++) {
		if (!has_label(&p->series[k]))
			continue;
		if (x > 0 && x + lw > g->w)
			x = 0, y++;
		if (y >= g->h)
			break;
		legend_entry(g, x, y, p, k, utf8, colour);
		x += lw + 3;
	}
}

/* ------------------------------------------------------------------------
 * Rendering.
 * ---------------------------------------------------------------------- */
static int render_pass(const dps_plot *p, const dps_render_opts *o, int w, int h,
                       int legend_rows, dps_grid *g, int *legend_done)
{
	layout L;
	layout_compute(p, w, h, legend_rows, &L);
	if (grid_alloc(g, w, h) < 0)
		return -1;
	canvas c;
	if (canvas_init(&c, L.pw, L.ph, o->utf8) < 0) {
		canvas_free(&c);
		return -1;
	}
	painter P = {.L = &L, .c = &c, .interrupt = o->interrupt};
	int stop = paint_reflines(&P, p, o->grid) < 0
	           || (p->kind == DPS_PLOT_HEATMAP && p->heatmap && paint_heatmap(&P, p->heatmap) < 0);
	for (size_t k = 0; k < p->nseries && !stop; k++)
		stop = paint_series(&P, &p->series[k], k) < 0 || (k % POLL_EVERY == POLL_EVERY - 1 && stopped(&P));
	if (stop) {
		canvas_free(&c);
		return DPS_PLOT_INTERRUPTED;
	}
	canvas_compose(&c, g, L.left + 1, L.top + 1, o->colour, HEAT_LEVELS);
	canvas_free(&c);
	draw_box(g, &L, o->utf8);
	draw_titles(g, p, &L, o->utf8);
	if (L.cbar_col >= 0)
		draw_colour_bar(g, &L, o->utf8, o->colour);
	int lw;
	*legend_done = !o->legend || legend_entries(p, o->utf8, &lw) == 0;
	if (!*legend_done && legend_rows > 0) {
		legend_below(g, p, &L, o->utf8, o->colour);
		*legend_done = 1;
	} else if (!*legend_done) {
		*legend_done = legend_inside(g, p, &L, o->utf8, o->colour);
	}
	return 0;
}

int dps_plot_render(const dps_plot *p, const dps_render_opts *o, dps_grid *g)
{
	int w, h, done;
	dps_text_size(o->width, o->height, &w, &h);
	g->cells = NULL;
	int rc = render_pass(p, o, w, h, 0, g, &done);
	if (rc < 0 || done)
		return rc;
	dps_grid_free(g);
	return render_pass(p, o, w, h, legend_rows_below(p, o->utf8, w, h), g, &done);
}

void dps_text_size(long ncols, long nrows, int *w, int *h)
{
	*w = ncols < 1 ? 80 : ncols > DPS_TEXT_MAX ? DPS_TEXT_MAX : (int)ncols;
	*h = nrows < 1 ? 24 : nrows > DPS_TEXT_MAX ? DPS_TEXT_MAX : (int)nrows;
}

/* ------------------------------------------------------------------------
 * Rods (Fig. 1a): O at the origin, y up, angles from the downward vertical.
 * ---------------------------------------------------------------------- */
void dps_rods_points(double phi, double psi, double lambda, double x[3], double y[3])
{
	x[0] = 0, y[0] = 0;
	x[1] = sin(phi), y[1] = -cos(phi);
	x[2] = x[1] + lambda * sin(psi), y[2] = y[1] - lambda * cos(psi);
}

void dps_rods_frame(dps_plot *p, double lambda)
{
	double r = 1.05 * (1 + fabs(lambda));
	p->xmin = p->ymin = -r;
	p->xmax = p->ymax = r;
	p->aspect = 1;
}
