/* view_test.c: the viewer's keys without a terminal (view.c).  Zoom and
 * pan go as far as the doubles allow and then stop with a message (the
 * viewer once crashed after about 3300 presses of -), every state renders,
 * and the actions and the frame clock of an animation are as documented. */
#include <float.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "ui/scale.h"
#include "ui/view.h"

#include "check.h"

static const double px[3] = {0, 0.5, 1}, py[3] = {0, 1, 0.25};

static void plot_of(dps_plot *p, dps_series *s)
{
	*s = (dps_series){px, py, 3, 0, "a", DPS_STYLE_LINES, DPS_COLOUR_DEFAULT, 0};
	dps_plot_init(p);
	p->series = s, p->nseries = 1;
}

/* The view's ranges (once zoom or pan has fixed them) are drawable, it
 * has a status line and renders. */
static void check_state(view *v, const char *what)
{
	CHECK(!v->zoomed || (scale_drawable(v->x0, v->x1) && scale_drawable(v->y0, v->y1)),
	      "%s: ranges [%g, %g] x [%g, %g]", what, v->x0, v->x1, v->y0, v->y1);
	char line[1600];
	view_status(v, line, sizeof line);
	CHECK(line[0] != 0, "%s: empty status line", what);
	dps_grid g;
	CHECK(view_render(v, &g) == 0 && g.w == v->width && g.h == v->height - 1, "%s: render", what);
	dps_grid_free(&g);
}

/* Presses key n times; the number of presses before message appeared
 * (n when it never did). */
static int press(view *v, int key, int n, const char *message)
{
	int limit = n;
	for (int i = 0; i < n; i++) {
		CHECK(view_key(v, key, 0) == VIEW_REDRAW, "key %d: not a redraw", key);
		if (limit == n && strcmp(v->message, message) == 0)
			limit = i;
		if (i % 500 == 0)
			check_state(v, "on the way");
	}
	return limit;
}

static void test_zoom_out(void)
{
	dps_plot p;
	dps_series s;
	plot_of(&p, &s);
	view v;
	view_init_plot(&v, &p, 60, 20, 1, 0, 0);
	/* [0, 1] widens 1.25 times per press: its half width 0.5 passes
	 * DBL_MAX after log(2 DBL_MAX) / log(1.25) = 3184 presses */
	int n = press(&v, '-', 4000, "cannot zoom out further");
	check(n > 3000 && n < 3200, "zoom out stopped after %d presses", n);
	check_state(&v, "zoomed out all the way");
	CHECK(scale_half(v.x0, v.x1) * 1.25 > DBL_MAX / 4, "it stopped early: x [%g, %g]", v.x0, v.x1);
	int m = press(&v, VIEW_KEY_RIGHT, 2000, "cannot pan further");
	CHECK(m < 20, "pan right at the widest: stopped after %d", m);
	check_state(&v, "panned to the edge");
	press(&v, '+', 4000, "");
	check_state(&v, "zoomed back in");
	CHECK(view_key(&v, 'a', 0) == VIEW_REDRAW && !v.zoomed, "a autoscales");
}

static void test_zoom_in(void)
{
	dps_plot p;
	dps_series s;
	plot_of(&p, &s);
	view v;
	view_init_plot(&v, &p, 60, 20, 0, 1, 0);
	/* 0.8 per press, down to a half width of 1e-9 of the values, about
	 * 0.5 (its middle): log(5e-10) / log(0.8) = 96 presses */
	int n = press(&v, '+', 1000, "cannot zoom in further");
	check(n > 80 && n < 110, "zoom in stopped after %d presses", n);
	check_state(&v, "zoomed in all the way");
	press(&v, VIEW_KEY_UP, 1000, "");
	press(&v, VIEW_KEY_LEFT, 1000, "");
	check_state(&v, "panned when zoomed in");
}

/* A counting animation: frame k has one point at (k, k). */
static double frame_xy[2];

static int count_frame(void *ud, size_t k, dps_plot *p)
{
	static dps_series s;
	(void)ud;
	frame_xy[0] = frame_xy[1] = (double)k;
	s = (dps_series){&frame_xy[0], &frame_xy[1], 1, 0, NULL, DPS_STYLE_POINTS, DPS_COLOUR_DEFAULT, 0};
	p->series = &s, p->nseries = 1;
	return 0;
}

