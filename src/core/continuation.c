/* continuation.c: pseudo-arclength continuation of the NNM families as
 * brake orbits (beyond.h), with folds, stability changes and the end of a
 * family reported, and output landed exactly on requested A1, A2 or E. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "core/beyond.h"
#include "core/variational.h"

/* Newton stops when the update is below this (in A1, A2, T/T_lin): the
 * integration at the default tolerances is good to ~1e-12. */
#define CONT_XTOL 1e-10
#define CONT_MAXITER 10
/* A correction taking more than CONT_EASY iterations keeps the step; one
 * taking at most that grows it by CONT_GROW, up to CONT_DS_MAX. */
#define CONT_EASY 3
#define CONT_GROW 1.5
#define CONT_DS_MAX 0.1
#define CONT_DS_MIN 1e-7
/* A step whose tangent turns by more than acos(CONT_COS_MIN), or whose
 * corrector moves farther than the step, may have jumped to another
 * family: it is retried at half the step. */
#define CONT_COS_MIN 0.9
/* An amplitude this close to pi is the upright rod: the family ends. */
#define CONT_AMPLITUDE_MAX (DPS_PI - 1e-3)

/* x = (A1, A2, T/T_lin); the third equation of Newton's system. */
typedef enum { CON_LINEAR, CON_ENERGY } con_kind;
typedef struct {
	con_kind kind;
	double n[3];   /* CON_LINEAR: n . x = v */
	double v;      /* CON_ENERGY: E(A1, A2) at rest (Eq. 8) = v */
} constraint;

typedef struct {
	const dps_rods *r;
	dps_integ *in;      /* DPS_TANGENT_DIM system */
	dps_control *ctl;
	double Tlin;        /* 2 pi/omega of the linear mode (Eq. 15) */
	dps_status st;      /* an integrator failure or interruption */
} cont;

static double rest_energy(const dps_rods *r, const double x[3])
{
	const double y[4] = {x[0], x[1], 0, 0};
	return dps_energy(r, y);  /* Eq. (8) */
}

static int in_range(const double x[3])
{
	return isfinite(x[0]) && isfinite(x[1]) && isfinite(x[2]) && fabs(x[0]) < DPS_PI
	       && fabs(x[1]) < DPS_PI && x[2] > 0 && x[2] < 2.0 * DPS_CONT_PERIOD_MAX;
}

/* G(x) = (dphi, dpsi)(T/2) from rest at (A1, A2) and its 2 x 3 Jacobian DG:
 * d/dA1, d/dA2 from the half-period fundamental matrix, d/d(T/T_lin) from
 * the vector field at T/2. */
static int cont_residual(cont *c, const double x[3], double G[2], double DG[6])
{
	const double y0[4] = {x[0], x[1], 0, 0}, th = 0.5 * c->Tlin * x[2];
	double M[16], yh[4], f[4];
	c->st = dps_tangent_run(c->in, y0, th, c->ctl, M, yh);
	if (c->st != DPS_OK)
		return -1;
	dps_rhs(c->r, yh, f);
	for (int k = 0; k < 2; k++) {
		G[k] = yh[DPS_DPHI + k];
		DG[3 * k + 0] = M[4 * (DPS_DPHI + k) + 0];
		DG[3 * k + 1] = M[4 * (DPS_DPHI + k) + 1];
		DG[3 * k + 2] = 0.5 * c->Tlin * f[DPS_DPHI + k];
	}
	return 0;
}

/* A x = b for 3 x 3 A (row-major, overwritten) by Gaussian elimination with
 * partial pivoting; -1 when singular. */
static int solve3(double A[9], double b[3])
{
	for (int k = 0; k < 3; k++) {
		int p = k;
		for (int i = k + 1; i < 3; i++)
			if (fabs(A[3 * i + k]) > fabs(A[3 * p + k]))
				p = i;
		if (A[3 * p + k] == 0)
			return -1;
		for (int j = 0; j < 3; j++) {
			double t = A[3 * k + j];
			A[3 * k + j] = A[3 * p + j];
			A[3 * p + j] = t;
		}
		double t = b[k];
		b[k] = b[p];
		b[p] = t;
		for (int i = k + 1; i < 3; i++) {
			double m = A[3 * i + k] / A[3 * k + k];
			for (int j = k; j < 3; j++)
				A[3 * i + j] -= m * A[3 * k + j];
			b[i] -= m * b[k];
		}
	}
	for (int k = 2; k >= 0; k--) {
		for (int j = k + 1; j < 3; j++)
			b[k] -= A[3 * k + j] * b[j];
		b[k] /= A[3 * k + k];
	}
	return 0;
}

