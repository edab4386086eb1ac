/* session.c: signals and the progress bar.  Handlers only set flags
 * (signal-safety(7)); the evaluator and the core poll them. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <time.h>
#include <unistd.h>

#include "ui/session.h"

volatile sig_atomic_t session_hangup;

static volatile sig_atomic_t pending_interrupts;
static volatile sig_atomic_t escape_exit;   /* main's status for the escape hatch */

/* A third Ctrl-C while the first is still unanswered is an escape hatch. */
static void on_interrupt(int sig)
{
	(void)sig;
	if (dps_interrupt_flag && ++pending_interrupts >= 2)
		_exit(escape_exit);
	dps_interrupt_flag = 1;
}

void session_interrupt_reset(void)
{
	pending_interrupts = 0;
	dps_interrupt_flag = 0;
}

static void on_hangup(int sig)
{
	session_hangup = sig;
	dps_interrupt_flag = 1;   /* stop what runs, so the session can end */
}

/* The bar: stderr only when it is a terminal (and TERM is not dumb), at
 * most 10 redraws a second, erased when done (TERMINAL-NOTES.md §4). */
static struct {
	int enabled;
	int shown;
	struct timespec last;
} bar;

static void progress(void *ud, size_t done, size_t total)
{
	(void)ud;
	if (!bar.enabled || total == 0)
		return;
	struct timespec now;
	clock_gettime(CLOCK_MONOTONIC, &now);
	double dt = (double)(now.tv_sec - bar.last.tv_sec) + 1e-9 * (double)(now.tv_nsec - bar.last.tv_nsec);
	if (bar.shown && dt < 0.1 && done < total)
		return;
	if (!bar.shown && done >= total)
		return;
	bar.last = now;
	struct winsize ws;
	int cols = ioctl(STDERR_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 20 ? ws.ws_col : 80;
	int width = cols - 24 > 50 ? 50 : cols - 24;
	int filled = (int)((double)width * (double)done / (double)total);
	fputc('\r', stderr);
	fputc('[', stderr);
	for (int i = 0; i < width; i++)
		fputc(i < filled ? '#' : '.', stderr);
	fprintf(stderr, "] %zu/%zu\033[K", done, total);
	fflush(stderr);
	bar.shown = 1;
	if (done >= total)
		session_progress_clear();
}

void session_progress_clear(void)
{
	if (bar.shown) {
		fputs("\r\033[K", stderr);
		fflush(stderr);
		bar.shown = 0;
	}
}

void session_begin(dps_interp *in, int escape_status)
{
	escape_exit = escape_status;
	struct sigaction sa;
	memset(&sa, 0, sizeof sa);
	sigemptyset(&sa.sa_mask);
	sa.sa_handler = on_interrupt;
	sigaction(SIGINT, &sa, NULL);
	sa.sa_handler = on_hangup;
	sigaction(SIGHUP, &sa, NULL);
	sigaction(SIGTERM, &sa, NULL);
	const char *term = getenv("TERM");
	bar.enabled = isatty(STDERR_FILENO) && !(term && strcmp(term, "dumb") == 0);
	in->progress = progress;
	in->progress_ud = NULL;
}

void session_end(dps_interp *in)
{
	(void)in;
	session_progress_clear();
}
