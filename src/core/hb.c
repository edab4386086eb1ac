/* hb.c: harmonic balance (Sect. 3.3): the paper's two-harmonic balance of the
 * truncated Eqs. (43)-(44) as printed in Eqs. (47)-(50), and the general
 * odd-harmonic balance of the exact Eqs. (6)-(7) by alternating
 * frequency-time; both solved with KINSOL and followed in A1 from the linear mode. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "core/approx_priv.h"
#include "core/sun.h"

/* Continuation in A1: the first solve from the linear mode at HB_A1_START
 * (or the first A1 if smaller), then steps of at most HB_STEP_MAX, halved on
 * failure down to HB_STEP_MIN. */
#define HB_A1_START 0.02
#define HB_STEP_MAX 0.02
#define HB_STEP_MIN 1e-5
/* KINSOL stops on max |F|/|A1| <= HB_FNORM_TOL; a solution is accepted when
 * the residual, recomputed, is within HB_ACCEPT_TOL (positive returns such
 * as KIN_STEP_LT_STPTOL may be stagnation). */
#define HB_FNORM_TOL 1e-13
#define HB_ACCEPT_TOL 1e-10
/* KINSOL also stops on a scaled step below HB_STEP_TOL (rounding), after
 * at most HB_MAX_ITERS iterations, with the Jacobian of every iteration
 * (HB_SETUP_CALLS): the systems are small, and an old Jacobian costs more
 * iterations than it saves. */
#define HB_STEP_TOL 1e-15
#define HB_MAX_ITERS 100
#define HB_SETUP_CALLS 1
/* Largest relative change of omega over one continuation step: a larger
 * jump means Newton went to another branch. */
#define HB_OMEGA_JUMP 0.05

/* The unknowns u = (a_1..a_H, c_1..c_H, omega): phi = sum a_k cos((2k-1) w tau),
 * psi = sum c_k cos((2k-1) w tau).  The paper's form is H = 2 with
 * (a_1, a_2) = (Abar1, Bbar1), (c_1, c_2) = (Abar2, Bbar2) (Eq. 45, eps = 1).
 * The residuals F = (phi equation on each harmonic, psi equation on each
 * harmonic, sum a_k - A1). */
typedef struct {
	const dps_rods *r;
	int paper;        /* Eqs. (47)-(50) instead of the AFT balance */
	size_t H;
	size_t N;         /* AFT samples over one period */
	double *cosk;     /* N x H: cos((2k-1) theta_j), theta_j = 2 pi j / N */
	double *sink;     /* N x H: sin((2k-1) theta_j) */
	double A1;        /* Eq. (46a) */
} hb_problem;

