/* dop853.h: Hairer's DOP853 (explicit Runge-Kutta of order 8 with error
 * estimators of orders 5 and 3, dense output of order 7) for the 4 states
 * of Eqs. (6)-(7), or a system whose first 4 states they are (internal;
 * integrate.c is its only user).  Everything lives in the caller's struct:
 * no allocation, no globals. */
#ifndef DPS_DOP853_H
#define DPS_DOP853_H

#include <stddef.h>

#include "core/dps_core.h"

/* The largest system: the orbit and a 4 x 4 fundamental matrix
 * (DPS_TANGENT_DIM of variational.h). */
#define DOP853_MAXDIM 20

typedef void (*dop853_rhs)(const dps_rods *r, size_t dim, const double *y, double *dy);

typedef struct {
	dps_rods rods;
	double rtol;
	double atol[DPS_NSTATE];  /* of phi, psi, dphi, dpsi (the steps are chosen for them alone) */
	size_t dim;             /* states integrated: DPS_NSTATE, or a system's */
	dop853_rhs sys;         /* the system's right-hand side (dim > DPS_NSTATE) */
	double t, y[DOP853_MAXDIM], f[DOP853_MAXDIM];  /* end of the last accepted step, f = f(y) */
	double h;               /* the next step to try */
	double facold;          /* the last accepted error, for the controller */
	int rejected;           /* the last step attempt was rejected */
	/* the last accepted step [told, t], kept for the dense output */
	double told, hold, yold[DOP853_MAXDIM];
	double k[9][DOP853_MAXDIM];     /* its stages 1, 6..12 and f(y(t)) */
	double cont[8][DOP853_MAXDIM];  /* the dense-output coefficients, once computed */
	int have_cont;
	long nfev;              /* RHS evaluations, accumulated */
	/* Set by the caller: project every accepted step onto the energy of
	 * the start, E0 (set by dop853_start). */
	int conserve;
	double E0;
} dop853;

/* A system of dim states (DPS_NSTATE with sys = NULL: Eqs. (6)-(7) by
 * dps_rhs).  The step size is chosen for the first DPS_NSTATE states only:
 * the rest of a system (deviation vectors) takes the orbit's steps.  -1
 * when dim is not in [DPS_NSTATE, DOP853_MAXDIM] or a system has no sys. */
int dop853_init(dop853 *d, const dps_rods *r, double rtol, double atol, size_t dim,
                dop853_rhs sys);

/* Start at t = 0 from y0 (dim values): f(y0), the first step size (2
 * RHS calls) and E0 = E(y0).  -1 when the RHS is not finite there. */
int dop853_start(dop853 *d, const double *y0);

/* One accepted step, ending at tend if the step would pass it (a stop
 * time: no step goes beyond).  -1 when the step size collapses or the RHS
 * stays non-finite; the state is then that of the last accepted step.
 * With conserve set, the new state is moved onto E(y) = E0 along grad E
 * (one Newton step, the correction being of the local error's size), and
 * the dense output of the step ends there. */
int dop853_step(dop853 *d, double tend);

/* The state (dim values) at t in [told, t] of the last step, from the
 * dense output of order 7 (3 more RHS calls the first time it is asked
 * for in a step). */
void dop853_dense(dop853 *d, double t, double *y);

/* Component i of the dense output at theta = (t - told)/hold in [0, 1]. */
double dop853_dense_at(dop853 *d, int i, double theta);

#endif
