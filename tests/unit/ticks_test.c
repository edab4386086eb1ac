/* ticks_test.c: tick steps and labels on awkward ranges (tiny, huge,
 * negative, one value, nan, every pair of extreme doubles), and rendering
 * of degenerate and extreme data: labels are exact, distinct, never "-0",
 * nothing crashes and nothing loops (an alarm ends a test that hangs). */
#if !defined _XOPEN_SOURCE || _XOPEN_SOURCE < 700  /* open_memstream, M_PI */
#undef _XOPEN_SOURCE
#define _XOPEN_SOURCE 700
#endif
#include <float.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ui/geometry.h"
#include "ui/plot.h"
#include "ui/scale.h"
#include "ui/ticks.h"

#include "check.h"

/* Significant digits of a label's mantissa (trailing zeros of a fraction
 * are padding for alignment, not digits). */
static int significant_digits(const char *s)
{
	int n = 0, leading = 1, zeros = 0, fraction = 0;
	for (; *s && *s != 'e'; s++) {
		if (*s == '.')
			fraction = 1;
		if (*s < '0' || *s > '9')
			continue;
		if (*s == '0' && leading)
			continue;
		leading = 0;
		n++;
		zeros = *s == '0' ? zeros + 1 : 0;
	}
	return fraction ? n - zeros : n;
}

/* Every label of [lo, hi] reads back as its value, is distinct, is not
 * -0, has at most maxsig significant digits; at least two ticks. */
static void check_range(double lo, double hi, int maxn, int maxsig)
{
	ticks t;
	ticks_nice(lo, hi, maxn, &t);
	CHECK(t.n >= 2 && t.n <= maxn, "[%g, %g]: %d ticks for at most %d", lo, hi, t.n, maxn);
	for (int i = 0; i < t.n; i++) {
		const char *l = t.label[i];
		double back = strtod(l, NULL);
		CHECK(fabs(back - t.value[i]) <= 1e-9 * t.step, "[%g, %g]: label %s for %.17g", lo, hi, l, t.value[i]);
		CHECK(l[0] != '-' || back != 0, "[%g, %g]: label %s", lo, hi, l);
		CHECK(significant_digits(l) <= maxsig, "[%g, %g]: label %s has binary noise", lo, hi, l);
		CHECK(i == 0 || strcmp(l, t.label[i - 1]) != 0, "[%g, %g]: label %s twice", lo, hi, l);
		CHECK(i == 0 || t.value[i] > t.value[i - 1], "[%g, %g]: ticks not increasing", lo, hi);
		CHECK((int)strlen(l) <= t.width, "[%g, %g]: width", lo, hi);
	}
}

static void test_ranges(void)
{
	check_range(0, 1, 6, 2);
	check_range(0.1, 0.7, 8, 2);          /* 0.30000000000000004 must read 0.3 */
	check_range(-1, 1, 5, 1);             /* 0, not -0 */
	check_range(-0.3, 0.3, 7, 1);
	check_range(0, 1e-12, 6, 2);          /* tiny */
	check_range(-3e-12, -1e-12, 6, 2);
	check_range(1e12, 3e12, 6, 2);        /* huge */
	check_range(-5.3, -1.2, 6, 2);        /* negative */
	check_range(1.0, 1.0 + 1e-6, 6, 8);   /* narrow off zero: the digits are real */
	check_range(-2, 2, 32, 2);
	check_range(0, 100, 11, 3);
	ticks t;
	ticks_nice(1e12, 3e12, 6, &t);
	CHECK(t.width <= 6, "huge range labels too wide: %s", t.label[t.n - 1]);
	ticks_nice(0, 1e-12, 6, &t);
	CHECK(t.width <= 6, "tiny range labels too wide: %s", t.label[t.n - 1]);
	/* From 1e21 up the fixed form is not tried when the exponent form is
	 * shorter than its 22 digits (ticks.c): the labels read back, short;
	 * narrow ranges there keep every digit they need. */
	check_range(1e299, 2e299, 6, 2);
	check_range(-3e21, 9e21, 6, 2);
	check_range(1e22, 1e22 * (1 + 1e-9), 6, 11);
	ticks_nice(1e299, 2e299, 6, &t);
	CHECK(t.width <= 8, "1e299 labels too wide: %s", t.label[t.n - 1]);
}

