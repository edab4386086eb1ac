/* family_test.c: the table of issue 12, section 1.  For rods with ratios
 * from 1e-3 to 1e3, dps_nnm at a grid of A1 must give each row on the NNM
 * family followed continuously from the linear mode, or leave it out with
 * a warning that names why the family ended.  Both are checked against an
 * independent follower written here: natural continuation in A1 in small
 * steps from the linear mode (Eqs. 15-16 in closed form), each point the
 * quarter-period condition solved by Newton with a difference Jacobian on
 * the long-double RK4 of reference.h; its energy and harmonic content
 * computed here too.  The ends of dps_nnm and dps_nnm_continue must agree. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/family.h"
#include "check.h"
#include "reference.h"

static const dps_tol tol = {DPS_RTOL_DEFAULT, DPS_ATOL_DEFAULT};

/* RK4 steps per quarter period while following; at the rows asked, the
 * solutions with REF_ROW and 2 REF_ROW steps extrapolated (Richardson:
 * RK4's error ~ n^-4), good to ~1e-12 where either alone is to 1e-9
 * (mode 1 of mu = 1, lambda = 1e3 at A1 = 0.33: A2 off by 1.4e-9 with 600
 * steps, 1e-12 extrapolated from 600 and 1200, against 9600). */
#define REF_N 300
#define REF_ROW 600
/* reference points between two asked A1, and halvings of a step */
#define REF_SUB 5
#define REF_HALVE 6
#define MAXROWS 12

typedef struct {
	ld A1, A2, tq, E, p1[2];
} refpt;

/* The energy and the fundamental's share of phi and psi at p. */
static void ref_fundamental(ld mu, ld la, refpt *p)
{
	for (int c = 0; c < 2; c++)
		p->p1[c] = ref_harmonic_fraction(mu, la, p->A1, p->A2, p->tq, REF_ROW, c, 1);
	const ld y[4] = {p->A1, p->A2, 0, 0};
	p->E = ref_energy(mu, la, y);
}

/* From the linear mode at A1 = a[0]/REF_SUB, continued in A1 through
 * a[0..m) (increasing) in REF_SUB steps between them, each from the
 * parabola through the last three points; a step whose Newton fails or
 * whose correction is not small beside the change along it is halved, up
 * to REF_HALVE times, then the follower stops.  The points at a[i] go to
 * out[i]; returns how many were reached, and the last point reached. */
static int ref_follow(double mu, double la, int mode, const double *a, int m, refpt *out, refpt *last)
{
	ld om, b, x[3] = {0}, y[3] = {0}, z[3] = {0};   /* the last three points: A1, A2, tq */
	ref_linear(mu, la, mode, &om, &b);
	ld A1 = a[0] / REF_SUB, A2 = b * A1, tq = 0.5L * DPS_PI / om;
	if (!ref_nnm_quarter(mu, la, A1, &A2, &tq, REF_N))
		return 0;
	int n = 1;
	x[2] = A1, y[2] = A2, z[2] = tq;
	*last = (refpt){.A1 = A1, .A2 = A2, .tq = tq};
	for (int i = 0; i < m; i++) {
		const ld h0 = (a[i] - (i ? a[i - 1] : a[0] / REF_SUB)) / REF_SUB;
		ld h = h0;
		int halvings = 0;
		while (x[2] < a[i]) {
			/* (the last step of an interval ends on a[i], not a rounding short) */
			const ld t = a[i] - x[2] < 1.5L * h ? a[i] : x[2] + h;
			ld pA = y[2] * t / x[2], pt = z[2];
			if (n >= 3) {
				/* Newton's form of the parabola */
				const ld d1y = (y[2] - y[1]) / (x[2] - x[1]), d0y = (y[1] - y[0]) / (x[1] - x[0]);
				const ld d1z = (z[2] - z[1]) / (x[2] - x[1]), d0z = (z[1] - z[0]) / (x[1] - x[0]);
				pA = y[2] + d1y * (t - x[2]) + (d1y - d0y) / (x[2] - x[0]) * (t - x[2]) * (t - x[1]);
				pt = z[2] + d1z * (t - x[2]) + (d1z - d0z) / (x[2] - x[0]) * (t - x[2]) * (t - x[1]);
			}
			ld A = pA, tt = pt;
			const int ok = ref_nnm_quarter(mu, la, t, &A, &tt, REF_N)
			               && fabsl(A - pA) <= 0.05L * fabsl(A - y[2]) + 1e-13L * fabsl(A)
			               && (n < 3 || fabsl(tt - pt) <= 0.05L * fabsl(tt - z[2]) + 1e-13L * tt);
			if (!ok) {
				if (++halvings > REF_HALVE) {
					ref_fundamental(mu, la, last);
					return i;
				}
				h *= 0.5L;
				continue;
			}
			for (int k = 0; k < 2; k++)
				x[k] = x[k + 1], y[k] = y[k + 1], z[k] = z[k + 1];
			x[2] = t, y[2] = A, z[2] = tt;
			*last = (refpt){.A1 = t, .A2 = A, .tq = tt};
			n++;
			if (halvings > 0 && h < h0)
				h *= 2;
		}
		ld A1r = y[2], t1 = z[2], A2r = y[2], t2 = z[2];
		if (!ref_nnm_quarter(mu, la, a[i], &A1r, &t1, REF_ROW)
		    || !ref_nnm_quarter(mu, la, a[i], &A2r, &t2, 2 * REF_ROW))
			return i;
		out[i] = (refpt){.A1 = a[i], .A2 = A2r + (A2r - A1r) / 15, .tq = t2 + (t2 - t1) / 15};
		ref_fundamental(mu, la, &out[i]);
	}
	ref_fundamental(mu, la, last);
	return m;
}

