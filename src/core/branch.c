/* branch.c: the bifurcation points of the NNM families (branch.h): the
 * multiplier events of the follower (follow.c), each typed. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/branch.h"
#include "core/family.h"
#include "core/branch_brake.h"
#include "core/floquet.h"
#include "core/gauss.h"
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
	"return_err", "dE", "apart", "V1", "V2"};

/* The follower's table t (freed) with the columns apart, V1, V2 into
 * *out: for an origin hook (cond DPS_BRAKE_ORIGIN) the follower's A1, A2
 * are V1, V2 (the start (0, 0, V1, V2)), for the half-turn's the start is
 * (A1, A2, 0, V2) (V2 the follower's 16th column), else (A1, A2, 0, 0);
 * apart is max |y(T/m) - y(0)| over the largest |y(0)|, 0 on the family
 * repeated m times; for m = 1, max |(phi, psi)(T/4)| from rest (and from
 * the half-turn's start), |(dphi, dpsi)(T/4)| from the origin, over the
 * same, 0 on the family.  A row with apart under BRANCH_ON_FAMILY is the
 * family itself and is left out (ctl->note counts them): a step of the
 * follower can pass a point of the family and land on the family repeated
 * m times, which keeps the branch's condition (tester 7: lambda = 0.9,
 * NNM1's 1:4 from point 2 ended on NNM1 at E = -1.84868, apart 2.3e-12,
 * and fep landed three energies on that last step).  A branch's own rows
 * are at least as far from the family as their distance from a point,
 * which the follower keeps above its radius 0.06 but for the last. */