/* Eqs. (47)-(50) and (46a) as printed (eps = 1). */
static void hb_residual_paper(const hb_problem *p, const double *u, double *F)
{
	const double mu = p->r->mu, la = p->r->lambda, lm = la * mu;
	const double A1 = u[0], B1 = u[1], A2 = u[2], B2 = u[3], w2 = u[4] * u[4];
	/* Eq. (47): the phi equation (43) on cos(w tau) */
	F[0] = -0.375 * (4 * lm * A2 * A2 * B1 * w2 - 2 * lm * A1 * A2 * B1 * w2 - 9 * lm * A1 * A1 * B2 * w2
	                 - lm * A2 * A2 * B2 * w2 + 8 * lm * A1 * A2 * B2 * w2 + 2 * mu * A1 * A1 * B1 + A1 * A1 * B1)
	       - 0.375 * (2 * mu * A1 * A1 * A1 + A1 * A1 * A1 - 3 * lm * w2 * A2 * A1 * A1
	                  + 4 * lm * w2 * A2 * A2 * A1 - lm * w2 * A2 * A2 * A2)
	       + (-6 * mu * A1 * w2 - 2 * A1 * w2 - 3 * lm * A2 * w2 + 6 * mu * A1 + 3 * A1);
	/* Eq. (49): the phi equation on cos(3 w tau) */
	F[1] = -0.75 * (-2 * lm * A1 * A2 * B1 * w2 - 9 * lm * A1 * A1 * B2 * w2 - 9 * lm * A2 * A2 * B2 * w2
	                + 20 * lm * A1 * A2 * B2 * w2 + 2 * mu * A1 * A1 * B1 + A1 * A1 * B1)
	       + 0.125 * (-2 * mu * A1 * A1 * A1 - A1 * A1 * A1 + 3 * lm * w2 * A2 * A1 * A1
	                  - 12 * lm * w2 * A2 * A2 * A1 + 9 * lm * w2 * A2 * A2 * A2)
	       + (-54 * mu * B1 * w2 - 18 * B1 * w2 - 27 * lm * B2 * w2 + 6 * mu * B1 + 3 * B1);
	/* Eq. (48): the psi equation (44) on cos(w tau) */
	F[2] = 0.375 * (A1 * A1 * B1 * w2 + 9 * A2 * A2 * B1 * w2 - 8 * A1 * A2 * B1 * w2 - 4 * A1 * A1 * B2 * w2
	                + 2 * A1 * A2 * B2 * w2 - A2 * A2 * B2)
	       + 0.375 * (w2 * A1 * A1 * A1 - 4 * w2 * A2 * A1 * A1 + 3 * w2 * A2 * A2 * A1 - A2 * A2 * A2)
	       + (-3 * A1 * w2 - 2 * la * A2 * w2 + 3 * A2);
	/* Eq. (50): the psi equation on cos(3 w tau) */
	F[3] = 0.75 * (9 * A1 * A1 * B1 * w2 + 9 * A2 * A2 * B1 * w2 - 20 * A1 * A2 * B1 * w2
	               + 2 * A1 * A2 * B2 * w2 - A2 * A2 * B2)
	       + 0.125 * (9 * w2 * A1 * A1 * A1 - 12 * w2 * A2 * A1 * A1 + 3 * w2 * A2 * A2 * A1 - A2 * A2 * A2)
	       + (-27 * B1 * w2 - 18 * la * B2 * w2 + 3 * B2);
	/* Eq. (46a) */
	F[4] = A1 + B1 - p->A1;
}

/* The exact Eqs. (6)-(7) sampled at theta_j = w tau_j over one period and
 * projected back onto cos((2k-1) theta): alternating frequency-time. */
static void hb_residual_aft(const hb_problem *p, const double *u, double *F)
{
	const double mu = p->r->mu, la = p->r->lambda;
	const size_t H = p->H;
	const double *a = u, *c = u + H, w = u[2 * H];
	for (size_t k = 0; k < 2 * H; k++)
		F[k] = 0.0;
	for (size_t j = 0; j < p->N; j++) {
		const double *ck = p->cosk + j * H, *sk = p->sink + j * H;
		double f = 0, df = 0, ddf = 0, s = 0, ds = 0, dds = 0;
		for (size_t k = 0; k < H; k++) {
			const double nw = (double)(2 * k + 1) * w;
			f += a[k] * ck[k];
			df -= nw * a[k] * sk[k];
			ddf -= nw * nw * a[k] * ck[k];
			s += c[k] * ck[k];
			ds -= nw * c[k] * sk[k];
			dds -= nw * nw * c[k] * ck[k];
		}
		const double cd = cos(f - s), sd = sin(f - s);
		/* Eq. (6) */
		const double R1 = (6 * mu + 2) * ddf + 3 * la * mu * (cd * dds + sd * ds * ds) + (6 * mu + 3) * sin(f);
		/* Eq. (7) */
		const double R2 = 3 * cd * ddf + 2 * la * dds - 3 * sd * df * df + 3 * sin(s);
		for (size_t k = 0; k < H; k++) {
			F[k] += R1 * ck[k];
			F[H + k] += R2 * ck[k];
		}
	}
	for (size_t k = 0; k < 2 * H; k++)
		F[k] *= 2.0 / (double)p->N;
	double sum = 0;
	for (size_t k = 0; k < H; k++)
		sum += a[k];
	F[2 * H] = sum - p->A1;
}

static void hb_residual(const hb_problem *p, const double *u, double *F)
{
	if (p->paper)
		hb_residual_paper(p, u, F);
	else
		hb_residual_aft(p, u, F);
}