typedef struct {
	double mu, la;
	int mode;
	double amax;   /* rows asked at amax (i + 1) / MAXROWS */
	const char *end;  /* the end expected, or NULL when every row is on the family */
	int upper;        /* asked to go on to Esep (Eq. 11) when Es (Eq. 12) is the lower separatrix */
} fcase;

static const char *const ENERGY = "separatrix energy", *const FOLD = "fold in A1",
                  *const OVERTONES = "overtones";

static void check_case(const fcase *fc)
{
	const dps_rods r = {fc->mu, fc->la};
	double a[MAXROWS];
	for (int i = 0; i < MAXROWS; i++)
		a[i] = fc->amax * (i + 1) / MAXROWS;
	dps_levels lv;
	dps_levels_of(&r, &lv);
	const double Eend = fc->upper ? lv.Esep : NAN;
	/* dps */
	dps_control ctl = {0};
	dps_table *t = NULL;
	dps_status st = dps_nnm_to(&r, fc->mode, a, MAXROWS, Eend, &tol, &ctl, &t);
	const int k = t ? (int)t->nrows : 0;
	/* where its family ends (the follower under dps_nnm) */
	const dps_cont_opts so = {.mode = fc->mode, .by = DPS_CONT_A1, .at = a, .nat = MAXROWS,
	                          .Eend = Eend, .ds = 0.02, .maxsteps = 2000 + MAXROWS};
	dps_control sctl = {0};
	dps_table *ft = NULL;
	dps_fam_result fe = {0};
	dps_family_follow(&r, &so, 1, &tol, &sctl, &ft, NULL, &fe);
	dps_table_free(ft);
	/* the independent follower */
	refpt ref[MAXROWS], last = {0};
	const int kr = ref_follow(fc->mu, fc->la, fc->mode, a, MAXROWS, ref, &last);
	double wA2 = 0, wom = 0;
	int on = 1;
	for (int i = 0; i < k; i++) {
		if (i >= kr) {
			on = 0;
			break;
		}
		const ld om = 2 * DPS_PI / (4 * ref[i].tq);
		wA2 = fmax(wA2, (double)fabsl((dps_table_get(t, i, 1) - ref[i].A2) / ref[i].A2));
		wom = fmax(wom, (double)fabsl((dps_table_get(t, i, 2) - om) / om));
		on &= dps_table_get(t, i, 0) == a[i];
	}
	/* the reason, confirmed by the follower here */
	char why[200] = "every row";
	int reason = k == MAXROWS && st == DPS_OK;
	if (k < MAXROWS && st == DPS_EBRANCH) {
		const double h = fc->amax / MAXROWS / REF_SUB;
		if (strstr(ctl.note, FOLD)) {
			/* it could not pass the fold either, and got within a step of it */
			reason = kr == k && last.A1 <= fe.x[0] * (1 + 1e-9) && fe.x[0] - last.A1 < h;
			snprintf(why, sizeof why, "fold in A1 at %.8f (here: no step past %.8Lf)", fe.x[0], last.A1);
		} else if (strstr(ctl.note, ENERGY)) {
			/* here the family goes on past that A1 with E above the lower
			 * separatrix: Esep (Eq. 11), or Es (Eq. 12) when lambda mu > 2 mu + 1 */
			const double Esad = fc->upper ? lv.Esep : lv.Es < lv.Esep ? lv.Es : lv.Esep;
			const refpt *past = kr > k ? &ref[k] : &last;
			reason = past->A1 > fe.x[0] && past->E > Esad && (k == 0 || ref[k - 1].E < Esad)
			         && fabs(fe.E - Esad) < 1e-9 * fabs(Esad);
			snprintf(why, sizeof why, "E = %s = %.6g at A1 = %.8f (here: E = %.6Lg at A1 = %.6Lg)",
			         lv.Es < lv.Esep ? "Es" : "Esep", Esad, fe.x[0], past->E, past->A1);
		} else if (strstr(ctl.note, OVERTONES)) {
			const int c = strstr(ctl.note, "psi") != NULL;
			reason = kr > k && ref[k].p1[c] < 0.5L && (k == 0 || ref[k - 1].p1[c] > 0.5L);
			snprintf(why, sizeof why, "%s in overtones from A1 = %.8f (here: fundamental %.3Lf at A1 = %g)",
			         c ? "psi" : "phi", fe.x[0], kr > k ? ref[k].p1[c] : NAN, a[k]);
		}
	}
	const int expected = fc->end ? strstr(ctl.note, fc->end) != NULL : k == MAXROWS;
	check(on && wA2 < 1e-9 && wom < 1e-9 && reason && expected,
	      "mu = %g, lambda = %g, mode %d, A1 to %g: %d/%d rows on the family (to %.1e, %.1e); end: %s: \"%s\"",
	      fc->mu, fc->la, fc->mode, fc->amax, k, MAXROWS, wA2, wom, why, ctl.note);
	/* whatever is asked, the same orbits: the last row alone with its sign
	 * flipped (the mirror image), and the rows in reverse order */
	if (k > 0) {
		double rev[MAXROWS], neg = -a[k - 1];
		for (int i = 0; i < k; i++)
			rev[i] = a[k - 1 - i];
		dps_control c1 = {0}, c2 = {0};
		dps_table *t1 = NULL, *t2 = NULL;
		dps_status s1 = dps_nnm_to(&r, fc->mode, &neg, 1, Eend, &tol, &c1, &t1);
		dps_status s2 = dps_nnm_to(&r, fc->mode, rev, (size_t)k, Eend, &tol, &c2, &t2);
		double d = s1 == DPS_OK && t1->nrows == 1 && k <= kr
		           ? (double)fabsl((-dps_table_get(t1, 0, 1) - ref[k - 1].A2) / ref[k - 1].A2) : INFINITY;
		for (int i = 0; s2 == DPS_OK && (int)t2->nrows == k && i < k && i < kr; i++)
			d = fmax(d, (double)fabsl((dps_table_get(t2, i, 1) - ref[k - 1 - i].A2) / ref[k - 1 - i].A2));
		check(s2 == DPS_OK && d < 1e-9,
		      "mu = %g, lambda = %g, mode %d: A1 = %g alone and the %d rows reversed give the same orbits (to %.1e)",
		      fc->mu, fc->la, fc->mode, neg, k, d);
		dps_table_free(t1);
		dps_table_free(t2);
	}
	/* nnmcont ends where nnm does, unless nnm stopped at a fold it passes */
	if (k < MAXROWS) {
		dps_cont_opts o = {.mode = fc->mode, .by = DPS_CONT_STEPS, .Eend = Eend, .ds = 0.02, .maxsteps = 2000};
		dps_control cctl = {0};
		dps_table *c = NULL, *ev = NULL;
		dps_status cs = dps_nnm_continue(&r, &o, &tol, &cctl, &c, &ev);
		double d = INFINITY;
		for (size_t i = 0; cs == DPS_OK && i < ev->nrows; i++) {
			const int kind = (int)dps_table_get(ev, i, 0);
			if ((fe.why == DPS_FAM_FOLD_A1 && kind == 1) || (fe.why != DPS_FAM_FOLD_A1 && kind == 0)) {
				d = fmax(fabs(dps_table_get(ev, i, 1) - fe.x[0]), fabs(dps_table_get(ev, i, 3) - fe.E))
				    / fmax(fabs(fe.x[0]), 1e-300);
				break;
			}
		}
		char phrase[100];
		dps_fam_end_string(&fe, phrase, sizeof phrase);
		check(d < 1e-8 && (fe.why == DPS_FAM_FOLD_A1 ? strstr(cctl.note, "fold in A1") != NULL
		                                             : strstr(cctl.note, phrase) != NULL),
		      "mu = %g, lambda = %g, mode %d: nnmcont's %s at the same A1 and E to %.1e: \"%s\"", fc->mu,
		      fc->la, fc->mode, fe.why == DPS_FAM_FOLD_A1 ? "first fold in A1" : "end", d, cctl.note);
		dps_table_free(c);
		dps_table_free(ev);
	}
	dps_table_free(t);
}

