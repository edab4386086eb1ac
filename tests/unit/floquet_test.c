/* floquet_test.c: the variational equations and the Floquet multipliers of
 * floquet.h: the Jacobian against differences of Eqs. (6)-(7), the linear
 * limit of the multipliers, the trivial pair and symplecticity of M. */
#include <math.h>

#include "core/floquet.h"
#include "check.h"
#include "reference.h"

static const dps_tol tol = {DPS_RTOL_DEFAULT, DPS_ATOL_DEFAULT};

static void check_jacobian(const dps_rods *r, const double y[4])
{
	double J[16], worst = 0;
	dps_rhs_jacobian(r, y, J);
	for (int j = 0; j < 4; j++) {
		const double h = 1e-5;
		double yp[4], ym[4], fp[4], fm[4];
		for (int i = 0; i < 4; i++)
			yp[i] = ym[i] = y[i];
		yp[j] += h;
		ym[j] -= h;
		dps_rhs(r, yp, fp);
		dps_rhs(r, ym, fm);
		for (int i = 0; i < 4; i++)
			worst = fmax(worst, fabs((fp[i] - fm[i]) / (2 * h) - J[4 * i + j]));
	}
	check(worst < 1e-8, "mu = %g, lambda = %g: the Jacobian of Eqs. (6)-(7) equals central differences to 1e-8 (worst %.1e)",
	      r->mu, r->lambda, worst);
}

/* Kinetic energy 1/2 qdot^T K qdot (Eq. 1, non-dimensional): p = K qdot. */
static void mass_matrix(const dps_rods *r, const double q[2], double K[4])
{
	const double c = cos(q[0] - q[1]);
	K[0] = 1.0 / 3.0 + r->mu;
	K[1] = K[2] = 0.5 * r->mu * r->lambda * c;
	K[3] = r->mu * r->lambda * r->lambda / 3.0;
}

/* max |Mc^T J Mc - J| with Mc = C M C^-1, C = diag(I, K(q0)): at a start
 * at rest dp = K dqdot, so Mc is the monodromy in canonical coordinates. */
static double symplectic_error(const dps_rods *r, const double y0[4], const double M[16])
{
	double K[4], C[16] = {0}, Ci[16] = {0}, T[16], Mc[16];
	mass_matrix(r, y0, K);
	const double dk = K[0] * K[3] - K[1] * K[2];
	C[0] = C[5] = Ci[0] = Ci[5] = 1;
	C[10] = K[0], C[11] = K[1], C[14] = K[2], C[15] = K[3];
	Ci[10] = K[3] / dk, Ci[11] = -K[1] / dk, Ci[14] = -K[2] / dk, Ci[15] = K[0] / dk;
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			T[4 * i + j] = 0;
			for (int k = 0; k < 4; k++)
				T[4 * i + j] += M[4 * i + k] * Ci[4 * k + j];
		}
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			Mc[4 * i + j] = 0;
			for (int k = 0; k < 4; k++)
				Mc[4 * i + j] += C[4 * i + k] * T[4 * k + j];
		}
	static const double Jm[16] = {0, 0, 1, 0, 0, 0, 0, 1, -1, 0, 0, 0, 0, -1, 0, 0};
	double worst = 0;
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			double s = 0;
			for (int k = 0; k < 4; k++)
				for (int l = 0; l < 4; l++)
					s += Mc[4 * k + i] * Jm[4 * k + l] * Mc[4 * l + j];
			worst = fmax(worst, fabs(s - Jm[4 * i + j]));
		}
	return worst;
}

