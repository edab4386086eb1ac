/* cmd_paper.c: the paper's own analyses of the model (Sects. 2-3.2.1):
 * linear, levels, energy, emap, simulate, fscan, nnm, poincare: argument
 * checks, then the core.  Its approximations are cmd_approx.c, what goes
 * beyond it cmd_beyond.c. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lang/cmd_shared.h"

/* Amplitudes must stay inside (-pi, pi): the region the paper studies (Sect. 2.2). */
#define AMPLITUDE_LIMIT DPS_PI
#define MAX_ROWS 10000000.0

static int cmd_linear(dps_call *c, value *out)
{
	dps_rods r;
	if (analysis_rods(c, &r))
		return -1;
	dps_linear lm;
	dps_linear_modes(&r, &lm);
	static const char *const names[] = {"mode", "omega", "ratio"};
	dps_table *t = dps_table_new(3, names);
	if (!t)
		return call_error(c, -1, "out of memory");
	for (int k = 0; k < 2; k++) {
		double row[3] = {k + 1, lm.omega[k], lm.ratio[k]};
		dps_table_add_row(t, row);
	}
	return analysis_result(c, t, out);
}

static int cmd_levels(dps_call *c, value *out)
{
	dps_rods r;
	if (analysis_rods(c, &r))
		return -1;
	dps_levels lv;
	dps_levels_of(&r, &lv);
	static const char *const names[] = {"Emin", "Esep", "Es", "Emax"};
	dps_table *t = dps_table_new(4, names);
	double row[4] = {lv.Emin, lv.Esep, lv.Es, lv.Emax};
	if (!t || dps_table_add_row(t, row)) {
		dps_table_free(t);
		return call_error(c, -1, "out of memory");
	}
	return analysis_result(c, t, out);
}

/* energy: pairs of (phi0, psi0) (a number broadcasts against a list) */
static int cmd_energy(dps_call *c, value *out)
{
	dps_rods r;
	if (analysis_rods(c, &r) || analysis_angles(c, 0) || analysis_angles(c, 1) || analysis_velocities(c, 2)
	    || analysis_velocities(c, 3))
		return -1;
	dps_list *l[4];
	size_t n = 1;
	for (int i = 0; i < 4; i++) {
		l[i] = call_list(c, i);
		if (l[i]->n > 1) {
			if (n > 1 && l[i]->n != n)
				return call_error(c, i, "%s has %zu values but another argument %zu", c->b->params[i].name,
				                  l[i]->n, n);
			n = l[i]->n;
		}
	}
	static const char *const names[] = {"E", "phi0", "psi0", "dphi0", "dpsi0"};
	dps_table *t = dps_table_new(5, names);
	if (!t)
		return call_error(c, -1, "out of memory");
	for (size_t k = 0; k < n; k++) {
		double y[4], row[5];
		for (int i = 0; i < 4; i++)
			y[i] = l[i]->v[l[i]->n > 1 ? k : 0].num;
		row[0] = dps_energy(&r, y);   /* Eqs. (1)-(2), Eq. (8) at rest */
		for (int i = 0; i < 4; i++)
			row[i + 1] = y[i];
		if (dps_table_add_row(t, row)) {
			dps_table_free(t);
			return call_error(c, -1, "out of memory");
		}
	}
	return analysis_result(c, t, out);
}

/* emap: Eq. (8) over the grid phi0 x psi0 (Fig. 2) */
static int cmd_emap(dps_call *c, value *out)
{
	dps_rods r;
	if (analysis_rods(c, &r) || analysis_angles(c, 0) || analysis_angles(c, 1))
		return -1;
	dps_list *a = call_list(c, 0), *b = call_list(c, 1);
	if ((double)a->n * (double)b->n > MAX_ROWS)
		return call_error(c, -1, "the grid has %zu x %zu points, more than the limit %.0f", a->n, b->n, MAX_ROWS);
	if (analysis_work(c, 0, 3.0 * (double)a->n * (double)b->n))
		return -1;
	static const char *const names[] = {"phi0", "psi0", "E"};
	dps_table *t = dps_table_new(3, names);
	if (!t)
		return call_error(c, -1, "out of memory");
	for (size_t i = 0; i < a->n; i++)
		for (size_t j = 0; j < b->n; j++) {
			double y[4] = {a->v[i].num, b->v[j].num, 0, 0};
			double row[3] = {y[0], y[1], dps_energy(&r, y)};
			if (dps_table_add_row(t, row)) {
				dps_table_free(t);
				return call_error(c, -1, "out of memory");
			}
		}
	return analysis_result(c, t, out);
}

