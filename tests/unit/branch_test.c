/* branch_test.c: the bifurcation points of dps_bif (branch.h) against a
 * direct scan of the Floquet multipliers along the family: its orbits by
 * shooting (dps_nnm_to, not the continuation), the monodromy matrix over
 * the period (dps_floquet_nnm) and the fundamental matrix over half of it
 * (dps_monodromy).  Each point is where the scan's test function changes
 * sign, to 1e-6 in A1, and the scan finds no sign change that dps_bif
 * misses.  Every orbit of a branch (dps_branch) returns to its start after
 * its period, by the long-double RK4 of reference.h, and has its new
 * harmonics where the point's p:q says (check_branch). */
#include <math.h>
#include <stdlib.h>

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

/* At a point of type 4 or 5 (period m T = 2T, q T) of (A1, A2, T): N = M^m
 * - I, M the monodromy matrix.  Its fixed directions are those of the two
 * families that split off and the time shift f(y0) = (0, 0, phi'', psi'')
 * (Eqs. 6-7 at rest).  *vel: |N (0, 0, v)| over |N| for the worst unit v:
 * 0 when both velocity directions are fixed (the time shift and the
 * second family's, a velocity at (A1, A2) with no part at rest); *rest:
 * the least singular value of N's rest columns over |N| (0 for the brake
 * family's direction, branch's seed). */