static void cross_tangent(const double DG[6], double t[3])
{
	t[0] = DG[1] * DG[5] - DG[2] * DG[4];
	t[1] = DG[2] * DG[3] - DG[0] * DG[5];
	t[2] = DG[0] * DG[4] - DG[1] * DG[3];
	double n = sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
	for (int i = 0; i < 3; i++)
		t[i] /= n;
}

/* Newton on G(x) = 0 with the constraint; on success the unit tangent
 * (null vector of DG, the cross product of its rows) goes to t and the
 * iteration count is returned; -1 on failure (c->st says if the
 * integrator failed). */
static int cont_newton(cont *c, double x[3], const constraint *k, double t[3])
{
	double G[2], DG[6];
	for (int it = 1; it <= CONT_MAXITER; it++) {
		if (!in_range(x) || cont_residual(c, x, G, DG))
			return -1;
		double A[9] = {DG[0], DG[1], DG[2], DG[3], DG[4], DG[5]}, b[3] = {-G[0], -G[1], 0};
		if (k->kind == CON_LINEAR) {
			for (int j = 0; j < 3; j++)
				A[6 + j] = k->n[j];
			b[2] = k->v - (k->n[0] * x[0] + k->n[1] * x[1] + k->n[2] * x[2]);
		} else {
			const double y[4] = {x[0], x[1], 0, 0};
			double g[4];
			dps_energy_gradient(c->r, y, g);
			A[6] = g[0], A[7] = g[1], A[8] = 0;
			b[2] = k->v - rest_energy(c->r, x);
		}
		if (solve3(A, b))
			return -1;
		double step = fmax(fabs(b[0]), fmax(fabs(b[1]), fabs(b[2])));
		for (int j = 0; j < 3; j++)
			x[j] += b[j];
		if (!(step < 0.5))
			return -1;
		if (step < CONT_XTOL) {
			cross_tangent(DG, t);
			return it;
		}
	}
	return -1;
}

/* The point's row: Floquet multipliers over the full period. */
static const char *const cont_cols[] = {"A1", "A2", "omega", "period", "E", "s", "fold",
                                        "stable", "re1", "im1", "re2", "im2", "z", "return_err"};
#define CONT_NCOLS 14

typedef struct {
	double x[3], t[3], s;
	dps_floquet f;
	double err;
} cont_point;

static int cont_floquet(cont *c, cont_point *p)
{
	const double y0[4] = {p->x[0], p->x[1], 0, 0};
	double M[16], yT[4];
	c->st = dps_tangent_run(c->in, y0, c->Tlin * p->x[2], c->ctl, M, yT);
	if (c->st != DPS_OK)
		return -1;
	dps_floquet_of(M, &p->f);
	p->err = 0;
	for (int i = 0; i < 4; i++)
		p->err = fmax(p->err, fabs(yT[i] - y0[i]));
	return 0;
}

static int cont_emit(cont *c, dps_table *t, const cont_point *p, double folds)
{
	const double T = c->Tlin * p->x[2];
	double row[CONT_NCOLS] = {p->x[0], p->x[1], 2.0 * DPS_PI / T, T, rest_energy(c->r, p->x),
	                          p->s, folds, p->f.stable, p->f.re[2], p->f.im[2], p->f.re[3],
	                          p->f.im[3], p->f.z, p->err};
	return dps_table_add_row(t, row);
}

/* The output parameter, and its derivative along the tangent. */
static double param_of(const dps_rods *r, dps_cont_by by, const double x[3])
{
	switch (by) {
	case DPS_CONT_A2: return x[1];
	case DPS_CONT_E: return rest_energy(r, x);
	default: return x[0];
	}
}

