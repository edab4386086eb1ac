/* follow_test.c: the follower of core/family.h takes its residual as a
 * hook.  The NNM families are followed again with the two reversible
 * conditions of branch_brake.h (the hooks the branches use, shared, not
 * copied here): the brake condition, from rest at (A1, A2) at rest again
 * at T/2, and the origin condition, from phi = psi = 0 with velocities
 * (V1, V2) through it again at T/2.  The NNMs keep both (the quarter-period
 * condition phi = psi = 0 at T/4 implies them by the symmetries of Eqs.
 * (6)-(7), quarter.h), so either must land on the quarter-period
 * condition's orbits (quarter.c, code apart from the hooks): the brake
 * condition on the same A1 to 1e-10, through the folds of mu = 3, lambda =
 * 0.5 too, the origin condition on the same E (the follower's energy from
 * a start with velocities) to the same period.  And each orbit must close
 * on itself after its period by the long-double RK4 of reference.h,
 * independent of both conditions and of the follower. */
#include <math.h>

#include "core/branch_brake.h"
#include "core/family.h"
#include "check.h"
#include "reference.h"

static const dps_tol tol = {DPS_RTOL_DEFAULT, DPS_ATOL_DEFAULT};

/* RK4 steps of the reference over a period (periods here up to 12: a
 * step under 6e-4, an error ~ h^4 far below the 1e-9 asked). */
#define REF_STEPS 20000

/* max |y(T) - y(0)| over max |y(0)| from y0 by the reference. */
static double ref_return(double mu, double la, const double y0[4], double T)
{
	ld y[4] = {y0[0], y0[1], y0[2], y0[3]};
	const ld h = T / REF_STEPS;
	for (int j = 0; j < REF_STEPS; j++) {
		ld n[4];
		ref_step(mu, la, y, h, n);
		for (int v = 0; v < 4; v++)
			y[v] = n[v];
	}
	double e = 0, big = 0;
	for (int v = 0; v < 4; v++) {
		e = fmax(e, fabs((double)y[v] - y0[v]));
		big = fmax(big, fabs(y0[v]));
	}
	return e / big;
}

/* Family `mode` of r followed with b's hook as o asks, from the linear
 * mode of Eq. (16) at amplitude DPS_CONT_START (dps_family_follow's
 * start): at rest at (A1, A2) = A (1, b), or through the origin with
 * velocities omega A (1, b), the linear orbit's a quarter period on (up to
 * the sign, which S turns). */
static dps_status follow_hook(const dps_rods *r, const dps_cont_opts *o, int origin, dps_control *ctl,
                              dps_table **t, dps_table **ev)
{
	dps_linear lm;
	dps_linear_modes(r, &lm);
	const double b = lm.ratio[o->mode - 1], w = lm.omega[o->mode - 1];
	const double A = DPS_CONT_START / sqrt(1 + b * b) * (origin ? w : 1);
	dps_brake k;
	*t = *ev = NULL;
	dps_status st = dps_brake_new(&k, r, origin, 2.0 * DPS_PI / w, &tol, ctl);
	if (st == DPS_OK) {
		const dps_fam_seed seed = {.x = {A, b * A, 1.0}, .t = {1.0, b, 0.0}, .hold = 0};
		const dps_fam_residual hook = dps_brake_hook(&k);
		st = dps_cont_follow(r, o, 0, k.Tlin, &seed, &hook, &tol, ctl, t, ev, NULL);
	}
	dps_brake_free(&k);
	return st;
}

/* The brake condition on family `mode` of (mu, la) landed on at[0..n):
 * the quarter-period condition's rows (A1 exactly, A2 and period to 1e-10
 * relative), `rows` of them, each orbit closing to 1e-9 by the reference;
 * the same folds in A1 (to 1e-8). */
