/* dps_core.h: the public API of the numerical core for the model and the
 * paper's analyses; the others have headers of their own beside it:
 * approx.h (Lindstedt-Poincare, harmonic balance), floquet.h (Jacobian,
 * monodromy, Floquet multipliers), continuation.h (the NNM families
 * continued), frequency_energy.h, lyapunov.h.  The core knows nothing of
 * text, terminals or the language: every function returns a dps_status and
 * fills caller-owned results.  Equation numbers are those of "Normal modes
 * of a double pendulum at low energy levels". */
#ifndef DPS_CORE_H
#define DPS_CORE_H

#include <signal.h>
#include <stddef.h>

#include "core/table.h"

/* pi, since M_PI is not ISO C (-std=c11 hides it without _DEFAULT_SOURCE). */
#define DPS_PI 3.14159265358979323846

/* The limits the core holds its callers to are these constants, for a
 * caller to check against and to quote (help's "limits"): DPS_TABLE_MAX_CELLS
 * (table.h), DPS_RODS_MIN and DPS_RODS_MAX, DPS_ANGLE_MAX and
 * DPS_VELOCITY_MAX, DPS_THREADS_MAX (below), DPS_CONT_DS_MAX
 * (continuation.h), DPS_HB_MAX_HARMONICS (approx.h); amplitudes stay
 * below DPS_PI. */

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

/* The rods dps is checked on: mu and lambda from 1e-3 to 1e3, where
 * model_test holds Eqs. (15)-(16) to the eigenproblem det(K - w^2 M) = 0
 * (worst 1e-12 relative).  Far outside, the model loses its digits: at
 * mu = 1e300 omega1 underflows to 0 and omega2 overflows to inf. */
#define DPS_RODS_MIN 1e-3
#define DPS_RODS_MAX 1e3

/* DPS_OK when both are in [DPS_RODS_MIN, DPS_RODS_MAX], else DPS_EPARAM. */
dps_status dps_rods_check(const dps_rods *r);

/* State y = (phi, psi, dphi, dpsi) in non-dimensional time tau (Eq. 5). */
enum { DPS_PHI = 0, DPS_PSI = 1, DPS_DPHI = 2, DPS_DPSI = 3, DPS_NSTATE = 4 };

/* Eqs. (6)-(7) as a first-order system, the 2x2 mass matrix solved in
 * closed form (its determinant lambda(12mu+4-9mu cos^2) never vanishes). */
void dps_rhs(const dps_rods *r, const double y[4], double dy[4]);

/* E = (T + V)/(m1 g l1), Eqs. (1)-(2) non-dimensional; at rest it is Eq. (8). */
double dps_energy(const dps_rods *r, const double y[4]);
/* grad E of dps_energy at y (Eqs. 1-2), d/d(phi, psi, dphi, dpsi). */
void dps_energy_gradient(const dps_rods *r, const double y[4], double g[4]);

/* The starting states dps trusts: angles within DPS_ANGLE_MAX rad and
 * velocities within DPS_VELOCITY_MAX.  An angle x is only known to about
 * |x| 1e-16, and the integrator holds it to rtol |x|: measured, phi0 = 0.5 +
 * 2 pi k follows the orbit of k = 0 to 1.3e-12 over tau = 100 for k = 100,
 * to 1.4e-10 for k = 1e4, and at phi0 = 1e300 phi cannot move at all.  The
 * velocities are checked against the long-double reference up to 1e3. */
#define DPS_ANGLE_MAX 1e3
/* The smallest nonzero amplitude A1 the NNM commands take: below it A1^2
 * (the size of the nonlinear terms relative to A1) underflows and the
 * orbit is the linear mode of Eq. (16) to every digit anyway (at 1e-320 A1
 * itself has lost its digits to subnormal numbers). */
#define DPS_AMPLITUDE_MIN 1e-150
#define DPS_VELOCITY_MAX 1e3

/* x as an angle in (-pi, pi]. */
double dps_angle_wrap(double x);

/* Eqs. (9)-(12). */
typedef struct {
	double Emin, Esep, Es, Emax;
} dps_levels;
void dps_levels_of(const dps_rods *r, dps_levels *lv);
/* The first separatrix met from Emin: the lower of the two saddles,
 * Esep (Eq. 11) or, when lambda mu > 2 mu + 1, Es (Eq. 12).  Below it the
 * motion stays in the well around the centre (0, 0) (Fig. 2); the NNM
 * families end there unless asked to go on. */
