/* hb_test.c: harmonic balance (Sect. 3.3) against the paper: Eqs. (46)-(50)
 * at A1 = 0.3 (Figs. 11-12), the general odd-harmonic balance converging to
 * shooting as H grows, the linear limit, the LP curvature for other rods,
 * the validity limits of LP and HB, Fig. 10's history and the error statuses. */
#include <math.h>
#include <string.h>

#include "core/approx.h"
#include "check.h"

/* The paper's shooting at A1 = 0.3, mu = 1, lambda = 4/3 (8 digits). */
static const double shoot_A2[2] = {0.42454241, -0.44290717};
static const double shoot_omega[2] = {0.79605838, 1.78554782};

static const dps_rods paper_rods = {1.0, 4.0 / 3.0};
static const dps_tol shoot_tol = {DPS_RTOL_DEFAULT, DPS_ATOL_DEFAULT};

/* A1 = step, 2 step, ..., n step */
static void ramp(double *A1, size_t n, double step)
{
	for (size_t i = 0; i < n; i++)
		A1[i] = step * (double)(i + 1);
}

static void test_paper_form(void)
{
	static const double ref_A2[2] = {0.42395514, -0.44274762}, ref_omega[2] = {0.79602288, 1.77839727};
	double A1[15];
	ramp(A1, 15, 0.02);
	for (int mode = 1; mode <= 2; mode++) {
		dps_control ctl = {0};
		dps_table *t;
		dps_status st = dps_hb(&paper_rods, mode, A1, 15, 0, &ctl, &t);
		check(st == DPS_OK && t->nrows == 15, "paper HB NNM%d followed from A1 = 0.02 to 0.3 (%s)", mode,
		      dps_status_string(st));
		if (st != DPS_OK) {
			dps_table_free(t);
			continue;
		}
		const double A2 = dps_table_get(t, 14, 1), w = dps_table_get(t, 14, 2);
		check(fabs(A2 - ref_A2[mode - 1]) <= 5e-9,
		      "paper HB NNM%d at A1 = 0.3 gives A2 = %.8f (printed %.8f, Eqs. 46-50)", mode, A2,
		      ref_A2[mode - 1]);
		check(fabs(w - ref_omega[mode - 1]) <= 5e-9, "paper HB NNM%d at A1 = 0.3 gives omega = %.8f (printed %.8f)",
		      mode, w, ref_omega[mode - 1]);
		check(fabs(dps_table_get(t, 14, 3) + dps_table_get(t, 14, 4) - 0.3) <= 1e-15
		          && fabs(dps_table_get(t, 14, 5) + dps_table_get(t, 14, 6) - A2) <= 1e-15,
		      "NNM%d: Abar1 + Bbar1 = A1, Abar2 + Bbar2 = A2 (Eq. 46)", mode);
		/* Fig. 10: the history from the solution starts at (A1, A2) and is 2 pi/omega periodic */
		const double a[2] = {dps_table_get(t, 14, 3), dps_table_get(t, 14, 4)};
		const double c[2] = {dps_table_get(t, 14, 5), dps_table_get(t, 14, 6)};
		dps_table *h;
		const double T = 2.0 * 3.14159265358979323846 / w;
		st = dps_hb_history(2, a, c, w, T, T / 200.0, &h);
		check(st == DPS_OK && h->nrows == 201 && fabs(dps_table_get(h, 0, 1) - 0.3) <= 1e-15
		          && fabs(dps_table_get(h, 200, 1) - 0.3) <= 1e-12 && fabs(dps_table_get(h, 200, 2) - A2) <= 1e-12,
		      "NNM%d history (Fig. 10): phi(0) = A1, psi(0) = A2, one period returns (1e-12)", mode);
		if (st == DPS_OK)
			dps_table_free(h);
		dps_table_free(t);
	}
}

/* The A2 and omega of harmonic balance with H harmonics at A1 (continued
 * from the linear mode); 0 on success. */
static int hb_at(const dps_rods *r, int mode, double A1, int H, double *A2, double *omega)
{
	dps_table *t;
	dps_status st = dps_hb(r, mode, &A1, 1, H, NULL, &t);
	if (st != DPS_OK) {
		dps_table_free(t);
		return -1;
	}
	*A2 = dps_table_get(t, 0, 1);
	*omega = dps_table_get(t, 0, 2);
	dps_table_free(t);
	return 0;
}

