/* nnm.c: nonlinear normal modes by shooting (Sec. 3.2.1, Figs. 4-5): A2
 * with f(A2) = 0 for each A1, followed along a branch from the linear mode
 * (Eq. 16), each orbit checked by integrating one full period. */
#include <math.h>
#include <stdio.h>

#include "core/integrate.h"

/* The bracket around the prediction p starts at |p|/256 on either side and
 * doubles up to |p|/2, so a root is sought only within |p|/2 of p: A2 keeps
 * the sign of the mode, and a root further off belongs to another branch or
 * to none.  Along a branch it starts narrower, at NNM_ERR_FACTOR times the
 * error of the previous prediction (at least |p| NNM_MIN_WIDTH): with the
 * root that close to p Brent needs 2-3 shots instead of 4-5 (measured: 5.3
 * instead of 7.9 shots per point on mode 1 of mu = lambda = 1). */
#define NNM_FIRST_WIDTH (1.0 / 256.0)
#define NNM_MAX_WIDTH 0.5
#define NNM_ERR_FACTOR 4.0
#define NNM_MIN_WIDTH 0x1p-30
/* Bracket width where the root is taken as found (|dA2| ~ 1e-13), or |f|
 * at the rounding level of the crossing's phi (saves the last shot Brent
 * spends confirming the bracket; with |df/dA2| ~ 0.3 the root is then
 * within ~3e-15). */
#define NNM_XTOL 1e-13
#define NNM_FZERO 1e-15
/* f at the root must vanish; anything larger is a jump of the first
 * crossing, not a root. */
#define NNM_FTOL 1e-8
/* An orbit whose state after one period misses its start by more than this
 * is not accepted as periodic. */
#define NNM_RETURN_TOL 1e-7
/* When no root lies near the prediction, the step from the last point of
 * the branch is halved, and after each substep that works doubled again
 * (solved points in between are not output, they only improve the
 * prediction), at most NNM_SUBSTEPS solves per requested A1 and down to
 * 1/NNM_MIN_FRACTION of the step.  Measured: mode 2 of mu = 2, lambda =
 * 0.5 has A2 going from -1.5 to -2.2 between A1 = 0.27 and 0.29. */
#define NNM_SUBSTEPS 48
#define NNM_MIN_FRACTION 64.0
/* A fold of the family in A1 (where A1 turns back, Fig. 5 has none) shows
 * in shooting as a change of the sign of df/dA2 at the root (the middle
 * sheet of an S), or as a jump in A2 across it (from the first sheet to the
 * third, the middle one skipped).  Where the branch is steep, |dA2/dA1|
 * over NNM_STEEP times the linear ratio, the step is checked by bisecting
 * it NNM_BISECT times toward its larger change of A2: along a continuous
 * branch that change shrinks below NNM_GAP, across a fold it does not.
 * Measured: mode 2 of mu = 3, lambda = 0.5 folds at A1 = 0.2839 and 0.2860
 * and in one step it lands from A2 = -1.77 on -2.35 (now it ends at 0.285:
 * 0.09 s for A1 = 0.005:0.005:0.5); mode 2 of mu = 2, lambda = 0.5 is
 * continuous but nearly vertical (dA2/dA1 ~ 50) at 0.29 and is followed. */
#define NNM_STEEP 4.0
#define NNM_BISECT 14
#define NNM_GAP 1e-3
/* When the predicted A2/A1 is within this of 1, phi - psi stays small along
 * the orbit and its zero is ill-conditioned, so phi = 0 (f = psi there) is
 * used instead: the same quarter-period condition for an NNM, which crosses
 * phi = psi = 0 together.  Measured: with mu = 2, lambda = 0.5 (b1 = 1.19)
 * the first phi = psi crossing comes before the quarter period from A1 = 0.55
 * on, and mode 1 of mu = 1, lambda = 4/3 has A2/A1 down to 1.05 at A1 = 0.9. */
#define NNM_RATIO_NEAR_ONE 0.5