double dps_levels_saddle(const dps_levels *lv);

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
	char note[256];         /* why a branch ended, etc.; "" when nothing to say */
	/* The NNM family followers (nnm, floquet, nnmcont, fep): the largest
	 * relative error estimate of a returned row (Newton's last correction,
	 * relative to the amplitude) and that row's A1 (NAN where the rows have
 * no A1: rotate's); 0 when none. */
	double row_err, row_err_A1;
	/* and the largest floor on the error of a returned row's z (family.h's
	 * worst_trivial, relative to max(1, |z|)); 0 when none */
	double z_err;
	/* Set by the caller (last, so that older initializers keep their
	 * meaning); 0 means the default.  integrator: a dps_integrator.
	 * threads: how many threads poincare, fscan and lyapunov spread their
	 * orbits, points or cells over; 0 takes the number of online processors (at most
	 * DPS_THREADS_MAX; dps's main reads DPS_THREADS and passes it down).  The
	 * results do not depend on it: each orbit, point or cell is computed alone,
	 * from a fresh start, and the rows are put back in order.  progress is
	 * called from the calling thread only. */
	int integrator;
	int threads;
	/* Set by the caller, NULL for none: an analysis that streams
	 * (dps_simulate, dps_poincare_seeded) hands its rows to row_sink as
	 * computed instead of keeping them (table.h's sink, with row_sink_ud),
	 * and the table it returns has the columns, streamed rows and no
	 * data. */
	int (*row_sink)(void *ud, const dps_table *t, const double *row);
	void *row_sink_ud;
} dps_control;

/* Rows whose error estimate (dps_control.row_err) is above this are
 * known to fewer than the 10 significant digits tables print: the caller
 * says so.  It happens where the quarter-period condition is so
 * ill-conditioned that the integration's rounding noise shows. */
#define DPS_ROW_ERR_WARN 1e-10

/* v and w in the fewest significant digits, at least min (1 .. 17), at
 * which they read differently (17 when they are equal): a note or a
 * message that names a value next to a limit can tell them apart ("mu =
 * 1000.0000001 is outside [0.001, 1000]", not "mu = 1000").  Into bv and
 * bw (DPS_NUM_CHARS bytes each). */
#define DPS_NUM_CHARS 32
void dps_num_pair(double v, double w, int min, char bv[DPS_NUM_CHARS], char bw[DPS_NUM_CHARS]);

/* ---------------------------------------------------------------------------
 * Analyses.  Each fills a table whose first columns are those of
 * design/LANGUAGE.md; the caller owns and frees it (dps_table_free).
 * ------------------------------------------------------------------------- */

/* Columns t phi psi dphi dpsi E; rows at t = 0, dt, 2 dt, ..., and tend
 * itself.  DPS_EPARAM unless tend >= 0, dt > 0, the angles of y0 within
 * DPS_ANGLE_MAX and its velocities within DPS_VELOCITY_MAX; DPS_ENOMEM when
 * the rows would exceed DPS_TABLE_MAX_CELLS (checked first).  With conserve
 * set, DOP853 projects each step back onto the energy of y0 (dop853.h):
 * |E(t) - E(0)| stays below 1e-10 over tau = 1e4 at the default tolerances
 * (measured at most 1.1e-11, from the dense output between steps), where
 * without it E drifts by about 1e-13 per unit time, and with CVODE, which
 * cannot project, by up to 3e-12 per unit time.  ctl->note tells when phi or psi passes
 * DPS_ANGLE_MAX.  On DPS_EINTEGRATOR or DPS_EINTERRUPTED *out holds the rows
 * computed before ctl->t_reached.  With ctl->row_sink the rows are streamed
 * (up to DPS_TABLE_MAX_STREAMED of them, DPS_ENOMEM past it), none kept;
 * the sink's refusal stops the run with DPS_EINTERRUPTED. */
dps_status dps_simulate(const dps_rods *r, const double y0[4], double tend, double dt, int conserve,
                        const dps_tol *tol, dps_control *ctl, dps_table **out);

/* The bound on tau searched by fscan: DPS_TAU_MAX_PERIODS linear periods
 * of the slowest mode, 2 pi/omega1 each (Eq. 15).  A quarter period of an
 * NNM is far below it at the amplitudes of the paper. */
#define DPS_TAU_MAX_PERIODS 2.0
double dps_tau_max(const dps_rods *r);