static void test_convergence(void)
{
	/* At A1 = 0.3 against the paper's shooting (printed to 8 digits, so
	 * errors stop falling near 5e-9); at A1 = 0.1, 0.5 against H = 20. */
	static const double amps[3] = {0.1, 0.3, 0.5};
	printf("# HB on Eqs. (6)-(7), mu = 1, lambda = 4/3: |A2 - ref|, |omega - ref| (ref: shooting at 0.3, H = 20 else)\n");
	printf("#  H   A1   NNM1 dA2   NNM1 domega  NNM2 dA2   NNM2 domega\n");
	double err[3][2][2][13];
	for (int ia = 0; ia < 3; ia++) {
		double refA2[2], refw[2];
		for (int m = 0; m < 2; m++) {
			if (ia == 1) {
				refA2[m] = shoot_A2[m];
				refw[m] = shoot_omega[m];
			} else if (hb_at(&paper_rods, m + 1, amps[ia], 20, &refA2[m], &refw[m]) != 0) {
				check(0, "HB H = 20 NNM%d at A1 = %g", m + 1, amps[ia]);
				return;
			}
		}
		for (int H = 1; H <= 12; H++) {
			for (int m = 0; m < 2; m++) {
				double A2, w;
				if (hb_at(&paper_rods, m + 1, amps[ia], H, &A2, &w) != 0) {
					check(0, "HB H = %d NNM%d at A1 = %g", H, m + 1, amps[ia]);
					return;
				}
				err[ia][m][0][H] = fabs(A2 - refA2[m]);
				err[ia][m][1][H] = fabs(w - refw[m]);
			}
			printf("# %2d  %.1f  %.3e  %.3e   %.3e  %.3e\n", H, amps[ia], err[ia][0][0][H], err[ia][0][1][H],
			       err[ia][1][0][H], err[ia][1][1][H]);
		}
	}
	for (int ia = 0; ia < 3; ia++) {
		/* the reference's own precision: 5e-9 for printed digits, 1e-12 for H = 20 */
		const double floor_ = ia == 1 ? 1e-8 : 1e-11;
		for (int m = 0; m < 2; m++)
			for (int q = 0; q < 2; q++) {
				/* NNM2 alternates between odd and even H, so the envelope
				 * tail(H) = max over h >= H of the error must fall every two H */
				double tail[14];
				tail[13] = 0;
				for (int H = 12; H >= 1; H--)
					tail[H] = fmax(tail[H + 1], err[ia][m][q][H]);
				int falls = 1;
				for (int H = 1; H + 2 <= 12; H++)
					if (!(tail[H + 2] < tail[H] || tail[H + 2] <= floor_))
						falls = 0;
				check(falls, "A1 = %g NNM%d: the worst |%s - ref| from H on falls every two H until %.0e (H = 1: %.1e, H = 12: %.1e)",
				      amps[ia], m + 1, q ? "omega" : "A2", floor_, err[ia][m][q][1], err[ia][m][q][12]);
			}
	}
	check(err[1][0][0][8] <= 1e-8 && err[1][0][1][8] <= 1e-8,
	      "A1 = 0.3: HB with H = 8 gives NNM1 of the paper's shooting to 1e-8 (%.1e, %.1e)", err[1][0][0][8],
	      err[1][0][1][8]);
	check(err[1][1][0][10] <= 1e-8 && err[1][1][1][10] <= 1e-8,
	      "A1 = 0.3: HB with H = 10 gives NNM2 of the paper's shooting to 1e-8 (%.1e, %.1e)", err[1][1][0][10],
	      err[1][1][1][10]);
}

