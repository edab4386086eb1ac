/* cmd_shared.c: the glue every analysis command uses between the language
 * and the core: parameters from variables, Ctrl-C, progress, statuses. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/continuation.h"
#include "core/floquet.h"
#include "lang/cmd_shared.h"
#include "lang/interp.h"
#include "lang/print.h"

/* A setting: as given to this call (mu=2), else the variable; an error
 * is located at the argument, else at the call. */
static int positive_var(dps_call *c, const char *name, double *x)
{
	value v;
	dps_loc at = c->loc;
	size_t k = 0;
	while (k < c->nset && strcmp(c->set_name[k], name) != 0)
		k++;
	if (k < c->nset) {
		v = c->set_val[k];
		at = c->set_loc[k];
		c->set_used[k] = 1;
	} else if (dps_get_var(c->in, name, &v)) {
		return call_error(c, -1, "the variable '%s' is not set", name);
	}
	if (v.kind != V_NUM)
		return dps_fail(c->in, at, "%s: %s must be a number, not %s", c->b->name, name, value_kind_article(v));
	if (!isfinite(v.num) || v.num <= 0) {
		char buf[64];
		format_number(buf, sizeof buf, v.num);
		return dps_fail(c->in, at, "%s: %s must be a finite number > 0 (it is %s)", c->b->name, name, buf);
	}
	*x = v.num;
	return 0;
}

/* Where setting name came from, for a range error: its argument or the call. */
static dps_loc setting_loc(const dps_call *c, const char *name)
{
	for (size_t k = 0; k < c->nset; k++)
		if (strcmp(c->set_name[k], name) == 0)
			return c->set_loc[k];
	return c->loc;
}

int analysis_rods(dps_call *c, dps_rods *r)
{
	if (positive_var(c, "mu", &r->mu) || positive_var(c, "lambda", &r->lambda))
		return -1;
	const struct { const char *name; double v; } rod[] = {{"mu", r->mu}, {"lambda", r->lambda}};
	for (int k = 0; k < 2; k++)
		if (rod[k].v < DPS_RODS_MIN || rod[k].v > DPS_RODS_MAX) {
			/* the value and the limit it passes told apart, the other limit as %g */
			const int low = rod[k].v < DPS_RODS_MIN;
			char v[DPS_NUM_CHARS], lim[DPS_NUM_CHARS], other[DPS_NUM_CHARS];
			dps_num_pair(rod[k].v, low ? DPS_RODS_MIN : DPS_RODS_MAX, 6, v, lim);
			snprintf(other, sizeof other, "%g", low ? DPS_RODS_MAX : DPS_RODS_MIN);
			return dps_fail(c->in, setting_loc(c, rod[k].name), "%s: %s = %s is outside the supported range "
			                "[%s, %s], where the model is verified", c->b->name, rod[k].name, v,
			                low ? lim : other, low ? other : lim);
		}
	return 0;
}

int analysis_tol(dps_call *c, dps_tol *tol)
{
	if (positive_var(c, "rtol", &tol->rtol) || positive_var(c, "atol", &tol->atol))
		return -1;
	if (tol->rtol < 1e-15 || tol->rtol > 1e-2)
		return dps_fail(c->in, setting_loc(c, "rtol"), "%s: rtol must be from 1e-15 to 1e-2 (it is %g)", c->b->name,
		                tol->rtol);
	if (tol->atol > 1e-2)
		return dps_fail(c->in, setting_loc(c, "atol"), "%s: atol must be at most 1e-2 (it is %g)", c->b->name,
		                tol->atol);
	return 0;
}

void analysis_control(dps_call *c, dps_control *ctl)
{
	*ctl = (dps_control){0};
	ctl->interrupt = &dps_interrupt_flag;
	ctl->progress = c->in->progress;
	ctl->ud = c->in->progress_ud;
	ctl->threads = c->in->threads;
	ctl->integrator = c->in->integrator;
}

/* One row of a streamed table, as emit_table would print it in --tsv: a
 * blank line after an earlier table, the header, then each row. */
static void sink_start(analysis_sink *s, const dps_table *t)
{
	FILE *f = s->in->out;
	if (!s->started) {
		s->started = 1;
		if (s->in->tables_written++)
			fputc('\n', f);
		table_print_tsv_header(f, t);
	}
}

static int sink_row(void *ud, const dps_table *t, const double *row)
{
	analysis_sink *s = ud;
	FILE *f = s->in->out;
	sink_start(s, t);
	if (ferror(f))
		return -1;
	table_print_tsv_row(f, row, t->ncols, 0);
	return 0;
}

