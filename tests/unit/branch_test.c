/* branch_test.c: the bifurcation points of dps_bif (branch.h) against a
 * direct scan of the Floquet multipliers along the family: its orbits by
 * shooting (dps_nnm_to, not the continuation), the monodromy matrix over
 * the period (dps_floquet_nnm) and the fundamental matrix over half of it
 * (dps_monodromy).  Each point is where the scan's test function changes
 * sign, to 1e-6 in A1, and the scan finds no sign change that dps_bif
 * misses.  Every orbit of a branch (dps_branch) returns to its start after
 * its period, by the long-double RK4 of reference.h, and has its new
 * harmonics where the point's p:q says, both families of each point
 * (check_branch); at +1 of type 3 the half-turn orbits, S-symmetric, and
 * their multipliers against the reference's monodromy (check_half). */
#include <math.h>
#include <stdlib.h>
#include <stdio.h>
#include <string.h>

#include "core/branch.h"
#include "core/family.h"
#include "core/floquet.h"
#include "check.h"
#include "reference.h"

static const dps_tol tol = {DPS_RTOL_DEFAULT, DPS_ATOL_DEFAULT};

/* The scan's spacing near a point (linear interpolation: ~h^2 off) and
 * over the whole family. */
#define FINE 1e-4
#define COARSE 0.005
#define MAXSCAN 400

/* At the orbits A1[0..n) by shooting: z = tr M - 2 of the monodromy
 * matrix and the half map's zh = -tr P - 2 (P over T/2, S = -I).  The
 * number of orbits found. */
static size_t scan(const dps_rods *r, int mode, const double *A1, size_t n, double *z, double *zh)
{
	dps_table *f = NULL;
	dps_status st = dps_floquet_nnm(r, mode, A1, n, NAN, &tol, NULL, &f);
	if ((st != DPS_OK && st != DPS_EBRANCH) || !f)
		return 0;
	size_t m = f->nrows;
	for (size_t i = 0; i < m; i++) {
		const double y0[4] = {dps_table_get(f, i, 0), dps_table_get(f, i, 1), 0, 0};
		double P[16];
		z[i] = dps_table_get(f, i, 9);
		if (dps_monodromy(r, y0, 0.5 * dps_table_get(f, i, 3), &tol, NULL, P, NULL) != DPS_OK) {
			m = i;
			break;
		}
		zh[i] = -(P[0] + P[5] + P[10] + P[15]) - 2.0;
	}
	dps_table_free(f);
	return m;
}

/* The test function of a point of type `type` and multiplier p:q: z -
 * 2 cos(2 pi p/q), or zh for -1. */
static double test_fn(int type, int p, int q, double z, double zh)
{
	return type == DPS_BIF_DOUBLING ? zh : z - 2.0 * cos(2.0 * DPS_PI * p / q);
}

static int changes(double a, double b)
{
	return (a > 0) != (b > 0);
}

/* At a point of type 4 or 5 (period m T = 2T, q T; m = 1 at +1) from y0
 * over T: N = M^m - I, M the monodromy matrix.  Its fixed directions are
 * those of the two families that split off and the time shift f(y0) (at
 * rest (0, 0, phi'', psi''), Eqs. 6-7).  sv[0], sv[1]: the least and the
 * largest singular value of N's rest columns, sv[2], sv[3] of its
 * velocity columns, over |N|.  At rest: sv[3] is 0 when both velocity
 * directions are fixed (the time shift and the second family's, a
 * velocity at (A1, A2) with no part at rest), sv[0] 0 for the brake
 * family's direction (branch's seed). */
static int fixed_directions(const dps_rods *r, const double y0[4], double T, int m, double sv[4])
{
	double M[16], N[16], W[16];
	if (dps_monodromy(r, y0, T, &tol, NULL, M, NULL) != DPS_OK)
		return -1;
	for (int i = 0; i < 16; i++)
		N[i] = M[i];
	for (int k = 1; k < m; k++) {
		for (int i = 0; i < 4; i++)
			for (int j = 0; j < 4; j++) {
				W[4 * i + j] = 0;
				for (int l = 0; l < 4; l++)
					W[4 * i + j] += N[4 * i + l] * M[4 * l + j];
			}
		for (int i = 0; i < 16; i++)
			N[i] = W[i];
	}
	double big = 0;
	for (int i = 0; i < 4; i++)
		N[5 * i] -= 1.0;
	for (int i = 0; i < 16; i++)
		big = fmax(big, fabs(N[i]));
	for (int c = 0; c < 2; c++) {
		double g00 = 0, g01 = 0, g11 = 0;
		for (int i = 0; i < 4; i++) {
			g00 += N[4 * i + 2 * c] * N[4 * i + 2 * c];
			g01 += N[4 * i + 2 * c] * N[4 * i + 2 * c + 1];
			g11 += N[4 * i + 2 * c + 1] * N[4 * i + 2 * c + 1];
		}
		const double h = hypot(0.5 * (g00 - g11), g01);
		sv[2 * c] = sqrt(fmax(0.5 * (g00 + g11) - h, 0)) / big;
		sv[2 * c + 1] = sqrt(0.5 * (g00 + g11) + h) / big;
	}
	return 0;
}

/* Family `mode` of (mu, la): each point of dps_bif within 1e-6 in A1 of
 * the fine scan's root, and as many points of each p:q as the coarse scan
 * has sign changes (counting to A1 = A1end). */
