/* cmd_rotate.c: the rotations of one rod past its separatrix energy
 * (core/rotate.h): rotate: argument checks, then the core. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/rotate.h"
#include "lang/cmd_shared.h"

static int cmd_rotate(dps_call *c, value *out)
{
	dps_rods r;
	dps_tol tol;
	if (analysis_rods(c, &r) || analysis_tol(c, &tol))
		return -1;
	const char *sp = call_str(c, 0);
	const int spin = strcmp(sp, "phi") == 0   ? DPS_SPIN_PHI
	                 : strcmp(sp, "psi") == 0  ? DPS_SPIN_PSI
	                 : strcmp(sp, "both") == 0 ? DPS_SPIN_BOTH
	                                           : 0;
	if (!spin)
		return call_error(c, 0, "spin must be \"phi\", \"psi\" or \"both\" (it is \"%s\")", sp);
	const double events = call_num(c, 2);
	if (events != 0 && events != 1)
		return call_error(c, 2, "events must be 0 or 1 (it is %g)", events);
	dps_levels lv;
	dps_levels_of(&r, &lv);
	double q[2], Etop;
	dps_rotate_top(&r, spin, q, &Etop);
	size_t n;
	double *E = analysis_doubles(c, 1, &n);
	if (!E)
		return -1;
	const double Ehigh = dps_rotate_top_energy(&r, spin);
	for (size_t k = 0; k < n; k++)
		if (!(E[k] > Etop && E[k] <= Ehigh)) {
			/* E and the limit it passes in digits that tell them apart
			 * (tester 7: 402.000001 read "E = 402 is outside (2, 402]") */
			const int low = !(E[k] > Etop);
			char v[DPS_NUM_CHARS], lim[DPS_NUM_CHARS], other[DPS_NUM_CHARS];
			dps_num_pair(E[k], low ? Etop : Ehigh, 6, v, lim);
			snprintf(other, sizeof other, "%g", low ? Ehigh : Etop);
			const char *lo = low ? lim : other, *hi = low ? other : lim;
			if (spin == DPS_SPIN_BOTH)
				call_error(c, 1, "E = %s%s is outside (Emax, Emax + %g (Emax - Emin)] = (%s, %s] (Eq. 10)", v,
				           n > 1 ? " (an element)" : "", DPS_ROT_BOTH_SPAN, lo, hi);
			else
				call_error(c, 1, "E = %s%s is outside (%s, Emax] = (%s, %s] (Eqs. %s, 10)", v,
				           n > 1 ? " (an element)" : "", spin == DPS_SPIN_PSI ? "Esep" : "Es", lo, hi,
				           spin == DPS_SPIN_PSI ? "11" : "12");
			free(E);
			return -1;
		}
	/* two ways of the follower, each step a Newton solve over half a
	 * period and the monodromy over one (periods up to 20 linear ones) */
	if (analysis_work(c, 2.0 * 10.0 * 2000.0 * dps_tau_max(&r), 11.0 * 2.0 * (double)n + 8.0 * 20.0)) {
		free(E);
		return -1;
	}
	dps_control ctl;
	analysis_control(c, &ctl);
	dps_table *t = NULL, *ev = NULL;
	dps_fam_result end[2] = {{.worst = 0}, {.worst = 0}};
	dps_status st = dps_rotate(&r, spin, E, n, &tol, &ctl, &t, &ev, end);
	int bad = 0, warned = 0;
	if (st == DPS_OK) {
		/* the energies below the family's lowest orbit (its fold) or above
		 * its highest: no row there */
		double lo = INFINITY, hi = -INFINITY;
		for (size_t i = 0; i < t->nrows; i++) {
			lo = fmin(lo, dps_table_get(t, i, DPS_ROT_E));
			hi = fmax(hi, dps_table_get(t, i, DPS_ROT_E));
		}
		size_t below = 0, above = 0;
		for (size_t k = 0; k < n; k++) {
			const double tk = 1e-8 * fmax(1, fabs(E[k]));
			below += E[k] < lo - tk;
			above += E[k] > hi + tk;
		}
		double Efold = NAN;
		for (size_t i = 0; i < ev->nrows; i++)
			if (dps_table_get(ev, i, DPS_CONT_EV_KIND) == DPS_CONT_EV_FOLD_E
			    && !(dps_table_get(ev, i, DPS_CONT_EV_E) >= Efold))
				Efold = dps_table_get(ev, i, DPS_CONT_EV_E);
		warned = below || above;
		if (below && !isnan(Efold))
			bad = call_warn(c, 1, "%zu of %zu energies are below the family's fold in E at E = %.10g, "
			                      "above %s %g: no such rotation there", below, n, Efold,
			                spin == DPS_SPIN_BOTH ? "Emax" : "the separatrix energy", Etop);
		else if (below || above)
			bad = call_warn(c, 1, "%zu of %zu energies have no row: %s", below + above, n, ctl.note);
		/* a landing that Newton did not finish: an orbit there may be
		 * missing (z's floor is analysis_finish's to warn of) */
		const size_t missed = end[0].missed + end[1].missed;
		if (!bad && missed)
			bad = call_warn(c, 1, "%zu landing%s on E failed (Newton did not converge): an orbit there may be "
			                      "missing", missed, missed == 1 ? "" : "s");
	}
	free(E);
	if (bad) {
		dps_table_free(t);
		dps_table_free(ev);
		return -1;
	}
	if (st == DPS_OK)
		ctl.note[0] = '\0';   /* where the two ways end: judged above */
	if (events) {
		dps_table_free(t);
		t = ev;
	} else
		dps_table_free(ev);
	if (warned && t->nrows == 0)
		return analysis_result(c, t, out);   /* already said, and better than "no rows" */
	return analysis_finish(c, st, &ctl, t, 0, out);
}

