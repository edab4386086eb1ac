/* plot_state.c: what the plot commands keep for a session (plot_state.h):
 * the defaults `set` gives plot's options and the last plot, for replot,
 * both as the values the calls were given (references held), so that a
 * later call is bound and checked exactly as if they were typed there. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lang/eval.h"
#include "ui/image.h"
#include "ui/plot_opts.h"
#include "ui/plot_state.h"
#include "ui/plot_table.h"

/* The options `set` may give a default: plot's, but for the files and
 * the reference lines (which belong to one figure). */
static const char *const settable[] = {
	"title", "xlabel", "ylabel", "xrange", "yrange", "aspect", "width", "height", "xlog", "ylog"
};
#define NSETTABLE (sizeof settable / sizeof settable[0])

typedef struct {
	const char *name;   /* a parameter's name (static storage) */
	value v;            /* a reference */
} named_value;

typedef struct plot_state {
	named_value defaults[NSETTABLE];   /* in settable's order; v V_NONE when unset */
	char shown[NSETTABLE][24];          /* "set width" as show lists it */
	int have_last;
	value *last_extra;                  /* the last plot's positional values */
	size_t nlast_extra;
	named_value last_opt[DPS_MAX_PARAMS];
	size_t nlast_opt;
	char *fig_dir, *fig_name;           /* --figures: every plot also as images */
	unsigned fig_n;
} plot_state;

static void last_clear(plot_state *s)
{
	for (size_t i = 0; i < s->nlast_extra; i++)
		value_unref(s->last_extra[i]);
	free(s->last_extra);
	s->last_extra = NULL;
	s->nlast_extra = 0;
	for (size_t i = 0; i < s->nlast_opt; i++)
		value_unref(s->last_opt[i].v);
	s->nlast_opt = 0;
	s->have_last = 0;
}

static void state_free(void *ui)
{
	plot_state *s = ui;
	if (!s)
		return;
	for (size_t i = 0; i < NSETTABLE; i++)
		value_unref(s->defaults[i].v);
	last_clear(s);
	free(s->fig_dir);
	free(s->fig_name);
	free(s);
}

/* The i-th default set, for show: 1 and its name and value, 0 past the end. */
static int state_setting(const void *ui, size_t i, const char **name, value *v)
{
	const plot_state *s = ui;
	for (size_t k = 0; s && k < NSETTABLE; k++) {
		if (s->defaults[k].v.kind == V_NONE)
			continue;
		if (i-- == 0) {
			*name = s->shown[k];
			*v = s->defaults[k].v;
			return 1;
		}
	}
	return 0;
}

/* The session's state, made on first use; NULL on no memory. */
static plot_state *state_new(dps_interp *in)
{
	if (in->ui)
		return in->ui;
	plot_state *s = calloc(1, sizeof *s);
	if (!s)
		return NULL;
	for (size_t k = 0; k < NSETTABLE; k++) {
		s->defaults[k] = (named_value){settable[k], VNONE};
		snprintf(s->shown[k], sizeof s->shown[k], "set %s", settable[k]);
	}
	in->ui = s;
	in->ui_free = state_free;
	in->ui_setting = state_setting;
	return s;
}

/* The same, or NULL after c's error. */
static plot_state *state_of(dps_call *c)
{
	plot_state *s = state_new(c->in);
	if (!s)
		call_error(c, -1, "out of memory");
	return s;
}

int plot_state_figures(dps_interp *in, const char *dir, const char *name)
{
	plot_state *s = state_new(in);
	if (!s)
		return -1;
	free(s->fig_dir);
	free(s->fig_name);
	s->fig_dir = strdup(dir);
	s->fig_name = strdup(name);
	s->fig_n = 0;
	return s->fig_dir && s->fig_name ? 0 : -1;
}

int plot_state_figure(dps_call *c, const dps_plot *p)
{
	plot_state *s = c->in->ui;
	if (!s || !s->fig_dir)
		return 0;
	s->fig_n++;
	/* the images, and the gnuplot script they are drawn from (to redraw
	 * at another size: make readme-figures) */
	static const char *const kinds[3] = {"png", "svg", "gp"};
	for (int k = 0; k < 3; k++) {
		char path[4096], why[512];
		if (snprintf(path, sizeof path, "%s/%s-%u.%s", s->fig_dir, s->fig_name, s->fig_n, kinds[k])
		    >= (int)sizeof path)
			return call_error(c, -1, "--figures: the directory's name is too long");
		if (k == 2 && dps_plot_write_gnuplot(p, path))
			return call_error(c, -1, "--figures: cannot write '%s': %s", path, strerror(errno));
		if (k < 2 && dps_plot_write_image(p, path, why, sizeof why))
			return call_error(c, -1, "--figures: cannot write '%s': %s", path, why);
	}
	return 0;
}

static long param_of(const dps_call *c, const char *name)
{
	for (int k = 0; k < c->b->nparams; k++)
		if (strcmp(c->b->params[k].name, name) == 0)
			return k;
	return -1;
}