static void check_family(double mu, double la, int mode, double A1end, size_t expect)
{
	const dps_rods r = {mu, la};
	const dps_cont_opts o = {.mode = mode, .by = DPS_CONT_STEPS, .Eend = NAN, .ds = 0.02,
	                         .maxsteps = 2000, .qmax = 5};
	dps_table *t = NULL;
	dps_status st = dps_bif(&r, &o, &tol, NULL, &t);
	if (st != DPS_OK) {
		check(0, "mu = %g, lambda = %g, mode %d: dps_bif failed (%s)", mu, la, mode, dps_status_string(st));
		return;
	}
	double worst = 0, A1[MAXSCAN], z[MAXSCAN], zh[MAXSCAN], vel = 0, rest = 0;
	int pairs = 0;
	for (size_t i = 0; i < t->nrows; i++) {
		const double a = dps_table_get(t, i, DPS_BIF_A1);
		const int type = (int)dps_table_get(t, i, DPS_BIF_TYPE);
		const int p = (int)dps_table_get(t, i, DPS_BIF_P), q = (int)dps_table_get(t, i, DPS_BIF_Q);
		double sv[4];
		const double y0[4] = {a, dps_table_get(t, i, DPS_BIF_A2), 0, 0};
		if ((type == DPS_BIF_DOUBLING || type == DPS_BIF_RESONANCE)
		    && fixed_directions(&r, y0, 2.0 * DPS_PI / dps_table_get(t, i, DPS_BIF_OMEGA), q, sv) == 0) {
			vel = fmax(vel, sv[3]);
			rest = fmax(rest, sv[0]);
			pairs++;
		}
		const double k0 = floor(a / FINE) - 2;
		for (int k = 0; k < 6; k++)
			A1[k] = (k0 + k) * FINE;
		const size_t m = scan(&r, mode, A1, 6, z, zh);
		double root = INFINITY;
		for (size_t k = 0; k + 1 < m; k++) {
			const double g0 = test_fn(type, p, q, z[k], zh[k]), g1 = test_fn(type, p, q, z[k + 1], zh[k + 1]);
			if (changes(g0, g1))
				root = A1[k] - g0 * (A1[k + 1] - A1[k]) / (g1 - g0);
		}
		worst = fmax(worst, fabs(root - a));
	}
	/* the coarse scan: sign changes of every test function */
	size_t n = 0;
	for (; n < MAXSCAN && (n + 1) * COARSE < A1end; n++)
		A1[n] = (n + 1) * COARSE;
	size_t missed = 0, found = 0;
	const size_t m = scan(&r, mode, A1, n, z, zh);
	for (int q = 2; q <= 5; q++)
		for (int p = 1; 2 * p <= q; p++) {
			if (p == 2 && q == 4)
				continue;
			const int type = q == 2 ? DPS_BIF_DOUBLING : DPS_BIF_RESONANCE;
			size_t crossings = 0, rows = 0;
			for (size_t k = 0; k + 1 < m; k++)
				crossings += changes(test_fn(type, p, q, z[k], zh[k]), test_fn(type, p, q, z[k + 1], zh[k + 1]));
			for (size_t i = 0; i < t->nrows; i++)
				rows += dps_table_get(t, i, DPS_BIF_P) == p && dps_table_get(t, i, DPS_BIF_Q) == q
				        && dps_table_get(t, i, DPS_BIF_A1) < A1[m - 1];
			missed += crossings != rows;
			found += rows;
		}
	check(pairs > 0 && vel < 1e-8 && rest < 1e-6,
	      "mu = %g, lambda = %g, NNM%d: at its %d points of types 4 and 5, M^m - I is %.1e of its size on the "
	      "velocities at (A1, A2) (1e-8 asked: fixed, the time shift and the second family, no part at rest) "
	      "and has a direction at rest within %.1e (1e-6 asked: the brake family)",
	      mu, la, mode, pairs, vel, rest);
	check(t->nrows == expect && worst < 1e-6 && missed == 0 && m > 0,
	      "mu = %g, lambda = %g, NNM%d: %zu bifurcation points (%zu expected), each within %.1e of a direct "
	      "scan of the multipliers at spacing %g (1e-6 asked); the scan at spacing %g finds the same %zu "
	      "crossings of -1 and p:q up to q = 5 (%zu test functions disagree)",
	      mu, la, mode, t->nrows, expect, worst, FINE, COARSE, found, missed);
	dps_table_free(t);
}

/* RK4 steps per period of the reference: a step under 7e-4 for the
 * periods here (up to 28), an error ~ h^4 far below the 1e-9 asked. */
#define REF_STEPS 40000
/* The harmonics k = 0 .. KMAX of the orbit's own period measured. */
#define KMAX 16

/* From y0 over T by the long-double RK4: the largest deviation of y(T)
 * from y(0), the state at T/2, the least |(phi, psi)| and |(dphi, dpsi)|
 * over the orbit (least[0], least[1]; least may be NULL: at each local
 * least of the steps' squares, the parabola through it and its
 * neighbours), and the power spectrum
 * pw[k] = |Phi_k|^2 + |Psi_k|^2, Phi_k = (1/N) sum_j phi(j h) e^{-2 pi i k
 * j/N} (N = REF_STEPS, h = T/N): the trapezoid rule over a period, exact
 * to round-off for a smooth periodic orbit at k << N (its error is the
 * aliased harmonics k +- N), so pw is the orbit's own, not the grid's. */