#define BRANCH_ON_FAMILY 1e-8
static dps_status branch_apart(const dps_rods *r, int m, int cond, const dps_tol *tol, dps_control *ctl,
                               dps_table *t, dps_table **out)
{
	const int origin = cond == DPS_BRAKE_ORIGIN;
	dps_integ *in = NULL;
	dps_table *w = dps_table_new(DPS_BRANCH_NCOLS, branch_cols);
	dps_status st = w ? dps_integ_new_kind(r, tol, DPS_INTEGRATOR_CVODE, &in) : DPS_ENOMEM;
	size_t on_family = 0;
	double E_on = NAN;
	for (size_t i = 0; st == DPS_OK && i < t->nrows; i++) {
		double row[DPS_BRANCH_NCOLS], y[4], y0[4];
		for (int j = 0; j < DPS_FAM_NCOLS; j++)
			row[j] = dps_table_get(t, i, (size_t)j);
		dps_fam_start(origin, (const double[3]){row[DPS_FAM_A1], row[DPS_FAM_A2], 0}, y0);
		if (cond == DPS_BRAKE_HALF)
			y0[3] = dps_table_get(t, i, DPS_FAM_V2);
		/* at +1 (m = 1) the distance from the family is the other
		 * reversal's condition at a quarter period: the NNM is at phi =
		 * psi = 0 a quarter period after rest, and at rest a quarter
		 * period after phi = psi = 0 */
		const double tm = row[DPS_FAM_PERIOD_COL] / (m == 1 ? 4 : m);
		st = dps_integ_start(in, y0, DPS_EVENT_NONE);
		if (st == DPS_OK)
			st = dps_integ_advance(in, tm, tm, y, ctl);
		if (st != DPS_OK)
			break;
		double d = 0, big = 0;
		for (int j = 0; j < 4; j++) {
			if (m > 1)
				d = fmax(d, fabs(y[j] - y0[j]));
			else if ((j < 2) != origin)
				d = fmax(d, fabs(y[j]));
			big = fmax(big, fabs(y0[j]));
		}
		row[DPS_BRANCH_APART] = d / big;
		if (row[DPS_BRANCH_APART] < BRANCH_ON_FAMILY) {
			if (on_family++ == 0)
				E_on = row[DPS_FAM_E];
			continue;
		}
		row[DPS_FAM_A1] = y0[0];
		row[DPS_FAM_A2] = y0[1];
		row[DPS_BRANCH_V1] = y0[2];
		row[DPS_BRANCH_V2] = y0[3];
		if (dps_table_add_row(w, row) != 0)
			st = DPS_ENOMEM;
	}
	dps_integ_free(in, ctl);
	dps_table_free(t);
	if (st != DPS_OK && st != DPS_EINTERRUPTED) {
		dps_table_free(w);
		return st;
	}
	if (on_family && ctl) {
		/* said next to the end, before the events that may not fit */
		char rest[sizeof ctl->note];
		snprintf(rest, sizeof rest, "%s", ctl->note);
		char *events = strstr(rest, "; ");
		if (events)
			*events = '\0';
		dps_note_clear(ctl);
		dps_note_add(ctl, "%s", rest);
		/* the end above is the follower's last point, one of them */
		if (w->nrows > 0)
			dps_note_add(ctl, "%zu row%s on the family itself%s from E = %.6g left out, the last row kept at "
			             "E = %.6g", on_family, on_family == 1 ? "" : "s", m > 1 ? " (repeated)" : "", E_on,
			             dps_table_get(w, w->nrows - 1, DPS_FAM_E));
		else
			dps_note_add(ctl, "%zu row%s on the family itself%s left out: none kept", on_family,
			             on_family == 1 ? "" : "s", m > 1 ? " (repeated)" : "");
		if (events)
			dps_note_add(ctl, "%s", events + 2);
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

/* The unit u minimising |N (u in columns c0, c0 + 1)| (c0 = 0 the rest
 * columns, 2 the velocity columns): the eigenvector of their 2 x 2 Gram
 * matrix with the least eigenvalue, whose square root (the least singular
 * value) goes to *least. */
static void least_pair(const double N[16], int c0, double u[2], double *least)
{
	double g00 = 0, g01 = 0, g11 = 0;
	for (int i = 0; i < 4; i++) {
		g00 += N[4 * i + c0] * N[4 * i + c0];
		g01 += N[4 * i + c0] * N[4 * i + c0 + 1];
		g11 += N[4 * i + c0 + 1] * N[4 * i + c0 + 1];
	}
	const double tr = g00 + g11, h = hypot(0.5 * (g00 - g11), g01);
	const double l = 0.5 * tr - h;
	/* (G - l I) u = 0 */
	if (fabs(g00 - l) > fabs(g11 - l)) {
		u[0] = -g01;
		u[1] = g00 - l;
	} else {
		u[0] = g11 - l;
		u[1] = -g01;
	}
	const double n = hypot(u[0], u[1]);
	u[0] /= n;
	u[1] /= n;
	*least = sqrt(fmax(l, 0));
}

/* The critical Floquet vector has |N (u)| below this times |N|: the
 * singular value of the critical direction is the error of M there. */
#define BRANCH_NULL 1e-6
/* The seed's distance from the point, in (A1, A2): nearer, the brake
 * condition's Jacobian is nearly singular (two branches cross at the point)
 * and the first rows' error estimates pass 1e-10 (1e-9 at 1e-3, 1e-10 at
 * 1e-2 on the branch at -1 of NNM2 of equal rods). */
#define BRANCH_EPS 3e-2
/* At +1 the seed's distance: the branch of the pitchfork of NNM1 of mu =
 * 0.3, lambda = 1 folds in A2 0.01 from its point, and a seed at 3e-2
 * meets it past that turn (the parabola of its first rows passes 2e-2
 * from the point; from 3e-3 its asymmetry min |(phi, psi)| grows as 0.6
 * times the distance from the point). */
#define BRANCH_EPS_PLUS 3e-3
/* Two rays of the critical plane are the same below this |sin|. */
#define BRANCH_SAME_RAY 1e-4

/* The critical vector of M^m at the start y (4 x 4 M from y over T): the
 * unit u in the rest columns (origin 0) or the velocity columns (1) with
 * M^m (u) = (u); *null its singular value of M^m - I over |M^m - I|. */
static dps_status critical(const dps_rods *r, const double y[4], double T, int m, int origin,
                           const dps_tol *tol, dps_control *ctl, double u[2], double *null)
{
	double M[16], N[16], W[16];
	dps_status st = dps_monodromy(r, y, T, tol, ctl, M, NULL);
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
	least_pair(N, 2 * origin, u, null);
	*null /= fmax(big, 1.0);
	return DPS_OK;
}

/* The NNM at rest at (A1, A2), period T: its passage through phi = psi =
 * 0 at T/4 (by its symmetries, quarter.h) into w = (0, 0, V1, V2) and
 * dy(T/4)/dy(0) into Q. */
static dps_status origin_of(const dps_rods *r, double A1, double A2, double T, const dps_tol *tol,
                            dps_control *ctl, double w[4], double Q[16])
{
	const double y0[4] = {A1, A2, 0, 0};
	dps_status st = dps_monodromy(r, y0, 0.25 * T, tol, ctl, Q, w);
	w[0] = w[1] = 0;
	return st;
}

/* |sin| of the angle between K x and K y (4-vectors). */
static double sin_between(const double K[16], const double x[4], const double y[4])
{
	double a[4] = {0, 0, 0, 0}, b[4] = {0, 0, 0, 0}, aa = 0, bb = 0, ab = 0;
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			a[i] += K[4 * i + j] * x[j];
			b[i] += K[4 * i + j] * y[j];
		}
	for (int i = 0; i < 4; i++) {
		aa += a[i] * a[i];
		bb += b[i] * b[i];
		ab += a[i] * b[i];
	}
	return sqrt(fmax(0.0, 1.0 - ab * ab / (aa * bb)));
}

/* Which symmetry the second family of a point of type 4 or 5 keeps, from
 * the critical Floquet vectors.  Carried by the half map F = S P (P =
 * dy(T/2)/dy(0), S = -I; F^2 = M), the brake family's vector u at rest
 * visits the rays F^k u of the critical plane E_c, and the second family's
 * rays lie half way between them.  The origin's critical vector c (a
 * velocity at the passage through phi = psi = 0 at T/4, carried back by
 * Q^-1, Q = dy(T/4)/dy(0)) is on one of the brake family's rays, or half
 * way: the brake family then passes through the origin too, and the
 * second family is the brake orbits from the opposite side, -u (it is at
 * rest there, and through the origin too); else the second family is the
 * origin's.  Rays are compared in E_c along the trivial directions (the
 * flow and the energy, where M has its Jordan block at 1), by K = (M -
 * I)^2, which maps E_c onto itself and kills them.  *sinmin: the least
 * |sin| between K c and a K F^k u, k < 2m. */
static dps_status brake_meets_origin(const dps_rods *r, const double y0[4], double T, int m, const double u[2],
                                     const double Q[16], const double c[2], const dps_tol *tol, dps_control *ctl,
                                     double *sinmin)
{
	double M[16], P[16], K[16], D[16], Qc[16];
	dps_status st = dps_monodromy(r, y0, T, tol, ctl, M, NULL);
	if (st == DPS_OK)
		st = dps_monodromy(r, y0, 0.5 * T, tol, ctl, P, NULL);
	if (st != DPS_OK)
		return st;
	for (int i = 0; i < 16; i++) {
		D[i] = M[i] - (i % 5 == 0);
		Qc[i] = Q[i];
	}
	mat_mul(D, D, K);
	double b[4] = {0, 0, c[0], c[1]}, a[4] = {u[0], u[1], 0, 0};
	if (dps_gauss(4, Qc, b, NULL) != 0)
		return DPS_ESOLVER;
	*sinmin = INFINITY;
	for (int k = 0; k < 2 * m; k++) {
		*sinmin = fmin(*sinmin, sin_between(K, a, b));
		double n[4] = {0, 0, 0, 0};
		for (int i = 0; i < 4; i++)
			for (int j = 0; j < 4; j++)
				n[i] -= P[4 * i + j] * a[j];
		for (int i = 0; i < 4; i++)
			a[i] = n[i];
	}
	return DPS_OK;
}

/* The half-turn branch's direction at the family's point xs = (A1, A2,
 * 0, T/Tlin), where the half-turn condition's Jacobian DG (3 x 4) has the
 * family's tangent tf (V2 part 0: the NNMs are half-turn orbits from
 * rest) and the branch's in its null space: v = (a0, a1, 1, a3) with DG v
 * = 0 and tf . v = 0, in the least squares over DG's rows (over DG's
 * largest entry; at the point of equal rods the first row, psi's, is 0 to
 * 1e-9) and tf's (unit), into v (unit).  *null: the largest |DG v| of the
 * scaled rows over |v|, the singular value of the critical direction (as
 * critical's). */
static dps_status half_direction(dps_brake *b, const double xs[4], const double tf[4], double v[4], double *null)
{
	const dps_fam_residual hook = dps_brake_hook(b);
	double G[3], DG[12], A[16], rhs[4], N[9] = {0}, c[3] = {0};
	dps_status st = DPS_OK;
	if (hook.residual(hook.ud, xs, G, DG, &st) != 0)
		return st;
	static const int col[3] = {0, 1, 3};
	double big = 0;
	for (int i = 0; i < 12; i++)
		big = fmax(big, fabs(DG[i]));
	if (!(big > 0))
		return DPS_ESOLVER;
	for (int k = 0; k < 3; k++) {
		for (int j = 0; j < 3; j++)
			A[4 * k + j] = DG[4 * k + col[j]] / big;
		rhs[k] = -DG[4 * k + 2] / big;
	}
	for (int j = 0; j < 3; j++)
		A[12 + j] = tf[col[j]];
	rhs[3] = -tf[2];
	for (int i = 0; i < 3; i++) {
		for (int j = 0; j < 3; j++)
			for (int k = 0; k < 4; k++)
				N[3 * i + j] += A[4 * k + i] * A[4 * k + j];
		for (int k = 0; k < 4; k++)
			c[i] += A[4 * k + i] * rhs[k];
	}
	if (dps_gauss(3, N, c, NULL) != 0)
		return DPS_ESOLVER;
	v[0] = c[0], v[1] = c[1], v[2] = 1, v[3] = c[2];
	double nv = 0, res = 0;
	for (int j = 0; j < 4; j++)
		nv += v[j] * v[j];
	nv = sqrt(nv);
	for (int k = 0; k < 3; k++) {
		double e = -rhs[k];
		for (int j = 0; j < 3; j++)
			e += A[4 * k + j] * c[j];
		res = fmax(res, fabs(e));
	}
	for (int j = 0; j < 4; j++)
		v[j] /= nv;
	*null = res / nv;
	return DPS_OK;
}

dps_status dps_branch(const dps_rods *r, const dps_cont_opts *o, const dps_table *bif, size_t row, int family,
                      const dps_tol *tol, dps_control *ctl, dps_table **out)
{
	*out = NULL;
	if (row >= bif->nrows || (family != 1 && family != 2))
		return DPS_EPARAM;
	const int type = (int)dps_table_get(bif, row, DPS_BIF_TYPE);
	const int plus = type == DPS_BIF_PITCHFORK || type == DPS_BIF_PLUS;
	if (!plus && type != DPS_BIF_DOUBLING && type != DPS_BIF_RESONANCE)
		return DPS_EPARAM;
	if (plus && family != 1)
		return DPS_EPARAM;
	const int m = (int)dps_table_get(bif, row, DPS_BIF_Q);
	dps_linear lm;
	dps_linear_modes(r, &lm);
	const double Tlin = 2.0 * DPS_PI / lm.omega[o->mode - 1];
	const double A1 = dps_table_get(bif, row, DPS_BIF_A1), A2 = dps_table_get(bif, row, DPS_BIF_A2);
	const double T = 2.0 * DPS_PI / dps_table_get(bif, row, DPS_BIF_OMEGA);
	/* the critical vector at rest at (A1, A2), and at the passage through
	 * the origin at T/4: family 1 of -1 and p:q is the brake family along
	 * +u, family 2 the second family, the origin's or the brake orbits
	 * along -u (brake_meets_origin); at +1 the one branch keeps whichever
	 * of the two time reversals its vector is in the fixed set of */
	const double y0[4] = {A1, A2, 0, 0};
	double w[4], Q[16], u[2], null = INFINITY, uo[2], nullo = INFINITY, side = 1;
	dps_status st = origin_of(r, A1, A2, T, tol, ctl, w, Q);
	if (st == DPS_OK)
		st = critical(r, y0, T, m, 0, tol, ctl, u, &null);
	if (st == DPS_OK && (family == 2 || (plus && !(null <= BRANCH_NULL))))
		st = critical(r, w, T, m, 1, tol, ctl, uo, &nullo);
	if (st != DPS_OK)
		return st;
	int origin = plus && !(null <= BRANCH_NULL);
	if (family == 2 && null <= BRANCH_NULL && nullo <= BRANCH_NULL) {
		double sinmin;
		st = brake_meets_origin(r, y0, T, m, u, Q, uo, tol, ctl, &sinmin);
		if (st != DPS_OK)
			return st;
		if (sinmin < BRANCH_SAME_RAY)
			side = -1;
		else
			origin = 1;
	} else if (family == 2)
		null = INFINITY;
	if (origin) {
		u[0] = uo[0];
		u[1] = uo[1];
		null = nullo;
	}
	u[0] *= side;
	u[1] *= side;
	/* at +1 with neither: the half-turn orbits, S alone (branch_brake.h) */
	const int half = type == DPS_BIF_PLUS && !(null <= BRANCH_NULL);
	if (!(null <= BRANCH_NULL) && !half)
		return DPS_EBRANCH;
	if (half)
		origin = 0;
	const int cond = half ? DPS_BRAKE_HALF : origin ? DPS_BRAKE_ORIGIN : DPS_BRAKE_REST;
	/* the family's own direction there (the quarter condition's tangent,
	 * its period m times over; at the origin, its velocities carried to
	 * T/4 by Q, the acceleration being 0 at phi = psi = 0), and the seed
	 * off it */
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
	if (origin) {
		const double t0 = told[0], t1 = told[1];
		told[0] = Q[8] * t0 + Q[9] * t1;
		told[1] = Q[12] * t0 + Q[13] * t1;
	}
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
	const double x0[2] = {origin ? w[2] : A1, origin ? w[3] : A2};
	dps_fam_seed seed = {.hold = -1};
	for (int j = 0; j < 3; j++) {
		seed.t[j] = n[j] / nn;
		seed.x[j] = (j == 2 ? m * T / Tlin : x0[j]) + (plus ? BRANCH_EPS_PLUS : BRANCH_EPS) * seed.t[j];
	}
	dps_brake b = {.ctl = ctl};
	st = dps_brake_new(&b, r, cond, Tlin, tol, ctl);
	if (st == DPS_OK && half) {
		/* the seed off the family along the branch's direction (V2 > 0),
		 * BRANCH_EPS away: at BRANCH_EPS_PLUS the first row's error
		 * estimate was 8e-10 (NNM2 of equal rods), the Jacobian nearly
		 * singular there; the pitchfork's fold that asks for it is not
		 * on this branch (V2 grows from the point) */
		const double xs[4] = {A1, A2, 0, T / Tlin}, tf[4] = {told[0] / tn, told[1] / tn, 0, told[2] / tn};
		st = half_direction(&b, xs, tf, seed.t, &null);
		if (st == DPS_OK && !(null <= BRANCH_NULL))
			st = DPS_EBRANCH;
		for (int j = 0; j < 4; j++)
			seed.x[j] = xs[j] + BRANCH_EPS * seed.t[j];
	}
	if (st != DPS_OK) {
		dps_brake_free(&b);
		return st;
	}
	/* where the branch ends: back at a point of the family of the same
	 * type and p:q, or at its mirror image (the same orbit half a period
	 * on: -(A1, A2) at rest, -(V1, V2) through the origin), each at m times
	 * its period */
	double *meet = malloc(2 * bif->nrows * 3 * sizeof *meet);
	unsigned char *left = calloc(2 * bif->nrows, 1);
	if (!meet || !left) {
		free(meet);
		free(left);
		dps_brake_free(&b);
		return DPS_ENOMEM;
	}
	size_t nmeet = 0;
	for (size_t i = 0; st == DPS_OK && i < bif->nrows; i++) {
		if (dps_table_get(bif, i, DPS_BIF_TYPE) != type || dps_table_get(bif, i, DPS_BIF_Q) != m
		    || dps_table_get(bif, i, DPS_BIF_P) != dps_table_get(bif, row, DPS_BIF_P))
			continue;
		const double Ti = 2.0 * DPS_PI / dps_table_get(bif, i, DPS_BIF_OMEGA);
		double at[2] = {dps_table_get(bif, i, DPS_BIF_A1), dps_table_get(bif, i, DPS_BIF_A2)}, wi[4], Qi[16];
		if (origin) {
			st = origin_of(r, at[0], at[1], Ti, tol, ctl, wi, Qi);
			at[0] = wi[2];
			at[1] = wi[3];
		}
		for (int mirror = 1; mirror >= -1; mirror -= 2) {
			meet[3 * nmeet] = mirror * at[0];
			meet[3 * nmeet + 1] = mirror * at[1];
			meet[3 * nmeet + 2] = m * Ti / Tlin;
			nmeet++;
		}
	}
	dps_table *t = NULL;
	b.at = meet;
	b.nat = nmeet;
	b.left = left;
	b.radius = 2.0 * BRANCH_EPS;
	if (st == DPS_OK) {
		const dps_fam_residual hook = dps_brake_hook(&b);
		dps_cont_opts ob = *o;
		ob.qmax = 0;
		st = dps_cont_follow(r, &ob, 0, Tlin, &seed, &hook, tol, ctl, &t, NULL, NULL);
	}
	dps_brake_free(&b);
	free(meet);
	free(left);
	if (st == DPS_OK)
		st = branch_apart(r, m, cond, tol, ctl, t, out);
	else if (st == DPS_EINTERRUPTED)
		*out = t;
	else
		dps_table_free(t);
	return st;
}
