/* quarter.c: the NNM condition at the quarter period and the check of an
 * orbit over its period (quarter.h). */
#include <math.h>

#include "core/quarter.h"
#include "core/variational.h"

/* The orbit and two deviation vectors, those of A1 and A2. */
#define QUARTER_DIM (DPS_NSTATE + 8)

/* G's error relative to the amplitude at the default rtol, for DOP853 and
 * for CVODE, taken proportional to rtol: measured as the rows' error over
 * the Newton system's sensitivity 1e-9 and 1e-8 before the fold in A1 of
 * mode 2 of mu = 3, lambda = 0.5 (sensitivities 2.8e4 and 7.3e3): 6e-15
 * and 1e-12 (tests/unit/extreme_test). */
#define QUARTER_ERR_DOP853 1e-14
#define QUARTER_ERR_CVODE 2e-12

dps_status dps_quarter_new(dps_quarter *q, const dps_rods *r, double Tlin, const dps_tol *tol,
                           dps_integrator kind, dps_control *ctl)
{
	*q = (dps_quarter){.r = r, .Tlin = Tlin, .ctl = ctl, .st = DPS_OK};
	q->err = (kind == DPS_INTEGRATOR_CVODE ? QUARTER_ERR_CVODE : QUARTER_ERR_DOP853)
	         * (tol ? tol->rtol : DPS_RTOL_DEFAULT)
	         / DPS_RTOL_DEFAULT;
	for (int m = 0; m < 4 * DPS_FAM_SAMPLES; m++)
		q->cosq[m] = cos(0.5 * DPS_PI * m / DPS_FAM_SAMPLES);
	dps_status st = dps_integ_new_system(r, tol, kind, QUARTER_DIM, dps_tangent_rhs, &q->sys);
	if (st == DPS_OK)
		st = dps_integ_new_kind(r, tol, kind, &q->orb);
	if (st != DPS_OK)
		dps_quarter_free(q);
	q->chk = kind == DPS_INTEGRATOR_CVODE ? q->sys : q->orb;
	return st;
}

void dps_quarter_free(dps_quarter *q)
{
	dps_integ_free(q->sys, q->ctl);
	dps_integ_free(q->orb, q->ctl);
	q->sys = q->orb = q->chk = NULL;
}

/* Start in at rest at (A1, A2) with the absolute tolerances relative to
 * the sizes of phi and psi (dps_fam_scales); y0 holds the start of a
 * system (dim values). */
static int quarter_start(dps_quarter *q, dps_integ *in, const double x[3], const double *y0)
{
	double s[2];
	dps_fam_scales(x, s);
	q->st = s[0] > 0 && s[1] > 0 ? dps_integ_scale_atol(in, s[0], s[1]) : DPS_EPARAM;
	if (q->st == DPS_OK)
		q->st = dps_integ_start(in, y0, DPS_EVENT_NONE);
	return q->st == DPS_OK ? 0 : -1;
}

int dps_quarter_residual(dps_quarter *q, const double x[3], double G[2], double DG[6])
{
	const double Y0[QUARTER_DIM] = {x[0], x[1], 0, 0, 1, 0, 0, 0, 0, 1, 0, 0};
	const double tq = 0.25 * q->Tlin * x[2];
	double Y[QUARTER_DIM];
	if (quarter_start(q, q->sys, x, Y0))
		return -1;
	q->st = dps_integ_advance(q->sys, tq, tq, Y, q->ctl);
	if (q->st != DPS_OK)
		return -1;
	for (int k = 0; k < 2; k++) {
		G[k] = Y[DPS_PHI + k];
		DG[3 * k + 0] = Y[DPS_NSTATE + k];
		DG[3 * k + 1] = Y[2 * DPS_NSTATE + k];
		DG[3 * k + 2] = 0.25 * q->Tlin * Y[DPS_DPHI + k];
	}
	return 0;
}

/* a_k = (8/T) int_0^T/4 q cos(k w t) dt of coordinate c by the trapezoid
 * rule on the samples t_j = j T/(4N) (ends halved): (2/N) sum' q_j
 * cos(k pi j/(2N)), the cosine from the table (k j mod 4N). */
