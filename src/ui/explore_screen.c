/* explore_screen.c: explore's loop on the viewer's screen (viewer.h):
 * the orbits' crossings computed in slices of at most SLICE_MS between
 * looks at the keys, so that a key (q, Ctrl-C) is answered within about
 * that; the screen drawn again after a key and, while points come, every
 * FRAME_MS; saving and exporting what it shows. */
#if !defined _POSIX_C_SOURCE || _POSIX_C_SOURCE < 200809L
#undef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L
#endif
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "lang/tsv.h"
#include "ui/explore.h"
#include "ui/image.h"
#include "ui/view.h"
#include "ui/viewer.h"

/* The longest stretch of computing between two looks at the keys, and
 * how many crossings are asked for at a time within it. */
#define SLICE_MS 15
#define SLICE_CROSSINGS 20
/* The screen is drawn again at most this often while points come. */
#define FRAME_MS 30

static double now_ms(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return 1e3 * (double)ts.tv_sec + 1e-6 * (double)ts.tv_nsec;
}

static void draw(explore *x)
{
	int w, h;
	dps_screen_size(&w, &h);
	explore_resize(x, w, h);
	dps_grid g = {0, 0, NULL};
	char status[600];
	/* dps_screen_draw says "window too small" below 20 x 8 */
	if (w >= 20 && h >= 8 && explore_render(x, &g) != 0) {
		dps_grid_free(&g);
		g = (dps_grid){0, 0, NULL};
		snprintf(x->message, sizeof x->message, "out of memory drawing the section");
	}
	explore_status(x, status, sizeof status);
	dps_screen_draw(&g, status);
	dps_grid_free(&g);
}

/* s: the orbits' seeds (the table explore returns) as explore-N-seeds.tsv
 * and their points as explore-N.tsv, with save's writer. */
static void save(explore *x)
{
	static const char *const ext[] = {".tsv", "-seeds.tsv"};
	char base[24], points[40], seeds[40], why[200];
	dps_view_free_name("explore", ext, 2, base, sizeof base);
	snprintf(points, sizeof points, "%s.tsv", base);
	snprintf(seeds, sizeof seeds, "%s-seeds.tsv", base);
	dps_table *p = explore_points_table(x), *s = explore_seeds_table(x);
	if (!p || !s)
		snprintf(x->message, sizeof x->message, "cannot save: out of memory");
	else if (dps_save_tsv(p, points, why, sizeof why) != 0)
		snprintf(x->message, sizeof x->message, "cannot save %s: %.200s", points, why);
	else if (dps_save_tsv(s, seeds, why, sizeof why) != 0)
		snprintf(x->message, sizeof x->message, "cannot save %s: %.200s", seeds, why);
	else
		snprintf(x->message, sizeof x->message, "saved %s and %s", points, seeds);
	dps_table_free(p);
	dps_table_free(s);
}

/* e: the figure as explore-N.png drawn by gnuplot (as plot's export=),
 * else, without gnuplot, its gnuplot script explore-N.gp. */
static void export_figure(explore *x)
{
	static const char *const ext[] = {".png", ".gp"};
	char base[24], name[40], why[120];
	dps_view_free_name("explore", ext, 2, base, sizeof base);
	dps_series s[EXPLORE_MAX_ORBITS + 3];
	char title[120];
	dps_plot p;
	explore_plot(x, &p, s, title, sizeof title);
	snprintf(name, sizeof name, "%s.png", base);
	dps_screen_signals(1);   /* Ctrl-C stops a gnuplot that hangs */
	const int drawn = dps_plot_write_image(&p, name, why, sizeof why);
	dps_screen_signals(0);
	if (drawn == 0) {
		snprintf(x->message, sizeof x->message, "exported %s", name);
		return;
	}
	if (x->interrupt && *x->interrupt)
		return;   /* Ctrl-C: explore ends, with no script instead */
	snprintf(name, sizeof name, "%s.gp", base);
	if (dps_plot_write_gnuplot(&p, name) == 0)
		snprintf(x->message, sizeof x->message, "no image (%.100s): wrote the gnuplot script %s", why, name);
	else
		snprintf(x->message, sizeof x->message, "cannot export %s: %s", name, strerror(errno));
}

/* Crossings for up to SLICE_MS. */
static void work(explore *x)
{
	const double t0 = now_ms();
	while (now_ms() - t0 < SLICE_MS && explore_work(x, SLICE_CROSSINGS) > 0)
		if (x->interrupt && *x->interrupt)
			break;
}

dps_view_status explore_run(explore *x, const volatile sig_atomic_t *interrupt, int ascii)
{
	int utf8, colour;
	dps_view_status st = dps_screen_open(1, &utf8, &colour);
	if (st != DPS_VIEW_OK)
		return st;
	x->utf8 = utf8 && !ascii;
	x->colour = colour && dps_colour_default(1, getenv("TERM"), getenv("NO_COLOR"));
	x->interrupt = interrupt;
	double drawn = -1e9;
	int dirty = 1;
	for (;;) {
		if (interrupt && *interrupt) {
			st = DPS_VIEW_INTERRUPTED;
			break;
		}
		dirty |= explore_nnm_take(x);
		const int busy = explore_busy(x);
		if (dirty && (!busy || now_ms() - drawn >= FRAME_MS)) {
			draw(x);
			drawn = now_ms();
			dirty = 0;
		}
		int mx = 0, my = 0;
		const int key = dps_screen_key(busy ? 0 : -1, &mx, &my);
		if (key == DPS_SCREEN_EOF)
			break;
		if (key == DPS_SCREEN_TICK) {
			if (busy) {
				work(x);
				dirty = 1;
			}
			continue;
		}
		dirty = 1;
		const explore_action act = explore_key(x, key, mx, my);
		if (act == EXPLORE_QUIT)
			break;
		if (act == EXPLORE_INTERRUPT) {
			st = DPS_VIEW_INTERRUPTED;
			break;
		}
		if (act == EXPLORE_SUSPEND)
			dps_screen_suspend();
		else if (act == EXPLORE_SAVE)
			save(x);
		else if (act == EXPLORE_EXPORT)
			export_figure(x);
		drawn = -1e9;   /* after a key: at once */
	}
	dps_screen_close();
	return dps_view_interrupt_answer(st, interrupt);
}
