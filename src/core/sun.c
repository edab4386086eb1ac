/* sun.c: the core's SUNDIALS calls (sun.h), for SUNDIALS 6 and 7.  What
 * differs: SUNContext_Create takes void * (NULL) in 6 and SUNComm
 * (SUN_COMM_NULL) in 7; messages are silenced per solver in 6
 * (CVodeSetErrHandlerFn, KINSetErrHandlerFn, both removed in 7.0) and per
 * context in 7, where errors go to the context's handler stack (cleared)
 * and warnings to its logger, whose default writes them to stdout (set to
 * /dev/null). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_config.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#if SUNDIALS_VERSION_MAJOR >= 7
#include <sundials/sundials_logger.h>
#endif

#include "core/sun.h"

#if SUNDIALS_VERSION_MAJOR < 7
static void sun_quiet(int code, const char *module, const char *function, char *msg, void *ud)
{
	(void)code, (void)module, (void)function, (void)msg, (void)ud;
}
#endif

/* A context that prints nothing; NULL when it cannot be made so. */
static SUNContext sun_context(void)
{
	SUNContext ctx = NULL;
#if SUNDIALS_VERSION_MAJOR >= 7
	SUNLogger logger = NULL;
	if (SUNContext_Create(SUN_COMM_NULL, &ctx) != 0)
		return NULL;
	if (SUNContext_ClearErrHandlers(ctx) != 0 || SUNContext_GetLogger(ctx, &logger) != 0
	    || (logger && SUNLogger_SetWarningFilename(logger, "/dev/null") != 0))
		SUNContext_Free(&ctx);
#else
	if (SUNContext_Create(NULL, &ctx) != 0)
		return NULL;
#endif
	return ctx;
}

/* The dense Newton machinery both solvers share: a vector of n, an n x n
 * matrix, the dense linear solver on them. */
typedef struct {
	SUNContext ctx;
	N_Vector y;
	SUNMatrix A;
	SUNLinearSolver LS;
} sun_dense;

static int sun_dense_new(sun_dense *d, size_t n)
{
	*d = (sun_dense){.ctx = sun_context()};
	if (!d->ctx || !(d->y = N_VNew_Serial((sunindextype)n, d->ctx)))
		return -1;
	N_VConst(0.0, d->y);
	d->A = SUNDenseMatrix((sunindextype)n, (sunindextype)n, d->ctx);
	d->LS = d->A ? SUNLinSol_Dense(d->y, d->A, d->ctx) : NULL;
	return d->LS ? 0 : -1;
}

/* After the solver that uses them: the context last. */
static void sun_dense_free(sun_dense *d)
{
	if (d->LS)
		SUNLinSolFree(d->LS);
	if (d->A)
		SUNMatDestroy(d->A);
	if (d->y)
		N_VDestroy(d->y);
	if (d->ctx)
		SUNContext_Free(&d->ctx);
}

/* ---------------------------------------------------------------------------
 * CVODE
 * ------------------------------------------------------------------------- */
struct dps_cvode {
	sun_dense d;
	N_Vector atol;   /* dps_cvode_tolerances' (CVODE keeps a copy) */
	void *cv;
	size_t dim;
	dps_cvode_rhs f;
	dps_cvode_root g;
	void *ud;
};

static int cvode_rhs(sunrealtype t, N_Vector y, N_Vector dy, void *ud)
{
	const dps_cvode *s = ud;
	(void)t;
	return s->f(N_VGetArrayPointer(y), N_VGetArrayPointer(dy), s->ud) ? 1 : 0;
}

static int cvode_root(sunrealtype t, N_Vector y, sunrealtype *g, void *ud)
{
	const dps_cvode *s = ud;
	(void)t;
	g[0] = s->g(N_VGetArrayPointer(y), s->ud);
	return 0;
}

