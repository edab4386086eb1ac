/* branch_brake.c: the brake and the origin conditions at the half period
 * as the follower's hooks (branch_brake.h). */
#include <math.h>

#include "core/branch_brake.h"
#include "core/variational.h"

/* The orbit and its deviations by x[0] .. x[n - 2]: 2 of them, 3 for the
 * half-turn (dims 12, 16). */
#define BRAKE_DIM (DPS_NSTATE + 12)

static int brake_devs(const dps_brake *b)
{
	return b->origin == DPS_BRAKE_HALF ? 3 : 2;
}

/* G's error relative to the amplitude at the default rtol: CVODE's, as
 * for the quarter-period condition (quarter.c), the run twice as long.
 * Measured through the rows it bounds (landed on E, against rtol 1e-15;
 * A1 A2 V1 V2 omega period relative to max(1, |x|)): at the default rtol
 * the rows' estimated error was 2.0 to 256 times their error on five
 * branches of equal rods and lambda = 4/3 (-1 both families, 1:3 of
 * NNM1 and NNM2; errors 1.7e-12 to 5.2e-12, a floor that does not scale
 * with rtol), 3.6 to 860 at rtol 1e-10.  branch_test keeps the thinnest. */
#define BRAKE_ERR 4e-12

dps_status dps_brake_new(dps_brake *b, const dps_rods *r, int origin, double Tlin, const dps_tol *tol,
                         dps_control *ctl)
{
	*b = (dps_brake){.r = r, .origin = origin, .Tlin = Tlin, .ctl = ctl,
	                 .err = BRAKE_ERR * (tol ? tol->rtol : DPS_RTOL_DEFAULT) / DPS_RTOL_DEFAULT};
	if (origin != DPS_BRAKE_REST && origin != DPS_BRAKE_ORIGIN && origin != DPS_BRAKE_HALF)
		return DPS_EPARAM;
	return dps_integ_new_system(r, tol, DPS_INTEGRATOR_CVODE, DPS_NSTATE * (1 + (size_t)brake_devs(b)),
	                            dps_tangent_rhs, &b->sys);
}

void dps_brake_free(dps_brake *b)
{
	dps_integ_free(b->sys, b->ctl);
	b->sys = NULL;
}

/* x's start: (A1, A2, 0, 0), (0, 0, V1, V2), (A1, A2, 0, V2) */
static void brake_start(const dps_brake *b, const double *x, double y[4])
{
	dps_fam_start(b->origin == DPS_BRAKE_ORIGIN, x, y);
	if (b->origin == DPS_BRAKE_HALF)
		y[DPS_DPSI] = x[2];
}

/* The states the deviations start along: by x[0] .. x[n - 2]. */
static const int brake_along[3][3] = {{DPS_PHI, DPS_PSI, -1}, {DPS_DPHI, DPS_DPSI, -1},
                                      {DPS_PHI, DPS_PSI, DPS_DPSI}};

/* From x's start to t with the deviations by x[0] .. x[n - 2]: Y. */
static dps_status brake_run(dps_brake *b, const double *x, double t, double Y[BRAKE_DIM])
{
	double Y0[BRAKE_DIM] = {0}, s[2];
	brake_start(b, x, Y0);
	for (int k = 0; k < brake_devs(b); k++)
		Y0[(k + 1) * DPS_NSTATE + brake_along[b->origin][k]] = 1;
	dps_fam_scales(x, s);
	dps_status st = s[0] > 0 && s[1] > 0 ? dps_integ_scale_atol(b->sys, s[0], s[1]) : DPS_EPARAM;
	if (st == DPS_OK)
		st = dps_integ_start(b->sys, Y0, DPS_EVENT_NONE);
	if (st == DPS_OK)
		st = dps_integ_advance(b->sys, t, t, Y, b->ctl);
	return st;
}

/* The states G is of at T/2: (dphi, dpsi) (brake), (phi, psi)
 * (origin), (psi, dphi, dpsi) (half-turn: G = those of y(T/2) + y(0)). */
static const int brake_at[3][3] = {{DPS_DPHI, DPS_DPSI, -1}, {DPS_PHI, DPS_PSI, -1},
                                   {DPS_PSI, DPS_DPHI, DPS_DPSI}};

