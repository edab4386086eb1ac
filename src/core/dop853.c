/* dop853.c: DOP853 of Hairer, Norsett and Wanner ("Solving Ordinary
 * Differential Equations I", 2nd ed., Sec. II.10), its step-size control
 * and its dense output, written for the 4 states of Eqs. (6)-(7) and the
 * systems that extend them (the variational equations beside the orbit).
 * For so small a system SUNDIALS' generic vector operations cost more than
 * the RHS itself (design/SUNDIALS-6.4-NOTES.md, section 6); here each stage
 * is a few fused loops over 4 doubles (the step is compiled apart for 4). */
#include <float.h>
#include <math.h>

#include "core/dop853.h"
#include "core/dop853_coef.h"
#include "core/model.h"

/* Step-size control (Hairer's defaults): safety factor, the bounds of
 * h_new/h, and the rejections in a row after which the step is given up. */
#define SAFE 0.9
#define FAC_MIN 0.333
#define FAC_MAX 6.0
#define MAX_REJECTS 100

/* f(y), counted.  The orbit's Eqs. (6)-(7) are inlined into the stages
 * (model.h's terms, the very operations of dps_rhs, so the results are
 * the same bits): called through model.c they cost a call and the spill
 * of the stage's registers each time (W1's 4-state runs: bench/). */
static inline __attribute__((always_inline)) void rhs(dop853 *d, const double *y, double *f,
                                                      size_t n)
{
	d->nfev++;
	if (n == DPS_NSTATE) {
		dps_model_terms m;
		dps_model_terms_of(&d->rods, y, &m);
		f[DPS_PHI] = y[DPS_DPHI];
		f[DPS_PSI] = y[DPS_DPSI];
		f[DPS_DPHI] = m.a1;
		f[DPS_DPSI] = m.a2;
	} else
		d->sys(&d->rods, n, y, f);
}

static int finite_n(const double *v, size_t n)
{
	for (size_t i = 0; i < n; i++)
		if (!isfinite(v[i]))
			return 0;
	return 1;
}

int dop853_init(dop853 *d, const dps_rods *r, double rtol, double atol, size_t dim,
                dop853_rhs sys)
{
	if (dim < DPS_NSTATE || dim > DOP853_MAXDIM || (dim > DPS_NSTATE && !sys))
		return -1;
	*d = (dop853){.rods = *r, .rtol = rtol, .dim = dim, .sys = sys};
	for (int i = 0; i < DPS_NSTATE; i++)
		d->atol[i] = atol;
	return 0;
}

/* The energy (1)-(2) is a first integral of Eqs. (6)-(7), but DOP853 is
 * not symplectic: its local errors drift E by about 1e-13 per unit time at
 * rtol = 1e-13 (measured: 9.6e-10 over tau = 1e4 near E = 1.9), a drift of
 * the truncation error, not of rounding (compensated summation of the
 * step gave 8.9e-10).  The orthogonal projection back onto E = E0 (Hairer,
 * Lubich and Wanner, Geometric Numerical Integration, Sec. IV.4) keeps the
 * order and here the orbit no less accurate (tests/unit/simulate_test.c). */
static void project_energy(const dop853 *d, double y[4])
{
	double g[4], gg = 0;
	const double e = dps_energy(&d->rods, y) - d->E0;
	dps_energy_gradient(&d->rods, y, g);
	for (int i = 0; i < 4; i++)
		gg += g[i] * g[i];
	if (!(gg > 0) || !isfinite(e))
		return;   /* at an equilibrium E is stationary: nothing to correct */
	for (int i = 0; i < 4; i++)
		y[i] -= e / gg * g[i];
}