dps_cvode *dps_cvode_new(size_t dim, double rtol, double atol, long max_steps, dps_cvode_rhs f,
                         dps_cvode_root g, void *ud)
{
	dps_cvode *s = calloc(1, sizeof *s);
	if (!s)
		return NULL;
	*s = (dps_cvode){.dim = dim, .f = f, .g = g, .ud = ud};
	/* Adams: the problem is not stiff and BDF needs 2-3x the steps; Newton
	 * with a dense Jacobian takes 40 % fewer RHS calls than fixed point
	 * (design/SUNDIALS-6.4-NOTES.md, section 4.2) */
	int ok = sun_dense_new(&s->d, dim) == 0 && (s->cv = CVodeCreate(CV_ADAMS, s->d.ctx)) != NULL
	         && CVodeInit(s->cv, cvode_rhs, 0.0, s->d.y) == CV_SUCCESS
	         && CVodeSStolerances(s->cv, rtol, atol) == CV_SUCCESS
	         && CVodeSetUserData(s->cv, s) == CV_SUCCESS
	         && CVodeSetMaxNumSteps(s->cv, max_steps) == CV_SUCCESS
#if SUNDIALS_VERSION_MAJOR < 7
	         && CVodeSetErrHandlerFn(s->cv, sun_quiet, NULL) == CV_SUCCESS
#endif
	         && CVodeSetLinearSolver(s->cv, s->d.LS, s->d.A) == CV_SUCCESS
	         && CVodeRootInit(s->cv, 1, cvode_root) == CV_SUCCESS
	         /* g(0) = dphi(0) = 0 exactly at rest: not an event, and not worth a warning */
	         && CVodeSetNoInactiveRootWarn(s->cv) == CV_SUCCESS;
	if (!ok) {
		dps_cvode_free(s);
		return NULL;
	}
	return s;
}

void dps_cvode_free(dps_cvode *s)
{
	if (!s)
		return;
	if (s->cv)
		CVodeFree(&s->cv);
	if (s->atol)
		N_VDestroy(s->atol);
	sun_dense_free(&s->d);
	free(s);
}

int dps_cvode_tolerances(dps_cvode *s, double rtol, const double *atol)
{
	if (!s->atol && !(s->atol = N_VClone(s->d.y)))
		return CV_MEM_FAIL;
	double *a = N_VGetArrayPointer(s->atol);
	for (size_t i = 0; i < s->dim; i++)
		a[i] = atol[i];
	return CVodeSVtolerances(s->cv, rtol, s->atol);
}

int dps_cvode_restart(dps_cvode *s, const double *y0, int dir)
{
	double *Y = N_VGetArrayPointer(s->d.y);
	for (size_t i = 0; i < s->dim; i++)
		Y[i] = y0[i];
	int flag = CVodeReInit(s->cv, 0.0, s->d.y);
	/* the direction must be set after CVodeRootInit (CV_ILL_INPUT before) */
	if (flag == CV_SUCCESS)
		flag = CVodeSetRootDirection(s->cv, &dir);
	return flag;
}

void dps_cvode_state(const dps_cvode *s, double *y)
{
	const double *Y = N_VGetArrayPointer(s->d.y);
	for (size_t i = 0; i < s->dim; i++)
		y[i] = Y[i];
}

int dps_cvode_step(dps_cvode *s, double tout, double tstop, double *t, double *y)
{
	sunrealtype tr = *t;
	int flag = CVodeSetStopTime(s->cv, tstop);
	if (flag == CV_SUCCESS)
		flag = CVode(s->cv, tout, s->d.y, &tr, CV_NORMAL);
	*t = tr;
	dps_cvode_state(s, y);
	return flag < 0 ? flag : flag == CV_ROOT_RETURN;
}

long dps_cvode_rhs_evals(const dps_cvode *s)
{
	long nfe = 0, nfels = 0;
	CVodeGetNumRhsEvals(s->cv, &nfe);
	CVodeGetNumLinRhsEvals(s->cv, &nfels);
	return nfe + nfels;
}

/* ---------------------------------------------------------------------------
 * KINSOL
 * ------------------------------------------------------------------------- */
