/* family.h: the one follower of the NNM families (internal to the core).
 * Pseudo-arclength continuation of a condition G(x) = 0 on x = (A1, A2,
 * T/T_lin) -- an orbit from rest at (A1, A2) of period T -- or on the
 * four unknowns (A1, A2, V2, T/T_lin) of the half-turn hook (extra),
 * given as a hook (dps_fam_residual), from a seed point and direction
 * (follow.c); and the
 * NNM families themselves, the quarter-period condition of quarter.h
 * followed from the linear mode (Eq. 16) (family.c).  dps_nnm_continue
 * (nnmcont, nnmfolds, fep) and dps_nnm (nnm, floquet, compare) are both
 * built on dps_family_follow, so they follow the same family and agree on
 * where it ends; a branch of another kind (issue 18: period 2T, or
 * switched onto at a bifurcation) brings its own residual and seed. */
#ifndef DPS_FAMILY_H
#define DPS_FAMILY_H

#include "core/continuation.h"

/* The most unknowns of a follower: x = (x[0] .. x[n - 1]), n = 3 or 4,
 * the last T/T_lin. */
#define DPS_FAM_NMAX 4

/* Why a family ended. */
typedef enum {
	DPS_FAM_ENERGY,      /* the energy reached Eend (default dps_levels_saddle) */
	DPS_FAM_PERIOD,      /* the period passed DPS_CONT_PERIOD_MAX linear periods */
	DPS_FAM_AMPLITUDE,   /* |A1| or |A2| came within 1e-3 of pi */
	DPS_FAM_HARMONIC,    /* phi or psi has most of its power above the fundamental */
	DPS_FAM_FOLD_A1,     /* (shooting) A1 turns back: the family folds in A1 */
	DPS_FAM_STEP,        /* no step of at least CONT_DS_MIN could be taken */
	DPS_FAM_LIMIT,       /* maxsteps steps taken */
	DPS_FAM_DONE,        /* (shooting) every requested A1 reached */
	DPS_FAM_MEETS        /* the hook's meets: it has come back to the family it split off */
} dps_fam_end;

/* Where and why it ended. */
typedef struct {
	dps_fam_end why;
	double x[DPS_FAM_NMAX];  /* the last point: A1, A2, (V2,) T/T_lin */
	double E;           /* its energy (Eq. 8) */
	int coord;          /* DPS_FAM_HARMONIC: 0 phi, 1 psi ... */
	int harmonic;       /* ... and the harmonic above the fundamental that carries most */
	size_t steps;       /* continuation steps taken */
	double err;         /* how far along the family a located end (FOLD_A1, HARMONIC)
	                     * may be from x (arclength in x); 0 for the others */
	double worst;       /* the largest error estimate of a row (relative, as Newton's test) */
	double worst_A1;    /* and its A1 */
	/* the largest residual of a row's characteristic polynomial at the
	 * trivial root, |z_trivial - 2| |z_2 - 2| / max(1, |z|)^2, z_2 the
	 * polynomial's other root (floquet.h): the error of its z is about
	 * that or more (0 without M) */
	double worst_trivial;
	/* requested values whose landing Newton did not converge (the note
	 * names them): an orbit at such a value may be missing */
	size_t missed;
} dps_fam_result;

/* The phrase for an end ("energy reached", ...): into buf, which it returns. */
const char *dps_fam_end_string(const dps_fam_result *e, char *buf, size_t n);

/* ctl->note (ctl may be NULL) made "NAME0 ends at E = .. (why); NAME1 ends
 * at E = .. (why)" of two ends, E to `digits` significant digits. */
void dps_fam_note_ends(dps_control *ctl, const char *const name[2], int digits, const dps_fam_result e[2]);

/* The amplitude of x: max(|A1|, |A2|), at most 1 (larger orbits keep
 * the tolerances asked). */
double dps_fam_scale(const double x[3]);

/* The sizes the tolerances and the tests of x are relative to, one per
 * coordinate: s[0] of phi, |A1|, s[1] of psi, |A2|, each at most 1 and at
 * least DPS_FAM_SCALE_FLOOR times dps_fam_scale (a coordinate at rest at 0
 * still moves).  One size for both would leave the smaller coordinate's
 * error uncontrolled: at mu = 1e-3, lambda = 1e3 psi is 667 times phi on
 * NNM1, and A2 came out 3e-8 wrong (tests/unit/extreme_test). */