static int fixed_directions(const dps_rods *r, double A1, double A2, double T, int m, double *vel, double *rest)
{
	const double y0[4] = {A1, A2, 0, 0};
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
	double big = 0, sv[2][2];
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
		sv[c][0] = sqrt(fmax(0.5 * (g00 + g11) - h, 0));
		sv[c][1] = sqrt(0.5 * (g00 + g11) + h);
	}
	*rest = sv[0][0] / big;
	*vel = sv[1][1] / big;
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
		double v, w;
		if ((type == DPS_BIF_DOUBLING || type == DPS_BIF_RESONANCE)
		    && fixed_directions(&r, a, dps_table_get(t, i, DPS_BIF_A2),
		                        2.0 * DPS_PI / dps_table_get(t, i, DPS_BIF_OMEGA), q, &v, &w) == 0) {
			vel = fmax(vel, v);
			rest = fmax(rest, w);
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

/* RK4 steps per period of the reference: a step under 6e-4 for the
 * periods here (up to 23), an error ~ h^4 far below the 1e-9 asked. */
#define REF_STEPS 40000
/* The harmonics k = 0 .. KMAX of the orbit's own period measured. */
#define KMAX 16

/* From rest at (A1, A2) over T by the long-double RK4: the largest
 * deviation of y(T) from y(0), the state at T/2, and the power spectrum
 * pw[k] = |Phi_k|^2 + |Psi_k|^2, Phi_k = (1/N) sum_j phi(j h) e^{-2 pi i k
 * j/N} (N = REF_STEPS, h = T/N): the trapezoid rule over a period, exact
 * to round-off for a smooth periodic orbit at k << N (its error is the
 * aliased harmonics k +- N), so pw is the orbit's own, not the grid's. */
static double ref_orbit(double mu, double la, ld A1, ld A2, ld T, ld half[4], double pw[KMAX + 1])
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
	ld y[4] = {A1, A2, 0, 0}, re[2][KMAX + 1] = {{0}}, im[2][KMAX + 1] = {{0}};
	const ld h = T / REF_STEPS;
	for (int j = 0; j < REF_STEPS; j++) {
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
		e = fmax(e, fabs((double)(y[v] - (v == 0 ? A1 : v == 1 ? A2 : 0))));
	return e;
}

/* Harmonic k of an orbit of period q T: its class modulo q. */
static int in_class(int k, int p, int q)
{
	return k % q == p || k % q == q - p;
}

/* Rows of a branch nearer than this to its point (along it, in A1, A2)
 * are "near the point" for the spectrum's checks. */
#define NEAR 0.15

/* The branch at row `point` of bif of (mu, la) family `mode`: every row
 * from rest at (A1, A2) back at its start after its period within 1e-9
 * relative, and (but for its first rows, near the point) at rest at T/2
 * away from its start: not the family repeated.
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
 * the branch from the point (chords in A1, A2), the parabola through the
 * first three rows (d = 0.03, 0.05, 0.08) meets d = 0 within 1 % of a at
 * the first row (the line through the first two: within 3.5 %).  For -1 that is the k = 1 component at half the family's
 * frequency. */
static void check_branch(double mu, double la, int mode, size_t point, size_t maxsteps)
{
	const dps_rods r = {mu, la};
	const dps_cont_opts o = {.mode = mode, .by = DPS_CONT_STEPS, .Eend = NAN, .ds = 0.02,
	                         .maxsteps = maxsteps, .qmax = 5};
	dps_table *b = NULL, *t = NULL;
	dps_status st = dps_bif(&r, &o, &tol, NULL, &b);
	if (st == DPS_OK)
		st = dps_branch(&r, &o, b, point, &tol, NULL, &t);
	if (st != DPS_OK) {
		check(0, "mu = %g, lambda = %g, mode %d: the branch at point %zu failed (%s)", mu, la, mode, point + 1,
		      dps_status_string(st));
		dps_table_free(b);
		return;
	}
	const int q = (int)dps_table_get(b, point, DPS_BIF_Q), p = (int)dps_table_get(b, point, DPS_BIF_P);
	const double bA1 = dps_table_get(b, point, DPS_BIF_A1), bA2 = dps_table_get(b, point, DPS_BIF_A2);
	double pw[KMAX + 1], off0;
	ld half[4];
	{
		ref_orbit(mu, la, bA1, bA2, q * 2.0 * DPS_PI / dps_table_get(b, point, DPS_BIF_OMEGA), half, pw);
		double tot = 0, off = 0;
		for (int k = 1; k <= KMAX; k++) {
			tot += pw[k];
			off += k % q ? pw[k] : 0;
		}
		off0 = off / tot;
	}
	double worst = 0, apart = INFINITY, d = 0, prev[2] = {bA1, bA2}, dd[3] = {0, 0, 0}, aa[3] = {0, 0, 0};
	double other = 0;
	size_t wrong_k = 0;
	int kdom = 0;
	for (size_t i = 0; i < t->nrows; i++) {
		const ld A1 = dps_table_get(t, i, DPS_FAM_A1), A2 = dps_table_get(t, i, DPS_FAM_A2);
		const ld T = dps_table_get(t, i, DPS_FAM_PERIOD_COL);
		const double e = ref_orbit(mu, la, A1, A2, T, half, pw);
		worst = fmax(worst, e / fmax(fabs((double)A1), fabs((double)A2)));
		if (i >= 3)
			apart = fmin(apart, hypot((double)(half[0] - A1), (double)(half[1] - A2)));
		d += hypot((double)A1 - prev[0], (double)A2 - prev[1]);
		prev[0] = (double)A1;
		prev[1] = (double)A2;
		double cls = 0, rest = 0;
		int big = 0;
		for (int k = 1; k <= KMAX; k++) {
			if (k % q == 0)
				continue;
			if (in_class(k, p, q))
				cls += pw[k];
			else
				rest += pw[k];
			if (!big || pw[k] > pw[big])
				big = k;
		}
		if (i == 0)
			kdom = big;
		wrong_k += big != kdom || !in_class(big, p, q);
		if (d < NEAR)
			other = fmax(other, rest / cls);
		if (i < 3) {
			dd[i] = d;
			aa[i] = sqrt(cls);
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
	check(t->nrows > 3 && worst < 1e-9 && apart > 1e-2,
	      "mu = %g, lambda = %g, NNM%d: the %zu orbits of the branch at bif point %zu (type %g, period %g T) "
	      "return to their start after their period within %.1e relative by long-double RK4 (1e-9 asked), "
	      "and are at rest at T/2 at least %.2g from their start (not the family repeated)",
	      mu, la, mode, t->nrows, point + 1, dps_table_get(b, point, DPS_BIF_TYPE),
	      dps_table_get(b, point, DPS_BIF_Q), worst, apart);
	check(off0 < 1e-20 && wrong_k == 0 && other < 1e-2 && fabs(at0) < 0.01 * aa[0] && aa[0] > 0.1 * dd[0],
	      "mu = %g, lambda = %g, NNM%d, the branch at %d:%d: the family's orbit over %d T has %.1e of its "
	      "power off the multiples of %d (1e-20 asked); on all %zu rows the largest harmonic off them is "
	      "k = %d (%zu rows differ), in the class +-%d mod %d; near the point the other "
	      "classes hold %.1e of its power (1e-2 asked); its amplitude %.4f, %.4f, %.4f at d = %.4f, %.4f, "
	      "%.4f along the branch, the parabola through them %.1e at d = 0 (1 %% of the first asked)",
	      mu, la, mode, p, q, q, off0, q, t->nrows, kdom, wrong_k, p, q, other, aa[0], aa[1], aa[2],
	      dd[0], dd[1], dd[2], at0);
	dps_table_free(b);
	dps_table_free(t);
}

int main(void)
{
	/* equal rods: NNM2 meets 2:5 twice, -1, 1:3, 1:4, 1:5, then +1
	 * before Esep = -1; NNM1 1:3 and 2:5 */
	check_family(1, 1, 2, 0.9, 7);
	check_family(1, 1, 1, 1.09, 2);
	check_family(1, 4.0 / 3.0, 2, 1.2, 7);
	check_family(1, 4.0 / 3.0, 1, 1.22, 4);
	/* the branches of NNM2 of equal rods, to the separatrix energy: 2:5,
	 * period 2T at -1, 1:3, 1:4, 1:5 (points 1, 2, 4, 5, 6) */
	check_branch(1, 1, 2, 0, 2000);
	check_branch(1, 1, 2, 1, 2000);
	check_branch(1, 1, 2, 3, 2000);
	check_branch(1, 1, 2, 4, 2000);
	check_branch(1, 1, 2, 5, 2000);
	/* the orbits of period 3T at 1:3 of NNM1, back to its mirror image */
	check_branch(1, 1, 1, 0, 2000);
	return check_done();
}