/* Option NAME of c, when c was not given it, takes v (a new reference),
 * located at the call. */
static void fill(dps_call *c, const char *name, value v)
{
	long k = param_of(c, name);
	if (k < 0 || c->given[k] || v.kind == V_NONE)
		return;
	value_unref(c->arg[k]);   /* a default of the table's, as "0" */
	c->arg[k] = value_ref(v);
	c->arg_loc[k] = c->loc;
	c->given[k] = 1;
}

void plot_state_defaults(dps_call *c)
{
	const plot_state *s = c->in->ui;
	for (size_t k = 0; s && k < NSETTABLE; k++)
		fill(c, s->defaults[k].name, s->defaults[k].v);
}

int plot_state_remember(dps_call *c, const int *given)
{
	plot_state *s = state_of(c);
	if (!s)
		return -1;
	value *extra = malloc((c->nextra ? c->nextra : 1) * sizeof *extra);
	if (!extra)
		return call_error(c, -1, "out of memory");
	/* the new references first: a replot's values are the old ones */
	named_value opt[DPS_MAX_PARAMS];
	size_t nopt = 0;
	for (size_t i = 0; i < c->nextra; i++)
		extra[i] = value_ref(c->extra[i]);
	/* the files are written once: replot shows the figure again */
	for (int k = 0; k < c->b->nparams; k++)
		if (given[k] && k != PLOT_EXPORT && k != PLOT_SAVE)
			opt[nopt++] = (named_value){c->b->params[k].name, value_ref(c->arg[k])};
	last_clear(s);
	s->last_extra = extra;
	s->nlast_extra = c->nextra;
	memcpy(s->last_opt, opt, nopt * sizeof *opt);
	s->nlast_opt = nopt;
	s->have_last = 1;
	return 0;
}

int cmd_set(dps_call *c, value *out)
{
	*out = VNONE;
	plot_opts o;
	if (plot_opts_read(c, &o))   /* checked as plot checks them, and now */
		return -1;
	plot_opts_free(&o);
	plot_state *s = state_of(c);
	if (!s)
		return -1;
	int any = 0;
	for (size_t k = 0; k < NSETTABLE; k++) {
		long j = param_of(c, settable[k]);
		if (j < 0 || !c->given[j])
			continue;
		value_unref(s->defaults[k].v);
		s->defaults[k].v = value_ref(c->arg[j]);
		any = 1;
	}
	if (!any)
		return call_error(c, -1, "set needs an option, as set width=100 (show lists those set)");
	return 0;
}

int cmd_unset(dps_call *c, value *out)
{
	*out = VNONE;
	plot_state *s = c->in->ui;
	if (c->nextra == 0) {   /* every default */
		for (size_t k = 0; s && k < NSETTABLE; k++) {
			value_unref(s->defaults[k].v);
			s->defaults[k].v = VNONE;
		}
		return 0;
	}
	for (size_t i = 0; i < c->nextra; i++) {
		value v = c->extra[i];
		size_t k = 0;
		while (v.kind == V_STR && k < NSETTABLE && strcmp(settable[k], as_str(v)->s) != 0)
			k++;
		if (v.kind != V_STR || k == NSETTABLE)
			return dps_fail(c->in, c->extra_loc[i], "unset: not a plot option `set` gives (title, xlabel, "
			                "ylabel, xrange, yrange, aspect, width, height, xlog, ylog, as strings)");
		if (s) {
			value_unref(s->defaults[k].v);
			s->defaults[k].v = VNONE;
		}
	}
	return 0;
}

int cmd_replot(dps_call *c, value *out)
{
	const plot_state *s = c->in->ui;
	if (!s || !s->have_last)
		return call_error(c, -1, "no plot yet to draw again");
	/* the last plot's series first, then the ones given here; its options
	 * where these do not give them */
	size_t n = s->nlast_extra + c->nextra;
	value *extra = malloc((n ? n : 1) * sizeof *extra);
	dps_loc *loc = malloc((n ? n : 1) * sizeof *loc);
	const char **names = calloc(n ? n : 1, sizeof *names);
	if (!extra || !loc || !names) {
		free(extra);
		free(loc);
		free(names);
		return call_error(c, -1, "out of memory");
	}
	for (size_t i = 0; i < n; i++) {
		int old = i < s->nlast_extra;
		extra[i] = old ? s->last_extra[i] : c->extra[i - s->nlast_extra];
		loc[i] = old ? c->loc : c->extra_loc[i - s->nlast_extra];
	}
	for (size_t i = 0; i < s->nlast_opt; i++)
		fill(c, s->last_opt[i].name, s->last_opt[i].v);
	dps_call again = *c;
	again.extra = extra, again.extra_loc = loc, again.extra_name = names, again.nextra = n;
	int rc = cmd_plot(&again, out);
	free(extra);
	free(loc);
	free(names);
	return rc;
}
