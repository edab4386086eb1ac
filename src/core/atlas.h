/* atlas.h: atlases over the rods (issue 17): for each (mu, lambda, mode)
 * cell, the linear modes (Eqs. 15-16), how the NNM family ends, where it
 * first folds in A1 and where its Floquet stability first changes, from
 * the one follower of the families (family.h, as nnmcont and nnmfolds).
 * Same conventions as dps_core.h. */
#ifndef DPS_ATLAS_H
#define DPS_ATLAS_H

#include "core/dps_core.h"

typedef struct {
	double mu, lambda;   /* the rods (Eq. 5), in [DPS_RODS_MIN, DPS_RODS_MAX] */
	int mode;            /* 1 or 2 */
} dps_atlas_cell;

/* How a cell's family ends (column end).  A cell that cannot be computed
 * is a row too, with its reason (FAILED_*) and nan where it has nothing. */
typedef enum {
	DPS_ATLAS_FAILED_START = 0,   /* Newton found no orbit at the linear mode */
	DPS_ATLAS_SEPARATRIX = 1,     /* reached the lower separatrix energy (Eqs. 11-12) */
	DPS_ATLAS_PERIOD = 2,         /* period over DPS_CONT_PERIOD_MAX linear periods */
	DPS_ATLAS_RESONANCE = 3,      /* phi or psi mostly in an overtone: internal resonance k:1 */
	DPS_ATLAS_AMPLITUDE = 4,      /* an amplitude reached pi */
	DPS_ATLAS_LOST = 5,           /* no step of the follower converged: the family is lost */
	DPS_ATLAS_STEPS = 6,          /* maxsteps taken */
	DPS_ATLAS_FAILED_INTEGRATOR = 7,
	DPS_ATLAS_NEND
} dps_atlas_end;

/* A phrase for an end code ("separatrix energy", ...). */
const char *dps_atlas_end_string(dps_atlas_end e);

/* The columns of the atlas. */
enum {
	DPS_ATLAS_MU, DPS_ATLAS_LAMBDA, DPS_ATLAS_MODE,
	DPS_ATLAS_OMEGA1, DPS_ATLAS_OMEGA2, DPS_ATLAS_RHO,   /* Eq. (15); rho = omega2/omega1 */
	DPS_ATLAS_B,                                          /* A2/A1 of the mode, Eq. (16) */
	DPS_ATLAS_END, DPS_ATLAS_K,                           /* dps_atlas_end; the overtone k of RESONANCE */
	DPS_ATLAS_A1_END, DPS_ATLAS_E_END,                    /* the last point of the family */
	DPS_ATLAS_A1_FOLD, DPS_ATLAS_E_FOLD,                  /* its first fold in A1 (where nnm stops) */
	DPS_ATLAS_A1_STAB, DPS_ATLAS_E_STAB, DPS_ATLAS_MULT,  /* first stability change, through +1 or -1 */
	DPS_ATLAS_ERR,
	DPS_ATLAS_P, DPS_ATLAS_Q,                             /* the p:q resonance near rho (dps_resonance_near) */
	DPS_ATLAS_CHAOS,                                      /* the chaotic share of the seeds (dps_atlas_opts) */
	DPS_ATLAS_NCOLS
};
extern const char *const dps_atlas_columns[DPS_ATLAS_NCOLS];

/* The p:q resonances looked for: p, q >= 1, p + q at most this. */
#define DPS_RESONANCE_ORDER 10

/* The lowest-order p:q near a frequency ratio rho > 0: of the p:q with p,
 * q >= 1 and p + q <= DPS_RESONANCE_ORDER whose ratio p/q is within
 * restol * rho of rho, the one of the smallest p + q (so p and q have no
 * common factor), of two the nearer to rho, of two as near the smaller p.
 * 1 with *p, *q set, or 0 when there is none. */
int dps_resonance_near(double rho, double restol, int *p, int *q);

typedef struct {
	double ds;           /* the follower's first step, as dps_cont_opts */
	size_t maxsteps;
	double restol;       /* dps_resonance_near's, for p q; >= 0 */
	/* The chaos column: the share of the orbits from rest at (chaos_E[i],
	 * chaos_psi0[j]) that have a phi0 (Eq. 8) whose largest Lyapunov
	 * exponent over chaos_tend (dps_lyapunov, the same orbits) is above
	 * chaos_min; nan with nchaos_E = 0, or when no seed has a phi0 */
	const double *chaos_E, *chaos_psi0;
	size_t nchaos_E, nchaos_psi0;
	double chaos_tend, chaos_min;
	/* May be NULL: each cell's row as it is done, one call at a time, in
	 * the order the cells finish (parallel.h's done); nonzero stops the
	 * atlas (DPS_EINTERRUPTED) */
	int (*row_done)(void *ud, size_t cell, const double row[DPS_ATLAS_NCOLS]);
	void *ud;
} dps_atlas_opts;

/* One row per cell, in the order of cells[0..n), whatever the threads
 * (ctl->threads) that compute them.  A row: mu lambda mode, omega1 omega2
 * of Eq. (15) and rho = omega2/omega1, b = A2/A1 of the mode (Eq. 16);
 * the family of the mode followed as dps_nnm_continue (by steps, to the
 * lower separatrix energy) ends for reason `end` at (A1_end, E_end), k
 * the overtone of a RESONANCE end (else nan); (A1_fold, E_fold) its first
 * fold in A1 (event kind 1: where dps_nnm, which cannot pass it, ends;
 * nan when none); (A1_stab, E_stab) the first change of its Floquet
 * stability (kinds 4-7), mult +1 or -1 the multiplier the non-trivial
 * pair passes (nan when none); err the largest of those events' err
 * (continuation.h) and of the family's row error estimate (row_err);
 * p, q the resonance near rho (nan, nan when none), chaos as the options
 * say (nan when the Lyapunov map of its rods fails).
 * DPS_EPARAM for a cell with rods out of range or a mode not 1 or 2, or
 * bad options; DPS_ENOMEM past DPS_TABLE_MAX_CELLS; DPS_EINTERRUPTED
 * (with the rows of the cells before the first one stopped) when the
 * interrupt flag is raised or row_done says stop. */
dps_status dps_atlas(const dps_atlas_cell *cells, size_t n, const dps_atlas_opts *o, const dps_tol *tol,
                     dps_control *ctl, dps_table **out);

#endif