static int cmd_simulate(dps_call *c, value *out)
{
	dps_rods r;
	dps_tol tol;
	if (analysis_rods(c, &r) || analysis_tol(c, &tol) || analysis_angles(c, 0) || analysis_angles(c, 1)
	    || analysis_velocities(c, 2) || analysis_velocities(c, 3))
		return -1;
	double y0[4] = {call_num(c, 0), call_num(c, 1), call_num(c, 2), call_num(c, 3)};
	double tend = call_num(c, 4), dt = call_num(c, 5), project = call_num(c, 6);
	if (tend <= 0)
		return call_error(c, 4, "tend must be > 0 (it is %g)", tend);
	if (tend > 1e7)
		return call_error(c, 4, "tend = %g is beyond the limit 1e7", tend);
	if (dt <= 0)
		return call_error(c, 5, "dt must be > 0 (it is %g)", dt);
	dps_control ctl;
	analysis_control(c, &ctl);
	analysis_sink sink;
	/* streamed rows are not kept: their bound is one of time, not memory */
	const int stream = analysis_stream(c, &ctl, &sink);
	const double max_rows = stream ? DPS_TABLE_MAX_STREAMED : MAX_ROWS;
	if (tend / dt + 1 > max_rows) {
		char rows[64];
		format_count(rows, sizeof rows, floor(tend / dt) + 1);
		return call_error(c, 5, "tend/dt gives %s rows, more than the limit %.0f%s", rows, max_rows,
		                  stream ? " (streamed)" : "");
	}
	if (project != 0 && project != 1)
		return call_error(c, 6, "project must be 1 (E held to E(0)) or 0 (E left free) (it is %g)", project);
	if (analysis_work(c, tend, 6 * (tend / dt + 1)))
		return -1;
	dps_table *t = NULL;
	dps_status st = dps_simulate(&r, y0, tend, dt, (int)project, &tol, &ctl, &t);
	if (stream)
		return analysis_finish_streamed(c, st, &ctl, t, 0, out);
	return analysis_finish(c, st, &ctl, t, 0, out);
}

static int cmd_fscan(dps_call *c, value *out)
{
	dps_rods r;
	dps_tol tol;
	if (analysis_rods(c, &r) || analysis_tol(c, &tol))
		return -1;
	double A1 = call_num(c, 0);
	if (A1 == 0 || fabs(A1) >= AMPLITUDE_LIMIT)
		return call_error(c, 0, A1 == 0 ? "A1 must not be 0" : "A1 = %g is beyond the limit |A1| < pi", A1);
	if (analysis_amplitudes(c, 1, 0, AMPLITUDE_LIMIT))
		return -1;
	dps_list *l = call_list(c, 1);
	if (analysis_work(c, (double)l->n * dps_tau_max(&r), 3.0 * (double)l->n))
		return -1;
	size_t n;
	double *A2 = analysis_doubles(c, 1, &n);
	if (!A2)
		return -1;
	dps_control ctl;
	analysis_control(c, &ctl);
	dps_table *t = NULL;
	dps_status st = dps_fscan(&r, A1, A2, l->n, &tol, &ctl, &t);
	free(A2);
	/* a nan row is visible and documented; a table of nothing but is not a result */
	if (st == DPS_OK && analysis_nans(t, 1) == n
	    && call_warn(c, 1, "f is nan at every A2: no phi = psi crossing within tau = %.6g, %g linear "
	                     "periods of mode 1 (Eq. 15)", dps_tau_max(&r), DPS_TAU_MAX_PERIODS)) {
		dps_table_free(t);
		return -1;
	}
	return analysis_finish(c, st, &ctl, t, n, out);
}

