/* integrate.c: CVODE (Adams, Newton with a dense difference-quotient
 * Jacobian) over Eqs. (6)-(7) or a system that contains them (the state
 * first), with the event root functions, chunked so that the interrupt
 * flag is polled, and reused across many short runs. */
#include <math.h>
#include <stdlib.h>

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_config.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "core/integrate.h"

/* Longest stretch of time integrated between two polls of the interrupt
 * flag: about 60 steps, well under a millisecond at the default tolerances. */
#define CHUNK_TIME 2.0

struct dps_integ {
	dps_rods rods;
	size_t dim;        /* DPS_NSTATE, or more for a system that extends it */
	dps_integ_rhs rhs;
	SUNContext ctx;
	void *cv;
	N_Vector y;
	SUNMatrix A;
	SUNLinearSolver LS;
	dps_event event;
	double t;          /* current time */
	long evals_done;   /* RHS evaluations of the runs before the current one */
};

dps_status dps_tol_check(const dps_tol *tol)
{
	if (!tol || !isfinite(tol->rtol) || !isfinite(tol->atol) || tol->rtol < 1e-15
	    || tol->atol <= 0)
		return DPS_EPARAM;
	return DPS_OK;
}

int dps_interrupted(const dps_control *ctl)
{
	return ctl && ctl->interrupt && *ctl->interrupt;
}

void dps_control_begin(dps_control *ctl)
{
	if (!ctl)
		return;
	ctl->t_reached = 0;
	ctl->note[0] = '\0';
}

static void integ_motion(const dps_rods *r, size_t dim, const double *y, double *dy)
{
	(void)dim;
	dps_rhs(r, y, dy);
}

static int integ_rhs(sunrealtype t, N_Vector y, N_Vector dy, void *ud)
{
	const dps_integ *in = ud;
	const double *Y = N_VGetArrayPointer(y);
	double *D = N_VGetArrayPointer(dy);
	(void)t;
	in->rhs(&in->rods, in->dim, Y, D);
	for (size_t i = 0; i < in->dim; i++)
		if (!isfinite(D[i]))
			return 1;  /* recoverable: CVODE retries with a smaller step */
	return 0;
}

/* The root functions are O(1) in the angles and never NaN: a NaN makes the
 * 6.4.1 root iteration loop forever (LLNL/sundials #258). */
static int integ_root(sunrealtype t, N_Vector y, sunrealtype *g, void *ud)
{
	const dps_integ *in = ud;
	const double *Y = N_VGetArrayPointer(y);
	double v;
	(void)t;
	switch (in->event) {
	case DPS_EVENT_PHI_EQ_PSI: v = Y[DPS_PHI] - Y[DPS_PSI]; break;
	case DPS_EVENT_PHI_ZERO: v = Y[DPS_PHI]; break;
	case DPS_EVENT_DPHI_DOWN: v = Y[DPS_DPHI]; break;
	default: v = 1.0; break;
	}
	g[0] = isfinite(v) ? v : 1.0;
	return 0;
}

#if SUNDIALS_VERSION_MAJOR < 7
/* The core prints nothing: CVODE's messages would go to stderr.  Its
 * return flags carry the failure, reported as DPS_EINTEGRATOR. */
static void integ_quiet(int code, const char *module, const char *function, char *msg,
                        void *ud)
{
	(void)code, (void)module, (void)function, (void)msg, (void)ud;
}
#endif

static long integ_evals_now(const dps_integ *in)
{
	long nfe = 0, nfels = 0;
	CVodeGetNumRhsEvals(in->cv, &nfe);
	CVodeGetNumLinRhsEvals(in->cv, &nfels);
	return nfe + nfels;
}

dps_status dps_integ_new(const dps_rods *r, const dps_tol *tol, dps_integ **out)
{
	return dps_integ_new_system(r, tol, DPS_NSTATE, integ_motion, out);
}

