/* follow.c: the follower of the NNM families (family.h): pseudo-arclength
 * continuation of a residual given as a hook, from a seed, in steps of a
 * predictor and a corrector; each step checked for the ends of the family
 * and for its events (folds, stability changes), the output landed exactly
 * on requested A1, A2 or E. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/control.h"
#include "core/family.h"
#include "core/floquet.h"
#include "core/gauss.h"
#include "core/roots.h"
#include "core/variational.h"

/* Newton stops when the correction that the orbit's own check would still
 * make is below CONT_XTOL, in A1 and A2 each relative to its size
 * (dps_fam_scales) and in T/T_lin: the integration at the default
 * tolerances is good to ~1e-12 relative.  The check (one run of the orbit
 * alone, the run that gives its row) is tried once the last correction is
 * below CONT_NEAR, where the next one is ~its square.  Where the residual's
 * rounding noise (different step sequences for nearby starts) over its
 * sensitivity keeps the corrections above CONT_XTOL, they stop shrinking:
 * then the point is taken if they are below CONT_XTOL_NOISE, with that
 * much error (measured: 4e-10 at the start of mode 1 of mu = 1, lambda =
 * 1e3, where omega2/omega1 = 41 and the quarter period is 40 time units).
 * The last correction is then only the size of the noise, not the error:
 * over 204 single points of mode 1 at the rods (1, 1e3), (1e3, 1e3), (0.1,
 * 1e3), (0.01, 1e3), (0.3, 1e3), (1e3, 1e-3), A1 = 1e-6 .. 1e-3, against
 * the long-double reference, the error was 0.2 to 190 times it, never more
 * than CONT_NOISE_ERR times it at an error above 1e-10: the row's estimate
 * is that multiple, so that a row whose error may reach the printed digits
 * is warned of (DPS_ROW_ERR_WARN; tests/unit/extreme_test). */
#define CONT_XTOL 1e-11
#define CONT_NEAR 1e-6
#define CONT_XTOL_NOISE 1e-9
#define CONT_NOISE_ERR 3.0
#define CONT_MAXITER 10
/* A correction taking more than CONT_EASY iterations keeps the step; one
 * taking at most that grows it by CONT_GROW, up to DPS_CONT_DS_MAX. */
#define CONT_EASY 3
#define CONT_GROW 1.5
#define CONT_DS_MIN 1e-7
/* A step whose tangent turns by more than acos(CONT_COS_MIN), or whose
 * corrector moves farther than the step, may have jumped to another
 * family: it is retried at half the step. */
#define CONT_COS_MIN 0.9
/* A seed below this amplitude is followed in its own direction (cont_seed). */
#define CONT_SEED_TANGENT_AMP 1e-6
/* An amplitude this close to pi is the upright rod: the family ends. */
#define CONT_AMPLITUDE_MAX (DPS_PI - 1e-3)
/* A normal mode vibrates at one frequency: the family ends where phi or
 * psi has less than this fraction of its mean square in the fundamental,
 * most of it in higher harmonics (an internal resonance k:1, or a light
 * coordinate driven by the other's harmonics). */
#define CONT_FUNDAMENTAL_MIN 0.5

/* x = (A1, A2, T/T_lin), or the half-turn hook's (A1, A2, V2, T/T_lin)
 * (family.h, extra); the last equation of Newton's system: a hyperplane
 * n . x = v (coord >= 0 when it is x[coord] = v) or the energy. */
typedef enum { CON_LINEAR, CON_ENERGY } con_kind;
typedef struct {
	con_kind kind;
	double n[DPS_FAM_NMAX];
	int coord;
	double v;      /* CON_ENERGY: E(A1, A2) at rest (Eq. 8) = v */
} constraint;

static constraint on_coord(int j, double v)
{
	constraint k = {.kind = CON_LINEAR, .coord = j, .v = v};
	k.n[j] = 1;
	return k;
}

/* Events one step can add: 3 folds, the unit circle, -1 and the p:q of
 * 3 <= q <= DPS_CONT_QMAX (22 at 12). */
#define CONT_STEP_EVENTS 32

typedef struct {
	const dps_rods *r;
	const dps_fam_residual *res;  /* the condition followed and the orbit's check */
	int n;              /* its unknowns, 3 + res->extra: x[n - 1] = T / Tlin */
	dps_integ *mono;    /* DPS_TANGENT_DIM, for the multipliers; NULL when shooting */
	dps_control *ctl;
	double Tlin;        /* x[n - 1] = T / Tlin */
	int shooting;       /* dps_nnm's rules (family.h) */
	dps_status st;      /* an integrator failure or interruption, else DPS_OK */
	double worst;       /* the largest error estimate of a row, and its A1 */
	double worst_A1;
	double worst_trivial;   /* the largest trivial-pair residual of a row (family.h) */
	size_t missed;          /* landings that failed */
	int qmax;           /* o->qmax: the multiplier events asked for */
	int halfmap;        /* qmax and a symmetric residual: each point's zh */
	double ztarget;     /* the z of the multiplier event being located */
	/* the arclength of each event the step being looked at has added
	 * (rows step_n0 on), to list them in the order the family meets them */
	size_t step_n0;
	double step_s[CONT_STEP_EVENTS];
} cont;

typedef struct {
	double x[DPS_FAM_NMAX], t[DPS_FAM_NMAX], s;
	double err;             /* the error Newton leaves, in the norm of CONT_XTOL */
	dps_fam_orbit o;
	dps_floquet f;
	double zh;              /* c->halfmap: tr(S P) - 2 (family.h, symmetric); else NAN */
} cont_point;

void dps_fam_start(int origin, const double x[3], double y[4])
{
	const int v = origin ? 2 : 0;
	y[0] = y[1] = y[2] = y[3] = 0;
	y[v] = x[0];
	y[v + 1] = x[1];
}

/* The state x starts from, and its derivative by x[0] .. x[n - 2] (4 x (n
 * - 1), row-major): at rest at (A1, A2), or the hook's (family.h, start). */
#define CONT_DY (4 * (DPS_FAM_NMAX - 1))
static void start_state(const cont *c, const double x[], double y[4], double dy[CONT_DY])
{
	if (c->res->start) {
		c->res->start(c->res->ud, x, y, dy);
		return;
	}
	const double y0[4] = {x[0], x[1], 0, 0}, d0[8] = {1, 0, 0, 1, 0, 0, 0, 0};
	memcpy(y, y0, sizeof y0);
	memcpy(dy, d0, sizeof d0);
}

/* The energy of x's orbit: Eq. (8) from rest, Eqs. (1)-(2) from the hook's start. */
static double orbit_energy(const cont *c, const double x[])
{
	double y[4], dy[CONT_DY];
	start_state(c, x, y, dy);
	return dps_energy(c->r, y);
}

/* grad E by x[0] .. x[n - 2] */
static void orbit_energy_gradient(const cont *c, const double x[], double g2[DPS_FAM_NMAX - 1])
{
	double y[4], dy[CONT_DY], g[4];
	const int w = c->n - 1;
	start_state(c, x, y, dy);
	dps_energy_gradient(c->r, y, g);
	for (int j = 0; j < w; j++)
		g2[j] = g[0] * dy[j] + g[1] * dy[w + j] + g[2] * dy[2 * w + j] + g[3] * dy[3 * w + j];
}