static double ref_orbit(double mu, double la, const ld y0[4], ld T, ld half[4], double least[2],
                        double pw[KMAX + 1])
{
	static ld c[REF_STEPS], s[REF_STEPS];
	static int ready;
	if (!ready) {
		for (int j = 0; j < REF_STEPS; j++) {
			c[j] = cosl(2 * (ld)DPS_PI * j / REF_STEPS);
			s[j] = sinl(2 * (ld)DPS_PI * j / REF_STEPS);
		}
		ready = 1;
	}
	ld y[4] = {y0[0], y0[1], y0[2], y0[3]}, re[2][KMAX + 1] = {{0}}, im[2][KMAX + 1] = {{0}};
	const ld h = T / REF_STEPS;
	/* |q|^2 and |v|^2 at the last three steps: at a local minimum, the
	 * parabola through them gives the least value to O(h^3), not O(h) */
	double sq[2][3] = {{INFINITY, INFINITY, INFINITY}, {INFINITY, INFINITY, INFINITY}};
	if (least)
		least[0] = least[1] = INFINITY;
	for (int j = 0; j <= REF_STEPS; j++) {
		for (int g = 0; least && g < 2; g++) {
			double *w = sq[g];
			w[0] = w[1];
			w[1] = w[2];
			w[2] = (double)(y[2 * g] * y[2 * g] + y[2 * g + 1] * y[2 * g + 1]);
			const double curv = w[2] - 2 * w[1] + w[0];
			if (j >= 2 && w[1] <= w[0] && w[1] <= w[2] && curv > 0)
				least[g] = fmin(least[g], sqrt(fmax(0.0, w[1] - (w[2] - w[0]) * (w[2] - w[0]) / (8 * curv))));
		}
		if (j == REF_STEPS)
			break;
		for (int k = 0; k <= KMAX; k++) {
			const size_t at = (size_t)k * (size_t)j % REF_STEPS;
			for (int v = 0; v < 2; v++) {
				re[v][k] += y[v] * c[at];
				im[v][k] -= y[v] * s[at];
			}
		}
		ld n[4];
		ref_step(mu, la, y, h, n);
		for (int v = 0; v < 4; v++)
			y[v] = n[v];
		if (j + 1 == REF_STEPS / 2)
			for (int v = 0; v < 4; v++)
				half[v] = y[v];
	}
	for (int k = 0; k <= KMAX; k++) {
		pw[k] = 0;
		for (int v = 0; v < 2; v++)
			pw[k] += (double)((re[v][k] * re[v][k] + im[v][k] * im[v][k]) / ((ld)REF_STEPS * REF_STEPS));
	}
	double e = 0;
	for (int v = 0; v < 4; v++)
		e = fmax(e, fabs((double)(y[v] - y0[v])));
	return e;
}

/* Harmonic k of an orbit of period q T: its class modulo q. */
static int in_class(int k, int p, int q)
{
	return k % q == p || k % q == q - p;
}

/* Rows of a branch nearer than this to its point (along it, in the
 * start's plane) are "near the point" for the spectrum's checks. */
#define NEAR 0.15

/* The start (A1, A2, V1, V2) of row i of a branch. */
static void start_of(const dps_table *t, size_t i, ld y[4])
{
	y[0] = dps_table_get(t, i, DPS_FAM_A1);
	y[1] = dps_table_get(t, i, DPS_FAM_A2);
	y[2] = dps_table_get(t, i, DPS_BRANCH_V1);
	y[3] = dps_table_get(t, i, DPS_BRANCH_V2);
}

/* Family `family` of the branch at row `point` of bif's table b of (mu,
 * la) family `mode`: every row back at its start after its period within
 * 1e-9 relative, and (but for its first rows, near the point) half a
 * period on away from its start: not the family repeated (at +1, where
 * the family is at -y0 then, never through phi = psi = 0 instead).  From phi = psi
 * = 0 (V1, V2 set) a family 2 never comes to rest (its least speed over
 * the orbit at least 1 % of its start's, past the first 3 rows: not family
 * 1 again, whose orbits are all at rest twice); family 2 from rest must be
 * `other_T`'s other side: its last period apart from family 1's (given,
 * both ending at Eend) by 1 %.  The branch passes through the point: the
 * parabola through its first three starts (in the start's plane, against
 * the follower's arclength) comes within 1e-3 of the point's start (at
 * rest at (A1, A2), or through phi = psi = 0 a quarter period on, by the
 * reference), where its period is within 1e-3 relative of m T.  Its end
 * is `end`, as ctl->note names it ("... ends at E = ..: end").
 *
 * And its spectrum, the harmonics k of its own period m T (m = q, 2 at
 * -1).  What the label p:q says: the pair exp(+-2 pi i p/q) of the
 * family's orbit over T is e^(+-i nu T) of the perturbation that grows
 * into the branch, nu = (j +- p/q) omega, so the branch's new part is at
 * the harmonics k = q nu/omega = +-p (mod q), and the family's orbit
 * repeated (odd harmonics of omega only, by y(t + T/2) = -y(t)) at the
 * multiples of q.  The label fixes k modulo q alone (which k depends on
 * the perturbation's nu, not on p:q: k = 2 at 1:3 of NNM2 of equal rods,
 * k = 8 at 1:3 of NNM1; fep's rho, the other family's frequency at that
 * energy, does not tell it: q rho = 4.57 there).  Checked: the family's
 * orbit at the point, over q T, has no power off the multiples of q
 * (below 1e-20 of its total, i.e. amplitudes 1e-10: the trapezoid rule's
 * round-off); on every row of the branch the largest harmonic off the
 * multiples of q is one and the same k, in the class +-p; near the point
 * (NEAR) the harmonics off the multiples of q and outside +-p (none for
 * q = 2, 3) hold under 1 % of the power of the class +-p (they come in
 * at second order in its amplitude); and the class's amplitude a (root
 * of its power) grows from 0 at the point: against the distance d along
 * the branch from the point (chords in the start's plane), the parabola
 * through the first three rows meets d = 0 within 1 % of a at the first
 * row.  For -1 that is the k = 1 component at half the family's
 * frequency.  At +1 (q = 1) there is no label to check.  Returns the last
 * row's period (NAN on failure). */
