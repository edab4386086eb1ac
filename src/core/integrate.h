/* integrate.h: the one integrator wrapper of the core (internal).  Every
 * analysis integrates Eqs. (6)-(7) through it: start from a state at t = 0,
 * advance to a time, or advance until an event, with interrupt polling.
 * The state is the 4 of Eqs. (6)-(7), or a system that starts with them
 * (e.g. the variational equations beside the orbit). */
#ifndef DPS_INTEGRATE_H
#define DPS_INTEGRATE_H

#include "core/control.h"

/* The events the analyses look for.  At most one is armed at a time. */
typedef enum {
	DPS_EVENT_NONE,
	DPS_EVENT_PHI_EQ_PSI,  /* phi - psi = 0, either direction (f(A2), Fig. 4) */
	DPS_EVENT_DPHI_DOWN,   /* dphi = 0 from + to - (the paper's Poincare section) */
	DPS_EVENT_SECTION      /* a dps_section (dps_core.h), by dps_integ_start_section */
} dps_event;

typedef struct dps_integ dps_integ;

/* DPS_OK when rtol and atol are finite, > 0 and rtol >= 1e-15. */
dps_status dps_tol_check(const dps_tol *tol);

/* The integrator ctl asks for (ctl may be NULL): its own choice, else
 * DOP853.  (The program reads DPS_INTEGRATOR and passes it down.) */
dps_integrator dps_integrator_of(const dps_control *ctl);

/* A solver of this kind for these rods and tolerances (both checked:
 * DPS_EPARAM).  dps_integ_new takes dps_integrator_of(NULL). */
dps_status dps_integ_new_kind(const dps_rods *r, const dps_tol *tol, dps_integrator kind,
                              dps_integ **out);
dps_status dps_integ_new(const dps_rods *r, const dps_tol *tol, dps_integ **out);

/* The right-hand side of a larger system: y and dy hold dim values, the
 * first DPS_NSTATE of which are (phi, psi, dphi, dpsi) of Eqs. (6)-(7), so
 * the events keep their meaning. */
typedef void (*dps_integ_rhs)(const dps_rods *r, size_t dim, const double *y, double *dy);
/* A solver of that system (dim >= DPS_NSTATE; DOP853 up to 20 states, its
 * steps chosen for the first DPS_NSTATE alone, CVODE for any dim, its
 * steps for all of them); every state array passed to the functions below
 * then holds dim values. */
dps_status dps_integ_new_system(const dps_rods *r, const dps_tol *tol, dps_integrator kind,
                                size_t dim, dps_integ_rhs rhs, dps_integ **out);
/* The absolute tolerances from the next start on: tol->atol times sphi
 * for phi and dphi, times spsi for psi and dpsi (both > 0), and times the
 * larger for the further states of a system: e.g. each coordinate's
 * amplitude in a small orbit, so that its error is relative to its own
 * size (an atol of 1e-13 is 1e-5 of an orbit of 1e-8, and a light rod's
 * angle 667 times smaller than the other's needs its own; DPS_EPARAM for
 * a system of more than 64 states). */
dps_status dps_integ_scale_atol(dps_integ *in, double sphi, double spsi);
/* Adds the RHS evaluations spent to ctl->rhs_evals (ctl may be NULL). */
void dps_integ_free(dps_integ *in, dps_control *ctl);

/* What a solver is made of, for the workers of a parallel map
 * (parallel.h) whose state is a solver reused from item to item (each
 * item starts afresh): the job's ud starts with one of these.  dim 0 is
 * the motion alone (dps_integ_new_kind), else dps_integ_new_system. */
typedef struct {
	const dps_rods *r;
	const dps_tol *tol;
	dps_integrator kind;
	size_t dim;
	dps_integ_rhs rhs;
} dps_integ_spec;
/* The worker_new and worker_free of such a job (parallel.h). */
dps_status dps_integ_worker_new(const void *spec, void **state);
void dps_integ_worker_free(void *state, dps_control *wctl);

/* Hold the energy (1)-(2) of each run's start: every DOP853 step is
 * projected back onto it (dop853.h).  CVODE Adams has no projection
 * (SUNDIALS offers one only with BDF): there this does nothing. */
void dps_integ_conserve_energy(dps_integ *in, int on);

/* Restart at t = 0 from y0 with event ev armed.  Reuses the solver's memory. */
dps_status dps_integ_start(dps_integ *in, const double *y0, dps_event ev);
/* The same with a section armed (DPS_EPARAM unless it is one that
 * dps_section_check accepts).  DPS_EVENT_DPHI_DOWN is {DPS_DPHI, -1}. */
dps_status dps_integ_start_section(dps_integ *in, const double *y0, dps_section sec);

/* Advance to tout (>= the current time), y = state there.  tend is the end of
 * the whole run, used as the stop time so no step goes past it. */
dps_status dps_integ_advance(dps_integ *in, double tout, double tend, double *y,
                             dps_control *ctl);

/* Advance until the armed event or tmax, whichever comes first.  *found = 1
 * and (t, y) at the event, or *found = 0 and (tmax, y(tmax)). */
dps_status dps_integ_until_event(dps_integ *in, double tmax, double *t, double *y,
                                 int *found, dps_control *ctl);

#endif
