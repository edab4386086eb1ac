/* quarter.h: the condition of an NNM at its quarter period (Sec. 3.2.1,
 * Fig. 4) as a residual of x = (A1, A2, T/T_lin) with its Jacobian, and the
 * check of an orbit over its period, at half of it (internal to the core).
 *
 * From rest at (A1, A2) an NNM passes through the equilibrium phi = psi = 0
 * at T/4 (the paper's f(A2) = 0 at the quarter period, both coordinates at
 * once).  With T an unknown beside A1, A2 (not "the first crossing") the
 * condition holds along a whole family: Eqs. (6)-(7) are invariant under
 * (phi, psi) -> -(phi, psi) and time reversal, so an orbit from rest through
 * the origin at T/4 comes to rest at -(A1, A2) at T/2 and back at T. */
#ifndef DPS_QUARTER_H
#define DPS_QUARTER_H

#include "core/family.h"
#include "core/integrate.h"

typedef struct {
	const dps_rods *r;
	double Tlin;          /* 2 pi / omega_k of the linear mode (Eq. 15): x[2] = T / Tlin */
	dps_integ *sys;       /* the orbit and d/dA1, d/dA2 of it (12 states) */
	dps_integ *orb;       /* the orbit alone (DOP853: the same steps as sys, see dop853.h) */
	dps_integ *chk;       /* the one the check runs on: orb, or sys for CVODE (whose steps
	                       * depend on all states), so that both see the same orbit */
	dps_control *ctl;
	dps_status st;        /* the integrator's failure or interruption, else DPS_OK */
	double err;           /* the hook's err (family.h) */
	double cosq[4 * DPS_FAM_SAMPLES];  /* cos(pi m / (2 N)), m = 0 .. 4N - 1 */
} dps_quarter;

/* Both integrators of kind `kind` (DOP853 or CVODE) for the rods of the
 * linear mode with period Tlin. */
dps_status dps_quarter_new(dps_quarter *q, const dps_rods *r, double Tlin, const dps_tol *tol,
                           dps_integrator kind, dps_control *ctl);
void dps_quarter_free(dps_quarter *q);

/* G = (phi, psi)(T/4) from rest at (A1, A2), T = x[2] Tlin, and its 2 x 3
 * Jacobian DG (row-major): d/dA1, d/dA2 from the deviations integrated with
 * the orbit, d/dx[2] = Tlin/4 (dphi, dpsi)(T/4).  -1 when the integration
 * failed (q->st says why). */
int dps_quarter_residual(dps_quarter *q, const double x[3], double G[2], double DG[6]);

/* The check of the orbit from rest at (A1, A2) over its period T = x[2]
 * Tlin, run to T/2 (return_err and dE there: quarter.c), o->G being (phi,
 * psi)(T/4) in the same steps as dps_quarter_residual.  The orbit of an NNM is symmetric about T/4 (see
 * above), so its Fourier series has only the odd cosines a_k cos(k w t)
 * and the first quarter gives them (trapezoid rule on DPS_FAM_SAMPLES + 1
 * points: exact for a periodic orbit up to the resolved harmonics).  -1
 * when the integration failed. */
int dps_quarter_orbit_of(dps_quarter *q, const double x[3], dps_fam_orbit *o);

/* The odd harmonic k >= 3 (up to 2 DPS_FAM_SAMPLES - 1) that carries most
 * of coordinate c's mean square. */
int dps_quarter_dominant(const dps_quarter *q, const dps_fam_orbit *o, int c);

/* The quarter-period condition as the follower's hook (family.h), on q. */
dps_fam_residual dps_quarter_hook(dps_quarter *q);

#endif
