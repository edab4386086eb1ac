/* geometry.c: where the parts of a plot go on a grid of one size (the
 * title, the box, the ticks and their labels, the colour bar), the axes'
 * ranges, and the map between the plot area's cells and the data.  On a
 * log axis ranges and ticks are in log10 of the data (axis_u). */
#include <math.h>
#include <string.h>

#include "ui/geometry.h"
#include "ui/scale.h"

void plot_data_bounds(const dps_plot *p, double *x0, double *x1, double *y0, double *y1)
{
	int xlog = p->xlog, ylog = p->ylog;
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
			if (!isfinite(x) || !isfinite(y) || (xlog && !(x > 0)) || (ylog && !(y > 0)))
				continue;
			*x0 = fmin(*x0, x), *x1 = fmax(*x1, x);
			*y0 = fmin(*y0, y), *y1 = fmax(*y1, y);
		}
	}
}

/* The doubles' ends in log10, just inside them (10^log10(DBL_MAX) rounds
 * to inf): 10^-323.3 is the least denormal, 10^308.25 = 1.78e308. */
#define LOG10_LEAST (-323.3)
#define LOG10_MOST 308.25

/* One axis: fixed ends as given; automatic ends from the data, widened
 * so that the data keep one cell clear of the frame at each automatic end
 * (a point at the extreme of a Poincare orbit is not drawn on the box
 * line), as matplotlib's margins, and not rounded out to a tick: the
 * ticks fall inside (rounding 0..30 out at 30 columns gave 0..40, a
 * quarter of the plot empty).  Heatmaps keep their extents. */
static void axis_range(double fixlo, double fixhi, double dlo, double dhi, int cells, int margin, int log,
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
	int nauto = alo + ahi;
	if (!margin || nauto == 0)
		return;
	/* the data over cells - nauto cells: one cell of pad at an automatic
	 * end (a twentieth of the data's span on a plot too small for that) */
	double span = 2 * scale_half(*lo, *hi);
	double pad = cells > 2 * nauto + 2 ? span / (cells - nauto) : 0.05 * span;
	if (isfinite(pad) && alo && isfinite(*lo - pad))
		*lo -= pad;
	if (isfinite(pad) && ahi && isfinite(*hi + pad))
		*hi += pad;
	/* On a log axis the pad stops at the doubles' ends, so that the ends
	 * and every cell between stand for a number (data from 1e-300 to
	 * 1e300 padded to 10^-309 .. 10^309 read 0 .. inf). */
	if (log && alo && *lo < LOG10_LEAST)
		*lo = fmin(LOG10_LEAST, dlo);
	if (log && ahi && *hi > LOG10_MOST)
		*hi = fmax(LOG10_MOST, dhi);
}

static int yticks_max(int ph)
{
	return ph / 3 + 1 < 2 ? 2 : ph / 3 + 1;
}

double geometry_col(const geometry *G, double x)
{
	return scale_frac(x, G->xmin, G->xmax) * (G->pw - 1);
}

double geometry_row(const geometry *G, double y)
{
	return scale_frac(y, G->ymax, G->ymin) * (G->ph - 1);
}

/* The tick column (x) or row (y) of a value in the inner area. */
static int tick_col(const geometry *G, double v)
{
	return (int)lround(geometry_col(G, v));
}

static int tick_row(const geometry *G, double v)
{
	return (int)lround(geometry_row(G, v));
}

/* x labels, centred under their ticks, about pad blanks apart (their
 * ticks half their widths and pad columns apart), and y labels at least
 * `rows` rows apart. */
static int x_labels_apart(const geometry *G, const ticks *t, int pad)
{
	for (int i = 1; i < t->n; i++) {
		int gap = tick_col(G, t->value[i]) - tick_col(G, t->value[i - 1]);
		if (gap < ((int)strlen(t->label[i]) + (int)strlen(t->label[i - 1]) + 1) / 2 + pad)
			return 0;
	}
	return 1;
}

static int y_labels_apart(const geometry *G, const ticks *t, int rows)
{
	for (int i = 1; i < t->n; i++)
		if (tick_row(G, t->value[i - 1]) - tick_row(G, t->value[i]) < rows)
			return 0;
	return 1;
}

/* A fit: x labels two blanks apart, y labels a blank row apart. */
static int xticks_fit(const geometry *G, const ticks *t)
{
	return x_labels_apart(G, t, 2);
}

static int yticks_fit(const geometry *G, const ticks *t)
{
	return y_labels_apart(G, t, 2);
}

/* Labels that do not overprint, the least a set drawn must keep: x
 * labels a blank apart, y labels on distinct rows. */
static int xticks_apart(const geometry *G, const ticks *t)
{
	return x_labels_apart(G, t, 1);
}

static int yticks_apart(const geometry *G, const ticks *t)
{
	return y_labels_apart(G, t, 1);
}

