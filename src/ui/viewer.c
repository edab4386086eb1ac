/* viewer.c: the ncurses viewer: enters curses with newterm() (never
 * initscr, which exits on failure), draws a rendered dps_grid cell by
 * cell, handles keys, and always leaves with endwin(). */
#if !defined _XOPEN_SOURCE || _XOPEN_SOURCE < 700
#undef _XOPEN_SOURCE
#define _XOPEN_SOURCE 700
#endif
#define _XOPEN_SOURCE_EXTENDED 1
#include <errno.h>
#include <langinfo.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <curses.h>
#include <term.h>

#include "ui/viewer.h"

#define KEY_CTRL_C 3
#define KEY_ESCAPE 27
#define POLL_MS 100

static SCREEN *screen;
static FILE *screen_tty;   /* /dev/tty when we opened it */
static int screen_colours;

void dps_view_restore(void)
{
	if (screen && !isendwin())
		endwin();
}

/* ncurses installs _exit()ing SIGINT/SIGTERM catchers at newterm where
 * the disposition is SIG_DFL; show it SIG_IGN meanwhile so it never does. */
static void newterm_without_catchers(FILE *out, FILE *in)
{
	static const int sigs[2] = {SIGINT, SIGTERM};
	struct sigaction old[2], ign;
	memset(&ign, 0, sizeof ign);
	ign.sa_handler = SIG_IGN;
	sigemptyset(&ign.sa_mask);
	int hidden[2];
	for (int i = 0; i < 2; i++) {
		hidden[i] = sigaction(sigs[i], NULL, &old[i]) == 0 && old[i].sa_handler == SIG_DFL;
		if (hidden[i])
			sigaction(sigs[i], &ign, NULL);
	}
	screen = newterm(NULL, out, in);
	for (int i = 0; i < 2; i++)
		if (hidden[i])
			sigaction(sigs[i], &old[i], NULL);
}

static void screen_close(void)
{
	if (screen) {
		endwin();
		delscreen(screen);
		screen = NULL;
	}
	if (screen_tty)
		fclose(screen_tty);
	screen_tty = NULL;
}

/* Into curses mode: the first time newterm, later just a refresh. */
static dps_view_status screen_enter(void)
{
	if (screen) {
		set_term(screen);
		reset_prog_mode();
		refresh();
		return DPS_VIEW_OK;
	}
	const char *term = getenv("TERM");
	if (!term || !*term || strcmp(term, "dumb") == 0)
		return DPS_VIEW_NOTERM;
	FILE *in, *out;
	screen_tty = fopen("/dev/tty", "r+");
	if (screen_tty)
		in = out = screen_tty;
	else if (isatty(STDIN_FILENO) && isatty(STDOUT_FILENO))
		in = stdin, out = stdout;
	else
		return DPS_VIEW_NOTERM;
	newterm_without_catchers(out, in);
	/* TERM=dumb-like entries "work" but cannot address the cursor */
	const char *cup = screen ? tigetstr("cup") : NULL;
	if (!cup || cup == (const char *)-1) {
		screen_close();
		return DPS_VIEW_NOTERM;
	}
	static int registered;
	if (!registered && atexit(dps_view_restore) == 0)
		registered = 1;
	raw();                 /* Ctrl-C arrives as a key */
	noecho();
	nonl();
	keypad(stdscr, TRUE);
	set_escdelay(25);
	curs_set(0);
	screen_colours = has_colors();
	if (screen_colours) {
		start_color();
		use_default_colors();
	}
	return DPS_VIEW_OK;
}

static int locale_is_utf8(void)
{
	const char *cs = nl_langinfo(CODESET);
	return cs && (strcmp(cs, "UTF-8") == 0 || strcmp(cs, "utf8") == 0);
}

