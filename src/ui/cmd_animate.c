/* cmd_animate.c: `animate` plays a simulate table (the pendulum moving,
 * its rods as Fig. 1a draws them) or a list of Poincare sections (the map
 * as E rises: the paper's Animations 1-2), in the viewer or as a few text
 * frames. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "lang/cmd_shared.h"
#include "lang/eval.h"
#include "ui/plot_opts.h"
#include "ui/plot_state.h"
#include "ui/plot_table.h"
#include "ui/show.h"
#include "ui/viewer.h"

typedef struct {
	dps_call *c;
	const dps_table *sim;        /* a simulate table: the pendulum */
	const dps_list *sections;    /* or a list of poincare tables */
	size_t step;                 /* rows of sim per frame */
	double lambda;
	plot_opts o;
	/* the frame being shown */
	double rx[3], ry[3];
	dps_series *s;
	size_t ns, cap;
	char title[160];
} anim;

/* The pendulum at row k * step, in a frame that holds every position of
 * the rods unless xrange=, yrange= or aspect= say otherwise. */
static int frame_pendulum(anim *a, size_t k, dps_plot *p)
{
	const dps_table *t = a->sim;
	size_t row = k * a->step;
	long jt = dps_table_col(t, "t"), jp = dps_table_col(t, "phi"), js = dps_table_col(t, "psi");
	dps_rods_points(dps_table_get(t, row, (size_t)jp), dps_table_get(t, row, (size_t)js), a->lambda, a->rx, a->ry);
	a->s[0] = (dps_series){a->rx, a->ry, 3, 0, NULL, DPS_STYLE_LINES, DPS_COLOUR_DEFAULT, 0};
	dps_rods_frame(p, a->lambda);
	plot_opts_apply(p, &a->o);
	snprintf(a->title, sizeof a->title, "%s%st = %.2f", a->o.title ? a->o.title : "", a->o.title ? "   " : "",
	         jt >= 0 ? dps_table_get(t, row, (size_t)jt) : (double)row);
	p->title = a->title;
	p->series = a->s;
	p->nseries = 1;
	return 0;
}

/* A section's orbits as series: columns orbit, psi, dpsi (and E for the title). */
static int frame_section(anim *a, size_t k, dps_plot *p)
{
	const dps_table *t = as_table(a->sections->v[k]);
	long jo = dps_table_col(t, "orbit"), jx = dps_table_col(t, "psi"), jy = dps_table_col(t, "dpsi");
	long je = dps_table_col(t, "E");
	a->ns = 0;
	/* rows of one orbit are consecutive in a poincare table */
	for (size_t i = 0; i < t->nrows;) {
		size_t j = i;
		while (j < t->nrows && dps_table_get(t, j, (size_t)jo) == dps_table_get(t, i, (size_t)jo))
			j++;
		if (a->ns == a->cap) {
			size_t nc = a->cap ? 2 * a->cap : 16;
			dps_series *ns = realloc(a->s, nc * sizeof *ns);
			if (!ns)
				return -1;
			a->s = ns;
			a->cap = nc;
		}
		a->s[a->ns++] = (dps_series){t->data + i * t->ncols + jx, t->data + i * t->ncols + jy, j - i, t->ncols,
		                             NULL, DPS_STYLE_DOTS, DPS_COLOUR_DEFAULT, 0};
		i = j;
	}
	plot_opts_apply(p, &a->o);
	snprintf(a->title, sizeof a->title, "%s%sE = %.4g", a->o.title ? a->o.title : "", a->o.title ? "   " : "",
	         je >= 0 && t->nrows ? dps_table_get(t, 0, (size_t)je) : (double)k);
	p->title = a->title;
	p->xlabel = a->o.xlabel ? a->o.xlabel : "psi";
	p->ylabel = a->o.ylabel ? a->o.ylabel : "dpsi";
	p->series = a->s;
	p->nseries = a->ns;
	return 0;
}

static int anim_frame(void *ud, size_t k, dps_plot *p)
{
	anim *a = ud;
	return a->sim ? frame_pendulum(a, k, p) : frame_section(a, k, p);
}

/* What to play: a simulate table or a list of poincare tables; the number
 * of frames and the default fps. */