int dop853_start(dop853 *d, const double *y0)
{
	const size_t n = d->dim;
	d->t = d->told = 0;
	d->hold = 0;
	d->have_cont = 0;
	d->facold = 1e-4;
	d->rejected = 0;
	for (size_t i = 0; i < n; i++)
		d->y[i] = d->yold[i] = y0[i];
	d->E0 = dps_energy(&d->rods, y0);
	rhs(d, d->y, d->f, n);
	if (!finite_n(d->f, n))
		return -1;
	/* Hairer's HINIT: a step with h^8 |y''| ~ 0.01 in the error weights,
	 * at most 100 times the explicit Euler guess */
	double dnf = 0, dny = 0, y1[DOP853_MAXDIM], f1[DOP853_MAXDIM];
	for (int i = 0; i < DPS_NSTATE; i++) {
		double sk = d->atol[i] + d->rtol * fabs(d->y[i]);
		dnf += (d->f[i] / sk) * (d->f[i] / sk);
		dny += (d->y[i] / sk) * (d->y[i] / sk);
	}
	double h = dnf <= 1e-10 || dny <= 1e-10 ? 1e-6 : 0.01 * sqrt(dny / dnf);
	for (size_t i = 0; i < n; i++)
		y1[i] = d->y[i] + h * d->f[i];
	rhs(d, y1, f1, n);
	if (!finite_n(f1, n)) {
		d->h = h;
		return 0;
	}
	double der2 = 0;
	for (int i = 0; i < DPS_NSTATE; i++) {
		double sk = d->atol[i] + d->rtol * fabs(d->y[i]);
		der2 += ((f1[i] - d->f[i]) / sk) * ((f1[i] - d->f[i]) / sk);
	}
	der2 = sqrt(der2) / h;
	double der12 = fmax(der2, sqrt(dnf));
	double h1 = der12 <= 1e-15 ? fmax(1e-6, h * 1e-3) : pow(0.01 / der12, 1.0 / 8.0);
	d->h = fmin(100 * h, h1);
	return 0;
}

/* y + h (sum of w_j k_j) for the stages listed, over the n states. */
#define COMB(out, ...)                                                                 \
	do {                                                                            \
		for (size_t i_ = 0; i_ < n; i_++)                                           \
			out[i_] = y[i_] + h * (__VA_ARGS__);                                    \
	} while (0)

/* One step over n = d->dim states; inlined twice by dop853_step, once with
 * n = 4 known to the compiler (the loops unrolled) and once for a system.
 * Only the first DPS_NSTATE states (the orbit) enter the error estimate:
 * the deviation vectors of a system ride along with the orbit's steps, so
 * the orbit is integrated exactly as it is alone. */