static void test_linear_limit(void)
{
	static const dps_rods rods[3] = {{1.0, 4.0 / 3.0}, {1.0, 1.0}, {0.3, 2.5}};
	for (int j = 0; j < 3; j++) {
		dps_linear lm;
		dps_linear_modes(&rods[j], &lm);
		for (int mode = 1; mode <= 2; mode++)
			for (int H = 0; H <= 6; H += 6) {
				double A2, w;
				const double A1 = 1e-4;
				if (hb_at(&rods[j], mode, A1, H, &A2, &w) != 0) {
					check(0, "HB H = %d NNM%d at mu = %g, lambda = %g", H, mode, rods[j].mu, rods[j].lambda);
					continue;
				}
				const double dw = fabs(w / lm.omega[mode - 1] - 1.0), db = fabs(A2 / A1 / lm.ratio[mode - 1] - 1.0);
				check(dw < 1e-6 && db < 1e-6,
				      "mu = %g, lambda = %g, A1 = 1e-4: HB H = %d NNM%d omega/omega_k - 1 = %.1e, (A2/A1)/b_k - 1 = %.1e (1e-6)",
				      rods[j].mu, rods[j].lambda, H, mode, dw, db);
			}
	}
}

/* For other rods: the frequency's curvature d omega/d(A1^2) at A1 -> 0 of
 * the exact NNM (HB, H = 8, Richardson from A1 = 0.005, 0.01) is the LP
 * coefficient of the mode's own amplitude: Omega11 ~ w1[0] A^2 on NNM1
 * (B = O(A^3)), Omega21 ~ w2[3] B^2 on NNM2. */
static void test_lp_curvature(void)
{
	static const dps_rods rods[4] = {{1.0, 4.0 / 3.0}, {1.0, 1.0}, {0.3, 2.5}, {2.0, 0.5}};
	for (int j = 0; j < 4; j++) {
		dps_linear lm;
		dps_linear_modes(&rods[j], &lm);
		dps_lp_coef c;
		dps_lp_coefficients(&rods[j], &c);
		for (int mode = 1; mode <= 2; mode++) {
			double A2a, wa, A2b, wb;
			if (hb_at(&rods[j], mode, 0.005, 8, &A2a, &wa) != 0 || hb_at(&rods[j], mode, 0.01, 8, &A2b, &wb) != 0) {
				check(0, "HB NNM%d at mu = %g, lambda = %g", mode, rods[j].mu, rods[j].lambda);
				continue;
			}
			const double w0 = lm.omega[mode - 1];
			const double ka = (wa - w0) / (0.005 * 0.005), kb = (wb - w0) / (0.01 * 0.01);
			const double k_hb = (4.0 * ka - kb) / 3.0;
			const double k_lp = mode == 1 ? c.w1[0] : c.w2[3];
			check(fabs(k_hb - k_lp) <= 1e-4 * fabs(k_lp),
			      "mu = %g, lambda = %g NNM%d: d omega/d(A1^2) = %.6f (HB) vs %.6f (LP) (1e-4 relative)",
			      rods[j].mu, rods[j].lambda, mode, k_hb, k_lp);
		}
	}
}

/* The paper's construction puts X0 and Y0 on one time base and imposes
 * Omega1 = Omega2 afterwards.  On NNM k the other normal amplitude s then
 * solves 2 Omega_j0 (Omega_k - Omega_j0) s = F (F: the cos projection of the
 * cubic terms in mode j's equation), where the forced response of the exact
 * NNM is (Omega_k^2 - Omega_j0^2) s = F.  Against the fundamental of HB
 * (H = 8) at A1 = 0.005, LP's s/own^3 is off by (Omega_k0 + Omega_j0)/(2 Omega_j0)
 * as derived (1e-3 relative), while its frequency curvature is exact. */