static int cmd_nnm(dps_call *c, value *out)
{
	dps_rods r;
	dps_tol tol;
	if (analysis_rods(c, &r) || analysis_tol(c, &tol))
		return -1;
	if (analysis_mode(c, 0) || analysis_amplitudes(c, 1, 1, AMPLITUDE_LIMIT))
		return -1;
	const double mode = call_num(c, 0);
	dps_list *l = call_list(c, 1);
	/* a few shots of up to tau_max per point, as measured */
	if (analysis_work(c, (double)l->n * dps_tau_max(&r), 7.0 * (double)l->n))
		return -1;
	size_t n;
	double *A1 = analysis_doubles(c, 1, &n);
	if (!A1)
		return -1;
	double Eend;
	if (analysis_energy_end(c, 2, &r, &Eend)) {
		free(A1);
		return -1;
	}
	dps_control ctl;
	analysis_control(c, &ctl);
	dps_table *t = NULL;
	dps_status st = dps_nnm_to(&r, (int)mode, A1, l->n, Eend, &tol, &ctl, &t);
	free(A1);
	return analysis_finish(c, st, &ctl, t, n, out);
}

/* poincare's parameters, by position. */
enum { PC_E, PC_PSI0, PC_CROSSINGS, PC_WRAP, PC_DPSI0, PC_PHI0, PC_DPHI0, PC_SECTION, PC_DIRECTION };

/* Seed parameter i as n values (one given: the same for every orbit). */
static double *seed_values(dps_call *c, int i, size_t n)
{
	const dps_list *l = call_list(c, i);
	if (l->n != 1 && l->n != n) {
		call_error(c, i, "%s has %zu values; give one, or one per orbit (%zu)", c->b->params[i].name, l->n, n);
		return NULL;
	}
	double *x = malloc(n * sizeof *x);
	if (!x) {
		call_error(c, -1, "out of memory");
		return NULL;
	}
	for (size_t k = 0; k < n; k++)
		x[k] = l->v[l->n == 1 ? 0 : k].num;
	return x;
}

/* The section of `section` and `direction`. */
static int poincare_section(dps_call *c, dps_section *sec)
{
	static const struct { const char *name; int var; } vars[] = {
		{"dphi", DPS_DPHI}, {"dpsi", DPS_DPSI}, {"phi", DPS_PHI}, {"psi", DPS_PSI},
	};
	const char *name = call_str(c, PC_SECTION);
	sec->var = -1;
	for (size_t k = 0; k < sizeof vars / sizeof vars[0]; k++)
		if (strcmp(name, vars[k].name) == 0)
			sec->var = vars[k].var;
	if (sec->var < 0)
		return call_error(c, PC_SECTION, "section must be \"dphi\", \"dpsi\", \"phi\" or \"psi\" (it is \"%s\")",
		                  name);
	const double dir = call_num(c, PC_DIRECTION);
	if (dir != -1 && dir != 0 && dir != 1)
		return call_error(c, PC_DIRECTION, "direction must be -1 (from + to -), 1 (from - to +) or 0 (both) "
		                  "(it is %g)", dir);
	sec->dir = (int)dir;
	return 0;
}

/* From rest (psi0 alone), on dphi = 0 (dpsi0 given) or from states (phi0
 * or dphi0 given): the seeds s of n orbits, with the arrays they point to
 * in v (free them).  E is needed but for states, whose energies it must
 * then match. */
