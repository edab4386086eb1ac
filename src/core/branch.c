/* branch.c: the bifurcation points of the NNM families (branch.h): the
 * multiplier events of the follower (follow.c), each typed. */
#include <math.h>
#include <stdlib.h>

#include "core/branch.h"
#include "core/family.h"
#include "core/branch_brake.h"
#include "core/floquet.h"
#include "core/quarter.h"

static const char *const bif_cols[DPS_BIF_NCOLS] = {"A1", "A2", "E", "omega", "type",
                                                    "p", "q", "re", "im", "err"};

/* A fold in E within this of a +1 event (in A1, A2) is the same point:
 * both are located to ~1e-11 (follow.c). */
#define BIF_SAME 1e-7

/* The type of the +1 event at row i of ev: a fold in E there, else the
 * sign of the half map's z = tr(S P) - 2 = -tr P - 2 (P = dy(T/2)/dy(0),
 * S = -I; family.h), which is +-2 where M's pair is at +1. */
static dps_status plus_type(const dps_rods *r, const dps_table *ev, size_t i, const dps_tol *tol,
                            dps_control *ctl, double *type)
{
	const double A1 = dps_table_get(ev, i, DPS_CONT_EV_A1), A2 = dps_table_get(ev, i, DPS_CONT_EV_A2);
	for (size_t j = 0; j < ev->nrows; j++)
		if (dps_table_get(ev, j, DPS_CONT_EV_KIND) == DPS_CONT_EV_FOLD_E
		    && fabs(dps_table_get(ev, j, DPS_CONT_EV_A1) - A1) < BIF_SAME
		    && fabs(dps_table_get(ev, j, DPS_CONT_EV_A2) - A2) < BIF_SAME) {
			*type = DPS_BIF_FOLD;
			return DPS_OK;
		}
	const double y0[4] = {A1, A2, 0, 0}, T = 2.0 * DPS_PI / dps_table_get(ev, i, DPS_CONT_EV_OMEGA);
	double P[16];
	dps_status st = dps_monodromy(r, y0, 0.5 * T, tol, ctl, P, NULL);
	if (st == DPS_OK)
		*type = -(P[0] + P[5] + P[10] + P[15]) - 2.0 < 0 ? DPS_BIF_PITCHFORK : DPS_BIF_PLUS;
	return st;
}

dps_status dps_bif(const dps_rods *r, const dps_cont_opts *o, const dps_tol *tol, dps_control *ctl,
                   dps_table **out)
{
	*out = NULL;
	if (o->by != DPS_CONT_STEPS || o->qmax < 1)
		return DPS_EPARAM;
	dps_table *fam = NULL, *ev = NULL;
	dps_status st = dps_nnm_continue(r, o, tol, ctl, &fam, &ev);
	dps_table_free(fam);
	if (st != DPS_OK && st != DPS_EINTERRUPTED)
		return st;
	dps_table *t = dps_table_new(DPS_BIF_NCOLS, bif_cols);
	if (!t)
		st = DPS_ENOMEM;
	for (size_t i = 0; st == DPS_OK && i < ev->nrows; i++) {
		const int kind = (int)dps_table_get(ev, i, DPS_CONT_EV_KIND);
		double type;
		switch (kind) {
		case DPS_CONT_EV_UNSTABLE_PLUS:
		case DPS_CONT_EV_STABLE_PLUS: st = plus_type(r, ev, i, tol, ctl, &type); break;
		case DPS_CONT_EV_UNSTABLE_MINUS:
		case DPS_CONT_EV_STABLE_MINUS:
		case DPS_CONT_EV_DOUBLING: type = DPS_BIF_DOUBLING; break;
		case DPS_CONT_EV_RESONANCE: type = DPS_BIF_RESONANCE; break;
		default: continue;
		}
		if (st != DPS_OK)
			break;
		const double p = dps_table_get(ev, i, DPS_CONT_EV_P), q = dps_table_get(ev, i, DPS_CONT_EV_Q);
		/* exactly 0 where it is (+-1, +-i), not cos(pi/2) = 6e-17 */
		const double th = 2.0 * DPS_PI * p / q, re = cos(th), im = sin(th);
		const double row[DPS_BIF_NCOLS] = {dps_table_get(ev, i, DPS_CONT_EV_A1),
		                                   dps_table_get(ev, i, DPS_CONT_EV_A2),
		                                   dps_table_get(ev, i, DPS_CONT_EV_E),
		                                   dps_table_get(ev, i, DPS_CONT_EV_OMEGA),
		                                   type, p, q, fabs(re) < 1e-15 ? 0 : re, fabs(im) < 1e-15 ? 0 : im,
		                                   dps_table_get(ev, i, DPS_CONT_EV_ERR)};
		if (dps_table_add_row(t, row) != 0)
			st = DPS_ENOMEM;
	}
	dps_table_free(ev);
	if (st != DPS_OK && st != DPS_EINTERRUPTED) {
		dps_table_free(t);
		return st;
	}
	*out = t;
	return st;
}