static void test_lp_cross_terms(void)
{
	static const dps_rods rods[2] = {{1.0, 4.0 / 3.0}, {0.3, 2.5}};
	for (int j = 0; j < 2; j++) {
		dps_lp_coef c;
		dps_lp_coefficients(&rods[j], &c);
		for (int mode = 1; mode <= 2; mode++) {
			const double A1 = 0.005;
			dps_table *h, *l;
			dps_status st1 = dps_hb(&rods[j], mode, &A1, 1, 8, NULL, &h);
			dps_status st2 = dps_lp(&rods[j], mode, &A1, 1, NULL, &l);
			if (st1 != DPS_OK || st2 != DPS_OK) {
				check(0, "HB and LP at A1 = 0.005: %s, %s", dps_status_string(st1), dps_status_string(st2));
				dps_table_free(h);
				dps_table_free(l);
				continue;
			}
			/* the fundamental (a1, c1) in normal coordinates, Eq. (23) */
			const double a1 = dps_table_get(h, 0, 3), c1 = dps_table_get(h, 0, 3 + 8);
			const double A = (c1 - c.b[1] * a1) / (c.b[0] - c.b[1]), B = a1 - A;
			const double Al = dps_table_get(l, 0, 3), Bl = dps_table_get(l, 0, 4);
			const double hb_ratio = mode == 1 ? B / (A * A * A) : A / (B * B * B);
			const double lp_ratio = mode == 1 ? Bl / (Al * Al * Al) : Al / (Bl * Bl * Bl);
			const double wk = c.omega0[mode - 1], wj = c.omega0[2 - mode];
			const double predicted = (wk + wj) / (2.0 * wj);
			check(fabs(lp_ratio / hb_ratio - predicted) <= 1e-3 * predicted,
			      "mu = %g, lambda = %g NNM%d: LP's other amplitude / own^3 = %.6f, the NNM's %.6f: ratio %.6f = (W_k0 + W_j0)/(2 W_j0) = %.6f",
			      rods[j].mu, rods[j].lambda, mode, lp_ratio, hb_ratio, lp_ratio / hb_ratio, predicted);
			dps_table_free(h);
			dps_table_free(l);
		}
	}
}

/* HB with H = 24 on the exact equations against shooting (dps_nnm, itself
 * checked to 1e-9 against an independent integration) for other rods. */
static void test_against_shooting(void)
{
	static const dps_rods rods[4] = {{1.0, 1.0}, {1.0, 4.0 / 3.0}, {0.5, 2.0}, {0.3, 2.5}};
	static const double A1[4] = {0.1, 0.2, 0.3, 0.5};
	for (int j = 0; j < 4; j++)
		for (int mode = 1; mode <= 2; mode++) {
			dps_table *s, *h;
			dps_status st1 = dps_nnm(&rods[j], mode, A1, 4, &shoot_tol, NULL, &s);
			dps_status st2 = dps_hb(&rods[j], mode, A1, 4, 24, NULL, &h);
			double wA2 = 0, wom = 0;
			if (st1 == DPS_OK && st2 == DPS_OK)
				for (size_t i = 0; i < 4; i++) {
					wA2 = fmax(wA2, fabs(dps_table_get(h, i, 1) - dps_table_get(s, i, 1)));
					wom = fmax(wom, fabs(dps_table_get(h, i, 2) - dps_table_get(s, i, 2)));
				}
			check(st1 == DPS_OK && st2 == DPS_OK && wA2 <= 1e-8 && wom <= 1e-8,
			      "mu = %g, lambda = %g NNM%d, A1 = 0.1 ... 0.5: HB (H = 24) = shooting to 1e-8 (worst |dA2| %.1e, |domega| %.1e)",
			      rods[j].mu, rods[j].lambda, mode, wA2, wom);
			dps_table_free(s);
			dps_table_free(h);
		}
}

/* Where each of dA2, domega first exceeds 1 %, and both at A1 = 0.3, 0.7. */
static void validity_report(int mode, const char *what, const dps_table *v)
{
	double first[2] = {NAN, NAN}, at3[2] = {NAN, NAN}, at7[2] = {NAN, NAN};
	for (size_t i = 0; i < v->nrows; i++)
		for (int j = 0; j < 2; j++) {
			const double A1 = dps_table_get(v, i, 0), d = dps_table_get(v, i, 1 + j);
			if (isnan(first[j]) && d > 0.01)
				first[j] = A1;
			if (fabs(A1 - 0.3) < 1e-9)
				at3[j] = d;
			if (fabs(A1 - 0.7) < 1e-9)
				at7[j] = d;
		}
	printf("# NNM%d %-8s: dA2 > 1 %% from A1 = %.2f, domega > 1 %% from A1 = %.2f; at A1 = 0.3: dA2 = %.2e, domega = %.2e; at 0.7: %.2e, %.2e\n",
	       mode, what, first[0], first[1], at3[0], at3[1], at7[0], at7[1]);
}

/* LP and the paper's HB against shooting (dps_nnm) along A1 = 0.02 ... 1:
 * the first A1 beyond 1 %. */
