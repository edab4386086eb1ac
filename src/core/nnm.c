/* nnm.c: nonlinear normal modes by shooting (Sec. 3.2.1, Figs. 4-5): A2
 * with f(A2) = 0 for each A1, followed along a branch from the linear mode
 * (Eq. 16), each orbit checked by integrating one full period. */
#include <math.h>
#include <stdio.h>

#include "core/integrate.h"

/* The bracket around the prediction p starts at |p|/256 on either side and
 * doubles at most NNM_GROWTH times, so a root is sought only within |p|/2 of
 * p: A2 keeps the sign of the mode, and a root further off belongs to
 * another branch or to none. */
#define NNM_FIRST_WIDTH (1.0 / 256.0)
#define NNM_GROWTH 7
/* Bracket width where the root is taken as found (|dA2| ~ 1e-13). */
#define NNM_XTOL 1e-13
/* f at the root must vanish; anything larger is a jump of the first
 * crossing, not a root. */
#define NNM_FTOL 1e-8
/* An orbit whose state after one period misses its start by more than this
 * is not accepted as periodic. */
#define NNM_RETURN_TOL 1e-7
/* When the predicted A2/A1 is within this of 1, phi - psi stays small along
 * the orbit and its zero is ill-conditioned, so phi = 0 (f = psi there) is
 * used instead: the same quarter-period condition for an NNM, which crosses
 * phi = psi = 0 together.  Measured: with mu = 2, lambda = 0.5 (b1 = 1.19)
 * the first phi = psi crossing comes before the quarter period from A1 = 0.55
 * on, and mode 1 of mu = 1, lambda = 4/3 has A2/A1 down to 1.05 at A1 = 0.9. */
#define NNM_RATIO_NEAR_ONE 0.5

typedef struct {
	dps_integ *in;
	dps_control *ctl;
	dps_event ev;
	double A1, tmax;
	dps_status st;
	int nshots;
} nnm_shooter;