/* dps_kinsol_fn: 1 where F is not finite (the line search backs off). */
static int hb_kinsol_residual(const double *u, double *F, void *ud)
{
	const hb_problem *p = ud;
	hb_residual(p, u, F);
	for (size_t i = 0; i <= 2 * p->H; i++)
		if (!isfinite(F[i]))
			return 1;
	return 0;
}

/* One KINSOL instance for the whole branch, omega > 0 (the spurious
 * low-frequency branches of the notes, Sect. 8). */
static dps_kinsol *hb_solver_new(hb_problem *p, double *constraints)
{
	const size_t n = 2 * p->H + 1;
	for (size_t i = 0; i < n; i++)
		constraints[i] = i + 1 < n ? 0.0 : 2.0;
	const dps_kinsol_opts o = {.fnorm_tol = HB_FNORM_TOL, .step_tol = HB_STEP_TOL,
	                           .max_setup_calls = HB_SETUP_CALLS, .max_iters = HB_MAX_ITERS,
	                           .constraints = constraints};
	return dps_kinsol_new(n, hb_kinsol_residual, p, &o);
}

/* Solve at p->A1 from the guess u (overwritten by the solution), with
 * work of 4 (2 H + 1) values.  NULL when the residual is small; otherwise
 * a phrase for the note (in buf, n bytes, when it names KINSOL's flag). */
static const char *hb_solve(dps_kinsol *k, hb_problem *p, double *u, double *work, char *buf,
                            size_t nbuf)
{
	const size_t n = 2 * p->H + 1;
	double *x = work, *us = work + n, *fs = work + 2 * n, *F = work + 3 * n;
	/* amplitudes and residuals scale with A1, omega does not */
	const double amp = fabs(p->A1);
	for (size_t i = 0; i < n; i++) {
		x[i] = u[i];
		us[i] = i + 1 < n ? 1.0 / amp : 1.0;
		fs[i] = 1.0 / amp;
	}
	const int flag = dps_kinsol_solve(k, x, us, fs);
	/* the line search also stalls when the guess is already within
	 * rounding of the root: the residual below decides */
	if (flag < 0 && !dps_kinsol_linesearch_stalled(flag)) {
		char name[32];
		snprintf(buf, nbuf, "KINSOL failed (%s)", dps_sun_flag_name(DPS_SUN_KINSOL, flag, name, sizeof name));
		return buf;
	}
	hb_residual(p, x, F);
	double worst = 0;
	for (size_t i = 0; i < n; i++)
		worst = fmax(worst, fabs(F[i]) / amp);
	if (!(worst <= HB_ACCEPT_TOL))
		return "KINSOL stalled with a large residual";
	for (size_t i = 0; i < n; i++)
		u[i] = x[i];
	return NULL;
}

/* The checks of a new point against the branch of mode k (ratio b_k) and
 * the previous point's omega (0 when none). */
static const char *hb_branch_check(const hb_problem *p, const double *u, double b, double omega_prev)
{
	const size_t H = p->H;
	double A2 = 0;
	for (size_t k = 0; k < H; k++)
		A2 += u[H + k];
	if (!(u[2 * H] > 0))
		return "omega is not positive";
	if (!(fabs(A2) < DPS_PI))
		return "|A2| reached pi";
	if (A2 * p->A1 * b <= 0)
		return "A2/A1 changed sign from the mode's b_k";
	if (omega_prev > 0 && fabs(u[2 * H] - omega_prev) > HB_OMEGA_JUMP * omega_prev)
		return "omega jumped (another branch)";
	return NULL;
}

static dps_table *hb_table_new(const hb_problem *p)
{
	const size_t H = p->H, ncols = 3 + 2 * H;
	static const char *const paper_names[] = {"A1", "A2", "omega", "Abar1", "Bbar1", "Abar2", "Bbar2"};
	if (p->paper)
		return dps_table_new(ncols, paper_names);
	char buf[2 * DPS_HB_MAX_HARMONICS][8];
	const char *names[3 + 2 * DPS_HB_MAX_HARMONICS] = {"A1", "A2", "omega"};
	for (size_t k = 0; k < H; k++) {
		snprintf(buf[k], sizeof buf[k], "a%zu", 2 * k + 1);
		snprintf(buf[H + k], sizeof buf[H + k], "c%zu", 2 * k + 1);
		names[3 + k] = buf[k];
		names[3 + H + k] = buf[H + k];
	}
	return dps_table_new(ncols, names);
}