static void test_widen(void)
{
	double lo = 2, hi = 2;
	scale_widen(&lo, &hi);
	CHECK(lo < 2 && hi > 2, "all-equal values widen: [%g, %g]", lo, hi);
	lo = 0, hi = 0;
	scale_widen(&lo, &hi);
	CHECK(lo == -1 && hi == 1, "zero widens to [-1, 1]: [%g, %g]", lo, hi);
	lo = NAN, hi = 1;
	scale_widen(&lo, &hi);
	CHECK(isfinite(lo) && isfinite(hi) && lo < hi, "nan end: [%g, %g]", lo, hi);
	lo = 1, hi = 1 + 1e-15;
	scale_widen(&lo, &hi);
	CHECK(hi - lo > 1e-3, "degenerate range widens: [%g, %g]", lo, hi);
	lo = 3, hi = -3;
	scale_widen(&lo, &hi);
	CHECK(lo == -3 && hi == 3, "reversed range is put in order");
	ticks t;
	ticks_nice(NAN, INFINITY, 6, &t);
	CHECK(t.n >= 2, "non-finite range still gives ticks");
}

/* Plots of nothing, of only nan and inf, of one point, at silly sizes:
 * a grid comes back and no blank cell is U+2800. */
static void render_ok(const dps_plot *p, int w, int h, int utf8, const char *what)
{
	dps_render_opts o;
	dps_render_opts_init(&o);
	o.width = w, o.height = h, o.utf8 = utf8;
	dps_grid g;
	int rc = dps_plot_render(p, &o, &g);
	CHECK(rc == 0, "%s: render failed", what);
	int expect_w, expect_h;
	dps_text_size(w, h, &expect_w, &expect_h);
	CHECK(rc != 0 || (g.w == expect_w && g.h == expect_h), "%s: grid %dx%d", what, g.w, g.h);
	for (int i = 0; rc == 0 && i < g.w * g.h; i++) {
		CHECK(g.cells[i].ch != 0x2800, "%s: blank braille cell", what);
		CHECK(utf8 || g.cells[i].ch < 0x80, "%s: non-ASCII in ASCII mode", what);
	}
	FILE *null = fopen("/dev/null", "w");
	CHECK(null && dps_grid_print(&g, null, utf8, 1) == 0, "%s: print failed", what);
	if (null)
		fclose(null);
	dps_grid_free(&g);
}

static void test_degenerate_plots(void)
{
	static const double bad[5] = {NAN, INFINITY, -INFINITY, NAN, 1e308};
	static const double ok[5] = {1, 2, 3, 4, 5};
	dps_series s[3] = {
		{bad, bad, 5, 0, "bad", DPS_STYLE_LINES, DPS_COLOUR_DEFAULT, 0},
		{ok, bad, 5, 0, "mixed φ", DPS_STYLE_POINTS, DPS_COLOUR_DEFAULT, 0},
		{bad, ok, 5, 0, "density", DPS_STYLE_DENSITY, DPS_COLOUR_DEFAULT, 0},
	};
	dps_plot p;
	dps_plot_init(&p);
	render_ok(&p, 80, 24, 1, "empty plot");
	p.series = s, p.nseries = 3;
	p.title = "a title far longer than the plot is wide, in UTF-8: φ ψ τ";
	for (int utf8 = 0; utf8 <= 1; utf8++) {
		render_ok(&p, 80, 24, utf8, "nan and inf");
		render_ok(&p, 0, 0, utf8, "zero size falls back");
		render_ok(&p, 3, 2, utf8, "tiny grid");
		render_ok(&p, 12, 5, utf8, "small grid");
	}
	static const double x1 = 5, y1 = 5;
	dps_series one = {&x1, &y1, 1, 0, NULL, DPS_STYLE_LINES, DPS_COLOUR_DEFAULT, 0};
	dps_plot_init(&p);
	p.series = &one, p.nseries = 1;
	p.aspect = 1;
	render_ok(&p, 40, 12, 1, "one point, equal aspect");
	p.xmin = 10, p.xmax = 10;  /* a fixed empty range */
	render_ok(&p, 40, 12, 1, "fixed empty range");

	static const double z[4] = {NAN, NAN, NAN, NAN};
	dps_heatmap hm = {z, 2, 2, 0, 1, 0, 1, NULL, 4, 0, 0, NULL, NULL};
	dps_plot_init(&p);
	p.kind = DPS_PLOT_HEATMAP;
	p.heatmap = &hm;
	render_ok(&p, 40, 12, 1, "all-nan heatmap");
	hm.nx = 1, hm.ny = 1;
	render_ok(&p, 40, 12, 0, "1x1 heatmap");
}

