/* cmd_beyond.c: the commands beyond the paper (core/floquet.h,
 * continuation.h, frequency_energy.h, lyapunov.h): floquet,
 * nnmcont, nnmfolds, fep, lyapunov: argument checks, then the core. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/continuation.h"
#include "core/floquet.h"
#include "core/frequency_energy.h"
#include "core/lyapunov.h"
#include "lang/cmd_shared.h"

/* lyapunov warns of rows whose estimated relative error is over this:
 * 10 digits are printed */
#define LYAP_PRINTED_ERR 5e-11

/* Amplitudes inside (-pi, pi), as for nnm (Sect. 2.2). */
#define AMPLITUDE_LIMIT DPS_PI


static int cmd_floquet(dps_call *c, value *out)
{
	dps_rods r;
	dps_tol tol;
	if (analysis_rods(c, &r) || analysis_tol(c, &tol) || analysis_mode(c, 0)
	    || analysis_amplitudes(c, 1, 1, AMPLITUDE_LIMIT))
		return -1;
	/* the shooting of nnm, then one period with the variational equations */
	const double points = (double)call_list(c, 1)->n;
	if (analysis_work(c, 6.0 * points * dps_tau_max(&r), 13.0 * points))
		return -1;
	double Eend;
	if (analysis_energy_end(c, 2, &r, &Eend))
		return -1;
	size_t n;
	double *A1 = analysis_doubles(c, 1, &n);
	if (!A1)
		return -1;
	dps_control ctl;
	analysis_control(c, &ctl);
	dps_table *t = NULL;
	dps_status st = dps_floquet_nnm(&r, (int)call_num(c, 0), A1, n, Eend, &tol, &ctl, &t);
	free(A1);
	return analysis_finish(c, st, &ctl, t, n, out);
}

/* The options shared by nnmcont and nnmfolds: mode, Eend, ds, maxsteps at
 * parameters 0, e, e + 1, e + 2. */
static int cont_options(dps_call *c, const dps_rods *r, int e, dps_cont_opts *o)
{
	if (analysis_mode(c, 0))
		return -1;
	*o = (dps_cont_opts){.mode = (int)call_num(c, 0), .by = DPS_CONT_STEPS};
	return analysis_energy_end(c, e, r, &o->Eend) || analysis_cont_steps(c, e + 1, &o->ds, &o->maxsteps);
}

