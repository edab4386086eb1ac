/* reference.h: an independent integration for the core's tests: classical
 * RK4 in long double at a small fixed step, on the Euler-Lagrange equations
 * written out here again, with events located inside a step by Newton on
 * the step length.  Slow and simple; shares nothing with src/core. */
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

/* event index: 0 phi - psi (any direction), 1 phi (any), 2 dphi (+ to -) */
static inline ld ref_g(int ev, const ld y[4])
{
	return ev == 0 ? y[0] - y[1] : ev == 1 ? y[0] : y[2];
}

static inline ld ref_gdot(ld mu, ld la, int ev, const ld y[4])
{
	ld d[4];
	ref_rhs(mu, la, y, d);
	return ev == 0 ? d[0] - d[1] : ev == 1 ? d[0] : d[2];
}

/* From y (at time *t), integrate until the next event ev (t > *t) or tmax.
 * Returns 1 with y, *t at the event, 0 if none. */
static inline int ref_until_event(ld mu, ld la, ld y[4], ld *t, int ev, ld h, ld tmax)
{
	ld g0 = ref_g(ev, y);
	while (*t < tmax) {
		ld yn[4];
		ref_step(mu, la, y, h, yn);
		ld g1 = ref_g(ev, yn);
		int crossed = ev == 2 ? (g0 > 0 && g1 <= 0) : (g0 != 0 && (g0 > 0) != (g1 > 0));
		if (crossed) {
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

#endif