typedef struct {
	const dps_rods *rods;
	dps_integ *in;
	dps_control *ctl;
	dps_event ev;
	double A1, tmax;
	dps_status st;
	/* the last shot: the integrator still stands at its event */
	double last_A2, last_tau;
	int last_ok;
} nnm_shooter;

/* f(A2), or NAN when no crossing or when a shot failed (then s->st says why). */
static double nnm_f(nnm_shooter *s, double A2, double *tau)
{
	double f, t;
	if (s->st != DPS_OK)
		return NAN;
	s->st = dps_shoot(s->in, s->A1, A2, s->ev, s->tmax, s->ctl, &f, &t);
	s->last_ok = s->st == DPS_OK;
	s->last_A2 = A2;
	s->last_tau = t;
	if (tau)
		*tau = t;
	return f;
}

static int opposite(double fa, double fb)
{
	return (fa < 0 && fb > 0) || (fa > 0 && fb < 0) || fa == 0 || fb == 0;
}

/* Brent's method (zeroin) on [a, b] with f(a) f(b) <= 0, to NNM_XTOL. */
static double nnm_brent(nnm_shooter *s, double a, double fa, double b, double fb, double *fx)
{
	double c = a, fc = fa, d = b - a, e = d;
	for (int it = 0; it < 200 && s->st == DPS_OK; it++) {
		if ((fb > 0) == (fc > 0) && fb != 0) {
			c = a;
			fc = fa;
			d = e = b - a;
		}
		if (fabs(fc) < fabs(fb)) {
			a = b; b = c; c = a;
			fa = fb; fb = fc; fc = fa;
		}
		double tol = 2.0 * 2.2e-16 * fabs(b) + 0.5 * NNM_XTOL;
		double m = 0.5 * (c - b);
		if (fabs(m) <= tol || fabs(fb) <= NNM_FZERO) {
			*fx = fb;
			return b;
		}
		if (fabs(e) >= tol && fabs(fa) > fabs(fb)) {
			double p, q, r, sr = fb / fa;
			if (a == c) {
				p = 2.0 * m * sr;
				q = 1.0 - sr;
			} else {
				q = fa / fc;
				r = fb / fc;
				p = sr * (2.0 * m * q * (q - r) - (b - a) * (r - 1.0));
				q = (q - 1.0) * (r - 1.0) * (sr - 1.0);
			}
			if (p > 0)
				q = -q;
			else
				p = -p;
			if (2.0 * p < fmin(3.0 * m * q - fabs(tol * q), fabs(e * q))) {
				e = d;
				d = p / q;
			} else {
				d = m;
				e = m;
			}
		} else {
			d = m;
			e = m;
		}
		a = b;
		fa = fb;
		b += fabs(d) > tol ? d : (m > 0 ? tol : -tol);
		fb = nnm_f(s, b, NULL);
		if (isnan(fb)) {
			if (s->st == DPS_OK)
				s->st = DPS_ENOROOT;
			break;
		}
	}
	*fx = NAN;
	return NAN;
}

/* A bracket [*lo, *hi] of a sign change of f nearest to the prediction p,
 * from p -+ w outward, doubling w up to |p| NNM_MAX_WIDTH; 0 when none.
 * Each width tries the side `first` first (0: p + w, 1: p - w), the side
 * where the previous point's root was found from its prediction. */
static int nnm_bracket(nnm_shooter *s, double p, double w, int first, double *lo, double *flo,
                       double *hi, double *fhi)
{
	const double fp = nnm_f(s, p, NULL);
	/* per side (0: above p, 1: below): the last point probed, its f, and
	 * whether f was defined there */
	double x[2] = {p, p}, fx[2] = {fp, fp};
	int on[2] = {!isnan(fp), !isnan(fp)};
	for (; w <= NNM_MAX_WIDTH * fabs(p) && (on[0] || on[1]) && s->st == DPS_OK; w *= 2)
		for (int k = 0; k < 2; k++) {
			const int side = k ^ first;
			if (!on[side])
				continue;
			double xn = side ? p - w : p + w, fn = nnm_f(s, xn, NULL);
			if (isnan(fn))
				on[side] = 0;
			else if (opposite(fx[side], fn)) {
				*lo = side ? xn : x[side];
				*flo = side ? fn : fx[side];
				*hi = side ? x[side] : xn;
				*fhi = side ? fx[side] : fn;
				return 1;
			} else {
				x[side] = xn;
				fx[side] = fn;
			}
		}
	return 0;
}

