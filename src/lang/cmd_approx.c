/* cmd_approx.c: the approximation commands of Sect. 3.2.2-3.3: lp, hb,
 * their time histories, and their deviation from shooting. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/approx.h"
#include "lang/cmd_shared.h"

#define AMPLITUDE_LIMIT DPS_PI

/* The A1 list of argument i as doubles (checked: nonzero, |A1| < pi). */
static double *amplitudes(dps_call *c, int i, size_t *n)
{
	if (analysis_amplitudes(c, i, 1, AMPLITUDE_LIMIT))
		return NULL;
	return analysis_doubles(c, i, n);
}

static int check_harmonics(dps_call *c, int i)
{
	double h = call_num(c, i);
	if (h < 0 || h > DPS_HB_MAX_HARMONICS)
		return call_error(c, i, "harmonics must be from 0 (the paper's Eqs. 46-50) to %d (it is %g)",
		                  DPS_HB_MAX_HARMONICS, h);
	return 0;
}

/* An approximation's branch: lp (harmonics < 0) or hb. */
static dps_status branch(const dps_rods *r, int mode, const double *A1, size_t n, int harmonics,
                         dps_control *ctl, dps_table **t)
{
	if (harmonics < 0)
		return dps_lp(r, mode, A1, n, ctl, t);
	return dps_hb(r, mode, A1, n, harmonics, ctl, t);
}

static int cmd_lp(dps_call *c, value *out)
{
	dps_rods r;
	size_t n;
	if (analysis_rods(c, &r) || analysis_mode(c, 0))
		return -1;
	double *A1 = amplitudes(c, 1, &n);
	if (!A1)
		return -1;
	if (analysis_work(c, 0, 7.0 * (double)n)) {
		free(A1);
		return -1;
	}
	dps_control ctl;
	analysis_control(c, &ctl);
	dps_table *t = NULL;
	dps_status st = branch(&r, (int)call_num(c, 0), A1, n, -1, &ctl, &t);
	free(A1);
	return analysis_finish(c, st, &ctl, t, n, out);
}

static int cmd_hb(dps_call *c, value *out)
{
	dps_rods r;
	size_t n;
	if (analysis_rods(c, &r) || analysis_mode(c, 0) || check_harmonics(c, 2))
		return -1;
	double *A1 = amplitudes(c, 1, &n);
	if (!A1)
		return -1;
	if (analysis_work(c, (double)n * (call_num(c, 2) + 2) * 4.0, (7.0 + 2 * call_num(c, 2)) * (double)n)) {
		free(A1);
		return -1;
	}
	dps_control ctl;
	analysis_control(c, &ctl);
	dps_table *t = NULL;
	dps_status st = branch(&r, (int)call_num(c, 0), A1, n, (int)call_num(c, 2), &ctl, &t);
	free(A1);
	return analysis_finish(c, st, &ctl, t, n, out);
}

static int check_times(dps_call *c, int itend, int idt)
{
	double tend = call_num(c, itend), dt = call_num(c, idt);
	if (tend <= 0 || tend > 1e7)
		return call_error(c, itend, "tend must be in (0, 1e7] (it is %g)", tend);
	if (dt <= 0)
		return call_error(c, idt, "dt must be > 0 (it is %g)", dt);
	if (tend / dt + 1 > 1e7)
		return call_error(c, idt, "tend/dt gives more than 10000000 rows");
	return 0;
}

static int cmd_lphistory(dps_call *c, value *out)
{
	dps_rods r;
	if (analysis_rods(c, &r) || check_times(c, 2, 3)
	    || analysis_work(c, 0, 5 * (call_num(c, 2) / call_num(c, 3) + 1)))
		return -1;
	for (int i = 0; i < 2; i++)
		if (fabs(call_num(c, i)) >= AMPLITUDE_LIMIT)
			return call_error(c, i, "%s = %g is beyond the limit |%s| < pi", c->b->params[i].name,
			                  call_num(c, i), c->b->params[i].name);
	dps_table *t = NULL;
	dps_status st = dps_lp_history(&r, call_num(c, 0), call_num(c, 1), call_num(c, 2), call_num(c, 3), &t);
	dps_control none = {0};
	return analysis_finish(c, st, &none, t, 0, out);
}