static int poincare_seeds(dps_call *c, const dps_rods *r, const dps_section *sec, dps_seeds *s, double *v[4])
{
	const int states = c->given[PC_PHI0] || c->given[PC_DPHI0];
	const int given[] = {PC_PSI0, PC_DPSI0, PC_PHI0, PC_DPHI0};
	size_t n = 1;
	for (size_t k = 0; k < 4; k++)
		if (c->given[given[k]] && call_list(c, given[k])->n > n)
			n = call_list(c, given[k])->n;
	*s = (dps_seeds){.kind = states ? DPS_SEED_STATE : c->given[PC_DPSI0] ? DPS_SEED_SECTION : DPS_SEED_REST,
	                 .n = n, .E = NAN};
	if (s->kind == DPS_SEED_STATE && !c->given[PC_PHI0])
		return call_error(c, PC_DPHI0, "orbits from states need phi0 too (and psi0; dphi0 and dpsi0 "
		                  "default to 0)");
	if (s->kind != DPS_SEED_STATE && !c->given[PC_E])
		return call_error(c, -1, "E is needed (or phi0= and psi0=: orbits from states, each with its own E)");
	dps_levels lv;
	dps_levels_of(r, &lv);
	if (c->given[PC_E]) {
		s->E = call_num(c, PC_E);
		if (s->E < lv.Emin || s->E > lv.Emax)
			return call_error(c, PC_E, "E = %.10g is outside [Emin, Emax] = [%.10g, %.10g] (Eqs. 9-10)", s->E, lv.Emin,
			                  lv.Emax);
	}
	const int cols[] = {PC_PHI0, PC_PSI0, PC_DPHI0, PC_DPSI0};
	for (size_t k = 0; k < 4; k++)
		if (!(v[k] = seed_values(c, cols[k], n)))
			return -1;
	if (s->kind == DPS_SEED_STATE) {
		double *y0 = malloc(4 * n * sizeof *y0);
		if (!y0)
			return call_error(c, -1, "out of memory");
		for (size_t i = 0; i < n; i++)
			for (size_t k = 0; k < 4; k++)
				y0[4 * i + k] = v[k][i];
		free(v[0]);
		v[0] = y0;   /* freed with the others */
		s->y0 = y0;
		for (size_t i = 0; c->given[PC_E] && i < n; i++) {
			const double Ei = dps_energy(r, y0 + 4 * i);
			if (!(fabs(Ei - s->E) <= 1e-12 * fmax(1, fabs(s->E))))
				return call_error(c, PC_E, "E = %.12g, but orbit %zu starts at E = %.12g (Eqs. 1-2); leave E "
				                  "out to take each state's own", s->E, i + 1, Ei);
		}
		return 0;
	}
	s->psi0 = v[1];
	s->dpsi0 = v[3];
	if (s->kind == DPS_SEED_SECTION) {
		/* a seed that does not start is skipped (the core says so), but not all */
		dps_status st = DPS_ENOPHI0;
		double y[4];
		const int dir = sec->var == DPS_DPHI ? sec->dir : 0;
		for (size_t k = 0; k < n && st != DPS_OK; k++) {
			const dps_status sk = dps_section_seed(r, s->E, s->psi0[k], s->dpsi0[k], dir, y);
			if (sk == DPS_OK || sk == DPS_ENOROOT)
				st = sk;
		}
		if (st == DPS_ENOPHI0)
			return call_error(c, PC_DPSI0, "no phi gives E = %g with dphi = 0 at %s (psi0, dpsi0) (Eqs. 1-2: "
			                  "no phi has the potential energy E - mu lambda^2 dpsi0^2/6 at that psi0)", s->E,
			                  n == 1 ? "this" : "any");
		if (st == DPS_ENOROOT)
			return call_error(c, PC_DIRECTION, "no seed at E = %g on dphi = 0 crosses it in direction %d: "
			                  "try direction=%d or 0", s->E, sec->dir, -sec->dir);
	}
	if (s->kind == DPS_SEED_REST) {
		/* a psi0 without phi0 is skipped (the core says so), but not all */
		size_t k = 0;
		double phi0;
		while (k < n && dps_phi0_from_energy(r, s->E, s->psi0[k], &phi0) != DPS_OK)
			k++;
		if (k == n) {
			if (n == 1)
				return call_error(c, PC_PSI0, "no phi0 gives E = %g at rest with psi0 = %g (Eq. 8)", s->E,
				                  s->psi0[0]);
			return call_error(c, PC_PSI0, "no phi0 gives E = %g at rest with any of the %zu psi0 (Eq. 8)", s->E,
			                  n);
		}
	}
	return 0;
}