/* G from Y at T/2 (of x's start y0) */
static void brake_G(const dps_brake *b, const double Y[BRAKE_DIM], const double y0[4], double *G)
{
	for (int k = 0; k < brake_devs(b); k++) {
		const int i = brake_at[b->origin][k];
		G[k] = Y[i] + (b->origin == DPS_BRAKE_HALF ? y0[i] : 0);
	}
}

/* G (above); d/dx[j], j < n - 1, from the deviations (and the start's
 * own part, for the half-turn), d/dx[n - 1] = (Tlin/2) times G's rate at
 * T/2 (Eqs. 6-7). */
static int brake_residual(void *ud, const double *x, double *G, double *DG, dps_status *st)
{
	dps_brake *b = ud;
	const int w = brake_devs(b), n = w + 1;
	double Y[BRAKE_DIM], f[4], y0[4];
	brake_start(b, x, y0);
	dps_status s = brake_run(b, x, 0.5 * b->Tlin * x[w], Y);
	if (s != DPS_OK) {
		*st = s;
		return -1;
	}
	dps_rhs(b->r, Y, f);
	brake_G(b, Y, y0, G);
	for (int k = 0; k < w; k++) {
		const int i = brake_at[b->origin][k];
		for (int j = 0; j < w; j++)
			DG[n * k + j] = Y[(j + 1) * DPS_NSTATE + i]
			                + (b->origin == DPS_BRAKE_HALF && brake_along[b->origin][j] == i);
		DG[n * k + w] = 0.5 * b->Tlin * f[i];
	}
	return 0;
}

/* The residual's run, then on to T: G, return_err, dE. */
static int brake_check(void *ud, const double *x, dps_fam_orbit *o, dps_status *st)
{
	dps_brake *b = ud;
	const double T = b->Tlin * x[brake_devs(b)];
	double Y[BRAKE_DIM], y0[4];
	brake_start(b, x, y0);
	dps_status s = brake_run(b, x, 0.5 * T, Y);
	if (s == DPS_OK) {
		brake_G(b, Y, y0, o->G);
		s = dps_integ_advance(b->sys, T, T, Y, b->ctl);
	}
	if (s != DPS_OK) {
		*st = s;
		return -1;
	}
	o->p1[0] = o->p1[1] = 1.0;
	o->return_err = 0;
	for (int i = 0; i < DPS_NSTATE; i++)
		o->return_err = fmax(o->return_err, fabs(Y[i] - y0[i]));
	o->dE = fabs(dps_energy(b->r, Y) - dps_energy(b->r, y0));
	return 0;
}

/* Within radius of a point of at[] (of about its period) after having
 * been 4 radius from that point. */
static int brake_meets(void *ud, const double *x)
{
	dps_brake *b = ud;
	const double T = x[brake_devs(b)];
	int met = 0;
	for (size_t i = 0; i < b->nat; i++) {
		const double *a = b->at + 3 * i, d = hypot(x[0] - a[0], x[1] - a[1]);
		if (d > 4.0 * b->radius)
			b->left[i] = 1;
		else if (b->left[i] && d < b->radius && fabs(T - a[2]) < 0.05 * a[2])
			met = 1;
	}
	return met;
}

/* The start of the origin (half-turn) condition and its derivative by
 * x[0] .. x[n - 2] (4 x 2, 4 x 3). */
static void brake_start_hook(void *ud, const double *x, double y[4], double *dy)
{
	const dps_brake *b = ud;
	const int w = brake_devs(b);
	brake_start(b, x, y);
	for (int i = 0; i < 4 * w; i++)
		dy[i] = 0;
	for (int j = 0; j < w; j++)
		dy[w * brake_along[b->origin][j] + j] = 1;
}

dps_fam_residual dps_brake_hook(dps_brake *b)
{
	return (dps_fam_residual){.ud = b, .err = b->err, .symmetric = b->origin == DPS_BRAKE_HALF,
	                          .extra = b->origin == DPS_BRAKE_HALF,
	                          .residual = brake_residual, .check = brake_check, .overtone = NULL,
	                          .meets = brake_meets,
	                          .start = b->origin != DPS_BRAKE_REST ? brake_start_hook : NULL};
}