_Static_assert((int)DPS_BRANCH_APART == (int)DPS_FAM_NCOLS, "apart follows the follower's columns");
static const char *const branch_cols[DPS_BRANCH_NCOLS] = {
	"A1", "A2", "omega", "period", "E", "s", "fold", "stable", "re1", "im1", "re2", "im2", "z",
	"return_err", "dE", "apart"};

/* The follower's table t (freed) with the column apart, into *out: the
 * orbit from rest at (A1, A2) after period/m, max |y(T/m) - y(0)| over
 * max(|A1|, |A2|), 0 on the family repeated m times. */
static dps_status branch_apart(const dps_rods *r, int m, const dps_tol *tol, dps_control *ctl,
                               dps_table *t, dps_table **out)
{
	dps_integ *in = NULL;
	dps_table *w = dps_table_new(DPS_BRANCH_NCOLS, branch_cols);
	dps_status st = w ? dps_integ_new_kind(r, tol, DPS_INTEGRATOR_CVODE, &in) : DPS_ENOMEM;
	for (size_t i = 0; st == DPS_OK && i < t->nrows; i++) {
		double row[DPS_BRANCH_NCOLS], y[4];
		for (int j = 0; j < DPS_FAM_NCOLS; j++)
			row[j] = dps_table_get(t, i, (size_t)j);
		const double y0[4] = {row[DPS_FAM_A1], row[DPS_FAM_A2], 0, 0}, tm = row[DPS_FAM_PERIOD_COL] / m;
		st = dps_integ_start(in, y0, DPS_EVENT_NONE);
		if (st == DPS_OK)
			st = dps_integ_advance(in, tm, tm, y, ctl);
		if (st != DPS_OK)
			break;
		double d = 0;
		for (int j = 0; j < 4; j++)
			d = fmax(d, fabs(y[j] - y0[j]));
		row[DPS_BRANCH_APART] = d / fmax(fabs(y0[0]), fabs(y0[1]));
		if (dps_table_add_row(w, row) != 0)
			st = DPS_ENOMEM;
	}
	dps_integ_free(in, ctl);
	dps_table_free(t);
	if (st != DPS_OK && st != DPS_EINTERRUPTED) {
		dps_table_free(w);
		return st;
	}
	*out = w;
	return st;
}

/* A = B C, 4 x 4 row-major. */
static void mat_mul(const double B[16], const double C[16], double A[16])
{
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			double s = 0;
			for (int k = 0; k < 4; k++)
				s += B[4 * i + k] * C[4 * k + j];
			A[4 * i + j] = s;
		}
}

/* The unit u minimising |N (u, 0, 0)| over the first two columns of N:
 * the eigenvector of their 2 x 2 Gram matrix with the least eigenvalue,
 * which goes to *least (the square of the least singular value). */
static void least_rest(const double N[16], double u[2], double *least)
{
	double g00 = 0, g01 = 0, g11 = 0;
	for (int i = 0; i < 4; i++) {
		g00 += N[4 * i] * N[4 * i];
		g01 += N[4 * i] * N[4 * i + 1];
		g11 += N[4 * i + 1] * N[4 * i + 1];
	}
	const double tr = g00 + g11, h = hypot(0.5 * (g00 - g11), g01);
	*least = 0.5 * tr - h;
	/* (G - least I) u = 0 */
	if (fabs(g00 - *least) > fabs(g11 - *least)) {
		u[0] = -g01;
		u[1] = g00 - *least;
	} else {
		u[0] = g11 - *least;
		u[1] = -g01;
	}
	const double n = hypot(u[0], u[1]);
	u[0] /= n;
	u[1] /= n;
}

/* The Floquet vector at rest has |N (u, 0, 0)| below this times |N|: the
 * singular value of the critical direction is the error of M there. */
#define BRANCH_NULL 1e-6
/* The seed's distance from the point, in (A1, A2): nearer, the brake
 * condition's Jacobian is nearly singular (two branches cross at the point)
 * and the first rows' error estimates pass 1e-10 (1e-9 at 1e-3, 1e-10 at
 * 1e-2 on the branch at -1 of NNM2 of equal rods). */
#define BRANCH_EPS 3e-2