int analysis_stream(dps_call *c, dps_control *ctl, analysis_sink *s)
{
	if (!c->in->stream_next)
		return 0;
	c->in->stream_next = 0;
	*s = (analysis_sink){c->in, 0};
	ctl->row_sink = sink_row;
	ctl->row_sink_ud = s;
	return 1;
}

int analysis_stream_broken(const dps_call *c)
{
	return ferror(c->in->out) != 0;
}

int analysis_finish_streamed(dps_call *c, dps_status st, const dps_control *ctl, dps_table *t, size_t asked,
                             value *out)
{
	/* a refused row is a failed write: the statement's output check
	 * (eval.c) says so, with the stream's errno */
	if (t && analysis_stream_broken(c)) {
		dps_table_free(t);
		*out = VNONE;
		return 0;
	}
	if (analysis_finish(c, st, ctl, t, asked, out))
		return -1;
	/* a table of no rows is its header, as printed */
	sink_start(ctl->row_sink_ud, as_table(*out));
	value_unref(*out);
	*out = VNONE;
	c->in->streamed_last = 1;
	return 0;
}

int analysis_partial_streamed(dps_call *c, dps_table *t)
{
	dps_table_free(t);
	c->partial = 1;
	c->in->streamed_last = 1;
	return 0;
}

int analysis_status_error(dps_call *c, int i, dps_status st, const dps_control *ctl)
{
	if (st == DPS_EINTERRUPTED) {
		call_error(c, -1, "interrupted");
		c->in->err.interrupted = 1;
		return -1;
	}
	if (st == DPS_EINTEGRATOR)
		return call_error(c, i, "the integrator failed at t = %.6g%s%s", ctl->t_reached,
		                  ctl->note[0] ? ": " : "", ctl->note);
	if (ctl->note[0])
		return call_error(c, i, "%s: %s", dps_status_string(st), ctl->note);
	return call_error(c, i, "%s", dps_status_string(st));
}

int analysis_work(dps_call *c, double tau, double cells)
{
	return dps_charge(c->in, c->loc, tau * DPS_WORK_PER_TAU + cells);
}

int analysis_result(dps_call *c, dps_table *t, value *out)
{
	*out = value_table(t);
	return out->o ? 0 : call_error(c, -1, "out of memory");
}

int analysis_finish(dps_call *c, dps_status st, const dps_control *ctl, dps_table *t, size_t asked,
                    value *out)
{
	const int ended = st == DPS_EBRANCH && t && t->nrows + t->streamed > 0;   /* the rows found, and a warning */
	if (st != DPS_OK && !ended) {
		dps_table_free(t);
		return analysis_status_error(c, -1, st, ctl);
	}
	const char *why = ctl->note[0] ? ctl->note : "the work ended early";
	int bad = 0;
	const size_t rows = t->nrows + t->streamed;
	if (rows == 0)
		bad = call_warn(c, -1, "no rows: %s", why);
	else if (rows < asked)
		bad = call_warn(c, -1, "%zu of %zu rows: %s", rows, asked, why);
	else if (ended || ctl->note[0])
		bad = call_warn(c, -1, "%s", why);
	if (!bad && ctl->row_err > DPS_ROW_ERR_WARN && isnan(ctl->row_err_A1))
		bad = call_warn(c, -1, "some rows are good to ~%.0e (relative) only", ctl->row_err);
	else if (!bad && ctl->row_err > DPS_ROW_ERR_WARN)
		bad = call_warn(c, -1, "the rows near A1 = %.8g are good to ~%.0e (relative) only", ctl->row_err_A1,
		                    ctl->row_err);
	/* z from the monodromy (nnmcont, branch, rotate), where the table shows
	 * it: the characteristic polynomial's residual at the trivial root is
	 * a floor on its error (family.h), warned as floquet warns (tester 6,
	 * 7: z = -4202.98 of a rotation at lambda = 3 is off by 3.2e-7 of
	 * itself, 80 times the floor 3.9e-9) */
	if (!bad && ctl->z_err > DPS_FLOQUET_ERR && dps_table_col(t, "z") >= 0)
		bad = call_warn(c, -1, "z of some rows is off by ~%.0e (relative) or more, maybe 100 times more: "
		                       "their monodromy's characteristic polynomial misses its trivial root by that",
		                ctl->z_err);
	if (bad) {
		dps_table_free(t);
		return -1;
	}
	return analysis_result(c, t, out);
}