static const char *const nnm_cols[] = {"A1", "A2", "omega", "period", "E", "return_err", "dE"};
#define NNM_NCOLS 7

/* The quarter period tau at the root A2 (NAN when no crossing), then on
 * along the same run to one period 4 tau: the largest deviation of the
 * state from its start, and the energy drift.  (The run goes on from the
 * event instead of starting again: DOP853 takes the very same steps, and
 * the quarter is not integrated twice; when Brent's last shot was at A2
 * itself, that shot is the one continued.) */
static dps_status nnm_period(nnm_shooter *s, double A2, double *tau, double *err, double *dE)
{
	const double y0[4] = {s->A1, A2, 0, 0};
	double y[4];
	if (s->last_ok && s->last_A2 == A2)
		*tau = s->last_tau;
	else
		nnm_f(s, A2, tau);
	s->last_ok = 0;  /* the run goes on past the event */
	if (s->st != DPS_OK || !isfinite(*tau))
		return s->st;
	dps_status st = dps_integ_advance(s->in, 4.0 * *tau, 4.0 * *tau, y, s->ctl);
	if (st != DPS_OK)
		return st;
	*err = 0;
	for (int i = 0; i < DPS_NSTATE; i++)
		*err = fmax(*err, fabs(y[i] - y0[i]));
	*dE = fabs(dps_energy(s->rods, y) - dps_energy(s->rods, y0));
	return DPS_OK;
}

/* The NNM at amplitude A1 near the prediction p: a full table row and the
 * sign of df/dA2 at the root, or DPS_EBRANCH with why[] saying why not. */
static dps_status nnm_solve(nnm_shooter *s, double A1, double p, double w, int first,
                            double row[NNM_NCOLS], char *why, size_t nwhy, int *orient)
{
	double lo, flo, hi, fhi, froot, tau, err, dE;
	s->A1 = A1;
	s->st = DPS_OK;
	s->last_ok = 0;
	s->ev = fabs(p / A1 - 1.0) < NNM_RATIO_NEAR_ONE ? DPS_EVENT_PHI_ZERO : DPS_EVENT_PHI_EQ_PSI;
	if (!nnm_bracket(s, p, w, first, &lo, &flo, &hi, &fhi)) {
		if (s->st != DPS_OK)
			return s->st;
		snprintf(why, nwhy, "no root of f(A2) within %g of the prediction A2 = %.8g",
		         NNM_MAX_WIDTH * fabs(p), p);
		return DPS_EBRANCH;
	}
	*orient = fhi > flo ? 1 : -1;  /* the sign of df/dA2 at the root */
	double A2 = nnm_brent(s, lo, flo, hi, fhi, &froot);
	if (s->st == DPS_ENOROOT) {
		snprintf(why, nwhy, "the quarter-period crossing vanished while refining A2 near %.8g", p);
		return DPS_EBRANCH;
	}
	if (s->st != DPS_OK)
		return s->st;
	if (!(fabs(froot) < NNM_FTOL)) {
		snprintf(why, nwhy, "f(A2) jumps at A2 = %.8g instead of vanishing", A2);
		return DPS_EBRANCH;
	}
	dps_status st = nnm_period(s, A2, &tau, &err, &dE);
	if (st != DPS_OK)
		return st;
	if (!isfinite(tau)) {
		snprintf(why, nwhy, "no quarter-period crossing at the root A2 = %.8g", A2);
		return DPS_EBRANCH;
	}
	if (!(err < NNM_RETURN_TOL)) {
		snprintf(why, nwhy, "the orbit from A2 = %.8g misses its start by %.1e after one period",
		         A2, err);
		return DPS_EBRANCH;
	}
	const double y0[4] = {A1, A2, 0, 0};
	row[0] = A1;
	row[1] = A2;
	row[3] = 4.0 * tau;  /* f = 0 at a quarter period (Sec. 3.2.1) */
	row[2] = 2.0 * DPS_PI / row[3];
	row[4] = dps_energy(s->rods, y0);
	row[5] = err;
	row[6] = dE;
	return DPS_OK;
}

