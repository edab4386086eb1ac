/* cmd_branch.c: the commands on the bifurcations of the NNM families
 * (core/branch.h): bif: argument checks, then the core. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "core/branch.h"
#include "core/family.h"
#include "lang/cmd_shared.h"

/* The column E of a family's table (nnmcont's columns). */
#define FAMILY_E 4

static int cmd_bif(dps_call *c, value *out)
{
	dps_rods r;
	dps_tol tol;
	if (analysis_rods(c, &r) || analysis_tol(c, &tol) || analysis_mode(c, 0))
		return -1;
	dps_cont_opts o = {.mode = (int)call_num(c, 0), .by = DPS_CONT_STEPS};
	const double qmax = call_num(c, 1);
	if (!(qmax >= 2 && qmax <= DPS_CONT_QMAX))
		return call_error(c, 1, "qmax must be from 2 to %d (it is %g)", DPS_CONT_QMAX, qmax);
	o.qmax = (int)qmax;
	if (analysis_energy_end(c, 2, &r, &o.Eend) || analysis_cont_steps(c, 3, &o.ds, &o.maxsteps))
		return -1;
	/* each step: nnmcont's, with the monodromy to T/2 too; each event a
	 * few tens of corrections */
	if (analysis_work(c, 12.0 * (double)o.maxsteps * dps_tau_max(&r), 10.0 * (double)o.maxsteps))
		return -1;
	dps_control ctl;
	analysis_control(c, &ctl);
	dps_table *t = NULL;
	dps_status st = dps_bif(&r, &o, &tol, &ctl, &t);
	/* the points known to fewer digits than printed */
	for (size_t i = 0; st == DPS_OK && i < t->nrows; i++)
		if (dps_table_get(t, i, DPS_BIF_ERR) > DPS_CONT_EVENT_ERR
		    && call_warn(c, -1, "the bifurcation point at E = %.6g is located to ~%.0e only (err)",
		                 dps_table_get(t, i, DPS_BIF_E), dps_table_get(t, i, DPS_BIF_ERR))) {
			dps_table_free(t);
			return -1;
		}
	if (st == DPS_OK)
		ctl.note[0] = '\0';   /* the end of the family is nnmcont's to warn of */
	if (st == DPS_OK && t->nrows == 0)
		return analysis_result(c, t, out);   /* a family without such points: a result */
	return analysis_finish(c, st, &ctl, t, 0, out);
}

/* Whether family 2's rows `t` at point k are family 1's orbits again
 * (dps_branch_listed): family 1 landed by Newton on the energies of up
 * to 8 rows spread along t's far rows (dps_branch_far), each of
 * those rows found there (their keys only).  Only for brake orbits
 * (family 1's kind); the check costs a second branch. */
