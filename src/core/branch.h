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

/* The branch of brake orbits (at rest at t = 0 and T/2, branch_brake.h)
 * that splits off family o->mode at row `row` of dps_bif's table `bif`
 * (found with the same o): at a point of type 4 (-1) the orbits of period
 * 2T, at type 5 (p:q) those of period q T.  Predicted from the critical
 * Floquet vector: the direction (dA1, dA2) at rest with M^m (dA1, dA2, 0,
 * 0) = (dA1, dA2, 0, 0), m = 2 or q, the least singular vector of the
 * columns 1-2 of M^m - I; the seed is 0.03 (in A1, A2) from the point along it, off
 * the family repeated m times (which satisfies the brake condition of
 * period m T too), and corrected on the hyperplane normal to it.  Then
 * continued as dps_cont_follow does (nnmcont's columns, then apart: the
 * orbit's max |y(T/m) - y(0)| over max(|A1|, |A2|), 0 on the family
 * repeated; x[2] the period over the linear mode's, o->Eend its end,
 * ctl->note saying how it ended); it also ends where it comes back (to
 * 0.06 in A1, A2, after going 0.24 away) to a point of the family of the
 * same type and p:q, or to its mirror image -(A1, A2), at about m times
 * that point's period: "back at the family it splits off".
 * DPS_EPARAM for a row of another type; DPS_EBRANCH when the Floquet
 * vector has no part at rest (its branch passes phi = psi = 0 instead of
 * coming to rest: not a brake orbit). */
dps_status dps_branch(const dps_rods *r, const dps_cont_opts *o, const dps_table *bif, size_t row,
                      const dps_tol *tol, dps_control *ctl, dps_table **out);

/* The columns of dps_branch's table past nnmcont's (family.h's DPS_FAM_NCOLS = 15). */
enum { DPS_BRANCH_APART = 15, DPS_BRANCH_NCOLS };

/* The columns of dps_bif's table. */
enum { DPS_BIF_A1, DPS_BIF_A2, DPS_BIF_E, DPS_BIF_OMEGA, DPS_BIF_TYPE, DPS_BIF_P, DPS_BIF_Q, DPS_BIF_RE,
       DPS_BIF_IM, DPS_BIF_ERR, DPS_BIF_NCOLS };

#endif