static void test_validity(void)
{
	enum { N = 50 };
	double A1[N];
	ramp(A1, N, 0.02);
	for (int mode = 1; mode <= 2; mode++) {
		dps_table *ref, *lp, *hb, *v;
		dps_status st = dps_nnm(&paper_rods, mode, A1, N, &shoot_tol, NULL, &ref);
		dps_status st_lp = dps_lp(&paper_rods, mode, A1, N, NULL, &lp);
		dps_status st_hb = dps_hb(&paper_rods, mode, A1, N, 0, NULL, &hb);
		if (st != DPS_OK || st_lp != DPS_OK || st_hb != DPS_OK) {
			check(0, "NNM%d along A1 = 0.02 ... 1: shooting %s, LP %s, paper HB %s", mode, dps_status_string(st),
			      dps_status_string(st_lp), dps_status_string(st_hb));
		} else {
			double lim_lp, lim_hb;
			st = dps_approx_validity(lp, ref, 0.01, &lim_lp, &v);
			validity_report(mode, "LP", v);
			dps_table_free(v);
			dps_status st2 = dps_approx_validity(hb, ref, 0.01, &lim_hb, &v);
			check(st == DPS_OK && st2 == DPS_OK && v->nrows == N, "validity tables of NNM%d have %d rows", mode, N);
			validity_report(mode, "paper HB", v);
			dps_table_free(v);
			check(lim_lp >= 0.1 && lim_lp <= 0.5, "NNM%d: LP leaves 1 %% at A1 = %.2f (paper: about 0.3)", mode, lim_lp);
			check(isnan(lim_hb) || lim_hb > lim_lp, "NNM%d: the paper's HB leaves 1 %% at A1 = %.2f, after LP (paper: a little above 0.7)",
			      mode, lim_hb);
		}
		dps_table_free(ref);
		dps_table_free(lp);
		dps_table_free(hb);
	}
	/* mismatched A1 columns */
	double B1[2] = {0.1, 0.2}, B2[2] = {0.1, 0.25};
	dps_table *a, *b, *v;
	dps_hb(&paper_rods, 1, B1, 2, 0, NULL, &a);
	dps_hb(&paper_rods, 1, B2, 2, 0, NULL, &b);
	double lim;
	check(dps_approx_validity(a, b, 0.01, &lim, &v) == DPS_EPARAM && !v, "validity refuses different A1 columns");
	dps_table_free(b);
	dps_hb(&paper_rods, 1, B1, 1, 8, NULL, &b);
	check(dps_approx_validity(a, b, 0.01, &lim, &v) == DPS_OK && v->nrows == 1 && isnan(lim),
	      "validity compares the rows both tables have (a branch that ended early)");
	dps_table_free(v);
	dps_table_free(a);
	dps_table_free(b);
}

/* q -> -q is a symmetry of Eqs. (6)-(7): through A1 = 0 the branch restarts
 * from the linear mode and gives -A2, the same omega. */
static void test_symmetry(void)
{
	const double A1[2] = {0.3, -0.3};
	for (int H = 0; H <= 8; H += 8)
		for (int mode = 1; mode <= 2; mode++) {
			dps_table *t;
			dps_status st = dps_hb(&paper_rods, mode, A1, 2, H, NULL, &t);
			check(st == DPS_OK && fabs(dps_table_get(t, 1, 1) + dps_table_get(t, 0, 1)) <= 1e-12
			          && fabs(dps_table_get(t, 1, 2) - dps_table_get(t, 0, 2)) <= 1e-12,
			      "HB H = %d NNM%d at A1 = 0.3 then -0.3 gives -A2 and the same omega (1e-12)", H, mode);
			dps_table_free(t);
		}
}