/* Start (A1, A2) at rest; tau = first time > 0 with phi = psi, f = phi(tau).
 * *f = *tau = NAN (status DPS_OK) when no crossing happens before dps_tau_max. */
dps_status dps_fscan_point(const dps_rods *r, double A1, double A2, const dps_tol *tol,
                           dps_control *ctl, double *f, double *tau);
/* Columns A2 f tau, one row per A2 (n >= 1); on DPS_EINTERRUPTED or
 * DPS_EINTEGRATOR *out holds the rows of the A2 before the one that
 * failed. */
dps_status dps_fscan(const dps_rods *r, double A1, const double *A2, size_t n,
                     const dps_tol *tol, dps_control *ctl, dps_table **out);

/* NNM family of linear mode `mode` (1 or 2) at the amplitudes A1[0..n)
 * (each finite, nonzero, |A1| < pi, in any order; the orbit at -A1 is the
 * mirror image of the one at A1).  A row is the orbit from rest at (A1, A2)
 * that passes phi = psi = 0 at its quarter period tau (f(A2) = 0 of Sec.
 * 3.2.1, at the quarter period, as an equation in A2 and tau together),
 * the orbit of the family followed continuously from the linear mode
 * (Eq. 16) by the continuation of continuation.h, landed on each |A1| in
 * increasing order with whatever steps it takes between them.  Columns A1
 * A2 omega period (= 4 tau), then E (energy of the orbit), return_err
 * (largest |y(period/2) + y(0)| of the four states: the orbit's symmetry
 * puts it at rest at -(A1, A2) at half its period, and so back at its
 * start at the period) and dE (|E(period/2) - E(0)|).  At the default tolerances A2 and omega are good to ~1e-11
 * relative for any A1 from 1e-8 up (the absolute tolerance scales with the
 * amplitude); rows good to less than 1e-10 (the quarter-period condition
 * ill-conditioned, near an internal resonance) are named in ctl->note.
 * The family ends where dps_nnm_continue's does (the lower separatrix
 * energy of dps_levels_saddle, a period over 20
 * linear periods, an amplitude near pi, phi or psi with most of its power
 * above the fundamental, no step possible) or at its first fold in A1,
 * where A1 turns back: when that comes before an asked |A1|, returns
 * DPS_EBRANCH with the rows before the first such A1 in the order asked and
 * ctl->note saying where and why (DPS_EINTERRUPTED also keeps the rows). */
dps_status dps_nnm(const dps_rods *r, int mode, const double *A1, size_t n,
                   const dps_tol *tol, dps_control *ctl, dps_table **out);
/* The same, ending at the energy Eend in (Emin, Emax] instead (NAN: the
 * default, dps_levels_saddle). */
dps_status dps_nnm_to(const dps_rods *r, int mode, const double *A1, size_t n, double Eend,
                      const dps_tol *tol, dps_control *ctl, dps_table **out);

/* Poincare section at energy E: for each psi0, phi0 = dps_phi0_from_energy,
 * at rest; a point (psi, dpsi) at each dphi = 0 crossing from + to -, t > 0,
 * `crossings` points per orbit.  Columns orbit psi dpsi, then t phi E dphi
 * psi0 (orbit is the 1-based index of psi0, psi0 its seed; E and dphi at
 * the point check the integration).  With wrap set, psi and phi are given
 * in (-pi, pi] (dps_angle_wrap), else as integrated, continuous in t.  A
 * psi0 without phi0 (DPS_ENOPHI0) is skipped and ctl->note says so; when
 * none has one the call fails with DPS_ENOPHI0 before any work, as it does
 * with the status of a bad E or a psi0 that is not finite or beyond
 * DPS_ANGLE_MAX (DPS_EPARAM).  Each orbit is integrated at most to
 * t = crossings * 20 * 2 pi/omega1; one that gets there with fewer points
 * keeps them, and ctl->note says so, as it says which orbits wind past
 * DPS_ANGLE_MAX.  DPS_EINTEGRATOR also keeps the points found;
 * DPS_EINTERRUPTED keeps the orbits finished before the one it stopped
 * (that one's points dropped), and ctl->note says how many.  With
 * ctl->row_sink the points are streamed (up to DPS_TABLE_MAX_STREAMED of
 * them), none kept: each orbit's, whole, once it and every orbit before
 * it are done, so in the table's order, and those of a failing orbit
 * never; the sink's refusal stops the run with DPS_EINTERRUPTED. */