/* The most ticks up to `want` that fit; if those are fewer than two, the
 * fewest beyond `want` that give two and still fit (a narrow range).
 * Beyond TICKS_MAX every count gives the same ticks.  None when `most` is
 * below two (an area a column or two wide): t is emptied first, since
 * then no loop below writes it (CI's fuzzing drew a garbage count). */
static void fit_ticks(const geometry *G, double lo, double hi, int log, int want, int most,
                      int (*fits)(const geometry *, const ticks *), ticks *t)
{
	void (*make)(double, double, int, ticks *) = log ? ticks_log : ticks_nice;
	t->n = 0, t->width = 0, t->step = 0;
	want = want < TICKS_MAX ? want : TICKS_MAX;
	most = most < TICKS_MAX ? most : TICKS_MAX;
	ticks best;
	best.n = 0;
	for (int maxn = want; maxn >= 2 && best.n == 0; maxn--) {
		make(lo, hi, maxn, t);
		if (fits(G, t))
			best = *t;
	}
	for (int maxn = want + 1; maxn <= most && best.n < 2; maxn++) {
		make(lo, hi, maxn, t);
		if (t->n >= 2 && fits(G, t))
			best = *t;
	}
	/* still one: every second (third ...) tick of a finer set, which fits
	 * where the coarser multiples leave one inside the margins */
	for (int maxn = 3; maxn <= most && best.n < 2; maxn++) {
		make(lo, hi, maxn, t);
		for (int every = 2; every < t->n && best.n < 2; every++)
			for (int first = 0; first < every && best.n < 2; first++) {
				ticks th = *t;
				th.n = 0, th.width = 0, th.step = t->step * every;
				for (int i = first; i < t->n; i += every) {
					th.value[th.n] = t->value[i];
					memcpy(th.label[th.n], t->label[i], TICKS_LABEL);
					if ((int)strlen(t->label[i]) > th.width)
						th.width = (int)strlen(t->label[i]);
					th.n++;
				}
				if (th.n >= 2 && fits(G, &th))
					best = th;
			}
	}
	if (best.n > 0) {
		*t = best;
		return;
	}
	/* none fits (labels wider than the gaps, or rows too few): the most
	 * ticks whose labels at least do not overprint, else one tick, the
	 * one nearest the middle; not the last set tried, whose labels
	 * overprinted each other into other numbers (tester 6: "0" over the
	 * end of "-1e308" read "-1e300") */
	if (most < 2) {
		t->n = 0, t->width = 0, t->step = 0;
		return;
	}
	int (*apart)(const geometry *, const ticks *) = fits == xticks_fit ? xticks_apart : yticks_apart;
	for (int maxn = want; maxn >= 2; maxn--) {
		make(lo, hi, maxn, t);
		if (t->n >= 2 && apart(G, t))
			return;
	}
	make(lo, hi, 2, t);
	if (t->n > 1) {
		const double mid = 0.5 * lo + 0.5 * hi;
		int k = 0;
		for (int i = 1; i < t->n; i++)
			if (fabs(t->value[i] - mid) < fabs(t->value[k] - mid))
				k = i;
		t->value[0] = t->value[k];
		memmove(t->label[0], t->label[k], TICKS_LABEL);
		t->width = (int)strlen(t->label[0]);
		t->n = 1;
	}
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
static void keep_aspect(double aspect, geometry *G)
{
	if (!(aspect > 0 && isfinite(aspect)))
		return;
	/* x and y cells per unit; a cell is about half as wide as it is tall */
	double hx = scale_half(G->xmin, G->xmax), hy = scale_half(G->ymin, G->ymax);
	double ux = G->pw / (2 * hx), uy = 2.0 * G->ph / (2 * hy);
	double *lo, *hi, half;
	if (uy > aspect * ux)
		lo = &G->ymin, hi = &G->ymax, half = G->ph / (aspect * ux);
	else
		lo = &G->xmin, hi = &G->xmax, half = 0.5 * aspect * G->pw / uy;
	double c = 0.5 * *lo + 0.5 * *hi;
	if (scale_drawable(c - half, c + half))
		*lo = c - half, *hi = c + half;
}

void geometry_compute(const dps_plot *p, int w, int h, int legend_rows, geometry *G)
{
	int row = 0;
	G->title_row = p->title && *p->title ? row++ : -1;
	G->ylabel_row = p->ylabel && *p->ylabel ? row++ : -1;
	G->top = row;
	int below = 1 + (p->xlabel && *p->xlabel) + legend_rows;
	G->bottom = h - 1 - below;
	G->ph = G->bottom - G->top - 1;
	if (G->ph < 1)
		G->ph = 1, G->bottom = G->top + 2;
	G->xtick_row = G->bottom + 1;
	G->xlabel_row = p->xlabel && *p->xlabel ? G->bottom + 2 : -1;
	G->legend_row = legend_rows ? G->bottom + 2 + (G->xlabel_row >= 0) : -1;

	int heat = p->kind == DPS_PLOT_HEATMAP && p->heatmap;
	G->xlog = p->xlog, G->ylog = p->ylog;
	double dx0, dx1, dy0, dy1;
	plot_data_bounds(p, &dx0, &dx1, &dy0, &dy1);
	dx0 = axis_u(dx0, G->xlog), dx1 = axis_u(dx1, G->xlog);
	dy0 = axis_u(dy0, G->ylog), dy1 = axis_u(dy1, G->ylog);
	int cbar_w = 0;
	if (heat) {
		z_bounds(p->heatmap, &G->zmin, &G->zmax);
		ticks_nice(G->zmin, G->zmax, yticks_max(G->ph), &G->zt);
		cbar_w = 4 + G->zt.width;
	}
	axis_range(axis_u(p->ymin, G->ylog), axis_u(p->ymax, G->ylog), dy0, dy1, G->ph, !heat, G->ylog, &G->ymin,
	           &G->ymax);
	/* Twice: the y labels' width sets the area, the area the aspect, and
	 * the aspect may change the y range and so its labels. */
	for (int pass = 0; pass < 2; pass++) {
		fit_ticks(G, G->ymin, G->ymax, G->ylog, yticks_max(G->ph), G->ph, yticks_fit, &G->yt);
		G->left = G->yt.width + 1;
		int right_margin = 3 + cbar_w;
		G->pw = w - G->left - 2 - right_margin;
		if (G->pw < 1)
			G->pw = 1;
		G->right = G->left + G->pw + 1;
		if (pass == 0)
			axis_range(axis_u(p->xmin, G->xlog), axis_u(p->xmax, G->xlog), dx0, dx1, G->pw, !heat,
			           G->xlog, &G->xmin, &G->xmax);
		if (p->aspect > 0 && pass == 0)
			keep_aspect(p->aspect, G);
	}
	G->cbar_col = heat ? G->right + 2 : -1;
	fit_ticks(G, G->xmin, G->xmax, G->xlog, G->pw / 3 + 1, G->pw / 3 + 1, xticks_fit, &G->xt);
}

void dps_plot_ranges(const dps_plot *p, const dps_render_opts *o,
                     double *xmin, double *xmax, double *ymin, double *ymax)
{
	int w, h;
	dps_text_size(o->width, o->height, &w, &h);
	geometry G;
	geometry_compute(p, w, h, 0, &G);
	*xmin = axis_v(G.xmin, G.xlog), *xmax = axis_v(G.xmax, G.xlog);
	*ymin = axis_v(G.ymin, G.ylog), *ymax = axis_v(G.ymax, G.ylog);
}


/* ------------------------------------------------------------------------
 * The map between cells and data.  A point is drawn on the pixel
 * frac * (pixels - 1) (paint.c), in the cell holding that pixel; a cell
 * shows the data at its middle pixel.
 * ---------------------------------------------------------------------- */
void geometry_map(const geometry *G, int utf8, dps_plot_map *m)
{
	m->left = G->left + 1, m->top = G->top + 1;
	m->w = G->pw, m->h = G->ph;
	m->sx = utf8 ? 2 : 1, m->sy = utf8 ? 4 : 1;
	m->xmin = axis_v(G->xmin, G->xlog), m->xmax = axis_v(G->xmax, G->xlog);
	m->ymin = axis_v(G->ymin, G->ylog), m->ymax = axis_v(G->ymax, G->ylog);
	m->xlog = G->xlog, m->ylog = G->ylog;
}

int dps_map_cell(const dps_plot_map *m, double x, double y, int *col, int *row)
{
	double u = axis_u(x, m->xlog), v = axis_u(y, m->ylog);
	double px = round(scale_frac(u, axis_u(m->xmin, m->xlog), axis_u(m->xmax, m->xlog)) * (m->w * m->sx - 1));
	double py = round(scale_frac(v, axis_u(m->ymax, m->ylog), axis_u(m->ymin, m->ylog)) * (m->h * m->sy - 1));
	if (!(px >= 0 && px < m->w * m->sx && py >= 0 && py < m->h * m->sy))
		return 0;
	*col = m->left + (int)px / m->sx, *row = m->top + (int)py / m->sy;
	return 1;
}

void dps_map_data(const dps_plot_map *m, int col, int row, double *x, double *y)
{
	int nx = m->w * m->sx - 1, ny = m->h * m->sy - 1;
	double px = (col - m->left) * m->sx + 0.5 * (m->sx - 1), py = (row - m->top) * m->sy + 0.5 * (m->sy - 1);
	*x = axis_v(scale_at(axis_u(m->xmin, m->xlog), axis_u(m->xmax, m->xlog), nx > 0 ? px / nx : 0.5), m->xlog);
	*y = axis_v(scale_at(axis_u(m->ymax, m->ylog), axis_u(m->ymin, m->ylog), ny > 0 ? py / ny : 0.5), m->ylog);
}
