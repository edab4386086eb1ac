/* lp.c: Lindstedt-Poincare (Sect. 3.2.2) for any mu, lambda: the secular
 * coefficients of Eqs. (36)-(41) obtained numerically, the NNM condition
 * Omega1 = Omega2 at fixed A1 (Fig. 9) and the time history of Eq. (42). */
#include <float.h>
#include <math.h>

#include "core/approx_priv.h"

/* Exact for the degree-4 trigonometric polynomials projected below. */
#define LP_QUAD_POINTS 16

/* Eqs. (21)-(22) less their linear part (13)-(14): the cubic terms of
 * sin x ~ x - x^3/6, cos(phi-psi) ~ 1 - (phi-psi)^2/2, sin(phi-psi) ~ phi-psi. */
static void lp_cubic_terms(const dps_rods *r, const double q[2], const double dq[2],
                           const double ddq[2], double n[2])
{
	const double mu = r->mu, la = r->lambda;
	const double d = q[0] - q[1];
	n[0] = -1.5 * la * mu * d * d * ddq[1] + 3.0 * la * mu * dq[1] * dq[1] * d
	       - (6.0 * mu + 3.0) * q[0] * q[0] * q[0] / 6.0;
	n[1] = -1.5 * d * d * ddq[0] - 3.0 * dq[0] * dq[0] * d - 0.5 * q[1] * q[1] * q[1];
}

/* The cos(tau) coefficients (c1, c2) of the decoupled cubic terms at
 * X0 = A cos tau, Y0 = B cos tau (Eq. 35).  As the paper does (Eqs. 30-31),
 * derivatives of X carry Omega10 and those of Y carry Omega20, while both
 * oscillate on the same tau.  G = (M P)^-1 decouples the linear part:
 * G M P = I and G K P = diag(Omega10^2, Omega20^2). */
static void lp_secular_projection(const dps_rods *r, const double G[2][2], const double b[2],
                                  const double w0[2], double A, double B, double c[2])
{
	c[0] = c[1] = 0.0;
	for (int j = 0; j < LP_QUAD_POINTS; j++) {
		const double s = 2.0 * DPS_PI * j / LP_QUAD_POINTS;
		const double z[2] = {A * cos(s), B * cos(s)};
		const double dz[2] = {-w0[0] * A * sin(s), -w0[1] * B * sin(s)};
		const double ddz[2] = {-w0[0] * w0[0] * z[0], -w0[1] * w0[1] * z[1]};
		/* Eq. (23): phi = X + Y, psi = b1 X + b2 Y */
		const double q[2] = {z[0] + z[1], b[0] * z[0] + b[1] * z[1]};
		const double dq[2] = {dz[0] + dz[1], b[0] * dz[0] + b[1] * dz[1]};
		const double ddq[2] = {ddz[0] + ddz[1], b[0] * ddz[0] + b[1] * ddz[1]};
		double n[2];
		lp_cubic_terms(r, q, dq, ddq, n);
		for (int k = 0; k < 2; k++)
			c[k] += (G[k][0] * n[0] + G[k][1] * n[1]) * cos(s);
	}
	c[0] *= 2.0 / LP_QUAD_POINTS;
	c[1] *= 2.0 / LP_QUAD_POINTS;
}

