/* show.c: a plot shown as --plot says (show.h). */
#include <langinfo.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include "lang/eval.h"
#include "ui/show.h"
#include "ui/viewer.h"

static int utf8_locale(void)
{
	const char *cs = nl_langinfo(CODESET);
	return cs && strcmp(cs, "UTF-8") == 0;
}

/* The text size: set sizes, else the terminal's, else COLUMNS/LINES, else 80x24. */
static void text_size(int fd, double w_opt, double h_opt, int *w, int *h)
{
	long cols = 0, rows = 0;
	struct winsize ws;
	if (isatty(fd) && ioctl(fd, TIOCGWINSZ, &ws) == 0) {
		cols = ws.ws_col;
		rows = ws.ws_row > 3 ? ws.ws_row - 2 : ws.ws_row;   /* leave room for the prompt */
	} else {
		const char *c = getenv("COLUMNS"), *l = getenv("LINES");
		cols = c ? strtol(c, NULL, 10) : 0;
		rows = l ? strtol(l, NULL, 10) : 0;
		/* set, but under the least size width= and height= take: that
		 * least (COLUMNS=3 drew a broken frame; tester 6) */
		if (cols > 0 && cols < DPS_TEXT_MIN_WIDTH)
			cols = DPS_TEXT_MIN_WIDTH;
		if (rows > 0 && rows < DPS_TEXT_MIN_HEIGHT)
			rows = DPS_TEXT_MIN_HEIGHT;
	}
	if (w_opt > 0)   /* set, and checked by plot_opts_read */
		cols = (long)w_opt;
	if (h_opt > 0)
		rows = (long)h_opt;
	dps_text_size(cols, rows, w, h);
}

/* The most work drawing p at w x h takes, in the units of the fuzz cap
 * (eval.h): one per 100 cells, and per point or line one plus one per 100
 * pixels its segment may cross; a heatmap's contours walk its grid once
 * per level. */
static double draw_work(const dps_plot *p, int w, int h)
{
	double pixels = 2.0 * w + 4.0 * h, points = (double)(p->nhlines + p->nvlines), cells = (double)w * h;
	for (size_t k = 0; k < p->nseries; k++)
		points += (double)p->series[k].n;
	const dps_heatmap *hm = p->kind == DPS_PLOT_HEATMAP ? p->heatmap : NULL;
	if (hm)
		cells += (double)hm->nx * (double)hm->ny * (double)(hm->nlevels + 1);
	return cells / 100 + points * (1 + pixels / 100);
}

int plot_interrupted(dps_call *c)
{
	call_error(c, -1, "interrupted");
	c->in->err.interrupted = 1;
	return -1;
}

dps_plot_mode plot_mode(const dps_interp *in)
{
	if (in->plot_mode != PLOT_AUTO)
		return in->plot_mode;
	return !in->tsv && isatty(STDOUT_FILENO) && isatty(STDIN_FILENO) ? PLOT_TUI : PLOT_TEXT;
}

int plot_ascii(dps_call *c, int *ascii)
{
	value v;
	*ascii = 0;
	if (dps_get_var(c->in, "ascii", &v))
		return 0;
	if (v.kind != V_NUM || (v.num != 0 && v.num != 1)) {
		char buf[64] = "";
		if (v.kind == V_NUM)
			format_number(buf, sizeof buf, v.num);
		return call_error(c, -1, "ascii must be 0 or 1 (it is %s)", v.kind == V_NUM ? buf : value_kind_article(v));
	}
	*ascii = v.num == 1;
	return 0;
}

int plot_show(dps_call *c, const dps_plot *p, double w_opt, double h_opt)
{
	dps_interp *in = c->in;
	dps_plot_mode mode = plot_mode(in);
	int ascii;
	if (plot_ascii(c, &ascii))   /* a bad setting is an error with --plot=none too */
		return -1;
	if (mode == PLOT_NONE)
		return 0;
	FILE *f = in->tsv ? in->text : in->out;
	dps_render_opts o;
	dps_render_opts_init(&o);
	text_size(fileno(f), w_opt, h_opt, &o.width, &o.height);
	if (dps_charge(in, c->loc, draw_work(p, o.width, o.height)))
		return -1;
	if (mode == PLOT_TUI) {
		dps_view_opts vo = {"dps-plot", &dps_interrupt_flag, ascii};
		fflush(stdout);
		dps_view_status st = dps_view_plot(p, &vo);
		/* Ctrl-C in the viewer raised the interrupt flag (viewer.h): the
		 * statement and the script stop, as after Ctrl-C anywhere else */
		if (st == DPS_VIEW_OK || st == DPS_VIEW_INTERRUPTED)
			return 0;
		if (st == DPS_VIEW_ENOMEM)
			return call_error(c, -1, "out of memory");
	}
	o.utf8 = utf8_locale() && !ascii;
	o.colour = dps_colour_default(isatty(fileno(f)), getenv("TERM"), getenv("NO_COLOR"));
	o.interrupt = &dps_interrupt_flag;
	int rc = dps_plot_print(p, &o, f);
	if (rc == DPS_PLOT_INTERRUPTED)
		return plot_interrupted(c);
	if (rc)
		return call_error(c, -1, "cannot draw the plot (out of memory or a write error)");
	fflush(f);
	return 0;
}

