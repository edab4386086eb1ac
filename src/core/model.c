/* model.c: the double compound pendulum itself: equations of motion (6)-(7),
 * the energy (1)-(2) and (8) and its gradient, the energy levels (9)-(12). */
#include <math.h>

#include "core/model.h"

dps_status dps_rods_check(const dps_rods *r)
{
	/* written so that nan fails too */
	if (!(r->mu >= DPS_RODS_MIN && r->mu <= DPS_RODS_MAX && r->lambda >= DPS_RODS_MIN
	      && r->lambda <= DPS_RODS_MAX))
		return DPS_EPARAM;
	return DPS_OK;
}

void dps_rhs(const dps_rods *r, const double y[4], double dy[4])
{
	dps_model_terms m;
	dps_model_terms_of(r, y, &m);
	dy[DPS_PHI] = y[DPS_DPHI];
	dy[DPS_PSI] = y[DPS_DPSI];
	dy[DPS_DPHI] = m.a1;
	dy[DPS_DPSI] = m.a2;
}

double dps_energy(const dps_rods *r, const double y[4])
{
	const double mu = r->mu, la = r->lambda;
	const double w1 = y[DPS_DPHI], w2 = y[DPS_DPSI];
	const double T = 0.5 * (1.0 / 3.0 + mu) * w1 * w1 + mu * la * la / 6.0 * w2 * w2
	                 + 0.5 * mu * la * w1 * w2 * cos(y[DPS_PHI] - y[DPS_PSI]);
	/* Eq. (8): the potential part */
	const double V = -0.5 * (la * mu * cos(y[DPS_PSI]) + (2.0 * mu + 1.0) * cos(y[DPS_PHI]));
	return T + V;
}

void dps_energy_gradient(const dps_rods *r, const double y[4], double g[4])
{
	const double mu = r->mu, la = r->lambda;
	const double w1 = y[DPS_DPHI], w2 = y[DPS_DPSI];
	const double d = y[DPS_PHI] - y[DPS_PSI];
	const double k = 0.5 * mu * la * w1 * w2 * sin(d);
	g[DPS_PHI] = -k + 0.5 * (2.0 * mu + 1.0) * sin(y[DPS_PHI]);
	g[DPS_PSI] = k + 0.5 * la * mu * sin(y[DPS_PSI]);
	g[DPS_DPHI] = (1.0 / 3.0 + mu) * w1 + 0.5 * mu * la * w2 * cos(d);
	g[DPS_DPSI] = mu * la * la / 3.0 * w2 + 0.5 * mu * la * w1 * cos(d);
}

double dps_levels_saddle(const dps_levels *lv)
{
	return fmin(lv->Esep, lv->Es);
}

void dps_levels_of(const dps_rods *r, dps_levels *lv)
{
	const double lm = r->lambda * r->mu, m2 = 2.0 * r->mu + 1.0;
	lv->Emin = -0.5 * (lm + m2);   /* Eq. (9):  phi = psi = 0 */
	lv->Emax = 0.5 * (lm + m2);    /* Eq. (10): phi = psi = pi */
	lv->Esep = -0.5 * (-lm + m2);  /* Eq. (11): phi = 0, psi = pi */
	lv->Es = -0.5 * (lm - m2);     /* Eq. (12): phi = pi, psi = 0 */
}

dps_status dps_phi0_from_energy(const dps_rods *r, double E, double psi0, double *phi0)
{
	dps_levels lv;
	dps_levels_of(r, &lv);
	if (!isfinite(E) || !isfinite(psi0))
		return DPS_EPARAM;
	if (E < lv.Emin || E > lv.Emax)
		return DPS_EENERGY;
	/* Eq. (8) solved for cos(phi0) */
	double c = (-2.0 * E - r->lambda * r->mu * cos(psi0)) / (2.0 * r->mu + 1.0);
	if (c > 1.0 || c < -1.0) {
		/* allow rounding at the very edge */
		if (fabs(c) > 1.0 + 1e-14)
			return DPS_ENOPHI0;
		c = c > 0 ? 1.0 : -1.0;
	}
	*phi0 = acos(c);
	return DPS_OK;
}

double dps_angle_wrap(double x)
{
	/* remainder is exact: [-pi, pi], then -pi goes to the other end */
	double w = remainder(x, 2.0 * DPS_PI);
	return w <= -DPS_PI ? w + 2.0 * DPS_PI : w;
}