dps_status dps_integ_new_system(const dps_rods *r, const dps_tol *tol, size_t dim,
                                dps_integ_rhs rhs, dps_integ **out)
{
	*out = NULL;
	if (dps_rods_check(r) != DPS_OK || dps_tol_check(tol) != DPS_OK || dim < DPS_NSTATE
	    || !rhs)
		return DPS_EPARAM;
	dps_integ *in = calloc(1, sizeof *in);
	if (!in)
		return DPS_ENOMEM;
	in->rods = *r;
	in->dim = dim;
	in->rhs = rhs;
#if SUNDIALS_VERSION_MAJOR >= 7
	if (SUNContext_Create(SUN_COMM_NULL, &in->ctx) != 0)
		goto fail;
#else
	if (SUNContext_Create(NULL, &in->ctx) != 0)
		goto fail;
#endif
#if SUNDIALS_VERSION_MAJOR >= 7
	SUNContext_ClearErrHandlers(in->ctx);  /* nothing printed (see integ_quiet) */
#endif
	in->y = N_VNew_Serial((sunindextype)dim, in->ctx);
	if (!in->y)
		goto fail;
	N_VConst(0.0, in->y);
	/* Adams: the problem is not stiff and BDF needs 2-3x the steps; Newton
	 * with a dense Jacobian takes 40 % fewer RHS calls than fixed point
	 * (design/SUNDIALS-6.4-NOTES.md, section 4.2). */
	in->cv = CVodeCreate(CV_ADAMS, in->ctx);
	if (!in->cv || CVodeInit(in->cv, integ_rhs, 0.0, in->y) != CV_SUCCESS
	    || CVodeSStolerances(in->cv, tol->rtol, tol->atol) != CV_SUCCESS
	    || CVodeSetUserData(in->cv, in) != CV_SUCCESS
	    /* the default 500 steps per call is too few; 1e5 is ~0.15 s of work,
	     * so a collapsing step still reaches an interrupt poll soon */
	    || CVodeSetMaxNumSteps(in->cv, 100000L) != CV_SUCCESS
#if SUNDIALS_VERSION_MAJOR < 7
	    || CVodeSetErrHandlerFn(in->cv, integ_quiet, NULL) != CV_SUCCESS
#endif
	   )
		goto fail;
	in->A = SUNDenseMatrix((sunindextype)dim, (sunindextype)dim, in->ctx);
	if (!in->A)
		goto fail;
	in->LS = SUNLinSol_Dense(in->y, in->A, in->ctx);
	if (!in->LS || CVodeSetLinearSolver(in->cv, in->LS, in->A) != CV_SUCCESS)
		goto fail;
	if (CVodeRootInit(in->cv, 1, integ_root) != CV_SUCCESS)
		goto fail;
	/* dphi(0) = 0 exactly at rest: not an event, and not worth a warning */
	CVodeSetNoInactiveRootWarn(in->cv);
	*out = in;
	return DPS_OK;
fail:
	dps_integ_free(in, NULL);
	return DPS_ENOMEM;
}

void dps_integ_free(dps_integ *in, dps_control *ctl)
{
	if (!in)
		return;
	if (ctl && in->cv)
		ctl->rhs_evals += in->evals_done + integ_evals_now(in);
	if (in->cv)
		CVodeFree(&in->cv);
	if (in->LS)
		SUNLinSolFree(in->LS);
	if (in->A)
		SUNMatDestroy(in->A);
	if (in->y)
		N_VDestroy(in->y);
	if (in->ctx)
		SUNContext_Free(&in->ctx);
	free(in);
}

dps_status dps_integ_start(dps_integ *in, const double *y0, dps_event ev)
{
	double *Y = N_VGetArrayPointer(in->y);
	for (size_t i = 0; i < in->dim; i++) {
		if (!isfinite(y0[i]))
			return DPS_EPARAM;
		Y[i] = y0[i];
	}
	in->evals_done += integ_evals_now(in);  /* ReInit zeroes the counters */
	if (CVodeReInit(in->cv, 0.0, in->y) != CV_SUCCESS)
		return DPS_EINTEGRATOR;
	in->event = ev;
	/* the direction must be set after CVodeRootInit (CV_ILL_INPUT before) */
	int dir = ev == DPS_EVENT_DPHI_DOWN ? -1 : 0;
	if (CVodeSetRootDirection(in->cv, &dir) != CV_SUCCESS)
		return DPS_EINTEGRATOR;
	in->t = 0.0;
	return DPS_OK;
}

/* One CVode call toward tout with the stop time tend re-armed first: in
 * 6.4.1 a stop time reached exactly stays armed and blocks the next call. */
static dps_status integ_step_to(dps_integ *in, double tout, double tend, double *y,
                                int *root, dps_control *ctl)
{
	sunrealtype t = in->t;
	*root = 0;
	if (CVodeSetStopTime(in->cv, tend) != CV_SUCCESS)
		return DPS_EINTEGRATOR;
	int flag = CVode(in->cv, tout, in->y, &t, CV_NORMAL);
	in->t = t;
	const double *Y = N_VGetArrayPointer(in->y);
	for (size_t i = 0; i < in->dim; i++)
		y[i] = Y[i];
	if (flag < 0) {
		if (ctl)
			ctl->t_reached = t;
		return DPS_EINTEGRATOR;
	}
	*root = flag == CV_ROOT_RETURN;
	return DPS_OK;
}

dps_status dps_integ_until_event(dps_integ *in, double tmax, double *t, double *y,
                                 int *found, dps_control *ctl)
{
	*found = 0;
	while (in->t < tmax) {
		if (dps_interrupted(ctl)) {
			if (ctl)
				ctl->t_reached = in->t;
			return DPS_EINTERRUPTED;
		}
		double tout = fmin(in->t + CHUNK_TIME, tmax);
		int root;
		dps_status st = integ_step_to(in, tout, tmax, y, &root, ctl);
		if (st != DPS_OK)
			return st;
		if (root && in->event != DPS_EVENT_NONE) {
			*found = 1;
			break;
		}
	}
	*t = in->t;
	return DPS_OK;
}

dps_status dps_integ_advance(dps_integ *in, double tout, double tend, double *y,
                             dps_control *ctl)
{
	while (in->t < tout) {
		if (dps_interrupted(ctl)) {
			if (ctl)
				ctl->t_reached = in->t;
			return DPS_EINTERRUPTED;
		}
		int root;
		dps_status st = integ_step_to(in, fmin(in->t + CHUNK_TIME, tout), tend, y, &root, ctl);
		if (st != DPS_OK)
			return st;
	}
	const double *Y = N_VGetArrayPointer(in->y);
	for (size_t i = 0; i < in->dim; i++)
		y[i] = Y[i];
	return DPS_OK;
}
