/* continuation_test.c: pseudo-arclength continuation of the NNM families
 * (continuation.h) against dps_nnm's shooting, through folds where shooting in A1
 * stops, the end at Esep (Eq. 11), and interruption. */
#include <math.h>
#include <signal.h>
#include <string.h>

#include "core/continuation.h"
#include "core/frequency_energy.h"
#include "check.h"
#include "reference.h"

static const dps_tol tol = {DPS_RTOL_DEFAULT, DPS_ATOL_DEFAULT};

static dps_cont_opts by_A1(int mode, const double *A1, size_t n)
{
	return (dps_cont_opts){.mode = mode, .by = DPS_CONT_A1, .at = A1, .nat = n, .Eend = NAN,
	                       .ds = 0.02, .maxsteps = 500};
}

/* landed on each A1, the family equals dps_nnm's branch: A2, omega to 1e-8 */
static void check_against_nnm(double mu, double la, int mode)
{
	const double A1[] = {0.05, 0.1, 0.2, 0.3, 0.4, 0.5};
	const size_t n = sizeof A1 / sizeof A1[0];
	const dps_rods r = {mu, la};
	dps_control ctl = {0};
	dps_table *s, *c;
	dps_status s1 = dps_nnm(&r, mode, A1, n, &tol, &ctl, &s);
	dps_cont_opts o = by_A1(mode, A1, n);
	/* no need to go on to Esep: a little past the last orbit */
	if (s1 == DPS_OK)
		o.Eend = dps_table_get(s, n - 1, 4) + 0.05;
	dps_status s2 = dps_nnm_continue(&r, &o, &tol, &ctl, &c, NULL);
	size_t m = s1 == DPS_OK && s2 == DPS_OK && s->nrows == n && c->nrows == n ? n : 0;
	double wA2 = m ? 0 : INFINITY, wom = wA2, wret = wA2;
	for (size_t i = 0; i < m; i++) {
		double a = dps_table_get(s, i, 1), b = dps_table_get(c, i, 1);
		double wa = dps_table_get(s, i, 2), wb = dps_table_get(c, i, 2);
		wA2 = fmax(wA2, fabs(a - b) / fabs(a));
		wom = fmax(wom, fabs(wa - wb) / wa);
		wret = fmax(wret, dps_table_get(c, i, 13));
		if (dps_table_get(c, i, 0) != A1[i])
			wA2 = INFINITY;
	}
	check(wA2 < 1e-8 && wom < 1e-8 && wret < 1e-8,
	      "mu = %g, lambda = %g, mode %d: landed on A1 = 0.05 ... 0.5, continuation equals dps_nnm: A2, omega to 1e-8 relative (worst %.1e, %.1e), orbits close to %.1e",
	      mu, la, mode, wA2, wom, wret);
	dps_table_free(s);
	dps_table_free(c);
}

/* The reference point of the family with amplitude `fix` (0: A1, 1: A2)
 * held at v: RK4 of 600 and 1200 steps a quarter, extrapolated. */
typedef struct {
	ld A1, A2, tq, E;
} refpt;

static int ref_point(ld mu, ld la, int fix, ld v, refpt *p)
{
	ld a[2] = {p->A1, p->A1}, b[2] = {p->A2, p->A2}, t[2] = {p->tq, p->tq};
	for (int k = 0; k < 2; k++) {
		if (fix)
			b[k] = v;
		else
			a[k] = v;
		if (!ref_nnm_quarter_fix(mu, la, &a[k], &b[k], fix, &t[k], 600 << k))
			return 0;
	}
	p->A1 = a[1] + (a[1] - a[0]) / 15;
	p->A2 = b[1] + (b[1] - b[0]) / 15;
	p->tq = t[1] + (t[1] - t[0]) / 15;
	const ld y[4] = {p->A1, p->A2, 0, 0};
	p->E = ref_energy(mu, la, y);
	return 1;
}

/* An independent fold: where the quantity q (0: A1, 3: E) of the family
 * is extreme along it, the family parametrised by amplitude `fix` near the
 * guess: the quartic through five reference points h apart, its extremum
 * by Newton, the family solved there, twice.  h trades the quartic's error
 * against the reference's rounding over h: 1e-3 where the fold is wide
 * (mu = 3, lambda = 0.5), 1e-4 near the 3:1 resonance (mu = 1, lambda =
 * 0.5: 3e-8 off in A2 with 1e-3, 9e-11 with 1e-4). */