static int what_to_play(dps_call *c, anim *a, size_t *nframes, double *fps)
{
	value what = c->extra[0];
	dps_loc at = c->extra_loc[0];
	if (what.kind == V_TABLE) {
		a->sim = as_table(what);
		if (dps_table_col(a->sim, "phi") < 0 || dps_table_col(a->sim, "psi") < 0 || a->sim->nrows == 0)
			return dps_fail(c->in, at, "animate: the table needs rows with columns phi and psi (from simulate)");
		/* a step beyond the table is one frame */
		double step = call_num(c, ANIM_STEP);
		a->step = step < (double)a->sim->nrows ? (size_t)step : a->sim->nrows;
		*nframes = (a->sim->nrows + a->step - 1) / a->step;
		*fps = 25;
		return 0;
	}
	if (what.kind == V_LIST && as_list(what)->n > 0) {
		a->sections = as_list(what);
		for (size_t k = 0; k < a->sections->n; k++) {
			value v = a->sections->v[k];
			if (v.kind != V_TABLE || dps_table_col(as_table(v), "orbit") < 0 || dps_table_col(as_table(v), "psi") < 0
			    || dps_table_col(as_table(v), "dpsi") < 0)
				return dps_fail(c->in, at, "animate: element %zu is not a poincare table", k + 1);
		}
		*nframes = a->sections->n;
		*fps = 2;
		return 0;
	}
	return dps_fail(c->in, at, "animate: needs a simulate table or a list of poincare tables, not %s",
	                value_kind_article(what));
}

int cmd_animate(dps_call *c, value *out)
{
	(void)out;
	if (c->nextra != 1)
		return call_error(c, -1, "needs one table from simulate, or a list of poincare tables");
	anim a = {.c = c};
	dps_rods r;
	if (analysis_rods(c, &r))
		return -1;
	a.lambda = r.lambda;
	if (plot_opt_whole(c, ANIM_STEP, 1, INFINITY) || plot_opt_whole(c, ANIM_FRAMES, 1, INFINITY))
		return -1;
	double fps = call_num(c, ANIM_FPS);
	if (c->given[ANIM_FPS] && !(fps >= 0.1 && fps <= 100))
		return call_error(c, ANIM_FPS, "fps must be from 0.1 to 100 (it is %g)", fps);
	size_t nframes = 0;
	double fps_default = 0;
	if (what_to_play(c, &a, &nframes, &fps_default))
		return -1;
	if (!c->given[ANIM_FPS])
		fps = fps_default;
	plot_state_defaults(c);
	if (plot_opts_read(c, &a.o))
		return -1;
	a.s = calloc(1, sizeof *a.s);
	a.cap = 1;
	int rc = 0;
	if (!a.s) {
		rc = call_error(c, -1, "out of memory");
		goto done;
	}
	dps_plot_mode mode = plot_mode(c->in);
	int ascii;
	if (plot_ascii(c, &ascii)) {
		rc = -1;
		goto done;
	}
	if (mode == PLOT_NONE)
		goto done;
	if (mode == PLOT_TUI) {
		dps_view_opts vo = {"dps-anim", &dps_interrupt_flag, ascii};
		fflush(stdout);
		dps_view_status st = dps_view_animate(anim_frame, &a, nframes, fps, &vo);
		if (st == DPS_VIEW_ENOMEM)
			rc = call_error(c, -1, "out of memory");
		if (st != DPS_VIEW_NOTERM)
			goto done;
	}
	/* text: a sequence of frames, at most `frames` of them, evenly spread */
	double text_frames = call_num(c, ANIM_FRAMES);
	size_t shown = text_frames < (double)nframes ? (size_t)text_frames : nframes;
	for (size_t i = 0; i < shown && rc == 0; i++) {
		if (dps_interrupt_flag) {
			rc = plot_interrupted(c);
			break;
		}
		size_t k = shown == 1 ? 0 : i * (nframes - 1) / (shown - 1);
		dps_plot p;
		dps_plot_init(&p);
		if (anim_frame(&a, k, &p)) {
			rc = call_error(c, -1, "out of memory");
			break;
		}
		rc = plot_show(c, &p, a.o.width, a.o.height);
	}
done:
	free(a.s);
	plot_opts_free(&a.o);
	return rc;
}