/* Equal aspect: a circle drawn with markers is twice as many cells wide
 * as it is tall (a cell is about twice as tall as wide). */
static void test_aspect(void)
{
	enum { N = 400 };
	static double x[N], y[N];
	for (int i = 0; i < N; i++)
		x[i] = cos(2 * M_PI * i / N), y[i] = sin(2 * M_PI * i / N);
	dps_series s = {x, y, N, 0, NULL, DPS_STYLE_POINTS, DPS_COLOUR_DEFAULT, 0};
	dps_plot p;
	dps_plot_init(&p);
	p.series = &s, p.nseries = 1;
	p.aspect = 1;
	dps_render_opts o;
	dps_render_opts_init(&o);
	dps_grid g;
	CHECK(dps_plot_render(&p, &o, &g) == 0, "render");
	int c0 = g.w, c1 = -1, r0 = g.h, r1 = -1;
	for (int r = 0; r < g.h; r++)
		for (int c = 0; c < g.w; c++)
			if (g.cells[r * g.w + c].ch == L'•') {
				c0 = c < c0 ? c : c0, c1 = c > c1 ? c : c1;
				r0 = r < r0 ? r : r0, r1 = r > r1 ? r : r1;
			}
	dps_grid_free(&g);
	double wide = c1 - c0, tall = 2.0 * (r1 - r0);
	CHECK(fabs(wide - tall) <= 2, "circle %g cells wide, %g half-rows tall", wide, tall);
	double x0, x1, y0, y1;
	dps_plot_ranges(&p, &o, &x0, &x1, &y0, &y1);
	CHECK(x0 <= -1 && x1 >= 1 && y0 <= -1 && y1 >= 1, "data stays inside");
}

/* Every y label left of the box is whole: a number inside the y range
 * (a gutter too narrow would cut "-0.4" to "4"), and there are two. */
static void check_ylabels(const dps_plot *p, int w, int h, const char *what)
{
	dps_render_opts o;
	dps_render_opts_init(&o);
	o.width = w, o.height = h;
	dps_grid g;
	double x0, x1, y0, y1;
	dps_plot_ranges(p, &o, &x0, &x1, &y0, &y1);
	CHECK(dps_plot_render(p, &o, &g) == 0, "%s: render", what);
	int labels = 0;
	for (int r = 0; r < g.h; r++) {
		const dps_cell *row = &g.cells[r * g.w];
		int c = 0;
		while (c < g.w && row[c].ch != L'┤' && row[c].ch != L'│' && row[c].ch != L'┌' && row[c].ch != L'└')
			c++;
		if (c == g.w || row[c].ch != L'┤')
			continue;
		char text[64];
		int n = 0;
		for (int i = 0; i < c && n < 63; i++)
			if (row[i].ch != L' ')
				text[n++] = (char)row[i].ch;
		text[n] = 0;
		char *end;
		double v = strtod(text, &end);
		CHECK(n > 0 && *end == 0 && v >= y0 - 1e-9 * (y1 - y0) && v <= y1 + 1e-9 * (y1 - y0),
		      "%s: y label \"%s\" outside [%g, %g]", what, text, y0, y1);
		labels++;
	}
	CHECK(labels >= 2, "%s: %d y labels", what, labels);
	dps_grid_free(&g);
}

static void test_ylabels(void)
{
	enum { N = 41 };
	static double x[N], y[N];
	for (int i = 0; i < N; i++)
		x[i] = -1 + 0.05 * i, y[i] = 0.3 * sin(2.5 * x[i]) + 0.05;
	dps_series s = {x, y, N, 0, NULL, DPS_STYLE_LINES, DPS_COLOUR_DEFAULT, 0};
	dps_plot p;
	dps_plot_init(&p);
	p.series = &s, p.nseries = 1;
	for (int h = 8; h <= 40; h += 4)
		check_ylabels(&p, 60, h, "f(A2)-like");
	for (int i = 0; i < N; i++)
		y[i] = -1e-7 * (1 + sin(x[i]));
	for (int h = 8; h <= 40; h += 8)
		check_ylabels(&p, 60, h, "small negative");
}