dps_status dps_poincare(const dps_rods *r, double E, const double *psi0, size_t n,
                        size_t crossings, int wrap, const dps_tol *tol, dps_control *ctl,
                        dps_table **out);

/* A Poincare section (XPPAUT's POIVAR and POISGN): the state component var
 * (DPS_PHI, DPS_PSI, DPS_DPHI or DPS_DPSI) = 0, crossed with sign dir: -1
 * from + to -, 1 from - to +, 0 either way.  The paper's (Fig. 3) is
 * {DPS_DPHI, -1}. */
typedef struct {
	int var, dir;
} dps_section;
/* DPS_OK for a var and dir as above, else DPS_EPARAM. */
dps_status dps_section_check(dps_section sec);

/* The state y on dphi = 0 at (psi0, dpsi0) with energy E: with dphi = 0
 * the kinetic energy (Eqs. 1-2) is mu lambda^2 dpsi^2/6 whatever phi, so
 * cos(phi) follows from E as in Eq. (8).  Of the two roots +-phi, the one
 * whose d^2phi/dtau^2 has the sign dir (so that the orbit crosses
 * dphi = 0 there in that direction; dir 0: either), +phi first.
 * DPS_EENERGY for E outside [Emin, Emax], DPS_ENOPHI0 when no phi gives E,
 * DPS_ENOROOT when neither root crosses in direction dir, DPS_EPARAM for
 * values that are not finite or past DPS_ANGLE_MAX, DPS_VELOCITY_MAX. */
dps_status dps_section_seed(const dps_rods *r, double E, double psi0, double dpsi0, int dir,
                            double y[4]);

/* Where the orbits of a section start: at rest with phi0 from Eq. (8)
 * (dps_poincare's), on dphi = 0 at (psi0, dpsi0) (dps_section_seed, dir
 * the section's when it is dphi's, else 0), or at any states. */
typedef enum { DPS_SEED_REST, DPS_SEED_SECTION, DPS_SEED_STATE } dps_seed_kind;
typedef struct {
	dps_seed_kind kind;
	size_t n;            /* orbits */
	double E;            /* REST, SECTION: their energy */
	const double *psi0;  /* REST, SECTION: n values */
	const double *dpsi0; /* SECTION: n values */
	const double *y0;    /* STATE: n states (phi, psi, dphi, dpsi), 4 n values */
} dps_seeds;

/* dps_poincare from these seeds, at the crossings of sec (t > 0: a seed
 * on the section is not a point).  The same columns, psi0 the psi of each
 * seed, and the same notes, ends and statuses; a seed that cannot start
 * (no phi at E, or none crossing in the section's direction) is skipped
 * with a note; a state that is not finite or past DPS_ANGLE_MAX,
 * DPS_VELOCITY_MAX fails the call (DPS_EPARAM). */
dps_status dps_poincare_seeded(const dps_rods *r, const dps_seeds *s, dps_section sec,
                               size_t crossings, int wrap, const dps_tol *tol, dps_control *ctl,
                               dps_table **out);

/* One orbit of a section followed crossing by crossing, for a caller that
 * shows the points as they come (explore): from the state y0 (e.g. of
 * dps_section_seed), the points dps_poincare_seeded gives for the same
 * start, section, crossings and wrap, bit for bit, in whatever chunks they
 * are asked for.  The rods and y0 are checked as there (DPS_EPARAM); ctl
 * (may be NULL) names the integrator. */
typedef struct dps_section_orbit dps_section_orbit;
dps_status dps_section_orbit_new(const dps_rods *r, const double y0[4], dps_section sec, size_t crossings,
                                 int wrap, const dps_tol *tol, const dps_control *ctl, dps_section_orbit **out);
/* A point: psi dpsi t phi E dphi, as the columns of dps_poincare. */
#define DPS_SECTION_NCOLS 6
/* Up to max further points into pts (max rows of DPS_SECTION_NCOLS), *got
 * of them; *ended set once the orbit has all its crossings or reached its
 * time bound (crossings x 20 linear periods of mode 1, as dps_poincare's),
 * or failed (the status: DPS_EINTEGRATOR, DPS_EINTERRUPTED by ctl's flag). */
dps_status dps_section_orbit_next(dps_section_orbit *o, size_t max, double *pts, size_t *got, int *ended,
                                  dps_control *ctl);
void dps_section_orbit_free(dps_section_orbit *o);

#endif
