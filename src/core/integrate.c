/* integrate.c: the integrators over Eqs. (6)-(7), or a larger system that
 * contains them (the state first): DOP853 (dop853.c) with events located
 * on its dense output (roots.h), or CVODE (sun.h: Adams, Newton with a
 * dense difference-quotient Jacobian) with its root finder; chunked so
 * that the interrupt flag is polled, and reused across many short runs. */
#include <float.h>
#include <math.h>
#include <stdlib.h>

#include "core/dop853.h"
#include "core/integrate.h"
#include "core/roots.h"
#include "core/sun.h"

/* Longest stretch of time integrated between two polls of the interrupt
 * flag: about 100 steps, 0.2 ms at the default tolerances (measured). */
#define CHUNK_TIME 2.0
/* DOP853 steps between two polls of the interrupt flag (~0.1 ms). */
#define CHUNK_STEPS 64
/* The step budget of either integrator: CVODE's mxstep (the steps of one
 * call, at most CHUNK_TIME of tau), and DOP853's steps for each CHUNK_TIME
 * of tau.  CVODE's default of 500 is too few; 1e5 is ~0.15 s of work, so a
 * collapsing step still reaches an interrupt poll soon.  More means a
 * motion (a huge velocity) that the tolerance cannot follow: the run fails
 * at the time it reached instead of running for hours. */
#define INTEG_MAX_STEPS 100000L
/* The largest system whose tolerances dps_integ_scale_atol sets (the
 * core's largest is DPS_TANGENT_DIM = 20). */
#define INTEG_SCALED_MAXDIM 64

struct dps_integ {
	dps_rods rods;
	dps_integrator kind;
	size_t dim;        /* DPS_NSTATE, or more for a system that extends it */
	double rtol, atol; /* as asked; the absolute one scaled by dps_integ_scale_atol */
	dps_integ_rhs rhs;
	dop853 dop;        /* DPS_INTEGRATOR_DOP853 */
	dps_cvode *cv;     /* DPS_INTEGRATOR_CVODE */
	dps_event event;   /* DPS_EVENT_DPHI_DOWN is kept as the section it is */
	dps_section sec;   /* DPS_EVENT_SECTION */
	double t;          /* current time */
	long evals_done;   /* RHS evaluations of the runs before the current one */
	double budget_t;   /* DOP853: start of the current CHUNK_TIME window ... */
	long budget_n;     /* ... and the steps taken in it */
};

dps_status dps_tol_check(const dps_tol *tol)
{
	if (!tol || !isfinite(tol->rtol) || !isfinite(tol->atol) || tol->rtol < 1e-15
	    || tol->atol <= 0)
		return DPS_EPARAM;
	return DPS_OK;
}

dps_integrator dps_integrator_of(const dps_control *ctl)
{
	if (ctl && ctl->integrator == DPS_INTEGRATOR_CVODE)
		return DPS_INTEGRATOR_CVODE;
	return DPS_INTEGRATOR_DOP853;
}

/* The value whose zero is the event, O(1) in the angles and never NaN: a
 * NaN makes the 6.4.1 root iteration loop forever (LLNL/sundials #258). */
static double event_value(const dps_integ *in, const double Y[4])
{
	double v;
	switch (in->event) {
	case DPS_EVENT_PHI_EQ_PSI: v = Y[DPS_PHI] - Y[DPS_PSI]; break;
	case DPS_EVENT_SECTION: v = Y[in->sec.var]; break;
	default: v = 1.0; break;
	}
	return isfinite(v) ? v : 1.0;
}

static void integ_motion(const dps_rods *r, size_t dim, const double *y, double *dy)
{
	(void)dim;
	dps_rhs(r, y, dy);
}

/* dps_cvode_rhs: the system, 1 (a smaller step) where it is not finite. */
static int integ_rhs(const double *y, double *dy, void *ud)
{
	const dps_integ *in = ud;
	in->rhs(&in->rods, in->dim, y, dy);
	for (size_t i = 0; i < in->dim; i++)
		if (!isfinite(dy[i]))
			return 1;
	return 0;
}