#define DPS_FAM_SCALE_FLOOR 1e-6
void dps_fam_scales(const double x[3], double s[2]);

/* Samples of the first quarter period for the harmonic content: 4 x this
 * many per period resolve the harmonics up to 2 x this (an internal
 * resonance k:1 with k up to ~60). */
#define DPS_FAM_SAMPLES 32

/* The orbit of a point checked alone, over its period (run to T/2). */
typedef struct {
	double G[DPS_FAM_NMAX - 1];   /* the residual again (n - 1 values), from the run that gives the row */
	double p1[2];         /* of phi and psi: the fraction of the mean square in the fundamental */
	double q[2][DPS_FAM_SAMPLES + 1];  /* phi, psi at t_j = j T / (4 N), j = 0 .. N */
	double return_err;    /* max |y(T/2) + y(0)| of the four states (at rest at -y(0) at T/2) */
	double dE;            /* |E(T/2) - E(0)| */
} dps_fam_orbit;

/* The condition a family is followed on.  Each function returns 0, or -1
 * when its integration failed or was interrupted, with the status in *st
 * (left alone on success). */
typedef struct {
	void *ud;
	/* how far G may be off, relative to each coordinate's size
	 * (dps_fam_scales), at the tolerances it runs at: Newton's test cannot
	 * see it, and near a fold of the held coordinate it becomes the rows'
	 * error (follow.c, conditioned_err) */
	double err;
	/* 1 when every orbit of the family is symmetric under S: (phi, psi) ->
	 * -(phi, psi) half a period on, y(T/2) = S y(0) (the NNMs, quarter.h):
	 * then M = (S P)^2 with P = dy(T/2)/dy(0), and S P's own non-trivial
	 * pair at +-i is where M's passes -1 without leaving the unit circle
	 * (z = tr M - 2 only touches -2 there) */
	int symmetric;
	/* 0: x = (x[0], x[1], T/T_lin); 1: a fourth unknown, x = (A1, A2,
	 * V2, T/T_lin), the orbits from (A1, A2, 0, V2) (the half-turn hook
	 * of branch_brake.h, which has a start; the follower's table then has
	 * a 16th column, V2 = x[2]).  n = 3 + extra unknowns in all */
	int extra;
	/* G(x) (n - 1 values) and its Jacobian DG ((n - 1) x n, row-major, by
	 * x[0] .. x[n - 1]): the family is G = 0, its tangent the null vector
	 * of DG */
	int (*residual)(void *ud, const double *x, double *G, double *DG, dps_status *st);
	/* x's orbit checked alone: o->G from the run that gives the row (its
	 * correction is Newton's last), the fundamental's share p1 of phi and
	 * psi, the samples q, return_err and dE */
	int (*check)(void *ud, const double *x, dps_fam_orbit *o, dps_status *st);
	/* the harmonic above the fundamental that carries most of coordinate
	 * c's mean square in o (for the note of a DPS_FAM_HARMONIC end); NULL
	 * when check keeps p1 at 1, so that there is no such end */
	int (*overtone)(void *ud, const dps_fam_orbit *o, int c);
	/* NULL, or 1 when the family at the accepted point x has met another
	 * (a branch back at the family it split off): it ends there,
	 * DPS_FAM_MEETS */
	int (*meets)(void *ud, const double *x);
	/* NULL for orbits from rest at (A1, A2) (E from Eq. 8); else orbits
	 * that start in motion (the origin hook of branch_brake.h: velocities
	 * (V1, V2) through phi = psi = 0; the rotations of rotate.h): the start
	 * state y of x and dy = dy/d(x[0] .. x[n - 2]) (4 x (n - 1),
	 * row-major), from which the follower takes E, its gradient and the
	 * monodromy's start; with n = 3, x[0], x[1] are then velocities (no
	 * amplitude end, |x| < DPS_VELOCITY_MAX; the columns A1, A2 hold them,
	 * its notes say V1, V2); with n = 4 they are angles and x[2] the
	 * velocity */
	void (*start)(void *ud, const double *x, double y[4], double *dy);
} dps_fam_residual;