static double param_slope(const dps_rods *r, dps_cont_by by, const double x[3], const double t[3])
{
	if (by != DPS_CONT_E)
		return by == DPS_CONT_A2 ? t[1] : t[0];
	const double y[4] = {x[0], x[1], 0, 0};
	double g[4];
	dps_energy_gradient(r, y, g);
	return g[0] * t[0] + g[1] * t[1];
}

/* Append to ctl->note while it has room (what does not fit is in the
 * events table). */
__attribute__((format(printf, 2, 3))) static void note_add(dps_control *ctl, const char *fmt, ...)
{
	if (!ctl)
		return;
	size_t len = strlen(ctl->note);
	if (len + 1 >= sizeof ctl->note)
		return;
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(ctl->note + len, sizeof ctl->note - len, fmt, ap);
	va_end(ap);
}

static const char *const event_cols[] = {"kind", "A1", "A2", "E", "omega"};

static int event_add(cont *c, dps_table *ev, int kind, const double x[3])
{
	if (!ev)
		return 0;
	double row[5] = {kind, x[0], x[1], rest_energy(c->r, x), 2.0 * DPS_PI / (c->Tlin * x[2])};
	return dps_table_add_row(ev, row);
}

typedef struct {
	double theta, v;
} landing;

/* Land on every requested value passed on the way from a to b (half-open:
 * (p(a), p(b)]), in the order met, numbering the rows with `folds`.  On
 * the last step, b is the point landed on E = Eend, whose E may miss Eend
 * by a rounding error: Eend itself (not NAN) still counts as reached. */
static int cont_land(cont *c, const dps_cont_opts *o, const cont_point *a, const double xb[3],
                     double folds, double Eend, dps_table *t)
{
	const double pa = param_of(c->r, o->by, a->x);
	double pb = param_of(c->r, o->by, xb);
	if (o->by == DPS_CONT_E && !isnan(Eend) && pb > pa)
		pb = fmax(pb, Eend);
	landing l[64];
	size_t nl = 0;
	for (size_t i = 0; i < o->nat; i++) {
		const double v = o->at[i];
		if (!((pa < v && v <= pb) || (pb <= v && v < pa)) || pb == pa)
			continue;
		/* beyond 64 crossings in one step the rest wait for smaller steps:
		 * the step is at most CONT_DS_MAX, so that needs a denser list */
		if (nl == sizeof l / sizeof l[0])
			break;
		size_t j = nl++;
		const double th = (v - pa) / (pb - pa);
		while (j > 0 && l[j - 1].theta > th) {
			l[j] = l[j - 1];
			j--;
		}
		l[j] = (landing){th, v};
	}
	for (size_t i = 0; i < nl; i++) {
		cont_point p = *a;
		for (int j = 0; j < 3; j++)
			p.x[j] = a->x[j] + l[i].theta * (xb[j] - a->x[j]);
		constraint k = {.kind = o->by == DPS_CONT_E ? CON_ENERGY : CON_LINEAR, .v = l[i].v};
		k.n[o->by == DPS_CONT_A2 ? 1 : 0] = 1;
		if (cont_newton(c, p.x, &k, p.t) < 0) {
			if (c->st != DPS_OK)
				return -1;
			note_add(c->ctl, "; Newton failed landing on %g", l[i].v);
			continue;
		}
		double dx = 0;
		for (int j = 0; j < 3; j++)
			dx += (p.x[j] - a->x[j]) * (p.x[j] - a->x[j]);
		p.s = a->s + sqrt(dx);
		if (cont_floquet(c, &p) || cont_emit(c, t, &p, folds))
			return -1;
	}
	return 0;
}

/* What changes sign at an event: the slope of A1, A2 or E along the
 * family (a fold), or |z| - 2 (the non-trivial pair at +-1). */
typedef enum { EV_SLOPE_A1, EV_SLOPE_A2, EV_SLOPE_E, EV_CIRCLE } cont_event;