static void test_animation(void)
{
	view v;
	CHECK(view_init_animation(&v, count_frame, NULL, 5, 2, 40, 12, 1, 0, 10) == 0, "animation starts");
	CHECK(v.k == 0 && view_wait_ms(&v, 10) == 500, "2 fps: the next frame in 500 ms, not %d", view_wait_ms(&v, 10));
	CHECK(view_time(&v, 10.4) == VIEW_REDRAW && v.k == 0, "no frame before it is due");
	CHECK(view_time(&v, 10.5) == VIEW_REDRAW && v.k == 1, "frame 2 at 0.5 s");
	CHECK(view_key(&v, ' ', 10.6) == VIEW_REDRAW && v.paused && view_wait_ms(&v, 10.6) < 0, "space pauses");
	CHECK(view_time(&v, 99) == VIEW_REDRAW && v.k == 1, "paused: no frames");
	CHECK(view_key(&v, '.', 99) == VIEW_REDRAW && v.k == 2, "'.' steps one frame");
	for (int i = 0; i < 3; i++)
		view_key(&v, 'n', 99);
	CHECK(v.k == 0, "the frames loop: at %zu", v.k);
	check_state(&v, "a frame");
	for (int i = 0; i < 100; i++)
		view_key(&v, '>', 99);
	CHECK(v.fps > 59 && v.fps < 91, "> goes up to about 60 fps: %g", v.fps);
	for (int i = 0; i < 100; i++)
		view_key(&v, '<', 99);
	CHECK(v.fps > 0.13 && v.fps < 0.21, "< goes down to about 0.2 fps: %g", v.fps);
}

static void test_actions(void)
{
	dps_plot p;
	dps_series s;
	plot_of(&p, &s);
	view v;
	view_init_plot(&v, &p, 60, 20, 1, 1, 0);
	CHECK(view_key(&v, 'q', 0) == VIEW_QUIT && view_key(&v, 27, 0) == VIEW_QUIT, "q and Esc leave");
	CHECK(view_key(&v, 3, 0) == VIEW_INTERRUPT, "Ctrl-C interrupts");
	CHECK(view_key(&v, 26, 0) == VIEW_SUSPEND, "Ctrl-Z stops");
	CHECK(view_key(&v, 's', 0) == VIEW_SAVE, "s saves");
	CHECK(view_key(&v, 'l', 0) == VIEW_REDRAW && !v.legend, "l: legend off");
	CHECK(view_key(&v, 'g', 0) == VIEW_REDRAW && v.grid, "g: grid on");
	view_resize(&v, 19, 30);
	CHECK(view_too_small(&v), "19 columns are too few");
	view_resize(&v, 1000, 1000);
	check_state(&v, "the largest screen");
}

/* The crosshair: c shows it in the middle of the area, the arrows move it
 * a cell at a time (not the ranges) and stop at the area's edges, and the
 * status reads its x and the nearest of three points on a line, which the
 * test knows from where the cursor is: the middle one at the start, the
 * first at the left edge, the last at the right; a click puts it there
 * (a click beside the area at its edge); c again pans. */