/* Follow the branch of mode k along A1[0..n): every point continued from
 * the previous one, predicted by the secant of the last two. */
static dps_status hb_follow(dps_kinsol *s, hb_problem *p, int mode, const double *A1, size_t n,
                            dps_control *ctl, dps_table *t, double *mem)
{
	const size_t H = p->H, nu = 2 * H + 1;
	double *cur = mem, *prev = mem + nu, *trial = mem + 2 * nu, *row = mem + 3 * nu,
	       *work = mem + 4 * nu + 2;
	char buf[64];
	dps_linear lm;
	dps_linear_modes(p->r, &lm);
	const double b = lm.ratio[mode - 1];
	dps_levels lv;
	dps_levels_of(p->r, &lv);
	const double saddle = dps_levels_saddle(&lv);
	double a_cur = 0, a_prev = 0;
	int have_cur = 0, have_prev = 0;
	for (size_t i = 0; i < n; i++) {
		const double target = A1[i];
		if (have_cur && target * a_cur < 0)
			have_cur = have_prev = 0;   /* through A1 = 0 the branch restarts from the linear mode */
		if (!have_cur) {
			/* the linear mode (Eqs. 15-16), exact as A1 -> 0 */
			a_cur = copysign(fmin(HB_A1_START, fabs(target)), target);
			for (size_t k = 0; k < nu; k++)
				cur[k] = 0;
			cur[0] = a_cur;
			cur[H] = b * a_cur;
			cur[2 * H] = lm.omega[mode - 1];
			p->A1 = a_cur;
			const char *why = hb_solve(s, p, cur, work, buf, sizeof buf);
			if (!why)
				why = hb_branch_check(p, cur, b, 0.0);
			if (why) {
				dps_note_add(ctl, "NNM%d not found from the linear mode at A1 = %.6g: %s", mode,
				             a_cur, why);
				return DPS_EBRANCH;
			}
			have_cur = 1;
		}
		double h = HB_STEP_MAX;
		while (a_cur != target) {
			if (dps_interrupted(ctl))
				return DPS_EINTERRUPTED;
			const int last = fabs(target - a_cur) <= h;
			const double step = last ? target - a_cur : copysign(h, target - a_cur);
			const double a_new = last ? target : a_cur + step;
			for (size_t k = 0; k < nu; k++) {
				if (have_prev)
					trial[k] = cur[k] + (cur[k] - prev[k]) * step / (a_cur - a_prev);
				else
					trial[k] = k + 1 < nu ? cur[k] * a_new / a_cur : cur[k];
			}
			p->A1 = a_new;
			const char *why = hb_solve(s, p, trial, work, buf, sizeof buf);
			if (!why)
				why = hb_branch_check(p, trial, b, cur[2 * H]);
			if (why) {
				h *= 0.5;
				if (h < HB_STEP_MIN) {
					dps_note_add(ctl, "NNM%d ended near A1 = %.6g: %s", mode, a_cur, why);
					return DPS_EBRANCH;
				}
				continue;
			}
			for (size_t k = 0; k < nu; k++) {
				prev[k] = cur[k];
				cur[k] = trial[k];
			}
			a_prev = a_cur;
			a_cur = a_new;
			have_prev = 1;
			h = fmin(2.0 * h, HB_STEP_MAX);
		}
		double A2 = 0;
		for (size_t k = 0; k < H; k++)
			A2 += cur[H + k];
		/* past the lower separatrix the orbit leaves the well of the NNM
		 * families (nnm ends there too): no longer a normal mode */
		const double y[4] = {target, A2, 0, 0};
		if (dps_energy(p->r, y) > saddle) {
			dps_note_add(ctl, "NNM%d ends at the separatrix energy %s = %.6g of Eq. %d: E = %.6g at A1 = %.12g",
			             mode, lv.Es < lv.Esep ? "Es" : "Esep", saddle, lv.Es < lv.Esep ? 12 : 11,
			             dps_energy(p->r, y), target);
			return DPS_EBRANCH;
		}
		row[0] = target;
		row[1] = A2;
		row[2] = cur[2 * H];
		for (size_t k = 0; k < 2 * H; k++)
			row[3 + k] = cur[k];
		if (dps_table_add_row(t, row) != 0)
			return DPS_ENOMEM;
		if (ctl && ctl->progress)
			ctl->progress(ctl->ud, i + 1, n);
	}
	return DPS_OK;
}