static double event_value(cont *c, cont_event e, const cont_point *pt)
{
	static const dps_cont_by by[3] = {DPS_CONT_A1, DPS_CONT_A2, DPS_CONT_E};
	return e == EV_CIRCLE ? fabs(pt->f.z) - 2.0 : param_slope(c->r, by[e], pt->x, pt->t);
}

/* The point of the family between a and b (arclength ds apart, b found from
 * a along a's tangent) where event e changes sign: regula falsi (Illinois)
 * on the arclength from a, each trial corrected onto the family, to
 * CONT_XTOL in arclength or CONT_LOCATE_ITER trials.  On a failed
 * correction the last bracket's secant estimate stays (off the family by
 * O(ds^2)).  Returns -1 only when the integrator failed. */
#define CONT_LOCATE_ITER 30
static int cont_locate(cont *c, cont_event e, const cont_point *a, const cont_point *b, double ds,
                       cont_point *at)
{
	double s0 = 0, f0 = event_value(c, e, a), s1 = ds, f1 = event_value(c, e, b);
	int side = 0;
	*at = *b;
	for (int it = 0; it < CONT_LOCATE_ITER; it++) {
		const double sg = f0 != f1 ? s0 - f0 * (s1 - s0) / (f1 - f0) : 0.5 * (s0 + s1);
		cont_point q = *a;
		constraint k = {.kind = CON_LINEAR, .n = {a->t[0], a->t[1], a->t[2]}};
		for (int j = 0; j < 3; j++)
			q.x[j] = a->x[j] + sg * a->t[j];
		k.v = a->t[0] * q.x[0] + a->t[1] * q.x[1] + a->t[2] * q.x[2];
		const double sec = sg / ds;
		for (int j = 0; j < 3; j++)
			at->x[j] = a->x[j] + sec * (b->x[j] - a->x[j]);
		at->s = a->s + sg;
		if (cont_newton(c, q.x, &k, q.t) < 0)
			return c->st != DPS_OK ? -1 : 0;
		if (q.t[0] * a->t[0] + q.t[1] * a->t[1] + q.t[2] * a->t[2] < 0)
			for (int j = 0; j < 3; j++)
				q.t[j] = -q.t[j];
		if (e == EV_CIRCLE && cont_floquet(c, &q))
			return -1;
		q.s = a->s + sg;
		*at = q;
		const double fg = event_value(c, e, &q);
		if (fg == 0 || fabs(s1 - s0) < CONT_XTOL)
			break;
		if ((fg > 0) == (f0 > 0)) {
			s0 = sg, f0 = fg;
			if (side == -1)
				f1 *= 0.5;
			side = -1;
		} else {
			s1 = sg, f1 = fg;
			if (side == 1)
				f0 *= 0.5;
			side = 1;
		}
	}
	return 0;
}