/* x[0], x[1] are the start's velocities (an origin or rotation hook), not angles */
static int velocities(const cont *c)
{
	return c->res->start && c->n == 3;
}

double dps_fam_scale(const double x[3])
{
	return fmin(1.0, fmax(fabs(x[0]), fabs(x[1])));
}

void dps_fam_scales(const double x[3], double s[2])
{
	const double least = DPS_FAM_SCALE_FLOOR * dps_fam_scale(x);
	for (int k = 0; k < 2; k++)
		s[k] = fmin(1.0, fmax(fabs(x[k]), least));
}

/* x[0], x[1] angles below pi, or the hook's start's velocities, the
 * half-turn hook's x[2] a velocity too (family.h) */
static int in_range(const cont *c, const double x[])
{
	const double top = velocities(c) ? DPS_VELOCITY_MAX : DPS_PI, T = x[c->n - 1];
	for (int j = 0; j < c->n; j++)
		if (!isfinite(x[j]))
			return 0;
	if (c->n == 4 && !(fabs(x[2]) < DPS_VELOCITY_MAX))
		return 0;
	return fabs(x[0]) < top && fabs(x[1]) < top && T > 0 && T < 2.0 * DPS_CONT_PERIOD_MAX
	       && dps_fam_scale(x) > 0;
}

/* The sizes of G and DG: n - 1 values, (n - 1) x n */
#define CONT_NG (DPS_FAM_NMAX - 1)
#define CONT_NDG (CONT_NG * DPS_FAM_NMAX)

/* The hook's residual and check, c->st set when they fail. */
static int cont_residual(cont *c, const double x[], double G[CONT_NG], double DG[CONT_NDG])
{
	return c->res->residual(c->res->ud, x, G, DG, &c->st);
}

static int cont_check(cont *c, const double x[], dps_fam_orbit *o)
{
	return c->res->check(c->res->ud, x, o, &c->st);
}

/* The null vector of the (n - 1) x n DG, unit: for n = 3 the cross
 * product of its rows, for n = 4 their generalised cross product (the
 * cofactors: t_j = (-1)^j det of DG without column j). */
static void null_tangent(int n, const double DG[CONT_NDG], double t[DPS_FAM_NMAX])
{
	if (n == 3) {
		t[0] = DG[1] * DG[5] - DG[2] * DG[4];
		t[1] = DG[2] * DG[3] - DG[0] * DG[5];
		t[2] = DG[0] * DG[4] - DG[1] * DG[3];
	} else
		for (int j = 0; j < 4; j++) {
			int c[3], k = 0;
			for (int i = 0; i < 4; i++)
				if (i != j)
					c[k++] = i;
			const double *r0 = DG, *r1 = DG + 4, *r2 = DG + 8;
			const double d = r0[c[0]] * (r1[c[1]] * r2[c[2]] - r1[c[2]] * r2[c[1]])
			                 - r0[c[1]] * (r1[c[0]] * r2[c[2]] - r1[c[2]] * r2[c[0]])
			                 + r0[c[2]] * (r1[c[0]] * r2[c[1]] - r1[c[1]] * r2[c[0]]);
			t[j] = j % 2 ? -d : d;
		}
	double s = 0;
	for (int i = 0; i < n; i++)
		s += t[i] * t[i];
	s = sqrt(s);
	for (int i = 0; i < n; i++)
		t[i] /= s;
}

/* The Newton correction b at x from the residual G, its Jacobian DG and
 * the constraint (the last row); -1 when the system is singular. */
static int newton_correction(const cont *c, const double x[], const double *G,
                             const double DG[CONT_NDG], const constraint *k, double b[DPS_FAM_NMAX])
{
	const int n = c->n;
	double A[DPS_FAM_NMAX * DPS_FAM_NMAX];
	for (int i = 0; i < (n - 1) * n; i++)
		A[i] = DG[i];
	for (int i = 0; i < n - 1; i++)
		b[i] = -G[i];
	double *last = A + (n - 1) * n;
	if (k->kind == CON_LINEAR) {
		double v = 0;
		for (int j = 0; j < n; j++) {
			last[j] = k->n[j];
			v += k->n[j] * x[j];
		}
		b[n - 1] = k->v - v;
	} else {
		double g[DPS_FAM_NMAX - 1];
		orbit_energy_gradient(c, x, g);
		for (int j = 0; j < n - 1; j++)
			last[j] = g[j];
		last[n - 1] = 0;
		b[n - 1] = k->v - orbit_energy(c, x);
	}
	return dps_gauss(n, A, b, NULL);
}

/* |b| with A1 and A2 each relative to its own size (dps_fam_scales), the
 * rest absolute. */
static double scaled_norm(const cont *c, const double x[], const double b[])
{
	double s[2];
	dps_fam_scales(x, s);
	double r = fmax(fmax(fabs(b[0]) / s[0], fabs(b[1]) / s[1]), fabs(b[2]));
	for (int j = 3; j < c->n; j++)
		r = fmax(r, fabs(b[j]));
	return r;
}

/* How far the point may be from the family when the residual is off by
 * its error (the hook's err) of each coordinate's size: the Newton
 * system's sensitivity (in the norm of scaled_norm) times that.  Near a
 * fold of the held coordinate it grows as 1/sqrt(distance) (2.8e4 at 1e-9
 * before the fold in A1 of mode 2 of mu = 3, lambda = 0.5, where Newton
 * converges to 1e-12 and yet A2 is off by 1.6e-10; 1 to 10 elsewhere);
 * the error estimate of a row is at least this. */
static double conditioned_err(const cont *c, const double x[], const double DG[CONT_NDG], const constraint *k)
{
	double s[2], kappa = 0;
	dps_fam_scales(x, s);
	for (int m = 0; m < c->n - 1; m++) {
		/* the half-turn hook's third residual, a velocity, of the amplitude's size */
		double G[CONT_NG] = {0}, d[DPS_FAM_NMAX];
		G[m] = m < 2 ? s[m] : dps_fam_scale(x);
		if (newton_correction(c, x, G, DG, k, d) != 0)
			return INFINITY;
		kappa = fmax(kappa, scaled_norm(c, x, d));
	}
	return kappa * c->res->err;
}

/* Newton on the quarter-period condition with the constraint, from p->x;
 * on success p holds the point, its unit tangent (the null vector of DG,
 * the cross product of its rows, up to sign; DG from the last iterate,
 * within CONT_NEAR of the point), its error estimate and its orbit's
 * check, and the iteration count is returned; -1 on failure (c->st says if
 * the integrator failed). */