static int cmp_double(const void *a, const void *b)
{
	const double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

/* How many of v[0..n) no row of t has in column col (to 1e-8, the
 * landing's accuracy many times over), with the first such in *first;
 * only rows whose column key equals keyval count (key < 0: every row).
 * Sorted and searched: (n + rows) log rows, whatever the lengths.
 * SIZE_MAX when out of memory. */
static size_t unreached(const dps_table *t, size_t col, long key, double keyval, const double *v,
                        size_t n, double *first)
{
	double *x = malloc((t->nrows ? t->nrows : 1) * sizeof *x);
	if (!x)
		return SIZE_MAX;
	size_t m = 0, miss = 0;
	for (size_t i = 0; i < t->nrows; i++)
		if (key < 0 || dps_table_get(t, i, (size_t)key) == keyval)
			x[m++] = dps_table_get(t, i, col);
	qsort(x, m, sizeof *x, cmp_double);
	for (size_t k = 0; k < n; k++) {
		/* the first x >= v - tol, then whether it is within tol */
		const double tol = 1e-8 * fmax(1, fabs(v[k]));
		size_t lo = 0, hi = m;
		while (lo < hi) {
			size_t mid = lo + (hi - lo) / 2;
			if (x[mid] < v[k] - tol)
				lo = mid + 1;
			else
				hi = mid;
		}
		if (!(lo < m && x[lo] <= v[k] + tol) && miss++ == 0)
			*first = v[k];
	}
	free(x);
	return miss;
}

static int cmd_nnmcont(dps_call *c, value *out)
{
	dps_rods r;
	dps_tol tol;
	dps_cont_opts o;
	if (analysis_rods(c, &r) || analysis_tol(c, &tol) || cont_options(c, &r, 3, &o))
		return -1;
	static const char *const bys[] = {"steps", "A1", "A2", "E"};
	const char *by = call_str(c, 1);
	int k = 0;
	while (k < 4 && strcmp(by, bys[k]) != 0)
		k++;
	if (k == 4)
		return call_error(c, 1, "by must be \"steps\", \"A1\", \"A2\" or \"E\" (it is \"%s\")", by);
	o.by = (dps_cont_by)k;
	/* each step: a Newton solve with the half-period sensitivities, then
	 * the monodromy over one period */
	if (analysis_work(c, 10.0 * (double)o.maxsteps * dps_tau_max(&r), 14.0 * (double)o.maxsteps))
		return -1;
	if (o.by == DPS_CONT_STEPS && c->given[2])
		return call_error(c, 2, "at is for by = \"A1\", \"A2\" or \"E\"");
	if (o.by != DPS_CONT_STEPS && !c->given[2])
		return call_error(c, -1, "by = \"%s\" needs the values at=...", by);
	double *at = NULL;
	if (o.by != DPS_CONT_STEPS) {
		at = analysis_doubles(c, 2, &o.nat);
		if (!at)
			return -1;
		o.at = at;
	}
	dps_control ctl;
	analysis_control(c, &ctl);
	dps_table *t = NULL;
	dps_status st = dps_nnm_continue(&r, &o, &tol, &ctl, &t, NULL);
	/* the end of a family is part of the result; a warning only when it
	 * comes before Eend or leaves a value of `at` without a row */
	int bad = 0;
	if (st == DPS_OK && t->nrows > 0) {
		static const size_t col[] = {0, 0, 1, 4};   /* A1, A2, E of the table */
		dps_levels lv;
		dps_levels_of(&r, &lv);
		double first = NAN, Eend = isnan(o.Eend) ? dps_levels_saddle(&lv) : o.Eend;
		const double Elast = dps_table_get(t, t->nrows - 1, 4);
		size_t miss = at ? unreached(t, col[o.by], -1, 0, at, o.nat, &first) : 0;
		if (miss == SIZE_MAX)
			bad = call_error(c, -1, "out of memory");
		else if (miss)
			bad = call_warn(c, -1, "%zu of %zu values of at have no row (the first: %s = %g): %s", miss,
			                    o.nat, by, first, ctl.note);
		else if (!at && !(Elast >= Eend - 1e-9 * fmax(1, fabs(Eend))))
			bad = call_warn(c, -1, "the family ends at E = %.8g, before Eend = %g: %s", Elast, Eend,
			                    ctl.note);
	}
	free(at);
	if (bad) {
		dps_table_free(t);
		return -1;
	}
	if (st == DPS_OK && t->nrows > 0)
		ctl.note[0] = '\0';   /* the end, folds and stability changes: judged above */
	return analysis_finish(c, st, &ctl, t, 0, out);
}

static int cmd_nnmfolds(dps_call *c, value *out)
{
	dps_rods r;
	dps_tol tol;
	dps_cont_opts o;
	if (analysis_rods(c, &r) || analysis_tol(c, &tol) || cont_options(c, &r, 1, &o))
		return -1;
	dps_control ctl;
	analysis_control(c, &ctl);
	dps_table *t = NULL, *ev = NULL;
	if (analysis_work(c, 10.0 * (double)o.maxsteps * dps_tau_max(&r), 5.0 * (double)o.maxsteps))
		return -1;
	dps_status st = dps_nnm_continue(&r, &o, &tol, &ctl, &t, &ev);
	dps_table_free(t);
	/* the events known to fewer digits than printed (the end itself is in the table) */
	for (size_t i = 0; st == DPS_OK && i < ev->nrows; i++)
		if (dps_table_get(ev, i, DPS_CONT_EV_ERR) > DPS_CONT_EVENT_ERR
		    && call_warn(c, -1, "the event of kind %g at E = %.6g is located to ~%.0e only (err)",
		                  dps_table_get(ev, i, DPS_CONT_EV_KIND), dps_table_get(ev, i, DPS_CONT_EV_E),
		                  dps_table_get(ev, i, DPS_CONT_EV_ERR))) {
			dps_table_free(ev);
			return -1;
		}
	if (st == DPS_OK)
		ctl.note[0] = '\0';   /* the events table holds what the note says */
	return analysis_finish(c, st, &ctl, ev, 0, out);
}

static int cmd_fep(dps_call *c, value *out)
{
	dps_rods r;
	dps_tol tol;
	if (analysis_rods(c, &r) || analysis_tol(c, &tol))
		return -1;
	dps_levels lv;
	dps_levels_of(&r, &lv);
	size_t n;
	double *E = analysis_doubles(c, 0, &n);
	if (!E)
		return -1;
	const double top = dps_levels_saddle(&lv);
	for (size_t k = 0; k < n; k++)
		if (!(E[k] > lv.Emin && E[k] <= top)) {
			char at[32] = "";
			if (n > 1)
				snprintf(at, sizeof at, " (element %zu)", k + 1);
			if (lv.Es < lv.Esep)
				call_error(c, 0, "E = %g%s is outside (Emin, Es] = (%g, %g] (Eqs. 9, 12)", E[k], at,
				           lv.Emin, top);
			else
				call_error(c, 0, "E = %g%s is outside (Emin, Esep] = (%g, %g] (Eqs. 9, 11)", E[k], at,
				           lv.Emin, top);
			free(E);
			return -1;
		}
	const double branches = call_num(c, 1);
	if (branches != 0 && !(branches >= 2 && branches <= DPS_CONT_QMAX)) {
		free(E);
		return call_error(c, 1, "branches must be 0 or from 2 to %d (it is %g)", DPS_CONT_QMAX, branches);
	}
	dps_control ctl;
	analysis_control(c, &ctl);
	dps_table *t = NULL;
	/* a continuation of each family up to the energies; with branches,
	 * bif's and up to a few tens of branches (periods up to 20 linear) */
	const double work = branches ? 40.0 : 2.0;
	if (analysis_work(c, work * 2000.0 * dps_tau_max(&r), (branches ? 20.0 : 2.0) * 15.0 * (double)n)) {
		free(E);
		return -1;
	}
	int skipped = 0, twins = 0;
	dps_status st = dps_fep(&r, E, n, (int)branches, &tol, &ctl, &t, &skipped, &twins);
	/* every family at every E, or a warning naming the first gap: below
	 * the family's first point (the linear mode at amplitude DPS_CONT_START,
	 * Eq. 16) or past its end (ctl.note) */
	int bad = 0, warned = 0;
	dps_linear lm;
	dps_linear_modes(&r, &lm);
	for (int mode = 1; mode <= 2 && st == DPS_OK && !bad; mode++) {
		double first = NAN;
		/* the family's own rows: branch = mode */
		size_t miss = unreached(t, 1, 10, mode, E, n, &first);
		if (!miss)
			continue;
		if (miss == SIZE_MAX) {
			bad = call_error(c, -1, "out of memory");
			break;
		}
		warned = 1;
		const double b = lm.ratio[mode - 1], a = DPS_CONT_START / sqrt(1 + b * b);
		const double Estart = dps_energy(&r, (const double[4]){a, b * a, 0, 0});
		if (first < Estart)
			bad = call_warn(c, 0, "NNM%d has no row at %zu of %zu energies: E = %.10g is below its "
			                    "first point, E = %.10g at amplitude %g", mode, miss, n, first, Estart,
			                    DPS_CONT_START);
		else
			bad = call_warn(c, 0, "NNM%d has no row at %zu of %zu energies (the first: E = %g): %s",
			                    mode, miss, n, first, ctl.note);
	}
	free(E);
	if (!bad && skipped)
		bad = call_warn(c, 1, "%d of the branches at the bifurcation points do not start (see branch)",
		                skipped);
	/* not a defect of the rows, but a figure of "both families" would
	 * otherwise draw one family twice: said, as the ids skip nothing */
	if (!bad && twins)
		bad = call_warn(c, 1, "%d branch%s left out: each is one listed before, its orbits from either end or "
		                      "their mirror images (a family 2 that is family 1 traversed the other way, or a "
		                      "branch joining two points, found from both)", twins, twins > 1 ? "es" : "");
	if (bad) {
		dps_table_free(t);
		return -1;
	}
	if (warned && t->nrows == 0)
		return analysis_result(c, t, out);   /* already said, and better than "no rows" */
	if (st == DPS_OK)
		ctl.note[0] = '\0';   /* where the families end: every E has its rows */
	return analysis_finish(c, st, &ctl, t, 0, out);
}

static int cmd_lyapunov(dps_call *c, value *out)
{
	dps_rods r;
	dps_tol tol;
	if (analysis_rods(c, &r) || analysis_tol(c, &tol) || analysis_angles(c, 1))
		return -1;
	const double tend = call_num(c, 2);
	if (!(tend > 0))
		return call_error(c, 2, "tend must be > 0 (it is %g)", tend);
	dps_list *le = call_list(c, 0), *lp = call_list(c, 1);
	if ((double)le->n * (double)lp->n * tend > ANALYSIS_LYAP_WORK_MAX)
		return call_error(c, 2, "%zu x %zu orbits to tend = %g is more than the limit of %.0f time units",
		                  le->n, lp->n, tend, ANALYSIS_LYAP_WORK_MAX);
	if (analysis_work(c, 2.0 * (double)le->n * (double)lp->n * tend, 5.0 * (double)le->n * (double)lp->n))
		return -1;
	size_t nE, np;
	double *E = analysis_doubles(c, 0, &nE);
	double *psi0 = E ? analysis_doubles(c, 1, &np) : NULL;
	if (!psi0) {
		free(E);
		return -1;
	}
	dps_control ctl;
	analysis_control(c, &ctl);
	dps_table *t = NULL;
	dps_status st = dps_lyapunov(&r, E, nE, psi0, np, tend, &tol, &ctl, &t);
	free(E);
	free(psi0);
	/* a nan row is visible and documented; a table of nothing but is not a result */
	if (st == DPS_OK && analysis_nans(t, 3) == t->nrows
	    && call_warn(c, -1, "lambda_max is nan at every (E, psi0): no phi0 gives any of those E at rest "
	                     "(Eq. 8)")) {
		dps_table_free(t);
		return -1;
	}
	/* orbits whose error grew past the 10 digits printed (chaotic ones past
	 * their horizon: one or two real) */
	size_t past = 0, first = 0;
	for (size_t i = 0; st == DPS_OK && i < t->nrows; i++)
		if (dps_lyapunov_rel_err(dps_table_get(t, i, 3), tend, tol.rtol) > LYAP_PRINTED_ERR && past++ == 0)
			first = i;
	if (past && call_warn(c, -1, "lambda_max of %zu of %zu orbits (the first: E = %g, psi0 = %g, %.3g) is "
	                      "good to fewer digits than printed: the integrator's error grows with the "
	                      "deviation, by exp(lambda_max tend) = %.1e; once that passes 1/rtol (a chaotic "
	                      "orbit past its horizon) it is a finite-time estimate good to a digit or two",
	                      past, t->nrows,
	                      dps_table_get(t, first, 0), dps_table_get(t, first, 1), dps_table_get(t, first, 3),
	                      exp(dps_table_get(t, first, 3) * tend))) {
		dps_table_free(t);
		return -1;
	}
	return analysis_finish(c, st, &ctl, t, nE * np, out);
}

static const dps_param p_floquet[] = {
	{.name = "mode", .type = P_INT, .help = "1: in-phase NNM1, 2: out-of-phase NNM2"},
	{.name = "A1", .type = P_NUMLIST, .help = "phi(0) amplitudes, rad, as for nnm"},
	{.name = "Eend", .type = P_NUM, .def = "min(Esep,Es)", .help = "as for nnm"},
};
static const dps_param p_nnmcont[] = {
	{.name = "mode", .type = P_INT, .help = "1: in-phase family, 2: out-of-phase family"},
	{.name = "by", .type = P_STR, .def = "steps",
	 .help = "\"steps\": every continuation point; \"A1\", \"A2\", \"E\": land on the values `at`"},
	{.name = "at", .type = P_NUMLIST, .def = "none",
	 .help = "values of A1 (rad), A2 (rad) or E to land on, each wherever the family crosses it"},
	{.name = "Eend", .type = P_NUM, .def = "min(Esep,Es)",
	 .help = "stop at this energy (by default the lower separatrix, Eqs. 11-12)"},
	{.name = "ds", .type = P_NUM, .def = "0.02",
	 .help = "first arclength step in (A1, A2, T/T_lin), at most 0.1"},
	{.name = "maxsteps", .type = P_INT, .def = "2000", .help = "bound on the continuation steps"},
};
static const dps_param p_nnmfolds[] = {
	{.name = "mode", .type = P_INT, .help = "1: in-phase family, 2: out-of-phase family"},
	{.name = "Eend", .type = P_NUM, .def = "min(Esep,Es)",
	 .help = "stop at this energy (by default the lower separatrix, Eqs. 11-12)"},
	{.name = "ds", .type = P_NUM, .def = "0.02", .help = "first arclength step, at most 0.1"},
	{.name = "maxsteps", .type = P_INT, .def = "2000", .help = "bound on the continuation steps"},
};
static const dps_param p_fep[] = {
	{.name = "E", .type = P_NUMLIST, .help = "energies in (Emin, min(Esep, Es)] (Eqs. 9, 11-12)"},
	{.name = "branches", .type = P_INT, .def = "0",
	 .help = "0: the two families only; 2 to 12: also the branches at their points -1 and p:q up to this q (bif)"},
};
static const dps_param p_lyapunov[] = {
	{.name = "E", .type = P_NUMLIST, .help = "energies (Eq. 8)"},
	{.name = "psi0", .type = P_NUMLIST,
	 .help = "psi(0) of each orbit, rad, |psi0| <= 1000; phi0 from Eq. (8), at rest"},
	{.name = "tend", .type = P_NUM, .def = "200", .help = "time of each orbit, non-dimensional"},
};

const dps_builtin dps_beyond_commands[] = {
	{.name = "floquet", .is_command = 1, DPS_PARAMS(p_floquet), .fn = cmd_floquet,
	 .summary = "Floquet multipliers of the NNM orbits",
	 .columns = "A1 A2 omega period re1 im1 re2 im2 stable z trivial_err det_err",
	 .equations = "Sect. 3.2.1 (orbits)",
	 .help = "The orbits of `nnm` (same arguments, same end and warnings) and their monodromy matrix M, "
	         "integrated with the variational equations of Eqs. (6)-(7) over one period.  M is symplectic, so with "
	         "a = tr M, b = (a^2 - tr M^2)/2 the multipliers l solve z^2 - a z + b - 2 = 0, z = l + 1/l: "
	         "the root nearer 2 is the trivial pair (l = 1), the other z the non-trivial pair "
	         "(re1, im1), (re2, im2).  stable = 1 when that pair lies on the unit circle within 1e-4 "
	         "(|z| <= 2); it leaves through +1 at z = 2, through -1 at z = -2.  The multipliers are good to "
	         "about the error of M, 1e-10 to 1e-9 at the default tolerances; trivial_err = |z_trivial - 2| and "
	         "det_err = |det M - 1| measure it for each orbit, and a warning names orbits where either is "
	         "over 1e-9.",
	 .example = "floquet mode=2 A1=0.2:0.2:0.6"},
	{.name = "nnmcont", .is_command = 1, DPS_PARAMS(p_nnmcont), .fn = cmd_nnmcont,
	 .summary = "NNM families by pseudo-arclength continuation",
	 .columns = "A1 A2 omega period E s fold stable re1 im1 re2 im2 z return_err dE",
	 .equations = "Eqs. (6)-(8), (11), (16)",
	 .help = "The family of linear mode `mode` (Eq. 16) continued as the orbits from rest at (A1, A2) "
	         "through phi = psi = 0 at T/4 (as for nnm; at rest again at -(A1, A2) at T/2), in the unknowns "
	         "(A1, A2, T/T_lin).  Newton uses the quarter-period sensitivities of the variational equations; "
	         "tangent predictor bent by the last point's curvature, arclength corrector, step halved on "
	         "failure and grown after easy steps, so folds are passed.  omega = 2 pi/period, E from Eq. (8), "
	         "s the arclength, fold the number of folds of the output parameter (A1 for by = \"steps\") passed "
	         "before the row, stable and the non-trivial multipliers as in `floquet`, return_err = "
	         "max |y(T/2) + y(0)| (at rest at -(A1, A2) at T/2: the return over the period, checked at half of it "
	         "as for nnm), dE = |E(T/2) - E(0)|.  A2 and omega are good to about 1e-11 relative, as for "
	         "nnm.  The family ends at Eend (default the lower separatrix energy, min(Esep, Es)), where phi or psi has most of its power above the "
	         "fundamental (no longer a normal mode: an internal resonance), at a period over 20 linear periods "
	         "(a separatrix), at an amplitude near pi, or when the step gets below 1e-7; a warning names "
	         "the end, with the folds and stability changes met (see nnmfolds for all the events), when the "
	         "family ends before Eend or a value of `at` has no row, rows good to fewer than 10 digits, and "
	         "rows whose z is good to fewer than 9 (relative to max(1, |z|)), from the floor rotate names "
	         "(at mu = 10, lambda = 0.1 NNM2's z near its end is off by 1.2e-9, the floor 2e-9).",
	 .example = "nnmcont mode=2 by=\"A1\" at=0.1:0.1:0.3"},
	{.name = "nnmfolds", .is_command = 1, DPS_PARAMS(p_nnmfolds), .fn = cmd_nnmfolds,
	 .summary = "folds, bifurcations and the end of an NNM family", .columns = "kind A1 A2 E omega err p q",
	 .equations = "Eqs. (8), (11)",
	 .help = "The events met by `nnmcont` along family `mode`: kind 1, 2, 3 a fold in A1, A2, E (its "
	         "derivative along the family changes sign; located by regula falsi on it), "
	         "kind 4, 5 the non-trivial Floquet pair leaving the unit circle through +1, -1 (stability "
	         "lost), kind 6, 7 returning through +1, -1, kind 0 the last point of the family; p, q = 0, 1 at "
	         "+1, 1, 2 at -1, else 0, 0 (the multiplier exp(2 pi i p/q); `bif` adds the points p:q).  err is how "
	         "far along the family (arclength in A1, A2, T/T_lin) the event may be from its row: the noise "
	         "of what changes sign there over its slope, 1e-11 or less for a sharp fold, 0 for an end that "
	         "is not located (the last point reached, or the landing on Eend); A1 .. omega are good to about "
	         "err times their rates along the family, and a warning names an event with err over 1e-9.",
	 .example = "nnmfolds mode=2 ds=0.05"},
	{.name = "fep", .is_command = 1, DPS_PARAMS(p_fep), .fn = cmd_fep,
	 .summary = "frequency-energy data of both NNM families",
	 .columns = "mode E omega stable rho p q A1 A2 period branch parent type bp bq family V1 V2",
	 .equations = "Eqs. (8), (15)",
	 .help = "Both families continued (as in nnmcont, with its accuracy and ends) and landed on each E: one "
	         "row per crossing, mode 1 rows first.  rho is the other family's frequency at the same energy "
	         "over this orbit's frequency: omega_NNM2(E)/omega for mode 1, omega_NNM1(E)/omega for mode 2 "
	         "(the other family's first orbit at E; nan where it ended below E).  p, q (coprime, at most 5) "
	         "is the lowest-order ratio p/q that rho passes since the previous row of the same mode (the "
	         "first row from the linear ratio of Eq. 15), else 0, 0: an internal resonance p:q, where the "
	         "two families at one energy have commensurate frequencies; it is labelled on both families, "
	         "p:q on one and q:p on the other, between the same two energies.  An energy that a family does not reach "
	         "(below its first point, the linear mode at amplitude 1e-3, or past its end) has no row of that "
	         "family, with a warning; a warning also names rows good to fewer than 10 digits.  branch is 1 "
	         "and 2 for the families (parent, type, bp, bq, family, V1, V2 0).  With branches = qmax the two "
	         "families of orbits that split off each family where `bif mode=.. qmax=..` finds type 4 (-1) "
	         "or 5 (p:q) follow, each continued as by `branch family=1` and `family=2` and landed on the "
	         "same E, and the one branch of each point of type 2 or 3 (+1), as by `branch`: branch 3, 4, "
	         "... in the order found (mode 1's first, each point's family 1 then 2), "
	         "parent and mode the family it splits off, type and bp:bq those of its point, family as for "
	         "`branch`, A1 A2 V1 V2 the orbit's start (at rest at (A1, A2), through phi = psi = 0 with "
	         "velocities (V1, V2), or at (A1, A2, 0, V2) for type 3), period its own (2T, qT, T at +1), rho against the other family, p q 0; a branch "
	         "that does not start (Newton finds no orbit off the point) is counted in a warning, and so "
	         "is a branch left out as one listed before.  Each orbit is listed once: a branch's orbit meets "
	         "its reversal's fixed set twice a period (at rest, or through phi = psi = 0, at its start and "
	         "half a period on; a half-turn orbit is at minus its start then), and a row whose orbit a branch listed before, from either end, is left "
	         "out (the same E to 1e-8, the same period and a start equal to the other's start or to its "
	         "state half a period on, or to minus either, its mirror image (phi, psi) -> -(phi, psi): "
	         "another orbit on the same curve of the plot, to 1e-7); a branch whose every row more than 0.12 from the points of "
	         "its type and p:q (and their mirror images) is such is left out whole (a family 2 that is "
	         "family 1 traversed the other way; a branch joining two points, found from both).",
	 .example = "fep E=-1.9:0.3:-1.3"},
	{.name = "lyapunov", .is_command = 1, DPS_PARAMS(p_lyapunov), .fn = cmd_lyapunov,
	 .summary = "largest Lyapunov exponent over a grid of (E, psi0)", .columns = "E psi0 phi0 lambda_max dE",
	 .equations = "Eqs. (6)-(8)",
	 .help = "For each E (outer) and psi0, the orbit from rest with phi0 in [0, pi] from Eq. (8), and one "
	         "deviation vector integrated with it (variational equations); every 1 time unit the deviation "
	         "is projected onto the tangent space of the energy surface (its component along grad E "
	         "removed) and renormalised; lambda_max = the mean log growth per time.  nan where no phi0 "
	         "exists (a warning when that is every row); dE = |E(tend) - E(0)|.  Regular orbits give a "
	         "value decaying like log(tend)/tend, chaotic ones a positive limit.  A chaotic orbit's "
	         "error grows like exp(lambda_max t), and lambda_max's by about rtol exp(lambda_max tend) / "
	         "(lambda_max tend) of itself: a warning counts the rows where that passes 5e-11 (10 digits are "
	         "printed); past exp(lambda_max tend) ~ 1/rtol the orbit computed is a neighbour of the true one "
	         "and lambda_max a finite-time estimate good to a digit or two.  Regular orbits agree to 7 "
	         "digits or more between rtol = 1e-11 and 1e-13.  The grid times tend is limited to 1e6.",
	 .example = "lyapunov E=[-1.9, -0.8] psi0=0 tend=20"},
	{0},
};