static int cmd_poincare(dps_call *c, value *out)
{
	dps_rods r;
	dps_tol tol;
	dps_section sec;
	if (analysis_rods(c, &r) || analysis_tol(c, &tol) || analysis_angles(c, PC_PSI0) || analysis_angles(c, PC_PHI0)
	    || analysis_velocities(c, PC_DPSI0) || analysis_velocities(c, PC_DPHI0) || poincare_section(c, &sec))
		return -1;
	double crossings = call_num(c, PC_CROSSINGS), wrap = call_num(c, PC_WRAP);
	if (crossings < 1 || crossings > 1000000)
		return call_error(c, PC_CROSSINGS, "crossings must be from 1 to 1000000 (it is %g)", crossings);
	if (wrap != 0 && wrap != 1)
		return call_error(c, PC_WRAP, "wrap must be 1 (angles in (-pi, pi]) or 0 (as integrated) (it is %g)",
		                  wrap);
	dps_seeds s;
	double *v[4] = {NULL, NULL, NULL, NULL};
	int rc = -1;
	if (poincare_seeds(c, &r, &sec, &s, v))
		goto done;
	const size_t n = s.n;
	dps_control ctl;
	analysis_control(c, &ctl);
	analysis_sink sink;
	/* streamed points are not kept: their bound is one of time, not memory */
	const int stream = analysis_stream(c, &ctl, &sink);
	const double max_rows = stream ? DPS_TABLE_MAX_STREAMED : MAX_ROWS;
	if ((double)n * crossings > max_rows) {
		call_error(c, PC_CROSSINGS, "%zu orbits x %g crossings is more than the limit %.0f points%s", n, crossings,
		           max_rows, stream ? " (streamed)" : "");
		goto done;
	}
	/* about one linear period of mode 1 per crossing */
	if (analysis_work(c, (double)n * crossings * dps_tau_max(&r) / DPS_TAU_MAX_PERIODS, 8.0 * (double)n * crossings))
		goto done;
	dps_table *t = NULL;
	dps_status st = dps_poincare_seeded(&r, &s, sec, (size_t)crossings, (int)wrap, &tol, &ctl, &t);
	const size_t points = t ? t->nrows + t->streamed : 0;
	if (st == DPS_EINTERRUPTED && points > 0 && !(stream && analysis_stream_broken(c))) {
		/* the whole orbits are worth keeping: p = poincare(...) stopped
		 * by Ctrl-C still gives p, and streamed they are written */
		if (call_warn(c, -1, "interrupted: %s, their %zu points %s", ctl.note, points, stream ? "written" : "kept")) {
			dps_table_free(t);
			goto done;
		}
		c->partial = 1;
		rc = stream ? analysis_partial_streamed(c, t) : analysis_result(c, t, out);
		goto done;
	}
	if (stream)
		rc = analysis_finish_streamed(c, st, &ctl, t, n * (size_t)crossings, out);
	else
		rc = analysis_finish(c, st, &ctl, t, n * (size_t)crossings, out);
done:
	for (size_t k = 0; k < 4; k++)
		free(v[k]);
	return rc;
}

static const dps_param p_energy[] = {
	{.name = "phi0", .type = P_NUMLIST, .help = "angle of the upper rod, rad, |phi0| <= 1000"},
	{.name = "psi0", .type = P_NUMLIST, .help = "angle of the lower rod, rad, |psi0| <= 1000"},
	{.name = "dphi0", .type = P_NUMLIST, .def = "0", .help = "d phi/d tau, |dphi0| <= 1000"},
	{.name = "dpsi0", .type = P_NUMLIST, .def = "0", .help = "d psi/d tau, |dpsi0| <= 1000"},
};
static const dps_param p_emap[] = {
	{.name = "phi0", .type = P_NUMLIST, .help = "angles of the upper rod, rad (a range), |phi0| <= 1000"},
	{.name = "psi0", .type = P_NUMLIST, .help = "angles of the lower rod, rad (a range), |psi0| <= 1000"},
};
static const dps_param p_simulate[] = {
	{.name = "phi0", .type = P_NUM, .help = "angle of the upper rod at tau = 0, rad, |phi0| <= 1000"},
	{.name = "psi0", .type = P_NUM, .help = "angle of the lower rod at tau = 0, rad, |psi0| <= 1000"},
	{.name = "dphi0", .type = P_NUM, .def = "0", .help = "d phi/d tau at tau = 0, |dphi0| <= 1000"},
	{.name = "dpsi0", .type = P_NUM, .def = "0", .help = "d psi/d tau at tau = 0, |dpsi0| <= 1000"},
	{.name = "tend", .type = P_NUM, .help = "last time, non-dimensional (tau = t sqrt(g/l1))"},
	{.name = "dt", .type = P_NUM, .def = "0.01", .help = "time between rows"},
	{.name = "project", .type = P_INT, .def = "1",
	 .help = "1: each step projected back onto the energy E(0); 0: E left free, a check of the integration"},
};
static const dps_param p_fscan[] = {
	{.name = "A1", .type = P_NUM, .help = "phi(0), rad"},
	{.name = "A2", .type = P_NUMLIST, .help = "psi(0) values, rad"},
};
static const dps_param p_nnm[] = {
	{.name = "mode", .type = P_INT, .help = "1: in-phase NNM1, 2: out-of-phase NNM2"},
	{.name = "A1", .type = P_NUMLIST,
	 .help = "phi(0) amplitudes, rad, any order (-A1: the mirror image of A1)"},
	{.name = "Eend", .type = P_NUM, .def = "min(Esep,Es)",
	 .help = "end the family at this energy (by default the lower separatrix, Eqs. 11-12)"},
};
static const dps_param p_poincare[] = {
	{.name = "E", .type = P_NUM, .def = "each state's",
	 .help = "energy, in [Emin, Emax]; needed but for orbits from states"},
	{.name = "psi0", .type = P_NUMLIST,
	 .help = "psi(0) of each orbit, rad, |psi0| <= 1000; alone: at rest, phi0 from Eq. (8)"},
	{.name = "crossings", .type = P_INT, .def = "200", .help = "points per orbit"},
	{.name = "wrap", .type = P_INT, .def = "1",
	 .help = "1: psi and phi in (-pi, pi]; 0: as integrated, continuous in t"},
	{.name = "dpsi0", .type = P_NUMLIST, .def = "0",
	 .help = "dpsi(0), |dpsi0| <= 1000; with psi0 and E: seeds on dphi = 0, phi from the energy"},
	{.name = "phi0", .type = P_NUMLIST, .def = "from E",
	 .help = "phi(0), rad, |phi0| <= 1000: orbits from states (phi0, psi0, dphi0, dpsi0)"},
	{.name = "dphi0", .type = P_NUMLIST, .def = "0", .help = "dphi(0), |dphi0| <= 1000, with phi0"},
	{.name = "section", .type = P_STR, .def = "dphi",
	 .help = "the section: \"dphi\" (the paper's), \"dpsi\", \"phi\" or \"psi\" = 0"},
	{.name = "direction", .type = P_INT, .def = "-1",
	 .help = "-1: crossings from + to - (the paper's), 1: from - to +, 0: both"},
};

