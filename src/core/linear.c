/* linear.c: small oscillations, Eqs. (13)-(16). */
#include <math.h>

#include "core/dps_core.h"

void dps_linear_modes(const dps_rods *r, dps_linear *lm)
{
	const double mu = r->mu, la = r->lambda;
	/* Eq. (15): omega^2 = 3 (p -+ sqrt(q)) / (la (4 + 3 mu)) */
	const double p = 1.0 + la + 3.0 * mu + 2.0 * la * mu;
	/* Eq. (15)'s radicand (1+3mu)^2 + (la+2 la mu)^2 + la(-2-mu+6mu^2), written
	 * as a^2 + 9 la mu (1+2mu) with a of Eq. (16): a sum of positive terms. */
	const double a = -1.0 + la - 3.0 * mu + 2.0 * la * mu;
	const double q = a * a + 9.0 * la * mu * (1.0 + 2.0 * mu);
	const double sq = sqrt(q);
	const double den = la * (4.0 + 3.0 * mu);
	/* The smaller root is taken as 3 (p^2 - q) / (den (p + sqrt q)), with
	 * p^2 - q = la (4 + 3 mu)(1 + 2 mu): the same value without the
	 * cancellation of p - sqrt(q) when lambda or mu is extreme. */
	const double w1sq = 3.0 * (1.0 + 2.0 * mu) / (p + sq);
	const double w2sq = 3.0 * (p + sq) / den;
	lm->omega[0] = sqrt(w1sq);
	lm->omega[1] = sqrt(w2sq);
	/* Eq. (16): b = (a -+ sqrt q)/(3 la mu).  Of the two, the one without
	 * cancellation is taken as it stands and the other from the product
	 * b1 b2 = (a^2 - q)/(3 la mu)^2 = -(1 + 2mu)/(la mu). */
	if (a >= 0) {
		lm->ratio[0] = (a + sq) / (3.0 * la * mu);
		lm->ratio[1] = -3.0 * (1.0 + 2.0 * mu) / (a + sq);
	} else {
		lm->ratio[1] = (a - sq) / (3.0 * la * mu);
		lm->ratio[0] = -3.0 * (1.0 + 2.0 * mu) / (a - sq);
	}
}