dps_status dps_lp_coefficients(const dps_rods *r, dps_lp_coef *c)
{
	dps_status st = dps_rods_check(r);
	if (st != DPS_OK)
		return st;
	dps_linear lm;
	dps_linear_modes(r, &lm);
	const double mu = r->mu, la = r->lambda;
	for (int k = 0; k < 2; k++) {
		c->omega0[k] = lm.omega[k];
		c->b[k] = lm.ratio[k];
	}
	/* M of Eqs. (13)-(14) times P = [1 1; b1 b2], inverted */
	const double MP[2][2] = {
		{6.0 * mu + 2.0 + 3.0 * la * mu * c->b[0], 6.0 * mu + 2.0 + 3.0 * la * mu * c->b[1]},
		{3.0 + 2.0 * la * c->b[0], 3.0 + 2.0 * la * c->b[1]},
	};
	const double det = MP[0][0] * MP[1][1] - MP[0][1] * MP[1][0];
	const double G[2][2] = {{MP[1][1] / det, -MP[0][1] / det}, {-MP[1][0] / det, MP[0][0] / det}};
	/* The secular terms are cubic forms in (A, B): four samples fix them. */
	double p10[2], p01[2], p11[2], p1m[2];
	lp_secular_projection(r, G, c->b, c->omega0, 1.0, 0.0, p10);
	lp_secular_projection(r, G, c->b, c->omega0, 0.0, 1.0, p01);
	lp_secular_projection(r, G, c->b, c->omega0, 1.0, 1.0, p11);
	lp_secular_projection(r, G, c->b, c->omega0, 1.0, -1.0, p1m);
	double *w[2] = {c->w1, c->w2};
	for (int k = 0; k < 2; k++) {
		/* c = a0 A^3 + a1 A^2 B + a2 A B^2 + a3 B^3 */
		const double a0 = p10[k], a3 = p01[k];
		const double sum12 = p11[k] - a0 - a3;   /* a1 + a2 */
		const double dif21 = p1m[k] - a0 + a3;   /* a2 - a1 */
		const double a[4] = {a0, 0.5 * (sum12 - dif21), 0.5 * (sum12 + dif21), a3};
		/* Eq. (39): the cos tau term -2 Omega_k0 Omega_k1 (amplitude) + c = 0 */
		for (int i = 0; i < 4; i++)
			w[k][i] = a[i] / (2.0 * c->omega0[k]);
	}
	return DPS_OK;
}

static double lp_cubic(const double w[4], double A, double B)
{
	return ((w[0] * A + w[1] * B) * A + w[2] * B * B) * A + w[3] * B * B * B;
}

static double lp_cubic_dA(const double w[4], double A, double B)
{
	return (3.0 * w[0] * A + 2.0 * w[1] * B) * A + w[2] * B * B;
}

static double lp_cubic_dB(const double w[4], double A, double B)
{
	return (w[1] * A + 2.0 * w[2] * B) * A + 3.0 * w[3] * B * B;
}

void dps_lp_frequencies(const dps_lp_coef *c, double A, double B, double *Omega1, double *Omega2)
{
	/* Eqs. (29), (40), (41) */
	*Omega1 = c->omega0[0] + (A != 0 ? lp_cubic(c->w1, A, B) / A : 0.0);
	*Omega2 = c->omega0[1] + (B != 0 ? lp_cubic(c->w2, A, B) / B : 0.0);
}

/* A B (Omega1 - Omega2): the NNM condition free of the 1/A and 1/B of
 * Eqs. (40)-(41), a quartic along A + B = A1; and its gradient. */
static double lp_nnm_condition(const dps_lp_coef *c, double A, double B, double *dA, double *dB)
{
	const double dw = c->omega0[0] - c->omega0[1];
	const double q1 = lp_cubic(c->w1, A, B), q2 = lp_cubic(c->w2, A, B);
	*dA = B * dw + B * lp_cubic_dA(c->w1, A, B) - q2 - A * lp_cubic_dA(c->w2, A, B);
	*dB = A * dw + q1 + B * lp_cubic_dB(c->w1, A, B) - A * lp_cubic_dB(c->w2, A, B);
	return A * B * dw + B * q1 - A * q2;
}

/* Newton on s, the amplitude of the other normal coordinate (B for NNM1,
 * A for NNM2), from the guess in *s.  0 on convergence. */
static int lp_nnm_solve(const dps_lp_coef *c, int mode, double A1, double *s)
{
	double x = *s;
	for (int it = 0; it < 60; it++) {
		const double A = mode == 1 ? A1 - x : x, B = mode == 1 ? x : A1 - x;
		double dA, dB;
		const double F = lp_nnm_condition(c, A, B, &dA, &dB);
		const double dF = mode == 1 ? dB - dA : dA - dB;
		if (dF == 0 || !isfinite(F / dF))
			return -1;
		const double step = F / dF;
		x -= step;
		if (fabs(step) <= 4.0 * DBL_EPSILON * fabs(A1)) {
			*s = x;
			return 0;
		}
	}
	return -1;
}