static void same_family(double mu, double la, int mode, const double *at, size_t n, size_t rows)
{
	const dps_rods r = {mu, la};
	const dps_cont_opts o = {.mode = mode, .by = DPS_CONT_A1, .at = at, .nat = n, .Eend = NAN,
	                         .ds = 0.02, .maxsteps = 2000};
	dps_control cq = {0}, cb = {0};
	dps_table *tq, *eq, *tb, *eb;
	dps_status sq = dps_nnm_continue(&r, &o, &tol, &cq, &tq, &eq);
	dps_status sb = follow_hook(&r, &o, 0, &cb, &tb, &eb);
	int ok = sq == DPS_OK && sb == DPS_OK && tq->nrows == rows && tb->nrows == rows;
	double dA2 = ok ? 0 : INFINITY, dT = dA2, ret = dA2, dfold = dA2;
	for (size_t i = 0; ok && i < rows; i++) {
		const double a = dps_table_get(tq, i, DPS_FAM_A2), c = dps_table_get(tb, i, DPS_FAM_A2);
		const double Ta = dps_table_get(tq, i, DPS_FAM_PERIOD_COL), Tb = dps_table_get(tb, i, DPS_FAM_PERIOD_COL);
		const double y0[4] = {dps_table_get(tb, i, DPS_FAM_A1), c, 0, 0};
		ok &= dps_table_get(tq, i, DPS_FAM_A1) == y0[0];
		dA2 = fmax(dA2, fabs(a - c) / fabs(a));
		dT = fmax(dT, fabs(Ta - Tb) / Ta);
		ret = fmax(ret, ref_return(mu, la, y0, Tb));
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
	      "quarter-period condition's orbits (A2 to %.1e, period to %.1e relative), every orbit closes to "
	      "%.1e by long-double RK4 (1e-9 asked), %zu folds in A1 alike (to %.1e)",
	      mu, la, mode, rows, dA2, dT, ret, fq, dfold);
	dps_table_free(tq);
	dps_table_free(eq);
	dps_table_free(tb);
	dps_table_free(eb);
}

/* The origin condition on family `mode` of (mu, la) landed on E[0..n):
 * the quarter-period condition's rows at the same E (its E column the
 * energy of the start (0, 0, V1, V2), within 1e-12 of E), periods to
 * 1e-10 relative, each orbit from (0, 0, V1, V2) closing to 1e-9 by the
 * reference and with the energy of the row of the same E (Eq. 8, the
 * reference's). */
static void same_energy(double mu, double la, int mode, const double *E, size_t n)
{
	const dps_rods r = {mu, la};
	const dps_cont_opts o = {.mode = mode, .by = DPS_CONT_E, .at = E, .nat = n, .Eend = NAN,
	                         .ds = 0.02, .maxsteps = 2000};
	dps_control cq = {0}, co = {0};
	dps_table *tq, *eq, *to, *eo;
	dps_status sq = dps_nnm_continue(&r, &o, &tol, &cq, &tq, &eq);
	dps_status so = follow_hook(&r, &o, 1, &co, &to, &eo);
	int ok = sq == DPS_OK && so == DPS_OK && tq->nrows == n && to->nrows == n;
	double dT = ok ? 0 : INFINITY, ret = dT, dE = dT;
	for (size_t i = 0; ok && i < n; i++) {
		const double Ta = dps_table_get(tq, i, DPS_FAM_PERIOD_COL), Tb = dps_table_get(to, i, DPS_FAM_PERIOD_COL);
		const double y0[4] = {0, 0, dps_table_get(to, i, DPS_FAM_A1), dps_table_get(to, i, DPS_FAM_A2)};
		const ld yl[4] = {0, 0, y0[2], y0[3]};
		dT = fmax(dT, fabs(Ta - Tb) / Ta);
		ret = fmax(ret, ref_return(mu, la, y0, Tb));
		dE = fmax(dE, fmax(fabs(dps_table_get(to, i, DPS_FAM_E) - E[i]), fabs((double)ref_energy(mu, la, yl) - E[i])));
	}
	check(ok && dT < 1e-10 && ret < 1e-9 && dE < 1e-12,
	      "mu = %g, lambda = %g, mode %d, %zu energies: the origin condition (from phi = psi = 0 with "
	      "velocities) lands on the quarter-period condition's orbits of the same E (period to %.1e "
	      "relative), every orbit closes to %.1e by long-double RK4 (1e-9 asked), its energy by the "
	      "reference within %.1e of E",
	      mu, la, mode, n, dT, ret, dE);
	dps_table_free(tq);
	dps_table_free(eq);
	dps_table_free(to);
	dps_table_free(eo);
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
	/* the origin condition, equal rods, Emin = -2 < E < Esep = -1 */
	const double E[] = {-1.9, -1.7, -1.5, -1.3, -1.1};
	same_energy(1, 1, 1, E, 5);
	same_energy(1, 1, 2, E, 5);
	return check_done();
}
