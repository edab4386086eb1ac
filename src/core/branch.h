/* branch.h: the bifurcations of the NNM families located from their
 * Floquet multipliers (branch.c).  Same conventions as dps_core.h. */
#ifndef DPS_BRANCH_H
#define DPS_BRANCH_H

#include "core/continuation.h"

/* What happens at a bifurcation point (the column type). */
typedef enum {
	DPS_BIF_FOLD = 1,       /* +1 where the family folds in E */
	DPS_BIF_PITCHFORK = 2,  /* +1, the half map S P at -1: orbits without the symmetry S split off */
	DPS_BIF_PLUS = 3,       /* +1, S P at +1, no fold in E: a branch with the symmetry S */
	DPS_BIF_DOUBLING = 4,   /* the pair at -1: orbits of period 2T */
	DPS_BIF_RESONANCE = 5   /* the pair at exp(+-2 pi i p/q), q >= 3: a p:q tongue of period q T */
} dps_bif_type;

/* The bifurcation points of NNM family o->mode (continued as
 * dps_nnm_continue does, o->by DPS_CONT_STEPS, with o->qmax from 1 to
 * DPS_CONT_QMAX: the resonances p:q up to q = qmax), in the order the
 * family meets them: columns A1 A2 E omega type p q re im err.  Each is
 * the root of a function of the family's arclength that changes sign
 * there, located by regula falsi with every trial corrected onto the
 * family: z - 2 cos(2 pi p/q) (z = tr M - 2, M the monodromy matrix, so
 * that z = 2 cos theta for the pair exp(+-i theta)) for +1 and p:q, and
 * the half map's z for -1 (floquet.h, family.h).  type as dps_bif_type,
 * (re, im) = exp(2 pi i p/q) the multiplier (p, q = 0, 1 at +1, 1, 2 at
 * -1), err as the events table's.  ctl->note as dps_nnm_continue's. */
dps_status dps_bif(const dps_rods *r, const dps_cont_opts *o, const dps_tol *tol, dps_control *ctl,
                   dps_table **out);

/* A branch that splits off family o->mode at row `row` of dps_bif's
 * table `bif` (found with the same o), of period m T (m = 2 at type 4,
 * -1; q at type 5, p:q; 1 at types 2 and 3, +1).  The family's orbits keep
 * both time reversals of Eqs. (6)-(7) (branch_brake.h); a branch keeps
 * one: family 1 of -1 and p:q the brake orbits (from rest at (A1, A2), at
 * rest again at half their period) along the critical vector u at rest;
 * family 2 the second family that splits off there: the orbits through
 * phi = psi = 0 with velocities (V1, V2), through it again at half their
 * period, where family 1 never passes phi = psi = 0 with a velocity only
 * (its rays of the critical plane and the origin's vector apart: |sin|
 * over 1e-4, 0.16 to 0.70 measured on equal rods), else (it does: family
 * 1 keeps both reversals, |sin| 1.5e-8 at the second 2:5 of NNM2 of equal
 * rods) the brake orbits along -u, which keep both too.  At
 * +1 (family 1 only) the one branch is the brake orbits where the critical
 * vector is at rest, else the origin's where it is a velocity there, else
 * at type 3 the half-turn orbits (branch_brake.h: S alone, from (A1, A2,
 * 0, V2), x = (A1, A2, V2, T/Tlin)) along the null direction of their
 * condition's Jacobian at the point with V2 = 1 and no part along the
 * family (a velocity dpsi at rest on the paper's rods), 0.03 from the
 * point; else DPS_EBRANCH.  Predicted
 * from the critical Floquet vector: at rest at (A1, A2), or at the
 * family's passage through the origin at T/4, the direction u in the rest
 * (velocity) plane with M^m u = u, the least singular vector of those
 * columns of M^m - I (M the monodromy matrix from that start); the seed is
 * 0.03 (0.003 at +1; in A1, A2 or V1, V2) from the point along u, off the family
 * repeated m times (which satisfies the same condition of period m T),
 * and corrected on the hyperplane normal to it.  Then continued as
 * dps_cont_follow does (nnmcont's columns, A1 A2 the start's angles, then
 * apart, V1, V2: the start's velocities; apart as branch_apart says, 0 on
 * the family repeated; x[2] the period over the linear mode's, o->Eend
 * its end, ctl->note saying how it ended); it also ends where it comes
 * back (to 0.06 in A1, A2 or V1, V2, after going 0.24 away) to a point of
 * the family of the same type and p:q, or to its mirror image, at about m
 * times that point's period: "back at the family it splits off".
 * DPS_EPARAM for a row of type 1, or family 2 at +1; DPS_EBRANCH when the
 * critical vector has no part in the start's plane. */
dps_status dps_branch(const dps_rods *r, const dps_cont_opts *o, const dps_table *bif, size_t row, int family,
                      const dps_tol *tol, dps_control *ctl, dps_table **out);

/* One orbit as a branch lists it (branch_twin.c): E, period, then its
 * start (A1, A2, V1, V2); after them the same with its state half a
 * period on, the orbit's other end (at rest again, or through phi = psi
 * = 0 again).  dps_branch_keys: those 2 DPS_ORBIT_KEY numbers for rows
 * rows[0..n) of a dps_branch table t (rows NULL: rows 0 .. n - 1) into
 * keys[], in that order (CVODE over half a period each). */
#define DPS_ORBIT_KEY 6
dps_status dps_branch_keys(const dps_rods *r, const dps_tol *tol, dps_control *ctl, const dps_table *t,
                           const size_t *rows, size_t n, double *keys);
/* Whether b's row is a's orbit: at one E (to 1e-8) with one period, b's
 * start a's start or a's other end, to 1e-7 relative; with mirror, also
 * minus either (the mirror image S a, (phi, psi) -> -(phi, psi): another
 * orbit of the same E and period, one curve in a frequency-energy plot;
 * a branch that loops from its point to the point's mirror image traces
 * both, tester 8). */
int dps_branch_same_orbit(const double a[2 * DPS_ORBIT_KEY], const double b[2 * DPS_ORBIT_KEY], int mirror);
/* Whether b's row is the orbit of one of n keys (2 DPS_ORBIT_KEY each),
 * mirror as for dps_branch_same_orbit. */
int dps_branch_listed(const double *keys, size_t n, const double b[2 * DPS_ORBIT_KEY], int mirror);
/* Whether (A1, A2) is more than 0.12 from each of the points (A1, A2
 * pairs, points[2 i], points[2 i + 1]) and from their mirror images:
 * nearer, a branch may have stopped short of another's rows. */
int dps_branch_far(const double *points, size_t npoints, double A1, double A2);
/* The points (A1, A2 pairs into points[], room for 2 bif->nrows) of the
 * rows of dps_bif's table of row's type and p:q, row's own with them:
 * those a branch from row may join; their count. */
size_t dps_bif_points_like(const dps_table *bif, size_t row, double *points);

/* The columns of dps_branch's table past nnmcont's (family.h's DPS_FAM_NCOLS = 15). */
enum { DPS_BRANCH_APART = 15, DPS_BRANCH_V1, DPS_BRANCH_V2, DPS_BRANCH_NCOLS };

/* The columns of dps_bif's table. */
enum { DPS_BIF_A1, DPS_BIF_A2, DPS_BIF_E, DPS_BIF_OMEGA, DPS_BIF_TYPE, DPS_BIF_P, DPS_BIF_Q, DPS_BIF_RE,
       DPS_BIF_IM, DPS_BIF_ERR, DPS_BIF_NCOLS };

#endif
