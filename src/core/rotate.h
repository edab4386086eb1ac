/* rotate.h: the periodic orbits above the separatrix energies where one
 * rod spins, phi or psi advancing 2 pi per period while the other swings
 * (rotate.c).  Same conventions as dps_core.h.
 *
 * Besides the time reversal (whose symmetric orbits are the brake orbits:
 * at rest twice a period, so they swing back and never wind), Eqs. (6)-(7)
 * keep S: (phi, psi) -> -(phi, psi) combined with it: (phi, psi, dphi, dpsi,
 * t) -> (-phi, -psi, dphi, dpsi, -t).  Its fixed points are the four
 * configurations phi, psi in {0, pi} (mod 2 pi), in any motion.  An orbit
 * through one of them is symmetric about that time, and one that passes
 * a second of them T/2 later is periodic up to 2 pi turns: for psi
 * spinning, through the upright psi = pi with phi = 0 (the saddle of Eq. 11)
 * at t = 0 and through the hanging (0, 2 pi) at T/2, it is at (0, 3 pi) at
 * T with its starting velocities, one turn of psi on.  So a rotation is a
 * shooting of few unknowns: x = (dphi, dpsi) at the upright point and
 * T / T_lin, with the two conditions (phi, psi)(T/2) = the hanging point,
 * followed in E by the one follower (family.h, start hook).  For phi
 * spinning: through (pi, 0) (the saddle of Eq. 12) and (2 pi, 0). */
#ifndef DPS_ROTATE_H
#define DPS_ROTATE_H

#include "core/family.h"

/* Which rod spins (the column spin). */
enum { DPS_SPIN_PHI = 1, DPS_SPIN_PSI = 2, DPS_SPIN_BOTH = 3 };

/* Both rods spin only above Emax (through the upright (pi, pi)); their
 * rotations are followed up to Emax + this many (Emax - Emin), where
 * gravity is a percent of the motion's energy: beyond, free rotation. */
#define DPS_ROT_BOTH_SPAN 100.0

/* The highest energy of rod(s) `spin`'s rotations: Emax (Eq. 10), or for
 * both rods Emax + DPS_ROT_BOTH_SPAN (Emax - Emin). */
double dps_rotate_top_energy(const dps_rods *r, int spin);

/* The columns of dps_rotate: spin E omega period (omega = 2 pi / period,
 * the spinning rod's mean angular velocity), w1 w2 (dphi, dpsi at the
 * upright point), fold (folds in E passed before the row), stable z
 * (the Floquet pair as for nnmcont), return_err (max |y(T) - y(0) - 2 pi
 * e_spin| of the four states, the orbit run over its whole period) and dE
 * (|E(T) - E(0)|). */
enum { DPS_ROT_SPIN, DPS_ROT_E, DPS_ROT_OMEGA, DPS_ROT_PERIOD, DPS_ROT_W1, DPS_ROT_W2, DPS_ROT_FOLD,
       DPS_ROT_STABLE, DPS_ROT_Z, DPS_ROT_RETURN_ERR, DPS_ROT_DE, DPS_ROT_NCOLS };

/* The configuration the rotation of rod `spin` passes upright at t = 0:
 * (0, pi) for psi, (pi, 0) for phi, (pi, pi) for both; and the energy
 * there at rest, the least a rotation of that rod needs (Esep of Eq. 11,
 * Es of Eq. 12, Emax of Eq. 10 for both). */
void dps_rotate_top(const dps_rods *r, int spin, double q[2], double *Etop);

/* The family of rod `spin` (DPS_SPIN_PHI or DPS_SPIN_PSI) landed on
 * E[0..n) (each in (Etop, Emax], Eq. 10): seeded at the period of the
 * spinning rod alone at E = (Etop + Emax)/2 (the other held hanging),
 * or for DPS_SPIN_BOTH (E in (Emax, dps_rotate_top_energy]) at the rigid
 * rotation's (phi = psi) at E = Emax + (Emax - Emin) and followed up to
 * the highest E asked for (or the seed's),
 * corrected there with that period held, and followed both ways: up to
 * Emax, and down (the period growing), through the fold in E above Etop
 * where the family turns back and up again as slow unstable orbits.  The
 * rows in order along the family: the way down from its far end back to
 * the seed, then the way up; fold counts the folds in E from the seed.  end[0] (the
 * way down) and end[1] (up) say where and why each way ended (end may be
 * NULL), ctl->note both.  An interruption (DPS_EINTERRUPTED) or a
 * failed integration returns no table.  *events (events may be NULL) gets the events
 * of both ways as the follower finds them (continuation.h: columns kind
 * A1 A2 E omega err p q, A1 A2 being w1 w2 here): the folds in E (kind 3),
 * the stability changes (4 to 7) and each way's end (kind 0).  DPS_EPARAM for bad rods, spin or energies,
 * DPS_ESOLVER when the seed cannot be corrected onto a rotation. */
dps_status dps_rotate(const dps_rods *r, int spin, const double *E, size_t n, const dps_tol *tol,
                      dps_control *ctl, dps_table **out, dps_table **events, dps_fam_result end[2]);

#endif