static int cmd_hbhistory(dps_call *c, value *out)
{
	dps_rods r;
	if (analysis_rods(c, &r) || analysis_mode(c, 0) || check_harmonics(c, 2) || check_times(c, 3, 4)
	    || analysis_work(c, (call_num(c, 2) + 2) * 4.0, 3 * (call_num(c, 3) / call_num(c, 4) + 1)))
		return -1;
	double A1 = call_num(c, 1);
	if (A1 == 0 || fabs(A1) >= AMPLITUDE_LIMIT)
		return call_error(c, 1, A1 == 0 ? "A1 must not be 0" : "A1 = %g is beyond the limit |A1| < pi", A1);
	int H = (int)call_num(c, 2);
	dps_control ctl;
	analysis_control(c, &ctl);
	dps_table *branch_t = NULL;
	dps_status st = dps_hb(&r, (int)call_num(c, 0), &A1, 1, H, &ctl, &branch_t);
	if (st != DPS_OK) {
		dps_table_free(branch_t);
		return analysis_status_error(c, 1, st, &ctl);
	}
	/* the coefficients follow A1 A2 omega: H of phi, then H of psi */
	size_t nh = H == 0 ? 2 : (size_t)H;
	double a[DPS_HB_MAX_HARMONICS], cc[DPS_HB_MAX_HARMONICS];
	for (size_t k = 0; k < nh; k++) {
		a[k] = dps_table_get(branch_t, 0, 3 + k);
		cc[k] = dps_table_get(branch_t, 0, 3 + nh + k);
	}
	double omega = dps_table_get(branch_t, 0, 2);
	dps_table_free(branch_t);
	dps_table *t = NULL;
	st = dps_hb_history(nh, a, cc, omega, call_num(c, 3), call_num(c, 4), &t);
	return analysis_finish(c, st, &ctl, t, 0, out);
}