static double harmonic(const dps_quarter *q, const dps_fam_orbit *o, int c, int k)
{
	enum { N = DPS_FAM_SAMPLES };
	double a = 0.5 * (o->q[c][0] + o->q[c][N] * q->cosq[(k * N) % (4 * N)]);
	for (int j = 1; j < N; j++)
		a += o->q[c][j] * q->cosq[(k * j) % (4 * N)];
	return 2.0 * a / N;
}

int dps_quarter_orbit_of(dps_quarter *q, const double x[3], dps_fam_orbit *o)
{
	enum { N = DPS_FAM_SAMPLES };
	const double y0[QUARTER_DIM] = {x[0], x[1], 0, 0, 1, 0, 0, 0, 0, 1, 0, 0};
	const double T = q->Tlin * x[2], tq = 0.25 * T;
	double y[QUARTER_DIM];
	if (quarter_start(q, q->chk, x, y0))
		return -1;
	/* the last sample ends the run exactly at T/4, as dps_quarter_residual
	 * does, so G is the residual's own */
	o->q[0][0] = x[0];
	o->q[1][0] = x[1];
	for (int j = 1; j <= N; j++) {
		q->st = dps_integ_advance(q->chk, j == N ? tq : tq * j / N, tq, y, q->ctl);
		if (q->st != DPS_OK)
			return -1;
		o->q[0][j] = y[DPS_PHI];
		o->q[1][j] = y[DPS_PSI];
	}
	for (int c = 0; c < 2; c++) {
		o->G[c] = y[DPS_PHI + c];
		/* the mean square (4/T) int_0^T/4 q^2 dt, and a_1 cos(w t)'s a_1^2/2 */
		double ms = 0.5 * (o->q[c][0] * o->q[c][0] + o->q[c][N] * o->q[c][N]);
		for (int j = 1; j < N; j++)
			ms += o->q[c][j] * o->q[c][j];
		ms /= N;
		const double a1 = harmonic(q, o, c, 1);
		o->p1[c] = ms > 0 ? fmin(1.0, 0.5 * a1 * a1 / ms) : 1.0;
	}
	/* The return over the period, checked at T/2: an orbit from rest at
	 * x0 through phi = psi = 0 at T/4 is x(t) = -x(T/2 - t) (both solve
	 * Eqs. 6-7, odd in the angles, with the same state at T/4), so it is at
	 * rest at -x0 at T/2; with x(-t) = x(t) (from rest) x(t + T/2) = -x(t),
	 * back at x0 at T.  Half the period tells the same (the quarter after
	 * T/4 instead of the three quarters: W1's RHS calls 1767 -> 1109 a
	 * point, bench/). */
	q->st = dps_integ_advance(q->chk, 0.5 * T, 0.5 * T, y, q->ctl);
	if (q->st != DPS_OK)
		return -1;
	o->return_err = 0;
	for (int i = 0; i < DPS_NSTATE; i++)
		o->return_err = fmax(o->return_err, fabs(y[i] + y0[i]));
	o->dE = fabs(dps_energy(q->r, y) - dps_energy(q->r, y0));
	return 0;
}

int dps_quarter_dominant(const dps_quarter *q, const dps_fam_orbit *o, int c)
{
	int best = 3;
	double big = -1;
	for (int k = 3; k < 2 * DPS_FAM_SAMPLES; k += 2) {
		const double a = fabs(harmonic(q, o, c, k));
		if (a > big) {
			big = a;
			best = k;
		}
	}
	return best;
}

static int hook_residual(void *ud, const double x[3], double G[2], double DG[6], dps_status *st)
{
	dps_quarter *q = ud;
	if (dps_quarter_residual(q, x, G, DG) == 0)
		return 0;
	*st = q->st;
	return -1;
}

static int hook_check(void *ud, const double x[3], dps_fam_orbit *o, dps_status *st)
{
	dps_quarter *q = ud;
	if (dps_quarter_orbit_of(q, x, o) == 0)
		return 0;
	*st = q->st;
	return -1;
}

static int hook_overtone(void *ud, const dps_fam_orbit *o, int c)
{
	return dps_quarter_dominant(ud, o, c);
}

dps_fam_residual dps_quarter_hook(dps_quarter *q)
{
	return (dps_fam_residual){.ud = q, .err = q->err, .symmetric = 1, .residual = hook_residual, .check = hook_check,
	                          .overtone = hook_overtone};
}