/* The last three solved points of the branch (the latest at [2]), output
 * or not, and how far the latest was from its prediction (root - p). */
typedef struct {
	double a1[3], a2[3], om[3];
	double miss;
	int n;
} nnm_history;

static void nnm_history_push(nnm_history *h, double a1, double a2, double om, double p)
{
	h->miss = a2 - p;
	for (int k = 0; k < 2; k++) {
		h->a1[k] = h->a1[k + 1];
		h->a2[k] = h->a2[k + 1];
		h->om[k] = h->om[k + 1];
	}
	h->a1[2] = a1;
	h->a2[2] = a2;
	h->om[2] = om;
	if (h->n < 3)
		h->n++;
}

/* The prediction at A1 of y (A2 or omega) from the history: ratio A1 with
 * no history (the linear mode, Eq. 16, for A2), then proportional to the
 * first point, then the secant through the last two, then the parabola
 * through the last three (measured on mode 1 of mu = lambda = 1, step
 * 0.01: it misses A2 by ~1e-6 where the secant misses by 2e-4). */
static double nnm_extrapolate(const nnm_history *h, const double y[3], double A1, double ratio)
{
	if (h->n == 0)
		return ratio * A1;
	const double *x = h->a1;
	if (x[2] == A1)
		return y[2];
	if (h->n == 1 || x[1] == x[2])
		return y[2] * A1 / x[2];
	double secant = y[2] + (y[2] - y[1]) * (A1 - x[2]) / (x[2] - x[1]);
	if (h->n == 2 || x[0] == x[1] || x[0] == x[2])
		return secant;
	/* Newton's form: the secant plus the second divided difference */
	double d2 = ((y[2] - y[1]) / (x[2] - x[1]) - (y[1] - y[0]) / (x[1] - x[0])) / (x[2] - x[0]);
	return secant + d2 * (A1 - x[2]) * (A1 - x[1]);
}

/* The orientation of the branch: the sign of df/dA2 at its roots, one for
 * each crossing condition (f is phi at phi = psi, or psi at phi = 0), set
 * by the first root found with it.  Whether a root keeps it. */
static int nnm_keeps_orientation(int dir[2], const nnm_shooter *s, int orient)
{
	int *d = &dir[s->ev == DPS_EVENT_PHI_ZERO];
	if (*d == 0)
		*d = orient;
	return *d == orient;
}

/* Whether A2 runs continuously from (b, A2b) to (a, A2a): while the step
 * is steep, its midpoint is solved (from the straight line between the
 * ends) and must keep the orientation, and the half with the larger change
 * of A2 is bisected in turn.  Along a continuous branch that change shrinks
 * with the interval; at a jump it stays, so after NNM_BISECT halvings it
 * must be below NNM_GAP. */
static int nnm_continuous(nnm_shooter *s, double ratio, int dir[2], double b, double A2b, double a,
                          double A2a)
{
	for (int depth = 0;; depth++) {
		const double dA2 = fabs(A2a - A2b);
		if (dA2 <= NNM_STEEP * fabs(ratio) * fabs(a - b))
			return 1;
		if (depth == NNM_BISECT)
			return dA2 < NNM_GAP;
		double row[NNM_NCOLS], m = 0.5 * (a + b);
		char why[200];
		int orient;
		if (nnm_solve(s, m, 0.5 * (A2a + A2b), 0.25 * dA2, 0, row, why, sizeof why, &orient) != DPS_OK
		    || !nnm_keeps_orientation(dir, s, orient))
			return 0;
		if (fabs(row[1] - A2b) > fabs(A2a - row[1])) {
			a = m;
			A2a = row[1];
		} else {
			b = m;
			A2b = row[1];
		}
	}
}