/* Doubles at the ends of the scale and beyond it. */
static const double extremes[] = {
	-DBL_MAX, -1e308, -8e307, -1e300, -1, -1e-300, -DBL_MIN, -5e-324, 0,
	5e-324, DBL_MIN, 1e-300, 1e-9, 1, 4.8, 1e300, 8e307, 1e308, DBL_MAX,
	NAN, INFINITY, -INFINITY,
};
#define NEXTREMES (sizeof extremes / sizeof extremes[0])

/* Every pair of them as a range gives a drawable range, a finite step
 * and at least one tick, each a finite value inside the (widened) range
 * and read back from its label. */
static void test_extreme_ranges(void)
{
	static const int maxns[] = {2, 3, 6, 32};
	for (size_t i = 0; i < NEXTREMES; i++)
		for (size_t j = 0; j < NEXTREMES; j++) {
			double lo = extremes[i], hi = extremes[j];
			scale_widen(&lo, &hi);
			CHECK(scale_drawable(lo, hi), "[%g, %g] widens to [%g, %g], not drawable",
			      extremes[i], extremes[j], lo, hi);
			for (size_t m = 0; m < sizeof maxns / sizeof maxns[0]; m++) {
				double s = ticks_step(extremes[i], extremes[j], maxns[m]);
				CHECK(isfinite(s) && s > 0, "[%g, %g]: step %g", extremes[i], extremes[j], s);
				ticks t;
				ticks_nice(extremes[i], extremes[j], maxns[m], &t);
				CHECK(t.n >= 1 && t.n <= (maxns[m] > 3 ? maxns[m] : 3), "[%g, %g], at most %d: %d ticks",
				      extremes[i], extremes[j], maxns[m], t.n);
				for (int k = 0; k < t.n; k++) {
					double back = strtod(t.label[k], NULL);
					/* ends count within 1e-9 steps, as ticks_nice takes them */
					CHECK(isfinite(t.value[k]) && t.value[k] >= lo - 1e-9 * t.step
					      && t.value[k] <= hi + 1e-9 * t.step,
					      "[%g, %g]: tick %g outside [%g, %g]", extremes[i], extremes[j], t.value[k], lo, hi);
					CHECK(fabs(back - t.value[k]) <= 1e-9 * t.step, "[%g, %g]: label %s for %.17g",
					      extremes[i], extremes[j], t.label[k], t.value[k]);
					CHECK(k == 0 || t.value[k] > t.value[k - 1], "[%g, %g]: ticks not increasing",
					      extremes[i], extremes[j]);
				}
			}
		}
}

/* Data, fixed ranges, reference lines, aspect and heatmap extents from
 * those doubles: every plot renders, and its ranges are drawable. */
static void test_extreme_plots(void)
{
	double x[NEXTREMES], y[NEXTREMES];
	for (size_t i = 0; i < NEXTREMES; i++)
		x[i] = extremes[i], y[i] = extremes[NEXTREMES - 1 - i];
	for (size_t i = 0; i < NEXTREMES; i++)
		for (size_t j = 0; j < NEXTREMES; j++) {
			char what[128];
			snprintf(what, sizeof what, "points (%g, %g) and (%g, %g)", x[i], y[j], x[j], y[i]);
			double px[2] = {x[i], x[j]}, py[2] = {y[j], y[i]};
			dps_series s[2] = {
				{px, py, 2, 0, "a", DPS_STYLE_LINES, DPS_COLOUR_DEFAULT, 0},
				{x, y, NEXTREMES, 0, "all", (dps_plot_style)((i + j) % 4), DPS_COLOUR_DEFAULT, 0},
			};
			dps_plot p;
			dps_plot_init(&p);
			p.series = s, p.nseries = j % 2 ? 2 : 1;
			p.aspect = i % 3 == 0 ? 1 : 0;
			render_ok(&p, 40, 12, (int)(i % 2), what);
			p.xmin = extremes[i], p.xmax = extremes[j];
			p.ymin = extremes[j], p.ymax = extremes[i];
			p.hlines = &extremes[i], p.nhlines = 1;
			p.vlines = &extremes[j], p.nvlines = 1;
			snprintf(what, sizeof what, "ranges x [%g, %g], y [%g, %g]", p.xmin, p.xmax, p.ymin, p.ymax);
			render_ok(&p, 60, 20, 1, what);
			dps_render_opts o;
			dps_render_opts_init(&o);
			double x0, x1, y0, y1;
			dps_plot_ranges(&p, &o, &x0, &x1, &y0, &y1);
			CHECK(scale_drawable(x0, x1) && scale_drawable(y0, y1), "%s: shown as [%g, %g] x [%g, %g]",
			      what, x0, x1, y0, y1);

			static const double z[6] = {-DBL_MAX, 0, DBL_MAX, NAN, 1e308, -1e-300};
			double lev[2] = {extremes[i], extremes[j]};
			dps_heatmap hm = {z, 3, 2, extremes[i], extremes[j], extremes[j], extremes[i], lev, 2,
			                  extremes[i], extremes[j], NULL, NULL};
			if (!isfinite(hm.x0) || !isfinite(hm.x1) || !isfinite(hm.y0) || !isfinite(hm.y1))
				continue;   /* heatmap() makes its extents from finite grid values */
			dps_plot_init(&p);
			p.kind = DPS_PLOT_HEATMAP;
			p.heatmap = &hm;
			snprintf(what, sizeof what, "heatmap [%g, %g] x [%g, %g]", hm.x0, hm.x1, hm.y0, hm.y1);
			render_ok(&p, 50, 16, (int)(j % 2), what);
			hm.levels = NULL, hm.nlevels = 3;
			render_ok(&p, 50, 16, 1, what);
		}
}

