/* viewer.c: the ncurses viewer: enters curses with newterm() (never
 * initscr, which exits on failure), draws a rendered dps_grid cell by
 * cell, turns curses' keys into the view's (view.c holds what they do),
 * and always leaves with endwin(). */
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
#include <sys/stat.h>
#include <unistd.h>

#include <curses.h>
#include <term.h>

#include "ui/jobctl.h"
#include "ui/view.h"
#include "ui/viewer.h"

#define POLL_MS 100

static SCREEN *screen;
static FILE *screen_tty;   /* /dev/tty when we opened it */
static FILE *screen_out;   /* where curses writes */
static int screen_colours;
static int screen_mouse;   /* SGR mouse reports asked of the terminal */
static int screen_fast_errors;   /* getch() errors in a row (read_key) */

/* SGR mouse reports (\e[?1006h) of button presses (\e[?1000h), on and off:
 * written to the terminal itself, whatever terminfo's kmous says, since
 * tmux and xterm send SGR reports when asked and parse them ourselves
 * (dps_screen_key); curses' own mouse (mousemask) is also asked for, so
 * that a terminal whose kmous is SGR's (xterm) gives KEY_MOUSE. */
static void mouse_set(int on)
{
	if (!screen_out || on == screen_mouse)
		return;
	mousemask(on ? BUTTON1_PRESSED | BUTTON1_CLICKED : 0, NULL);
	fputs(on ? "\033[?1000h\033[?1006h" : "\033[?1006l\033[?1000l", screen_out);
	fflush(screen_out);
	screen_mouse = on;
}

void dps_view_restore(void)
{
	if (screen && !isendwin()) {
		mouse_set(0);
		endwin();
	}
}

/* ncurses installs its catchers at newterm where the disposition is
 * SIG_DFL: _exit()ing ones for SIGINT and SIGTERM, and one for SIGTSTP
 * that, on fg, puts the terminal back in curses mode and redraws the
 * screen, even long after the viewer has left (a REPL command stopped
 * and continued would find the tty raw, Ctrl-C dead, the old plot
 * drawn over it).  Show it SIG_IGN meanwhile so it installs none (and
 * leaves SIGTSTP alone from then on); the viewer stops itself (Ctrl-Z). */