static double check_branch(double mu, double la, int mode, const dps_table *b, size_t point, int family,
                           const char *end, double other_T)
{
	const dps_rods r = {mu, la};
	const dps_cont_opts o = {.mode = mode, .by = DPS_CONT_STEPS, .Eend = NAN, .ds = 0.02,
	                         .maxsteps = 2000, .qmax = 5};
	dps_table *t = NULL;
	dps_control ctl = {0};
	dps_status st = dps_branch(&r, &o, b, point, family, &tol, &ctl, &t);
	if (st != DPS_OK) {
		check(0, "mu = %g, lambda = %g, mode %d: family %d of the branch at point %zu failed (%s)", mu, la, mode,
		      family, point + 1, dps_status_string(st));
		return NAN;
	}
	const int q = (int)dps_table_get(b, point, DPS_BIF_Q), p = (int)dps_table_get(b, point, DPS_BIF_P);
	const ld Tb = 2.0 * DPS_PI / dps_table_get(b, point, DPS_BIF_OMEGA);
	const ld rest[4] = {dps_table_get(b, point, DPS_BIF_A1), dps_table_get(b, point, DPS_BIF_A2), 0, 0};
	double pw[KMAX + 1], off0;
	ld half[4];
	{
		ref_orbit(mu, la, rest, q * Tb, half, NULL, pw);
		double tot = 0, off = 0;
		for (int k = 1; k <= KMAX; k++) {
			tot += pw[k];
			off += k % q ? pw[k] : 0;
		}
		off0 = off / tot;
	}
	/* the point's start in the branch's plane: at rest, or its passage
	 * through phi = psi = 0 a quarter period on (the reference's event) */
	const int origin = t->nrows > 0 && dps_table_get(t, 0, DPS_BRANCH_V1) != 0;
	ld y0[4] = {rest[0], rest[1], 0, 0}, tq = 0;
	if (origin && !ref_until_event(mu, la, y0, &tq, 1, Tb / REF_STEPS, Tb))
		y0[3] = NAN;
	const ld *P = origin ? y0 + 2 : y0;
	double worst = 0, apart = INFINITY, d = 0, prev[2] = {(double)P[0], (double)P[1]}, dd[3] = {0, 0, 0};
	double aa[3] = {0, 0, 0}, other = 0, slow = INFINITY, rests = 0, wide = INFINITY, xs[3][3] = {{0}};
	size_t wrong_k = 0;
	int kdom = 0;
	for (size_t i = 0; i < t->nrows; i++) {
		ld y[4];
		start_of(t, i, y);
		const ld T = dps_table_get(t, i, DPS_FAM_PERIOD_COL);
		double lst[2];
		const double e = ref_orbit(mu, la, y, T, half, lst, pw);
		const double vmin = lst[1];
		double big = 0, dh = 0;
		for (int v = 0; v < 4; v++) {
			big = fmax(big, fabs((double)y[v]));
			dh = fmax(dh, fabs((double)(half[v] - y[v])));
		}
		worst = fmax(worst, e / big);
		const ld *x = origin ? y + 2 : y;
		if (i >= 3) {
			apart = fmin(apart, dh);
			slow = fmin(slow, vmin / big);
			rests = fmax(rests, vmin / big);
			wide = fmin(wide, lst[0] / big);
		}
		d += hypot((double)x[0] - prev[0], (double)x[1] - prev[1]);
		prev[0] = (double)x[0];
		prev[1] = (double)x[1];
		double cls = 0, rst = 0;
		int bigk = 0;
		for (int k = 1; k <= KMAX; k++) {
			if (k % q == 0)
				continue;
			if (in_class(k, p, q))
				cls += pw[k];
			else
				rst += pw[k];
			if (!bigk || pw[k] > pw[bigk])
				bigk = k;
		}
		if (i == 0)
			kdom = bigk;
		wrong_k += bigk != kdom || !in_class(bigk, p, q);
		if (d < NEAR)
			other = fmax(other, rst / cls);
		if (i < 3) {
			dd[i] = d;
			aa[i] = sqrt(cls);
			xs[i][0] = (double)x[0];
			xs[i][1] = (double)x[1];
			xs[i][2] = (double)T;
		}
	}
	/* the parabola through the first three rows at d = 0 (Lagrange) */
	double at0 = 0;
	for (int i = 0; i < 3; i++) {
		double w = aa[i];
		for (int j = 0; j < 3; j++)
			if (j != i)
				w *= dd[j] / (dd[j] - dd[i]);
		at0 += w;
	}
	/* the parabola through the first three starts against the arclength
	 * s, back from the first row: its nearest approach to the point */
	double miss = INFINITY, dT = INFINITY, sr[3];
	for (int i = 0; i < 3; i++)
		sr[i] = dps_table_get(t, i, DPS_FAM_S);
	for (int k = 0; k <= 2000; k++) {
		const double sg = sr[0] - 0.1 * k / 2000.0;
		double xv[3] = {0, 0, 0};
		for (int i = 0; i < 3; i++) {
			double w = 1;
			for (int j = 0; j < 3; j++)
				if (j != i)
					w *= (sg - sr[j]) / (sr[i] - sr[j]);
			for (int c = 0; c < 3; c++)
				xv[c] += w * xs[i][c];
		}
		const double dist = hypot(xv[0] - (double)P[0], xv[1] - (double)P[1]);
		if (dist < miss) {
			miss = dist;
			dT = fabs(xv[2] - (double)(q * Tb)) / (double)(q * Tb);
		}
	}
	const double Tend = t->nrows ? dps_table_get(t, t->nrows - 1, DPS_FAM_PERIOD_COL) : NAN;
	/* family 1 comes to rest (0 to the parabola's error, ~1e-9 measured
	 * ...); family 2 from phi = psi = 0 never (3.5e-3 measured at the
	 * least) */
	const int distinct = origin ? slow > 1e-3 : family == 1 ? rests < 1e-6 : fabs(Tend - other_T) > 1e-2 * Tend;
	double psize = 0;
	for (int c = 0; c < 2; c++)
		psize = fmax(psize, fabs((double)P[c]));
	char want[120];
	snprintf(want, sizeof want, "ends at E = ");
	const char *at = strstr(ctl.note, want);
	const int ended = at && strstr(at, end) == strchr(at, ':') + 2;
	/* at +1 (q = 1) the NNM itself is at -y0 half a period on: the branch
	 * is told from it by never passing phi = psi = 0 (it breaks S R) */
	const int off_family = q > 1 ? apart > 1e-2 : wide > 1e-3;
	check(t->nrows > 3 && worst < 1e-9 && off_family && distinct && miss < 1e-3 * psize && dT < 1e-3 && ended,
	      "mu = %g, lambda = %g, NNM%d: the %zu orbits of family %d (from %s) of the branch at bif point %zu "
	      "(type %g, period %g T) return to their start after their period within %.1e relative by "
	      "long-double RK4 (1e-9 asked), and %s %.2g (not the family repeated); %s %.2g (past the first 3 rows); the parabola through the first three starts passes %.1e from the "
	      "point's (1e-3 of its size %.2f asked), at period %.1e from m T relative; it ends so: %.60s",
	      mu, la, mode, t->nrows, family, origin ? "phi = psi = 0" : "rest", point + 1,
	      dps_table_get(b, point, DPS_BIF_TYPE), dps_table_get(b, point, DPS_BIF_Q), worst,
	      q > 1 ? "half a period on are at least (1e-2 asked)"
	            : "pass phi = psi = 0 no nearer, over the start's largest |y|, than (1e-3 asked)",
	      q > 1 ? apart : wide,
	      origin ? "least speed over the orbit over the start's largest |y| (over 1e-3 asked: never at rest)"
	             : family == 1 ? "least speed over the orbit over the start's (under 1e-6 asked: at rest)"
	                           : "last period apart from family 1's, relative (1e-2 asked)",
	      origin ? slow : family == 1 ? rests : fabs(Tend - other_T) / Tend, miss, psize, dT, ctl.note);
	/* family 2 from phi = psi = 0 has a larger amplitude at the same
	 * distance along the branch (0.046 against 0.029 at d = 0.03 at 1:5 of
	 * NNM2): its second-order classes are larger near the point (1.3e-2
	 * measured at 1:5) and the parabola to d = 0 farther off (1.7 % at
	 * 1:4, 3.5 % at 1:5) */
	const double other_max = origin ? 2e-2 : 1e-2, at0_max = origin ? 0.05 : 0.01;
	if (q > 1)
		check(off0 < 1e-20 && wrong_k == 0 && other < other_max && fabs(at0) < at0_max * aa[0] && aa[0] > 0.1 * dd[0],
		      "mu = %g, lambda = %g, NNM%d, family %d of the branch at %d:%d: the family's orbit over %d T has "
		      "%.1e of its power off the multiples of %d (1e-20 asked); on all %zu rows the largest harmonic off "
		      "them is k = %d (%zu rows differ), in the class +-%d mod %d; near the point the other "
		      "classes hold %.1e of its power (%g asked); its amplitude %.4f, %.4f, %.4f at d = %.4f, %.4f, "
		      "%.4f along the branch, the parabola through them %.1e at d = 0 (%g %% of the first asked)",
		      mu, la, mode, family, p, q, q, off0, q, t->nrows, kdom, wrong_k, p, q, other, other_max, aa[0], aa[1],
		      aa[2], dd[0], dd[1], dd[2], at0, 100 * at0_max);
	dps_table_free(t);
	return Tend;
}

