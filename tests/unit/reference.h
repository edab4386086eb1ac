/* reference.h: an independent integration for the core's tests: classical
 * RK4 in long double at a small fixed step, on the Euler-Lagrange equations
 * written out here again, with events located inside a step by Newton on
 * the step length, and the NNM condition at a quarter period solved by
 * Newton with a difference Jacobian.  Slow and simple; shares nothing with
 * src/core. */
#ifndef DPS_TEST_REFERENCE_H
#define DPS_TEST_REFERENCE_H

#include <math.h>

typedef long double ld;

/* Eqs. (6)-(7): M(q) q'' = F(q, q'), M = [[6mu+2, 3 la mu c], [3c, 2 la]]. */
static inline void ref_rhs(ld mu, ld la, const ld y[4], ld d[4])
{
	ld c = cosl(y[0] - y[1]), s = sinl(y[0] - y[1]);
	ld M11 = 6 * mu + 2, M12 = 3 * la * mu * c, M21 = 3 * c, M22 = 2 * la;
	ld F1 = -3 * la * mu * s * y[3] * y[3] - (6 * mu + 3) * sinl(y[0]);
	ld F2 = 3 * s * y[2] * y[2] - 3 * sinl(y[1]);
	ld det = M11 * M22 - M12 * M21;
	d[0] = y[2];
	d[1] = y[3];
	d[2] = (F1 * M22 - M12 * F2) / det;
	d[3] = (M11 * F2 - M21 * F1) / det;
}

