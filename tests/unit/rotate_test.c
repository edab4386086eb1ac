/* rotate_test.c: the rotations of one rod (rotate.h) against the
 * long-double RK4 of reference.h.  Every row is a periodic orbit up to a
 * turn of its spinning rod: from its start (the upright point, velocities
 * w1, w2) the reference is at the hanging point at T/2, and back at the
 * start one turn on at T to 1e-9 relative to the state's size (on the
 * rows whose Floquet multipliers do not amplify the start's rounding past
 * that over the second half);
 * its energy is the reference's at the start and at T.  The families fold
 * above the separatrix energy, and near the fold the period follows the
 * saddle's log law, T = -(1/lambda_u) ln h + C, lambda_u from the
 * reference's own linearisation at the upright point. */
#include <math.h>
#include <stdlib.h>

#include "core/rotate.h"
#include "check.h"
#include "reference.h"

static const dps_tol tol = {DPS_RTOL_DEFAULT, DPS_ATOL_DEFAULT};

/* The reference's step: about 2e-4 time units, a whole number of steps
 * per half period (at 2e-3 its own energy drifted by 1e-9 over a period
 * of the spinning rod: RK4's error goes as h^4). */
#define REF_H 2e-4L

/* The reference from y over time t in n equal steps. */
static void ref_run(ld mu, ld la, ld y[4], ld t)
{
	const long n = (long)ceill(t / REF_H);
	for (long i = 0; i < n; i++)
		ref_step(mu, la, y, t / n, y);
}

/* Rows whose largest multiplier exceeds this (|z| + 2, z = l + 1/l) are
 * checked at T/2 only: over the second half the start's own error (1e-12)
 * grows by up to sqrt of it. */
#define AMPLIFY_MAX 1e4

/* Every row of family `spin` of rods (mu, la) at the energies E. */
static void check_rows(double mu, double la, int spin, const double *E, size_t n)
{
	const dps_rods r = {mu, la};
	dps_table *t = NULL, *ev = NULL;
	dps_fam_result end[2];
	dps_status st = dps_rotate(&r, spin, E, n, &tol, NULL, &t, &ev, end);
	check(st == DPS_OK && t && t->nrows > 0, "mu = %g, lambda = %g, spin %d: %zu rows", mu, la, spin,
	      t ? t->nrows : 0);
	if (!t)
		return;
	double q[2], Etop;
	dps_rotate_top(&r, spin, q, &Etop);
	double half = 0, full = 0, energy = 0;
	size_t nfull = 0;
	for (size_t i = 0; i < t->nrows; i++) {
		const double T = dps_table_get(t, i, DPS_ROT_PERIOD), z = dps_table_get(t, i, DPS_ROT_Z);
		ld y[4] = {q[0], q[1], dps_table_get(t, i, DPS_ROT_W1), dps_table_get(t, i, DPS_ROT_W2)};
		const ld y0[4] = {y[0], y[1], y[2], y[3]};
		const ld E0 = ref_energy(mu, la, y);
		energy = fmax(energy, (double)fabsl(E0 - dps_table_get(t, i, DPS_ROT_E)));
		ref_run(mu, la, y, 0.5L * T);
		/* the hanging point half a turn on */
		const int both = spin == DPS_SPIN_BOTH;
		const ld h0 = q[0] + (spin == DPS_SPIN_PHI || both ? DPS_PI : 0);
		const ld h1 = q[1] + (spin == DPS_SPIN_PSI || both ? DPS_PI : 0);
		half = fmax(half, (double)fmaxl(fabsl(y[0] - h0), fabsl(y[1] - h1)));
		ref_run(mu, la, y, 0.5L * T);
		energy = fmax(energy, (double)fabsl(ref_energy(mu, la, y) - E0));
		if (fabs(z) + 2 < AMPLIFY_MAX) {
			/* relative to the size of the state at T */
			const ld shift[4] = {2 * (h0 - q[0]), 2 * (h1 - q[1]), 0, 0};
			ld err = 0, size = 0;
			for (int k = 0; k < 4; k++) {
				err = fmaxl(err, fabsl(y[k] - y0[k] - shift[k]));
				size = fmaxl(size, fabsl(y0[k] + shift[k]));
			}
			full = fmax(full, (double)(err / size));
			nfull++;
		}
		CHECK(dps_table_get(t, i, DPS_ROT_E) > Etop, "row %zu above the separatrix energy", i);
	}
	check(half < 1e-10, "  at the hanging point at T/2 (reference): worst %.2e", half);
	check(full < 1e-9, "  back at the start one turn on at T (%zu rows): worst %.2e relative", nfull, full);
	check(energy < 1e-10, "  E of the row = the reference's at 0 and at T: worst %.2e", energy);
	/* the family folds above the separatrix energy (an event of kind 3) */
	double Efold = NAN;
	for (size_t i = 0; ev && i < ev->nrows; i++)
		if (dps_table_get(ev, i, DPS_CONT_EV_KIND) == DPS_CONT_EV_FOLD_E)
			Efold = dps_table_get(ev, i, DPS_CONT_EV_E);
	check(Efold > Etop, "  folds in E at E = %.8g above Etop = %.8g", Efold, Etop);
	dps_table_free(t);
	dps_table_free(ev);
}