/* Log axes: the ticks are exponents, their labels the data; each label
 * reads back as 10 to the tick (to the label's own digits), the ticks are
 * in the range, increasing, and as many as asked at most. */
static void check_log_ticks(double lo, double hi, int maxn, const char *what)
{
	ticks t;
	ticks_log(lo, hi, maxn, &t);
	scale_widen(&lo, &hi);   /* as ticks_log takes them */
	CHECK(t.n >= 1 && t.n <= (maxn > 2 ? maxn : 2), "%s: %d ticks for at most %d", what, t.n, maxn);
	for (int i = 0; i < t.n; i++) {
		char *end;
		double v = strtod(t.label[i], &end);
		CHECK(*end == 0 && v > 0, "%s: label \"%s\"", what, t.label[i]);
		CHECK(fabs(log10(v) - t.value[i]) < 1e-12 * fmax(1, fabs(t.value[i])), "%s: label %s at 10^%.17g", what,
		      t.label[i], t.value[i]);
		CHECK(t.value[i] >= lo - 1e-9 && t.value[i] <= hi + 1e-9, "%s: tick 10^%g outside", what, t.value[i]);
		CHECK(i == 0 || t.value[i] > t.value[i - 1], "%s: ticks out of order", what);
		CHECK((int)strlen(t.label[i]) <= t.width, "%s: width", what);
	}
}

static void test_log_ticks(void)
{
	ticks t;
	/* shooting's deviations: 1e-12 .. 1e-2, every second decade at 6 */
	ticks_log(-12, -2, 6, &t);
	check(t.n == 6 && strcmp(t.label[0], "1e-12") == 0 && strcmp(t.label[5], "1e-2") == 0,
	      "1e-12 .. 1e-2 at most 6: %d ticks, %s .. %s", t.n, t.label[0], t.label[t.n - 1]);
	/* a few decades, room for more: 1, 2 and 5 in each, plainly written */
	ticks_log(-1, 1, 9, &t);
	check(t.n == 7 && strcmp(t.label[0], "0.1") == 0 && strcmp(t.label[1], "0.2") == 0
	      && strcmp(t.label[6], "10") == 0, "0.1 .. 10: %d ticks, %s %s .. %s", t.n, t.label[0], t.label[1],
	      t.label[t.n - 1]);
	/* 10^0 reads 1 among powers */
	ticks_log(-6, 0, 7, &t);
	check(strcmp(t.label[t.n - 1], "1") == 0 && strcmp(t.label[0], "1e-6") == 0, "1e-6 .. 1: %s .. %s",
	      t.label[0], t.label[t.n - 1]);
	/* within a decade: linear values 2 .. 8 on the log axis */
	ticks_log(log10(2), log10(8), 4, &t);
	check(t.n >= 2 && strcmp(t.label[0], "2") == 0, "2 .. 8: %d ticks from %s", t.n, t.label[0]);
	for (int maxn = 2; maxn <= 12; maxn++) {
		check_log_ticks(-12, -2, maxn, "1e-12 .. 1e-2");
		check_log_ticks(-323.3, 308.2, maxn, "the doubles");
		check_log_ticks(-0.5, 0.7, maxn, "0.3 .. 5");
		check_log_ticks(5.1, 5.2, maxn, "a tenth of a decade");
		check_log_ticks(3, 3, maxn, "one value");
	}
}