static void check_orbit(double mu, double la, int mode, double A1, int linear_limit)
{
	const dps_rods r = {mu, la};
	dps_control ctl = {0};
	dps_table *t;
	dps_status st = dps_floquet_nnm(&r, mode, &A1, 1, NAN, &tol, &ctl, &t);
	if (!(st == DPS_OK && t->nrows == 1)) {
		check(0, "mu = %g, lambda = %g, mode %d, A1 = %g: floquet_nnm (%s)", mu, la, mode, A1,
		      dps_status_string(st));
		dps_table_free(t);
		return;
	}
	const double y0[4] = {A1, dps_table_get(t, 0, 1), 0, 0}, T = dps_table_get(t, 0, 3);
	double M[16], yT[4];
	dps_monodromy(&r, y0, T, &tol, &ctl, M, yT);
	dps_floquet f;
	dps_floquet_of(M, &f);
	if (linear_limit) {
		dps_linear lm;
		dps_linear_modes(&r, &lm);
		const double th = lm.omega[2 - mode] * T;
		double e = fmax(fabs(f.re[2] - cos(th)), fabs(fabs(f.im[2]) - fabs(sin(th))));
		e = fmax(e, fmax(fabs(f.re[3] - cos(th)), fabs(fabs(f.im[3]) - fabs(sin(th)))));
		check(e < 1e-6 && fabs(f.im[2] + f.im[3]) < 1e-15 && f.stable,
		      "mu = %g, lambda = %g, mode %d, A1 = %g: the non-trivial multipliers are exp(+-i omega%d T) of the other linear mode to 1e-6 (%.1e), stable",
		      mu, la, mode, A1, 3 - mode, e);
	}
	double triv = fmax(hypot(f.re[0] - 1, f.im[0]), hypot(f.re[1] - 1, f.im[1]));
	check(fabs(f.z_trivial - 2) < 1e-9 && triv < 1e-4,
	      "mu = %g, lambda = %g, mode %d, A1 = %g: the trivial pair is at 1: |z - 2| %.1e < 1e-9, |l - 1| %.1e < 1e-4 (a Jordan block: sqrt of the error)",
	      mu, la, mode, A1, fabs(f.z_trivial - 2), triv);
	double sy = symplectic_error(&r, y0, M), de = dps_table_get(t, 0, 11);
	check(de < 1e-9 && sy < 1e-9,
	      "mu = %g, lambda = %g, mode %d, A1 = %g: M is symplectic: |det M - 1| %.1e, |Mc^T J Mc - J| %.1e < 1e-9",
	      mu, la, mode, A1, de, sy);
	dps_table_free(t);
}

/* Issue 12, section 1: floquet takes nnm's orbits, so it inherits the
 * family followed from the linear mode.  mu = 0.5, lambda = 2, NNM1 at
 * A1 = 1.0 alone (once another family's orbit, A2 = 2.858, "unstable" with
 * a multiplier of 60): the orbit is the one of the A1 grid 0.05 ... 1.0, it
 * closes under the reference's quarter-period solve, and its z = tr M - 2
 * equals that of the reference's monodromy (central differences of its
 * RK4 flow over the period, 4800 steps) to 1e-7: stable. */
