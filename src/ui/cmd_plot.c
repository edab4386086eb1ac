/* cmd_plot.c: `plot S1, S2, ...`: series, lists of series and one heatmap
 * drawn together (viewer, text or nothing, per --plot), and also written
 * as a gnuplot script or TSV when asked. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lang/eval.h"
#include "ui/geometry.h"
#include "ui/image.h"
#include "ui/pieces.h"
#include "ui/plot_opts.h"
#include "ui/plot_state.h"
#include "ui/plot_table.h"
#include "ui/show.h"

/* Add v, a series or a list of them (nested), to s[*n]. */
static int add_series(dps_call *c, size_t at, value v, dps_series **s, size_t *n, size_t *cap)
{
	if (v.kind == V_LIST) {
		for (size_t i = 0; i < as_list(v)->n; i++)
			if (add_series(c, at, as_list(v)->v[i], s, n, cap))
				return -1;
		return 0;
	}
	dps_series one;
	if (piece_series(v, &one))
		return dps_fail(c->in, c->extra_loc[at], "plot: %s is not a series (use series(x, y) or rods(phi, psi))",
		                value_kind_article(v));
	if (*n == *cap) {
		size_t nc = *cap ? 2 * *cap : 8;
		dps_series *ns = realloc(*s, nc * sizeof *ns);
		if (!ns)
			return call_error(c, -1, "out of memory");
		*s = ns;
		*cap = nc;
	}
	(*s)[(*n)++] = one;
	return 0;
}

/* Write p to the file option k names, when given. */
static int write_file(dps_call *c, const dps_plot *p, int k, int (*write)(const dps_plot *, const char *))
{
	if (!c->given[k] || write(p, call_str(c, k)) == 0)
		return 0;
	return call_error(c, k, "cannot write '%s': %s", call_str(c, k), strerror(errno));
}

/* export=: an image (.png, .svg, .pdf, drawn by gnuplot) or, any other
 * name, the gnuplot script itself. */
static int write_export(dps_call *c, const dps_plot *p)
{
	const char *misnamed = c->given[PLOT_EXPORT] ? dps_image_misnamed(call_str(c, PLOT_EXPORT)) : NULL;
	if (misnamed)
		return call_error(c, PLOT_EXPORT, "cannot write '%s': %s", call_str(c, PLOT_EXPORT), misnamed);
	if (!c->given[PLOT_EXPORT] || !dps_image_terminal(call_str(c, PLOT_EXPORT)))
		return write_file(c, p, PLOT_EXPORT, dps_plot_write_gnuplot);
	char why[512];
	if (dps_plot_write_image(p, call_str(c, PLOT_EXPORT), why, sizeof why) == 0)
		return 0;
	return call_error(c, PLOT_EXPORT, "cannot write '%s': %s", call_str(c, PLOT_EXPORT), why);
}

/* One log axis (k the option, PLOT_XLOG or PLOT_YLOG): a heatmap's grid,
 * a fixed range and reference lines above 0, and the points at or below 0
 * counted (they are left out: a warning), none left an error. */