static dps_status family_two_twin(const dps_rods *r, const dps_cont_opts *o, const dps_table *b, size_t k,
                                  const dps_table *t, const dps_tol *tol, dps_control *ctl, int *twin)
{
	enum { SAMPLES = 8 };
	*twin = 0;
	const size_t n = t->nrows;
	if (n == 0 || dps_table_get(t, 0, DPS_BRANCH_V1) != 0 || dps_table_get(t, 0, DPS_BRANCH_V2) != 0)
		return DPS_OK;
	double *points = malloc(2 * b->nrows * sizeof *points);
	if (!points)
		return DPS_ENOMEM;
	const size_t np = dps_bif_points_like(b, k, points);
	size_t nfar = 0;
	for (size_t j = 0; j < n; j++)
		nfar += (size_t)dps_branch_far(points, np, dps_table_get(t, j, DPS_FAM_A1), dps_table_get(t, j, DPS_FAM_A2));
	if (nfar == 0) {
		free(points);
		return DPS_OK;
	}
	size_t idx[SAMPLES];
	double E[SAMPLES];
	int ns = 0;
	/* the i-th sample: far row number i (nfar - 1) / (SAMPLES - 1) */
	for (size_t j = 0, f = 0; j < n && ns < SAMPLES; j++) {
		if (!dps_branch_far(points, np, dps_table_get(t, j, DPS_FAM_A1), dps_table_get(t, j, DPS_FAM_A2)))
			continue;
		const size_t want = nfar <= SAMPLES ? (size_t)ns : (size_t)ns * (nfar - 1) / (SAMPLES - 1);
		if (f++ == want) {
			idx[ns] = j;
			E[ns++] = dps_table_get(t, j, FAMILY_E);
		}
	}
	/* ascending, as the family meets them on its way up from the point */
	for (int i = 1; i < ns; i++)
		for (int j = i; j > 0 && E[j - 1] > E[j]; j--) {
			const double e = E[j];
			E[j] = E[j - 1], E[j - 1] = e;
		}
	dps_cont_opts oe = *o;
	oe.by = DPS_CONT_E, oe.at = E, oe.nat = (size_t)ns, oe.Eend = NAN;
	char note[sizeof ctl->note];
	snprintf(note, sizeof note, "%s", ctl->note);   /* family 2's end, which the warning gives */
	const double row_err = ctl->row_err, row_err_A1 = ctl->row_err_A1, z_err = ctl->z_err;
	dps_table *first = NULL;
	dps_status st = dps_branch(r, &oe, b, k, 1, tol, ctl, &first);
	/* each orbit's two ends, family 1's and family 2's (branch.h) */
	double *k1 = st == DPS_OK ? malloc((first->nrows + 1) * 2 * DPS_ORBIT_KEY * sizeof *k1) : NULL;
	double *k2 = st == DPS_OK ? malloc(SAMPLES * 2 * DPS_ORBIT_KEY * sizeof *k2) : NULL;
	if (st == DPS_OK && (!k1 || !k2))
		st = DPS_ENOMEM;
	if (st == DPS_OK)
		st = dps_branch_keys(r, tol, ctl, first, NULL, first->nrows, k1);
	if (st == DPS_OK)
		st = dps_branch_keys(r, tol, ctl, t, idx, (size_t)ns, k2);
	snprintf(ctl->note, sizeof ctl->note, "%s", note);
	ctl->row_err = row_err, ctl->row_err_A1 = row_err_A1, ctl->z_err = z_err;
	if (st == DPS_OK) {
		*twin = 1;
		for (int i = 0; i < ns && *twin; i++)
			*twin = dps_branch_listed(k1, first->nrows, k2 + 2 * DPS_ORBIT_KEY * i, 0);
	}
	free(k1);
	free(k2);
	dps_table_free(first);
	free(points);
	/* family 1 not starting says nothing about family 2's rows */
	return st == DPS_EBRANCH || st == DPS_ESOLVER ? DPS_OK : st;
}

