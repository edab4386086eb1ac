/* lyapunov.h: a largest-Lyapunov-exponent map of orbits from rest over
 * (E, psi0) (lyapunov.c).  Same conventions as dps_core.h. */
#ifndef DPS_LYAPUNOV_H
#define DPS_LYAPUNOV_H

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

/* The same exponent of one orbit from any state y0 (explore's orbits
 * seeded on the section): *lam over [0, tend] and *dE = |E(tend) - E(0)|,
 * bit for bit a cell of dps_lyapunov when y0 is that cell's start. */
dps_status dps_lyapunov_orbit(const dps_rods *r, const double y0[4], double tend, const dps_tol *tol,
                              dps_control *ctl, double *lam, double *dE);

#endif
