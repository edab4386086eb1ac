/* follow_test.c: the follower of core/family.h takes its residual as a
 * hook.  The NNM families are followed again with a second condition
 * written here, the half-period brake condition: from rest at (A1, A2) the
 * orbit is at rest again at T/2, dphi = dpsi = 0 there (the quarter-period
 * condition phi = psi = 0 at T/4 implies it by the symmetries of Eqs.
 * (6)-(7), quarter.h; it integrates twice as far and asks for velocities,
 * not angles).  Landed on the same A1, the two must give the same orbits
 * to 1e-10, through the folds of mu = 3, lambda = 0.5 too, and each orbit
 * must close on itself after its period (an integration over the full
 * period, independent of either condition). */
#include <math.h>

#include "core/family.h"
#include "core/quarter.h"
#include "core/variational.h"
#include "check.h"

static const dps_tol tol = {DPS_RTOL_DEFAULT, DPS_ATOL_DEFAULT};

/* The orbit and its deviations by A1 and A2. */
#define BRAKE_DIM (DPS_NSTATE + 8)

typedef struct {
	const dps_rods *r;
	double Tlin;
	dps_integ *sys;     /* the orbit with d/dA1, d/dA2, to T/2 */
	dps_quarter q;      /* the check over one period, its harmonics */
	dps_control *ctl;
	long calls;         /* of brake_residual: the follower went through the hook */
} brake;

/* The state of the 12-state system at T/2 = x[2] Tlin / 2 from rest at (A1, A2). */
static int brake_run(brake *b, const double x[3], double Y[BRAKE_DIM], dps_status *st)
{
	const double Y0[BRAKE_DIM] = {x[0], x[1], 0, 0, 1, 0, 0, 0, 0, 1, 0, 0};
	const double th = 0.5 * b->Tlin * x[2];
	double sc[2];
	dps_fam_scales(x, sc);
	dps_status s = dps_integ_scale_atol(b->sys, sc[0], sc[1]);
	if (s == DPS_OK)
		s = dps_integ_start(b->sys, Y0, DPS_EVENT_NONE);
	if (s == DPS_OK)
		s = dps_integ_advance(b->sys, th, th, Y, b->ctl);
	if (s != DPS_OK)
		*st = s;
	return s == DPS_OK ? 0 : -1;
}

/* G = (dphi, dpsi)(T/2); d/dA1, d/dA2 from the deviations, d/dx[2] =
 * (Tlin/2) (phi'', psi'')(T/2) of Eqs. (6)-(7). */
static int brake_residual(void *ud, const double x[3], double G[2], double DG[6], dps_status *st)
{
	brake *b = ud;
	double Y[BRAKE_DIM], f[4];
	b->calls++;
	if (brake_run(b, x, Y, st))
		return -1;
	dps_rhs(b->r, Y, f);
	for (int k = 0; k < 2; k++) {
		G[k] = Y[DPS_DPHI + k];
		DG[3 * k + 0] = Y[DPS_NSTATE + DPS_DPHI + k];
		DG[3 * k + 1] = Y[2 * DPS_NSTATE + DPS_DPHI + k];
		DG[3 * k + 2] = 0.5 * b->Tlin * f[DPS_DPHI + k];
	}
	return 0;
}

/* The orbit over one period by the quarter's check (harmonics, return_err,
 * dE), G the brake condition's own. */
static int brake_check(void *ud, const double x[3], dps_fam_orbit *o, dps_status *st)
{
	brake *b = ud;
	double Y[BRAKE_DIM];
	if (dps_quarter_orbit_of(&b->q, x, o)) {
		*st = b->q.st;
		return -1;
	}
	if (brake_run(b, x, Y, st))
		return -1;
	o->G[0] = Y[DPS_DPHI];
	o->G[1] = Y[DPS_DPSI];
	return 0;
}

static int brake_overtone(void *ud, const dps_fam_orbit *o, int c)
{
	const brake *b = ud;
	return dps_quarter_dominant(&b->q, o, c);
}

/* Family `mode` of r landed on at[0..n) by the brake condition, through
 * dps_cont_follow from the same seed as dps_family_follow's. */