static inline void ref_step(ld mu, ld la, const ld y[4], ld h, ld out[4])
{
	ld k1[4], k2[4], k3[4], k4[4], t[4];
	ref_rhs(mu, la, y, k1);
	for (int i = 0; i < 4; i++) t[i] = y[i] + h / 2 * k1[i];
	ref_rhs(mu, la, t, k2);
	for (int i = 0; i < 4; i++) t[i] = y[i] + h / 2 * k2[i];
	ref_rhs(mu, la, t, k3);
	for (int i = 0; i < 4; i++) t[i] = y[i] + h * k3[i];
	ref_rhs(mu, la, t, k4);
	for (int i = 0; i < 4; i++) out[i] = y[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

/* event index: 0 phi - psi (any direction), 1 phi (any), 2 dphi (+ to -),
 * or REF_SECTION(var, dir): state component var (0-3) crossing zero with
 * sign dir (-1 from + to -, 1 from - to +, 0 either way). */
#define REF_SECTION(var, dir) (10 + 3 * (var) + (dir) + 1)
static inline int ref_var(int ev)
{
	return ev >= 10 ? (ev - 10) / 3 : ev == 1 ? 0 : 2;
}

static inline int ref_dir(int ev)
{
	return ev >= 10 ? (ev - 10) % 3 - 1 : ev == 2 ? -1 : 0;
}

static inline ld ref_g(int ev, const ld y[4])
{
	return ev == 0 ? y[0] - y[1] : y[ref_var(ev)];
}

static inline ld ref_gdot(ld mu, ld la, int ev, const ld y[4])
{
	ld d[4];
	ref_rhs(mu, la, y, d);
	return ev == 0 ? d[0] - d[1] : d[ref_var(ev)];
}

static inline int ref_crossed(int ev, ld g0, ld g1)
{
	const int dir = ev == 0 ? 0 : ref_dir(ev);
	if (dir < 0)
		return g0 > 0 && g1 <= 0;
	if (dir > 0)
		return g0 < 0 && g1 >= 0;
	return g0 != 0 && (g0 > 0) != (g1 > 0);
}

/* From y (at time *t), integrate until the next event ev (t > *t) or tmax.
 * Returns 1 with y, *t at the event, 0 if none. */
static inline int ref_until_event(ld mu, ld la, ld y[4], ld *t, int ev, ld h, ld tmax)
{
	ld g0 = ref_g(ev, y);
	/* starting on an event (the last one, or dphi = 0 at rest): not again */
	if (fabsl(g0) < 1e-12L)
		g0 = 0;
	while (*t < tmax) {
		ld yn[4];
		ref_step(mu, la, y, h, yn);
		ld g1 = ref_g(ev, yn);
		if (ref_crossed(ev, g0, g1)) {
			/* Newton on theta in (0, h]: g(RK4 step of theta from y) = 0 */
			ld th = h * g0 / (g0 - g1), ys[4];
			for (int it = 0; it < 30; it++) {
				ref_step(mu, la, y, th, ys);
				ld dth = ref_g(ev, ys) / ref_gdot(mu, la, ev, ys);
				th -= dth;
				if (fabsl(dth) < 1e-19L)
					break;
			}
			ref_step(mu, la, y, th, ys);
			for (int i = 0; i < 4; i++) y[i] = ys[i];
			*t += th;
			return 1;
		}
		for (int i = 0; i < 4; i++) y[i] = yn[i];
		*t += h;
		g0 = g1;
	}
	return 0;
}

/* The reference's shooting function: from (A1, A2) at rest, psi at the
 * first phi = 0 crossing (the NNM's quarter period), and its time. */
static inline ld ref_f(ld mu, ld la, ld A1, ld A2, ld h, ld *tau)
{
	ld y[4] = {A1, A2, 0, 0}, t = 0;
	if (!ref_until_event(mu, la, y, &t, 1, h, 100)) {
		*tau = NAN;
		return NAN;
	}
	*tau = t;
	return y[1];
}

/* Secant on ref_f from x0, x1 to |dA2| < 1e-16; *tau at the root. */
static inline ld ref_nnm(ld mu, ld la, ld A1, ld x0, ld x1, ld h, ld *tau)
{
	ld f0 = ref_f(mu, la, A1, x0, h, tau), f1 = ref_f(mu, la, A1, x1, h, tau);
	for (int it = 0; it < 40 && f1 != f0; it++) {
		ld x2 = x1 - f1 * (x1 - x0) / (f1 - f0);
		x0 = x1; f0 = f1;
		x1 = x2; f1 = ref_f(mu, la, A1, x1, h, tau);
		if (fabsl(x1 - x0) < 1e-16L)
			break;
	}
	return x1;
}

/* Eqs. (15)-(16) in closed form: omega_k and b_k = A2/A1 of mode k. */
static inline void ref_linear(ld mu, ld la, int mode, ld *omega, ld *b)
{
	const ld sg = mode == 1 ? -1 : 1;
	const ld root = sqrtl((1 + 3 * mu) * (1 + 3 * mu) + (la + 2 * la * mu) * (la + 2 * la * mu)
	                      + la * (-2 - mu + 6 * mu * mu));
	*omega = sqrtl(3.0L) * sqrtl((1 + la + 3 * mu + 2 * la * mu + sg * root) / (la * (4 + 3 * mu)));
	*b = (-1 + la - 3 * mu + 2 * la * mu - sg * root) / (3 * la * mu);
}

/* E of Eqs. (1)-(2), non-dimensional (E = (T + V)/(m1 g l1)). */
static inline ld ref_energy(ld mu, ld la, const ld y[4])
{
	const ld T = (1.0L / 3 + mu) * y[2] * y[2] / 2 + mu * la * la * y[3] * y[3] / 6
	             + mu * la * y[2] * y[3] * cosl(y[0] - y[1]) / 2;
	return T - (la * mu * cosl(y[1]) + (2 * mu + 1) * cosl(y[0])) / 2;
}

/* From rest at (A1, A2), n RK4 steps of tq/n: (phi, psi) at tq into G, and
 * phi, psi after each step into s[0][0..n], s[1][0..n] when s is not NULL. */
static inline void ref_quarter(ld mu, ld la, ld A1, ld A2, ld tq, int n, ld G[2], ld (*s)[2])
{
	ld y[4] = {A1, A2, 0, 0};
	if (s)
		s[0][0] = A1, s[0][1] = A2;
	for (int i = 1; i <= n; i++) {
		ld yn[4];
		ref_step(mu, la, y, tq / n, yn);
		for (int j = 0; j < 4; j++)
			y[j] = yn[j];
		if (s)
			s[i][0] = y[0], s[i][1] = y[1];
	}
	G[0] = y[0];
	G[1] = y[1];
}

/* The NNM through (A1, A2) with one of them held (fix = 0: A1, 1: A2) as
 * the quarter-period condition (phi, psi)(tq) = 0 in the unknowns (the
 * other amplitude, tq): Newton with a difference Jacobian from the values
 * given, to 1e-15 relative.  1 when it converged. */
static inline int ref_nnm_quarter_fix(ld mu, ld la, ld *A1, ld *A2, int fix, ld *tq, int n)
{
	ld *u = fix ? A1 : A2;
	for (int it = 0; it < 30; it++) {
		ld G[2], Ga[2], Gt[2];
		const ld ha = 1e-8L * fabsl(*u), ht = 1e-8L * *tq;
		ref_quarter(mu, la, *A1, *A2, *tq, n, G, NULL);
		*u += ha;
		ref_quarter(mu, la, *A1, *A2, *tq, n, Ga, NULL);
		*u -= ha;
		ref_quarter(mu, la, *A1, *A2, *tq + ht, n, Gt, NULL);
		const ld j00 = (Ga[0] - G[0]) / ha, j01 = (Gt[0] - G[0]) / ht;
		const ld j10 = (Ga[1] - G[1]) / ha, j11 = (Gt[1] - G[1]) / ht;
		const ld det = j00 * j11 - j01 * j10;
		if (!(fabsl(det) > 0))
			return 0;
		const ld da = -(j11 * G[0] - j01 * G[1]) / det, dt = -(j00 * G[1] - j10 * G[0]) / det;
		*u += da;
		*tq += dt;
		if (!isfinite((double)*u) || !isfinite((double)*tq) || *tq <= 0)
			return 0;
		if (fabsl(da) <= 1e-15L * fabsl(*u) && fabsl(dt) <= 1e-15L * *tq)
			return 1;
	}
	return 0;
}

/* The NNM at A1: A2 and tq from the values given (ref_nnm_quarter_fix). */
static inline int ref_nnm_quarter(ld mu, ld la, ld A1, ld *A2, ld *tq, int n)
{
	return ref_nnm_quarter_fix(mu, la, &A1, A2, 0, tq, n);
}

/* The fraction of the mean square of coordinate c (0 phi, 1 psi) in the
 * odd harmonic k of the NNM from rest at (A1, A2) with quarter period tq,
 * from n RK4 steps of the first quarter (the orbit is symmetric about
 * T/4: a_k = (8/T) int_0^T/4 q cos(k w t) dt and the mean square is
 * (4/T) int_0^T/4 q^2 dt, both by the trapezoid rule). */
#define REF_HARMONIC_MAXN 4096
static inline ld ref_harmonic_fraction(ld mu, ld la, ld A1, ld A2, ld tq, int n, int c, int k)
{
	static ld s[REF_HARMONIC_MAXN + 1][2];
	ld G[2], a = 0, m = 0;
	if (n > REF_HARMONIC_MAXN)
		n = REF_HARMONIC_MAXN;
	ref_quarter(mu, la, A1, A2, tq, n, G, s);
	for (int i = 0; i <= n; i++) {
		const ld w = i == 0 || i == n ? 0.5L : 1.0L;
		a += w * s[i][c] * cosl(0.5L * 3.14159265358979323846264338L * k * i / n);
		m += w * s[i][c] * s[i][c];
	}
	a *= 2.0L / n;
	m /= n;
	return a * a / 2 / m;
}

#endif