/* From y0 over n RK4 steps of T/n: y (the reference's flow). */
static void ref_flow(double mu, double la, const ld y0[4], ld T, int n, ld y[4])
{
	for (int v = 0; v < 4; v++)
		y[v] = y0[v];
	for (int j = 0; j < n; j++) {
		ld w[4];
		ref_step(mu, la, y, T / n, w);
		for (int v = 0; v < 4; v++)
			y[v] = w[v];
	}
}

/* The monodromy matrix of the reference from y0 over T by central
 * differences of its flow (step 1e-6: truncation ~1e-12, long double's
 * rounding over it ~1e-13): z = tr M - 2, and |(M - I) f(y0)| / |f(y0)|,
 * the flow's direction kept by M on a periodic orbit (the trivial pair at
 * +1). */
static void ref_monodromy(double mu, double la, const ld y0[4], ld T, double *z, double *trivial)
{
	const ld h = 1e-6L;
	ld M[16], f[4];
	for (int j = 0; j < 4; j++) {
		ld yp[4], ym[4], a[4], b[4];
		for (int v = 0; v < 4; v++)
			yp[v] = ym[v] = y0[v];
		yp[j] += h;
		ym[j] -= h;
		ref_flow(mu, la, yp, T, REF_STEPS, a);
		ref_flow(mu, la, ym, T, REF_STEPS, b);
		for (int i = 0; i < 4; i++)
			M[4 * i + j] = (a[i] - b[i]) / (2 * h);
	}
	ref_rhs(mu, la, y0, f);
	ld tr = 0, e = 0, nf = 0;
	for (int i = 0; i < 4; i++) {
		ld d = -f[i];
		for (int j = 0; j < 4; j++)
			d += M[4 * i + j] * f[j];
		tr += M[5 * i];
		e += d * d;
		nf += f[i] * f[i];
	}
	*z = (double)(tr - 2);
	*trivial = (double)sqrtl(e / nf);
}

