/* viewer_demo.c: opens the viewer on a built-in plot (the test driver
 * runs it inside tmux): `plot`, `heatmap`, or `anim` (the pendulum moving).
 * Afterwards it prints how the viewer ended (and whether its interrupt flag
 * was raised: Ctrl-C) and whether the terminal is back in cooked mode, then waits for a line so the pane stays readable. */
#if !defined _XOPEN_SOURCE || _XOPEN_SOURCE < 700
#undef _XOPEN_SOURCE
#define _XOPEN_SOURCE 700
#endif
#include <fcntl.h>
#include <locale.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <termios.h>
#include <unistd.h>

#include "plot_fixtures.h"
#include "ui/viewer.h"

static volatile sig_atomic_t interrupted;

static void on_signal(int sig)
{
	(void)sig;
	interrupted = 1;
}

/* A two-mode motion of the rods, mu = 1, lambda = 4/3 (Eq. 19). */
static int rods_frame(void *ud, size_t k, dps_plot *frame)
{
	static double x[3], y[3];
	static dps_series s[2];
	(void)ud;
	double t = 0.1 * (double)k;
	double phi = 0.5 * cos(0.80178 * t) + 0.2 * cos(2.1213 * t);
	double psi = 0.75 * cos(0.80178 * t) - 0.3 * cos(2.1213 * t);
	dps_rods_points(phi, psi, 4.0 / 3, x, y);
	dps_series rod = {x, y, 3, 0, "rods", DPS_STYLE_LINES, DPS_COLOUR_DEFAULT, 0};
	dps_series joints = {x, y, 3, 0, NULL, DPS_STYLE_POINTS, DPS_COLOUR_DEFAULT, 0};
	s[0] = rod, s[1] = joints;
	dps_rods_frame(frame, 4.0 / 3);
	frame->title = "pendulum";
	frame->series = s, frame->nseries = 2;
	return 0;
}

static const char *status_name(dps_view_status st)
{
	switch (st) {
	case DPS_VIEW_OK: return "ok";
	case DPS_VIEW_INTERRUPTED: return "interrupted";
	case DPS_VIEW_NOTERM: return "noterm";
	case DPS_VIEW_ENOMEM: return "enomem";
	}
	return "?";
}

int main(int argc, char **argv)
{
	setlocale(LC_CTYPE, "");
	/* the program's own handlers come first, as viewer.h asks */
	struct sigaction sa;
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_signal;
	sigemptyset(&sa.sa_mask);
	sigaction(SIGINT, &sa, NULL);
	sigaction(SIGTERM, &sa, NULL);
	/* so that when the terminal goes away only getch()'s ERR can end the
	 * viewer: the test checks it ends instead of spinning */
	signal(SIGHUP, SIG_IGN);

	const char *what = argc > 1 ? argv[1] : "plot";
	dps_view_opts o = {"dps-plot", &interrupted, 0};
	dps_view_status st;
	if (strcmp(what, "anim") == 0)
		st = dps_view_animate(rods_frame, NULL, 400, 10, &o);
	else if (strcmp(what, "heatmap") == 0)
		st = dps_view_plot(plot_fixture(FIX_ENERGY_MAP), &o);
	else
		st = dps_view_plot(plot_fixture(FIX_TIME_HISTORY), &o);
	printf("viewer: %s%s\n", status_name(st), interrupted ? ", interrupt raised" : "");
	int fd = open("/dev/tty", O_RDONLY);
	struct termios tio;
	if (fd >= 0 && tcgetattr(fd, &tio) == 0)
		printf("tty: %s\n", (tio.c_lflag & (ICANON | ECHO)) == (ICANON | ECHO) ? "sane" : "raw");
	else
		printf("tty: none\n");
	fflush(stdout);
	if (isatty(STDIN_FILENO)) {
		char line[64];
		if (!fgets(line, sizeof line, stdin))
			line[0] = 0;
	}
	return st == DPS_VIEW_OK || st == DPS_VIEW_INTERRUPTED ? 0 : 1;
}
