/* dps_core.h: the whole public API of the numerical core.
 * The core knows nothing of text, terminals or the language: every function
 * returns a dps_status and fills caller-owned results.  Equation numbers are
 * those of "Normal modes of a double pendulum at low energy levels". */
#ifndef DPS_CORE_H
#define DPS_CORE_H

#include <signal.h>
#include <stddef.h>

#include "core/table.h"

/* pi, since M_PI is not ISO C (-std=c11 hides it without _DEFAULT_SOURCE). */
#define DPS_PI 3.14159265358979323846

/* Status codes; dps_status_string() gives each a lower-case phrase. */
typedef enum {
	DPS_OK = 0,
	DPS_EPARAM,        /* mu, lambda, tolerance or argument out of range / not finite */
	DPS_EENERGY,       /* E outside [Emin, Emax] */
	DPS_ENOPHI0,       /* no phi0 in [0, pi] gives energy E at rest with this psi0 */
	DPS_EINTEGRATOR,   /* the integrator failed (see dps_control.t_reached) */
	DPS_EINTERRUPTED,  /* the caller's interrupt flag was raised */
	DPS_ENOMEM,        /* allocation failed or a size limit was exceeded */
	DPS_ENOROOT,       /* no root where one was sought */
	DPS_EBRANCH,       /* a branch ended before the last requested point */
	DPS_ESOLVER,       /* a nonlinear solve (KINSOL) failed */
	DPS_NSTATUS
} dps_status;

const char *dps_status_string(dps_status s);

/* The rods: mu = m2/m1, lambda = l2/l1 (Eq. 5). */
typedef struct {
	double mu;
	double lambda;
} dps_rods;

/* DPS_OK when both are finite and > 0, else DPS_EPARAM. */
dps_status dps_rods_check(const dps_rods *r);

/* State y = (phi, psi, dphi, dpsi) in non-dimensional time tau (Eq. 5). */
enum { DPS_PHI = 0, DPS_PSI = 1, DPS_DPHI = 2, DPS_DPSI = 3, DPS_NSTATE = 4 };

/* Eqs. (6)-(7) as a first-order system, the 2x2 mass matrix solved in
 * closed form (its determinant lambda(12mu+4-9mu cos^2) never vanishes). */
void dps_rhs(const dps_rods *r, const double y[4], double dy[4]);

/* E = (T + V)/(m1 g l1), Eqs. (1)-(2) non-dimensional; at rest it is Eq. (8). */
double dps_energy(const dps_rods *r, const double y[4]);

/* Eqs. (9)-(12). */
typedef struct {
	double Emin, Esep, Es, Emax;
} dps_levels;
void dps_levels_of(const dps_rods *r, dps_levels *lv);

/* phi0 in [0, pi] with Eq. (8) equal to E for this psi0 (at rest).
 * DPS_EENERGY when E is outside [Emin, Emax], DPS_ENOPHI0 when no phi0 exists. */
dps_status dps_phi0_from_energy(const dps_rods *r, double E, double psi0, double *phi0);

/* Linear normal modes, Eqs. (13)-(16): omega[0] < omega[1], ratio[k] = A2/A1. */
typedef struct {
	double omega[2];
	double ratio[2];
} dps_linear;
void dps_linear_modes(const dps_rods *r, dps_linear *lm);

/* ---------------------------------------------------------------------------
 * Long work: tolerances, interruption and progress, all owned by the caller.
 * ------------------------------------------------------------------------- */
typedef struct {
	double rtol;   /* relative tolerance of the integrator */
	double atol;   /* absolute tolerance of the integrator */
} dps_tol;

/* At 1e-13 CVODE Adams keeps |E(t) - E(0)| near 1e-11 over t = 1000 for
 * regular motion (2e-11 at phi0 = 1, psi0 = 1.2); 1e-12 gave 1.2e-10. */
#define DPS_RTOL_DEFAULT 1e-13
#define DPS_ATOL_DEFAULT 1e-13

/* The integrators (dps_control.integrator).  DOP853 (Hairer's explicit
 * Runge-Kutta 8(5,3) with its dense output of order 7, events located on
 * that output) is about 2-4x faster than CVODE for these 4 states, where
 * SUNDIALS' per-step overhead dominates; CVODE Adams (Newton, dense) stays
 * selectable.  DPS_INTEGRATOR_DEFAULT is DOP853; the core reads no
 * environment (dps's main reads DPS_INTEGRATOR and passes it down). */
typedef enum {
	DPS_INTEGRATOR_DEFAULT = 0,
	DPS_INTEGRATOR_DOP853,
	DPS_INTEGRATOR_CVODE
} dps_integrator;

/* Most threads an analysis uses (dps_control.threads). */
#define DPS_THREADS_MAX 64

