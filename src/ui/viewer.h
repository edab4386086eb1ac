/* viewer.h: the full-screen ncurses viewer of a dps_plot (zoom, pan,
 * legend and grid toggles, TSV save) and of animations (a sequence of
 * frames).  The only part of dps that touches curses. */
#ifndef DPS_VIEWER_H
#define DPS_VIEWER_H

#include <signal.h>
#include <stddef.h>

#include "ui/plot.h"

typedef enum {
	DPS_VIEW_OK = 0,        /* left with q or Esc, or the input ended; or left
	                         * with o->interrupt raised (Ctrl-C, see below) */
	DPS_VIEW_INTERRUPTED,   /* Ctrl-C in a viewer given no interrupt flag */
	DPS_VIEW_NOTERM,        /* no screen-capable terminal (no tty, TERM unset or
	                         * dumb, no cursor addressing): print text instead */
	DPS_VIEW_ENOMEM
} dps_view_status;

typedef struct {
	/* Saved data go to PREFIX-N.tsv in the working directory, the first N
	 * not taken; NULL means "dps-plot". */
	const char *save_prefix;
	/* Polled about every 100 ms and while a plot is drawn; nonzero leaves.
	 * Ctrl-C in the viewer raises it: the viewer leaves and raises SIGINT
	 * (the caller's handler sets the flag) unless the flag is set already,
	 * and returns DPS_VIEW_OK with the flag set, for the caller to stop its
	 * work as on Ctrl-C anywhere.  May be NULL. */
	const volatile sig_atomic_t *interrupt;
	/* Nonzero: the ASCII canvas even in a UTF-8 locale (--ascii, ascii = 1). */
	int ascii;
} dps_view_opts;

/* Show p until q/Esc (DPS_VIEW_OK) or Ctrl-C (*o->interrupt raised).
 * Keys: arrows pan (or move the crosshair), + - zoom, a autoscale, l legend,
 * g grid, c crosshair (its x, y and the nearest point on the status line), h help,
 * s save the data as TSV, Ctrl-Z stop (fg draws it again); a resize
 * redraws.  p and its data must stay valid during the call.  o may be
 * NULL.
 *
 * The terminal: the first call enters curses with newterm() on /dev/tty
 * (else stdin/stdout when both are terminals); every call leaves with
 * endwin() (on a terminal with no alternate screen the screen is cleared
 * first), so the REPL owns the terminal between plots.  Call
 * setlocale(LC_CTYPE, "") first (UTF-8 glyphs are used only in a UTF-8
 * locale, and not with o->ascii; colours only when NO_COLOR is unset or
 * empty) and install the program's SIGINT/SIGTERM handlers before the
 * first call: ncurses installs catchers (that _exit() on SIGINT and
 * SIGTERM, that take the terminal back on SIGCONT) only where the
 * disposition is still SIG_DFL, and the viewer hides SIG_DFL from it while
 * it starts, so none are installed either way.  Ctrl-C and Ctrl-Z in the
 * viewer are keys (raw mode), not signals, except while a plot is drawn
 * with o->interrupt given: then Ctrl-C raises SIGINT, for the caller's
 * handler to set the flag that stops the drawing.  While the viewer runs
 * it catches SIGTSTP (unless ignored) and stops as for Ctrl-Z. */
dps_view_status dps_view_plot(const dps_plot *p, const dps_view_opts *o);

/* Fill *frame (already dps_plot_init'ed) with frame k of an animation;
 * what it points to must stay valid until the next call.  0, or -1 to
 * stop the animation (DPS_VIEW_ENOMEM). */
typedef int (*dps_frame_fn)(void *ud, size_t k, dps_plot *frame);

/* Play nframes frames at fps frames a second, looping.  Keys as in
 * dps_view_plot, and: space pause/play, . or n one frame on (pausing),
 * > faster, < slower. */
dps_view_status dps_view_animate(dps_frame_fn frame, void *ud, size_t nframes, double fps,
                                 const dps_view_opts *o);

/* Leave curses mode if the viewer is in it; safe at any time and more
 * than once (the viewer registers it with atexit).  For fatal-error paths
 * and for the main loop after a signal handler raised its flag; not
 * async-signal-safe, so not from inside a handler. */
void dps_view_restore(void);

/* Ctrl-C answered as the viewer answers it (dps_view_opts.interrupt):
 * DPS_VIEW_INTERRUPTED with a flag becomes DPS_VIEW_OK with SIGINT raised
 * (unless the flag is up already, SIGTERM's or a Ctrl-C's); any other st
 * is returned as it is. */
dps_view_status dps_view_interrupt_answer(dps_view_status st, const volatile sig_atomic_t *flag);
/* PREFIX-N into name, N the first number from 1 for which no PREFIX-N
 * followed by any of the next endings exists in the working directory:
 * the names the viewers save to. */
void dps_view_free_name(const char *prefix, const char *const *ext, size_t next, char *name, size_t size);

/* The viewer's screen for another full-screen mode (explore), entered and
 * left as the viewer does (the same rules as above: newterm once, no
 * ncurses catchers, endwin on every exit and in dps_view_restore, SIGTSTP
 * caught while it is open).  dps_screen_open: DPS_VIEW_OK with the
 * locale's UTF-8 and the terminal's colours, else DPS_VIEW_NOTERM; mouse
 * set asks for SGR mouse reports of button presses (off again on close,
 * on Ctrl-Z and in dps_view_restore). */
dps_view_status dps_screen_open(int mouse, int *utf8, int *colour);
/* The screen's size in cells, the status line included. */
void dps_screen_size(int *w, int *h);
/* g from the top left, status on the bottom line ("window too small"
 * below 20 x 8). */
void dps_screen_draw(const dps_grid *g, const char *status);
/* The next key within ms milliseconds (0: what has come already; < 0:
 * up to the viewer's poll time, 100 ms): a character (3 for Ctrl-C, 26 for
 * Ctrl-Z and for a SIGTSTP caught, 27 Esc), a VIEW_KEY_* of view.h
 * (VIEW_KEY_CLICK: a press of the first mouse button at cell (*mx, *my)),
 * DPS_SCREEN_TICK when none came, DPS_SCREEN_EOF when the input ended. */
enum { DPS_SCREEN_TICK = -2, DPS_SCREEN_EOF = -3 };
int dps_screen_key(int ms, int *mx, int *my);
/* Ctrl-Z: the terminal given back, stopped, taken again on fg (draw
 * everything anew); nothing where SIGTSTP is ignored. */
void dps_screen_suspend(void);
/* Around work that blocks the keys (a long render, gnuplot drawing an
 * export): on, Ctrl-C raises SIGINT again (cbreak) instead of arriving as
 * a key, so the caller's handler can stop it; off, raw again. */
void dps_screen_signals(int on);
void dps_screen_close(void);

#endif