/* The branch at the type-3 point `point` (+1, S P at +1, no fold) of
 * (mu, la) family `mode`, where the critical vector is neither at rest nor
 * a velocity through phi = psi = 0 (M - I's least singular value over the
 * rest columns at rest and over the velocity columns at phi = psi = 0,
 * fixed_directions' measure, each over 1e-2 of |M - I|): the half-turn
 * orbits from (A1, A2, 0, V2).  By the long-double RK4, every row is back
 * at its start after its period and at -(its start) half a period on (S),
 * each within 1e-9 relative; past its first 3 rows none comes to rest or
 * passes phi = psi = 0 (the least |(dphi, dpsi)| and |(phi, psi)| over the
 * orbit, over the start's largest |y|, above 1e-3: it keeps neither time
 * reversal); it splits off the family at the point (the parabola through
 * its first three starts (A1, A2, V2), against the arclength, passes within
 * 1e-3 of the point's (A1, A2, 0), at a period within 1e-3 relative of the
 * point's); z of the rows i = 0 mod 3 and the last within 1e-9 of the
 * reference monodromy's (central differences; 7.8e-11 measured on equal
 * rods), whose trivial pair is at +1 ((M - I) f within 1e-9 of |f|), and
 * stable where |z| < 2; it ends at
 * the separatrix energy ("energy reached"). */
static void check_half(double mu, double la, int mode, const dps_table *b, size_t point)
{
	const dps_rods r = {mu, la};
	const dps_cont_opts o = {.mode = mode, .by = DPS_CONT_STEPS, .Eend = NAN, .ds = 0.02,
	                         .maxsteps = 2000, .qmax = 5};
	const double A1 = dps_table_get(b, point, DPS_BIF_A1), A2 = dps_table_get(b, point, DPS_BIF_A2);
	const double Tb = 2.0 * DPS_PI / dps_table_get(b, point, DPS_BIF_OMEGA);
	double sr[4] = {0, 0, 0, 0}, so[4] = {0, 0, 0, 0};
	ld yq[4] = {A1, A2, 0, 0}, tq = 0;
	const int found = ref_until_event(mu, la, yq, &tq, 1, Tb / REF_STEPS, Tb);
	const double yr[4] = {A1, A2, 0, 0}, yo[4] = {0, 0, (double)yq[2], (double)yq[3]};
	const int ok = found && fixed_directions(&r, yr, Tb, 1, sr) == 0 && fixed_directions(&r, yo, Tb, 1, so) == 0;
	dps_table *t = NULL;
	dps_control ctl = {0};
	const dps_status st = dps_branch(&r, &o, b, point, 1, &tol, &ctl, &t);
	if (st != DPS_OK || !t || t->nrows < 4) {
		check(0, "mu = %g, lambda = %g, NNM%d, point %zu (type 3): the branch failed (%s, %zu rows)", mu, la,
		      mode, point + 1, dps_status_string(st), t ? t->nrows : 0);
		dps_table_free(t);
		return;
	}
	double worst = 0, sym = 0, slow = INFINITY, wide = INFINITY, zerr = 0, triv = 0, v1 = 0, xs[3][4];
	size_t nz = 0, wrong_stable = 0;
	for (size_t i = 0; i < t->nrows; i++) {
		ld y[4], half[4];
		start_of(t, i, y);
		const ld T = dps_table_get(t, i, DPS_FAM_PERIOD_COL);
		double lst[2], pw[KMAX + 1];
		const double e = ref_orbit(mu, la, y, T, half, lst, pw);
		double big = 0, dh = 0;
		for (int v = 0; v < 4; v++) {
			big = fmax(big, fabs((double)y[v]));
			dh = fmax(dh, fabs((double)(half[v] + y[v])));
		}
		worst = fmax(worst, e / big);
		sym = fmax(sym, dh / big);
		v1 = fmax(v1, fabs((double)y[2]));
		if (i >= 3) {
			slow = fmin(slow, lst[1] / big);
			wide = fmin(wide, lst[0] / big);
		}
		if (i < 3) {
			for (int c = 0; c < 2; c++)
				xs[i][c] = (double)y[c];
			xs[i][2] = (double)y[3];
			xs[i][3] = (double)T;
		}
		if (i % 3 == 0 || i + 1 == t->nrows) {
			double z, tr;
			ref_monodromy(mu, la, y, T, &z, &tr);
			const double zt = dps_table_get(t, i, DPS_FAM_Z);
			zerr = fmax(zerr, fabs(zt - z));
			triv = fmax(triv, tr);
			wrong_stable += (dps_table_get(t, i, DPS_FAM_STABLE) != 0) != (fabs(z) < 2);
			nz++;
		}
	}
	/* the parabola through the first three starts against the arclength,
	 * back from the first row: its nearest approach to (A1, A2, 0) */
	double miss = INFINITY, dT = INFINITY, s3[3];
	for (int i = 0; i < 3; i++)
		s3[i] = dps_table_get(t, i, DPS_FAM_S);
	for (int k = 0; k <= 2000; k++) {
		const double sg = s3[0] - 0.1 * k / 2000.0;
		double xv[4] = {0, 0, 0, 0};
		for (int i = 0; i < 3; i++) {
			double w = 1;
			for (int j = 0; j < 3; j++)
				if (j != i)
					w *= (sg - s3[j]) / (s3[i] - s3[j]);
			for (int c = 0; c < 4; c++)
				xv[c] += w * xs[i][c];
		}
		const double dist = sqrt((xv[0] - A1) * (xv[0] - A1) + (xv[1] - A2) * (xv[1] - A2) + xv[2] * xv[2]);
		if (dist < miss) {
			miss = dist;
			dT = fabs(xv[3] - Tb) / Tb;
		}
	}
	const char *at = strstr(ctl.note, "ends at E = ");
	const int ended = at && strstr(at, "energy reached") == strchr(at, ':') + 2;
	const double psize = fmax(fabs(A1), fabs(A2));
	check(ok && sr[0] > 1e-2 && so[2] > 1e-2 && worst < 1e-9 && sym < 1e-9 && v1 == 0 && slow > 1e-3
	      && wide > 1e-3 && miss < 1e-3 * psize && dT < 1e-3 && zerr < 1e-9 && triv < 1e-9 && wrong_stable == 0
	      && ended,
	      "mu = %g, lambda = %g, NNM%d, point %zu (type 3, +1; M - I's least singular value %.2g over the rest "
	      "columns at rest, %.2g over the velocity columns at phi = psi = 0, 1e-2 asked): the %zu half-turn "
	      "orbits return to their start after their period within %.1e relative and are at -(their start) "
	      "half a period on within %.1e (1e-9 asked) by long-double RK4, V1 %g (0 asked); past the first 3 "
	      "rows their least speed %.2g and least |(phi, psi)| %.2g over the start's size (1e-3 asked); the "
	      "parabola through the first three starts passes %.1e from the point's (1e-3 of %.2f asked), at "
	      "period %.1e relative; z of %zu rows within %.1e of the reference monodromy's (1e-9 asked), its "
	      "trivial pair at +1 to %.1e (1e-9), %zu stable columns wrong; it ends so: %.60s",
	      mu, la, mode, point + 1, sr[0], so[2], t->nrows, worst, sym, v1, slow, wide, miss, psize, dT, nz, zerr,
	      triv, wrong_stable, ctl.note);
	dps_table_free(t);
}