static int ref_fold(ld mu, ld la, int fix, int q, ld h, refpt *g)
{
	for (int pass = 0; pass < 2; pass++) {
		const ld u0 = fix ? g->A2 : g->A1;
		ld f[5];
		for (int j = 0; j < 5; j++) {
			refpt p = *g;
			if (!ref_point(mu, la, fix, u0 + (j - 2) * h, &p))
				return 0;
			f[j] = q ? p.E : p.A1;
		}
		/* f(u) = sum c_j u^j through u = -2h .. 2h (Lagrange), f'(u) = 0 near 0 */
		ld u = 0;
		for (int it = 0; it < 20; it++) {
			ld d1 = 0, d2 = 0;
			for (int j = 0; j < 5; j++) {
				/* the derivatives of the j-th Lagrange basis at u by differences */
				const ld e = 1e-6L * h;
				ld lp = 1, lm = 1, l0 = 1;
				for (int m = 0; m < 5; m++)
					if (m != j) {
						const ld den = (j - m) * h;
						lp *= (u + e - (m - 2) * h) / den;
						lm *= (u - e - (m - 2) * h) / den;
						l0 *= (u - (m - 2) * h) / den;
					}
				d1 += f[j] * (lp - lm) / (2 * e);
				d2 += f[j] * (lp - 2 * l0 + lm) / (e * e);
			}
			u -= d1 / d2;
		}
		if (!ref_point(mu, la, fix, u0 + u, g))
			return 0;
	}
	return 1;
}

/* Issue 12, section 3: the folds of nnmfolds against the independent fold
 * to 1e-9 (A1, A2, E absolute, omega relative), each with its err. */
static void check_fold_against_reference(double mu, double la, int mode, int kind, int fix, double h)
{
	const dps_rods r = {mu, la};
	dps_cont_opts o = by_A1(mode, NULL, 0);
	o.by = DPS_CONT_STEPS;
	dps_control ctl = {0};
	dps_table *c = NULL, *ev = NULL;
	dps_status st = dps_nnm_continue(&r, &o, &tol, &ctl, &c, &ev);
	size_t i = 0;
	while (st == DPS_OK && i < ev->nrows && dps_table_get(ev, i, 0) != kind)
		i++;
	const int have = st == DPS_OK && i < ev->nrows;
	refpt g = {have ? dps_table_get(ev, i, 1) : 0, have ? dps_table_get(ev, i, 2) : 0,
	           have ? 0.5L * DPS_PI / dps_table_get(ev, i, 4) : 0, 0};
	const int ok = have && ref_fold(mu, la, fix, kind == 1 ? 0 : 3, h, &g);
	const double dA1 = ok ? fabs(dps_table_get(ev, i, 1) - (double)g.A1) : INFINITY;
	const double dA2 = ok ? fabs(dps_table_get(ev, i, 2) - (double)g.A2) : INFINITY;
	const double dE = ok ? fabs(dps_table_get(ev, i, 3) - (double)g.E) : INFINITY;
	const ld om = 0.5L * DPS_PI / g.tq;
	const double dw = ok ? (double)fabsl((dps_table_get(ev, i, 4) - om) / om) : INFINITY;
	const double err = have ? dps_table_get(ev, i, 5) : INFINITY;
	check(fmax(fmax(dA1, dA2), fmax(dE, dw)) < 1e-9 && err < 1e-9,
	      "mu = %g, lambda = %g, mode %d: the first fold in %s of nnmfolds equals the reference's to 1e-9 "
	      "(A1 %.1e, A2 %.1e, E %.1e, omega %.1e; err %.1e)",
	      mu, la, mode, kind == 1 ? "A1" : "E", dA1, dA2, dE, dw, err);
	dps_table_free(c);
	dps_table_free(ev);
}

/* Issue 12, section 4: fep's internal resonance is where the two families'
 * frequencies at one energy are commensurate.  For mu = 2, lambda = 0.75
 * omega_NNM2(E) = 3 omega_NNM1(E) near E = -3.21 (the linear ratio is 3.20,
 * so a label from the other mode's linear frequency would be elsewhere):
 * both families labelled between the same two energies, where the
 * reference's frequencies of fep's orbits (RK4, extrapolated; each at the
 * energy of its row) cross 3:1. */
