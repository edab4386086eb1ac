/* sun.h: every call of the core into SUNDIALS (internal), for SUNDIALS 6
 * and 7: CVODE for integrate.c, KINSOL for hb.c.  Each solver owns its
 * SUNContext (SUNDIALS asks for one per thread), hides N_Vector behind
 * plain arrays, and prints nothing: the core has no stdio, so a failure
 * comes back as a return flag, which dps_sun_flag_name names. */
#ifndef DPS_SUN_H
#define DPS_SUN_H

#include <stddef.h>

/* ---------------------------------------------------------------------------
 * CVODE: Adams with Newton iterations on a dense difference-quotient
 * Jacobian (design/SUNDIALS-6.4-NOTES.md, section 4.2), one root function.
 * ------------------------------------------------------------------------- */
typedef struct dps_cvode dps_cvode;

/* dy = f(y) for the solver's dim states; nonzero when dy is not finite
 * (recoverable: CVODE retries with a smaller step). */
typedef int (*dps_cvode_rhs)(const double *y, double *dy, void *ud);
/* The root function g(y); it must never be NaN (a NaN makes the 6.4.1
 * root iteration loop forever, LLNL/sundials #258). */
typedef double (*dps_cvode_root)(const double *y, void *ud);

/* A solver of dim states with tolerances rtol, atol, at most max_steps
 * steps in one dps_cvode_step call; NULL when out of memory or when
 * SUNDIALS refuses a setting. */
dps_cvode *dps_cvode_new(size_t dim, double rtol, double atol, long max_steps, dps_cvode_rhs f,
                         dps_cvode_root g, void *ud);
void dps_cvode_free(dps_cvode *cv);

/* The tolerances from the next restart on, the absolute one of each state
 * (dim values); 0, or a CVODE flag (< 0). */
int dps_cvode_tolerances(dps_cvode *cv, double rtol, const double *atol);

/* Restart at t = 0 from y0, the root sought in direction dir (-1: g
 * decreasing only, 0: either); 0, or a CVODE flag (< 0).  The counts of
 * dps_cvode_rhs_evals start again from 0. */
int dps_cvode_restart(dps_cvode *cv, const double *y0, int dir);

/* One CVode call toward tout, with tstop as the stop time (re-armed at
 * every call: in 6.4.1 a stop time reached exactly stays armed and blocks
 * the next call).  *t and y receive
 * where it stopped.  Returns 0 when it reached tout or tstop, 1 at a root,
 * or CVODE's flag (< 0) when it failed. */
int dps_cvode_step(dps_cvode *cv, double tout, double tstop, double *t, double *y);

/* The state where the last step stopped (the start after a restart). */
void dps_cvode_state(const dps_cvode *cv, double *y);

/* RHS evaluations since the last restart, those of the difference-quotient
 * Jacobian included. */
long dps_cvode_rhs_evals(const dps_cvode *cv);

/* ---------------------------------------------------------------------------
 * KINSOL: Newton with a line search on a dense Jacobian.
 * ------------------------------------------------------------------------- */
typedef struct dps_kinsol dps_kinsol;

/* F(u) for the solver's n unknowns; nonzero when F is not finite
 * (recoverable: the line search backs off). */
typedef int (*dps_kinsol_fn)(const double *u, double *F, void *ud);

typedef struct {
	double fnorm_tol;      /* stop when max |fscale F| is below this */
	double step_tol;       /* ... or the scaled step is below this */
	long max_setup_calls;  /* iterations between Jacobian updates */
	long max_iters;
	const double *constraints;  /* n values as KINSetConstraints (2: > 0, 0: none); may be NULL */
} dps_kinsol_opts;

/* NULL when out of memory or when SUNDIALS refuses a setting. */
dps_kinsol *dps_kinsol_new(size_t n, dps_kinsol_fn F, void *ud, const dps_kinsol_opts *o);
void dps_kinsol_free(dps_kinsol *k);

/* Newton from u (overwritten by the last iterate) with the scales uscale
 * and fscale (n values each).  KINSOL's flag: >= 0 converged (to fnorm_tol
 * or step_tol), < 0 failed; dps_kinsol_linesearch_stalled tells the flag
 * that also comes when u is already within rounding of the root. */
int dps_kinsol_solve(dps_kinsol *k, double *u, const double *uscale, const double *fscale);
int dps_kinsol_linesearch_stalled(int flag);

/* ---------------------------------------------------------------------------
 * The name of a return flag ("CV_TOO_MUCH_WORK", "KIN_LSETUP_FAIL"), copied
 * into buf (n bytes), which it returns.
 * ------------------------------------------------------------------------- */
typedef enum { DPS_SUN_CVODE, DPS_SUN_KINSOL } dps_sun_solver;
const char *dps_sun_flag_name(dps_sun_solver s, int flag, char *buf, size_t n);

#endif