static double integ_root(const double *y, void *ud)
{
	const dps_integ *in = ud;
	return event_value(in, y);
}

static long integ_evals_now(const dps_integ *in)
{
	if (in->kind == DPS_INTEGRATOR_DOP853)
		return in->dop.nfev;
	return in->cv ? dps_cvode_rhs_evals(in->cv) : 0;
}

/* A solver of kind `kind` (CVODE or DOP853) for a system of dim states;
 * DOP853 up to DOP853_MAXDIM, the motion itself by dps_rhs. */
static dps_status integ_create(const dps_rods *r, const dps_tol *tol, dps_integrator kind, size_t dim,
                               dps_integ_rhs rhs, dps_integ **out)
{
	*out = NULL;
	if (dps_rods_check(r) != DPS_OK || dps_tol_check(tol) != DPS_OK || dim < DPS_NSTATE || !rhs
	    || (kind == DPS_INTEGRATOR_DOP853 && dim > DOP853_MAXDIM))
		return DPS_EPARAM;
	dps_integ *in = calloc(1, sizeof *in);
	if (!in)
		return DPS_ENOMEM;
	in->rods = *r;
	in->dim = dim;
	in->rhs = rhs;
	in->rtol = tol->rtol;
	in->atol = tol->atol;
	in->kind = kind == DPS_INTEGRATOR_CVODE ? DPS_INTEGRATOR_CVODE : DPS_INTEGRATOR_DOP853;
	if (in->kind == DPS_INTEGRATOR_DOP853)
		dop853_init(&in->dop, r, tol->rtol, tol->atol, dim, dim == DPS_NSTATE ? NULL : rhs);
	else if (!(in->cv = dps_cvode_new(dim, tol->rtol, tol->atol, INTEG_MAX_STEPS, integ_rhs, integ_root,
	                                  in))) {
		dps_integ_free(in, NULL);
		return DPS_ENOMEM;
	}
	*out = in;
	return DPS_OK;
}

dps_status dps_integ_new_kind(const dps_rods *r, const dps_tol *tol, dps_integrator kind,
                              dps_integ **out)
{
	return integ_create(r, tol, kind, DPS_NSTATE, integ_motion, out);
}

dps_status dps_integ_new(const dps_rods *r, const dps_tol *tol, dps_integ **out)
{
	return dps_integ_new_kind(r, tol, dps_integrator_of(NULL), out);
}

dps_status dps_integ_new_system(const dps_rods *r, const dps_tol *tol, dps_integrator kind,
                                size_t dim, dps_integ_rhs rhs, dps_integ **out)
{
	return integ_create(r, tol, kind, dim, rhs, out);
}

dps_status dps_integ_scale_atol(dps_integ *in, double sphi, double spsi)
{
	const double s[DPS_NSTATE] = {sphi, spsi, sphi, spsi}, rest = fmax(sphi, spsi);
	double atol[INTEG_SCALED_MAXDIM];
	if (in->dim > INTEG_SCALED_MAXDIM)
		return DPS_EPARAM;
	for (size_t i = 0; i < in->dim; i++) {
		if (!(s[i < DPS_NSTATE ? i : 0] > 0) || !(rest > 0) || !isfinite(rest))
			return DPS_EPARAM;
		/* a tiny atol times a tiny amplitude stays a normal number */
		atol[i] = fmax(in->atol * (i < DPS_NSTATE ? s[i] : rest), DBL_MIN);
	}
	if (in->kind == DPS_INTEGRATOR_DOP853) {
		for (int i = 0; i < DPS_NSTATE; i++)
			in->dop.atol[i] = atol[i];
		return DPS_OK;
	}
	return dps_cvode_tolerances(in->cv, in->rtol, atol) == 0 ? DPS_OK : DPS_EINTEGRATOR;
}