int main(void)
{
	const fcase cases[] = {
		{1, 1, 1, 0.9, NULL, 0},             /* Fig. 5 */
		{1, 1, 2, 0.9, NULL, 0},
		{1, 4.0 / 3.0, 1, 0.9, NULL, 0},     /* Fig. 6 */
		{1, 4.0 / 3.0, 2, 0.9, NULL, 0},
		{0.5, 2, 1, 1.2, ENERGY, 0},
		{2, 0.75, 1, 0.9, ENERGY, 0},
		{3, 0.5, 2, 0.3, FOLD, 0},
		{1, 0.5, 1, 0.7, FOLD, 0},
		{1e-3, 1, 1, 0.015, FOLD, 0},
		{1e3, 1, 2, 1.0, ENERGY, 0},
		{1, 1e-3, 2, 4.2e-4, FOLD, 0},
		{1, 1e3, 1, 0.06, ENERGY, 0},        /* at Es (Eq. 12): lambda mu > 2 mu + 1 */
		{1, 1e3, 1, 0.36, FOLD, 1},       /* on past Es to its fold */
		{1e-3, 1e3, 2, 3.0, OVERTONES, 0},
		{1e3, 1e-3, 1, 0.06, ENERGY, 0},
		{1e3, 1e3, 2, 0.05, NULL, 0},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
		check_case(&cases[i]);
	return check_done();
}