static int cmd_branch(dps_call *c, value *out)
{
	dps_rods r;
	dps_tol tol;
	if (analysis_rods(c, &r) || analysis_tol(c, &tol) || analysis_mode(c, 0))
		return -1;
	dps_cont_opts o = {.mode = (int)call_num(c, 0), .by = DPS_CONT_STEPS};
	const double qmax = call_num(c, 2), point = call_num(c, 1);
	if (!(qmax >= 2 && qmax <= DPS_CONT_QMAX))
		return call_error(c, 2, "qmax must be from 2 to %d (it is %g)", DPS_CONT_QMAX, qmax);
	o.qmax = (int)qmax;
	if (!(point >= 1))
		return call_error(c, 1, "point must be a row of bif's table, from 1 (it is %g)", point);
	if (analysis_energy_end(c, 3, &r, &o.Eend) || analysis_cont_steps(c, 4, &o.ds, &o.maxsteps))
		return -1;
	const double family = call_num(c, 6);
	if (family != 1 && family != 2)
		return call_error(c, 6, "family must be 1 or 2 (it is %g)", family);
	/* bif's family, then the branch: each step a Newton solve over a
	 * period of up to 20 linear ones and its monodromy */
	if (analysis_work(c, 60.0 * (double)o.maxsteps * dps_tau_max(&r), 25.0 * (double)o.maxsteps))
		return -1;
	dps_control ctl;
	analysis_control(c, &ctl);
	dps_table *b = NULL, *t = NULL;
	/* bif's own defaults for the family: ds, maxsteps and Eend are the branch's */
	const dps_cont_opts ob = {.mode = o.mode, .by = DPS_CONT_STEPS, .Eend = NAN, .ds = 0.02,
	                          .maxsteps = 2000, .qmax = o.qmax};
	dps_status st = dps_bif(&r, &ob, &tol, &ctl, &b);
	if (st != DPS_OK) {
		dps_table_free(b);
		return analysis_status_error(c, -1, st, &ctl);
	}
	const size_t k = (size_t)point - 1;
	if (k >= b->nrows) {
		const size_t n = b->nrows;
		dps_table_free(b);
		return call_error(c, 1, "point = %g, but bif mode=%d qmax=%d has %zu rows", point, o.mode, o.qmax, n);
	}
	const double type = dps_table_get(b, k, DPS_BIF_TYPE);
	if (type == DPS_BIF_FOLD) {
		dps_table_free(b);
		return call_error(c, 1, "point %g of bif is a fold in E (type 1): the family itself turns back there "
		                        "(nnmcont follows it)", point);
	}
	const double Ep = dps_table_get(b, k, DPS_BIF_E);
	if (!isnan(o.Eend) && !(o.Eend > Ep)) {   /* rows from E up to Eend: none (tester 4 saw two above it) */
		dps_table_free(b);
		return call_error(c, 3, "Eend = %.10g is not above point %g's energy E = %.10g, where the branch starts",
		                  o.Eend, point, Ep);
	}
	if (family == 2 && type != DPS_BIF_DOUBLING && type != DPS_BIF_RESONANCE) {
		dps_table_free(b);
		return call_error(c, 6, "point %g of bif is of type %g (+1): one branch splits off there, family=2 "
		                        "is for types 4 (-1) and 5 (p:q)", point, type);
	}
	st = dps_branch(&r, &o, b, k, (int)family, &tol, &ctl, &t);
	int twin = 0;
	if (st == DPS_OK && family == 2)
		st = family_two_twin(&r, &o, b, k, t, &tol, &ctl, &twin);
	dps_table_free(b);
	if (twin && call_warn(c, 6, "family 2 at point %g is family 1 again: each of its orbits is one of family=1's "
	                            "from its other rest point, -(A1, A2), with the same period (the same loop "
	                            "traversed the other way)", point)) {
		dps_table_free(t);
		return -1;
	}
	if (st == DPS_EBRANCH)
		return call_error(c, 1, "the critical Floquet vector at point %g is neither at rest nor a velocity "
		                        "through phi = psi = 0, nor (type 3) a half-turn orbit's direction: its "
		                        "branch is not followed", point);
	if (st == DPS_ESOLVER)
		return call_error(c, 1, "Newton found no orbit of the branch off point %g", point);
	/* the end is warned of (ctl.note) only when it comes before Eend */
	dps_levels lv;
	dps_levels_of(&r, &lv);
	const double Eend = isnan(o.Eend) ? dps_levels_saddle(&lv) : o.Eend;
	if (st == DPS_OK && t->nrows > 0
	    && dps_table_get(t, t->nrows - 1, FAMILY_E) >= Eend - 1e-9 * fmax(1, fabs(Eend)))
		ctl.note[0] = '\0';
	return analysis_finish(c, st, &ctl, t, 0, out);
}

static const dps_param p_bif[] = {
	{.name = "mode", .type = P_INT, .help = "1: in-phase family, 2: out-of-phase family"},
	{.name = "qmax", .type = P_INT, .def = "5",
	 .help = "the resonances p:q up to this q (2 to 12; 2: only +1 and -1)"},
	{.name = "Eend", .type = P_NUM, .def = "min(Esep,Es)",
	 .help = "stop at this energy (by default the lower separatrix, Eqs. 11-12)"},
	{.name = "ds", .type = P_NUM, .def = "0.02", .help = "first arclength step, at most 0.1"},
	{.name = "maxsteps", .type = P_INT, .def = "2000", .help = "bound on the continuation steps"},
};

