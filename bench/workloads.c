/* workloads.c: the paper's two heavy workloads, timed, with the accuracy
 * they reach against independent references (make bench).
 *   W1: NNM branches (Sec. 3.2.1), modes 1 and 2 of (mu, lambda) = (1, 1)
 *       and (1, 4/3), A1 = 0.01 ... 0.70 step 0.01: 280 points.
 *   W2: Poincare sections (Sec. 3.2), mu = lambda = 1, E = -1.9, -1.5, -1.0,
 *       -0.8, 8 psi0 each spread over the range where phi0 exists, 200
 *       crossings each: 6400 points.
 *   repl: the REPL's nnm mode=1 A1=0.01:0.01:0.7, in-process.
 * W1 and W2 are also run by the minimal kernel (kernel.h), checked against
 * the same references, and dps's time is given as a multiple of its.
 * Usage: workloads [w1] [w2] [repl] [-i dop853|cvode] [-t threads] [-r reps]
 *                  [-tol x] [-pb] [-v] [-noref]
 * -t: dps_control.threads of poincare (0: the processors);
 * -pb: W1's 4 independent branches on 2 threads (dps_nnm itself follows a
 * branch point after point, each prediction from the points before). */
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "core/dps_core.h"
#include "core/integrate.h"
#include "../tests/unit/reference.h"
#include "kernel.h"

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* CPU time of the whole process (all threads): on a loaded machine the
 * wall time also counts other programs' turns. */