static void test_crosshair(void)
{
	static const double x[3] = {0, 5, 10}, y[3] = {0, 0, 0};
	dps_series s = {x, y, 3, 0, "row", DPS_STYLE_POINTS, DPS_COLOUR_DEFAULT, 0};
	dps_plot p;
	dps_plot_init(&p);
	p.series = &s, p.nseries = 1;
	view v;
	view_init_plot(&v, &p, 60, 16, 1, 0, 0);
	char line[1600];
	double cx;
	CHECK(view_key(&v, 'c', 0) == VIEW_REDRAW && v.cursor, "c: the crosshair on");
	view_status(&v, line, sizeof line);
	CHECK(sscanf(line, "+ x %lf", &cx) == 1 && fabs(cx - 5) < 0.5, "the middle: %s", line);
	CHECK(strstr(line, "nearest 5, 0  row") != NULL, "the middle point is nearest: %s", line);
	dps_grid g;
	CHECK(view_render(&v, &g) == 0, "render");
	int shown = 0;
	for (int i = 0; i < g.w * g.h; i++)
		shown += g.cells[i].ch == L'╋';
	dps_grid_free(&g);
	CHECK(shown == 1, "the crosshair drawn once (%d)", shown);
	press(&v, VIEW_KEY_LEFT, 200, "");
	CHECK(!v.zoomed, "the arrows moved the crosshair, not the ranges");
	view_status(&v, line, sizeof line);
	CHECK(sscanf(line, "+ x %lf", &cx) == 1 && cx < 0.5 && cx > -1, "at the left edge: %s", line);
	CHECK(strstr(line, "nearest 0, 0") != NULL, "the first point is nearest: %s", line);
	press(&v, VIEW_KEY_RIGHT, 200, "");
	view_status(&v, line, sizeof line);
	CHECK(sscanf(line, "+ x %lf", &cx) == 1 && cx > 9.5 && cx < 11, "at the right edge: %s", line);
	CHECK(strstr(line, "nearest 10, 0") != NULL, "the last point is nearest: %s", line);
	view_click(&v, 0, 0);
	view_status(&v, line, sizeof line);
	CHECK(sscanf(line, "+ x %lf", &cx) == 1 && cx < 0.5 && cx > -1, "a click beside the area, top left: the "
	      "crosshair at its left edge: %s", line);
	view_click(&v, 30, 8);
	view_status(&v, line, sizeof line);
	CHECK(sscanf(line, "+ x %lf", &cx) == 1 && cx > 3 && cx < 7 && strstr(line, "nearest 5, 0"),
	      "a click in the middle: the crosshair there, the middle point nearest: %s", line);
	/* The arrows move the crosshair on the layout already made: no plot is
	 * laid out again per key (a fuzzing timeout: 5000 arrows on a huge
	 * screen took minutes); a new size or range is laid out afresh, and the
	 * crosshair stays inside the new area. */
	double laid = v.cells_laid;
	for (int i = 0; i < 500; i++)
		view_key(&v, VIEW_KEY_RIGHT, 0);
	view_status(&v, line, sizeof line);
	CHECK(v.cells_laid == laid, "500 arrows laid the plot out again (%g cells)", v.cells_laid - laid);
	CHECK(sscanf(line, "+ x %lf", &cx) == 1 && cx > 9.5 && cx < 11, "at the right edge again: %s", line);
	view_resize(&v, 30, 10);
	view_status(&v, line, sizeof line);
	CHECK(v.cells_laid == laid + 300, "a new size is laid out once (%g cells)", v.cells_laid - laid);
	view_key(&v, VIEW_KEY_LEFT, 0);
	view_render(&v, &g);
	shown = 0;
	for (int i = 0; i < g.w * g.h; i++)
		shown += g.cells[i].ch == L'╋';
	dps_grid_free(&g);
	CHECK(shown == 1, "after the resize the crosshair drawn once, inside (%d)", shown);
	view_status(&v, line, sizeof line);
	CHECK(sscanf(line, "+ x %lf", &cx) == 1 && cx > 8 && cx < 11, "a cell left of the right edge: %s", line);
	view_key(&v, 'c', 0);
	view_click(&v, 0, 0);
	CHECK(!v.cursor, "without the crosshair a click does nothing");
	view_key(&v, VIEW_KEY_LEFT, 0);
	CHECK(!v.cursor && v.zoomed, "c again: the arrows pan");
}

/* Log axes over the whole doubles: the ranges and the crosshair read
 * numbers, not 0, inf or nan (the margins were padded past 10^308). */
static void test_log_extremes(void)
{
	static const double x[3] = {1e-300, 1, 1e300};
	dps_series s = {x, x, 3, 0, "", DPS_STYLE_LINES, DPS_COLOUR_DEFAULT, 0};
	dps_plot p;
	dps_plot_init(&p);
	p.series = &s, p.nseries = 1;
	p.xlog = p.ylog = 1;
	view v;
	view_init_plot(&v, &p, 80, 24, 1, 0, 0);
	char line[1600];
	view_status(&v, line, sizeof line);
	double x0, x1, y0, y1;
	CHECK(sscanf(line, "x %lf..%lf  y %lf..%lf", &x0, &x1, &y0, &y1) == 4 && x0 > 0 && isfinite(x1)
	      && y0 > 0 && isfinite(y1) && x0 <= 1e-300 && x1 >= 1e300, "log ranges: %s", line);
	view_key(&v, 'c', 0);
	for (int k = 0; k < 2; k++) {
		for (int i = 0; i < 100; i++)
			view_key(&v, k ? VIEW_KEY_RIGHT : VIEW_KEY_LEFT, 0);
		for (int i = 0; i < 30; i++)
			view_key(&v, k ? VIEW_KEY_UP : VIEW_KEY_DOWN, 0);
		view_status(&v, line, sizeof line);
		double cx, cy;
		CHECK(sscanf(line, "+ x %lf  y %lf", &cx, &cy) == 2 && cx > 0 && isfinite(cx) && cy > 0
		      && isfinite(cy), "log crosshair at a corner: %s", line);
	}
}

int main(void)
{
	alarm(120);   /* a loop in the ranges ends the test (SIGALRM) */
	test_zoom_out();
	test_zoom_in();
	test_animation();
	test_actions();
	test_crosshair();
	test_log_extremes();
	return check_done();
}