/* An area one or two cells across leaves no room for a tick: the counts
 * must then be 0, not what the memory held (CI's fuzzing: a viewer
 * resized to 20 columns beside wide y labels drew 4e8 x ticks from an
 * unset count).  The geometry is filled with garbage first. */
static void test_tiny_areas(void)
{
	static const double x[3] = {0, 1, 2}, y[3] = {0, 1.23456789e-7, 4e-7};
	dps_series s = {x, y, 3, 0, "y", DPS_STYLE_LINES, DPS_COLOUR_DEFAULT, 0};
	dps_plot p;
	dps_plot_init(&p);
	p.series = &s, p.nseries = 1;
	for (int w = 1; w <= 40; w++)
		for (int h = 1; h <= 12; h++) {
			geometry G;
			memset(&G, 0x7f, sizeof G);
			geometry_compute(&p, w, h, 0, &G);
			CHECK(G.xt.n >= 0 && G.xt.n <= TICKS_MAX && G.yt.n >= 0 && G.yt.n <= TICKS_MAX,
			      "%dx%d: %d x ticks, %d y ticks", w, h, G.xt.n, G.yt.n);
		}
}

/* Where no set of ticks fits, the labels drawn must not overprint each
 * other (tester 6: "0" over the end of "-1e308" read "-1e300"; x labels
 * "5e1e300"): at small sizes, the x labels (centred under their ticks)
 * keep a blank between them and the y labels are on distinct rows. */
static void test_no_overprint(void)
{
	static const double x01[2] = {0, 1}, ybig[2] = {-1e308, 1e308}, xbig[2] = {0, 1e300},
	                    xlong[2] = {0, 123456789};
	const struct {
		const double *x, *y;
		double xmin, xmax;
	} cases[4] = {{x01, ybig, NAN, NAN}, {xbig, x01, NAN, NAN}, {xlong, x01, NAN, NAN},
	              {x01, x01, 0.123456, 0.123457}};
	int bad = 0;
	for (int k = 0; k < 4; k++) {
		dps_series s = {cases[k].x, cases[k].y, 2, 0, "y", DPS_STYLE_LINES, DPS_COLOUR_DEFAULT, 0};
		dps_plot p;
		dps_plot_init(&p);
		p.series = &s, p.nseries = 1, p.ylabel = "yy";
		p.xmin = cases[k].xmin, p.xmax = cases[k].xmax;
		for (int w = 10; w <= 40; w++)
			for (int h = 5; h <= 12; h++) {
				geometry G;
				geometry_compute(&p, w, h, 0, &G);
				for (int i = 1; i < G.xt.n && !bad; i++) {
					const int a = (int)lround(geometry_col(&G, G.xt.value[i - 1]));
					const int b = (int)lround(geometry_col(&G, G.xt.value[i]));
					const int la = (int)strlen(G.xt.label[i - 1]), lb = (int)strlen(G.xt.label[i]);
					/* label j spans [c - len/2, c - len/2 + len) */
					if (b - lb / 2 <= a - la / 2 + la) {
						bad = 1;
						check(0, "case %d at %dx%d: x labels %s and %s overprint", k, w, h, G.xt.label[i - 1],
						      G.xt.label[i]);
					}
				}
				for (int i = 1; i < G.yt.n && !bad; i++)
					if (lround(geometry_row(&G, G.yt.value[i - 1])) == lround(geometry_row(&G, G.yt.value[i]))) {
						bad = 1;
						check(0, "case %d at %dx%d: y labels %s and %s on one row", k, w, h, G.yt.label[i - 1],
						      G.yt.label[i]);
					}
			}
	}
	check(!bad, "no tick labels overprint at 10..40 x 5..12 on huge, long and narrow ranges");
}

int main(void)
{
	alarm(120);   /* a tick search that loops ends the test (SIGALRM) */
	test_extreme_ranges();
	test_extreme_plots();
	test_ylabels();
	test_ranges();
	test_widen();
	test_degenerate_plots();
	test_aspect();
	test_log_ticks();
	test_tiny_areas();
	test_no_overprint();
	return check_done();
}