static int cont_newton(cont *c, cont_point *p, const constraint *k)
{
	double G[CONT_NG], DG[CONT_NDG], b[DPS_FAM_NMAX];
	double *x = p->x, last = INFINITY;
	/* the checked iterate whose check asked for the least correction: where
	 * the residual's noise makes Newton wander (mode 1 of mu = 0.3, lambda =
	 * 1e3 at A1 = 1e-4: its steps stay at 4e-10 while every other iterate's
	 * check asks for 4e-11), it is the point */
	cont_point best;
	double best_next = INFINITY, best_DG[CONT_NDG];
	for (int it = 1; it <= CONT_MAXITER; it++) {
		if (!in_range(c, x))
			return -1;
		if (cont_residual(c, x, G, DG))
			return -1;
		if (newton_correction(c, x, G, DG, k, b))
			return -1;
		/* the convergence test relative to the amplitude, the guard
		 * against a wild step absolute (the landing on an energy near Emin
		 * may double a small amplitude) */
		const double step = scaled_norm(c, x, b);
		double wild = fmax(fabs(b[0]), fmax(fabs(b[1]), fabs(b[2])));
		for (int j = 3; j < c->n; j++)
			wild = fmax(wild, fabs(b[j]));
		/* Newton's steps no longer shrink: the noise; take the best iterate */
		if (best_next < CONT_XTOL_NOISE && step > 0.5 * last)
			break;
		for (int j = 0; j < c->n; j++)
			x[j] += b[j];
		if (k->kind == CON_LINEAR && k->coord >= 0)
			x[k->coord] = k->v;
		if (!(wild < 0.5) || !in_range(c, x))
			return -1;
		if (step < CONT_NEAR) {
			if (cont_check(c, x, &p->o))
				return -1;
			/* the simplified Newton correction the check's residual asks for */
			if (newton_correction(c, x, p->o.G, DG, k, b))
				return -1;
			const double next = scaled_norm(c, x, b);
			/* converged, or no longer converging at the noise */
			if (next < CONT_XTOL || (next < CONT_XTOL_NOISE && next > 0.5 * fmin(step, last))) {
				p->err = fmax(next < CONT_XTOL ? CONT_XTOL : CONT_NOISE_ERR * next,
				              conditioned_err(c, x, DG, k));
				null_tangent(c->n, DG, p->t);
				return it;
			}
			if (next < best_next) {
				best = *p;
				best_next = next;
				memcpy(best_DG, DG, sizeof best_DG);
			}
		}
		last = step;
	}
	if (!(best_next < CONT_XTOL_NOISE))
		return -1;
	*p = best;
	p->err = fmax(CONT_NOISE_ERR * best_next, conditioned_err(c, p->x, best_DG, k));
	null_tangent(c->n, best_DG, p->t);
	return CONT_MAXITER;
}

/* The tangent at p from DG at p itself (cont_newton's is from the last
 * iterate): for locating events on it.  -1 when the integrator failed. */
static double dot(int n, const double a[], const double b[])
{
	double s = 0;
	for (int j = 0; j < n; j++)
		s += a[j] * b[j];
	return s;
}

static void orient(int n, double t[], const double ref[])
{
	if (dot(n, t, ref) < 0)
		for (int j = 0; j < n; j++)
			t[j] = -t[j];
}

static int exact_tangent(cont *c, cont_point *p)
{
	double G[CONT_NG], DG[CONT_NDG], t[DPS_FAM_NMAX];
	if (cont_residual(c, p->x, G, DG))
		return -1;
	null_tangent(c->n, DG, t);
	orient(c->n, t, p->t);
	for (int j = 0; j < c->n; j++)
		p->t[j] = t[j];
	return 0;
}

static int cont_floquet(cont *c, cont_point *p)
{
	p->zh = NAN;
	if (!c->mono)
		return 0;
	double y0[4], dy0[CONT_DY], M[16];
	start_state(c, p->x, y0, dy0);
	c->st = dps_tangent_run(c->mono, y0, c->Tlin * p->x[c->n - 1], c->ctl, M, NULL);
	if (c->st != DPS_OK)
		return -1;
	dps_floquet_of(M, &p->f);
	if (c->halfmap) {
		/* S = -I on (phi, psi, dphi, dpsi): tr(S P) = -tr P */
		c->st = dps_tangent_run(c->mono, y0, 0.5 * c->Tlin * p->x[c->n - 1], c->ctl, M, NULL);
		if (c->st != DPS_OK)
			return -1;
		p->zh = -(M[0] + M[5] + M[10] + M[15]) - 2.0;
	}
	return 0;
}

/* and the half-turn hook's x[2] (family.h, extra) */
static const char *const cont_cols[DPS_FAM_NCOLS + 1] = {
	"A1", "A2", "omega", "period", "E", "s", "fold", "stable", "re1", "im1", "re2", "im2", "z",
	"return_err", "dE", "V2"};

static int cont_emit(cont *c, dps_table *t, const cont_point *p, double folds)
{
	const double T = c->Tlin * p->x[c->n - 1];
	const dps_floquet *f = &p->f;
	const int m = c->mono != NULL;
	double row[DPS_FAM_NCOLS + 1] = {p->x[0], p->x[1], 2.0 * DPS_PI / T, T, orbit_energy(c, p->x),
	                                 p->s, folds, m ? f->stable : NAN, m ? f->re[2] : NAN,
	                                 m ? f->im[2] : NAN, m ? f->re[3] : NAN, m ? f->im[3] : NAN,
	                                 m ? f->z : NAN, p->o.return_err, p->o.dE, p->x[2]};
	/* the characteristic polynomial at the trivial root 2, |z_t - 2| |z_2 - 2|
	 * with z_2 = z + 2 - z_t its other root, over max(1, |z|)^2: |z_t - 2|
	 * / max(1, |z|) where z is far from 2, but not its square root where
	 * the pair is near +1 too (z near 2: 3.8e-6 on a branch whose z was
	 * good to 5e-11) */
	const double zs = fmax(1.0, fabs(f->z));
	const double trivial = m ? fabs(f->z_trivial - 2.0) * fabs(f->z - f->z_trivial) / (zs * zs) : 0;
	if (trivial > c->worst_trivial)
		c->worst_trivial = trivial;
	if (p->err > c->worst) {
		c->worst = p->err;
		c->worst_A1 = p->x[0];
	}
	return dps_table_add_row(t, row);
}

/* The output parameter, and its derivative along the tangent. */
static double param_of(const cont *c, dps_cont_by by, const double x[])
{
	switch (by) {
	case DPS_CONT_A2: return x[1];
	case DPS_CONT_E: return orbit_energy(c, x);
	default: return x[0];
	}
}

static double param_slope(const cont *c, dps_cont_by by, const double x[], const double t[])
{
	if (by != DPS_CONT_E)
		return by == DPS_CONT_A2 ? t[1] : t[0];
	double g[DPS_FAM_NMAX - 1];
	orbit_energy_gradient(c, x, g);
	return dot(c->n - 1, g, t);
}

static const char *const event_cols[DPS_CONT_EV_NCOLS] = {"kind", "A1", "A2", "E", "omega", "err", "p", "q"};

/* An event row, the multiplier exp(2 pi i p/q) (0, 0 for none); one
 * located to worse than DPS_CONT_EVENT_ERR is named in the note. */
