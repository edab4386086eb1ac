/* progress.c: the progress bar (progress.h).  The core reports work done
 * of a total (orbits, points, NNM steps; a Poincare section crossing by
 * crossing, so the bar moves within a long orbit); one run of reports is
 * one bar, begun at the first report and ended when done reaches total,
 * when the counts start again, or by progress_clear (the end of a
 * statement in the REPL, of a script in batch). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <time.h>
#include <unistd.h>

#include "lang/diag.h"
#include "ui/progress.h"

#define REDRAW_SECONDS 0.1   /* at most 10 redraws a second */
#define BAR_MAX 40           /* cells of the bar itself */

static struct {
	int enabled;
	int shown;              /* on the line now */
	int running;            /* a run of reports has begun */
	size_t last_done, total;
	double start, drawn;    /* when the run began, when last drawn */
} bar;

static double now_seconds(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* "12 s" or "3:05" (minutes) or "1:02:03" (hours). */
static void format_duration(char *buf, size_t size, double s)
{
	long t = s < 0 ? 0 : s > 359999 ? 359999 : (long)(s + 0.5);
	if (t < 60)
		snprintf(buf, size, "%ld s", t);
	else if (t < 3600)
		snprintf(buf, size, "%ld:%02ld", t / 60, t % 60);
	else
		snprintf(buf, size, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
}

static void draw(size_t done, size_t total, double now)
{
	struct winsize ws;
	int cols = ioctl(STDERR_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0 ? ws.ws_col : 80;
	char text[128], took[24], left[24];
	int n = snprintf(text, sizeof text, " %zu/%zu", done, total);
	double elapsed = now - bar.start;
	if (elapsed >= 1 && n > 0) {
		format_duration(took, sizeof took, elapsed);
		n += snprintf(text + n, sizeof text - (size_t)n, "  %s", took);
		if (done > 0) {
			format_duration(left, sizeof left, elapsed * (double)(total - done) / (double)done);
			n += snprintf(text + n, sizeof text - (size_t)n, ", ~%s left", left);
		}
	}
	/* the bar takes what the numbers leave of the line, never the last
	 * column (a terminal would wrap there) */
	int width = cols - 3 - (n > 0 ? n : 0);
	if (width > BAR_MAX)
		width = BAR_MAX;
	fputc('\r', stderr);
	if (width >= 5) {
		int filled = (int)((double)width * (double)done / (double)total);
		fputc('[', stderr);
		for (int i = 0; i < width; i++)
			fputc(i < filled ? '#' : '.', stderr);
		fputc(']', stderr);
	}
	fprintf(stderr, "%.*s\033[K", cols - 1, text + (width >= 5 ? 0 : 1));
	fflush(stderr);
	bar.shown = 1;
	bar.drawn = now;
}

/* The callback the core calls (through in->progress). */
static void report(void *ud, size_t done, size_t total)
{
	(void)ud;
	if (!bar.enabled || total == 0)
		return;
	double now = now_seconds();
	if (!bar.running || total != bar.total || done < bar.last_done) {
		bar.running = 1;
		bar.start = now;
		bar.drawn = -1;
	}
	bar.total = total;
	bar.last_done = done;
	if (done >= total) {   /* finished: nothing to leave on the line */
		progress_clear();
		return;
	}
	if (bar.drawn >= 0 && now - bar.drawn < REDRAW_SECONDS)
		return;
	draw(done, total, now);
}

/* Before a diagnostic: the line is made clean, the run goes on. */
static void erase(void)
{
	if (bar.shown) {
		fputs("\r\033[K", stderr);
		fflush(stderr);
	}
	bar.shown = 0;
}

void progress_clear(void)
{
	erase();
	bar.running = 0;
}

void progress_begin(dps_interp *in)
{
	const char *term = getenv("TERM");
	bar.enabled = isatty(STDERR_FILENO) && !(term && strcmp(term, "dumb") == 0);
	in->progress = report;
	in->progress_ud = NULL;
	dps_diag_before = erase;
}
