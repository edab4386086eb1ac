/* floquet.h: the linearisation about an orbit of Eqs. (6)-(7): the
 * Jacobian, the monodromy matrix from the variational equations
 * (variational.c), and Floquet multipliers of periodic orbits and of the
 * NNM orbits (floquet.c).  Same conventions as dps_core.h. */
#ifndef DPS_FLOQUET_H
#define DPS_FLOQUET_H

#include "core/dps_core.h"

/* J = d(dps_rhs)/dy at y, 4 x 4 row-major: the linearisation of Eqs. (6)-(7). */
void dps_rhs_jacobian(const dps_rods *r, const double y[4], double J[16]);

/* Monodromy matrix M = dy(T)/dy(0) (4 x 4 row-major) of the orbit from y0
 * over [0, T], from the variational equations integrated with the orbit
 * (a 20-dimensional system).  yT (may be NULL) receives y(T). */
dps_status dps_monodromy(const dps_rods *r, const double y0[4], double T, const dps_tol *tol,
                         dps_control *ctl, double M[16], double yT[4]);

/* Floquet multipliers of a periodic orbit of this 2-DOF Hamiltonian system
 * from its monodromy matrix.  M is symplectic (in canonical coordinates,
 * and similar to it in ours), so its characteristic polynomial is
 * l^4 - a l^3 + b l^2 - a l + 1 with a = tr M, b = (a^2 - tr M^2)/2; with
 * z = l + 1/l it is l^2 (z^2 - a z + b - 2).  One root z is the trivial
 * pair (z = 2, l = 1 twice, the flow direction and the energy), the other
 * z_n = 2 cos(theta) the non-trivial pair. */
typedef struct {
	double z_trivial;      /* the root nearer to 2 (a check: it should be 2) */
	double z;              /* the non-trivial root a - 2: |z| <= 2 on the unit circle */
	double re[4], im[4];   /* multipliers: [0], [1] the trivial pair, [2], [3] the other */
	int stable;            /* the non-trivial pair on the unit circle within DPS_FLOQUET_TOL */
} dps_floquet;

/* |l| - 1 of the non-trivial pair up to which the orbit counts as stable.
 * The pair is a double root at z = +-2, so an error e in M moves it off
 * the unit circle by sqrt(e): 1e-4 covers e ~ 1e-9 of the integration. */
#define DPS_FLOQUET_TOL 1e-4

void dps_floquet_of(const double M[16], dps_floquet *f);

/* Columns of dps_floquet_nnm: A1 A2 omega period re1 im1 re2 im2 stable
 * z trivial_err (|z_trivial - 2|) det_err (|det M - 1|).  Orbits are those
 * of dps_nnm_to (same arguments, Eend NAN for the default, same
 * DPS_EBRANCH end, same ctl->note, and see DPS_FLOQUET_ERR); the
 * multipliers (re1, im1), (re2, im2) are the non-trivial pair. */
dps_status dps_floquet_nnm(const dps_rods *r, int mode, const double *A1, size_t n, double Eend,
                           const dps_tol *tol, dps_control *ctl, dps_table **out);
/* An orbit whose trivial_err or det_err is over this has its multipliers
 * named in ctl->note as good to that only. */
#define DPS_FLOQUET_ERR 1e-9

#endif