static int event_add(cont *c, dps_table *ev, int kind, const cont_point *f, double err, int p, int q)
{
	const double *x = f->x;
	if (err > DPS_CONT_EVENT_ERR)
		dps_note_add(c->ctl, "the event at E = %.6g is located to ~%.0e only", orbit_energy(c, x), err);
	if (!ev)
		return 0;
	double row[DPS_CONT_EV_NCOLS] = {kind, x[0], x[1], orbit_energy(c, x), 2.0 * DPS_PI / (c->Tlin * x[c->n - 1]),
	                                 err, p, q};
	const size_t k = ev->nrows - c->step_n0;
	if (ev->nrows >= c->step_n0 && k < CONT_STEP_EVENTS)
		c->step_s[k] = f->s;
	return dps_table_add_row(ev, row);
}

typedef struct {
	double theta, v;
} landing;

/* Land on every requested value passed on the way from a to b (half-open:
 * (p(a), p(b)]), in the order met, numbering the rows with `folds`.  On
 * the last step, b is the point landed on E = Eend, whose E may miss Eend
 * by a rounding error: Eend itself (not NAN) still counts as reached.
 * fold_end 1 (2) when a (b) is a fold of the parameter: it is quadratic
 * in the arclength there, so a value near the fold's is predicted at the
 * square root of its share of the way from the fold, not in proportion
 * (tester 7: rotate spin="both" at E 1.1e-6 above its fold had one row of
 * two; both predictions sat at the fold, where Newton on E is singular). */
static int cont_land(cont *c, const dps_cont_opts *o, const cont_point *a, const double xb[],
                     double folds, double Eend, int fold_end, dps_table *t)
{
	const double pa = param_of(c, o->by, a->x);
	double pb = param_of(c, o->by, xb);
	if (o->by == DPS_CONT_E && !isnan(Eend) && pb > pa)
		pb = fmax(pb, Eend);
	landing l[64];
	size_t nl = 0;
	for (size_t i = 0; i < o->nat; i++) {
		const double v = o->at[i];
		if (!((pa < v && v <= pb) || (pb <= v && v < pa)) || pb == pa)
			continue;
		/* beyond 64 crossings in one step the rest wait for smaller steps:
		 * the step is at most DPS_CONT_DS_MAX, so that needs a denser list */
		if (nl == sizeof l / sizeof l[0])
			break;
		size_t j = nl++;
		double th = (v - pa) / (pb - pa);
		if (fold_end == 1)
			th = sqrt(th);
		else if (fold_end == 2)
			th = 1.0 - sqrt(1.0 - th);
		while (j > 0 && l[j - 1].theta > th) {
			l[j] = l[j - 1];
			j--;
		}
		l[j] = (landing){th, v};
	}
	for (size_t i = 0; i < nl; i++) {
		cont_point p = *a;
		for (int j = 0; j < c->n; j++)
			p.x[j] = a->x[j] + l[i].theta * (xb[j] - a->x[j]);
		constraint k = o->by == DPS_CONT_E ? (constraint){.kind = CON_ENERGY, .coord = -1, .v = l[i].v}
		                                   : on_coord(o->by == DPS_CONT_A2 ? 1 : 0, l[i].v);
		if (cont_newton(c, &p, &k) < 0) {
			if (c->st != DPS_OK)
				return -1;
			dps_note_add(c->ctl, "Newton failed landing on %g", l[i].v);
			c->missed++;
			continue;
		}
		/* shooting lands only before the fold in A1 that ends it: A1 = v
		 * also cuts the family past the fold */
		orient(c->n, p.t, a->t);
		if (c->shooting && !(p.t[0] > 0))
			continue;
		double dx = 0;
		for (int j = 0; j < c->n; j++)
			dx += (p.x[j] - a->x[j]) * (p.x[j] - a->x[j]);
		p.s = a->s + sqrt(dx);
		if (cont_floquet(c, &p) || cont_emit(c, t, &p, folds))
			return -1;
	}
	return 0;
}

/* What changes sign at an event: the slope of A1, A2 or E along the
 * family (a fold), |z| - 2 (the non-trivial pair at +-1), z - c->ztarget
 * (the pair at exp(+-2 pi i p/q)), zh (the symmetric half map's pair at
 * +-i, M's at -1), or the least fundamental fraction of phi and psi less
 * CONT_FUNDAMENTAL_MIN. */
typedef enum { EV_SLOPE_A1, EV_SLOPE_A2, EV_SLOPE_E, EV_CIRCLE, EV_TARGET, EV_HALF, EV_HARMONIC } cont_event;

static double event_value(cont *c, cont_event e, const cont_point *pt)
{
	static const dps_cont_by by[3] = {DPS_CONT_A1, DPS_CONT_A2, DPS_CONT_E};
	switch (e) {
	case EV_CIRCLE: return fabs(pt->f.z) - 2.0;
	case EV_TARGET: return pt->f.z - c->ztarget;
	case EV_HALF: return pt->zh;
	case EV_HARMONIC: return fmin(pt->o.p1[0], pt->o.p1[1]) - CONT_FUNDAMENTAL_MIN;
	default: return param_slope(c, by[e], pt->x, pt->t);
	}
}

static int changes_sign(double d0, double d1)
{
	return (d0 > 0 && d1 <= 0) || (d0 < 0 && d1 >= 0);
}

/* The point of the family between a and b (arclength ds apart, b found from
 * a along a's tangent) where event e changes sign: regula falsi (roots.h)
 * on the arclength from a, each trial corrected onto the family, to
 * CONT_XTOL in arclength or CONT_LOCATE_ITER trials.  On a failed
 * correction the last bracket's secant estimate stays (off the family by
 * O(ds^2)).  *err: how far along the family the event may be from the
 * point: the event value's noise (from a second correction of the point,
 * started 1e-7 away) over its slope, or the last bracket if wider (an
 * event that is nearly flat along the family is located only that well;
 * measured over the folds of tests/unit: 1e-15 to 1.4e-11).  Returns -1
 * only when the integrator failed. */