static void check_inherited(void)
{
	const dps_rods r = {0.5, 2};
	const double A1 = 1.0;
	double grid[20];
	for (int i = 0; i < 20; i++)
		grid[i] = 0.05 * (i + 1);
	dps_control ctl = {0};
	dps_table *f = NULL, *g = NULL;
	dps_status sf = dps_floquet_nnm(&r, 1, &A1, 1, NAN, &tol, &ctl, &f);
	dps_status sg = dps_nnm(&r, 1, grid, 20, &tol, &ctl, &g);
	const int ok = sf == DPS_OK && sg == DPS_OK && f->nrows == 1 && g->nrows == 20;
	const double A2 = ok ? dps_table_get(f, 0, 1) : NAN, T = ok ? dps_table_get(f, 0, 3) : NAN;
	ld a2 = A2, tq = 0.25L * T;
	ref_nnm_quarter(0.5, 2, A1, &a2, &tq, 1200);
	ld M[4][4];
	const int n = 4800;
	const ld h = 1e-6L;
	for (int j = 0; j < 4; j++) {
		ld yp[4] = {A1, A2, 0, 0}, ym[4] = {A1, A2, 0, 0};
		yp[j] += h;
		ym[j] -= h;
		for (int i = 0; i < n; i++) {
			ld tp[4], tm[4];
			ref_step(0.5, 2, yp, (ld)T / n, tp);
			ref_step(0.5, 2, ym, (ld)T / n, tm);
			for (int k = 0; k < 4; k++)
				yp[k] = tp[k], ym[k] = tm[k];
		}
		for (int k = 0; k < 4; k++)
			M[k][j] = (yp[k] - ym[k]) / (2 * h);
	}
	const ld zref = M[0][0] + M[1][1] + M[2][2] + M[3][3] - 2;
	const double z = ok ? dps_table_get(f, 0, 9) : NAN;
	check(ok && fabs(A2 - dps_table_get(g, 19, 1)) < 1e-12 && fabsl((a2 - A2) / A2) < 1e-9
	          && fabsl(z - zref) < 1e-7 && dps_table_get(f, 0, 8) == 1,
	      "mu = 0.5, lambda = 2, NNM1 at A1 = 1.0 alone: A2 = %.10f, the grid's, the reference's to %.1Le; "
	      "z = %.9f, the reference monodromy's to %.1Le; stable",
	      A2, fabsl((a2 - A2) / A2), z, fabsl(z - zref));
	dps_table_free(f);
	dps_table_free(g);
}

/* floquet takes nnm's Eend (the man page: "same arguments"): the rows at
 * rest energy (Eq. 8, reference.h) up to Eend, the first A1 past it left
 * out with DPS_EBRANCH. */
static void check_eend(void)
{
	const dps_rods r = {1, 1};
	const double A1[] = {0.3, 0.5, 0.9}, Eend = -1.5;
	dps_control ctl = {0};
	dps_table *t = NULL;
	const dps_status st = dps_floquet_nnm(&r, 1, A1, 3, Eend, &tol, &ctl, &t);
	int below = t != NULL;
	for (size_t i = 0; t && i < t->nrows; i++) {
		const ld y[4] = {dps_table_get(t, i, 0), dps_table_get(t, i, 1), 0, 0};
		below = below && ref_energy(r.mu, r.lambda, y) <= Eend;
	}
	check(st == DPS_EBRANCH && t && t->nrows == 2 && below,
	      "floquet mu = lambda = 1, mode 1, A1 = 0.3, 0.5, 0.9 with Eend = -1.5: %zu rows, each below Eend",
	      t ? t->nrows : 0);
	dps_table_free(t);
}

int main(void)
{
	check_eend();
	check_inherited();
	const double y[4] = {0.7, -0.4, 0.3, -1.1};
	const dps_rods rods[] = {{1, 1}, {1, 4.0 / 3.0}, {0.5, 2}, {2, 0.5}};
	for (int k = 0; k < 4; k++)
		check_jacobian(&rods[k], y);
	for (int mode = 1; mode <= 2; mode++) {
		check_orbit(1, 1, mode, 1e-4, 1);
		check_orbit(1, 4.0 / 3.0, mode, 1e-4, 1);
		check_orbit(1, 4.0 / 3.0, mode, 0.3, 0);
		check_orbit(1, 1, mode, 0.6, 0);
	}
	/* a hand-made M: the trivial Jordan block at 1 in (q1, p1) and a
	 * hyperbolic pair 3, 1/3 in (q2, p2) */
	{
		const double M[16] = {1, 0, 1, 0, 0, 3, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 / 3.0};
		dps_floquet f;
		dps_floquet_of(M, &f);
		check(!f.stable && fabs(f.z_trivial - 2) < 1e-12 && fabs(f.re[2] - 3) < 1e-12 && fabs(f.re[3] - 1 / 3.0) < 1e-12,
		      "dps_floquet_of: a Jordan block at 1 beside the pair 3, 1/3: z_trivial = %.12g, unstable, multipliers %.12g, %.12g",
		      f.z_trivial, f.re[2], f.re[3]);
	}
	return check_done();
}
