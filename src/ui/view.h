/* view.h: the viewer's state and what its keys do to it, without curses:
 * zoom, pan, toggles, frames of an animation, the status line.  The
 * ncurses shell (viewer.c) reads keys, the clock and the screen size,
 * passes them here and carries out the actions that touch the world
 * (leaving, saving, stopping for Ctrl-Z); tests and the fuzz harness drive the
 * same code with scripted keys and no terminal.  Internal to the ui. */
#ifndef DPS_VIEW_H
#define DPS_VIEW_H

#include <signal.h>
#include <stddef.h>

#include "ui/plot.h"
#include "ui/viewer.h"

/* Keys beyond the characters (which are themselves: 'q', '+', 3 for
 * Ctrl-C, 26 for Ctrl-Z, 27 for Esc). */
enum {
	VIEW_KEY_LEFT = 0x110000, VIEW_KEY_RIGHT, VIEW_KEY_UP, VIEW_KEY_DOWN,
	VIEW_KEY_RESIZE,        /* the screen size changed (view_resize first) */
	VIEW_KEY_CLICK          /* a mouse press (dps_screen_key): explore, the crosshair */
};

/* What the shell does after a key. */
typedef enum {
	VIEW_REDRAW = 0,        /* draw again and read the next key */
	VIEW_QUIT,              /* q, Esc */
	VIEW_INTERRUPT,         /* Ctrl-C */
	VIEW_SAVE,              /* s: write the data, then set message */
	VIEW_SUSPEND,           /* Ctrl-Z: give the terminal back and stop */
	VIEW_ENOMEM             /* a frame could not be made */
} view_action;

typedef struct {
	const dps_plot *plot;        /* the plot, or the current frame */
	dps_plot frame;
	dps_frame_fn frame_fn;
	void *frame_ud;
	size_t k, nframes;
	double fps, due;             /* due: when the next frame is shown */
	int paused;
	int zoomed;                  /* the ranges below replace the plot's */
	double x0, x1, y0, y1;
	int legend, grid, help;
	int cursor;                  /* c: the crosshair is shown, the arrows move it */
	int ccol, crow;              /* its cell on the screen (-1: the area's middle) */
	int width, height;           /* the screen in cells, status line included */
	int utf8, colour;
	/* Where the plot area was on the screen the last time it was laid out,
	 * and for what (view.c): the arrows move the crosshair a cell at a time,
	 * which must not lay the whole plot out again for every key press. */
	struct {
		int valid;
		const dps_plot *plot;
		size_t k;
		int width, height, zoomed, legend, grid;
		double x0, x1, y0, y1;
		dps_plot_map map;
	} laid;
	double cells_laid;           /* cells of every layout so far (the fuzz harness bounds it) */
	const volatile sig_atomic_t *interrupt;   /* polled while rendering; may be NULL */
	char message[1200];
} view;

/* A view of p on a screen of width x height cells; now is the clock. */
void view_init_plot(view *v, const dps_plot *p, int width, int height, int utf8, int colour, double now);
/* A view of an animation, at frame 0; -1 when that frame cannot be made. */
int view_init_animation(view *v, dps_frame_fn fn, void *ud, size_t nframes, double fps,
                        int width, int height, int utf8, int colour, double now);

void view_resize(view *v, int width, int height);
/* A key pressed at time now. */
view_action view_key(view *v, int key, double now);
/* A mouse press at screen cell (col, row) (VIEW_KEY_CLICK): the crosshair,
 * when it is shown, there (at the plot area's edge for a click beside it). */
void view_click(view *v, int col, int row);
/* Time passed: the frames that fell due by now are shown (VIEW_REDRAW), or
 * VIEW_ENOMEM. */
view_action view_time(view *v, double now);
/* Milliseconds the shell may wait for a key before view_time has work,
 * -1 for as long as it likes. */
int view_wait_ms(const view *v, double now);

/* Whether the screen is too small to draw a plot on. */
int view_too_small(const view *v);
/* The plot as shown: the top height - 1 rows.  0, or -1 on no memory
 * (free g with dps_grid_free either way). */
int view_render(view *v, dps_grid *g);
/* The status line (the bottom row); with the crosshair, its (x, y) and
 * the data point nearest to it on the screen (a row counting as two
 * columns, cells being twice as tall as wide). */
void view_status(view *v, char *buf, size_t n);

#endif
