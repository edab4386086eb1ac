/* model.h: the terms of Eqs. (6)-(7) that the right-hand side and its
 * Jacobian (variational.c) share, written once (internal to the core). */
#ifndef DPS_MODEL_H
#define DPS_MODEL_H

#include <math.h>

#include "core/dps_core.h"

/* Eqs. (6)-(7) as M (phi'', psi'') = (F1, F2) with the mass matrix
 * M = [[6mu+2, 3 la mu c], [3c, 2 la]], c = cos(phi - psi), s = sin(phi - psi);
 * det M = la (12 mu + 4 - 9 mu c^2) >= la (3 mu + 4) > 0, so (a1, a2) =
 * (phi'', psi'') in closed form. */
typedef struct {
	double sp, cp, ss, cs;   /* sin, cos of phi and of psi */
	double c, s;
	double F1, F2;
	double det;
	double a1, a2;
} dps_model_terms;

static inline void dps_model_terms_of(const dps_rods *r, const double y[4], dps_model_terms *m)
{
	const double mu = r->mu, la = r->lambda;
	const double w1 = y[DPS_DPHI], w2 = y[DPS_DPSI];
	/* two sine-cosine pairs instead of four calls: the sines and cosines
	 * are half the right-hand side's cost (callgrind) */
	double sp, cp, ss, cs;
	sincos(y[DPS_PHI], &sp, &cp);
	sincos(y[DPS_PSI], &ss, &cs);
	m->sp = sp, m->cp = cp, m->ss = ss, m->cs = cs;
	m->c = cp * cs + sp * ss;   /* cos(phi - psi) */
	m->s = sp * cs - cp * ss;   /* sin(phi - psi) */
	m->F1 = -3.0 * la * mu * m->s * w2 * w2 - (6.0 * mu + 3.0) * sp;
	m->F2 = 3.0 * m->s * w1 * w1 - 3.0 * ss;
	m->det = la * (12.0 * mu + 4.0 - 9.0 * mu * m->c * m->c);
	m->a1 = (2.0 * la * m->F1 - 3.0 * la * mu * m->c * m->F2) / m->det;
	m->a2 = ((6.0 * mu + 2.0) * m->F2 - 3.0 * m->c * m->F1) / m->det;
}

#endif