static void check_fep_resonance(void)
{
	const dps_rods r = {2, 0.75};
	double E[8];
	for (int i = 0; i < 8; i++)
		E[i] = -3.245 + 0.01 * i;
	dps_control ctl = {0};
	dps_table *t = NULL;
	dps_status st = dps_fep(&r, E, 8, 0, &tol, &ctl, &t, NULL, NULL);
	int lab[2] = {-1, -1}, nlab = 0, rows = st == DPS_OK && t->nrows == 16;
	for (size_t i = 0; rows && i < 16; i++)
		if (dps_table_get(t, i, 5) != 0) {
			const int m = (int)dps_table_get(t, i, 0);
			const int want_p = m == 1 ? 3 : 1, want_q = m == 1 ? 1 : 3;
			nlab++;
			if (dps_table_get(t, i, 5) == want_p && dps_table_get(t, i, 6) == want_q)
				lab[m - 1] = (int)(i % 8);
		}
	/* the reference's omega of both families at the two energies around the label */
	ld dw[2] = {NAN, NAN}, dE = 0;
	for (int k = 0; rows && lab[0] > 0 && k < 2; k++) {
		ld om[2];
		for (int m = 0; m < 2; m++) {
			const size_t i = 8 * m + lab[0] - 1 + k;
			ld A2 = dps_table_get(t, i, 8), tq = 0.25L * dps_table_get(t, i, 9);
			const ld A1 = dps_table_get(t, i, 7);
			ld a = A2, t1 = tq, b = A2, t2 = tq;
			ref_nnm_quarter(2, 0.75, A1, &a, &t1, 600);
			ref_nnm_quarter(2, 0.75, A1, &b, &t2, 1200);
			const ld y[4] = {A1, b + (b - a) / 15, 0, 0};
			dE = fmaxl(dE, fabsl(ref_energy(2, 0.75, y) - E[lab[0] - 1 + k]));
			om[m] = 0.5L * DPS_PI / (t2 + (t2 - t1) / 15);
		}
		dw[k] = om[1] - 3 * om[0];
	}
	check(rows && nlab == 2 && lab[0] > 0 && lab[0] == lab[1] && dw[0] * dw[1] < 0 && dE < 1e-9,
	      "mu = 2, lambda = 0.75: fep labels 3:1 on NNM1 and 1:3 on NNM2 at E = %g, the reference's "
	      "omega_NNM2 - 3 omega_NNM1 changes sign from E = %g (%.2Le) to there (%.2Le), orbits at their E to %.1Le",
	      lab[0] > 0 ? E[lab[0]] : NAN, lab[0] > 0 ? E[lab[0] - 1] : NAN, dw[0], dw[1], dE);
	dps_table_free(t);
}