/* Both families of the branch at row `point` of bif's table b landed on
 * E[0..n): whether every row of family 2 away from the points is an orbit
 * of family 1 (dps_branch_listed: the same period, its start family 1's
 * start or other end), as at NNM1's 2:5 of equal rods (tester 5: the same
 * orbits from their other rest point, to 1e-12), and not at NNM2's second
 * 2:5, where family 2 is brake orbits too, other ones (other periods at
 * one E).  The other end is checked by the long-double RK4: at rest half
 * a period on, where dps_branch_keys puts it. */
static void check_twin(const dps_rods *r, int mode, const dps_table *b, size_t point, const double *E, size_t n,
                       int expect)
{
	const dps_cont_opts o = {.mode = mode, .by = DPS_CONT_E, .at = E, .nat = n, .Eend = NAN, .ds = 0.02,
	                         .maxsteps = 2000};
	dps_table *t[2] = {NULL, NULL};
	dps_status st = DPS_OK;
	for (int f = 0; f < 2 && st == DPS_OK; f++)
		st = dps_branch(r, &o, b, point, f + 1, &tol, NULL, &t[f]);
	double at[2 * 16];
	const size_t np = b->nrows <= 16 ? dps_bif_points_like(b, point, at) : 0;
	double *k[2] = {NULL, NULL};
	for (int f = 0; f < 2 && st == DPS_OK; f++) {
		k[f] = malloc((t[f]->nrows + 1) * 2 * DPS_ORBIT_KEY * sizeof *k[f]);
		st = k[f] ? dps_branch_keys(r, &tol, NULL, t[f], NULL, t[f]->nrows, k[f]) : DPS_ENOMEM;
	}
	size_t far = 0, listed = 0;
	double rest = 0;
	for (size_t i = 0; st == DPS_OK && i < t[1]->nrows; i++) {
		const double *key = k[1] + 2 * DPS_ORBIT_KEY * i;
		if (i < 3) {
			/* the other end: at rest by the reference at half the period */
			ld y[4] = {key[2], key[3], key[4], key[5]}, half[4];
			double pw[KMAX + 1];
			ref_orbit(r->mu, r->lambda, y, (ld)key[1], half, NULL, pw);
			for (int j = 0; j < 4; j++)
				rest = fmax(rest, fabs((double)half[j] - key[DPS_ORBIT_KEY + 2 + j]));
		}
		if (!dps_branch_far(at, np, dps_table_get(t[1], i, DPS_FAM_A1), dps_table_get(t[1], i, DPS_FAM_A2)))
			continue;
		far++;
		listed += (size_t)dps_branch_listed(k[0], t[0]->nrows, key, 0);
	}
	const int twin = far > 0 && listed == far;
	check(st == DPS_OK && twin == expect && far >= 2 && (expect ? 1 : listed == 0) && rest < 1e-9,
	      "mu = %g, lambda = %g, NNM%d, bif point %zu: %zu of family 2's %zu far rows are orbits of family 1 "
	      "(%s expected); their other ends agree with the long-double RK4's to %.1e (%s)",
	      r->mu, r->lambda, mode, point + 1, listed, far, expect ? "all" : "none", rest, dps_status_string(st));
	free(k[0]);
	free(k[1]);
	dps_table_free(t[0]);
	dps_table_free(t[1]);
}

/* The rows' error estimate (ctl.row_err) against the rows' error: the
 * branch landed on E[0..7) at the default rtol and at 1e-15 (an
 * independent tolerance); NNM2's 1:3 of equal rods family 1, where the
 * estimate was measured nearest the error (2.0 times), and the half-turn
 * orbits of its type-3 point (6 times: error 7.3e-11, estimate 4.4e-10). */