/* The upright point's eigenvalues from the reference's right-hand side:
 * its Jacobian by central differences (long double), then the 2 x 2
 * second-order problem q'' = A q of its lower-left block. */
static void upright(ld mu, ld la, const double q[2], ld *lu, ld eu[2], ld ec[2])
{
	ld A[2][2];
	const ld e = 1e-7L;
	for (int j = 0; j < 2; j++) {
		ld yp[4] = {q[0], q[1], 0, 0}, ym[4] = {q[0], q[1], 0, 0}, dp[4], dm[4];
		yp[j] += e;
		ym[j] -= e;
		ref_rhs(mu, la, yp, dp);
		ref_rhs(mu, la, ym, dm);
		for (int i = 0; i < 2; i++)
			A[i][j] = (dp[2 + i] - dm[2 + i]) / (2 * e);
	}
	const ld tr = A[0][0] + A[1][1], det = A[0][0] * A[1][1] - A[0][1] * A[1][0];
	const ld s1 = 0.5L * (tr + sqrtl(tr * tr - 4 * det)), s2 = 0.5L * (tr - sqrtl(tr * tr - 4 * det));
	*lu = sqrtl(s1);
	eu[0] = A[0][1], eu[1] = s1 - A[0][0];
	ec[0] = A[0][1], ec[1] = s2 - A[0][0];
}

/* Near the fold of psi's family of (mu, la): T against ln h, h the energy
 * of the saddle mode in the start's velocities, fitted by least squares
 * over the rows on both sides of the fold up to twice its distance from
 * Esep, where the orbit passes the upright point slowly on both: the
 * slope is -1/lambda_u. */
static void check_log_law(double mu, double la)
{
	const dps_rods r = {mu, la};
	double q[2], Etop;
	dps_rotate_top(&r, DPS_SPIN_PSI, q, &Etop);
	/* the fold, then energies from just above it */
	double E[24] = {0.5 * (Etop + 1)}, Efold = NAN;
	dps_table *t = NULL, *ev = NULL;
	dps_status st = dps_rotate(&r, DPS_SPIN_PSI, E, 1, &tol, NULL, &t, &ev, NULL);
	for (size_t i = 0; st == DPS_OK && i < ev->nrows; i++)
		if (dps_table_get(ev, i, DPS_CONT_EV_KIND) == DPS_CONT_EV_FOLD_E)
			Efold = dps_table_get(ev, i, DPS_CONT_EV_E);
	dps_table_free(t);
	dps_table_free(ev);
	t = NULL;
	const double d = Efold - Etop;
	for (int k = 0; k < 24; k++)
		E[k] = Efold + d * pow(10, -4.0 + k / 6.0);
	st = dps_rotate(&r, DPS_SPIN_PSI, E, 24, &tol, NULL, &t, NULL, NULL);
	ld lu, eu[2], ec[2];
	upright(mu, la, q, &lu, eu, ec);
	double sx = 0, sy = 0, sxx = 0, sxy = 0, hmin = INFINITY, hmax = 0;
	int m = 0;
	for (size_t i = 0; st == DPS_OK && i < t->nrows; i++) {
		if (!(dps_table_get(t, i, DPS_ROT_E) - Etop < 2 * d))
			continue;
		const ld w1 = dps_table_get(t, i, DPS_ROT_W1), w2 = dps_table_get(t, i, DPS_ROT_W2);
		/* w = a eu + b ec; the saddle mode's share a eu, its kinetic energy
		 * (the modes are orthogonal in the mass matrix) */
		const ld a = (w1 * ec[1] - w2 * ec[0]) / (eu[0] * ec[1] - eu[1] * ec[0]);
		const ld ys[4] = {q[0], q[1], a * eu[0], a * eu[1]}, y0[4] = {q[0], q[1], 0, 0};
		const double h = (double)(ref_energy(mu, la, ys) - ref_energy(mu, la, y0));
		const double x = log(h), y = dps_table_get(t, i, DPS_ROT_PERIOD);
		hmin = fmin(hmin, h), hmax = fmax(hmax, h);
		sx += x, sy += y, sxx += x * x, sxy += x * y;
		m++;
	}
	const double slope = (m * sxy - sx * sy) / (m * sxx - sx * sx);
	check(st == DPS_OK && m >= 8 && fabs(-slope * (double)lu - 1) < 1e-2,
	      "log law at mu = %g, lambda = %g, fold at E - Esep = %.3e: slope of T in ln h %.6f over %d rows "
	      "(h from %.1e to %.1e), -1/lambda_u = %.6f (ratio %.5f)", mu, la, d, slope, m, hmin, hmax,
	      -1 / (double)lu, -slope * (double)lu);
	dps_table_free(t);
}