static int log_axis_check(dps_call *c, const dps_plot *p, int k)
{
	int is_x = k == PLOT_XLOG;
	const char *axis = is_x ? "x" : "y", *opt = is_x ? "xlog=1" : "ylog=1";
	if (p->kind == DPS_PLOT_HEATMAP && p->heatmap && !((is_x ? p->heatmap->x0 : p->heatmap->y0) > 0))
		return call_error(c, k, "%s needs the heatmap's %s values above 0 (they start at %g)", opt, axis,
		                  is_x ? p->heatmap->x0 : p->heatmap->y0);
	double lo = is_x ? p->xmin : p->ymin, hi = is_x ? p->xmax : p->ymax;
	if ((!isnan(lo) && !(lo > 0)) || (!isnan(hi) && !(hi > 0)))
		return call_error(c, is_x ? PLOT_XRANGE : PLOT_YRANGE, "%srange must be above 0 with %s (it is [%g, %g])",
		                  axis, opt, lo, hi);
	size_t nl = is_x ? p->nvlines : p->nhlines;
	const double *l = is_x ? p->vlines : p->hlines;
	for (size_t i = 0; i < nl; i++)
		if (!(l[i] > 0))
			return call_error(c, is_x ? PLOT_VLINE : PLOT_HLINE, "%s: a line at %g cannot be drawn with %s",
			                  is_x ? "vline" : "hline", l[i], opt);
	size_t out = 0, in = 0;
	for (size_t j = 0; j < p->nseries; j++) {
		const dps_series *s = &p->series[j];
		for (size_t i = 0; i < s->n; i++) {
			double v = is_x ? series_x(s, i) : series_y(s, i);
			out += isfinite(v) && !(v > 0);
			in += v > 0 && isfinite(v);
		}
	}
	if (in == 0 && p->kind != DPS_PLOT_HEATMAP)
		return call_error(c, k, "%s: no point has %s above 0", opt, axis);
	if (out)
		return call_warn(c, k, "%s leaves out %zu point%s with %s <= 0", opt, out, out == 1 ? "" : "s", axis);
	return 0;
}

/* Points whose x or y is nan or infinite are not drawn (a line has a gap
 * there): counted and warned of, as a log axis warns of those at or below
 * 0 (tester 7: they were left out silently). */
static int finite_check(dps_call *c, const dps_plot *p)
{
	size_t out = 0;
	for (size_t j = 0; j < p->nseries; j++)
		for (size_t i = 0; i < p->series[j].n; i++)
			out += !isfinite(series_x(&p->series[j], i)) || !isfinite(series_y(&p->series[j], i));
	if (out)
		return call_warn(c, -1, "%zu point%s with x or y nan or infinite %s not drawn", out, out == 1 ? "" : "s",
		                 out == 1 ? "is" : "are");
	return 0;
}

int cmd_plot(dps_call *c, value *out)
{
	(void)out;
	int given[DPS_MAX_PARAMS];   /* as typed, for replot; the defaults (set) then fill in */
	memcpy(given, c->given, (size_t)c->b->nparams * sizeof *given);
	plot_state_defaults(c);
	plot_opts o;
	if (plot_opts_read(c, &o))
		return -1;
	dps_series *s = NULL;
	size_t n = 0, cap = 0;
	const dps_heatmap *hm = NULL;
	int rc = -1;
	/* positional: series, lists of series, a heatmap, or a pair of lists x, y */
	for (size_t i = 0; i < c->nextra; i++) {
		value v = c->extra[i];
		const dps_heatmap *h = piece_heatmap(v);
		if (h) {
			if (hm) {
				dps_fail(c->in, c->extra_loc[i], "plot: only one heatmap per plot");
				goto done;
			}
			hm = h;
			continue;
		}
		if (v.kind == V_LIST && (as_list(v)->n == 0 || as_list(v)->v[0].kind == V_NUM)) {
			dps_fail(c->in, c->extra_loc[i], "plot: a list of numbers is not a series: use series(x, y)");
			goto done;
		}
		if (add_series(c, i, v, &s, &n, &cap))
			goto done;
	}
	if (!n && !hm) {
		call_error(c, -1, "nothing to plot: give series(x, y), rods(phi, psi) or heatmap(t, ...)");
		goto done;
	}
	dps_plot p;
	dps_plot_init(&p);
	p.series = s;
	p.nseries = n;
	if (hm) {
		p.kind = DPS_PLOT_HEATMAP;
		p.heatmap = hm;
	}
	plot_opts_apply(&p, &o);
	if ((p.xlog && log_axis_check(c, &p, PLOT_XLOG)) || (p.ylog && log_axis_check(c, &p, PLOT_YLOG))
	    || finite_check(c, &p))
		goto done;
	if (write_export(c, &p) || write_file(c, &p, PLOT_SAVE, dps_plot_write_tsv) || plot_state_figure(c, &p))
		goto done;
	rc = plot_show(c, &p, o.width, o.height);
	if (rc == 0 && !c->in->err.interrupted)
		rc = plot_state_remember(c, given);
done:
	free(s);
	plot_opts_free(&o);
	return rc;
}