static void test_errors(void)
{
	const dps_rods bad = {-1.0, 4.0 / 3.0};
	const double A1 = 0.3, zero = 0.0;
	dps_table *t;
	check(dps_hb(&paper_rods, 0, &A1, 1, 0, NULL, &t) == DPS_EPARAM && !t, "HB mode 0 is refused (DPS_EPARAM)");
	check(dps_hb(&paper_rods, 1, &zero, 1, 4, NULL, &t) == DPS_EPARAM && !t, "HB at A1 = 0 is refused (DPS_EPARAM)");
	check(dps_hb(&bad, 1, &A1, 1, 4, NULL, &t) == DPS_EPARAM && !t, "HB with mu = -1 is refused (DPS_EPARAM)");
	check(dps_hb(&paper_rods, 1, &A1, 1, -1, NULL, &t) == DPS_EPARAM && !t, "HB with -1 harmonics is refused");
	check(dps_hb(&paper_rods, 1, &A1, 1, DPS_HB_MAX_HARMONICS + 1, NULL, &t) == DPS_EPARAM && !t,
	      "HB with more than DPS_HB_MAX_HARMONICS harmonics is refused");
	volatile sig_atomic_t stop = 1;
	dps_control ctl = {.interrupt = &stop};
	dps_status st = dps_hb(&paper_rods, 1, &A1, 1, 4, &ctl, &t);
	check(st == DPS_EINTERRUPTED && t && t->nrows == 0, "a raised interrupt flag stops HB (DPS_EINTERRUPTED)");
	dps_table_free(t);
	/* NNM1 does not reach A1 = 3: it ends at the separatrix energy
	 * (Esep = -5/6 here, passed near A1 = 1.42; the truncated Eqs.
	 * (43)-(44) used to be followed on to A1 ~ 2.1): rows found, a note */
	double far[150];
	ramp(far, 150, 0.02);
	ctl.interrupt = NULL;
	st = dps_hb(&paper_rods, 1, far, 150, 0, &ctl, &t);
	check(st == DPS_EBRANCH && t && t->nrows > 60 && strstr(ctl.note, "separatrix"),
	      "paper HB NNM1 to A1 = 3: %s after %zu rows, note: %s",
	      dps_status_string(st), t ? t->nrows : 0, ctl.note);
	dps_table_free(t);
}

/* Tester's A3: hb mode=2 A1=[1,2,3] harmonics=5 printed A2 = -3.2446
 * (|A2| > pi) and rows past the separatrix, where no NNM is.  Every row
 * must be at rest below the lower saddle (the energy of Eq. 8 and the
 * saddles at (0, pi) and (pi, 0) written out here), the rest left out with
 * DPS_EBRANCH and a note; the same grid stops where shooting does. */
static void test_separatrix_end(void)
{
	const dps_rods r = {1, 1};
	const double A1[] = {0.5, 0.8, 0.9, 1, 2, 3};
	const double saddle = fmin(-(1 + 2 * r.mu - r.lambda * r.mu) / 2, (1 + 2 * r.mu - r.lambda * r.mu) / 2);
	for (int H = 0; H <= 5; H += 5) {
		dps_control ctl = {0};
		dps_table *t = NULL;
		dps_status st = dps_hb(&r, 2, A1, 6, H, &ctl, &t);
		int below = t != NULL;
		for (size_t i = 0; t && i < t->nrows; i++) {
			const double a1 = dps_table_get(t, i, 0), a2 = dps_table_get(t, i, 1);
			const double E = -((1 + 2 * r.mu) * cos(a1) + r.lambda * r.mu * cos(a2)) / 2;
			below = below && fabs(a2) < M_PI && E <= saddle;
		}
		dps_table *s = NULL;
		const dps_status ss = dps_nnm(&r, 2, A1, 6, &shoot_tol, NULL, &s);
		/* the paper's two-harmonic form is farther from the orbit: its own
		 * energy crosses the saddle past A1 = 1 */
		const size_t want = H ? s->nrows : 4;
		check(st == DPS_EBRANCH && below && t->nrows == want && ss == DPS_EBRANCH && s && s->nrows == 3
		      && strstr(ctl.note, "separatrix"),
		      "hb harmonics = %d, mu = lambda = 1, mode 2, A1 = 0.5 .. 3: %zu rows, all below the saddle E = %g "
		      "with |A2| < pi (nnm's: %zu); note \"%s\"",
		      H, t ? t->nrows : 0, saddle, s ? s->nrows : 0, ctl.note);
		dps_table_free(t);
		dps_table_free(s);
	}
}

int main(void)
{
	test_separatrix_end();
	test_paper_form();
	test_convergence();
	test_linear_limit();
	test_lp_curvature();
	test_lp_cross_terms();
	test_against_shooting();
	test_validity();
	test_symmetry();
	test_errors();
	return check_done();
}