static const dps_param p_branch[] = {
	{.name = "mode", .type = P_INT, .help = "1: in-phase family, 2: out-of-phase family"},
	{.name = "point", .type = P_INT,
	 .help = "the row of bif's table (same mode and qmax, its defaults otherwise) to start at"},
	{.name = "qmax", .type = P_INT, .def = "5", .help = "as for bif"},
	{.name = "Eend", .type = P_NUM, .def = "min(Esep,Es)",
	 .help = "stop at this energy (by default the lower separatrix, Eqs. 11-12)"},
	{.name = "ds", .type = P_NUM, .def = "0.02", .help = "first arclength step, at most 0.1"},
	{.name = "maxsteps", .type = P_INT, .def = "2000", .help = "bound on the continuation steps"},
	{.name = "family", .type = P_INT, .def = "1",
	 .help = "at -1 and p:q: 1 the brake family, 2 the second family that splits off there"},
};

const dps_builtin dps_branch_commands[] = {
	{.name = "bif", .is_command = 1, DPS_PARAMS(p_bif), .fn = cmd_bif,
	 .summary = "bifurcation points of an NNM family from its Floquet multipliers",
	 .columns = "A1 A2 E omega type p q re im err", .equations = "Eqs. (6)-(8), (11)",
	 .help = "Family `mode` continued as by `nnmcont`, and the points where its non-trivial Floquet pair "
	         "exp(+-i theta) (see `floquet`) is at +1, at -1, or at exp(+-2 pi i p/q) with 0 < p/q < 1/2 in "
	         "lowest terms and 3 <= q <= qmax, in the order the family meets them.  Each is the root of a "
	         "function of the arclength that changes sign there, found by regula falsi with every trial "
	         "corrected onto the family: z - 2 cos(2 pi p/q) with z = tr M - 2 = 2 cos theta (M the monodromy "
	         "matrix) for +1 and p:q; for -1 the z of the half map S P (P the fundamental matrix over half a "
	         "period, S: (phi, psi) -> -(phi, psi)), since an NNM orbit has M = (S P)^2 and its pair passes "
	         "-1 on the unit circle, where z only touches -2.  type: 1 a fold in E (+1), 2 a symmetry-breaking "
	         "pitchfork (+1, S P at -1: orbits of period T without the symmetry S split off), 3 +1 with S P "
	         "at +1 and no fold, 4 period doubling (-1: orbits of period 2T), 5 a p:q resonance (a tongue of "
	         "orbits of period q T).  (re, im) = exp(2 pi i p/q) the multiplier (p, q = 0, 1 at +1 and 1, 2 "
	         "at -1).  err is how far along the family (arclength in A1, A2, T/T_lin) the point may be, as "
	         "for `nnmfolds`; a warning names a point with err over 1e-9.",
	 .example = "bif mode=2 qmax=4"},
	{.name = "branch", .is_command = 1, DPS_PARAMS(p_branch), .fn = cmd_branch,
	 .summary = "a branch of periodic orbits that splits off an NNM family at a bifurcation point",
	 .columns = "A1 A2 omega period E s fold stable re1 im1 re2 im2 z return_err dE apart V1 V2",
	 .equations = "Eqs. (6)-(8), (11)",
	 .help = "At row `point` of `bif`'s table (same mode and qmax, bif's defaults otherwise) the orbits of "
	         "period m T (m = 2 at -1, q at p:q, 1 at +1) that split off the family.  Eqs. (6)-(7) are "
	         "reversible twice: under R (t -> -t), whose fixed points are the states at rest, and under S R "
	         "((phi, psi, t) -> -(phi, psi, -t)), whose fixed points are the passages through phi = psi = 0; "
	         "an orbit that meets the fixed set of one of them twice, at 0 and half its period, retraces "
	         "itself and closes.  The NNMs keep both (at rest at 0 and T/2, through phi = psi = 0 at T/4); "
	         "a branch keeps one.  At -1 and p:q (types 4, 5) two families split off: family=1 the brake "
	         "orbits, from rest at (A1, A2) and at rest again at half their period; family=2 the second "
	         "family, chosen from the critical Floquet vectors: the orbits through phi = psi = 0 with "
	         "velocities (V1, V2) and through it again at half their period, which never come to rest, "
	         "where family 1 never passes phi = psi = 0 with a velocity only; else (family 1 keeps both "
	         "reversals, as at the second 2:5 point of NNM2 of equal rods) the brake orbits on the other "
	         "side of the point, which keep both too; where family 1 itself passes through the point, "
	         "those are family 1 traversed the other way (NNM1's 2:5 of equal rods: the same orbits from "
	         "their other rest point, -(A1, A2), with the same periods), and a warning says so: family 1 "
	         "landed on the energies of up to 8 of family 2's rows more than 0.12 from the points of its "
	         "type and p:q and their mirror images holds each, with the same period, from its start or "
	         "from its other end half a period on, to 1e-7.  At +1 (types 2, 3) one branch: brake orbits where "
	         "the critical vector is at rest (as at the pitchfork of NNM1 of mu = 0.3, lambda = 1, whose "
	         "branch comes back to the point's mirror image), orbits through phi = psi = 0 where it is a "
	         "velocity there, and at type 3 where it is neither (the last points of NNM2 on the paper's rods) "
	         "the half-turn orbits, which keep only the symmetry S, y(T/2) = S y(0) = -y(0), and neither "
	         "reversal: from (A1, A2, 0, V2) (a turning point of phi) to -(A1, A2, 0, V2) at half their period, "
	         "never at rest and never through phi = psi = 0, followed on four unknowns (A1, A2, V2, period) "
	         "from the critical direction there, a velocity dpsi at rest (the conditions at half the period: "
	         "psi = -A2, dphi = 0, dpsi = -V2; phi = -A1 then follows from the energy); an error where neither "
	         "exists.  Type 1 is a fold in E of the family itself (nnmcont follows it).  Predicted from "
	         "the critical Floquet vector, the direction at rest (or the velocity at phi = psi = 0, a "
	         "quarter period on) that M^m leaves fixed (M the monodromy matrix), 0.03 (0.003 at +1 but for "
	         "the half-turn orbits) from the point and "
	         "off the family repeated m times; then continued as by `nnmcont` on that condition (same "
	         "columns; A1 A2 V1 V2 the orbit's start, (A1, A2, 0, 0), (0, 0, V1, V2) or (A1, A2, 0, V2); "
	         "period its own, "
	         "omega = 2 pi/period; from phi = psi = 0, fold and the notes count folds in V1, V2), and apart "
	         "= max |y(period/m) - y(0)| / max |y(0)|, 0 on the family repeated m times (at +1: the other "
	         "reversal's condition a quarter period on, |(phi, psi)| from rest and from (A1, A2, 0, V2), "
	         "|(dphi, dpsi)| from phi = psi = 0, over the same, 0 on the family).  The branch ends as a family "
	         "does: at Eend, at a "
	         "period over 20 linear periods of the mode, at an amplitude near pi (from rest), when the step "
	         "gets below 1e-7 (a fold it cannot pass), or at maxsteps; or back at the family it splits off: "
	         "within 0.06 in (A1, A2) (or (V1, V2)) of a point of bif's table of the same type and p:q, or "
	         "of its mirror image (the same orbit half a period on), after going 0.24 away from it, at about m "
	         "times that point's period; a warning says which, unless it reached Eend.  A row with apart "
	         "under 1e-8 is the family itself (a last step that passed a point and landed on the family "
	         "repeated): it is left out, and the warning counts it.  Rows good to fewer than 10 digits, or "
	         "whose z is good to fewer than 9, are warned of as by nnmcont.  An error at a fold "
	         "(type 1), for family=2 at +1, for an Eend not above the point's energy, or when Newton finds "
	         "no orbit off the point.",
	 .example = "branch mode=2 point=2 Eend=-1.7"},
	{0},
};