dps_status dps_lp(const dps_rods *r, int mode, const double *A1, size_t n, dps_control *ctl,
                  dps_table **out)
{
	*out = NULL;
	dps_note_clear(ctl);
	dps_lp_coef c;
	dps_status st = dps_lp_coefficients(r, &c);
	if (st != DPS_OK)
		return st;
	if (mode != 1 && mode != 2)
		return DPS_EPARAM;
	for (size_t i = 0; i < n; i++)
		if (!isfinite(A1[i]) || A1[i] == 0)
			return DPS_EPARAM;
	static const char *const names[] = {"A1", "A2", "omega", "A", "B", "Omega1", "Omega2"};
	dps_table *t = dps_table_new(7, names);
	if (!t)
		return DPS_ENOMEM;
	const int k = mode - 1;
	/* Near the linear limit s grows like A1^3: the predictor of the continuation. */
	double s = 0.0, A1_prev = 0.0;
	for (size_t i = 0; i < n; i++) {
		if (dps_interrupted(ctl)) {
			st = DPS_EINTERRUPTED;
			break;
		}
		if (A1_prev != 0) {
			const double ratio = A1[i] / A1_prev;
			s *= ratio * ratio * ratio;
		}
		if (lp_nnm_solve(&c, mode, A1[i], &s) != 0) {
			dps_note_add(ctl, "NNM%d lost at A1 = %.6g: Newton on Omega1 = Omega2 did not converge",
			             mode, A1[i]);
			st = DPS_EBRANCH;
			break;
		}
		const double A = mode == 1 ? A1[i] - s : s, B = mode == 1 ? s : A1[i] - s;
		const double A2 = c.b[0] * A + c.b[1] * B;
		/* the branch of mode k: the other coordinate stays the smaller and
		 * A2/A1 keeps the sign of b_k */
		if (!(fabs(s) < 0.5 * fabs(A1[i])) || A2 * A1[i] * c.b[k] <= 0) {
			dps_note_add(ctl, "NNM%d lost at A1 = %.6g: the root has A = %.6g, B = %.6g, off the mode's branch",
			             mode, A1[i], A, B);
			st = DPS_EBRANCH;
			break;
		}
		double row[7] = {A1[i], A2, 0.0, A, B, 0.0, 0.0};
		dps_lp_frequencies(&c, A, B, &row[5], &row[6]);
		row[2] = row[5 + k];
		if (dps_table_add_row(t, row) != 0) {
			st = DPS_ENOMEM;
			break;
		}
		A1_prev = A1[i];
		if (ctl && ctl->progress)
			ctl->progress(ctl->ud, i + 1, n);
	}
	if (st == DPS_ENOMEM) {
		dps_table_free(t);
		return st;
	}
	*out = t;
	return st;
}

dps_status dps_lp_history(const dps_rods *r, double A1, double A2, double tend, double dt,
                          dps_table **out)
{
	*out = NULL;
	dps_lp_coef c;
	dps_status st = dps_lp_coefficients(r, &c);
	if (st != DPS_OK)
		return st;
	if (!isfinite(A1) || !isfinite(A2))
		return DPS_EPARAM;
	size_t m;
	if ((st = approx_grid(tend, dt, 5, &m)) != DPS_OK)
		return st;
	/* Eq. (23) at rest: A + B = A1, b1 A + b2 B = A2 */
	const double A = (A2 - c.b[1] * A1) / (c.b[0] - c.b[1]), B = A1 - A;
	double W1, W2;
	dps_lp_frequencies(&c, A, B, &W1, &W2);
	static const char *const names[] = {"t", "phi", "psi", "X", "Y"};
	dps_table *t = dps_table_new(5, names);
	if (!t)
		return DPS_ENOMEM;
	for (size_t i = 0; i < m; i++) {
		const double tau = (double)i * dt;
		/* Eq. (42) */
		const double X = A * cos(W1 * tau), Y = B * cos(W2 * tau);
		const double row[5] = {tau, X + Y, c.b[0] * X + c.b[1] * Y, X, Y};
		if (dps_table_add_row(t, row) != 0) {
			dps_table_free(t);
			return DPS_ENOMEM;
		}
	}
	*out = t;
	return DPS_OK;
}