#define CONT_LOCATE_ITER 30
static int cont_locate(cont *c, cont_event e, const cont_point *a0, const cont_point *b0, double ds,
                       cont_point *at, double *err)
{
	/* a fold is where a tangent component vanishes: every tangent from DG
	 * at its own point */
	const int slope = e == EV_SLOPE_A1 || e == EV_SLOPE_A2 || e == EV_SLOPE_E;
	const int multiplier = e == EV_CIRCLE || e == EV_TARGET || e == EV_HALF;
	cont_point a = *a0, b = *b0;
	if (slope && (exact_tangent(c, &a) || exact_tangent(c, &b)))
		return -1;
	dps_illinois br;
	dps_illinois_init(&br, 0, event_value(c, e, &a), ds, event_value(c, e, &b));
	*at = b;
	*err = ds;
	for (int it = 0; it < CONT_LOCATE_ITER; it++) {
		const double sg = dps_illinois_next(&br);
		cont_point q = a;
		constraint k = {.kind = CON_LINEAR, .coord = -1};
		for (int j = 0; j < c->n; j++) {
			k.n[j] = a.t[j];
			q.x[j] = a.x[j] + sg * a.t[j];
		}
		k.v = dot(c->n, a.t, q.x);
		const double sec = sg / ds;
		for (int j = 0; j < c->n; j++)
			at->x[j] = a.x[j] + sec * (b.x[j] - a.x[j]);
		at->s = a.s + sg;
		if (cont_newton(c, &q, &k) < 0)
			return c->st != DPS_OK ? -1 : 0;
		orient(c->n, q.t, a.t);
		if ((slope && exact_tangent(c, &q)) || (multiplier && cont_floquet(c, &q)))
			return -1;
		q.s = a.s + sg;
		*at = q;
		const double fg = event_value(c, e, &q);
		const double width = dps_illinois_width(&br);
		if (fg == 0 || width < CONT_XTOL || it + 1 == CONT_LOCATE_ITER) {
			cont_point r = q;
			for (int j = 0; j < c->n; j++)
				r.x[j] = q.x[j] * (1 + 1e-7 * (j + 1));
			const double slp = fabs(br.fb - br.fa) / width;
			*err = width;
			if (cont_newton(c, &r, &k) > 0) {
				orient(c->n, r.t, a.t);
				if ((slope && exact_tangent(c, &r)) || (multiplier && cont_floquet(c, &r)))
					return -1;
				*err = fmax(*err, (fabs(event_value(c, e, &r) - fg) + fabs(fg)) / slp);
			} else if (c->st != DPS_OK)
				return -1;
			break;
		}
		dps_illinois_update(&br, sg, fg);
	}
	return 0;
}

/* The predictor from p at arclength sigma: along the tangent, bent by the
 * curvature the previous point r shows (the quadratic through r with p's
 * tangent at p), or the tangent alone without r. */
typedef struct {
	int n;
	double x[DPS_FAM_NMAX], t[DPS_FAM_NMAX], c2[DPS_FAM_NMAX];
} predictor;

static void predictor_of(int n, const cont_point *p, const cont_point *r, predictor *pr)
{
	const double sr = r ? r->s - p->s : 0;
	pr->n = n;
	for (int j = 0; j < n; j++) {
		pr->x[j] = p->x[j];
		pr->t[j] = p->t[j];
		pr->c2[j] = sr < 0 ? (r->x[j] - p->x[j] - sr * p->t[j]) / (sr * sr) : 0;
	}
}

static void predict(const predictor *pr, double sigma, double x[])
{
	for (int j = 0; j < pr->n; j++)
		x[j] = pr->x[j] + sigma * (pr->t[j] + sigma * pr->c2[j]);
}

/* The arclength at which the predicted A1 is a (0 < sigma <= dsmax, A1
 * rising along the way), or 0 when there is none. */
static double predict_landing(const predictor *pr, double a, double dsmax)
{
	const double d = a - pr->x[0], t0 = pr->t[0], c = pr->c2[0];
	if (!(d > 0) || !(t0 > 0))
		return 0;
	double sg = d / t0;
	for (int it = 0; it < 4; it++) {
		const double dd = 2.0 * c * sg + t0;
		if (!(dd > 0))
			return 0;
		sg -= (sg * (t0 + c * sg) - d) / dd;
	}
	return sg > 0 && sg <= dsmax && 2.0 * c * sg + t0 > 0 ? sg : 0;
}

/* Where A1 rises steadily (t0 >= CONT_HERMITE_T0 at p and at the point r
 * before it) the family is a graph over A1 there, and the cubic that
 * matches x and dx/dA1 = t/t0 at r and p predicts x at A1 = a to O(h^4),
 * h the step in A1 (the quadratic in the arclength only to O(h^3)): a
 * landing then needs one Newton correction, not two.  0 when not so. */
#define CONT_HERMITE_T0 0.2
static int predict_hermite(int n, const cont_point *p, const cont_point *r, double a, double x[])
{
	const double h = p->x[0] - r->x[0], xi = a - p->x[0];
	if (!(p->t[0] >= CONT_HERMITE_T0 && r->t[0] >= CONT_HERMITE_T0 && h > 0 && xi > 0))
		return 0;
	for (int j = 0; j < n; j++) {
		const double mp = p->t[j] / p->t[0], mr = r->t[j] / r->t[0];
		/* x(xi) = p + xi mp + al xi^2 + be xi^3 through r at xi = -h */
		const double D = r->x[j] - p->x[j] + h * mp, E = mr - mp;
		const double be = (E + 2.0 * D / h) / (h * h), al = D / (h * h) + be * h;
		x[j] = p->x[j] + xi * (mp + xi * (al + xi * be));
	}
	x[0] = a;
	return 1;
}

const char *dps_fam_end_string(const dps_fam_result *e, char *buf, size_t n)
{
	switch (e->why) {
	case DPS_FAM_ENERGY: snprintf(buf, n, "energy reached"); break;
	case DPS_FAM_PERIOD: snprintf(buf, n, "period blow-up near a separatrix"); break;
	case DPS_FAM_AMPLITUDE: snprintf(buf, n, "amplitude reached pi"); break;
	case DPS_FAM_HARMONIC:
		snprintf(buf, n, "%s has most power in overtones (mostly harmonic %d)", e->coord ? "psi" : "phi",
		         e->harmonic);
		break;
	case DPS_FAM_FOLD_A1: snprintf(buf, n, "fold in A1"); break;
	case DPS_FAM_STEP: snprintf(buf, n, "step too small"); break;
	case DPS_FAM_DONE: snprintf(buf, n, "every requested point reached"); break;
	case DPS_FAM_MEETS: snprintf(buf, n, "back at the family it splits off"); break;
	default: snprintf(buf, n, "step limit"); break;
	}
	return buf;
}

void dps_fam_note_ends(dps_control *ctl, const char *const name[2], int digits, const dps_fam_result e[2])
{
	if (!ctl)
		return;
	char why[2][100];
	dps_note_clear(ctl);
	dps_note_add(ctl, "%s ends at E = %.*g (%s); %s ends at E = %.*g (%s)", name[0], digits, e[0].E,
	             dps_fam_end_string(&e[0], why[0], sizeof why[0]), name[1], digits, e[1].E,
	             dps_fam_end_string(&e[1], why[1], sizeof why[1]));
}

/* Progress once per row found, for shooting. */
static void report_rows(dps_control *ctl, const dps_table *t, size_t n, size_t *reported)
{
	for (; ctl && ctl->progress && *reported < t->nrows; ++*reported)
		ctl->progress(ctl->ud, *reported + 1, n);
}

/* A candidate end inside a step: the earliest along the family wins (1
 * when p does). */
static int end_candidate(int *have, cont_point *end, dps_fam_end *why, const cont_point *p,
                         dps_fam_end w)
{
	if (*have && p->s >= end->s)
		return 0;
	*end = *p;
	*why = w;
	*have = 1;
	return 1;
}

/* The step from p (prev the point before it, or NULL) into q: onto the
 * next requested A1 (shooting, *landed = 1) when the prediction reaches it
 * within ds, else ds along the family; *sg is its arclength.  Returns
 * Newton's iterations when the step is taken, 0 when it is to be retried
 * at half the step (Newton failed, or the tangent turned or the corrector
 * moved too far: another family may be near), -1 when the integrator
 * failed (c->st). */