int analysis_energy_end(dps_call *c, int i, const dps_rods *r, double *Eend)
{
	*Eend = NAN;
	if (!c->given[i])
		return 0;
	dps_levels lv;
	dps_levels_of(r, &lv);
	const double E = call_num(c, i);
	if (!(E > lv.Emin && E <= lv.Emax)) {
		const int low = !(E > lv.Emin);
		char v[DPS_NUM_CHARS], lim[DPS_NUM_CHARS], other[DPS_NUM_CHARS];
		dps_num_pair(E, low ? lv.Emin : lv.Emax, 6, v, lim);
		snprintf(other, sizeof other, "%g", low ? lv.Emax : lv.Emin);
		return call_error(c, i, "Eend = %s is outside (Emin, Emax] = (%s, %s] (Eqs. 9-10)", v, low ? lim : other,
		                  low ? other : lim);
	}
	*Eend = E;
	return 0;
}

int analysis_cont_steps(dps_call *c, int i, double *ds, size_t *maxsteps)
{
	*ds = call_num(c, i);
	if (!(*ds > 0 && *ds <= DPS_CONT_DS_MAX))
		return call_error(c, i, "ds must be in (0, %g] (it is %g)", DPS_CONT_DS_MAX, *ds);
	const double m = call_num(c, i + 1);
	if (m < 1 || m > ANALYSIS_CONT_STEPS_MAX)
		return call_error(c, i + 1, "maxsteps must be from 1 to %d (it is %g)", ANALYSIS_CONT_STEPS_MAX, m);
	*maxsteps = (size_t)m;
	return 0;
}

double *analysis_doubles(dps_call *c, int i, size_t *n)
{
	dps_list *l = call_list(c, i);
	double *x = malloc((l->n ? l->n : 1) * sizeof *x);
	if (!x) {
		call_error(c, -1, "out of memory");
		return NULL;
	}
	for (size_t k = 0; k < l->n; k++)
		x[k] = l->v[k].num;
	*n = l->n;
	return x;
}

int analysis_mode(dps_call *c, int i)
{
	double mode = call_num(c, i);
	if (mode != 1 && mode != 2)
		return call_error(c, i, "mode must be 1 or 2 (it is %g)", mode);
	return 0;
}

int analysis_amplitudes(dps_call *c, int i, int nonzero, double limit)
{
	dps_list *l = call_list(c, i);
	const char *name = c->b->params[i].name;
	for (size_t k = 0; k < l->n; k++) {
		double x = l->v[k].num;
		char at[32] = "";
		if (l->n > 1)
			snprintf(at, sizeof at, " (element %zu)", k + 1);
		if (nonzero && x == 0)
			return call_error(c, i, "%s must not be 0%s", name, at);
		if (nonzero && fabs(x) < DPS_AMPLITUDE_MIN)
			return call_error(c, i, "|%s| = %g%s is below %g, where its square underflows (the orbit is the "
			                  "linear mode of Eq. 16 there)", name, fabs(x), at, DPS_AMPLITUDE_MIN);
		if (fabs(x) >= limit) {
			char v[DPS_NUM_CHARS], lim[DPS_NUM_CHARS];
			dps_num_pair(fabs(x), limit, 6, v, lim);
			return call_error(c, i, "%s = %s%s is beyond the limit |%s| < %s%s", name, x < 0 ? "-" : "", v, name,
			                  lim, at);
		}
	}
	return 0;
}

int analysis_bounded(dps_call *c, int i, double limit, const char *why)
{
	const value v = c->arg[i];
	const int one = v.kind == V_NUM;
	const size_t n = one ? 1 : as_list(v)->n;
	const char *name = c->b->params[i].name;
	for (size_t k = 0; k < n; k++) {
		const double x = one ? v.num : as_list(v)->v[k].num;
		if (fabs(x) <= limit)
			continue;
		char at[32] = "";
		if (n > 1)
			snprintf(at, sizeof at, " (element %zu)", k + 1);
		char sx[DPS_NUM_CHARS], lim[DPS_NUM_CHARS];
		dps_num_pair(fabs(x), limit, 6, sx, lim);
		return call_error(c, i, "%s = %s%s%s is outside |%s| <= %s%s", name, x < 0 ? "-" : "", sx, at, name, lim,
		                  why);
	}
	return 0;
}

int analysis_angles(dps_call *c, int i)
{
	return analysis_bounded(c, i, DPS_ANGLE_MAX, " rad, where an angle keeps the digits of its position "
	                        "(give it modulo 2 pi)");
}

int analysis_velocities(dps_call *c, int i)
{
	return analysis_bounded(c, i, DPS_VELOCITY_MAX, ", the velocities dps is checked on");
}

size_t analysis_nans(const dps_table *t, size_t col)
{
	size_t n = 0;
	for (size_t i = 0; t && i < t->nrows; i++)
		n += isnan(dps_table_get(t, i, col)) != 0;
	return n;
}