dps_status dps_nnm_continue(const dps_rods *r, const dps_cont_opts *o, const dps_tol *tol,
                            dps_control *ctl, dps_table **out, dps_table **fold_out)
{
	*out = NULL;
	if (fold_out)
		*fold_out = NULL;
	dps_control_begin(ctl);
	if (dps_rods_check(r) != DPS_OK || (o->mode != 1 && o->mode != 2) || !(o->ds > 0)
	    || !isfinite(o->ds) || o->maxsteps == 0 || (o->by != DPS_CONT_STEPS && (!o->at || o->nat == 0)))
		return DPS_EPARAM;
	dps_levels lv;
	dps_levels_of(r, &lv);
	const double Eend = isnan(o->Eend) ? lv.Esep : o->Eend;
	if (!(Eend > lv.Emin && Eend <= lv.Emax))
		return DPS_EPARAM;
	for (size_t i = 0; o->by != DPS_CONT_STEPS && i < o->nat; i++)
		if (!isfinite(o->at[i]))
			return DPS_EPARAM;
	dps_linear lm;
	dps_linear_modes(r, &lm);
	const double b = lm.ratio[o->mode - 1];
	cont c = {.r = r, .ctl = ctl, .Tlin = 2.0 * DPS_PI / lm.omega[o->mode - 1], .st = DPS_OK};
	dps_status st = dps_integ_new_system(r, tol, DPS_TANGENT_DIM, dps_tangent_rhs, &c.in);
	if (st != DPS_OK)
		return st;
	dps_table *t = dps_table_new(CONT_NCOLS, cont_cols);
	dps_table *ev = fold_out ? dps_table_new(5, event_cols) : NULL;
	if (!t || (fold_out && !ev)) {
		st = DPS_ENOMEM;
		goto done;
	}
	/* the linear mode (Eq. 16) at amplitude DPS_CONT_START, A1 held fixed */
	cont_point p = {.x = {DPS_CONT_START / sqrt(1 + b * b), b * DPS_CONT_START / sqrt(1 + b * b), 1.0}};
	constraint k0 = {.kind = CON_LINEAR, .n = {1, 0, 0}, .v = p.x[0]};
	if (cont_newton(&c, p.x, &k0, p.t) < 0 || cont_floquet(&c, &p)) {
		st = c.st != DPS_OK ? c.st : DPS_ESOLVER;
		goto done;
	}
	if (p.t[0] + b * p.t[1] < 0)
		for (int j = 0; j < 3; j++)
			p.t[j] = -p.t[j];
	if (o->by == DPS_CONT_STEPS && cont_emit(&c, t, &p, 0)) {
		st = DPS_ENOMEM;
		goto done;
	}
	const dps_cont_by foldby = o->by == DPS_CONT_STEPS ? DPS_CONT_A1 : o->by;
	double folds = 0;
	double ds = o->ds;
	const char *why = "step limit";
	size_t step;
	for (step = 0; step < o->maxsteps; step++) {
		if (dps_interrupted(ctl)) {
			st = DPS_EINTERRUPTED;
			goto done;
		}
		cont_point q = p;
		constraint k = {.kind = CON_LINEAR, .n = {p.t[0], p.t[1], p.t[2]}};
		for (int j = 0; j < 3; j++)
			q.x[j] = p.x[j] + ds * p.t[j];
		k.v = p.t[0] * q.x[0] + p.t[1] * q.x[1] + p.t[2] * q.x[2];
		const double xp[3] = {q.x[0], q.x[1], q.x[2]};
		int it = cont_newton(&c, q.x, &k, q.t);
		if (it < 0 && c.st != DPS_OK) {
			st = c.st;
			goto done;
		}
		double cosang = 0, moved = 0;
		if (it > 0) {
			if (q.t[0] * p.t[0] + q.t[1] * p.t[1] + q.t[2] * p.t[2] < 0)
				for (int j = 0; j < 3; j++)
					q.t[j] = -q.t[j];
			for (int j = 0; j < 3; j++) {
				cosang += q.t[j] * p.t[j];
				moved += (q.x[j] - xp[j]) * (q.x[j] - xp[j]);
			}
		}
		if (it < 0 || cosang < CONT_COS_MIN || sqrt(moved) > ds) {
			ds *= 0.5;
			if (ds < CONT_DS_MIN) {
				why = "step too small";
				break;
			}
			continue;
		}
		q.s = p.s + ds;
		if (cont_floquet(&c, &q)) {
			st = c.st;
			goto done;
		}
		/* folds: a sign change of dA1/ds, dA2/ds, dE/ds along the family */
		int fold_here = 0;
		cont_point fold_at = q;
		for (int kp = EV_SLOPE_A1; kp <= EV_SLOPE_E; kp++) {
			const double d0 = event_value(&c, kp, &p), d1 = event_value(&c, kp, &q);
			if (!((d0 > 0 && d1 <= 0) || (d0 < 0 && d1 >= 0)))
				continue;
			cont_point f;
			if (cont_locate(&c, kp, &p, &q, ds, &f)) {
				st = c.st;
				goto done;
			}
			if (event_add(&c, ev, kp + 1, f.x)) {
				st = DPS_ENOMEM;
				goto done;
			}
			if (kp == EV_SLOPE_E)
				note_add(ctl, "; fold in E at E = %.6g, A1 = %.6g", rest_energy(r, f.x), f.x[0]);
			else
				note_add(ctl, "; fold in A%d at A%d = %.6g, E = %.6g", kp + 1, kp + 1, f.x[kp],
				         rest_energy(r, f.x));
			/* EV_SLOPE_A1, A2, E are DPS_CONT_A1, A2, E less one */
			if ((dps_cont_by)(kp + 1) == foldby) {
				fold_here = 1;
				fold_at = f;
			}
		}
		/* where the non-trivial pair leaves or rejoins the unit circle */
		if (p.f.stable != q.f.stable) {
			cont_point f;
			if (cont_locate(&c, EV_CIRCLE, &p, &q, ds, &f)) {
				st = c.st;
				goto done;
			}
			const int plus = (q.f.stable ? p.f.z : q.f.z) > 0;
			if (event_add(&c, ev, (q.f.stable ? 6 : 4) + !plus, f.x)) {
				st = DPS_ENOMEM;
				goto done;
			}
			note_add(ctl, q.f.stable ? "; stable again at E = %.6g (%+g)" : "; unstable from E = %.6g (through %+g)",
			         rest_energy(r, f.x), plus ? 1.0 : -1.0);
		}
		const int ends_energy = rest_energy(r, q.x) >= Eend;
		if (ends_energy) {
			/* the last point exactly at Eend */
			constraint ke = {.kind = CON_ENERGY, .v = Eend};
			const double ea = rest_energy(r, p.x), eb = rest_energy(r, q.x);
			const double th = (Eend - ea) / (eb - ea);
			cont_point e = q;
			for (int j = 0; j < 3; j++)
				e.x[j] = p.x[j] + th * (q.x[j] - p.x[j]);
			if (cont_newton(&c, e.x, &ke, e.t) > 0 && cont_floquet(&c, &e) == 0) {
				e.s = p.s + th * ds;
				q = e;
			} else if (c.st != DPS_OK) {
				st = c.st;
				goto done;
			}
		}
		if (o->by == DPS_CONT_STEPS) {
			folds += fold_here;
			if (cont_emit(&c, t, &q, folds)) {
				st = DPS_ENOMEM;
				goto done;
			}
		} else if (fold_here) {
			/* the parameter turns inside the step: land on each side */
			if (cont_land(&c, o, &p, fold_at.x, folds, NAN, t)
			    || cont_land(&c, o, &fold_at, q.x, folds + 1, ends_energy ? Eend : NAN, t)) {
				st = c.st != DPS_OK ? c.st : DPS_ENOMEM;
				goto done;
			}
			folds++;
		} else if (cont_land(&c, o, &p, q.x, folds, ends_energy ? Eend : NAN, t)) {
			st = c.st != DPS_OK ? c.st : DPS_ENOMEM;
			goto done;
		}
		p = q;
		if (ctl && ctl->progress)
			ctl->progress(ctl->ud, step + 1, o->maxsteps);
		if (ends_energy) {
			why = "energy reached";
			break;
		}
		if (p.x[2] > DPS_CONT_PERIOD_MAX) {
			why = "period blow-up near a separatrix";
			break;
		}
		if (fabs(p.x[0]) > CONT_AMPLITUDE_MAX || fabs(p.x[1]) > CONT_AMPLITUDE_MAX) {
			why = "amplitude reached pi";
			break;
		}
		if (it <= CONT_EASY)
			ds = fmin(ds * CONT_GROW, CONT_DS_MAX);
	}
	if (event_add(&c, ev, 0, p.x)) {
		st = DPS_ENOMEM;
		goto done;
	}
	/* the end goes first so that a long list of folds cannot crowd it out */
	if (ctl) {
		char rest[sizeof ctl->note];
		snprintf(rest, sizeof rest, "%s", ctl->note);
		snprintf(ctl->note, sizeof ctl->note, "mode %d ends at E = %.6g: %s after %zu steps",
		         o->mode, rest_energy(r, p.x), why, step);
		note_add(ctl, "%s", rest);
	}
done:
	dps_integ_free(c.in, ctl);
	if (st != DPS_OK && st != DPS_EINTERRUPTED) {
		dps_table_free(t);
		dps_table_free(ev);
		return st;
	}
	*out = t;
	if (fold_out)
		*fold_out = ev;
	else
		dps_table_free(ev);
	return st;
}