static const dps_param p_rotate[] = {
	{.name = "spin", .type = P_STR, .help = "\"psi\": the lower rod turns over the top, \"phi\": the upper, \"both\": both"},
	{.name = "E", .type = P_NUMLIST,
	 .help = "energies in (Esep, Emax] for psi, (Es, Emax] for phi (Eqs. 10-12), (Emax, Emax + 100 (Emax - Emin)] for both"},
	{.name = "events", .type = P_INT, .def = "0",
	 .help = "1: the events of the family instead (nnmfolds' columns: folds, stability changes, ends)"},
};

const dps_builtin dps_rotate_commands[] = {
	{.name = "rotate", .is_command = 1, DPS_PARAMS(p_rotate), .fn = cmd_rotate,
	 .summary = "periodic orbits past the separatrix energy where a rod spins",
	 .columns = "spin E omega period w1 w2 fold stable z return_err dE",
	 .equations = "Eqs. (6)-(7), (10)-(12)",
	 .help = "The family of periodic orbits where rod `spin` turns once per period (psi: the lower rod, spin "
	         "2; phi: the upper, spin 1; both: both rods, spin 3, above Emax) while the other swings, "
	         "symmetric under S combined with time reversal, (phi, psi, t) -> (-phi, -psi, -t): through the "
	         "upright point, (0, pi) for psi (the saddle of Esep, Eq. 11) or (pi, 0) for phi (Es, Eq. 12), or "
	         "(pi, pi) for both (Emax, Eq. 10), at t = 0 with velocities (w1, w2) = (dphi, dpsi), and through "
	         "the hanging point half a turn on at T/2, so back at the start one turn on at T.  The unknowns "
	         "(w1, w2, T) with those two conditions at T/2, seeded at E = (Etop + Emax)/2 from the spinning "
	         "rod alone (for both: at E = Emax + (Emax - Emin) from the rods turning as one rigid rod, "
	         "followed up to the highest E asked for), are followed as by `nnmcont` both ways in E and landed "
	         "on each E: rows in order along the family, the way down from its far end back to the seed, then "
	         "the way up; fold the number of folds in E passed.  An orbit that the family reaches only past a "
	         "fold above the highest E asked is not looked for: for both at mu = 1e-3, lambda = 1e3, E = 2.002 "
	         "has one row alone and two with 201.2 asked too.  omega = 2 pi/period is the spinning rod's "
	         "mean rate; stable, z as in `floquet`; return_err = max |y(T) - y(0) - 2 pi e| over the four "
	         "states (the whole period integrated), dE = |E(T) - E(0)|.  Such a family does not reach its "
	         "separatrix energy: it folds in E above it (measured: psi at E = -0.91525 for mu = lambda = 1, "
	         "Esep = -1; -0.63492 for lambda = 4/3, Esep = -0.83333; phi at 1.05353 and 0.87109, Es = 1 and "
	         "0.83333), because a rotation through the upright point at an energy just above the saddle's "
	         "leaves along the saddle's unstable manifold, and that falls through the hanging point only on "
	         "special rods; the fold comes nearer the separatrix as the other rod feels less of the spinning "
	         "one (E - Esep = 6.1e-5 at mu = 0.001, 1.1e-5 at lambda = 0.1).  Near the fold, where the orbit "
	         "passes the upright point slowly, its period follows the saddle's log law T = -(1/lambda_u) ln h "
	         "+ C, h the energy of the saddle mode in (w1, w2) and lambda_u the unstable eigenvalue of the "
	         "upright equilibrium (fitted to 1e-4 at lambda = 0.1).  Past the fold the family climbs back in E "
	         "as slower orbits, unstable (but for phi of equal rods just above its fold: stable at E = 1.0536, "
	         "3e-4 above it, unstable from 1.06; on the paper's rods up to Emax, the other rod swinging ever "
	         "wider).  "
	         "The NNM families themselves do not end at the separatrix: they pass it as brake orbits (nnmcont "
	         "with Eend up to Emax), and an orbit at rest twice a period swings back and never turns over.  "
	         "Both rods spin only above Emax, through the upright (pi, pi): that family folds in E above Emax "
	         "too (E = 2.7822219 for equal rods, Emax = 2; 3.4831992 for lambda = 4/3, Emax = 2.1666667), "
	         "and its stability changes with E on both sides (equal rods: the side of the rigid rotation, w1 "
	         "near w2, unstable at E = 2.79, 2.85 and 4.4, stable at 3, 3.5, 10 and 50; the side past the fold "
	         "stable up to 3.5, unstable at 4.4, 10 and 50; lambda = 4/3: the rigid side stable from 3.49 to "
	         "10, the other unstable there but at 3.6); far past the fold the lower rod passes the top "
	         "backwards (w2 < 0 from E = 3.5 for equal rods, from 5 for lambda = 4/3; on the five rod pairs "
	         "tried).  E is at most Emax + 100 "
	         "(Emax - Emin), past which gravity is a percent of the energy and the rods turn freely.  A warning "
	         "names the energies below the fold (no rows there), another energies where Newton did not "
	         "converge landing on them (an orbit there may be missing), and another rows whose z is good to "
	         "fewer than 9 digits (relative to max(1, |z|)): where the characteristic polynomial of the "
	         "monodromy misses its trivial root 2 by that, |z_trivial - 2| |z_2 - 2| / max(1, |z|)^2 (z_2 its "
	         "other root; |z_trivial - 2| / |z| for a large z, without the square root of the error that "
	         "|z_trivial - 2| has near z = 2), a floor on z's error, which can be 100 times more (strongly "
	         "unstable orbits: z = -4202.98 at lambda = 3 off by 3.2e-7 of itself, the floor 3.9e-9; as "
	         "floquet's trivial_err).  events = 1 gives "
	         "the events of both ways "
	         "instead, with nnmfolds' columns (A1, A2 being w1, w2).",
	 .example = "rotate spin=\"psi\" E=-0.5:0.5:1.5"},
	{0},
};