static double now_seconds(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* ------------------------------------------------------------------------
 * The view: what is shown and how.
 * ---------------------------------------------------------------------- */
typedef struct {
	const dps_view_opts *opts;
	const dps_plot *plot;        /* the plot, or the current frame */
	dps_plot frame;
	dps_frame_fn frame_fn;
	void *frame_ud;
	size_t k, nframes;
	double fps, due;
	int paused;
	int zoomed;                  /* the ranges below replace the plot's */
	double x0, x1, y0, y1;
	int legend, grid, help;
	char message[1200];
	int fast_errors;             /* ERR returned long before the timeout */
} view;

static dps_render_opts view_render_opts(const view *v)
{
	dps_render_opts ro;
	dps_render_opts_init(&ro);
	ro.width = COLS;
	ro.height = LINES - 1;      /* the last line is the status line */
	ro.utf8 = locale_is_utf8();
	ro.colour = screen_colours;
	ro.legend = v->legend;
	ro.grid = v->grid;
	return ro;
}

static dps_plot view_plot(const view *v)
{
	dps_plot p = *v->plot;
	if (v->zoomed)
		p.xmin = v->x0, p.xmax = v->x1, p.ymin = v->y0, p.ymax = v->y1;
	return p;
}

static short colour_of(unsigned char c)
{
	return c == DPS_COLOUR_DEFAULT ? -1 : (short)(c - 1);
}

static void put_cell(int y, int x, const dps_cell *c)
{
	wchar_t wc[2] = {c->ch, 0};
	int pair = 0;
	if (screen_colours && (c->fg || c->bg)) {
		pair = alloc_pair(colour_of(c->fg), colour_of(c->bg));
		if (pair < 0)
			pair = 0;
	}
	cchar_t cc;
	setcchar(&cc, wc, c->attr & DPS_ATTR_BOLD ? A_BOLD : A_NORMAL, 0, &pair);
	mvadd_wch(y, x, &cc);
}

static void draw_status(const view *v)
{
	char line[1600];
	int n = 0;
	if (v->nframes)
		n = snprintf(line, sizeof line, " frame %zu/%zu  %.3g fps%s  ", v->k + 1, v->nframes,
		             v->fps, v->paused ? "  paused" : "");
	if (v->message[0]) {
		snprintf(line + n, sizeof line - (size_t)n, "%s", v->message);
	} else if (v->help) {
		snprintf(line + n, sizeof line - (size_t)n, "%s",
		         v->nframes ? "q back  space pause  . step  > faster  < slower  arrows pan  + - zoom  a auto  l legend  g grid  s save"
		                    : "q back  arrows pan  + - zoom  a auto  l legend  g grid  s save TSV  h help");
	} else {
		dps_render_opts ro = view_render_opts(v);
		dps_plot p = view_plot(v);
		double x0, x1, y0, y1;
		dps_plot_ranges(&p, &ro, &x0, &x1, &y0, &y1);
		snprintf(line + n, sizeof line - (size_t)n, "x %.4g..%.4g  y %.4g..%.4g  h help  q back",
		         x0, x1, y0, y1);
	}
	attron(A_REVERSE);
	mvhline(LINES - 1, 0, ' ', COLS);
	mvaddnstr(LINES - 1, 0, line, COLS);
	attroff(A_REVERSE);
}

/* 0, or -1 on no memory. */
static int view_draw(view *v)
{
	erase();
	if (COLS < 20 || LINES < 8) {
		mvaddnstr(0, 0, "window too small", COLS);
		refresh();
		return 0;
	}
	dps_render_opts ro = view_render_opts(v);
	dps_plot p = view_plot(v);
	dps_grid g;
	int rc = dps_plot_render(&p, &ro, &g);
	for (int y = 0; rc == 0 && y < g.h && y < LINES - 1; y++)
		for (int x = 0; x < g.w && x < COLS; x++)
			put_cell(y, x, &g.cells[y * g.w + x]);
	dps_grid_free(&g);
	draw_status(v);
	refresh();
	return rc;
}

/* Fix the ranges to what is shown now, so zoom and pan can move them. */
static void view_fix_ranges(view *v)
{
	if (v->zoomed)
		return;
	dps_render_opts ro = view_render_opts(v);
	dps_plot_ranges(v->plot, &ro, &v->x0, &v->x1, &v->y0, &v->y1);
	v->zoomed = 1;
}

static void view_zoom(view *v, double factor)
{
	view_fix_ranges(v);
	double cx = 0.5 * (v->x0 + v->x1), hx = 0.5 * (v->x1 - v->x0) * factor;
	double cy = 0.5 * (v->y0 + v->y1), hy = 0.5 * (v->y1 - v->y0) * factor;
	if (hx < 1e-300 * fmax(1, fabs(cx)) || hy < 1e-300 * fmax(1, fabs(cy)) || !isfinite(hx) || !isfinite(hy))
		return;
	v->x0 = cx - hx, v->x1 = cx + hx, v->y0 = cy - hy, v->y1 = cy + hy;
}

static void view_pan(view *v, double fx, double fy)
{
	view_fix_ranges(v);
	double dx = fx * (v->x1 - v->x0), dy = fy * (v->y1 - v->y0);
	v->x0 += dx, v->x1 += dx, v->y0 += dy, v->y1 += dy;
}

/* The data as PREFIX-N.tsv, N the first free number. */
static void view_save(view *v)
{
	const char *prefix = v->opts && v->opts->save_prefix ? v->opts->save_prefix : "dps-plot";
	char name[1024];
	for (int n = 1; n < 10000; n++) {
		snprintf(name, sizeof name, "%s-%d.tsv", prefix, n);
		if (access(name, F_OK) != 0)
			break;
	}
	if (dps_plot_write_tsv(v->plot, name) == 0)
		snprintf(v->message, sizeof v->message, "saved %s", name);
	else
		snprintf(v->message, sizeof v->message, "cannot save %s: %s", name, strerror(errno));
}

static int view_load_frame(view *v)
{
	dps_plot_init(&v->frame);
	if (v->frame_fn(v->frame_ud, v->k, &v->frame) < 0)
		return -1;
	v->plot = &v->frame;
	return 0;
}

static int view_step(view *v)
{
	v->k = (v->k + 1) % v->nframes;
	return view_load_frame(v);
}

enum { KEY_TICK = -2, KEY_QUIT = -3 };

/* The next key; KEY_TICK when a poll or frame time passed, KEY_QUIT when
 * the input has ended (getch() gives ERR at once, again and again: a
 * closed tty must not spin). */
static int view_read_key(view *v)
{
	int ms = -1;
	if (v->nframes && !v->paused) {
		ms = (int)ceil(1000 * (v->due - now_seconds()));
		ms = ms < 1 ? 1 : ms > POLL_MS ? POLL_MS : ms;
	} else if (v->opts && v->opts->interrupt) {
		ms = POLL_MS;
	}
	timeout(ms);
	double t0 = now_seconds();
	int ch = getch();
	if (ch != ERR) {
		v->fast_errors = 0;
		return ch;
	}
	if (ms < 0)
		return KEY_QUIT;
	if (now_seconds() - t0 < 0.5e-3 * ms && ++v->fast_errors > 20)
		return KEY_QUIT;
	return KEY_TICK;
}

static dps_view_status view_run(view *v)
{
	dps_view_status st = screen_enter();
	if (st != DPS_VIEW_OK)
		return st;
	v->legend = 1;
	v->due = now_seconds() + 1 / v->fps;
	for (;;) {
		if (view_draw(v) < 0) {
			st = DPS_VIEW_ENOMEM;
			break;
		}
		int ch = view_read_key(v);
		if (v->opts && v->opts->interrupt && *v->opts->interrupt) {
			st = DPS_VIEW_INTERRUPTED;
			break;
		}
		if (ch != KEY_TICK && ch != KEY_RESIZE)
			v->message[0] = 0;
		if (ch == KEY_QUIT || ch == 'q' || ch == KEY_ESCAPE)
			break;
		if (ch == KEY_CTRL_C) {
			st = DPS_VIEW_INTERRUPTED;
			break;
		}
		int frame_failed = 0;
		switch (ch) {
		case KEY_LEFT: view_pan(v, -0.1, 0); break;
		case KEY_RIGHT: view_pan(v, 0.1, 0); break;
		case KEY_UP: view_pan(v, 0, 0.1); break;
		case KEY_DOWN: view_pan(v, 0, -0.1); break;
		case '+': case '=': view_zoom(v, 0.8); break;
		case '-': case '_': view_zoom(v, 1.25); break;
		case 'a': v->zoomed = 0; break;
		case 'l': v->legend = !v->legend; break;
		case 'g': v->grid = !v->grid; break;
		case 'h': v->help = !v->help; break;
		case 's': view_save(v); break;
		case ' ':
			if (v->nframes) {
				v->paused = !v->paused;
				v->due = now_seconds() + 1 / v->fps;
			}
			break;
		case '.': case 'n':
			if (v->nframes) {
				v->paused = 1;
				frame_failed = view_step(v) < 0;
			}
			break;
		case '>': if (v->fps < 60) v->fps *= 1.5; break;
		case '<': if (v->fps > 0.2) v->fps /= 1.5; break;
		default: break;
		}
		if (v->nframes && !v->paused && now_seconds() >= v->due) {
			v->due += 1 / v->fps;
			if (v->due < now_seconds())
				v->due = now_seconds() + 1 / v->fps;
			frame_failed = view_step(v) < 0;
		}
		if (frame_failed) {
			st = DPS_VIEW_ENOMEM;
			break;
		}
	}
	endwin();
	return st;
}

dps_view_status dps_view_plot(const dps_plot *p, const dps_view_opts *o)
{
	view v;
	memset(&v, 0, sizeof v);
	v.opts = o;
	v.plot = p;
	v.fps = 1;
	return view_run(&v);
}

dps_view_status dps_view_animate(dps_frame_fn frame, void *ud, size_t nframes, double fps,
                                 const dps_view_opts *o)
{
	if (nframes == 0)
		return DPS_VIEW_OK;
	view v;
	memset(&v, 0, sizeof v);
	v.opts = o;
	v.frame_fn = frame;
	v.frame_ud = ud;
	v.nframes = nframes;
	v.fps = fps > 0 && isfinite(fps) ? fps : 10;
	if (view_load_frame(&v) < 0)
		return DPS_VIEW_ENOMEM;
	return view_run(&v);
}
