/* branch_brake.h: the two reversible conditions as residual hooks of the
 * follower (family.h; internal to the core).  Eqs. (6)-(7) are reversible
 * under R: (phi, psi, t) -> (phi, psi, -t), whose fixed points are the
 * states at rest, and under S R: (phi, psi, t) -> -(phi, psi, -t), whose
 * fixed points are the passages through phi = psi = 0 (S: (phi, psi) ->
 * -(phi, psi) is a symmetry).  An orbit that meets the fixed set of one of
 * them twice, at 0 and T/2, retraces itself and is back at its start at T.
 * The brake condition (origin = 0): from rest at (A1, A2), at rest again
 * at T/2, dphi = dpsi = 0 there.  The origin condition (origin = 1): from
 * phi = psi = 0 with velocities (V1, V2), through phi = psi = 0 again at
 * T/2.  The NNMs keep both; the branches that split off them (branch.h)
 * keep one, and need not meet the other's fixed set. */
#ifndef DPS_BRANCH_BRAKE_H
#define DPS_BRANCH_BRAKE_H

#include "core/family.h"
#include "core/integrate.h"

typedef struct {
	const dps_rods *r;
	int origin;         /* 0 the brake condition, x = (A1, A2, T/Tlin); 1 the origin's, (V1, V2, T/Tlin) */
	double Tlin;        /* x[2] = T / Tlin */
	dps_integ *sys;     /* the orbit with d/dA1, d/dA2 (12 states, CVODE) */
	dps_control *ctl;
	double err;         /* the hook's err */
	/* where a branch ends (the hook's meets): within radius (in A1, A2)
	 * of one of the points at[0..nat) (A1, A2, T/Tlin each, T/Tlin within
	 * 5 %; V1, V2 for the origin's) after it has been 4 radius from that
	 * one: left[i] (nat of them, zeroed by the caller) says it has.  Per
	 * point, since two points 0.39 apart (lambda = 0.9, NNM1's 1:4) joined
	 * by the branch were never both 4 radius away (tester 6: it went round
	 * its loop 6 times, then along the family) */
	const double *at;
	size_t nat;
	double radius;
	unsigned char *left;
} dps_brake;

dps_status dps_brake_new(dps_brake *b, const dps_rods *r, int origin, double Tlin, const dps_tol *tol,
                         dps_control *ctl);
void dps_brake_free(dps_brake *b);
/* The condition of b as the follower's hook (for the origin's, with its
 * start hook).  Its check gives G, return_err and dE; a branch has no fundamental to lose (p1 = 1: a
 * period-doubled orbit has most of its power in harmonic 2 of its own
 * period), so no DPS_FAM_HARMONIC end. */
dps_fam_residual dps_brake_hook(dps_brake *b);

#endif