void dps_integ_free(dps_integ *in, dps_control *ctl)
{
	if (!in)
		return;
	if (ctl)
		ctl->rhs_evals += in->evals_done + integ_evals_now(in);
	dps_cvode_free(in->cv);
	free(in);
}

dps_status dps_integ_worker_new(const void *spec, void **state)
{
	const dps_integ_spec *s = spec;
	dps_integ **in = (dps_integ **)state;
	return s->dim ? dps_integ_new_system(s->r, s->tol, s->kind, s->dim, s->rhs, in)
	              : dps_integ_new_kind(s->r, s->tol, s->kind, in);
}

void dps_integ_worker_free(void *state, dps_control *wctl)
{
	dps_integ_free(state, wctl);
}

void dps_integ_conserve_energy(dps_integ *in, int on)
{
	in->dop.conserve = on;
}

static dps_status integ_start(dps_integ *in, const double *y0, dps_event ev, dps_section sec)
{
	for (size_t i = 0; i < in->dim; i++)
		if (!isfinite(y0[i]))
			return DPS_EPARAM;
	in->event = ev;
	in->sec = sec;
	in->t = 0.0;
	in->budget_t = 0.0;
	in->budget_n = 0;
	if (in->kind == DPS_INTEGRATOR_DOP853)
		return dop853_start(&in->dop, y0) == 0 ? DPS_OK : DPS_EINTEGRATOR;
	in->evals_done += integ_evals_now(in);  /* a restart zeroes the counters */
	/* CVODE's root direction is the section's: 1 rising, -1 falling, 0 both */
	return dps_cvode_restart(in->cv, y0, ev == DPS_EVENT_SECTION ? sec.dir : 0) == 0 ? DPS_OK
	                                                                               : DPS_EINTEGRATOR;
}

dps_status dps_integ_start(dps_integ *in, const double *y0, dps_event ev)
{
	if (ev == DPS_EVENT_DPHI_DOWN)
		return dps_integ_start_section(in, y0, (dps_section){DPS_DPHI, -1});
	if (ev == DPS_EVENT_SECTION)
		return DPS_EPARAM;  /* which section: dps_integ_start_section */
	return integ_start(in, y0, ev, (dps_section){DPS_DPHI, -1});
}

dps_status dps_integ_start_section(dps_integ *in, const double *y0, dps_section sec)
{
	if (dps_section_check(sec) != DPS_OK)
		return DPS_EPARAM;
	return integ_start(in, y0, DPS_EVENT_SECTION, sec);
}


/* One CVODE call toward tout, no step past tend; a failure is named in
 * ctl->note (CVODE's flag). */
static dps_status integ_step_to(dps_integ *in, double tout, double tend, double *y,
                                int *root, dps_control *ctl)
{
	double t = in->t;
	const int flag = dps_cvode_step(in->cv, tout, tend, &t, y);
	in->t = t;
	*root = flag == 1;
	if (flag >= 0)
		return DPS_OK;
	if (ctl) {
		char name[32];
		ctl->t_reached = t;
		dps_note_add(ctl, "CVODE returned %s", dps_sun_flag_name(DPS_SUN_CVODE, flag, name, sizeof name));
	}
	return DPS_EINTEGRATOR;
}

static dps_status integ_stopped(dps_status st, double t, dps_control *ctl)
{
	if (ctl)
		ctl->t_reached = t;
	return st;
}

/* Whether the armed event happens in a step from g0 to g1, as CVODE sees
 * it: a sign change (or a landing on zero) from a nonzero start, and for
 * a section only in its direction.  A start exactly on zero (dphi at
 * rest, a seed on the section) is not an event. */
static int event_crossed(const dps_integ *in, double g0, double g1)
{
	if (in->event == DPS_EVENT_NONE || g0 == 0)
		return 0;
	const int dir = in->event == DPS_EVENT_SECTION ? in->sec.dir : 0;
	if (dir < 0)
		return g0 > 0 && g1 <= 0;
	if (dir > 0)
		return g0 < 0 && g1 >= 0;
	return (g0 > 0) != (g1 > 0) || g1 == 0;
}