static void newterm_without_catchers(FILE *out, FILE *in)
{
	static const int sigs[3] = {SIGINT, SIGTERM, SIGTSTP};
	struct sigaction old[3], ign;
	memset(&ign, 0, sizeof ign);
	ign.sa_handler = SIG_IGN;
	sigemptyset(&ign.sa_mask);
	int hidden[3];
	for (int i = 0; i < 3; i++) {
		hidden[i] = sigaction(sigs[i], NULL, &old[i]) == 0 && old[i].sa_handler == SIG_DFL;
		if (hidden[i])
			sigaction(sigs[i], &ign, NULL);
	}
	screen = newterm(NULL, out, in);
	for (int i = 0; i < 3; i++)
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
	screen_out = NULL;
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
	screen_out = out;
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
	/* NO_COLOR (no-color.org): no colour escapes at all, as the text plots */
	const char *no_color = getenv("NO_COLOR");
	screen_colours = has_colors() && !(no_color && *no_color);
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

/* Leave curses mode.  A terminal with no alternate screen (no smcup:
 * vt100, linux consoles set so) keeps what the viewer drew, and the shell
 * or the REPL would write over the status line: clear the screen first,
 * so the next output starts on a clean one as it does after rmcup. */
static void screen_leave(void)
{
	mouse_set(0);   /* on every way out: q, Ctrl-C, SIGTERM (the crosshair's reports) */
	const char *smcup = tigetstr("smcup");
	if (!smcup || smcup == (const char *)-1) {
		clear();
		refresh();
	}
	endwin();
}

static double now_seconds(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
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
	attr_t a = c->attr & DPS_ATTR_BOLD ? A_BOLD : c->attr & DPS_ATTR_FAINT ? A_DIM : A_NORMAL;
	setcchar(&cc, wc, a, 0, &pair);
	mvadd_wch(y, x, &cc);
}

static void draw_status_line(const char *line)
{
	attron(A_REVERSE);
	mvhline(LINES - 1, 0, ' ', COLS);
	mvaddnstr(LINES - 1, 0, line, COLS);
	attroff(A_REVERSE);
}

static void draw_status(view *v)
{
	char line[1600];
	view_status(v, line, sizeof line);
	draw_status_line(line);
}

/* g's cells from the top left, as far as the screen above the status line reaches. */
static void draw_grid(const dps_grid *g)
{
	for (int y = 0; y < g->h && y < LINES - 1; y++)
		for (int x = 0; x < g->w && x < COLS; x++)
			put_cell(y, x, &g->cells[y * g->w + x]);
}

void dps_screen_signals(int on)
{
	if (on) {
		noraw();
		cbreak();
	} else {
		raw();
	}
}

/* The plot, drawn so that a long render stops on Ctrl-C: with an
 * interrupt flag to poll, the keys raise signals meanwhile (the caller's
 * SIGINT handler sets the flag, ours below notes a Ctrl-Z). */
static int render_stoppable(view *v, dps_grid *g)
{
	if (!v->interrupt)
		return view_render(v, g);
	dps_screen_signals(1);
	int rc = view_render(v, g);
	dps_screen_signals(0);
	return rc;
}

/* 0, -1 on no memory, or DPS_PLOT_INTERRUPTED. */
static int view_draw(view *v)
{
	erase();
	view_resize(v, COLS, LINES);
	if (view_too_small(v)) {
		mvaddnstr(0, 0, "window too small", COLS);
		refresh();
		return 0;
	}
	dps_grid g;
	int rc = render_stoppable(v, &g);
	if (rc == 0)
		draw_grid(&g);
	dps_grid_free(&g);
	draw_status(v);
	refresh();
	return rc;
}

/* SIGTSTP while the viewer runs (kill -TSTP, or Ctrl-Z during a render):
 * noted here, acted on in the loop as the Ctrl-Z key is. */
static volatile sig_atomic_t got_stop;

static void on_stop(int sig)
{
	(void)sig;
	got_stop = 1;
}

/* Give the terminal back as the shell left it, stop; after fg take it
 * again and draw everything anew (the shell has drawn over it). */
static void screen_suspend(void)
{
	const int mouse = screen_mouse;
	mouse_set(0);
	endwin();
	jobctl_stop();
	reset_prog_mode();
	clearok(curscr, TRUE);
	mouse_set(mouse);
}

/* The data as PREFIX-N.tsv, N the first free number. */
void dps_view_free_name(const char *prefix, const char *const *ext, size_t next, char *name, size_t size)
{
	int n;
	for (n = 1; n < 10000; n++) {
		size_t k = 0;
		for (; k < next; k++) {
			snprintf(name, size, "%s-%d%s", prefix, n, ext[k]);
			struct stat st;   /* lstat: a link to nothing is taken too (the writer refuses it) */
			if (lstat(name, &st) == 0)
				break;
		}
		if (k == next)
			break;
	}
	snprintf(name, size, "%s-%d", prefix, n);
}

static void view_save(view *v, const dps_view_opts *o)
{
	const char *prefix = o && o->save_prefix ? o->save_prefix : "dps-plot";
	static const char *const tsv[] = {".tsv"};
	char base[1000], name[1024];
	dps_view_free_name(prefix, tsv, 1, base, sizeof base);
	snprintf(name, sizeof name, "%s.tsv", base);
	if (dps_plot_write_tsv(v->plot, name) == 0)
		snprintf(v->message, sizeof v->message, "saved %s", name);
	else
		snprintf(v->message, sizeof v->message, "cannot save %s: %s", name, strerror(errno));
}

enum { KEY_TICK = -2, KEY_QUIT = -3 };

/* curses' keys as the view's. */
static int view_key_of(int ch)
{
	switch (ch) {
	case KEY_LEFT: return VIEW_KEY_LEFT;
	case KEY_RIGHT: return VIEW_KEY_RIGHT;
	case KEY_UP: return VIEW_KEY_UP;
	case KEY_DOWN: return VIEW_KEY_DOWN;
	case KEY_RESIZE: return VIEW_KEY_RESIZE;
	case KEY_ENTER: return '\r';   /* the keypad's Enter, as Return */
	default: return ch;
	}
}

/* The next key; KEY_TICK when a poll or frame time passed (polls are
 * never longer than POLL_MS, for the flags), KEY_QUIT when the input has
 * ended (getch() gives ERR at once, again and again: a closed tty must
 * not spin). */
static int read_key(int ms, int *fast_errors)
{
	timeout(ms);
	double t0 = now_seconds();
	int ch = getch();
	if (ch != ERR) {
		*fast_errors = 0;
		return view_key_of(ch);
	}
	if (ms > 0 && now_seconds() - t0 < 0.5e-3 * ms && ++*fast_errors > 20)
		return KEY_QUIT;
	return KEY_TICK;
}

/* Ctrl-C in the viewer is the program's Ctrl-C, as it would be were the
 * terminal not raw: with a flag to raise, the viewer leaves (curses left
 * already) and the caller's SIGINT handler raises it, so that what runs
 * stops as it does on Ctrl-C anywhere (a script ends with status 130, the
 * REPL goes back to its prompt).  Leaving went well: DPS_VIEW_OK, the
 * interrupt is the caller's to answer.  A flag raised already (Ctrl-C
 * while a plot is drawn, SIGTERM) is not raised twice: a second SIGINT
 * would count towards the program's escape hatch. */
dps_view_status dps_view_interrupt_answer(dps_view_status st, const volatile sig_atomic_t *flag)
{
	if (st != DPS_VIEW_INTERRUPTED || !flag)
		return st;
	if (!*flag)
		raise(SIGINT);
	return DPS_VIEW_OK;
}

/* SIGTSTP (kill -TSTP, Ctrl-Z while a plot is drawn) is caught while
 * the viewer runs, unless it is ignored (no job control): then it stays
 * ignored and Ctrl-Z does nothing. */
static struct sigaction old_stop;
static int catch_stop;

static void stop_catch(void)
{
	struct sigaction sa;
	memset(&sa, 0, sizeof sa);
	sigemptyset(&sa.sa_mask);
	sa.sa_handler = on_stop;
	sigaction(SIGTSTP, NULL, &old_stop);
	catch_stop = old_stop.sa_handler != SIG_IGN;
	if (catch_stop)
		sigaction(SIGTSTP, &sa, NULL);
	got_stop = 0;
}

static void stop_release(void)
{
	if (catch_stop)
		sigaction(SIGTSTP, &old_stop, NULL);
	catch_stop = 0;
}

static dps_view_status view_run(view *v, const dps_view_opts *o)
{
	dps_view_status st = DPS_VIEW_OK;
	v->interrupt = o ? o->interrupt : NULL;
	screen_fast_errors = 0;
	stop_catch();
	for (;;) {
		/* mouse reports only while the crosshair is shown: a click puts it
		 * there; without it the terminal keeps its own selection */
		mouse_set(v->cursor);
		int drawn = view_draw(v);
		if (drawn == DPS_PLOT_INTERRUPTED) {
			st = DPS_VIEW_INTERRUPTED;
			break;
		}
		if (drawn < 0) {
			st = DPS_VIEW_ENOMEM;
			break;
		}
		int ms = view_wait_ms(v, now_seconds()), mx = 0, my = 0;
		const int ch = dps_screen_key(ms < 0 || ms > POLL_MS ? POLL_MS : ms, &mx, &my);
		if (o && o->interrupt && *o->interrupt) {
			st = DPS_VIEW_INTERRUPTED;
			break;
		}
		if (ch == DPS_SCREEN_EOF)
			break;
		if (ch == VIEW_KEY_CLICK)
			view_click(v, mx, my);
		view_action act = ch == DPS_SCREEN_TICK || ch == VIEW_KEY_CLICK ? view_time(v, now_seconds())
		                                                              : view_key(v, ch, now_seconds());
		if (act == VIEW_SUSPEND) {   /* Ctrl-Z does nothing where SIGTSTP is ignored */
			if (catch_stop)
				screen_suspend();
			act = view_time(v, now_seconds());
		}
		if (act == VIEW_SAVE) {
			view_save(v, o);
			act = view_time(v, now_seconds());
		}
		if (act == VIEW_QUIT)
			break;
		if (act == VIEW_INTERRUPT) {
			st = DPS_VIEW_INTERRUPTED;
			break;
		}
		if (act == VIEW_ENOMEM) {
			st = DPS_VIEW_ENOMEM;
			break;
		}
	}
	screen_leave();
	stop_release();
	return dps_view_interrupt_answer(st, o ? o->interrupt : NULL);
}

dps_view_status dps_view_plot(const dps_plot *p, const dps_view_opts *o)
{
	dps_view_status st = screen_enter();
	if (st != DPS_VIEW_OK)
		return st;
	view v;
	view_init_plot(&v, p, COLS, LINES, locale_is_utf8() && !(o && o->ascii), screen_colours, now_seconds());
	return view_run(&v, o);
}

dps_view_status dps_view_animate(dps_frame_fn frame, void *ud, size_t nframes, double fps,
                                 const dps_view_opts *o)
{
	if (nframes == 0)
		return DPS_VIEW_OK;
	view v;
	if (view_init_animation(&v, frame, ud, nframes, fps, 80, 24, locale_is_utf8() && !(o && o->ascii), 0,
	                        now_seconds()) < 0)
		return DPS_VIEW_ENOMEM;
	dps_view_status st = screen_enter();
	if (st != DPS_VIEW_OK)
		return st;
	v.colour = screen_colours;
	v.due = now_seconds() + 1 / v.fps;
	return view_run(&v, o);
}

/* ------------------------------------------------------------------------
 * The same screen for another full-screen mode (viewer.h).
 * ---------------------------------------------------------------------- */
dps_view_status dps_screen_open(int mouse, int *utf8, int *colour)
{
	dps_view_status st = screen_enter();
	if (st != DPS_VIEW_OK)
		return st;
	*utf8 = locale_is_utf8();
	*colour = screen_colours;
	screen_fast_errors = 0;
	stop_catch();
	mouse_set(mouse);
	return DPS_VIEW_OK;
}

void dps_screen_size(int *w, int *h)
{
	*w = COLS;
	*h = LINES;
}

void dps_screen_draw(const dps_grid *g, const char *status)
{
	erase();
	if (COLS < 20 || LINES < 8)
		mvaddnstr(0, 0, "window too small", COLS);
	else
		draw_grid(g);
	draw_status_line(status);
	refresh();
}

/* The rest of a control sequence from ch on, read and dropped: parameter
 * and intermediate bytes up to its final byte (0x40-0x7e), or a pause. */
static void csi_drop(int ch)
{
	while (ch != ERR && !(ch >= 0x40 && ch <= 0x7e))
		ch = getch();
}

/* The rest of a control string (OSC, DCS, APC, PM: a terminal's reply to
 * a query), read and dropped: up to BEL or ST (ESC \), a pause, or 4096
 * bytes. */
static void string_drop(void)
{
	int ch, esc = 0;
	for (int n = 0; n < 4096 && (ch = getch()) != ERR && ch != 7 && !(esc && ch == '\\'); n++)
		esc = ch == 27;
}

/* The rest of an SGR mouse report after ESC [ < : "b;x;yM" (a press,
 * 'm' a release), x and y from 1.  A press of the first button, not a
 * motion or the wheel, is VIEW_KEY_CLICK at (x - 1, y - 1); anything else
 * read whole is KEY_TICK. */
static int sgr_mouse(int *mx, int *my)
{
	long v[3] = {0, 0, 0};
	int k = 0, ch;
	timeout(10);
	while ((ch = getch()) != ERR) {
		if (ch >= '0' && ch <= '9' && v[k] < 100000)
			v[k] = 10 * v[k] + (ch - '0');
		else if (ch == ';' && k < 2)
			k++;
		else
			break;
	}
	if (k != 2 || (ch != 'M' && ch != 'm')) {
		csi_drop(ch);   /* a malformed report's rest is not keys */
		return KEY_TICK;
	}
	if (ch == 'M' && (v[0] & 3) == 0 && !(v[0] & (32 | 64)) && v[1] >= 1 && v[2] >= 1) {
		*mx = (int)v[1] - 1;
		*my = (int)v[2] - 1;
		return VIEW_KEY_CLICK;
	}
	return KEY_TICK;
}

int dps_screen_key(int ms, int *mx, int *my)
{
	if (got_stop) {
		got_stop = 0;
		return 26;   /* as Ctrl-Z */
	}
	int ch = read_key(ms < 0 ? POLL_MS : ms, &screen_fast_errors);
	if (ch == KEY_QUIT)
		return DPS_SCREEN_EOF;
	if (ch == KEY_TICK)
		return DPS_SCREEN_TICK;
	if (ch == KEY_MOUSE) {
		MEVENT ev;
		if (getmouse(&ev) == OK && (ev.bstate & (BUTTON1_PRESSED | BUTTON1_CLICKED))) {
			*mx = ev.x;
			*my = ev.y;
			return VIEW_KEY_CLICK;
		}
		return DPS_SCREEN_TICK;
	}
	if (ch == 27) {   /* Esc, or the start of an SGR mouse report */
		timeout(10);
		int c1 = getch();
		if (c1 == ERR || c1 == 27) {
			if (c1 == 27)
				ungetch(c1);
			return 27;
		}
		if (c1 == ']' || c1 == 'P' || c1 == '_' || c1 == '^') {
			string_drop();   /* a terminal's reply (OSC, DCS ...): not Esc */
			return DPS_SCREEN_TICK;
		}
		if (c1 != '[')
			return DPS_SCREEN_TICK;   /* Alt+key: neither Esc (which leaves) nor the key */
		int c2 = getch();
		if (c2 == '<') {
			int k = sgr_mouse(mx, my);
			return k == KEY_TICK ? DPS_SCREEN_TICK : k;
		}
		if (c2 == ERR) {
			ungetch('[');
			return 27;
		}
		/* a sequence curses does not know (a focus report ESC [ I, ...):
		 * neither Esc (which leaves) nor keys */
		csi_drop(c2);
		return DPS_SCREEN_TICK;
	}
	return ch;
}

void dps_screen_suspend(void)
{
	if (catch_stop)
		screen_suspend();
}

void dps_screen_close(void)
{
	screen_leave();
	stop_release();
}
