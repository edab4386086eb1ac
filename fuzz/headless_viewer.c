/* headless_viewer.c: the viewer of viewer.h for the fuzz harness: the
 * view of view.c driven by the input's scripted keys instead of curses,
 * on a clock that moves only when the keys say so.  Each state reached is
 * rendered and printed to the sink, as the real viewer would draw it. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz/headless_viewer.h"
#include "ui/explore.h"
#include "ui/view.h"

/* States shown (status line and render) per input, besides the last of
 * each viewer: 8 KB of one-key tokens must stay fast. */
#define MAX_SHOWS 8
/* Key presses per input, repeats included. */
#define MAX_PRESSES 50000
/* Cells of the plot laid out again per viewer (view.c lays the plot out
 * again when a key changed its size or ranges and the crosshair then moves):
 * about 30 layouts of a 255 x 255 screen, 1000 of 80 x 24, so that an input
 * alternating such keys stays within a second or two under the sanitizers.
 * The keys after it are not pressed, as if they had run out. */
#define MAX_CELLS_LAID 2e6

static FILE *sink;
static const unsigned char *keys, *keys_end;
static int sessions, shows;
static long presses;

void headless_viewer_start(FILE *out, const unsigned char *k, size_t n)
{
	sink = out;
	keys = keys_end = k;
	if (k)
		keys_end = k + n;
	sessions = shows = 0;
	presses = 0;
}

static void show(view *v)
{
	char line[1600];
	view_status(v, line, sizeof line);
	fputs(line, sink);
	if (view_too_small(v))
		return;
	dps_grid g;
	if (view_render(v, &g) == 0)
		dps_grid_print(&g, sink, v->utf8, v->colour);
	dps_grid_free(&g);
}

/* The next token of the key script: a count (default 1) and a key. */
static int next_token(view *v, int *key, long *count)
{
	long n = 0;
	int digits = 0;
	while (keys < keys_end && *keys >= '0' && *keys <= '9') {
		if (n < 100000)
			n = 10 * n + (*keys - '0');
		keys++, digits = 1;
	}
	if (keys >= keys_end)
		return 0;
	int c = *keys++;
	*count = digits ? n : 1;
	switch (c) {
	case 'L': *key = VIEW_KEY_LEFT; break;
	case 'R': *key = VIEW_KEY_RIGHT; break;
	case 'U': *key = VIEW_KEY_UP; break;
	case 'D': *key = VIEW_KEY_DOWN; break;
	case 'T': *key = -1; break;       /* the next frame falls due */
	case 'W':                         /* a new screen size: two bytes */
		if (keys_end - keys < 2)
			return 0;
		view_resize(v, keys[0], keys[1]);
		keys += 2;
		*key = VIEW_KEY_RESIZE;
		*count = 1;
		break;
	default: *key = c; break;
	}
	return 1;
}

static dps_view_status run(view *v, double *now)
{
	show(v);
	int key;
	long count;
	view_action act = VIEW_REDRAW;
	while (act == VIEW_REDRAW && v->cells_laid < MAX_CELLS_LAID && next_token(v, &key, &count)) {
		for (long i = 0; i < count && presses < MAX_PRESSES && v->cells_laid < MAX_CELLS_LAID
		                 && act == VIEW_REDRAW; i++, presses++) {
			if (key < 0) {
				if (v->due > *now)
					*now = v->due;
				act = view_time(v, *now);
			} else {
				act = view_key(v, key, *now);
			}
			if (act == VIEW_SUSPEND)   /* no terminal to give back */
				act = VIEW_REDRAW;
			if (act == VIEW_SAVE) {
				dps_plot_tsv(v->plot, sink);
				snprintf(v->message, sizeof v->message, "saved");
				act = VIEW_REDRAW;
			}
		}
		if (act == VIEW_REDRAW && shows < MAX_SHOWS) {
			shows++;
			show(v);
		}
	}
	if (act != VIEW_ENOMEM)
		show(v);   /* the state the keys left */
	return act == VIEW_INTERRUPT ? DPS_VIEW_INTERRUPTED : act == VIEW_ENOMEM ? DPS_VIEW_ENOMEM : DPS_VIEW_OK;
}

/* Sessions alternate ASCII and UTF-8, mono and colour. */
static void session_look(int *utf8, int *colour)
{
	*utf8 = sessions & 1;
	*colour = sessions >> 1 & 1;
	sessions++;
}

dps_view_status dps_view_plot(const dps_plot *p, const dps_view_opts *o)
{
	(void)o;
	int utf8, colour;
	session_look(&utf8, &colour);
	double now = 0;
	view v;
	view_init_plot(&v, p, 80, 24, utf8, colour, now);
	return run(&v, &now);
}

dps_view_status dps_view_animate(dps_frame_fn frame, void *ud, size_t nframes, double fps,
                                 const dps_view_opts *o)
{
	(void)o;
	if (nframes == 0)
		return DPS_VIEW_OK;
	int utf8, colour;
	session_look(&utf8, &colour);
	double now = 0;
	view v;
	if (view_init_animation(&v, frame, ud, nframes, fps, 80, 24, utf8, colour, now) < 0)
		return DPS_VIEW_ENOMEM;
	return run(&v, &now);
}

/* explore computes orbits for as long as its keys go on: the harness
 * gives it no screen, so it answers as without a terminal (its key
 * handling is explore.c's, tested through tmux in tests/tui/explore.sh). */
dps_view_status explore_run(explore *x, const volatile sig_atomic_t *interrupt, int ascii)
{
	(void)x;
	(void)interrupt;
	(void)ascii;
	return DPS_VIEW_NOTERM;
}