dps_status dps_hb(const dps_rods *r, int mode, const double *A1, size_t n, int harmonics,
                  dps_control *ctl, dps_table **out)
{
	*out = NULL;
	dps_note_clear(ctl);
	dps_status st = dps_rods_check(r);
	if (st != DPS_OK)
		return st;
	if ((mode != 1 && mode != 2) || harmonics < 0 || harmonics > DPS_HB_MAX_HARMONICS)
		return DPS_EPARAM;
	for (size_t i = 0; i < n; i++)
		if (!isfinite(A1[i]) || A1[i] == 0)
			return DPS_EPARAM;
	hb_problem p = {.r = r, .paper = harmonics == 0, .H = harmonics == 0 ? 2 : (size_t)harmonics};
	/* enough samples that harmonics up to N/2 alias nowhere near those kept */
	p.N = 8 * 2 * p.H < 64 ? 64 : 8 * 2 * p.H;
	const size_t nu = 2 * p.H + 1;
	p.cosk = malloc(p.N * p.H * sizeof *p.cosk);
	p.sink = malloc(p.N * p.H * sizeof *p.sink);
	/* cur, prev, trial, a row (nu + 2), hb_solve's work (4 nu), the constraints */
	double *mem = malloc((9 * nu + 2) * sizeof *mem);
	dps_table *t = hb_table_new(&p);
	dps_kinsol *s = NULL;
	if (!p.cosk || !p.sink || !mem || !t) {
		st = DPS_ENOMEM;
		goto done;
	}
	for (size_t j = 0; j < p.N; j++)
		for (size_t k = 0; k < p.H; k++) {
			const double th = 2.0 * DPS_PI * (double)j / (double)p.N * (double)(2 * k + 1);
			p.cosk[j * p.H + k] = cos(th);
			p.sink[j * p.H + k] = sin(th);
		}
	s = hb_solver_new(&p, mem + 8 * nu + 2);
	st = s ? hb_follow(s, &p, mode, A1, n, ctl, t, mem) : DPS_ENOMEM;
done:
	dps_kinsol_free(s);
	free(p.cosk);
	free(p.sink);
	free(mem);
	if (st == DPS_OK || st == DPS_EBRANCH || st == DPS_EINTERRUPTED)
		*out = t;
	else
		dps_table_free(t);
	return st;
}

dps_status dps_hb_history(size_t H, const double *a, const double *c, double omega, double tend,
                          double dt, dps_table **out)
{
	*out = NULL;
	if (H == 0 || !isfinite(omega) || omega <= 0)
		return DPS_EPARAM;
	size_t m;
	dps_status st = approx_grid(tend, dt, 3, &m);
	if (st != DPS_OK)
		return st;
	static const char *const names[] = {"t", "phi", "psi"};
	dps_table *t = dps_table_new(3, names);
	if (!t)
		return DPS_ENOMEM;
	for (size_t i = 0; i < m; i++) {
		const double tau = (double)i * dt;
		double row[3] = {tau, 0.0, 0.0};
		for (size_t k = 0; k < H; k++) {
			const double ck = cos((double)(2 * k + 1) * omega * tau);
			row[1] += a[k] * ck;
			row[2] += c[k] * ck;
		}
		if (dps_table_add_row(t, row) != 0) {
			dps_table_free(t);
			return DPS_ENOMEM;
		}
	}
	*out = t;
	return DPS_OK;
}