/* f(A2), or NAN when no crossing or when a shot failed (then s->st says why). */
static double nnm_f(nnm_shooter *s, double A2, double *tau)
{
	double f, t;
	if (s->st != DPS_OK)
		return NAN;
	s->st = dps_shoot(s->in, s->A1, A2, s->ev, s->tmax, s->ctl, &f, &t);
	s->nshots++;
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
		if (fabs(m) <= tol || fb == 0) {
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
 * growing outward as NNM_GROWTH allows; 0 when none. */
static int nnm_bracket(nnm_shooter *s, double p, double *lo, double *flo, double *hi, double *fhi)
{
	double fp = nnm_f(s, p, NULL);
	double xl = p, fl = fp, xh = p, fh = fp;
	int left = !isnan(fp), right = left;
	double w = NNM_FIRST_WIDTH * fabs(p);
	for (int k = 0; k <= NNM_GROWTH && (left || right) && s->st == DPS_OK; k++, w *= 2) {
		if (right) {
			double x = p + w, fx = nnm_f(s, x, NULL);
			if (isnan(fx))
				right = 0;
			else if (opposite(fh, fx)) {
				*lo = xh; *flo = fh; *hi = x; *fhi = fx;
				return 1;
			} else {
				xh = x;
				fh = fx;
			}
		}
		if (left) {
			double x = p - w, fx = nnm_f(s, x, NULL);
			if (isnan(fx))
				left = 0;
			else if (opposite(fx, fl)) {
				*lo = x; *flo = fx; *hi = xl; *fhi = fl;
				return 1;
			} else {
				xl = x;
				fl = fx;
			}
		}
	}
	return 0;
}

static const char *const nnm_cols[] = {"A1", "A2", "omega", "period", "E", "return_err", "dE"};
#define NNM_NCOLS 7

/* One period from (A1, A2) at rest: the largest deviation of the state from
 * its start, and the energy drift. */
static dps_status nnm_verify(dps_integ *in, const dps_rods *r, double A1, double A2,
                             double period, dps_control *ctl, double *err, double *dE)
{
	const double y0[4] = {A1, A2, 0, 0};
	double y[4];
	dps_status st = dps_integ_start(in, y0, DPS_EVENT_NONE);
	if (st == DPS_OK)
		st = dps_integ_advance(in, period, period, y, ctl);
	if (st != DPS_OK)
		return st;
	*err = 0;
	for (int i = 0; i < DPS_NSTATE; i++)
		*err = fmax(*err, fabs(y[i] - y0[i]));
	*dE = fabs(dps_energy(r, y) - dps_energy(r, y0));
	return DPS_OK;
}

/* The prediction for A2 at A1[i]: the linear mode first, then the ratio of
 * the first point, then the secant through the last two (linear in A1). */
static double nnm_predict(const dps_table *t, const double *A1, size_t i, double ratio)
{
	size_t m = t->nrows;
	if (m == 0)
		return ratio * A1[i];
	double a1 = dps_table_get(t, m - 1, 0), a2 = dps_table_get(t, m - 1, 1);
	if (m == 1 || a1 == A1[i])
		return a1 == A1[i] ? a2 : a2 * A1[i] / a1;
	double b1 = dps_table_get(t, m - 2, 0), b2 = dps_table_get(t, m - 2, 1);
	if (a1 == b1)
		return a2 * A1[i] / a1;
	return a2 + (a2 - b2) * (A1[i] - a1) / (a1 - b1);
}

dps_status dps_nnm(const dps_rods *r, int mode, const double *A1, size_t n,
                   const dps_tol *tol, dps_control *ctl, dps_table **out)
{
	*out = NULL;
	dps_control_begin(ctl);
	if (dps_rods_check(r) != DPS_OK || (mode != 1 && mode != 2) || n == 0)
		return DPS_EPARAM;
	for (size_t i = 0; i < n; i++)
		if (!isfinite(A1[i]) || A1[i] == 0 || fabs(A1[i]) >= M_PI)
			return DPS_EPARAM;
	if ((double)n * NNM_NCOLS > (double)DPS_TABLE_MAX_CELLS)
		return DPS_ENOMEM;
	dps_linear lm;
	dps_linear_modes(r, &lm);
	const double ratio = lm.ratio[mode - 1];

	nnm_shooter s = {.ctl = ctl, .st = DPS_OK, .tmax = dps_tau_max(r)};
	s.st = dps_integ_new(r, tol, &s.in);
	if (s.st != DPS_OK)
		return s.st;
	dps_table *t = dps_table_new(NNM_NCOLS, nnm_cols);
	if (!t) {
		dps_integ_free(s.in, ctl);
		return DPS_ENOMEM;
	}
	dps_status st = DPS_OK;
	for (size_t i = 0; i < n && st == DPS_OK; i++) {
		s.A1 = A1[i];
		double p = nnm_predict(t, A1, i, ratio), lo, flo, hi, fhi, froot, tau;
		s.ev = fabs(p / A1[i] - 1.0) < NNM_RATIO_NEAR_ONE ? DPS_EVENT_PHI_ZERO
		                                                  : DPS_EVENT_PHI_EQ_PSI;
		if (!nnm_bracket(&s, p, &lo, &flo, &hi, &fhi)) {
			st = s.st != DPS_OK ? s.st : DPS_EBRANCH;
			if (ctl && st == DPS_EBRANCH)
				snprintf(ctl->note, sizeof ctl->note,
				         "mode %d: no root of f(A2) within %g of the prediction A2 = %.8g at A1 = %.8g",
				         mode, ldexp(NNM_FIRST_WIDTH, NNM_GROWTH) * fabs(p), p, A1[i]);
			break;
		}
		double A2 = nnm_brent(&s, lo, flo, hi, fhi, &froot);
		if (s.st != DPS_OK) {
			st = s.st == DPS_ENOROOT ? DPS_EBRANCH : s.st;
			if (ctl && st == DPS_EBRANCH)
				snprintf(ctl->note, sizeof ctl->note,
				         "mode %d: the quarter-period crossing vanished while refining A2 near %.8g at A1 = %.8g",
				         mode, p, A1[i]);
			break;
		}
		if (!(fabs(froot) < NNM_FTOL)) {
			st = DPS_EBRANCH;
			if (ctl)
				snprintf(ctl->note, sizeof ctl->note,
				         "mode %d: f(A2) jumps at A2 = %.8g, not a root, at A1 = %.8g",
				         mode, A2, A1[i]);
			break;
		}
		nnm_f(&s, A2, &tau);
		double row[NNM_NCOLS], err = NAN, dE = NAN;
		st = s.st;
		if (st == DPS_OK && !isfinite(tau))
			st = DPS_EBRANCH;
		if (st == DPS_OK)
			st = nnm_verify(s.in, r, A1[i], A2, 4.0 * tau, ctl, &err, &dE);
		if (st != DPS_OK)
			break;
		if (!(err < NNM_RETURN_TOL)) {
			st = DPS_EBRANCH;
			if (ctl)
				snprintf(ctl->note, sizeof ctl->note,
				         "mode %d: the orbit from A2 = %.8g misses its start by %.1e after one period at A1 = %.8g",
				         mode, A2, err, A1[i]);
			break;
		}
		const double y0[4] = {A1[i], A2, 0, 0};
		row[0] = A1[i];
		row[1] = A2;
		row[3] = 4.0 * tau;  /* f = 0 at a quarter period (Sec. 3.2.1) */
		row[2] = 2.0 * M_PI / row[3];
		row[4] = dps_energy(r, y0);
		row[5] = err;
		row[6] = dE;
		if (dps_table_add_row(t, row) != 0)
			st = DPS_ENOMEM;
		if (ctl && ctl->progress)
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