typedef struct dps_control {
	const volatile sig_atomic_t *interrupt;  /* polled; nonzero stops the work */
	/* called now and then with work done out of total; may be NULL */
	void (*progress)(void *ud, size_t done, size_t total);
	void *ud;
	/* filled on return */
	double t_reached;       /* time reached when an integration failed or was stopped */
	long rhs_evals;         /* right-hand-side evaluations spent (accumulated) */
	char note[160];         /* why a branch ended, etc.; "" when nothing to say */
	/* Set by the caller (last, so that older initializers keep their
	 * meaning); 0 means the default.  integrator: a dps_integrator.
	 * threads: how many threads poincare and fscan spread their orbits or
	 * points over; 0 takes the number of online processors (at most
	 * DPS_THREADS_MAX; dps's main reads DPS_THREADS and passes it down).  The
	 * results do not depend on it: each orbit or point is computed alone,
	 * from a fresh start, and the rows are put back in order.  progress is
	 * called from the calling thread only. */
	int integrator;
	int threads;
} dps_control;

/* ---------------------------------------------------------------------------
 * Analyses.  Each fills a table whose first columns are those of
 * design/LANGUAGE.md; the caller owns and frees it (dps_table_free).
 * ------------------------------------------------------------------------- */

/* Columns t phi psi dphi dpsi E; rows at t = 0, dt, 2 dt, ..., and tend
 * itself.  DPS_EPARAM unless tend >= 0 and dt > 0; DPS_ENOMEM when the rows
 * would exceed DPS_TABLE_MAX_CELLS (checked first).  On DPS_EINTEGRATOR or
 * DPS_EINTERRUPTED *out holds the rows computed before ctl->t_reached. */
dps_status dps_simulate(const dps_rods *r, const double y0[4], double tend, double dt,
                        const dps_tol *tol, dps_control *ctl, dps_table **out);

/* The bound on tau searched by fscan and nnm: DPS_TAU_MAX_PERIODS linear
 * periods of the slowest mode, 2 pi/omega1 each (Eq. 15).  A quarter period
 * of an NNM is far below it at the amplitudes of the paper. */
#define DPS_TAU_MAX_PERIODS 2.0
double dps_tau_max(const dps_rods *r);

/* Start (A1, A2) at rest; tau = first time > 0 with phi = psi, f = phi(tau).
 * *f = *tau = NAN (status DPS_OK) when no crossing happens before dps_tau_max. */
dps_status dps_fscan_point(const dps_rods *r, double A1, double A2, const dps_tol *tol,
                           dps_control *ctl, double *f, double *tau);
/* Columns A2 f tau, one row per A2 (n >= 1). */
dps_status dps_fscan(const dps_rods *r, double A1, const double *A2, size_t n,
                     const dps_tol *tol, dps_control *ctl, dps_table **out);

/* NNM branch of linear mode `mode` (1 or 2) by shooting on Eqs. (6)-(7),
 * followed along A1[0..n) (each finite, nonzero, |A1| < pi).  Columns
 * A1 A2 omega period, then E (energy of the orbit), return_err (largest
 * |y(period) - y(0)| of the four states) and dE (|E(period) - E(0)|).
 * A2 is sought within |p|/2 of the prediction p (the linear mode b A1 at
 * the first point, then extrapolated linearly in A1); where none is found
 * the step in A1 is halved (up to 16 solves per point, down to 1/64 of the
 * step; the points in between are not output).  The quarter period
 * is the first phi = psi crossing as in Fig. 4, or the first phi = 0
 * crossing (f = psi there) when p/A1 is within 0.5 of 1 and phi - psi is
 * ill-conditioned.  When the branch ends early (no root near p, a jump of
 * f instead of a root, an orbit that does not close to 1e-7), returns
 * DPS_EBRANCH with the rows found and ctl->note saying where and why
 * (DPS_EINTERRUPTED also keeps the rows found). */
dps_status dps_nnm(const dps_rods *r, int mode, const double *A1, size_t n,
                   const dps_tol *tol, dps_control *ctl, dps_table **out);

/* Poincare section at energy E: for each psi0, phi0 = dps_phi0_from_energy,
 * at rest; a point (psi, dpsi) at each dphi = 0 crossing from + to -, t > 0,
 * `crossings` points per orbit.  Columns orbit psi dpsi, then t phi E dphi
 * (orbit is the 1-based index of psi0; E and dphi at the point check the
 * integration).  A psi0 without phi0 fails the whole call before any work,
 * with its status (DPS_EENERGY, DPS_ENOPHI0) and ctl->note naming it.  Each
 * orbit is integrated at most to t = crossings * 20 * 2 pi/omega1; one that
 * gets there with fewer points keeps them, and ctl->note says so.
 * DPS_EINTERRUPTED and DPS_EINTEGRATOR also keep the points found. */
dps_status dps_poincare(const dps_rods *r, double E, const double *psi0, size_t n,
                        size_t crossings, const dps_tol *tol, dps_control *ctl,
                        dps_table **out);

#endif
