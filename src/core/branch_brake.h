/* branch_brake.h: the brake condition as a residual hook of the follower
 * (family.h; internal to the core): the orbits from rest at (A1, A2) that
 * are at rest again at T/2, dphi = dpsi = 0 there.  By the time reversal
 * of Eqs. (6)-(7) such an orbit retraces itself and is back at the start
 * at T.  The NNMs are such orbits, and so are those that keep only the
 * time reversal: the branches of period 2T and q T that split off them
 * (branch.h), which need not pass through phi = psi = 0 at T/4. */
#ifndef DPS_BRANCH_BRAKE_H
#define DPS_BRANCH_BRAKE_H

#include "core/family.h"
#include "core/integrate.h"

typedef struct {
	const dps_rods *r;
	double Tlin;        /* x[2] = T / Tlin */
	dps_integ *sys;     /* the orbit with d/dA1, d/dA2 (12 states, CVODE) */
	dps_control *ctl;
	double err;         /* the hook's err */
	/* where a branch ends (the hook's meets): back within radius (in A1,
	 * A2) of one of the points at[0..nat) (A1, A2, T/Tlin each, T/Tlin
	 * within 5 %), after it has been 4 radius from all of them */
	const double *at;
	size_t nat;
	double radius;
	int left;
} dps_brake;

dps_status dps_brake_new(dps_brake *b, const dps_rods *r, double Tlin, const dps_tol *tol, dps_control *ctl);
void dps_brake_free(dps_brake *b);
/* The brake condition as the follower's hook, on b.  Its check gives G,
 * return_err and dE; a branch has no fundamental to lose (p1 = 1: a
 * period-doubled orbit has most of its power in harmonic 2 of its own
 * period), so no DPS_FAM_HARMONIC end. */
dps_fam_residual dps_brake_hook(dps_brake *b);

#endif