static inline __attribute__((always_inline)) int step_n(dop853 *d, double tend, const size_t n)
{
	const double *y = d->y, *k1 = d->f;
	double k2[DOP853_MAXDIM], k3[DOP853_MAXDIM], k4[DOP853_MAXDIM], k5[DOP853_MAXDIM];
	double k6[DOP853_MAXDIM], k7[DOP853_MAXDIM], k8[DOP853_MAXDIM], k9[DOP853_MAXDIM];
	double k10[DOP853_MAXDIM], k11[DOP853_MAXDIM], k12[DOP853_MAXDIM];
	double ys[DOP853_MAXDIM], y1[DOP853_MAXDIM], f1[DOP853_MAXDIM];
	for (int rejects = 0; rejects < MAX_REJECTS; rejects++) {
		double h = d->h;
		int last = 0;
		if (d->t + 1.01 * h >= tend) {
			h = tend - d->t;  /* the stop time, reached exactly */
			last = 1;
		}
		if (!(h > 16 * DBL_EPSILON * fabs(d->t)))
			return -1;
		COMB(ys, a21 * k1[i_]);
		rhs(d, ys, k2, n);
		COMB(ys, a31 * k1[i_] + a32 * k2[i_]);
		rhs(d, ys, k3, n);
		COMB(ys, a41 * k1[i_] + a43 * k3[i_]);
		rhs(d, ys, k4, n);
		COMB(ys, a51 * k1[i_] + a53 * k3[i_] + a54 * k4[i_]);
		rhs(d, ys, k5, n);
		COMB(ys, a61 * k1[i_] + a64 * k4[i_] + a65 * k5[i_]);
		rhs(d, ys, k6, n);
		COMB(ys, a71 * k1[i_] + a74 * k4[i_] + a75 * k5[i_] + a76 * k6[i_]);
		rhs(d, ys, k7, n);
		COMB(ys, a81 * k1[i_] + a84 * k4[i_] + a85 * k5[i_] + a86 * k6[i_] + a87 * k7[i_]);
		rhs(d, ys, k8, n);
		COMB(ys, a91 * k1[i_] + a94 * k4[i_] + a95 * k5[i_] + a96 * k6[i_] + a97 * k7[i_]
		             + a98 * k8[i_]);
		rhs(d, ys, k9, n);
		COMB(ys, a101 * k1[i_] + a104 * k4[i_] + a105 * k5[i_] + a106 * k6[i_]
		             + a107 * k7[i_] + a108 * k8[i_] + a109 * k9[i_]);
		rhs(d, ys, k10, n);
		COMB(ys, a111 * k1[i_] + a114 * k4[i_] + a115 * k5[i_] + a116 * k6[i_]
		             + a117 * k7[i_] + a118 * k8[i_] + a119 * k9[i_] + a1110 * k10[i_]);
		rhs(d, ys, k11, n);
		COMB(ys, a121 * k1[i_] + a124 * k4[i_] + a125 * k5[i_] + a126 * k6[i_]
		             + a127 * k7[i_] + a128 * k8[i_] + a129 * k9[i_] + a1210 * k10[i_]
		             + a1211 * k11[i_]);
		rhs(d, ys, k12, n);
		COMB(y1, b1 * k1[i_] + b6 * k6[i_] + b7 * k7[i_] + b8 * k8[i_] + b9 * k9[i_]
		             + b10 * k10[i_] + b11 * k11[i_] + b12 * k12[i_]);
		rhs(d, y1, f1, n);
		/* a stage that was not finite leaves y1 or f1 so (checked once per
		 * step, not per stage); like CVODE's recoverable RHS failure, the
		 * step is retried at a quarter */
		if (!finite_n(y1, n) || !finite_n(f1, n)) {
			d->h = 0.25 * h;
			d->rejected = 1;
			continue;
		}
		/* the error estimate: order 5, weighted against order 3 (Hairer) */
		double err = 0, err2 = 0;
		for (int i = 0; i < DPS_NSTATE; i++) {
			double sk = d->atol[i] + d->rtol * fmax(fabs(y[i]), fabs(y1[i]));
			double e3 = b1 * k1[i] + b6 * k6[i] + b7 * k7[i] + b8 * k8[i] + b9 * k9[i]
			            + b10 * k10[i] + b11 * k11[i] + b12 * k12[i]
			            - bhh1 * k1[i] - bhh2 * k9[i] - bhh3 * k12[i];
			double e5 = er1 * k1[i] + er6 * k6[i] + er7 * k7[i] + er8 * k8[i] + er9 * k9[i]
			            + er10 * k10[i] + er11 * k11[i] + er12 * k12[i];
			err2 += (e3 / sk) * (e3 / sk);
			err += (e5 / sk) * (e5 / sk);
		}
		double deno = err + 0.01 * err2;
		if (deno <= 0)
			deno = 1;
		err = h * err * sqrt(1.0 / (4.0 * deno));
		double fac11 = sqrt(sqrt(sqrt(err)));  /* err^(1/8), cheaper than pow */
		double fac = fmax(1.0 / FAC_MAX, fmin(1.0 / FAC_MIN, fac11 / SAFE));
		double hnew = h / fac;
		if (!isfinite(err)) {
			d->h = 0.25 * h;
			d->rejected = 1;
			continue;
		}
		if (err > 1.0) {
			d->h = h / fmin(1.0 / FAC_MIN, fac11 / SAFE);
			d->rejected = 1;
			continue;
		}
		/* accepted: keep what the dense output needs */
		d->facold = fmax(err, 1e-4);
		if (d->rejected)
			hnew = fmin(hnew, h);
		d->rejected = 0;
		d->told = d->t;
		d->hold = h;
		for (size_t i = 0; i < n; i++) {
			d->yold[i] = y[i];
			d->k[0][i] = k1[i];
			d->k[1][i] = k6[i];
			d->k[2][i] = k7[i];
			d->k[3][i] = k8[i];
			d->k[4][i] = k9[i];
			d->k[5][i] = k10[i];
			d->k[6][i] = k11[i];
			d->k[7][i] = k12[i];
			d->k[8][i] = f1[i];
		}
		d->have_cont = 0;
		d->t = last ? tend : d->t + h;
		/* f1 stays that of the unprojected y1: the two differ by far less
		 * than the next step's error.  Only the orbit is projected: the
		 * deviations of a larger system (variational equations) are not
		 * on an energy surface. */
		if (d->conserve)
			project_energy(d, y1);
		for (size_t i = 0; i < n; i++) {
			d->y[i] = y1[i];
			d->f[i] = f1[i];
		}
		/* a step cut to the stop time does not shrink the next one */
		if (!last || hnew > d->h)
			d->h = hnew;
		return 0;
	}
	return -1;
}

