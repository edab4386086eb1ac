/* continuation.h: pseudo-arclength continuation of the NNM families, with
 * their folds, stability changes and ends (follow.c, family.c).  Same
 * conventions as dps_core.h. */
#ifndef DPS_CONTINUATION_H
#define DPS_CONTINUATION_H

#include "core/dps_core.h"

/* Pseudo-arclength continuation of NNM family `mode` (1 or 2): orbits
 * from rest at (A1, A2) through phi = psi = 0 at T/4 (the quarter-period
 * condition of dps_nnm; by the symmetries of Eqs. (6)-(7) such an orbit is
 * at rest at -(A1, A2) at T/2 and back at T), in the unknowns (A1, A2,
 * T / T_lin), from the linear mode (Eq. 16) at amplitude DPS_CONT_START.
 * Newton's Jacobian is the quarter-period sensitivity from the variational
 * equations; predictor along the tangent bent by the last point's
 * curvature, arclength corrector, step halved on failure and grown after
 * easy corrections, so folds in A1, A2 or E are passed.  Each accepted
 * point gets its Floquet multipliers over the full period and the harmonic
 * content of its first quarter. */
typedef enum {
	DPS_CONT_STEPS,   /* every accepted continuation point */
	DPS_CONT_A1,      /* land exactly on A1 = at[i] wherever the family crosses it */
	DPS_CONT_A2,
	DPS_CONT_E
} dps_cont_by;

typedef struct {
	int mode;            /* 1 or 2 */
	dps_cont_by by;
	const double *at;    /* values of A1, A2 or E to land on (by != DPS_CONT_STEPS) */
	size_t nat;
	double Eend;         /* stop at this energy (NAN: dps_levels_saddle, Eqs. 11-12) */
	double ds;           /* first arclength step (> 0; the commands' at most DPS_CONT_DS_MAX) */
	size_t maxsteps;     /* bound on the continuation steps */
	/* 0, or record in the events table where the non-trivial multipliers
	 * are exp(+-2 pi i p/q), 3 <= q <= qmax (kind DPS_CONT_EV_RESONANCE),
	 * and, on a family of orbits symmetric under (phi, psi) -> -(phi, psi)
	 * half a period on (the NNMs), where they pass -1 on the unit circle
	 * (kind DPS_CONT_EV_DOUBLING); at most DPS_CONT_QMAX */
	int qmax;
	/* 0: Eend at most Emax (Eq. 10); 1: any finite Eend above Emin (the
	 * rotations of both rods, which live above Emax) */
	int above_emax;
} dps_cont_opts;

#define DPS_CONT_QMAX 12

#define DPS_CONT_START 1e-3
/* The family counts as ending at a separatrix when T exceeds this many
 * linear periods (the period grows like log at a saddle connection). */
#define DPS_CONT_PERIOD_MAX 20.0
/* The largest arclength step: a step grows after easy corrections up to
 * this, and the commands take no first step ds above it. */
#define DPS_CONT_DS_MAX 0.1

/* The kinds of the events table (its column kind). */
typedef enum {
	DPS_CONT_EV_END = 0,            /* the last point of the family */
	DPS_CONT_EV_FOLD_A1 = 1,        /* a fold in A1, A2, E: its derivative along the family */
	DPS_CONT_EV_FOLD_A2 = 2,        /* changes sign */
	DPS_CONT_EV_FOLD_E = 3,
	DPS_CONT_EV_UNSTABLE_PLUS = 4,  /* the non-trivial Floquet pair leaves the unit circle */
	DPS_CONT_EV_UNSTABLE_MINUS = 5, /* through +1, -1 */
	DPS_CONT_EV_STABLE_PLUS = 6,    /* it returns through +1, -1 */
	DPS_CONT_EV_STABLE_MINUS = 7,
	DPS_CONT_EV_RESONANCE = 8,      /* the pair at exp(+-2 pi i p/q), q >= 3 (qmax) */
	DPS_CONT_EV_DOUBLING = 9        /* the pair passes -1 on the unit circle (qmax) */
} dps_cont_event_kind;
/* The columns of the events table: p, q the multiplier exp(2 pi i p/q) of
 * the event (0, 1 at +1, 1, 2 at -1; 0, 0 for a fold or the end). */
enum { DPS_CONT_EV_KIND, DPS_CONT_EV_A1, DPS_CONT_EV_A2, DPS_CONT_EV_E, DPS_CONT_EV_OMEGA, DPS_CONT_EV_ERR,
       DPS_CONT_EV_P, DPS_CONT_EV_Q, DPS_CONT_EV_NCOLS };

/* Columns A1 A2 omega period E s fold stable re1 im1 re2 im2 z return_err
 * dE: s the arclength, fold the number of folds of the output parameter
 * (A1 for DPS_CONT_STEPS) passed before the point, stable and the
 * non-trivial multipliers as in dps_floquet, return_err = max |y(T/2) +
 * y(0)| (the return over the period, checked at T/2 by the orbit's
 * symmetry: quarter.c), dE = |E(T/2) - E(0)|.  ctl->note lists the folds and stability
 * changes (first few) and why the family ended: "energy reached" (Eend),
 * "period blow-up near a separatrix", "amplitude reached pi", "phi (or
 * psi) has most power in overtones (mostly harmonic k)" (the fundamental
 * keeps less than half of its mean square: no longer a normal mode, an
 * internal resonance k:1 or a light coordinate driven by the other's
 * harmonics; located where it keeps half), "step too small" (the family
 * lost), "step limit"; and rows good to less than 1e-10.  A family that
 * ends before Eend is still DPS_OK: the end is part of the result.
 * If fold_out is not NULL it receives a table (kind A1 A2 E omega err p q):
 * kind 1, 2, 3 for a fold in A1, A2, E (a sign change of its derivative
 * along the family, located by regula falsi on it, each tangent from the
 * Jacobian at its own point), kind 4 and 5 where the non-trivial pair
 * leaves the unit circle through +1 or -1, kind 6 and 7 where it returns
 * (through +1, -1), kinds 8 and 9 as qmax asks, and kind 0 the end
 * (dps_cont_event_kind); err is how far along the family
 * (arclength in x) the event may be from its row: the noise of its
 * function (from a second correction started 1e-7 away) over its slope,
 * or the last bracket; 0 for an end that is not located (the last point,
 * or the landing on Eend). */
dps_status dps_nnm_continue(const dps_rods *r, const dps_cont_opts *o, const dps_tol *tol,
                            dps_control *ctl, dps_table **out, dps_table **fold_out);
/* An event located only to more than this arclength (its err) is named in
 * ctl->note: its A1 .. omega are off by about err times their rates along
 * the family. */
#define DPS_CONT_EVENT_ERR 1e-9

#endif
