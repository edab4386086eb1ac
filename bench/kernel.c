/* kernel.c: the minimal kernel of kernel.h.  One DOP853 step for exactly 4
 * states with the right-hand side of Eqs. (6)-(7) inlined into the stage
 * loop (dps_model_terms_of of model.h, the one statement of the equations),
 * Hairer's step-size control, his dense output, and events found on it by
 * the Illinois method.  The method's constants are dps's (dop853_coef.h):
 * the equations and the method are the same, the machinery around them
 * (tangent system, scaled tolerances per coordinate, checks, tables,
 * controls) is what the kernel leaves out. */
#include <float.h>
#include <math.h>

#include "core/dop853_coef.h"
#include "core/model.h"
#include "kernel.h"

typedef struct {
	dps_rods r;
	double rtol, atol[4];
	double t, h, y[4], f[4];
	double told, hold, yold[4], k[9][4];  /* the last step: stages 1, 6..12, f(y1) */
	double cont[8][4];
	int have_cont;
	long nfev;
} kern;

static inline __attribute__((always_inline)) void krhs(kern *k, const double y[4], double f[4])
{
	dps_model_terms m;
	dps_model_terms_of(&k->r, y, &m);
	f[0] = y[2];
	f[1] = y[3];
	f[2] = m.a1;
	f[3] = m.a2;
	k->nfev++;
}

/* Start at t = 0 from y0, the first step by Hairer's HINIT. */
static void kstart(kern *k, const double y0[4])
{
	double dnf = 0, dny = 0, der2 = 0, y1[4], f1[4];
	k->t = 0;
	k->have_cont = 0;
	for (int i = 0; i < 4; i++)
		k->y[i] = y0[i];
	krhs(k, k->y, k->f);
	for (int i = 0; i < 4; i++) {
		const double sk = k->atol[i] + k->rtol * fabs(k->y[i]);
		dnf += (k->f[i] / sk) * (k->f[i] / sk);
		dny += (k->y[i] / sk) * (k->y[i] / sk);
	}
	const double h = dnf <= 1e-10 || dny <= 1e-10 ? 1e-6 : 0.01 * sqrt(dny / dnf);
	for (int i = 0; i < 4; i++)
		y1[i] = k->y[i] + h * k->f[i];
	krhs(k, y1, f1);
	for (int i = 0; i < 4; i++) {
		const double sk = k->atol[i] + k->rtol * fabs(k->y[i]);
		der2 += ((f1[i] - k->f[i]) / sk) * ((f1[i] - k->f[i]) / sk);
	}
	const double d12 = fmax(sqrt(der2) / h, sqrt(dnf));
	k->h = fmin(100 * h, d12 <= 1e-15 ? fmax(1e-6, h * 1e-3) : pow(0.01 / d12, 0.125));
}

#define KCOMB(out, ...)                                  \
	do {                                                \
		for (int i_ = 0; i_ < 4; i_++)                  \
			out[i_] = y[i_] + h * (__VA_ARGS__);        \
	} while (0)

