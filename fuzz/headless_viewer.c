/* headless_viewer.c: the viewer of viewer.h for the fuzz harness: the
 * view of view.c driven by the input's scripted keys instead of curses,
 * on a clock that moves only when the keys say so.  Each state reached is
 * rendered and printed to the sink, as the real viewer would draw it. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz/headless_viewer.h"
#include "ui/view.h"

/* Renders per input: a key script of repeated resizes must stay fast. */
#define MAX_RENDERS 64
/* Key presses per input, repeats included. */
#define MAX_PRESSES 50000

static FILE *sink;
static const unsigned char *keys, *keys_end;
static int sessions, renders;
static long presses;

void headless_viewer_start(FILE *out, const unsigned char *k, size_t n)
{
	sink = out;
	keys = keys_end = k;
	if (k)
		keys_end = k + n;
	sessions = renders = 0;
	presses = 0;
}

static void show(const view *v)
{
	char line[1600];
	view_status(v, line, sizeof line);
	fputs(line, sink);
	if (view_too_small(v) || renders >= MAX_RENDERS)
		return;
	renders++;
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
	while (next_token(v, &key, &count)) {
		view_action act = VIEW_REDRAW;
		for (long i = 0; i < count && presses < MAX_PRESSES && act == VIEW_REDRAW; i++, presses++) {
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
		if (act == VIEW_QUIT)
			return DPS_VIEW_OK;
		if (act == VIEW_INTERRUPT)
			return DPS_VIEW_INTERRUPTED;
		if (act == VIEW_ENOMEM)
			return DPS_VIEW_ENOMEM;
		show(v);
	}
	return DPS_VIEW_OK;   /* the keys ran out: as when the input ends */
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
