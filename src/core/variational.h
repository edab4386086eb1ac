/* variational.h: the tangent system of Eqs. (6)-(7) for the integrator
 * wrapper (internal to the core): the orbit followed by deviation vectors
 * v' = J(y) v, four of them for a fundamental matrix. */
#ifndef DPS_VARIATIONAL_H
#define DPS_VARIATIONAL_H

#include "core/integrate.h"

/* The orbit and a 4 x 4 fundamental matrix, column by column. */
#define DPS_TANGENT_DIM (DPS_NSTATE + 16)

/* dps_integ_rhs of the orbit plus (dim - 4)/4 deviation vectors. */
void dps_tangent_rhs(const dps_rods *r, size_t dim, const double *y, double *dy);
/* With a solver of the DPS_TANGENT_DIM system: M = dy(t)/dy0 and y(t)
 * (yt may be NULL) of the orbit from y0. */
dps_status dps_tangent_run(dps_integ *in, const double y0[4], double t, dps_control *ctl,
                           double M[16], double yt[4]);

#endif
