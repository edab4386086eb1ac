/* lyapunov.h: a largest-Lyapunov-exponent map of orbits from rest over
 * (E, psi0) (lyapunov.c).  Same conventions as dps_core.h. */
#ifndef DPS_LYAPUNOV_H
#define DPS_LYAPUNOV_H

#include <math.h>

#include "core/dps_core.h"

/* Largest Lyapunov exponent from the variational equations, with the
 * deviation renormalised every DPS_LYAP_RENORM time units and projected at
 * each renormalisation onto the tangent space of the energy surface
 * (its component along grad E removed).  Orbits from rest, phi0 from Eq. (8)
 * (dps_phi0_from_energy) for each (E[i], psi0[j]), E outer.  Columns
 * E psi0 phi0 lambda_max dE; phi0 = lambda_max = nan where no phi0 exists.
 * The cells are spread over ctl->threads threads, each computed alone
 * (CVODE, as the variational system is integrated with all its states in
 * the step control), so the table does not depend on their number.  On
 * DPS_EINTERRUPTED or DPS_EINTEGRATOR *out holds the rows of the cells
 * before the one that failed. */
#define DPS_LYAP_RENORM 1.0
dps_status dps_lyapunov(const dps_rods *r, const double *E, size_t nE, const double *psi0,
                        size_t npsi, double tend, const dps_tol *tol, dps_control *ctl,
                        dps_table **out);

/* The relative error of lam over tend, computed at relative tolerance
 * rtol, as estimated here: the integrator's error (~rtol) grows
 * with the deviation, by A = exp(lam tend), and lam = ln A / tend moves by
 * about rtol A / ln A of itself.  Past A ~ 1/rtol (a chaotic orbit
 * followed past its horizon) the orbit computed has left the true one
 * from y0 and lam is a finite-time estimate along a neighbour, good to a
 * digit or two.  Measured at E = -0.8, psi0 = 0, tend = 200 (lam tend =
 * 39): 0.165 to 0.193 for rtol 1e-8 to 1e-13; at E = -1 (lam tend = 23)
 * 0.110 to 0.115 for 1e-11 to 1e-13; E = -1.2, psi0 = 2 (lam tend = 14.5):
 * 2.6e-6 apart between 1e-12 and 1e-13; regular orbits (lam tend < 6, A
 * the linear growth of their deviation) agree to 7 digits or more over
 * 1e-11 to 1e-13. */
static inline double dps_lyapunov_rel_err(double lam, double tend, double rtol)
{
	const double lt = lam * tend;
	if (!(lam > 0) || !(rtol > 0))
		return 0;
	return lt > 700 ? INFINITY : rtol * exp(lt) / lt;
}

/* The same exponent of one orbit from any state y0 (explore's orbits
 * seeded on the section): *lam over [0, tend] and *dE = |E(tend) - E(0)|,
 * bit for bit a cell of dps_lyapunov when y0 is that cell's start. */
dps_status dps_lyapunov_orbit(const dps_rods *r, const double y0[4], double tend, const dps_tol *tol,
                              dps_control *ctl, double *lam, double *dE);

#endif