/* compare: the approximation against shooting at the same A1 */
static int cmd_compare(dps_call *c, value *out)
{
	dps_rods r;
	dps_tol tol;
	size_t n;
	if (analysis_rods(c, &r) || analysis_tol(c, &tol) || analysis_mode(c, 1) || check_harmonics(c, 3))
		return -1;
	const char *method = call_str(c, 0);
	int harmonics;
	if (strcmp(method, "lp") == 0) {
		if (c->given[3])
			return call_error(c, 3, "harmonics does not apply to method \"lp\" (only to \"hb\")");
		harmonics = -1;
	} else if (strcmp(method, "hb") == 0)
		harmonics = (int)call_num(c, 3);
	else
		return call_error(c, 0, "method must be \"lp\" or \"hb\" (it is \"%s\")", method);
	double limit = call_num(c, 4);
	if (!(limit > 0))
		return call_error(c, 4, "limit must be > 0 (it is %g)", limit);
	double *A1 = amplitudes(c, 2, &n);
	if (!A1)
		return -1;
	if (analysis_work(c, (double)n * (dps_tau_max(&r) + (call_num(c, 3) + 2) * 4.0), 8.0 * (double)n)) {
		free(A1);
		return -1;
	}
	int mode = (int)call_num(c, 1);
	dps_control ctl;
	analysis_control(c, &ctl);
	dps_table *ta = NULL, *ts = NULL, *dev = NULL;
	/* both branches as far as they go: the table has the rows of the shorter */
	int bad = 0;
	dps_status st = branch(&r, mode, A1, n, harmonics, &ctl, &ta);
	if (st == DPS_EBRANCH && ta && ta->nrows > 0) {
		bad = call_warn(c, -1, "%s: %zu of %zu rows: %s", method, ta->nrows, n, ctl.note);
		st = DPS_OK;
	}
	if (st == DPS_OK && !bad) {
		st = dps_nnm(&r, mode, A1, n, &tol, &ctl, &ts);
		if (st == DPS_OK && ctl.note[0])
			bad = call_warn(c, -1, "shooting: %s", ctl.note);
		if (st == DPS_EBRANCH && ts && ts->nrows > 0) {
			bad = call_warn(c, -1, "shooting: %zu of %zu rows: %s", ts->nrows, n, ctl.note);
			st = DPS_OK;
		}
	}
	free(A1);
	if (bad) {
		dps_table_free(ta);
		dps_table_free(ts);
		return -1;
	}
	double A1_limit = NAN;
	if (st == DPS_OK)
		st = dps_approx_validity(ta, ts, limit, &A1_limit, &dev);
	if (st != DPS_OK) {
		dps_table_free(ta);
		dps_table_free(ts);
		dps_table_free(dev);
		return analysis_status_error(c, -1, st, &ctl);
	}
	/* A1 dA2 domega, then both solutions and the first A1 beyond the limit */
	static const char *const names[] = {"A1", "dA2", "domega", "A2", "omega", "A2_shoot", "omega_shoot", "limit"};
	dps_table *t = dps_table_new(8, names);
	for (size_t i = 0; t && i < dev->nrows; i++) {
		double row[8] = {dps_table_get(dev, i, 0), dps_table_get(dev, i, 1), dps_table_get(dev, i, 2),
		                 dps_table_get(ta, i, 1), dps_table_get(ta, i, 2), dps_table_get(ts, i, 1),
		                 dps_table_get(ts, i, 2), A1_limit};
		if (dps_table_add_row(t, row)) {
			dps_table_free(t);
			t = NULL;
		}
	}
	dps_table_free(ta);
	dps_table_free(ts);
	dps_table_free(dev);
	if (!t)
		return call_error(c, -1, "out of memory");
	return analysis_result(c, t, out);
}

static const dps_param p_lp[] = {
	{.name = "mode", .type = P_INT, .help = "1: NNM1, 2: NNM2"},
	{.name = "A1", .type = P_NUMLIST, .help = "phi(0) amplitudes, rad"},
};
static const dps_param p_hb[] = {
	{.name = "mode", .type = P_INT, .help = "1: NNM1, 2: NNM2"},
	{.name = "A1", .type = P_NUMLIST, .help = "phi(0) amplitudes, rad"},
	{.name = "harmonics", .type = P_INT, .def = "0",
	 .help = "0: the paper's Eqs. (46)-(50); H: odd harmonics 1..2H-1 on Eqs. (6)-(7)"},
};
static const dps_param p_lphistory[] = {
	{.name = "A1", .type = P_NUM, .help = "phi(0), rad"},
	{.name = "A2", .type = P_NUM, .help = "psi(0), rad"},
	{.name = "tend", .type = P_NUM, .help = "last time"},
	{.name = "dt", .type = P_NUM, .def = "0.01", .help = "time between rows"},
};
static const dps_param p_hbhistory[] = {
	{.name = "mode", .type = P_INT, .help = "1: NNM1, 2: NNM2"},
	{.name = "A1", .type = P_NUM, .help = "phi(0), rad"},
	{.name = "harmonics", .type = P_INT, .def = "0", .help = "as for hb"},
	{.name = "tend", .type = P_NUM, .help = "last time"},
	{.name = "dt", .type = P_NUM, .def = "0.01", .help = "time between rows"},
};
static const dps_param p_compare[] = {
	{.name = "method", .type = P_STR, .help = "\"lp\" or \"hb\""},
	{.name = "mode", .type = P_INT, .help = "1: NNM1, 2: NNM2"},
	{.name = "A1", .type = P_NUMLIST, .help = "phi(0) amplitudes, rad"},
	{.name = "harmonics", .type = P_INT, .def = "0", .help = "for hb, as for hb"},
	{.name = "limit", .type = P_NUM, .def = "0.01",
	 .help = "relative deviation that counts as too far (0.01 = 1 %)"},
};

