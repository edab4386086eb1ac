/* variational.c: the linearisation of Eqs. (6)-(7) (the Jacobian), the
 * tangent system integrated beside the orbit, and the monodromy matrix
 * built from it. */
#include <math.h>

#include "core/floquet.h"
#include "core/model.h"
#include "core/integrate.h"
#include "core/variational.h"

/* J from the terms m of Eqs. (6)-(7) at y. */
static void jacobian_of(const dps_rods *r, const double y[4], const dps_model_terms *m, double J[16])
{
	const double mu = r->mu, la = r->lambda;
	const double w1 = y[DPS_DPHI], w2 = y[DPS_DPSI];
	/* dps_rhs: a1 = N1/det, a2 = N2/det (model.h) with
	 * N1 = 2 la F1 - 3 la mu c F2,  N2 = (6mu+2) F2 - 3 c F1.  Derivatives by
	 * (phi, psi, w1, w2); d/dphi c = -s, d/dpsi c = s, d/dphi s = c, d/dpsi s = -c. */
	const double c = m->c, s = m->s, F1 = m->F1, F2 = m->F2, det = m->det, a1 = m->a1, a2 = m->a2;
	const double F1x[4] = {-3.0 * la * mu * c * w2 * w2 - (6.0 * mu + 3.0) * m->cp,
	                       3.0 * la * mu * c * w2 * w2, 0.0, -6.0 * la * mu * s * w2};
	const double F2x[4] = {3.0 * c * w1 * w1, -3.0 * c * w1 * w1 - 3.0 * m->cs, 6.0 * s * w1, 0.0};
	const double cx[4] = {-s, s, 0.0, 0.0};
	const double detd = 18.0 * la * mu * c * s;   /* d det/d(phi - psi) */
	const double detx[4] = {detd, -detd, 0.0, 0.0};
	for (int j = 0; j < 4; j++) {
		const double N1x = 2.0 * la * F1x[j] - 3.0 * la * mu * (cx[j] * F2 + c * F2x[j]);
		const double N2x = (6.0 * mu + 2.0) * F2x[j] - 3.0 * (cx[j] * F1 + c * F1x[j]);
		J[0 * 4 + j] = j == DPS_DPHI;
		J[1 * 4 + j] = j == DPS_DPSI;
		J[2 * 4 + j] = (N1x - a1 * detx[j]) / det;
		J[3 * 4 + j] = (N2x - a2 * detx[j]) / det;
	}
}

void dps_rhs_jacobian(const dps_rods *r, const double y[4], double J[16])
{
	dps_model_terms m;
	dps_model_terms_of(r, y, &m);
	jacobian_of(r, y, &m, J);
}

void dps_tangent_rhs(const dps_rods *r, size_t dim, const double *y, double *dy)
{
	/* the terms once for the orbit (the same values as dps_rhs, so the
	 * orbit integrated with its deviations is the orbit alone) and J */
	dps_model_terms m;
	double J[16];
	dps_model_terms_of(r, y, &m);
	dy[DPS_PHI] = y[DPS_DPHI];
	dy[DPS_PSI] = y[DPS_DPSI];
	dy[DPS_DPHI] = m.a1;
	dy[DPS_DPSI] = m.a2;
	jacobian_of(r, y, &m, J);
	/* rows 0 and 1 of J select the velocities */
	for (size_t k = DPS_NSTATE; k + DPS_NSTATE <= dim; k += DPS_NSTATE) {
		const double *v = y + k;
		dy[k + 0] = v[2];
		dy[k + 1] = v[3];
		dy[k + 2] = J[8] * v[0] + J[9] * v[1] + J[10] * v[2] + J[11] * v[3];
		dy[k + 3] = J[12] * v[0] + J[13] * v[1] + J[14] * v[2] + J[15] * v[3];
	}
}

/* Y = (y0, identity). */
static void tangent_start(const double y0[4], double Y[DPS_TANGENT_DIM])
{
	for (int i = 0; i < DPS_NSTATE; i++)
		Y[i] = y0[i];
	for (int j = 0; j < 4; j++)
		for (int i = 0; i < 4; i++)
			Y[DPS_NSTATE + 4 * j + i] = i == j;
}

/* The fundamental matrix in Y, 4 x 4 row-major: column j is the deviation
 * that started as e_j. */
static void tangent_matrix(const double Y[DPS_TANGENT_DIM], double M[16])
{
	for (int j = 0; j < 4; j++)
		for (int i = 0; i < 4; i++)
			M[4 * i + j] = Y[DPS_NSTATE + 4 * j + i];
}

dps_status dps_tangent_run(dps_integ *in, const double y0[4], double t, dps_control *ctl,
                           double M[16], double yt[4])
{
	double Y[DPS_TANGENT_DIM];
	tangent_start(y0, Y);
	dps_status st = dps_integ_start(in, Y, DPS_EVENT_NONE);
	if (st == DPS_OK)
		st = dps_integ_advance(in, t, t, Y, ctl);
	if (st != DPS_OK)
		return st;
	tangent_matrix(Y, M);
	if (yt)
		for (int i = 0; i < DPS_NSTATE; i++)
			yt[i] = Y[i];
	return DPS_OK;
}

dps_status dps_monodromy(const dps_rods *r, const double y0[4], double T, const dps_tol *tol,
                         dps_control *ctl, double M[16], double yT[4])
{
	if (!(T > 0) || !isfinite(T))
		return DPS_EPARAM;
	dps_integ *in;
	dps_status st = dps_integ_new_system(r, tol, DPS_INTEGRATOR_CVODE, DPS_TANGENT_DIM, dps_tangent_rhs, &in);
	if (st != DPS_OK)
		return st;
	st = dps_tangent_run(in, y0, T, ctl, M, yT);
	dps_integ_free(in, ctl);
	return st;
}