static int cont_step(cont *c, const dps_cont_opts *o, size_t nrows, const cont_point *p,
                     const cont_point *prev, double ds, cont_point *q, double *sg, int *landed)
{
	predictor pr;
	predictor_of(c->n, p, prev, &pr);
	*q = *p;
	double sg_land = 0;
	if (c->shooting && nrows < o->nat) {
		const double a = o->at[nrows];
		if (prev && predict_hermite(c->n, p, prev, a, q->x)) {
			double d2 = 0;
			for (int j = 0; j < c->n; j++)
				d2 += (q->x[j] - p->x[j]) * (q->x[j] - p->x[j]);
			sg_land = sqrt(d2);
			if (!(sg_land <= ds))
				sg_land = 0;
		} else if ((sg_land = predict_landing(&pr, a, ds)) > 0)
			predict(&pr, sg_land, q->x);
	}
	*landed = sg_land > 0;
	*sg = *landed ? sg_land : ds;
	if (!*landed)
		predict(&pr, *sg, q->x);
	constraint k = {.kind = CON_LINEAR, .coord = -1};
	if (*landed)
		k = on_coord(0, o->at[nrows]);
	else {
		for (int j = 0; j < c->n; j++)
			k.n[j] = p->t[j];
		k.v = dot(c->n, p->t, q->x);
	}
	double xp[DPS_FAM_NMAX];
	memcpy(xp, q->x, sizeof xp);
	const int it = cont_newton(c, q, &k);
	if (it < 0 && c->st != DPS_OK)
		return -1;
	double cosang = 0, moved = 0;
	if (it > 0) {
		orient(c->n, q->t, p->t);
		for (int j = 0; j < c->n; j++) {
			cosang += q->t[j] * p->t[j];
			moved += (q->x[j] - xp[j]) * (q->x[j] - xp[j]);
		}
	}
	if (it < 0 || cosang < CONT_COS_MIN || sqrt(moved) > *sg)
		return 0;
	q->s = p->s + *sg;
	return cont_floquet(c, q) ? -1 : it;
}

/* The ends inside the step from p to q (arclength sg): the first fold in
 * A1 (shooting), the loss of the fundamental, Eend; the earliest along the
 * family replaces q, with its reason in *why and how well it is located
 * in *err.  1 when the family ends there, 0 when it goes on, -1 when the
 * integrator failed (c->st). */
static int cont_ends(cont *c, const cont_point *p, cont_point *q, double sg, double Eend,
                     dps_fam_end *why, double *err)
{
	int have_end = 0;
	cont_point end;
	const cont_event ends[2] = {EV_SLOPE_A1, EV_HARMONIC};
	for (int i = !c->shooting; i < 2; i++)
		if (changes_sign(event_value(c, ends[i], p), event_value(c, ends[i], q))) {
			cont_point f;
			double ferr;
			if (cont_locate(c, ends[i], p, q, sg, &f, &ferr))
				return -1;
			if (end_candidate(&have_end, &end, why, &f, i ? DPS_FAM_HARMONIC : DPS_FAM_FOLD_A1))
				*err = ferr;
		}
	if (orbit_energy(c, q->x) >= Eend) {
		/* the point exactly at Eend */
		const constraint ke = {.kind = CON_ENERGY, .coord = -1, .v = Eend};
		const double ea = orbit_energy(c, p->x), eb = orbit_energy(c, q->x);
		const double th = (Eend - ea) / (eb - ea);
		cont_point en = *q;
		for (int j = 0; j < c->n; j++)
			en.x[j] = p->x[j] + th * (q->x[j] - p->x[j]);
		if (cont_newton(c, &en, &ke) > 0 && cont_floquet(c, &en) == 0) {
			orient(c->n, en.t, p->t);
			en.s = p->s + th * sg;
		} else if (c->st != DPS_OK)
			return -1;
		else
			en = *q;
		if (end_candidate(&have_end, &end, why, &en, DPS_FAM_ENERGY))
			*err = 0;
	}
	if (have_end)
		*q = end;
	return have_end;
}

static int gcd(int a, int b)
{
	return b ? gcd(b, a % b) : a;
}

/* The multiplier events qmax asks for from p to q into ev: the pair at
 * exp(+-2 pi i p/q), z = 2 cos(2 pi p/q), 0 < p/q < 1/2 in lowest terms,
 * 3 <= q <= qmax, and where zh changes sign.  -1 when the integrator
 * failed or the table is out of memory (c->st). */
static int cont_multipliers(cont *c, const cont_point *p, const cont_point *q, dps_table *ev)
{
	for (int b = 3; b <= c->qmax; b++)
		for (int a = 1; 2 * a < b; a++) {
			c->ztarget = 2.0 * cos(2.0 * DPS_PI * a / b);
			if (gcd(a, b) != 1 || !changes_sign(event_value(c, EV_TARGET, p), event_value(c, EV_TARGET, q)))
				continue;
			cont_point f;
			double err;
			if (cont_locate(c, EV_TARGET, p, q, q->s - p->s, &f, &err))
				return -1;
			if (event_add(c, ev, DPS_CONT_EV_RESONANCE, &f, err, a, b)) {
				c->st = DPS_ENOMEM;
				return -1;
			}
		}
	if (c->halfmap && changes_sign(p->zh, q->zh)) {
		cont_point f;
		double err;
		if (cont_locate(c, EV_HALF, p, q, q->s - p->s, &f, &err))
			return -1;
		if (event_add(c, ev, DPS_CONT_EV_DOUBLING, &f, err, 1, 2)) {
			c->st = DPS_ENOMEM;
			return -1;
		}
		dps_note_add(c->ctl, "the pair passes -1 at E = %.6g", orbit_energy(c, f.x));
	}
	return 0;
}

/* The rows ev got from c->step_n0 on, the events of one step found kind
 * by kind, in the order the family meets them, by their arclength (bif
 * lists them so: two resonances in one step came in the order of q).
 * Events at the same place (a fold in E and its multiplier at +1, both
 * located to ~1e-11) keep the order of kinds. */
static void events_in_order(cont *c, dps_table *ev)
{
	const size_t n0 = c->step_n0, n = ev->nrows - n0, w = ev->ncols;
	if (ev->nrows < n0 || n < 2 || n > CONT_STEP_EVENTS)
		return;
	double *d = ev->data + n0 * w, row[DPS_CONT_EV_NCOLS];
	for (size_t i = 1; i < n; i++) {
		const double key = c->step_s[i], near = 1e-9 * fmax(1, fabs(key));
		size_t j = i;
		while (j > 0 && c->step_s[j - 1] > key + near)
			j--;
		if (j == i)
			continue;
		memcpy(row, d + i * w, w * sizeof *d);
		memmove(d + (j + 1) * w, d + j * w, (i - j) * w * sizeof *d);
		memcpy(d + j * w, row, w * sizeof *d);
		memmove(c->step_s + j + 1, c->step_s + j, (i - j) * sizeof *c->step_s);
		c->step_s[j] = key;
	}
}

