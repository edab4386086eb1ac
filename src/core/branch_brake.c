/* branch_brake.c: the brake and the origin conditions at the half period
 * as the follower's hooks (branch_brake.h). */
#include <math.h>

#include "core/branch_brake.h"
#include "core/variational.h"

/* The orbit and its deviations by x[0] and x[1]. */
#define BRAKE_DIM (DPS_NSTATE + 8)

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
	*b = (dps_brake){.r = r, .origin = origin != 0, .Tlin = Tlin, .ctl = ctl,
	                 .err = BRAKE_ERR * (tol ? tol->rtol : DPS_RTOL_DEFAULT) / DPS_RTOL_DEFAULT};
	return dps_integ_new_system(r, tol, DPS_INTEGRATOR_CVODE, BRAKE_DIM, dps_tangent_rhs, &b->sys);
}

void dps_brake_free(dps_brake *b)
{
	dps_integ_free(b->sys, b->ctl);
	b->sys = NULL;
}

/* From x's start to t with the deviations by x[0], x[1]: Y. */
static dps_status brake_run(dps_brake *b, const double x[3], double t, double Y[BRAKE_DIM])
{
	const int v = b->origin ? 2 : 0;
	double Y0[BRAKE_DIM] = {0}, s[2];
	dps_fam_start(b->origin, x, Y0);
	Y0[DPS_NSTATE + v] = 1;
	Y0[2 * DPS_NSTATE + v + 1] = 1;
	dps_fam_scales(x, s);
	dps_status st = s[0] > 0 && s[1] > 0 ? dps_integ_scale_atol(b->sys, s[0], s[1]) : DPS_EPARAM;
	if (st == DPS_OK)
		st = dps_integ_start(b->sys, Y0, DPS_EVENT_NONE);
	if (st == DPS_OK)
		st = dps_integ_advance(b->sys, t, t, Y, b->ctl);
	return st;
}

/* G = (dphi, dpsi)(T/2) (brake), (phi, psi)(T/2) (origin); d/dx[0],
 * d/dx[1] from the deviations, d/dx[2] = (Tlin/2) times G's rate at T/2
 * (Eqs. 6-7). */
static int brake_residual(void *ud, const double x[3], double G[2], double DG[6], dps_status *st)
{
	dps_brake *b = ud;
	const int g = b->origin ? DPS_PHI : DPS_DPHI;
	double Y[BRAKE_DIM], f[4];
	dps_status s = brake_run(b, x, 0.5 * b->Tlin * x[2], Y);
	if (s != DPS_OK) {
		*st = s;
		return -1;
	}
	dps_rhs(b->r, Y, f);
	for (int k = 0; k < 2; k++) {
		G[k] = Y[g + k];
		DG[3 * k + 0] = Y[DPS_NSTATE + g + k];
		DG[3 * k + 1] = Y[2 * DPS_NSTATE + g + k];
		DG[3 * k + 2] = 0.5 * b->Tlin * f[g + k];
	}
	return 0;
}

/* The residual's run, then on to T: G, return_err, dE. */
static int brake_check(void *ud, const double x[3], dps_fam_orbit *o, dps_status *st)
{
	dps_brake *b = ud;
	const double T = b->Tlin * x[2];
	const int g = b->origin ? DPS_PHI : DPS_DPHI;
	double Y[BRAKE_DIM], y0[4];
	dps_fam_start(b->origin, x, y0);
	dps_status s = brake_run(b, x, 0.5 * T, Y);
	if (s == DPS_OK) {
		o->G[0] = Y[g];
		o->G[1] = Y[g + 1];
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
static int brake_meets(void *ud, const double x[3])
{
	dps_brake *b = ud;
	int met = 0;
	for (size_t i = 0; i < b->nat; i++) {
		const double *a = b->at + 3 * i, d = hypot(x[0] - a[0], x[1] - a[1]);
		if (d > 4.0 * b->radius)
			b->left[i] = 1;
		else if (b->left[i] && d < b->radius && fabs(x[2] - a[2]) < 0.05 * a[2])
			met = 1;
	}
	return met;
}

/* The origin condition's start (0, 0, V1, V2) and its derivative by (V1, V2). */
static void origin_start(void *ud, const double x[3], double y[4], double dy[8])
{
	(void)ud;
	static const double d[8] = {0, 0, 0, 0, 1, 0, 0, 1};
	dps_fam_start(1, x, y);
	for (int k = 0; k < 8; k++)
		dy[k] = d[k];
}

dps_fam_residual dps_brake_hook(dps_brake *b)
{
	return (dps_fam_residual){.ud = b, .err = b->err, .symmetric = 0, .residual = brake_residual,
	                          .check = brake_check, .overtone = NULL, .meets = brake_meets,
	                          .start = b->origin ? origin_start : NULL};
}