int main(void)
{
	/* the paper's rods, both spins, from just above each fold to Emax */
	static const double la[2] = {1, 4.0 / 3};
	for (int p = 0; p < 2; p++)
		for (int spin = DPS_SPIN_PHI; spin <= DPS_SPIN_PSI; spin++) {
			const dps_rods r = {1, la[p]};
			dps_levels lv;
			dps_levels_of(&r, &lv);
			double q[2], Etop, E[12];
			dps_rotate_top(&r, spin, q, &Etop);
			for (int k = 0; k < 12; k++)
				E[k] = Etop + (lv.Emax - Etop) * (0.1 + 0.9 * k / 12.0);
			check_rows(1, la[p], spin, E, 12);
		}
	/* both rods, above Emax: through (pi, pi) and (2 pi, 2 pi) at T/2;
	 * from Emax up to Emax + 3 (Emax - Emin), past the fold both ways */
	static const double rods_both[3][2] = {{1, 1}, {1, 4.0 / 3}, {3, 0.5}};
	for (int p = 0; p < 3; p++) {
		const dps_rods r = {rods_both[p][0], rods_both[p][1]};
		dps_levels lv;
		dps_levels_of(&r, &lv);
		double E[12];
		for (int k = 0; k < 12; k++)
			E[k] = lv.Emax + 3 * (lv.Emax - lv.Emin) * (k + 1) / 12.0;
		check_rows(r.mu, r.lambda, DPS_SPIN_BOTH, E, 12);
	}
	/* a short upper rod: the fold within 1.1e-5 of Esep, where the modes of
	 * the upright point are the orbit's (at mu = 0.001, lambda = 1 the fold
	 * is 6e-5 above Esep but h there is 5-10 % of the upper rod's barrier
	 * lambda mu, and the slope is 3 % off) */
	check_log_law(1, 0.1);
	/* bad input */
	dps_table *t = NULL;
	const dps_rods r = {1, 1};
	const double Ebad = -1.5;
	check(dps_rotate(&r, DPS_SPIN_PSI, &Ebad, 1, &tol, NULL, &t, NULL, NULL) == DPS_EPARAM && !t,
	      "E below Esep: DPS_EPARAM");
	check(dps_rotate(&r, 4, &Ebad, 1, &tol, NULL, &t, NULL, NULL) == DPS_EPARAM, "spin 4: DPS_EPARAM");
	const double Ebelow = 1.999, Eabove = 2 + 100.0 * 4 + 1e-9;   /* Emax = 2, Emin = -2 */
	check(dps_rotate(&r, DPS_SPIN_BOTH, &Ebelow, 1, &tol, NULL, &t, NULL, NULL) == DPS_EPARAM
	              && dps_rotate(&r, DPS_SPIN_BOTH, &Eabove, 1, &tol, NULL, &t, NULL, NULL) == DPS_EPARAM,
	      "both rods below Emax or past Emax + 100 (Emax - Emin): DPS_EPARAM");
	return check_done();
}