/* The events from p to q into ev (may be NULL) and the note: folds in
 * A1, A2, E (not when shooting) and where the non-trivial Floquet pair
 * leaves or rejoins the unit circle.  1 when the output parameter of
 * foldby folds, at *fold_at; 0 when not; -1 when the integrator failed or
 * the table is out of memory (c->st). */
static int cont_events(cont *c, dps_cont_by foldby, const cont_point *p, const cont_point *q,
                       dps_table *ev, cont_point *fold_at)
{
	int fold_here = 0;
	c->step_n0 = ev ? ev->nrows : 0;
	*fold_at = *q;
	for (int kp = EV_SLOPE_A1; kp <= EV_SLOPE_E && !c->shooting; kp++) {
		if (!changes_sign(event_value(c, kp, p), event_value(c, kp, q)))
			continue;
		cont_point f;
		double err;
		if (cont_locate(c, kp, p, q, q->s - p->s, &f, &err))
			return -1;
		/* EV_SLOPE_A1, A2, E are DPS_CONT_A1, A2, E less one, and
		 * DPS_CONT_EV_FOLD_A1, A2, E in that order */
		if (event_add(c, ev, DPS_CONT_EV_FOLD_A1 + kp, &f, err, 0, 0)) {
			c->st = DPS_ENOMEM;
			return -1;
		}
		if (kp == EV_SLOPE_E)
			dps_note_add(c->ctl, "fold in E at E = %.6g, %s1 = %.6g", orbit_energy(c, f.x), velocities(c) ? "V" : "A",
			             f.x[0]);
		else
			dps_note_add(c->ctl, "fold in %s%d at %s%d = %.6g, E = %.6g", velocities(c) ? "V" : "A", kp + 1,
			             velocities(c) ? "V" : "A", kp + 1, f.x[kp], orbit_energy(c, f.x));
		if ((dps_cont_by)(kp + 1) == foldby) {
			fold_here = 1;
			*fold_at = f;
		}
	}
	if (c->mono && p->f.stable != q->f.stable) {
		cont_point f;
		double err;
		if (cont_locate(c, EV_CIRCLE, p, q, q->s - p->s, &f, &err))
			return -1;
		const int plus = (q->f.stable ? p->f.z : q->f.z) > 0;
		const int kind = q->f.stable ? (plus ? DPS_CONT_EV_STABLE_PLUS : DPS_CONT_EV_STABLE_MINUS)
		                             : (plus ? DPS_CONT_EV_UNSTABLE_PLUS : DPS_CONT_EV_UNSTABLE_MINUS);
		if (event_add(c, ev, kind, &f, err, !plus, plus ? 1 : 2)) {
			c->st = DPS_ENOMEM;
			return -1;
		}
		dps_note_add(c->ctl, q->f.stable ? "stable again at E = %.6g (%+g)" : "unstable from E = %.6g (through %+g)",
		             orbit_energy(c, f.x), plus ? 1.0 : -1.0);
	}
	if (cont_multipliers(c, p, q, ev))
		return -1;
	if (ev)
		events_in_order(c, ev);
	return fold_here;
}

/* The rows of the step from p to q: every point (DPS_CONT_STEPS), the
 * landing of shooting, or the requested values passed, on each side of a
 * fold of the output parameter at fold_at.  Elast: Eend when q is the
 * point landed on it.  -1 when the integrator failed (c->st) or the table
 * is out of memory. */
static int cont_output(cont *c, const dps_cont_opts *o, const cont_point *p, const cont_point *q,
                       int landed, int ended, const cont_point *fold_at, int fold_here, double Elast,
                       double *folds, dps_table *t)
{
	if (o->by == DPS_CONT_STEPS) {
		*folds += fold_here;
		return cont_emit(c, t, q, *folds);
	}
	if (c->shooting && landed && !ended)
		return cont_emit(c, t, q, 0);
	if (fold_here) {
		/* the parameter turns inside the step: land on each side */
		const int fail = cont_land(c, o, p, fold_at->x, *folds, NAN, 2, t)
		                 || cont_land(c, o, fold_at, q->x, *folds + 1, Elast, 1, t);
		++*folds;
		return fail ? -1 : 0;
	}
	return cont_land(c, o, p, q->x, *folds, Elast, 0, t);
}

/* Follow from p (on the family, its tangent oriented) until an end:
 * *e filled but for its x, E, steps and worst.  Returns DPS_OK, or why
 * the follower stopped short (interrupted, integrator, memory). */
static dps_status cont_loop(cont *c, const dps_cont_opts *o, double Eend, cont_point *p, dps_table *t,
                            dps_table *ev, dps_fam_result *e)
{
	const dps_cont_by foldby = o->by == DPS_CONT_STEPS ? DPS_CONT_A1 : o->by;
	double folds = 0, ds = o->ds;
	cont_point prev;
	int have_prev = 0;
	size_t reported = 0;   /* shooting: the rows progress was told of */
	e->why = DPS_FAM_LIMIT;
	for (e->steps = 0; e->steps < o->maxsteps; e->steps++) {
		if (dps_interrupted(c->ctl))
			return DPS_EINTERRUPTED;
		if (c->shooting && t->nrows == o->nat) {
			report_rows(c->ctl, t, o->nat, &reported);
			e->why = DPS_FAM_DONE;
			break;
		}
		cont_point q;
		double sg;
		int landed;
		const int it = cont_step(c, o, t->nrows, p, have_prev ? &prev : NULL, ds, &q, &sg, &landed);
		if (it < 0)
			return c->st;
		if (it == 0) {
			ds = fmin(ds, sg) * 0.5;
			if (ds < CONT_DS_MIN) {
				e->why = DPS_FAM_STEP;
				break;
			}
			continue;
		}
		dps_fam_end why = DPS_FAM_ENERGY;
		double end_err = 0;
		const int ended = cont_ends(c, p, &q, sg, Eend, &why, &end_err);
		if (ended < 0)
			return c->st;
		cont_point fold_at;
		const int fold_here = cont_events(c, foldby, p, &q, ev, &fold_at);
		if (fold_here < 0)
			return c->st;
		const double Elast = ended && why == DPS_FAM_ENERGY ? Eend : NAN;
		if (cont_output(c, o, p, &q, landed, ended, &fold_at, fold_here, Elast, &folds, t))
			return c->st != DPS_OK ? c->st : DPS_ENOMEM;
		prev = *p;
		have_prev = 1;
		*p = q;
		/* shooting: once per requested point found */
		if (c->ctl && c->ctl->progress && !c->shooting)
			c->ctl->progress(c->ctl->ud, e->steps + 1, o->maxsteps);
		if (c->shooting)
			report_rows(c->ctl, t, o->nat, &reported);
		if (ended) {
			e->why = why;
			e->err = end_err;
			break;
		}
		if (p->x[c->n - 1] > DPS_CONT_PERIOD_MAX) {
			e->why = DPS_FAM_PERIOD;
			break;
		}
		if (c->res->meets && c->res->meets(c->res->ud, p->x)) {
			e->why = DPS_FAM_MEETS;
			break;
		}
		if (!velocities(c) && (fabs(p->x[0]) > CONT_AMPLITUDE_MAX || fabs(p->x[1]) > CONT_AMPLITUDE_MAX)) {
			e->why = DPS_FAM_AMPLITUDE;
			break;
		}
		if (it <= CONT_EASY)
			ds = fmin(ds * CONT_GROW, DPS_CONT_DS_MAX);
	}
	return DPS_OK;
}

