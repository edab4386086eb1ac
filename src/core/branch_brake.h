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
 * keep one, and need not meet the other's fixed set -- or neither: the
 * half-turn condition (origin = DPS_BRAKE_HALF) keeps only S, y(T/2) = S
 * y(0) = -y(0), of the orbits from (A1, A2, 0, V2) (dphi = 0 there, which
 * fixes the phase: a turning point of phi), x = (A1, A2, V2, T/Tlin), the
 * follower's four unknowns (family.h, extra).  Its three conditions at
 * T/2: psi + A2, dphi, dpsi + V2; the fourth, phi + A1, follows from the
 * energy (Eq. 8 at -y(0) is E(y(0))) where dE/dphi = 0 has no root
 * between (the potential's slope at A1, not 0 for 0 < |A1| < pi).  Not
 * phi and psi both with dpsi: from rest (V2 = 0, the NNMs) the energy
 * ties phi's and psi's conditions together, and the Jacobian of those
 * three is singular on the whole family. */
#ifndef DPS_BRANCH_BRAKE_H
#define DPS_BRANCH_BRAKE_H

#include "core/family.h"
#include "core/integrate.h"

/* The conditions: at rest again, through phi = psi = 0 again, at -y(0). */
enum { DPS_BRAKE_REST = 0, DPS_BRAKE_ORIGIN = 1, DPS_BRAKE_HALF = 2 };

typedef struct {
	const dps_rods *r;
	/* DPS_BRAKE_REST the brake condition, x = (A1, A2, T/Tlin);
	 * DPS_BRAKE_ORIGIN the origin's, (V1, V2, T/Tlin); DPS_BRAKE_HALF the
	 * half-turn, (A1, A2, V2, T/Tlin) */
	int origin;
	double Tlin;        /* x[n - 1] = T / Tlin */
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
/* The condition of b as the follower's hook (for the origin's and the
 * half-turn's, with its start hook).  Its check gives G, return_err (over
 * the whole period, against the start) and dE; a branch has no
 * fundamental to lose (p1 = 1: a period-doubled orbit has most of its
 * power in harmonic 2 of its own period), so no DPS_FAM_HARMONIC end.
 * The half-turn's hook is symmetric (S holds: M = (S P)^2). */
dps_fam_residual dps_brake_hook(dps_brake *b);

#endif