/* g on the dense output of the last step at theta in [0, 1]. */
static double event_dense(dps_integ *in, double th)
{
	dop853 *d = &in->dop;
	if (in->event == DPS_EVENT_PHI_EQ_PSI)
		return dop853_dense_at(d, DPS_PHI, th) - dop853_dense_at(d, DPS_PSI, th);
	return dop853_dense_at(d, in->sec.var, th);
}

/* The event inside the last step between theta = a and b, g(a) = ga and
 * g(b) = gb of opposite signs: regula falsi (roots.h) on the dense output
 * (order 7, so the root is as accurate as the step), to a bracket of a few
 * rounding units of t.  Returns theta at the root, or the end of the
 * bracket on the far side of it. */
#define EVENT_LOCATE_ITER 100
static double event_locate(dps_integ *in, double a, double ga, double b, double gb)
{
	const dop853 *d = &in->dop;
	if (gb == 0)
		return b;
	const double ttol = 4.0 * DBL_EPSILON * (fabs(d->told) + d->hold) / d->hold;
	dps_illinois s;
	dps_illinois_init(&s, a, ga, b, gb);
	for (int it = 0; it < EVENT_LOCATE_ITER && dps_illinois_width(&s) > ttol; it++) {
		const double c = dps_illinois_next(&s);
		const double gc = event_dense(in, c);
		if (gc == 0)
			return c;
		dps_illinois_update(&s, c, gc);
	}
	return s.b;
}

/* dg/dt of the event value at a state y with y' = f. */
static double event_slope(const dps_integ *in, const double y[4], const double f[4])
{
	switch (in->event) {
	case DPS_EVENT_PHI_EQ_PSI: return y[DPS_DPHI] - y[DPS_DPSI];
	case DPS_EVENT_SECTION: return f[in->sec.var];
	default: return 0;
	}
}

/* A step whose ends have g of one sign can still cross zero twice, when g
 * turns inside it: heading to zero at the start (g g' < 0) and away at
 * the end (g g' > 0).  (Measured: a chaotic orbit of E = -1 has dphi
 * rise above zero and fall back within one step at 1e-13.)  Then the
 * extremum of g on the dense output, by golden section; *th at it and
 * 1 when g has the other sign there. */
static int event_turn(dps_integ *in, double g0, double s0, double g1, double s1, double *th)
{
	if (g0 == 0 || (g0 > 0) != (g1 > 0) || g0 * s0 >= 0 || g1 * s1 <= 0)
		return 0;
	const double sg = g0 > 0 ? 1.0 : -1.0, r = 0.6180339887498949;
	double a = 0, b = 1, x1 = b - r * (b - a), x2 = a + r * (b - a);
	double f1 = sg * event_dense(in, x1), f2 = sg * event_dense(in, x2);
	for (int it = 0; it < 60 && f1 > 0 && f2 > 0; it++) {
		if (f1 < f2) {
			b = x2;
			x2 = x1;
			f2 = f1;
			x1 = b - r * (b - a);
			f1 = sg * event_dense(in, x1);
		} else {
			a = x1;
			x1 = x2;
			f1 = f2;
			x2 = a + r * (b - a);
			f2 = sg * event_dense(in, x2);
		}
	}
	*th = f1 < f2 ? x1 : x2;
	return fmin(f1, f2) <= 0;
}

/* One DOP853 step within the step budget; -1 when it fails or the budget
 * of the current window is spent. */
static int dop_step(dps_integ *in, double tend)
{
	dop853 *d = &in->dop;
	if (d->t >= in->budget_t + CHUNK_TIME) {
		in->budget_t = d->t;
		in->budget_n = 0;
	}
	if (++in->budget_n > INTEG_MAX_STEPS)
		return -1;
	return dop853_step(d, tend);
}