dps_status dps_cont_begin(const dps_rods *r, const dps_cont_opts *o, int shooting, dps_control *ctl,
                          dps_table **out, dps_table **fold_out, double *Eend)
{
	*out = NULL;
	if (fold_out)
		*fold_out = NULL;
	dps_control_begin(ctl);
	if (dps_rods_check(r) != DPS_OK || (o->mode != 1 && o->mode != 2) || !(o->ds > 0)
	    || !isfinite(o->ds) || o->maxsteps == 0 || (o->by != DPS_CONT_STEPS && (!o->at || o->nat == 0))
	    || (shooting && o->by != DPS_CONT_A1) || o->qmax < 0 || o->qmax > DPS_CONT_QMAX)
		return DPS_EPARAM;
	dps_levels lv;
	dps_levels_of(r, &lv);
	*Eend = isnan(o->Eend) ? dps_levels_saddle(&lv) : o->Eend;
	if (!(*Eend > lv.Emin && (*Eend <= lv.Emax || (o->above_emax && isfinite(*Eend)))))
		return DPS_EPARAM;
	for (size_t i = 0; o->by != DPS_CONT_STEPS && i < o->nat; i++)
		if (!isfinite(o->at[i]) || (shooting && (!(o->at[i] > 0) || (i > 0 && !(o->at[i] > o->at[i - 1])))))
			return DPS_EPARAM;
	return DPS_OK;
}

/* The seed corrected onto the family into p, its tangent along seed->t;
 * -1 when Newton fails there (c->st says if the integrator failed). */
static int cont_seed(cont *c, const dps_fam_seed *seed, cont_point *p)
{
	*p = (cont_point){.s = 0};
	constraint k = {.kind = CON_LINEAR, .coord = -1, .v = dot(c->n, seed->t, seed->x)};
	for (int j = 0; j < c->n; j++) {
		p->x[j] = seed->x[j];
		k.n[j] = seed->t[j];
	}
	if (seed->hold >= 0)
		k = on_coord(seed->hold, seed->x[seed->hold]);
	if (cont_newton(c, p, &k) < 0 || cont_floquet(c, p))
		return -1;
	orient(c->n, p->t, seed->t);
	/* At a tiny amplitude A the period column of DG is O(A), below the
	 * integration's noise in the other two (~1e-13): the tangent from DG
	 * points anywhere (at A1 = 1e-14 the first step missed the family at
	 * every length down to 1e-7, at 1e-12 a fold at A1 < 0 was reported).
	 * There the seed's own direction is the tangent, as exact as the
	 * linear mode of Eq. (16) it is there (to O(A)). */
	if (dps_fam_scale(p->x) < CONT_SEED_TANGENT_AMP) {
		const double n = sqrt(dot(c->n, seed->t, seed->t));
		for (int j = 0; j < c->n; j++)
			p->t[j] = seed->t[j] / n;
	}
	return 0;
}

dps_status dps_cont_follow(const dps_rods *r, const dps_cont_opts *o, int shooting, double Tlin,
                           const dps_fam_seed *seed, const dps_fam_residual *res, const dps_tol *tol,
                           dps_control *ctl, dps_table **out, dps_table **fold_out, dps_fam_result *end)
{
	double Eend;
	dps_status st = dps_cont_begin(r, o, shooting, ctl, out, fold_out, &Eend);
	if (st != DPS_OK)
		return st;
	cont c = {.r = r, .res = res, .n = 3 + res->extra, .ctl = ctl, .Tlin = Tlin, .shooting = shooting,
	          .st = DPS_OK, .qmax = shooting ? 0 : o->qmax,
	          .halfmap = !shooting && o->qmax > 0 && res->symmetric};
	/* the half-turn hook's V2 (extra) needs its start (family.h) */
	if (res->extra < 0 || res->extra > 1 || (res->extra && (!res->start || shooting)))
		return DPS_EPARAM;
	if (!shooting)
		st = dps_integ_new_system(r, tol, DPS_INTEGRATOR_CVODE, DPS_TANGENT_DIM, dps_tangent_rhs,
		                          &c.mono);
	dps_table *t = st == DPS_OK ? dps_table_new(DPS_FAM_NCOLS + (size_t)res->extra, cont_cols) : NULL;
	dps_table *ev = fold_out && t ? dps_table_new(DPS_CONT_EV_NCOLS, event_cols) : NULL;
	if (st == DPS_OK && (!t || (fold_out && !ev)))
		st = DPS_ENOMEM;
	cont_point p;
	if (st == DPS_OK && cont_seed(&c, seed, &p))
		st = c.st != DPS_OK ? c.st : DPS_ESOLVER;
	/* shooting's first point is a row only when it is the first asked */
	if (st == DPS_OK && (o->by == DPS_CONT_STEPS || (shooting && p.x[0] == o->at[0]))
	    && cont_emit(&c, t, &p, 0))
		st = DPS_ENOMEM;
	dps_fam_result e = {.why = DPS_FAM_LIMIT};
	if (st == DPS_OK)
		st = cont_loop(&c, o, Eend, &p, t, ev, &e);
	if (st == DPS_OK) {
		for (int j = 0; j < c.n; j++)
			e.x[j] = p.x[j];
		e.E = orbit_energy(&c, p.x);
		e.worst = c.worst;
		e.worst_A1 = c.worst_A1;
		e.worst_trivial = c.worst_trivial;
		e.missed = c.missed;
		if (e.why == DPS_FAM_HARMONIC) {
			e.coord = p.o.p1[1] < p.o.p1[0];
			e.harmonic = res->overtone ? res->overtone(res->ud, &p.o, e.coord) : 0;
		}
		if (event_add(&c, ev, DPS_CONT_EV_END, &p, e.err, 0, 0))
			st = DPS_ENOMEM;
	}
	if (st == DPS_OK) {
		if (end)
			*end = e;
		/* the end goes first so that a long list of folds cannot crowd it out */
		if (ctl) {
			ctl->row_err = e.worst;
			/* no A1 to name where the rows start in motion (their A1
			 * column holds V1: tester 8) */
			ctl->row_err_A1 = velocities(&c) ? NAN : e.worst_A1;
			ctl->z_err = e.worst_trivial;
			char rest[sizeof ctl->note], why[100];
			snprintf(rest, sizeof rest, "%s", ctl->note);
			dps_note_clear(ctl);
			dps_note_add(ctl, "mode %d ends at E = %.6g: %s after %zu step%s", o->mode, e.E,
			             dps_fam_end_string(&e, why, sizeof why), e.steps, e.steps == 1 ? "" : "s");
			if (rest[0])
				dps_note_add(ctl, "%s", rest);
		}
	}
	dps_integ_free(c.mono, ctl);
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