static dps_status follow_brake(const dps_rods *r, const dps_cont_opts *o, dps_control *ctl, dps_table **t,
                               dps_table **ev, long *calls)
{
	dps_linear lm;
	dps_linear_modes(r, &lm);
	const double b = lm.ratio[o->mode - 1];
	brake k = {.r = r, .Tlin = 2.0 * DPS_PI / lm.omega[o->mode - 1], .ctl = ctl};
	*t = *ev = NULL;
	dps_status st = dps_integ_new_system(r, &tol, DPS_INTEGRATOR_DOP853, BRAKE_DIM, dps_tangent_rhs, &k.sys);
	if (st != DPS_OK)
		return st;
	st = dps_quarter_new(&k.q, r, k.Tlin, &tol, DPS_INTEGRATOR_DOP853, ctl);
	if (st == DPS_OK) {
		const double A1_0 = DPS_CONT_START / sqrt(1 + b * b);
		const dps_fam_seed seed = {.x = {A1_0, b * A1_0, 1.0}, .t = {1.0, b, 0.0}, .hold = 0};
		/* the velocities at T/2 are off by about what the angles at T/4 are */
		const dps_fam_residual hook = {.ud = &k, .err = k.q.err, .residual = brake_residual,
		                               .check = brake_check, .overtone = brake_overtone};
		st = dps_cont_follow(r, o, 0, k.Tlin, &seed, &hook, &tol, ctl, t, ev, NULL);
		dps_quarter_free(&k.q);
	}
	dps_integ_free(k.sys, ctl);
	*calls = k.calls;
	return st;
}

/* Both conditions on family `mode` of (mu, la) landed on at[0..n): the same
 * rows (A1 exactly, A2 and period to 1e-10 relative), `rows` of them, each
 * orbit closing to 1e-9; the same folds in A1 (to 1e-8). */
static void same_family(double mu, double la, int mode, const double *at, size_t n, size_t rows)
{
	const dps_rods r = {mu, la};
	const dps_cont_opts o = {.mode = mode, .by = DPS_CONT_A1, .at = at, .nat = n, .Eend = NAN,
	                         .ds = 0.02, .maxsteps = 2000};
	dps_control cq = {0}, cb = {0};
	dps_table *tq, *eq, *tb, *eb;
	dps_status sq = dps_nnm_continue(&r, &o, &tol, &cq, &tq, &eq);
	long calls = 0;
	dps_status sb = follow_brake(&r, &o, &cb, &tb, &eb, &calls);
	int ok = sq == DPS_OK && sb == DPS_OK && calls > 0 && tq->nrows == rows && tb->nrows == rows;
	double dA2 = ok ? 0 : INFINITY, dT = dA2, ret = dA2, dfold = dA2;
	for (size_t i = 0; ok && i < rows; i++) {
		const double a = dps_table_get(tq, i, DPS_FAM_A2), c = dps_table_get(tb, i, DPS_FAM_A2);
		const double Ta = dps_table_get(tq, i, DPS_FAM_PERIOD_COL), Tb = dps_table_get(tb, i, DPS_FAM_PERIOD_COL);
		ok &= dps_table_get(tq, i, DPS_FAM_A1) == dps_table_get(tb, i, DPS_FAM_A1);
		dA2 = fmax(dA2, fabs(a - c) / fabs(a));
		dT = fmax(dT, fabs(Ta - Tb) / Ta);
		ret = fmax(ret, fmax(dps_table_get(tq, i, DPS_FAM_RETURN_ERR), dps_table_get(tb, i, DPS_FAM_RETURN_ERR)));
	}
	/* the folds in A1 of both events tables, in order */
	size_t fq = 0, fb = 0;
	for (size_t i = 0, j = 0; ok && i < eq->nrows; i++) {
		if (dps_table_get(eq, i, DPS_CONT_EV_KIND) != DPS_CONT_EV_FOLD_A1)
			continue;
		fq++;
		while (j < eb->nrows && dps_table_get(eb, j, DPS_CONT_EV_KIND) != DPS_CONT_EV_FOLD_A1)
			j++;
		if (j == eb->nrows)
			break;
		fb++;
		dfold = fmax(dfold, fabs(dps_table_get(eq, i, DPS_CONT_EV_A1) - dps_table_get(eb, j, DPS_CONT_EV_A1)));
		j++;
	}
	if (ok && fq == 0)
		dfold = 0;
	check(ok && fq == fb && dA2 < 1e-10 && dT < 1e-10 && ret < 1e-9 && dfold < 1e-8,
	      "mu = %g, lambda = %g, mode %d, %zu rows: the half-period brake condition lands on the "
	      "quarter-period condition's orbits (A2 to %.1e, period to %.1e relative; %ld evaluations "
	      "of the brake residual), every orbit closes to %.1e, %zu folds in A1 alike (to %.1e)",
	      mu, la, mode, rows, dA2, dT, calls, ret, fq, dfold);
	dps_table_free(tq);
	dps_table_free(eq);
	dps_table_free(tb);
	dps_table_free(eb);
}

int main(void)
{
	/* the paper's equal rods, both families up to A1 = 0.6 */
	const double A1[] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
	same_family(1, 1, 1, A1, 6, 6);
	same_family(1, 1, 2, A1, 6, 6);
	/* NNM2 of mu = 3, lambda = 0.5 folds twice in A1: three orbits at A1 = 0.285 */
	const double A1f[] = {0.285};
	same_family(3, 0.5, 2, A1f, 1, 3);
	return check_done();
}