const dps_builtin dps_approx_commands[] = {
	{.name = "lp", .is_command = 1, DPS_PARAMS(p_lp), .fn = cmd_lp,
	 .summary = "NNM by the Lindstedt-Poincare method", .columns = "A1 A2 omega A B Omega1 Omega2",
	 .equations = "Eqs. (21)-(42), Fig. 9",
	 .help = "The cubic truncation (21)-(22) in normal coordinates phi = X + Y, psi = b1 X + b2 Y (Eq. 23); "
	         "Omega1 = Omega10 + Omega11, Omega2 = Omega20 + Omega21 (Eqs. 29, 40-41, derived for any mu, "
	         "lambda); for each A1 = A + B the NNM is where Omega1 = Omega2, as the paper does it.",
	 .example = "lambda = 4/3; lp mode=1 A1=0.3"},
	{.name = "hb", .is_command = 1, DPS_PARAMS(p_hb), .fn = cmd_hb, .summary = "NNM by harmonic balance",
	 .columns = "A1 A2 omega Abar1 Bbar1 Abar2 Bbar2 (harmonics=0) | A1 A2 omega a1 a3 ... c1 c3 ...",
	 .equations = "Eqs. (43)-(50), Figs. 10-12",
	 .help = "harmonics=0: the paper's five unknowns Abar1, Bbar1, Abar2, Bbar2, omega of Eqs. (45)-(50), "
	         "solved with KINSOL; harmonics=H: phi = sum a_k cos((2k-1) omega tau), psi likewise, balanced "
	         "on the exact equations by alternating frequency-time.  Followed along A1 from the linear mode; "
	         "the branch ends (a warning says where, the rows before are kept) where the energy at rest at "
	         "(A1, A2) passes the lower separatrix, min(Esep, Es) of Eqs. 11-12, as nnm's family does, or "
	         "where it cannot be followed.",
	 .example = "lambda = 4/3; hb mode=1 A1=0.3"},
	{.name = "lphistory", .is_command = 1, DPS_PARAMS(p_lphistory), .fn = cmd_lphistory,
	 .summary = "time history of the Lindstedt-Poincare solution", .columns = "t phi psi X Y",
	 .equations = "Eq. (42), Fig. 8",
	 .help = "X = A cos(Omega1 tau), Y = B cos(Omega2 tau) from rest at (A1, A2), mapped back by Eq. (23).",
	 .example = "lambda = 4/3; lphistory A1=0.3 A2=0.45 tend=1 dt=0.5"},
	{.name = "hbhistory", .is_command = 1, DPS_PARAMS(p_hbhistory), .fn = cmd_hbhistory,
	 .summary = "time history of the harmonic-balance NNM", .columns = "t phi psi",
	 .equations = "Eq. (45), Fig. 10",
	 .help = "Solves hb at A1, then evaluates its Fourier series at t = 0, dt, ..., tend.",
	 .example = "lambda = 4/3; hbhistory mode=1 A1=0.3 tend=1 dt=0.5"},
	{.name = "compare", .is_command = 1, DPS_PARAMS(p_compare), .fn = cmd_compare,
	 .summary = "an approximation's deviation from shooting",
	 .columns = "A1 dA2 domega A2 omega A2_shoot omega_shoot limit", .equations = "Figs. 9, 11, 12",
	 .help = "Relative deviations |x - shooting|/|shooting| of A2 and omega at the same A1; limit is the "
	         "first A1 where either exceeds the limit (nan when none).",
	 .example = "lambda = 4/3; compare method=\"hb\" mode=1 A1=0.1:0.1:0.3"},
	{0},
};