struct dps_kinsol {
	sun_dense d;
	N_Vector uscale, fscale, constraints;
	void *kin;
	size_t n;
	dps_kinsol_fn F;
	void *ud;
};

static int kinsol_fn(N_Vector u, N_Vector f, void *ud)
{
	const dps_kinsol *k = ud;
	return k->F(N_VGetArrayPointer(u), N_VGetArrayPointer(f), k->ud) ? 1 : 0;
}

dps_kinsol *dps_kinsol_new(size_t n, dps_kinsol_fn F, void *ud, const dps_kinsol_opts *o)
{
	dps_kinsol *k = calloc(1, sizeof *k);
	if (!k)
		return NULL;
	*k = (dps_kinsol){.n = n, .F = F, .ud = ud};
	int ok = sun_dense_new(&k->d, n) == 0 && (k->uscale = N_VNew_Serial((sunindextype)n, k->d.ctx))
	         && (k->fscale = N_VNew_Serial((sunindextype)n, k->d.ctx))
	         && (k->kin = KINCreate(k->d.ctx)) != NULL
	         && KINInit(k->kin, kinsol_fn, k->d.y) == KIN_SUCCESS
#if SUNDIALS_VERSION_MAJOR < 7
	         && KINSetErrHandlerFn(k->kin, sun_quiet, NULL) == KIN_SUCCESS
#endif
	         && KINSetUserData(k->kin, k) == KIN_SUCCESS
	         && KINSetLinearSolver(k->kin, k->d.LS, k->d.A) == KINLS_SUCCESS
	         && KINSetFuncNormTol(k->kin, o->fnorm_tol) == KIN_SUCCESS
	         && KINSetScaledStepTol(k->kin, o->step_tol) == KIN_SUCCESS
	         && KINSetMaxSetupCalls(k->kin, o->max_setup_calls) == KIN_SUCCESS
	         && KINSetNumMaxIters(k->kin, o->max_iters) == KIN_SUCCESS;
	if (ok && o->constraints) {
		ok = (k->constraints = N_VNew_Serial((sunindextype)n, k->d.ctx)) != NULL;
		for (size_t i = 0; ok && i < n; i++)
			N_VGetArrayPointer(k->constraints)[i] = o->constraints[i];
		ok = ok && KINSetConstraints(k->kin, k->constraints) == KIN_SUCCESS;
	}
	if (!ok) {
		dps_kinsol_free(k);
		return NULL;
	}
	return k;
}

void dps_kinsol_free(dps_kinsol *k)
{
	if (!k)
		return;
	if (k->kin)
		KINFree(&k->kin);
	N_Vector *v[3] = {&k->uscale, &k->fscale, &k->constraints};
	for (int i = 0; i < 3; i++)
		if (*v[i])
			N_VDestroy(*v[i]);
	sun_dense_free(&k->d);
	free(k);
}

int dps_kinsol_solve(dps_kinsol *k, double *u, const double *uscale, const double *fscale)
{
	double *x = N_VGetArrayPointer(k->d.y), *us = N_VGetArrayPointer(k->uscale),
	       *fs = N_VGetArrayPointer(k->fscale);
	for (size_t i = 0; i < k->n; i++) {
		x[i] = u[i];
		us[i] = uscale[i];
		fs[i] = fscale[i];
	}
	const int flag = KINSol(k->kin, k->d.y, KIN_LINESEARCH, k->uscale, k->fscale);
	for (size_t i = 0; i < k->n; i++)
		u[i] = x[i];
	return flag;
}

int dps_kinsol_linesearch_stalled(int flag)
{
	return flag == KIN_LINESEARCH_NONCONV;
}

const char *dps_sun_flag_name(dps_sun_solver s, int flag, char *buf, size_t n)
{
	/* both return a string of their own allocation, NULL when out of memory */
	char *name = s == DPS_SUN_CVODE ? CVodeGetReturnFlagName(flag) : KINGetReturnFlagName(flag);
	snprintf(buf, n, "%s", name ? name : "a SUNDIALS failure");
	free(name);
	return buf;
}