static double cpu(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
	return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

typedef struct {
	dps_integrator integ;
	int threads, reps, ref;
	int branches_parallel;  /* W1: the 4 branches on 2 threads */
	int verbose;            /* W2: each orbit's errors */
	double tol;
} options;

static const char *integ_name(dps_integrator k)
{
	return k == DPS_INTEGRATOR_CVODE ? "cvode" : "dop853";
}

/* Run fn(i, ud) for i in [0, n) on 2 threads (the references only). */
typedef struct {
	void (*fn)(size_t, void *);
	void *ud;
	size_t n, next;
	pthread_mutex_t mu;
} pool;

static void *pool_worker(void *arg)
{
	pool *p = arg;
	for (;;) {
		pthread_mutex_lock(&p->mu);
		size_t i = p->next++;
		pthread_mutex_unlock(&p->mu);
		if (i >= p->n)
			return NULL;
		p->fn(i, p->ud);
	}
}

static void pool_run(size_t n, void (*fn)(size_t, void *), void *ud)
{
	pool p = {fn, ud, n, 0, PTHREAD_MUTEX_INITIALIZER};
	pthread_t th;
	int ok = pthread_create(&th, NULL, pool_worker, &p) == 0;
	pool_worker(&p);
	if (ok)
		pthread_join(th, NULL);
}

/* ------------------------------------------------------------------ W1 */
#define W1_N 70
static const double w1_rods[2][2] = {{1, 1}, {1, 4.0 / 3.0}};

typedef struct {
	double A2[4][W1_N];      /* the run under test */
	long double ref[4][W1_N];
	double kA2[4][W1_N];     /* the kernel's */
	const options *o;
	long evals[4];
} w1_data;

/* Branch b of W1 (mode b % 2 + 1 of rods b / 2). */
static void w1_branch(size_t b, void *ud)
{
	w1_data *w = ud;
	double A1[W1_N];
	for (int i = 0; i < W1_N; i++)
		A1[i] = (i + 1) / 100.0;
	const dps_tol tol = {w->o->tol, w->o->tol};
	const dps_rods r = {w1_rods[b / 2][0], w1_rods[b / 2][1]};
	dps_control ctl = {.integrator = w->o->integ, .threads = w->o->threads};
	dps_table *t;
	dps_status st = dps_nnm(&r, (int)(b % 2) + 1, A1, W1_N, &tol, &ctl, &t);
	if (st != DPS_OK || t->nrows != W1_N) {
		fprintf(stderr, "W1: branch %zu: %s %s\n", b, dps_status_string(st), ctl.note);
		exit(1);
	}
	for (int i = 0; i < W1_N; i++)
		w->A2[b][i] = dps_table_get(t, i, 1);
	dps_table_free(t);
	w->evals[b] = ctl.rhs_evals;
}

static void w1_ref_one(size_t idx, void *ud)
{
	w1_data *w = ud;
	size_t b = idx / W1_N, i = idx % W1_N;
	double mu = w1_rods[b / 2][0], la = w1_rods[b / 2][1];
	ld A1 = (i + 1) / 100.0, A2 = w->A2[b][i], tau;
	w->ref[b][i] = ref_nnm(mu, la, A1, A2, A2 * (1 + 1e-7L), 5e-4L, &tau);
}

/* W1 by the kernel, the 4 branches one after the other: its RHS calls. */
static long w1_kernel(w1_data *w)
{
	double A1[W1_N];
	long kev = 0;
	for (int i = 0; i < W1_N; i++)
		A1[i] = (i + 1) / 100.0;
	for (int b = 0; b < 4; b++) {
		const dps_rods r = {w1_rods[b / 2][0], w1_rods[b / 2][1]};
		dps_linear lm;
		dps_linear_modes(&r, &lm);
		long e = kernel_nnm(r.mu, r.lambda, lm.ratio[b % 2], A1, W1_N, w->o->tol, w->kA2[b]);
		if (e < 0) {
			fprintf(stderr, "W1: the kernel found no orbit on branch %d\n", b);
			exit(1);
		}
		kev += e;
	}
	return kev;
}

static void w1(const options *o)
{
	static w1_data w;
	w.o = o;
	double best = INFINITY, sum = 0, bestcpu = INFINITY, kbest = INFINITY, kbestcpu = INFINITY;
	long evals = 0, kev = 0;
	/* dps and the kernel in turn, so that both see the machine's same
	 * moments (other programs load it) */
	for (int rep = 0; rep < o->reps; rep++) {
		double k0 = now(), kc0 = cpu();
		kev = w1_kernel(&w);
		kbest = fmin(kbest, now() - k0);
		kbestcpu = fmin(kbestcpu, cpu() - kc0);
		long ev = 0;
		double t0 = now(), c0 = cpu();
		if (o->branches_parallel)
			pool_run(4, w1_branch, &w);
		else
			for (size_t b = 0; b < 4; b++)
				w1_branch(b, &w);
		for (int b = 0; b < 4; b++)
			ev += w.evals[b];
		double dt = now() - t0;
		bestcpu = fmin(bestcpu, cpu() - c0);
		best = fmin(best, dt);
		sum += dt;
		evals = ev;
	}
	printf("W1 NNM branches (%s, rtol = atol = %g, %s): 280 points\n", integ_name(o->integ), o->tol,
	       o->branches_parallel ? "the 4 branches on 2 threads" : "one thread");
	printf("  wall %.2f ms (best of %d; mean %.2f ms; CPU %.2f ms), %.0f points/s, %ld RHS evaluations (%.0f per point)\n",
	       1e3 * best, o->reps, 1e3 * sum / o->reps, 1e3 * bestcpu, 280 / best, evals, evals / 280.0);
	printf("  kernel (DOP853): wall %.2f ms (best of %d; CPU %.2f ms), %ld RHS evaluations (%.0f per point);\n"
	       "  dps/kernel = %.2f (CPU), %.2f (wall), RHS calls %.2f\n", 1e3 * kbest, o->reps,
	       1e3 * kbestcpu, kev, kev / 280.0, bestcpu / kbestcpu, best / kbest, (double)evals / kev);
	if (!o->ref)
		return;
	double t0 = now();
	pool_run(4 * W1_N, w1_ref_one, &w);
	double worst = 0, kworst = 0;
	for (int b = 0; b < 4; b++)
		for (int i = 0; i < W1_N; i++) {
			worst = fmax(worst, (double)fabsl((w.A2[b][i] - w.ref[b][i]) / w.ref[b][i]));
			kworst = fmax(kworst, (double)fabsl((w.kA2[b][i] - w.ref[b][i]) / w.ref[b][i]));
		}
	printf("  accuracy: max |A2 - A2_ref|/|A2_ref| = %.1e, the kernel's %.1e (reference: long-double"
	       " RK4, h = 5e-4, secant to 1e-16; %.1f s)\n", worst, kworst, now() - t0);
}

/* The REPL's "nnm mode=1 A1=0.01:0.01:0.7" in-process: branch 0 of W1
 * (mode 1 of mu = lambda = 1) at the default tolerances. */
static void repl_nnm(const options *o)
{
	static w1_data w;
	options d = *o;
	d.tol = DPS_RTOL_DEFAULT;
	w.o = &d;
	double best = INFINITY;
	for (int rep = 0; rep < o->reps; rep++) {
		double t0 = now();
		w1_branch(0, &w);
		best = fmin(best, now() - t0);
	}
	printf("REPL nnm mode=1 A1=0.01:0.01:0.7 in-process (%s, default tolerances): %.2f ms (best of %d),"
	       " %ld RHS evaluations\n", integ_name(o->integ), 1e3 * best, o->reps, w.evals[0]);
}

/* ------------------------------------------------------------------ W2 */
#define W2_E 4
#define W2_ORBITS 8
#define W2_CROSS 200
static const double w2_E[W2_E] = {-1.9, -1.5, -1.0, -0.8};
static const dps_rods w2_rods = {1, 1};

/* The largest |psi0| with a phi0 at energy E (Eq. 8 is even in psi0). */
static double psi_range(double E)
{
	double phi, lo = 0, hi = DPS_PI;
	if (dps_phi0_from_energy(&w2_rods, E, hi, &phi) == DPS_OK)
		return hi;
	for (int it = 0; it < 100; it++) {
		double m = 0.5 * (lo + hi);
		if (dps_phi0_from_energy(&w2_rods, E, m, &phi) == DPS_OK)
			lo = m;
		else
			hi = m;
	}
	return lo;
}

typedef struct {
	double psi0[W2_E][W2_ORBITS];
	/* rows (t, phi, psi, dphi, dpsi) per crossing of the run under test,
	 * of the references from rest, and of the per-crossing restart */
	double run[W2_E][W2_ORBITS][W2_CROSS][5];
	double refA[W2_E][W2_ORBITS][W2_CROSS][5];  /* the other integrator at 1e-15 */
	double refB[W2_E][W2_ORBITS][W2_CROSS][5];  /* this integrator at 1e-15 */
	double loc[W2_E][W2_ORBITS][W2_CROSS][5];   /* one crossing of the other at 1e-15 from run[k-1] */
	double kern[W2_E][W2_ORBITS][W2_CROSS][5];  /* the kernel's, from rest */
	int nA[W2_E][W2_ORBITS], nB[W2_E][W2_ORBITS];
	long kev[W2_E][W2_ORBITS];                  /* the kernel's RHS evaluations per orbit */
	double rk4[W2_E][W2_ORBITS][3][5];          /* long-double RK4 from rest, 3 crossings */
	dps_integrator other, self;
} w2_data;

static void w2_orbit(dps_integrator kind, double tol, double E, double psi0, double out[][5],
                     int *n)
{
	const dps_tol tl = {tol, tol};
	dps_control ctl = {.integrator = kind, .threads = 1};
	dps_table *t;
	dps_poincare(&w2_rods, E, &psi0, 1, W2_CROSS, 0, &tl, &ctl, &t);
	*n = t ? (int)t->nrows : 0;
	for (int k = 0; k < *n; k++) {
		out[k][0] = dps_table_get(t, k, 3);
		out[k][1] = dps_table_get(t, k, 4);
		out[k][2] = dps_table_get(t, k, 1);
		out[k][3] = dps_table_get(t, k, 6);
		out[k][4] = dps_table_get(t, k, 2);
	}
	dps_table_free(t);
}

static void w2_ref_one(size_t idx, void *ud)
{
	w2_data *w = ud;
	size_t e = idx / W2_ORBITS, j = idx % W2_ORBITS;
	double E = w2_E[e], psi0 = w->psi0[e][j], phi0;
	w2_orbit(w->other, 1e-15, E, psi0, w->refA[e][j], &w->nA[e][j]);
	w2_orbit(w->self, 1e-15, E, psi0, w->refB[e][j], &w->nB[e][j]);
	/* each crossing again from the run's previous one (dphi set to 0) */
	const dps_tol tl = {1e-15, 1e-15};
	dps_integ *in;
	dps_integ_new_kind(&w2_rods, &tl, w->other, &in);
	dps_phi0_from_energy(&w2_rods, E, psi0, &phi0);
	for (int k = 0; k < W2_CROSS; k++) {
		double y[4] = {phi0, psi0, 0, 0}, t0 = 0, tc;
		if (k > 0) {
			const double *p = w->run[e][j][k - 1];
			y[0] = p[1], y[1] = p[2], y[2] = 0, y[3] = p[4];
			t0 = p[0];
		}
		int found = 0;
		dps_integ_start(in, y, DPS_EVENT_DPHI_DOWN);
		dps_integ_until_event(in, 1e4, &tc, y, &found, NULL);
		double *q = w->loc[e][j][k];
		q[0] = found ? t0 + tc : NAN;
		for (int i = 0; i < 4; i++)
			q[1 + i] = found ? y[i] : NAN;
	}
	dps_integ_free(in, NULL);
	/* the first 3 crossings from rest by the long-double RK4 of the tests */
	ld Y[4] = {phi0, psi0, 0, 0}, tr = 0;
	for (int k = 0; k < 3; k++) {
		ref_until_event(1, 1, Y, &tr, 2, 5e-4L, 1e3L);
		w->rk4[e][j][k][0] = (double)tr;
		for (int i = 0; i < 4; i++)
			w->rk4[e][j][k][1 + i] = (double)Y[i];
	}
}

/* Point error: the larger of |dpsi|, |d dpsi| (the section's coordinates),
 * and the crossing-time error. */
static double pt_err(const double a[5], const double b[5])
{
	return fmax(fabs(a[2] - b[2]), fabs(a[4] - b[4]));
}

/* W2 by the kernel: the 32 orbits one after the other on one thread. */
static long w2_kernel(w2_data *w, double tol)
{
	long kev = 0;
	for (int e = 0; e < W2_E; e++)
		for (int j = 0; j < W2_ORBITS; j++) {
			double phi0;
			dps_phi0_from_energy(&w2_rods, w2_E[e], w->psi0[e][j], &phi0);
			long n = kernel_poincare(w2_rods.mu, w2_rods.lambda, phi0, w->psi0[e][j], W2_CROSS, tol,
			                         1e4, w->kern[e][j]);
			if (n < 0) {
				fprintf(stderr, "W2: the kernel missed a crossing (E = %g)\n", w2_E[e]);
				exit(1);
			}
			w->kev[e][j] = n;
			kev += n;
		}
	return kev;
}

/* W2 by dps on that many threads: its rows into w->run, the RHS
 * evaluations. */
static long w2_dps(const options *o, w2_data *w, int threads)
{
	const dps_tol tol = {o->tol, o->tol};
	long ev = 0;
	for (int e = 0; e < W2_E; e++) {
		dps_control ctl = {.integrator = o->integ, .threads = threads};
		dps_table *t;
		dps_status st = dps_poincare(&w2_rods, w2_E[e], w->psi0[e], W2_ORBITS, W2_CROSS, 0, &tol, &ctl, &t);
		if (st != DPS_OK || t->nrows != W2_ORBITS * W2_CROSS) {
			fprintf(stderr, "W2: E = %g: %s, %zu rows %s\n", w2_E[e], dps_status_string(st),
			        t ? t->nrows : 0, ctl.note);
			exit(1);
		}
		for (size_t r = 0; r < t->nrows; r++) {
			double *p = w->run[e][r / W2_CROSS][r % W2_CROSS];
			p[0] = dps_table_get(t, r, 3);
			p[1] = dps_table_get(t, r, 4);
			p[2] = dps_table_get(t, r, 1);
			p[3] = dps_table_get(t, r, 6);
			p[4] = dps_table_get(t, r, 2);
		}
		dps_table_free(t);
		ev += ctl.rhs_evals;
	}
	return ev;
}

/* W2 on 1 and 2 threads in turn, best wall time of each, and the speed-up
 * (issue 19 asks for >= 1.8x), beside the most that dealing each energy's 8
 * orbits in order to 2 threads as they free up can give: each orbit's work
 * taken as the kernel's RHS evaluations for it (dps's are the same to
 * 0.1 %), the speed-up is the total over the sum of each energy's longer
 * thread.  The load average is shown: on a shared machine the 2-thread run
 * also waits for others' turns. */
static void w2_threads(const options *o, w2_data *w)
{
	double load0[3] = {0}, load1[3] = {0};
	getloadavg(load0, 3);
	double best[2] = {INFINITY, INFINITY}, bestcpu[2] = {INFINITY, INFINITY};
	for (int rep = 0; rep < o->reps; rep++)
		for (int k = 0; k < 2; k++) {
			double t0 = now(), c0 = cpu();
			w2_dps(o, w, k + 1);
			best[k] = fmin(best[k], now() - t0);
			bestcpu[k] = fmin(bestcpu[k], cpu() - c0);
		}
	getloadavg(load1, 3);
	double total = 0, span = 0;
	for (int e = 0; e < W2_E; e++) {
		double busy[2] = {0, 0};
		for (int j = 0; j < W2_ORBITS; j++) {
			busy[busy[1] < busy[0]] += (double)w->kev[e][j];
			total += (double)w->kev[e][j];
		}
		span += fmax(busy[0], busy[1]);
	}
	printf("  1 -> 2 threads (best of %d each, in turn): wall %.1f -> %.1f ms (CPU %.1f -> %.1f ms): speed-up %.2fx"
	       " (target >= 1.8x);\n  the dealing in order allows at most %.2fx; load average %.2f at the start,"
	       " %.2f at the end, on %ld processors\n",
	       o->reps, 1e3 * best[0], 1e3 * best[1], 1e3 * bestcpu[0], 1e3 * bestcpu[1], best[0] / best[1],
	       total / span, load0[0], load1[0], sysconf(_SC_NPROCESSORS_ONLN));
}

static void w2(const options *o)
{
	static w2_data w;
	w.self = o->integ == DPS_INTEGRATOR_CVODE ? DPS_INTEGRATOR_CVODE : DPS_INTEGRATOR_DOP853;
	w.other = w.self == DPS_INTEGRATOR_CVODE ? DPS_INTEGRATOR_DOP853 : DPS_INTEGRATOR_CVODE;
	for (int e = 0; e < W2_E; e++) {
		double pm = psi_range(w2_E[e]);
		for (int j = 0; j < W2_ORBITS; j++)
			w.psi0[e][j] = pm * (-1.0 + (2.0 * j + 1.0) / W2_ORBITS);
	}
	double best = INFINITY, sum = 0, bestcpu = INFINITY, kbest = INFINITY, kbestcpu = INFINITY;
	long evals = 0, kev = 0;
	for (int rep = 0; rep < o->reps; rep++) {
		double k0 = now(), kc0 = cpu();
		kev = w2_kernel(&w, o->tol);
		kbest = fmin(kbest, now() - k0);
		kbestcpu = fmin(kbestcpu, cpu() - kc0);
		double t0 = now(), c0 = cpu();
		long ev = w2_dps(o, &w, o->threads);
		double dt = now() - t0;
		bestcpu = fmin(bestcpu, cpu() - c0);
		best = fmin(best, dt);
		sum += dt;
		evals = ev;
	}
	printf("W2 Poincare sections (%s, rtol = atol = %g, threads = %d): 6400 points\n",
	       integ_name(o->integ), o->tol, o->threads);
	printf("  wall %.1f ms (best of %d; mean %.1f ms; CPU %.1f ms), %.0f points/s, %ld RHS evaluations (%.0f per point)\n",
	       1e3 * best, o->reps, 1e3 * sum / o->reps, 1e3 * bestcpu, 6400 / best, evals, evals / 6400.0);
	printf("  kernel (DOP853, one thread): wall %.1f ms (best of %d; CPU %.1f ms), %ld RHS evaluations (%.0f per"
	       " point);\n  dps/kernel per crossing = %.2f (CPU), %.2f (wall), RHS calls %.2f\n", 1e3 * kbest,
	       o->reps, 1e3 * kbestcpu, kev, kev / 6400.0, bestcpu / kbestcpu, best / kbest,
	       (double)evals / kev);
	w2_threads(o, &w);
	if (!o->ref)
		return;
	double t0 = now();
	pool_run(W2_E * W2_ORBITS, w2_ref_one, &w);
	printf("  references (%.1f s): A = %s at 1e-15 from rest, B = %s at 1e-15 from rest,\n"
	       "  L = %s at 1e-15 restarted at each crossing of the run (local error per crossing)\n",
	       now() - t0, integ_name(w.other), integ_name(w.self), integ_name(w.other));
	double rk = 0;
	for (int e = 0; e < W2_E; e++)
		for (int j = 0; j < W2_ORBITS; j++)
			for (int k = 0; k < 3; k++)
				rk = fmax(rk, fmax(pt_err(w.refA[e][j][k], w.rk4[e][j][k]),
				                   fabs(w.refA[e][j][k][0] - w.rk4[e][j][k][0])));
	printf("  reference A vs long-double RK4 (h = 5e-4), first 3 crossings of all 32 orbits: %.1e\n", rk);
	double kerr = 0, derr = 0;  /* the kernel's and dps's, where a reference exists */
	for (int e = 0; e < W2_E; e++) {
		/* per crossing: every point against L.  From rest: each orbit over
		 * the crossings where A and B (two methods at 1e-15) agree to 1e-9,
		 * i.e. where a reference exists at all; on a chaotic orbit that
		 * ends after a few crossings (Lyapunov growth), on a regular one it
		 * covers all 200 */
		double loc = 0, loct = 0, full = 0, fullt = 0, chaos = 0;
		int nfull = 0, nmin = W2_CROSS, missing = 0;
		for (int j = 0; j < W2_ORBITS; j++) {
			int n = 0;
			for (int k = 0; k < W2_CROSS; k++) {
				if (isnan(w.loc[e][j][k][0]))
					missing++;
				loc = fmax(loc, pt_err(w.run[e][j][k], w.loc[e][j][k]));
				loct = fmax(loct, fabs(w.run[e][j][k][0] - w.loc[e][j][k][0]));
			}
			while (n < w.nA[e][j] && n < w.nB[e][j] && pt_err(w.refA[e][j][n], w.refB[e][j][n]) <= 1e-9
			       && fabs(w.refA[e][j][n][0] - w.refB[e][j][n][0]) <= 1e-9)
				n++;
			double oe = 0, ot = 0;
			for (int k = 0; k < n; k++) {
				oe = fmax(oe, pt_err(w.run[e][j][k], w.refA[e][j][k]));
				ot = fmax(ot, fabs(w.run[e][j][k][0] - w.refA[e][j][k][0]));
				kerr = fmax(kerr, fmax(pt_err(w.kern[e][j][k], w.refA[e][j][k]),
				                       fabs(w.kern[e][j][k][0] - w.refA[e][j][k][0])));
				derr = fmax(derr, fmax(oe, ot));
			}
			if (o->verbose) {
				double e50 = pt_err(w.run[e][j][49], w.refA[e][j][49]);
				double e100 = pt_err(w.run[e][j][99], w.refA[e][j][99]);
				double e200 = pt_err(w.run[e][j][199], w.refA[e][j][199]);
				printf("    E = %4.1f orbit %d psi0 = %+.4f: reference over %3d crossings; error at "
				       "crossing 50, 100, 200: %.1e %.1e %.1e; A - B at 200: %.1e\n", w2_E[e], j + 1,
				       w.psi0[e][j], n, e50, e100, e200, pt_err(w.refA[e][j][199], w.refB[e][j][199]));
			}
			if (n == W2_CROSS) {
				nfull++;
				full = fmax(full, oe);
				fullt = fmax(fullt, ot);
			} else
				chaos = fmax(chaos, fmax(oe, ot));
			if (n < nmin)
				nmin = n;
		}
		printf("  E = %4.1f: per crossing (vs L, all 1600 points%s): point %.1e, time %.1e\n"
		       "            from rest (vs A): %d of 8 orbits have a reference over all 200 crossings,"
		       " error there %.1e (time %.1e);\n"
		       "            the other %d only over their first >= %d crossings, error there %.1e\n",
		       w2_E[e], missing ? ", SOME NOT FOUND" : "", loc, loct, nfull, full, fullt,
		       W2_ORBITS - nfull, nmin, chaos);
	}
	printf("  from rest (vs A, where A and B agree), all orbits: dps %.1e, the kernel %.1e\n", derr, kerr);
}

int main(int argc, char **argv)
{
	options o = {DPS_INTEGRATOR_DOP853, 0, 5, 1, 0, 0, DPS_RTOL_DEFAULT};
	int do1 = 0, do2 = 0, dorepl = 0;
	for (int i = 1; i < argc; i++) {
		if (!strcmp(argv[i], "w1"))
			do1 = 1;
		else if (!strcmp(argv[i], "w2"))
			do2 = 1;
		else if (!strcmp(argv[i], "repl"))
			dorepl = 1;
		else if (!strcmp(argv[i], "-i") && i + 1 < argc)
			o.integ = !strcmp(argv[++i], "cvode") ? DPS_INTEGRATOR_CVODE : DPS_INTEGRATOR_DOP853;
		else if (!strcmp(argv[i], "-t") && i + 1 < argc)
			o.threads = atoi(argv[++i]);
		else if (!strcmp(argv[i], "-r") && i + 1 < argc)
			o.reps = atoi(argv[++i]);
		else if (!strcmp(argv[i], "-tol") && i + 1 < argc)
			o.tol = atof(argv[++i]);
		else if (!strcmp(argv[i], "-v"))
			o.verbose = 1;
		else if (!strcmp(argv[i], "-pb"))
			o.branches_parallel = 1;
		else if (!strcmp(argv[i], "-noref"))
			o.ref = 0;
		else {
			fprintf(stderr, "usage: %s [w1] [w2] [repl] [-i dop853|cvode] [-t threads] [-r reps] [-tol x] [-pb] [-v] [-noref]\n",
			        argv[0]);
			return 2;
		}
	}
	if (!do1 && !do2 && !dorepl)
		do1 = do2 = dorepl = 1;
	if (o.reps < 1)
		o.reps = 1;
	if (do1)
		w1(&o);
	if (do2)
		w2(&o);
	if (dorepl)
		repl_nnm(&o);
	return 0;
}