int dop853_step(dop853 *d, double tend)
{
	return d->dim == DPS_NSTATE ? step_n(d, tend, DPS_NSTATE) : step_n(d, tend, d->dim);
}

/* The coefficients of the dense output of the last step (Hairer's CONTD8),
 * with the 3 extra stages at c14, c15, c16. */
static inline __attribute__((always_inline)) void dense_prepare_n(dop853 *d, const size_t n)
{
	const double h = d->hold, *y = d->yold;
	const double *k1 = d->k[0], *k6 = d->k[1], *k7 = d->k[2], *k8 = d->k[3], *k9 = d->k[4],
	             *k10 = d->k[5], *k11 = d->k[6], *k12 = d->k[7], *k13 = d->k[8];
	/* (ys zeroed only to tell the compiler that every state gets set) */
	double ys[DOP853_MAXDIM] = {0}, k14[DOP853_MAXDIM], k15[DOP853_MAXDIM], k16[DOP853_MAXDIM];
	COMB(ys, a141 * k1[i_] + a147 * k7[i_] + a148 * k8[i_] + a149 * k9[i_] + a1410 * k10[i_]
	             + a1411 * k11[i_] + a1412 * k12[i_] + a1413 * k13[i_]);
	rhs(d, ys, k14, n);
	COMB(ys, a151 * k1[i_] + a156 * k6[i_] + a157 * k7[i_] + a158 * k8[i_] + a1511 * k11[i_]
	             + a1512 * k12[i_] + a1513 * k13[i_] + a1514 * k14[i_]);
	rhs(d, ys, k15, n);
	COMB(ys, a161 * k1[i_] + a166 * k6[i_] + a167 * k7[i_] + a168 * k8[i_] + a169 * k9[i_]
	             + a1613 * k13[i_] + a1614 * k14[i_] + a1615 * k15[i_]);
	rhs(d, ys, k16, n);
	for (size_t i = 0; i < n; i++) {
		const double kk[12] = {k1[i], k6[i], k7[i], k8[i], k9[i], k10[i],
		                       k11[i], k12[i], k13[i], k14[i], k15[i], k16[i]};
		double ydiff = d->y[i] - y[i], bspl = h * k1[i] - ydiff;
		d->cont[0][i] = y[i];
		d->cont[1][i] = ydiff;
		d->cont[2][i] = bspl;
		d->cont[3][i] = ydiff - h * k13[i] - bspl;
		for (int r = 0; r < 4; r++) {
			double s = 0;
			for (int j = 0; j < 12; j++)
				s += dd[r][j] * kk[j];
			d->cont[4 + r][i] = h * s;
		}
	}
	d->have_cont = 1;
}

static void dense_prepare(dop853 *d)
{
	if (d->dim == DPS_NSTATE)
		dense_prepare_n(d, DPS_NSTATE);
	else
		dense_prepare_n(d, d->dim);
}

double dop853_dense_at(dop853 *d, int i, double th)
{
	if (!d->have_cont)
		dense_prepare(d);
	const double th1 = 1.0 - th;
	const double (*c)[DOP853_MAXDIM] = (const double (*)[DOP853_MAXDIM])d->cont;
	double conpar = c[4][i] + th * (c[5][i] + th1 * (c[6][i] + th * c[7][i]));
	return c[0][i] + th * (c[1][i] + th1 * (c[2][i] + th * (c[3][i] + th1 * conpar)));
}

void dop853_dense(dop853 *d, double t, double *y)
{
	if (t == d->t) {
		for (size_t i = 0; i < d->dim; i++)
			y[i] = d->y[i];
		return;
	}
	const double th = d->hold > 0 ? (t - d->told) / d->hold : 0.0;
	for (size_t i = 0; i < d->dim; i++)
		y[i] = dop853_dense_at(d, i, th);
}