/* DOP853 until the event or tmax: every accepted step is checked for the
 * event at its ends (and for a turn of g inside, event_turn), the root
 * then found on the dense output.  A step that held an event is not
 * searched again: the next call goes on from its end (at most one event
 * per step; the Poincare section, + to - only, cannot have two). */
static dps_status dop_until_event(dps_integ *in, double tmax, double *t, double *y,
                                  int *found, dps_control *ctl)
{
	dop853 *d = &in->dop;
	*found = 0;
	for (long n = 0; d->t < tmax; n++) {
		if (n % CHUNK_STEPS == 0 && dps_interrupted(ctl))
			return integ_stopped(DPS_EINTERRUPTED, d->t, ctl);
		double g0 = event_value(in, d->y), s0 = event_slope(in, d->y, d->f);
		if (dop_step(in, tmax) != 0)
			return integ_stopped(DPS_EINTEGRATOR, d->t, ctl);
		double g1 = event_value(in, d->y), s1 = event_slope(in, d->y, d->f);
		double th = -1, tm;
		if (event_crossed(in, g0, g1))
			th = event_locate(in, 0, g0, 1, g1);
		else if (in->event != DPS_EVENT_NONE && event_turn(in, g0, s0, g1, s1, &tm)) {
			/* two roots: the first unless it is the - to + of dphi */
			double gm = event_dense(in, tm);
			if (event_crossed(in, g0, gm))
				th = event_locate(in, 0, g0, tm, gm);
			else if (event_crossed(in, gm, g1))
				th = event_locate(in, tm, gm, 1, g1);
		}
		if (th >= 0) {
			*t = in->t = th == 1.0 ? d->t : d->told + th * d->hold;
			dop853_dense(d, in->t, y);
			*found = 1;
			return DPS_OK;
		}
	}
	*t = in->t = tmax;
	dop853_dense(d, tmax, y);
	return DPS_OK;
}

static dps_status dop_advance(dps_integ *in, double tout, double tend, double *y,
                              dps_control *ctl)
{
	dop853 *d = &in->dop;
	for (long n = 0; d->t < tout; n++) {
		if (n % CHUNK_STEPS == 0 && dps_interrupted(ctl))
			return integ_stopped(DPS_EINTERRUPTED, d->t, ctl);
		if (dop_step(in, tend) != 0)
			return integ_stopped(DPS_EINTEGRATOR, d->t, ctl);
	}
	in->t = tout;
	dop853_dense(d, tout, y);
	return DPS_OK;
}

dps_status dps_integ_until_event(dps_integ *in, double tmax, double *t, double *y,
                                 int *found, dps_control *ctl)
{
	if (in->kind == DPS_INTEGRATOR_DOP853)
		return dop_until_event(in, tmax, t, y, found, ctl);
	*found = 0;
	while (in->t < tmax) {
		if (dps_interrupted(ctl))
			return integ_stopped(DPS_EINTERRUPTED, in->t, ctl);
		double tout = fmin(in->t + CHUNK_TIME, tmax);
		int root;
		dps_status st = integ_step_to(in, tout, tmax, y, &root, ctl);
		if (st != DPS_OK)
			return st;
		if (root && in->event != DPS_EVENT_NONE) {
			*found = 1;
			break;
		}
	}
	*t = in->t;
	return DPS_OK;
}

dps_status dps_integ_advance(dps_integ *in, double tout, double tend, double *y,
                             dps_control *ctl)
{
	if (in->kind == DPS_INTEGRATOR_DOP853)
		return dop_advance(in, tout, tend, y, ctl);
	while (in->t < tout) {
		if (dps_interrupted(ctl))
			return integ_stopped(DPS_EINTERRUPTED, in->t, ctl);
		int root;
		dps_status st = integ_step_to(in, fmin(in->t + CHUNK_TIME, tout), tend, y, &root, ctl);
		if (st != DPS_OK)
			return st;
	}
	dps_cvode_state(in->cv, y);
	return DPS_OK;
}