dps_status dps_nnm(const dps_rods *r, int mode, const double *A1, size_t n,
                   const dps_tol *tol, dps_control *ctl, dps_table **out)
{
	*out = NULL;
	dps_control_begin(ctl);
	if (dps_rods_check(r) != DPS_OK || (mode != 1 && mode != 2) || n == 0)
		return DPS_EPARAM;
	for (size_t i = 0; i < n; i++)
		if (!isfinite(A1[i]) || A1[i] == 0 || fabs(A1[i]) >= DPS_PI)
			return DPS_EPARAM;
	if ((double)n * NNM_NCOLS > (double)DPS_TABLE_MAX_CELLS)
		return DPS_ENOMEM;
	dps_linear lm;
	dps_linear_modes(r, &lm);
	const double ratio = lm.ratio[mode - 1];

	nnm_shooter s = {.rods = r, .ctl = ctl, .tmax = dps_tau_max(r)};
	dps_status st = dps_integ_new_kind(r, tol, dps_integrator_of(ctl), &s.in);
	if (st != DPS_OK)
		return st;
	dps_table *t = dps_table_new(NNM_NCOLS, nnm_cols);
	if (!t) {
		dps_integ_free(s.in, ctl);
		return DPS_ENOMEM;
	}
	nnm_history h = {.n = 0};
	int dir[2] = {0, 0};   /* see nnm_keeps_orientation */
	char why[200] = "";
	for (size_t i = 0; i < n && st == DPS_OK; i++) {
		double row[NNM_NCOLS], a = A1[i];
		const double from = h.n ? h.a1[2] : 0.0, step = A1[i] - from;
		double sub = step;  /* the substep tried from the last solved point */
		for (int solves = 0;; solves++) {
			const double p = nnm_extrapolate(&h, h.a2, a, ratio);
			double w = NNM_FIRST_WIDTH * fabs(p);
			if (h.n >= 2)
				w = fmin(w, fmax(NNM_MIN_WIDTH * fabs(p), NNM_ERR_FACTOR * fabs(h.miss)));
			int orient;
			st = nnm_solve(&s, a, p, w, h.n >= 2 && h.miss < 0, row, why, sizeof why, &orient);
			if (st == DPS_OK && (!nnm_keeps_orientation(dir, &s, orient)
			                     || !nnm_continuous(&s, ratio, dir, h.a1[2], h.a2[2], a, row[1]))) {
				snprintf(why, sizeof why, "the branch folds (A1 turns back) before A2 = %.8g", row[1]);
				st = dps_interrupted(ctl) ? DPS_EINTERRUPTED : DPS_EBRANCH;
			}
			if (st == DPS_OK) {
				nnm_history_push(&h, a, row[1], row[2], p);
				if (a == A1[i])
					break;
				/* on toward A1[i] with a substep twice the one that worked */
				sub *= 2;
				a = fabs(A1[i] - a) <= fabs(sub) ? A1[i] : a + sub;
				continue;
			}
			/* halve the substep from the last point, within the bounds, or give up */
			sub *= 0.5;
			if (st != DPS_EBRANCH || h.n == 0 || solves + 1 >= NNM_SUBSTEPS
			    || fabs(sub) < fabs(step) / NNM_MIN_FRACTION || (h.a1[2] + sub) * a <= 0)
				break;
			a = h.a1[2] + sub;
		}
		if (st == DPS_OK && dps_table_add_row(t, row) != 0)
			st = DPS_ENOMEM;
		if (st == DPS_EBRANCH && ctl)
			snprintf(ctl->note, sizeof ctl->note, "mode %d: %s at A1 = %.8g", mode, why, a);
		if (st == DPS_OK && ctl && ctl->progress)
			ctl->progress(ctl->ud, i + 1, n);
	}
	dps_integ_free(s.in, ctl);
	if (st != DPS_OK && st != DPS_EBRANCH && st != DPS_EINTERRUPTED) {
		dps_table_free(t);
		return st;
	}
	*out = t;
	return st;
}
