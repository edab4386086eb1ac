/* family.h: the one follower of the NNM families (internal to the core).
 * Pseudo-arclength continuation of the quarter-period condition
 * (quarter.h) from the linear mode (Eq. 16); dps_nnm_continue (nnmcont,
 * nnmfolds, fep) and dps_nnm (nnm, floquet, compare) are both built on it,
 * so they follow the same family and agree on where it ends. */
#ifndef DPS_FAMILY_H
#define DPS_FAMILY_H

#include "core/beyond.h"

/* Why a family ended. */
typedef enum {
	DPS_FAM_ENERGY,      /* the energy reached Eend (default dps_levels_saddle) */
	DPS_FAM_PERIOD,      /* the period passed DPS_CONT_PERIOD_MAX linear periods */
	DPS_FAM_AMPLITUDE,   /* |A1| or |A2| came within 1e-3 of pi */
	DPS_FAM_HARMONIC,    /* phi or psi has most of its power above the fundamental */
	DPS_FAM_FOLD_A1,     /* (shooting) A1 turns back: the family folds in A1 */
	DPS_FAM_STEP,        /* no step of at least CONT_DS_MIN could be taken */
	DPS_FAM_LIMIT,       /* maxsteps steps taken */
	DPS_FAM_DONE         /* (shooting) every requested A1 reached */
} dps_fam_end;

/* Where and why it ended. */
typedef struct {
	dps_fam_end why;
	double x[3];        /* the last point: A1, A2, T/T_lin */
	double E;           /* its energy (Eq. 8) */
	int coord;          /* DPS_FAM_HARMONIC: 0 phi, 1 psi ... */
	int harmonic;       /* ... and the harmonic above the fundamental that carries most */
	size_t steps;       /* continuation steps taken */
	double err;         /* how far along the family a located end (FOLD_A1, HARMONIC)
	                     * may be from x (arclength in x); 0 for the others */
	double worst;       /* the largest error estimate of a row (relative, as Newton's test) */
	double worst_A1;    /* and its A1 */
} dps_fam_result;


/* The phrase for an end ("energy reached", ...): into buf, which it returns. */
const char *dps_fam_end_string(const dps_fam_result *e, char *buf, size_t n);

/* Follow family o->mode as dps_nnm_continue documents (same columns, same
 * events table, same ctl->note), with *end filled (end may be NULL).  With
 * shooting = 1 the rules of dps_nnm: o->by is DPS_CONT_A1 with o->at
 * sorted, increasing and > 0; the first point is at A1 = min(at[0], the
 * start amplitude) and is a row when it is at[0]; each step that can
 * reach the next at[] lands on it; the family ends at its first fold in
 * A1; no multipliers (stable, re1 .. z are nan). */
dps_status dps_family_follow(const dps_rods *r, const dps_cont_opts *o, int shooting,
                             const dps_tol *tol, dps_control *ctl, dps_table **out,
                             dps_table **events, dps_fam_result *end);

/* The columns of the follower's table (dps_nnm_continue's). */
enum {
	DPS_FAM_A1, DPS_FAM_A2, DPS_FAM_OMEGA, DPS_FAM_PERIOD_COL, DPS_FAM_E, DPS_FAM_S, DPS_FAM_FOLD,
	DPS_FAM_STABLE, DPS_FAM_RE1, DPS_FAM_IM1, DPS_FAM_RE2, DPS_FAM_IM2, DPS_FAM_Z,
	DPS_FAM_RETURN_ERR, DPS_FAM_DE, DPS_FAM_NCOLS
};

#endif