dps_status dps_branch(const dps_rods *r, const dps_cont_opts *o, const dps_table *bif, size_t row,
                      const dps_tol *tol, dps_control *ctl, dps_table **out)
{
	*out = NULL;
	if (row >= bif->nrows)
		return DPS_EPARAM;
	const int type = (int)dps_table_get(bif, row, DPS_BIF_TYPE);
	if (type != DPS_BIF_DOUBLING && type != DPS_BIF_RESONANCE)
		return DPS_EPARAM;
	const int m = (int)dps_table_get(bif, row, DPS_BIF_Q);
	dps_linear lm;
	dps_linear_modes(r, &lm);
	const double Tlin = 2.0 * DPS_PI / lm.omega[o->mode - 1];
	const double A1 = dps_table_get(bif, row, DPS_BIF_A1), A2 = dps_table_get(bif, row, DPS_BIF_A2);
	const double T = 2.0 * DPS_PI / dps_table_get(bif, row, DPS_BIF_OMEGA);
	/* M^m - I at the point */
	const double y0[4] = {A1, A2, 0, 0};
	double M[16], N[16], W[16];
	dps_status st = dps_monodromy(r, y0, T, tol, ctl, M, NULL);
	if (st != DPS_OK)
		return st;
	for (int i = 0; i < 16; i++)
		N[i] = M[i];
	for (int k = 1; k < m; k++) {
		mat_mul(N, M, W);
		for (int i = 0; i < 16; i++)
			N[i] = W[i];
	}
	double big = 0;
	for (int i = 0; i < 4; i++)
		N[5 * i] -= 1.0;
	for (int i = 0; i < 16; i++)
		big = fmax(big, fabs(N[i]));
	double u[2], least;
	least_rest(N, u, &least);
	if (!(sqrt(fmax(least, 0)) <= BRANCH_NULL * fmax(big, 1.0)))
		return DPS_EBRANCH;
	/* the family's own direction there (the quarter condition's tangent,
	 * its period m times over), and the seed off it */
	dps_quarter q;
	st = dps_quarter_new(&q, r, Tlin, tol, DPS_INTEGRATOR_CVODE, ctl);
	if (st != DPS_OK)
		return st;
	double G[2], DG[6];
	const double xq[3] = {A1, A2, T / Tlin};
	if (dps_quarter_residual(&q, xq, G, DG) != 0) {
		st = q.st;
		dps_quarter_free(&q);
		return st;
	}
	dps_quarter_free(&q);
	double told[3] = {DG[1] * DG[5] - DG[2] * DG[4], DG[2] * DG[3] - DG[0] * DG[5],
	                  m * (DG[0] * DG[4] - DG[1] * DG[3])};
	const double tn = sqrt(told[0] * told[0] + told[1] * told[1] + told[2] * told[2]);
	double n[3] = {u[0], u[1], 0}, dot = 0;
	for (int j = 0; j < 3; j++)
		dot += n[j] * told[j] / tn;
	double nn = 0;
	for (int j = 0; j < 3; j++) {
		n[j] -= dot * told[j] / tn;
		nn += n[j] * n[j];
	}
	nn = sqrt(nn);
	dps_fam_seed seed = {.hold = -1};
	for (int j = 0; j < 3; j++) {
		seed.t[j] = n[j] / nn;
		seed.x[j] = (j == 2 ? m * T / Tlin : (j ? A2 : A1)) + BRANCH_EPS * seed.t[j];
	}
	/* where the branch ends: back at a point of the family of the same
	 * p:q, or at its mirror image -(A1, A2) (the same orbit half a period
	 * on), each at m times its period */
	double *meet = malloc(2 * bif->nrows * 3 * sizeof *meet);
	if (!meet)
		return DPS_ENOMEM;
	size_t nmeet = 0;
	for (size_t i = 0; i < bif->nrows; i++) {
		if (dps_table_get(bif, i, DPS_BIF_TYPE) != type || dps_table_get(bif, i, DPS_BIF_Q) != m
		    || dps_table_get(bif, i, DPS_BIF_P) != dps_table_get(bif, row, DPS_BIF_P))
			continue;
		const double Ti = m * 2.0 * DPS_PI / dps_table_get(bif, i, DPS_BIF_OMEGA) / Tlin;
		for (int sgn = 1; sgn >= -1; sgn -= 2) {
			meet[3 * nmeet] = sgn * dps_table_get(bif, i, DPS_BIF_A1);
			meet[3 * nmeet + 1] = sgn * dps_table_get(bif, i, DPS_BIF_A2);
			meet[3 * nmeet + 2] = Ti;
			nmeet++;
		}
	}
	dps_brake b;
	dps_table *t = NULL;
	st = dps_brake_new(&b, r, Tlin, tol, ctl);
	b.at = meet;
	b.nat = nmeet;
	b.radius = 2.0 * BRANCH_EPS;
	if (st == DPS_OK) {
		const dps_fam_residual hook = dps_brake_hook(&b);
		dps_cont_opts ob = *o;
		ob.qmax = 0;
		st = dps_cont_follow(r, &ob, 0, Tlin, &seed, &hook, tol, ctl, &t, NULL, NULL);
	}
	dps_brake_free(&b);
	free(meet);
	if (st == DPS_OK)
		st = branch_apart(r, m, tol, ctl, t, out);
	else if (st == DPS_EINTERRUPTED)
		*out = t;
	else
		dps_table_free(t);
	return st;
}