static void check_estimate(const dps_table *b, size_t point, const double E[7])
{
	const dps_rods r = {1, 1};
	const dps_cont_opts o = {.mode = 2, .by = DPS_CONT_E, .at = E, .nat = 7, .Eend = NAN, .ds = 0.02,
	                         .maxsteps = 2000};
	const dps_tol fine = {1e-15, DPS_ATOL_DEFAULT * 1e-2};
	dps_table *t[2] = {NULL, NULL};
	dps_control ctl = {0}, ctl_fine = {0};
	dps_status st = dps_branch(&r, &o, b, point, 1, &tol, &ctl, &t[0]);
	if (st == DPS_OK)
		st = dps_branch(&r, &o, b, point, 1, &fine, &ctl_fine, &t[1]);
	double worst = 0;
	size_t m = 0;
	static const int cols[6] = {DPS_FAM_A1, DPS_FAM_A2, DPS_FAM_OMEGA, DPS_FAM_PERIOD_COL, DPS_BRANCH_V1,
	                            DPS_BRANCH_V2};
	for (size_t i = 0; st == DPS_OK && i < t[0]->nrows && i < t[1]->nrows; i++) {
		if (fabs(dps_table_get(t[0], i, DPS_FAM_E) - dps_table_get(t[1], i, DPS_FAM_E)) > 1e-8)
			continue;
		m++;
		for (int c = 0; c < 6; c++) {
			const double a = dps_table_get(t[0], i, cols[c]), ref = dps_table_get(t[1], i, cols[c]);
			worst = fmax(worst, fabs(a - ref) / fmax(1, fabs(ref)));
		}
	}
	check(st == DPS_OK && m == 7 && worst <= ctl.row_err && worst < 1e-10,
	      "NNM2 of equal rods, bif point %zu, family 1 at 7 energies (%zu rows matched): error against rtol "
	      "1e-15 %.2e, under the estimate %.2e and 1e-10 (%s)", point + 1, m, worst, ctl.row_err,
	      dps_status_string(st));
	dps_table_free(t[0]);
	dps_table_free(t[1]);
}

int main(void)
{
	/* equal rods: NNM2 meets 2:5 twice, -1, 1:3, 1:4, 1:5, then +1
	 * before Esep = -1; NNM1 1:3 and 2:5 */
	check_family(1, 1, 2, 0.9, 7);
	check_family(1, 1, 1, 1.09, 2);
	check_family(1, 4.0 / 3.0, 2, 1.2, 7);
	check_family(1, 4.0 / 3.0, 1, 1.22, 4);
	/* both families of the branches of NNM2 of equal rods, to the
	 * separatrix energy: 2:5, period 2T at -1, 2:5, 1:3, 1:4, 1:5 (points
	 * 1 to 6); at the second 2:5 family 2 is brake orbits too, the others
	 * pass phi = psi = 0 */
	const dps_rods eq = {1, 1};
	const dps_cont_opts o = {.mode = 2, .by = DPS_CONT_STEPS, .Eend = NAN, .ds = 0.02, .maxsteps = 2000,
	                         .qmax = 5};
	dps_table *b = NULL;
	if (dps_bif(&eq, &o, &tol, NULL, &b) == DPS_OK && b->nrows == 7) {
		for (size_t k = 0; k < 6; k++) {
			const double T1 = check_branch(1, 1, 2, b, k, 1, "energy reached", NAN);
			check_branch(1, 1, 2, b, k, 2, "energy reached", T1);
		}
		/* the last point below Esep, +1 of type 3: the half-turn orbits */
		check_half(1, 1, 2, b, 6);
		static const double E2[3] = {-1.5, -1.3, -1.1};
		check_twin(&eq, 2, b, 2, E2, 3, 0);
		static const double E13[7] = {-1.5, -1.44, -1.38, -1.32, -1.26, -1.2, -1.14};
		static const double Ehalf[7] = {-1.18, -1.15, -1.12, -1.09, -1.06, -1.03, -1.0};
		check_estimate(b, 3, E13);
		check_estimate(b, 6, Ehalf);
	} else
		check(0, "mu = 1, lambda = 1, NNM2: dps_bif failed");
	dps_table_free(b);
	/* the paper's second pair, lambda = 4/3: NNM2's last point, +1 of type 3 */
	const dps_rods p2 = {1, 4.0 / 3.0};
	b = NULL;
	if (dps_bif(&p2, &o, &tol, NULL, &b) == DPS_OK && b->nrows == 7 && dps_table_get(b, 6, DPS_BIF_TYPE) == DPS_BIF_PLUS)
		check_half(1, 4.0 / 3.0, 2, b, 6);
	else
		check(0, "mu = 1, lambda = 4/3, NNM2: dps_bif failed or its 7th point is not of type 3");
	dps_table_free(b);
	/* NNM1's 1:3: the orbits of period 3T of both families, back to the
	 * family's mirror image */
	const dps_cont_opts o1 = {.mode = 1, .by = DPS_CONT_STEPS, .Eend = NAN, .ds = 0.02, .maxsteps = 2000,
	                          .qmax = 5};
	b = NULL;
	if (dps_bif(&eq, &o1, &tol, NULL, &b) == DPS_OK && b->nrows >= 1) {
		const double T1 = check_branch(1, 1, 1, b, 0, 1, "back at the family it splits off", NAN);
		check_branch(1, 1, 1, b, 0, 2, "back at the family it splits off", T1);
		static const double E1[3] = {-1.8, -1.5, -1.3};
		if (b->nrows >= 2)
			check_twin(&eq, 1, b, 1, E1, 3, 1);
		else
			check(0, "mu = 1, lambda = 1, NNM1: no second point (2:5) in bif's table");
	} else
		check(0, "mu = 1, lambda = 1, NNM1: dps_bif failed");
	dps_table_free(b);
	/* the pitchfork (+1, type 2) of NNM1 of mu = 0.3, lambda = 1: brake
	 * orbits of period T without S, back at the family's mirror image */
	const dps_rods pf = {0.3, 1};
	b = NULL;
	if (dps_bif(&pf, &o1, &tol, NULL, &b) == DPS_OK && b->nrows >= 1
	    && dps_table_get(b, 0, DPS_BIF_TYPE) == DPS_BIF_PITCHFORK)
		check_branch(0.3, 1, 1, b, 0, 1, "back at the family it splits off", NAN);
	else
		check(0, "mu = 0.3, lambda = 1, NNM1: dps_bif failed or its first point is not of type 2");
	dps_table_free(b);
	return check_done();
}