/* The start of x's orbit: (A1, A2, 0, 0) = (x[0], x[1], 0, 0) at rest,
 * or with origin (an origin hook) (0, 0, V1, V2) = (0, 0, x[0], x[1]). */
void dps_fam_start(int origin, const double x[3], double y[4]);

/* Where a follower starts: the point x near the family is corrected onto
 * it with x[hold] fixed (hold 0, 1, 2), or on the hyperplane through x
 * normal to t (hold < 0), and the family followed in the direction of t
 * (any length); below an amplitude of 1e-6, t is also taken as the
 * tangent there (the one from the Jacobian being noise at such sizes), as
 * it is for the linear mode (Eq. 16).  hold < n. */
typedef struct {
	double x[DPS_FAM_NMAX], t[DPS_FAM_NMAX];   /* n of each (the hook's) */
	int hold;
} dps_fam_seed;

/* The start of a follower: *out and *events (events may be NULL) set to
 * NULL, ctl reset (dps_control_begin), and the options checked: DPS_OK
 * when they suit a follower (mode 1 or 2, ds > 0 finite, maxsteps > 0, the
 * values at[] finite; shooting: by DPS_CONT_A1, at[] increasing and > 0),
 * *Eend then the energy it ends at (o->Eend or, when NAN,
 * dps_levels_saddle), in (Emin, Emax]; else DPS_EPARAM. */
dps_status dps_cont_begin(const dps_rods *r, const dps_cont_opts *o, int shooting, dps_control *ctl,
                          dps_table **out, dps_table **events, double *Eend);

/* Follow the family of res from seed as dps_nnm_continue documents (same
 * columns, events table and ctl->note; o->mode only names it), the period
 * of a point being x[n - 1] Tlin, with *end filled (end may be NULL) and
 * the rules of dps_family_follow when shooting.  DPS_ESOLVER (and no note)
 * when the seed cannot be corrected onto the family; nothing else returns
 * it.  DPS_EPARAM for an extra other than 0 or 1, or 1 without a start
 * or shooting. */
dps_status dps_cont_follow(const dps_rods *r, const dps_cont_opts *o, int shooting, double Tlin,
                           const dps_fam_seed *seed, const dps_fam_residual *res, const dps_tol *tol,
                           dps_control *ctl, dps_table **out, dps_table **events, dps_fam_result *end);

/* Follow family o->mode as dps_nnm_continue documents (same columns, same
 * events table, same ctl->note), with *end filled (end may be NULL): the
 * quarter-period condition (quarter.h) from the linear mode of Eq. (16)
 * at amplitude DPS_CONT_START, A1 held.  With shooting = 1 the rules of
 * dps_nnm: o->by is DPS_CONT_A1 with o->at sorted, increasing and > 0;
 * the first point is at A1 = min(at[0], the start amplitude) and is a row
 * when it is at[0]; each step that can reach the next at[] lands on it;
 * the family ends at its first fold in A1; no multipliers (stable, re1 ..
 * z are nan). */
dps_status dps_family_follow(const dps_rods *r, const dps_cont_opts *o, int shooting,
                             const dps_tol *tol, dps_control *ctl, dps_table **out,
                             dps_table **events, dps_fam_result *end);

/* The columns of the follower's table (dps_nnm_continue's). */
enum {
	DPS_FAM_A1, DPS_FAM_A2, DPS_FAM_OMEGA, DPS_FAM_PERIOD_COL, DPS_FAM_E, DPS_FAM_S, DPS_FAM_FOLD,
	DPS_FAM_STABLE, DPS_FAM_RE1, DPS_FAM_IM1, DPS_FAM_RE2, DPS_FAM_IM2, DPS_FAM_Z,
	DPS_FAM_RETURN_ERR, DPS_FAM_DE, DPS_FAM_NCOLS
};
/* and, for a hook with extra = 1, its x[2] (V2) */
#define DPS_FAM_V2 DPS_FAM_NCOLS

#endif