const dps_builtin dps_paper_commands[] = {
	{.name = "linear", .is_command = 1, .fn = cmd_linear,
	 .summary = "linear normal modes: frequencies and mode ratios", .columns = "mode omega ratio",
	 .equations = "Eqs. (13)-(16)",
	 .help = "The small-oscillation modes of Eqs. (13)-(14): omega1 < omega2 and ratio = A2/A1 "
	         "(b1 > 0 in-phase, b2 < 0 out-of-phase), for the current mu and lambda.",
	 .example = "linear"},
	{.name = "levels", .is_command = 1, .fn = cmd_levels,
	 .summary = "energy levels of the vertical configurations", .columns = "Emin Esep Es Emax",
	 .equations = "Eqs. (9)-(12)",
	 .help = "Emin (both rods down), Esep (upper down, lower up), Es (upper up, lower down), Emax (both up).",
	 .example = "levels"},
	{.name = "energy", .is_command = 1, DPS_PARAMS(p_energy), .fn = cmd_energy,
	 .summary = "non-dimensional energy of a state", .columns = "E phi0 psi0 dphi0 dpsi0",
	 .equations = "Eqs. (1)-(2), (8)",
	 .help = "E = (T + V)/(m1 g l1).  Lists give one row per element (a number broadcasts).",
	 .example = "energy phi0=0.5 psi0=0.7"},
	{.name = "emap", .is_command = 1, DPS_PARAMS(p_emap), .fn = cmd_emap,
	 .summary = "energy at rest over a grid of (phi0, psi0)", .columns = "phi0 psi0 E",
	 .equations = "Eq. (8), Fig. 2",
	 .help = "One row per grid point, phi0 outer, psi0 inner: the surface of Fig. 2a.",
	 .example = "emap phi0=-3:1:3 psi0=-3:1:3"},
	{.name = "simulate", .is_command = 1, DPS_PARAMS(p_simulate), .fn = cmd_simulate,
	 .summary = "integrate the exact equations of motion", .columns = "t phi psi dphi dpsi E",
	 .equations = "Eqs. (6)-(7)",
	 .help = "Rows at t = 0, dt, 2dt, ..., tend; E is the energy of each row.  The exact flow keeps E "
	         "constant; with project=1 (DOP853, the default integrator) every step is projected back onto "
	         "E(0), so |E - E(0)| stays below 1e-10 |Emin|/2 (Eq. 9; 1e-10 at mu = lambda = 1) over tau = 1e4 "
	         "at every energy (measured: at most 1.1e-11 at mu = lambda = 1, 1.4e-12 |Emin| over rods from "
	         "1e-3 to 1e3), and the orbit is as accurate as without; with project=0, and "
	         "always with DPS_INTEGRATOR=cvode (CVODE cannot project), E drifts by about 1e-13 (CVODE up to "
	         "3e-12) per unit time at mu = lambda = 1, in proportion to |Emin|/2 elsewhere, and shows the "
	         "integration error.  A warning when phi or psi passes 1000 rad, where angles lose digits.",
	 .example = "simulate phi0=0.5 psi0=0.7 tend=2 dt=0.5"},
	{.name = "fscan", .is_command = 1, DPS_PARAMS(p_fscan), .fn = cmd_fscan,
	 .summary = "the shooting function f(A2) for fixed A1", .columns = "A2 f tau", .equations = "Fig. 4",
	 .help = "Start at (A1, A2) at rest; tau is the first time > 0 with phi = psi and f = phi there; "
	         "nan when no such time comes within two linear periods of mode 1 (a warning when that is so "
	         "for every A2).",
	 .example = "fscan A1=0.3 A2=-0.6:0.3:0.6"},
	{.name = "nnm", .is_command = 1, DPS_PARAMS(p_nnm), .fn = cmd_nnm,
	 .summary = "nonlinear normal modes by shooting", .columns = "A1 A2 omega period",
	 .equations = "Sect. 3.2.1, Figs. 5-6",
	 .help = "For each A1, the orbit from rest at (A1, A2) through phi = psi = 0 at its quarter period "
	         "tau (f(A2) = 0 at the quarter period, A2 and tau solved together), on the family of linear "
	         "mode `mode` (Eq. 16) followed continuously from it as nnmcont follows it; omega = 2 pi/period, "
	         "period = 4 tau.  Then E, return_err = max |y(period/2) + y(0)| (the orbit's symmetry puts it at rest "
	         "at -(A1, A2) at half its period, and so back at its start at the period) and dE = "
	         "|E(period/2) - E(0)|.  "
	         "A2 and omega are good to about 1e-11 relative at the default tolerances, for any A1 from "
	         "1e-8 up (up to a few 1e-10 where the condition is ill-conditioned, near lambda = 1e3 or a fold "
	         "in A1: a warning names those rows).  The family ends (a warning says where and why; the rows before the first A1 past "
	         "the end are kept) at its first fold in A1, at Eend (by default the lower separatrix energy, "
	         "min(Esep, Es) of Eqs. 11-12), where phi or psi has most of its "
	         "power above the fundamental (an internal resonance), at a period over 20 linear periods, or "
	         "where it cannot be followed; a warning also names rows good to fewer than 10 digits.",
	 .example = "nnm mode=1 A1=0.1:0.1:0.3"},
	{.name = "poincare", .is_command = 1, DPS_PARAMS(p_poincare), .fn = cmd_poincare,
	 .summary = "Poincare section at fixed energy", .columns = "orbit psi dpsi", .equations = "Sect. 2.2, Fig. 3",
	 .help = "For each psi0, phi0 = acos(...) from Eq. (8) at rest; a point (psi, dpsi) at every "
	         "crossing of dphi = 0 from + to -, t > 0; then the columns t, phi, E and dphi there (E and "
	         "dphi check the integration) and psi0, the psi of the orbit's seed.  With dpsi0 the orbits "
	         "start on dphi = 0 at (psi0, dpsi0) and energy E (phi from E, the root that crosses in the "
	         "section's direction); with phi0 (and dphi0, dpsi0) from those states, each with its own E.  "
	         "section=\"phi\", \"psi\", \"dpsi\" and direction=1 or 0 choose other sections, as XPPAUT's "
	         "POIVAR and POISGN.  psi and phi are in (-pi, pi] unless wrap=0.  A seed that cannot start "
	         "is skipped with a warning (with none, an error); a warning also flags orbits that make fewer "
	         "crossings within 20 linear periods each, orbits that wind past 1000 rad, and orbits that "
	         "start at rest on an equilibrium to rounding (E = Emax, psi0 = pi: the upright rods), whose "
	         "points come from rounding alone.",
	 .example = "poincare E=-1.9 psi0=0.2 crossings=5"},
	{0},
};