int main(void)
{
	check_fold_against_reference(3, 0.5, 2, 1, 1, 1e-3);
	check_fold_against_reference(1, 0.5, 1, 1, 1, 1e-4);
	check_fold_against_reference(1, 0.5, 1, 3, 1, 1e-4);
	check_fep_resonance();
	check_against_nnm(1, 1, 1);
	check_against_nnm(1, 1, 2);
	check_against_nnm(1, 4.0 / 3.0, 1);
	check_against_nnm(1, 4.0 / 3.0, 2);

	/* mu = 3, lambda = 0.5, mode 2: A2 runs from -1.9 to -2.19 while A1
	 * turns at 0.2860 and back at 0.2839 (both below Esep = -2.75), so
	 * three orbits start at A1 = 0.285.  Shooting in A1 steps of 0.05 ends
	 * before 0.3, and with steps of 0.005 jumps from one sheet to the third. */
	{
		const dps_rods r = {3, 0.5};
		const double A1s[] = {0.05, 0.1, 0.15, 0.2, 0.25, 0.3};
		dps_control ctl = {0};
		dps_table *s;
		dps_status st = dps_nnm(&r, 2, A1s, 6, &tol, &ctl, &s);
		check(st == DPS_EBRANCH && s->nrows < 6,
		      "mu = 3, lambda = 0.5, mode 2: dps_nnm in A1 steps of 0.05 stops after %zu points: \"%s\"",
		      s->nrows, ctl.note);
		dps_table_free(s);

		const double at = 0.285;
		const dps_cont_opts o = by_A1(2, &at, 1);
		dps_table *c, *ev;
		st = dps_nnm_continue(&r, &o, &tol, &ctl, &c, &ev);
		int sheets = st == DPS_OK && c->nrows == 3;
		double worst = 0;
		for (size_t i = 0; sheets && i < 3; i++) {
			sheets &= dps_table_get(c, i, 6) == (double)i && dps_table_get(c, i, 0) == at;
			worst = fmax(worst, dps_table_get(c, i, 13));
		}
		sheets &= sheets && dps_table_get(c, 0, 1) > dps_table_get(c, 1, 1)
		          && dps_table_get(c, 1, 1) > dps_table_get(c, 2, 1);
		check(sheets && worst < 1e-8,
		      "mu = 3, lambda = 0.5, mode 2: continuation lands on A1 = 0.285 three times, fold count 0, 1, 2, A2 = %.6f, %.6f, %.6f, each orbit closing to %.1e < 1e-8",
		      sheets ? dps_table_get(c, 0, 1) : NAN, sheets ? dps_table_get(c, 1, 1) : NAN,
		      sheets ? dps_table_get(c, 2, 1) : NAN, worst);
		size_t nf = 0;
		double fA1[2] = {NAN, NAN};
		for (size_t i = 0; i < ev->nrows; i++)
			if (dps_table_get(ev, i, 0) == 1 && nf < 2)
				fA1[nf++] = dps_table_get(ev, i, 1);
		const double last = dps_table_get(ev, ev->nrows - 1, 3);
		check(nf == 2 && fA1[0] > at && fA1[1] < at && dps_table_get(ev, ev->nrows - 1, 0) == 0
		          && fabs(last + 2.75) < 1e-9 && strstr(ctl.note, "energy reached")
		          && strstr(ctl.note, "fold in A1"),
		      "mu = 3, lambda = 0.5, mode 2: folds in A1 at %.8f and %.8f, either side of the three orbits at 0.285; the family ends at E = Esep = -2.75 to 1e-9: \"%s\"",
		      fA1[0], fA1[1], ctl.note);
		/* the located folds do not depend on the steps that found them */
		dps_cont_opts o2 = by_A1(2, &at, 1);
		o2.ds = 0.05;
		o2.Eend = -2.9;
		dps_table *c2, *ev2;
		double gA1[2] = {NAN, NAN};
		size_t ng = 0;
		if (dps_nnm_continue(&r, &o2, &tol, &ctl, &c2, &ev2) == DPS_OK)
			for (size_t i = 0; i < ev2->nrows; i++)
				if (dps_table_get(ev2, i, 0) == 1 && ng < 2)
					gA1[ng++] = dps_table_get(ev2, i, 1);
		check(ng == 2 && fabs(gA1[0] - fA1[0]) < 1e-8 && fabs(gA1[1] - fA1[1]) < 1e-8,
		      "mu = 3, lambda = 0.5, mode 2: first step 0.05 instead of 0.02 locates the folds at the same A1 to 1e-8 (%.1e, %.1e)",
		      fabs(gA1[0] - fA1[0]), fabs(gA1[1] - fA1[1]));
		dps_table_free(c2);
		dps_table_free(ev2);
		dps_table_free(c);
		dps_table_free(ev);
	}

	/* mu = 1, lambda = 0.5 (omega2/omega1 = 3.07, near 3:1), mode 1: the
	 * family turns in A1 and in E near E = -1.29; a periodic orbit family
	 * of a Hamiltonian system has its non-trivial multiplier at +1 where E
	 * turns, so the fold in E must come with a stability change through +1
	 * at the same E.  On the way back down in E psi takes up the third
	 * harmonic (the 3:1 internal resonance) until most of its power is
	 * there: the family ends, as an NNM1, where the fundamental keeps half
	 * of it; the reference's own Fourier analysis of that orbit agrees. */
	{
		const dps_rods r = {1, 0.5};
		dps_cont_opts o = by_A1(1, NULL, 0);
		o.by = DPS_CONT_STEPS;
		o.ds = 0.05;
		dps_control ctl = {0};
		dps_table *c, *ev;
		dps_status st = dps_nnm_continue(&r, &o, &tol, &ctl, &c, &ev);
		size_t nE = 0, nS = 0, nA1 = 0;
		double worst = 0;
		for (size_t i = 0; st == DPS_OK && i < ev->nrows; i++) {
			const double k = dps_table_get(ev, i, 0);
			nA1 += k == 1;
			if (k != 3)
				continue;
			nE++;
			double best = INFINITY;
			for (size_t j = 0; j < ev->nrows; j++)
				if (dps_table_get(ev, j, 0) == 4 || dps_table_get(ev, j, 0) == 6)
					best = fmin(best, fabs(dps_table_get(ev, j, 3) - dps_table_get(ev, i, 3)));
			nS += best < 1e-3;
			worst = fmax(worst, best);
		}
		check(st == DPS_OK && nA1 == 1 && nE == 1 && nS == 1,
		      "mu = 1, lambda = 0.5, mode 1: one fold in A1, one fold in E at a stability change through +1 to 1e-3 in E (%.1e)",
		      worst);
		const size_t last = st == DPS_OK ? ev->nrows - 1 : 0;
		const ld A1 = st == DPS_OK ? dps_table_get(ev, last, 1) : NAN;
		const ld A2 = st == DPS_OK ? dps_table_get(ev, last, 2) : NAN;
		const ld tq = st == DPS_OK ? 0.5L * DPS_PI / dps_table_get(ev, last, 4) : NAN;
		const ld p1 = ref_harmonic_fraction(1, 0.5, A1, A2, tq, 2000, 1, 1);
		const ld p3 = ref_harmonic_fraction(1, 0.5, A1, A2, tq, 2000, 1, 3);
		check(st == DPS_OK && dps_table_get(ev, last, 0) == 0 && strstr(ctl.note, "psi has most power in overtones (mostly harmonic 3)")
		          && fabsl(p1 - 0.5L) < 1e-6L && p3 > 0.4L,
		      "mu = 1, lambda = 0.5, mode 1: the family ends at E = %.6f where psi keeps %.7Lf of its power in the fundamental and %.4Lf in harmonic 3 (reference): \"%s\"",
		      st == DPS_OK ? dps_table_get(ev, last, 3) : NAN, p1, p3, ctl.note);
		dps_table_free(c);
		dps_table_free(ev);
	}

	/* landing on E: mu = lambda = 1, mode 1 at E = -1.5 equals landing on its A1 */
	{
		const dps_rods r = {1, 1};
		const double E = -1.5;
		dps_cont_opts o = by_A1(1, &E, 1);
		o.by = DPS_CONT_E;
		dps_control ctl = {0};
		dps_table *c;
		dps_status st = dps_nnm_continue(&r, &o, &tol, &ctl, &c, NULL);
		double A1 = st == DPS_OK && c->nrows == 1 ? dps_table_get(c, 0, 0) : NAN;
		double Ec = st == DPS_OK && c->nrows == 1 ? dps_table_get(c, 0, 4) : NAN;
		dps_table *s = NULL;
		double A2s = NAN;
		if (dps_nnm(&r, 1, &A1, 1, &tol, &ctl, &s) == DPS_OK)
			A2s = dps_table_get(s, 0, 1);
		check(fabs(Ec - E) < 1e-12 && fabs(A2s - dps_table_get(c, 0, 1)) < 1e-8,
		      "mu = lambda = 1, mode 1 landed on E = -1.5 (to %.1e): A1 = %.8f, and dps_nnm at that A1 gives the same A2 to 1e-8",
		      fabs(Ec - E), A1);
		dps_table_free(c);
		dps_table_free(s);
	}

	volatile sig_atomic_t stop = 1;
	dps_control ictl = {.interrupt = &stop};
	const dps_rods eq = {1, 1};
	dps_cont_opts o = by_A1(1, NULL, 0);
	o.by = DPS_CONT_STEPS;
	dps_table *t;
	check(dps_nnm_continue(&eq, &o, &tol, &ictl, &t, NULL) == DPS_EINTERRUPTED,
	      "a raised interrupt flag stops the continuation");
	dps_table_free(t);
	o.mode = 3;
	check(dps_nnm_continue(&eq, &o, &tol, &ictl, &t, NULL) == DPS_EPARAM && !t, "mode 3 is DPS_EPARAM");
	return check_done();
}