/* One accepted step (rejected ones retried inside); -1 if h collapses. */
static int kstep(kern *k)
{
	const double *y = k->y, *k1 = k->f;
	double k2[4], k3[4], k4[4], k5[4], k6[4], k7[4], k8[4], k9[4], k10[4], k11[4], k12[4];
	double ys[4], y1[4], f1[4];
	for (int rejected = 0;;) {
		const double h = k->h;
		if (!(h > 16 * DBL_EPSILON * fabs(k->t)))
			return -1;
		KCOMB(ys, a21 * k1[i_]);
		krhs(k, ys, k2);
		KCOMB(ys, a31 * k1[i_] + a32 * k2[i_]);
		krhs(k, ys, k3);
		KCOMB(ys, a41 * k1[i_] + a43 * k3[i_]);
		krhs(k, ys, k4);
		KCOMB(ys, a51 * k1[i_] + a53 * k3[i_] + a54 * k4[i_]);
		krhs(k, ys, k5);
		KCOMB(ys, a61 * k1[i_] + a64 * k4[i_] + a65 * k5[i_]);
		krhs(k, ys, k6);
		KCOMB(ys, a71 * k1[i_] + a74 * k4[i_] + a75 * k5[i_] + a76 * k6[i_]);
		krhs(k, ys, k7);
		KCOMB(ys, a81 * k1[i_] + a84 * k4[i_] + a85 * k5[i_] + a86 * k6[i_] + a87 * k7[i_]);
		krhs(k, ys, k8);
		KCOMB(ys, a91 * k1[i_] + a94 * k4[i_] + a95 * k5[i_] + a96 * k6[i_] + a97 * k7[i_]
		              + a98 * k8[i_]);
		krhs(k, ys, k9);
		KCOMB(ys, a101 * k1[i_] + a104 * k4[i_] + a105 * k5[i_] + a106 * k6[i_] + a107 * k7[i_]
		              + a108 * k8[i_] + a109 * k9[i_]);
		krhs(k, ys, k10);
		KCOMB(ys, a111 * k1[i_] + a114 * k4[i_] + a115 * k5[i_] + a116 * k6[i_] + a117 * k7[i_]
		              + a118 * k8[i_] + a119 * k9[i_] + a1110 * k10[i_]);
		krhs(k, ys, k11);
		KCOMB(ys, a121 * k1[i_] + a124 * k4[i_] + a125 * k5[i_] + a126 * k6[i_] + a127 * k7[i_]
		              + a128 * k8[i_] + a129 * k9[i_] + a1210 * k10[i_] + a1211 * k11[i_]);
		krhs(k, ys, k12);
		KCOMB(y1, b1 * k1[i_] + b6 * k6[i_] + b7 * k7[i_] + b8 * k8[i_] + b9 * k9[i_]
		              + b10 * k10[i_] + b11 * k11[i_] + b12 * k12[i_]);
		krhs(k, y1, f1);
		double err = 0, err2 = 0;
		for (int i = 0; i < 4; i++) {
			const double sk = k->atol[i] + k->rtol * fmax(fabs(y[i]), fabs(y1[i]));
			const double e3 = b1 * k1[i] + b6 * k6[i] + b7 * k7[i] + b8 * k8[i] + b9 * k9[i]
			                  + b10 * k10[i] + b11 * k11[i] + b12 * k12[i] - bhh1 * k1[i]
			                  - bhh2 * k9[i] - bhh3 * k12[i];
			const double e5 = er1 * k1[i] + er6 * k6[i] + er7 * k7[i] + er8 * k8[i] + er9 * k9[i]
			                  + er10 * k10[i] + er11 * k11[i] + er12 * k12[i];
			err2 += (e3 / sk) * (e3 / sk);
			err += (e5 / sk) * (e5 / sk);
		}
		double deno = err + 0.01 * err2;
		err = h * err * sqrt(1.0 / (4.0 * (deno > 0 ? deno : 1)));
		const double fac11 = sqrt(sqrt(sqrt(err)));
		if (!(err <= 1.0)) {
			k->h = isfinite(err) ? h / fmin(1.0 / 0.333, fac11 / 0.9) : 0.25 * h;
			rejected = 1;
			continue;
		}
		double hnew = h / fmax(1.0 / 6.0, fmin(1.0 / 0.333, fac11 / 0.9));
		k->h = rejected ? fmin(hnew, h) : hnew;
		k->told = k->t;
		k->hold = h;
		k->t += h;
		for (int i = 0; i < 4; i++) {
			k->yold[i] = y[i];
			k->k[0][i] = k1[i], k->k[1][i] = k6[i], k->k[2][i] = k7[i], k->k[3][i] = k8[i];
			k->k[4][i] = k9[i], k->k[5][i] = k10[i], k->k[6][i] = k11[i], k->k[7][i] = k12[i];
			k->k[8][i] = f1[i];
			k->y[i] = y1[i];
			k->f[i] = f1[i];
		}
		k->have_cont = 0;
		return 0;
	}
}

/* Hairer's CONTD8 for the last step (3 more stages). */
static void kdense_prepare(kern *k)
{
	const double h = k->hold, *y = k->yold;
	const double *k1 = k->k[0], *k6 = k->k[1], *k7 = k->k[2], *k8 = k->k[3], *k9 = k->k[4],
	             *k10 = k->k[5], *k11 = k->k[6], *k12 = k->k[7], *k13 = k->k[8];
	double ys[4], k14[4], k15[4], k16[4];
	KCOMB(ys, a141 * k1[i_] + a147 * k7[i_] + a148 * k8[i_] + a149 * k9[i_] + a1410 * k10[i_]
	              + a1411 * k11[i_] + a1412 * k12[i_] + a1413 * k13[i_]);
	krhs(k, ys, k14);
	KCOMB(ys, a151 * k1[i_] + a156 * k6[i_] + a157 * k7[i_] + a158 * k8[i_] + a1511 * k11[i_]
	              + a1512 * k12[i_] + a1513 * k13[i_] + a1514 * k14[i_]);
	krhs(k, ys, k15);
	KCOMB(ys, a161 * k1[i_] + a166 * k6[i_] + a167 * k7[i_] + a168 * k8[i_] + a169 * k9[i_]
	              + a1613 * k13[i_] + a1614 * k14[i_] + a1615 * k15[i_]);
	krhs(k, ys, k16);
	for (int i = 0; i < 4; i++) {
		const double kk[12] = {k1[i], k6[i], k7[i], k8[i], k9[i], k10[i],
		                       k11[i], k12[i], k13[i], k14[i], k15[i], k16[i]};
		const double ydiff = k->y[i] - y[i], bspl = h * k1[i] - ydiff;
		k->cont[0][i] = y[i];
		k->cont[1][i] = ydiff;
		k->cont[2][i] = bspl;
		k->cont[3][i] = ydiff - h * k13[i] - bspl;
		for (int r = 0; r < 4; r++) {
			double s = 0;
			for (int j = 0; j < 12; j++)
				s += dd[r][j] * kk[j];
			k->cont[4 + r][i] = h * s;
		}
	}
	k->have_cont = 1;
}

