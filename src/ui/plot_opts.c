/* plot_opts.c: the options plot and animate share (plot_opts.h).  The
 * two tables order them differently (the order their messages list them
 * in), so they are found here by name. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lang/eval.h"
#include "ui/plot_opts.h"

/* The index of c's option NAME when it was given, else -1. */
static int given(const dps_call *c, const char *name)
{
	for (int k = 0; k < c->b->nparams; k++)
		if (strcmp(c->b->params[k].name, name) == 0)
			return c->given[k] ? k : -1;
	return -1;
}

static const char *given_str(const dps_call *c, const char *name)
{
	int k = given(c, name);
	return k < 0 ? NULL : call_str(c, k);
}

static void given_range(const dps_call *c, const char *name, double r[2])
{
	int k = given(c, name);
	r[0] = r[1] = NAN;
	if (k >= 0)
		call_range(c, k, r);
}

int plot_opt_whole(dps_call *c, int k, double lo, double hi)
{
	if (!c->given[k])
		return 0;
	double x = call_num(c, k);
	if (x >= lo && x <= hi && x == floor(x))
		return 0;
	const char *name = c->b->params[k].name;
	if (isinf(hi))
		return call_error(c, k, "%s must be a whole number, at least %g (it is %g)", name, lo, x);
	return call_error(c, k, "%s must be a whole number from %g to %g (it is %g)", name, lo, hi, x);
}

/* The size of a text plot, when given. */
static int size_opt(dps_call *c, const char *name, double lo, double *out)
{
	int k = given(c, name);
	if (k < 0)
		return 0;
	if (plot_opt_whole(c, k, lo, DPS_TEXT_MAX))
		return -1;
	*out = call_num(c, k);
	return 0;
}

/* Reference lines at finite values (hline=0, vline=[1, 2]), when given. */
static int lines_opt(dps_call *c, const char *name, double **out, size_t *n)
{
	int k = given(c, name);
	if (k < 0)
		return 0;
	const dps_list *l = call_list(c, k);   /* a number is a list of one (P_NUMLIST) */
	for (size_t i = 0; i < l->n; i++)
		if (!isfinite(l->v[i].num))
			return call_error(c, k, "%s: element %zu is %g, not a finite number", name, i + 1, l->v[i].num);
	*out = malloc((l->n ? l->n : 1) * sizeof **out);
	if (!*out)
		return call_error(c, -1, "out of memory");
	for (size_t i = 0; i < l->n; i++)
		(*out)[i] = l->v[i].num;
	*n = l->n;
	return 0;
}

/* A switch (xlog=1), when given: 0 or 1. */
static int flag_opt(dps_call *c, const char *name, int *out)
{
	int k = given(c, name);
	if (k < 0)
		return 0;
	double x = call_num(c, k);
	if (x != 0 && x != 1)
		return call_error(c, k, "%s must be 0 or 1 (it is %g)", name, x);
	*out = x == 1;
	return 0;
}

int plot_opts_read(dps_call *c, plot_opts *o)
{
	memset(o, 0, sizeof *o);
	o->title = given_str(c, "title");
	o->xlabel = given_str(c, "xlabel");
	o->ylabel = given_str(c, "ylabel");
	given_range(c, "xrange", o->xr);
	given_range(c, "yrange", o->yr);
	if (size_opt(c, "width", DPS_TEXT_MIN_WIDTH, &o->width) || size_opt(c, "height", DPS_TEXT_MIN_HEIGHT, &o->height))
		return -1;
	int k = given(c, "aspect");
	if (k >= 0) {
		o->aspect = call_num(c, k);
		/* beyond these the other axis would be shown a million times too long */
		if (!(o->aspect == 0 || (o->aspect >= 1e-6 && o->aspect <= 1e6)))
			return call_error(c, k, "aspect must be 0 (fill the area) or from 1e-6 to 1e6 "
			                  "(1 = equal scales; it is %g)", o->aspect);
	}
	if (flag_opt(c, "xlog", &o->xlog) || flag_opt(c, "ylog", &o->ylog))
		return -1;
	if (lines_opt(c, "hline", &o->hl, &o->nhl))
		return -1;
	if (lines_opt(c, "vline", &o->vl, &o->nvl)) {
		plot_opts_free(o);
		return -1;
	}
	return 0;
}

void plot_opts_free(plot_opts *o)
{
	free(o->hl);
	free(o->vl);
	o->hl = o->vl = NULL;
}

void plot_opts_apply(dps_plot *p, const plot_opts *o)
{
	p->title = o->title;
	p->xlabel = o->xlabel;
	p->ylabel = o->ylabel;
	if (!isnan(o->xr[0])) {
		p->xmin = o->xr[0];
		p->xmax = o->xr[1];
	}
	if (!isnan(o->yr[0])) {
		p->ymin = o->yr[0];
		p->ymax = o->yr[1];
	}
	if (o->aspect > 0)
		p->aspect = o->aspect;
	p->xlog = o->xlog, p->ylog = o->ylog;
	p->hlines = o->hl;
	p->nhlines = o->nhl;
	p->vlines = o->vl;
	p->nvlines = o->nvl;
}