static double kdense(kern *k, int i, double th)
{
	if (!k->have_cont)
		kdense_prepare(k);
	const double th1 = 1.0 - th, (*c)[4] = (const double (*)[4])k->cont;
	const double conpar = c[4][i] + th * (c[5][i] + th1 * (c[6][i] + th * c[7][i]));
	return c[0][i] + th * (c[1][i] + th1 * (c[2][i] + th * (c[3][i] + th1 * conpar)));
}

/* The theta in [0, 1] of the last step where state i is 0 (g0 at 0 and g1
 * at 1 of opposite signs): Illinois to a few rounding units; the state
 * there into y. */
static double kroot(kern *k, int i, double g0, double g1, double y[4])
{
	double a = 0, b = 1, ga = g0, gb = g1;
	int side = 0;
	for (int it = 0; it < 100 && b - a > 4 * DBL_EPSILON; it++) {
		const double c = (a * gb - b * ga) / (gb - ga);
		const double gc = kdense(k, i, c);
		if (gc == 0) {
			a = b = c;
			break;
		}
		if ((gc > 0) == (ga > 0)) {
			a = c, ga = gc;
			if (side == -1)
				gb *= 0.5;
			side = -1;
		} else {
			b = c, gb = gc;
			if (side == 1)
				ga *= 0.5;
			side = 1;
		}
	}
	const double th = fabs(ga) < fabs(gb) ? a : b;
	for (int j = 0; j < 4; j++)
		y[j] = kdense(k, j, th);
	return th;
}

/* psi where phi first reaches 0 from rest at (A1, A2), A1 > 0. */
static int kshot(kern *k, double A1, double A2, double *psi)
{
	const double y0[4] = {A1, A2, 0, 0}, big = fmax(A1, fabs(A2));
	const double s[2] = {fmax(A1, 1e-3 * big), fmax(fabs(A2), 1e-3 * big)};
	for (int i = 0; i < 4; i++)
		k->atol[i] = k->rtol * s[i % 2];
	kstart(k, y0);
	for (int steps = 0; steps < 100000; steps++) {
		const double g0 = k->y[0];
		if (kstep(k))
			return -1;
		if (k->y[0] <= 0) {
			double y[4];
			kroot(k, 0, g0, k->y[0], y);
			*psi = y[1];
			return 0;
		}
	}
	return -1;
}

long kernel_nnm(double mu, double la, double b, const double *A1, int n, double rtol, double *A2)
{
	kern k = {.r = {mu, la}, .rtol = rtol};
	double slope = NAN;
	for (int p = 0; p < n; p++) {
		/* the prediction: the linear mode, then lines and parabolas
		 * through the points before (in A1) */
		double x0;
		if (p == 0)
			x0 = b * A1[0];
		else if (p == 1)
			x0 = A2[0] * A1[1] / A1[0];
		else if (p == 2)
			x0 = A2[1] + (A2[1] - A2[0]) * (A1[2] - A1[1]) / (A1[1] - A1[0]);
		else {
			const double *a = A1 + p - 3, *v = A2 + p - 3, x = A1[p];
			x0 = v[0] * (x - a[1]) * (x - a[2]) / ((a[0] - a[1]) * (a[0] - a[2]))
			     + v[1] * (x - a[0]) * (x - a[2]) / ((a[1] - a[0]) * (a[1] - a[2]))
			     + v[2] * (x - a[0]) * (x - a[1]) / ((a[2] - a[0]) * (a[2] - a[1]));
		}
		double f0, f1, x1;
		if (kshot(&k, A1[p], x0, &f0))
			return -1;
		/* the second shot from the last point's slope df/dA2 (Newton's
		 * step with it), or a small difference at the first point */
		x1 = isfinite(slope) ? x0 - f0 / slope : x0 * (1 + 1e-6);
		int it = 0;
		for (;; it++) {
			if (it == 30 || kshot(&k, A1[p], x1, &f1))
				return -1;
			if (f1 == f0)
				break;
			slope = (f1 - f0) / (x1 - x0);
			const double x2 = x1 - f1 / slope;
			x0 = x1, f0 = f1;
			x1 = x2;
			if (fabs(x1 - x0) <= 1e-9 * fabs(x1))
				break;
		}
		A2[p] = x1;
	}
	return k.nfev;
}

long kernel_poincare(double mu, double la, double phi0, double psi0, int ncross, double rtol,
                     double tmax, double (*out)[5])
{
	kern k = {.r = {mu, la}, .rtol = rtol, .atol = {rtol, rtol, rtol, rtol}};
	const double y0[4] = {phi0, psi0, 0, 0};
	kstart(&k, y0);
	for (int c = 0; c < ncross;) {
		const double g0 = k.y[2];
		if (k.t >= tmax || kstep(&k))
			return -1;
		if (g0 > 0 && k.y[2] <= 0) {
			double y[4];
			const double th = kroot(&k, 2, g0, k.y[2], y);
			out[c][0] = k.told + th * k.hold;
			for (int i = 0; i < 4; i++)
				out[c][1 + i] = y[i];
			c++;
		}
	}
	return k.nfev;
}
