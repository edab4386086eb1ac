/* cmd_explore.c: `explore E=...`: the live Poincare section on the
 * viewer's screen (explore.h), started from the seeds given (psi0=,
 * dpsi0=: a table explore returned, replayed), its orbits returned as a
 * table of seeds that poincare replays.  It needs a terminal: in a pipe
 * or a script without one, an error. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "lang/cmd_shared.h"
#include "lang/eval.h"
#include "ui/explore.h"
#include "ui/plot_table.h"
#include "ui/show.h"

int cmd_explore(dps_call *c, value *out)
{
	dps_rods r;
	dps_tol tol;
	if (analysis_rods(c, &r) || analysis_tol(c, &tol) || analysis_angles(c, EXPLORE_PSI0)
	    || analysis_velocities(c, EXPLORE_DPSI0))
		return -1;
	dps_levels lv;
	dps_levels_of(&r, &lv);
	const double E = call_num(c, EXPLORE_E), crossings = call_num(c, EXPLORE_CROSSINGS);
	if (E < lv.Emin || E > lv.Emax)
		return call_error(c, EXPLORE_E, "E = %.10g is outside [Emin, Emax] = [%.10g, %.10g] (Eqs. 9-10)", E, lv.Emin, lv.Emax);
	if (crossings < EXPLORE_CROSSINGS_MIN || crossings > EXPLORE_CROSSINGS_MAX || crossings != floor(crossings))
		return call_error(c, EXPLORE_CROSSINGS, "crossings must be a whole number from %d to %d (it is %g)",
		                  EXPLORE_CROSSINGS_MIN, EXPLORE_CROSSINGS_MAX, crossings);
	const dps_list *psi0 = call_list(c, EXPLORE_PSI0), *dpsi0 = call_list(c, EXPLORE_DPSI0);
	const size_t nseeds = c->given[EXPLORE_PSI0] ? psi0->n : 0;
	if (c->given[EXPLORE_DPSI0] && !c->given[EXPLORE_PSI0])
		return call_error(c, EXPLORE_DPSI0, "dpsi0 needs psi0: seeds are (psi0, dpsi0) pairs");
	if (nseeds && dpsi0->n != 1 && dpsi0->n != nseeds)
		return call_error(c, EXPLORE_DPSI0, "dpsi0 has %zu values; give one, or one per psi0 (%zu)", dpsi0->n, nseeds);
	if (nseeds > EXPLORE_MAX_ORBITS)
		return call_error(c, EXPLORE_PSI0, "%zu seeds, more than the %d orbits explore shows", nseeds,
		                  EXPLORE_MAX_ORBITS);
	int ascii;
	if (plot_ascii(c, &ascii))
		return -1;
	if (plot_mode(c->in) != PLOT_TUI)
		return call_error(c, -1, "needs the interactive viewer, and plots are text here (--plot=text or none, "
		                  "or stdin or stdout not a terminal): run it in dps on a terminal, and poincare in "
		                  "scripts");
	explore *x = malloc(sizeof *x);
	if (!x)
		return call_error(c, -1, "out of memory");
	dps_control ctl;
	analysis_control(c, &ctl);
	explore_init(x, &r, &tol, ctl.integrator, E, (size_t)crossings, 80, 24, 0, 0);
	size_t skipped = 0;
	for (size_t i = 0; i < nseeds; i++)
		skipped += explore_seed(x, psi0->v[i].num, dpsi0->v[dpsi0->n == 1 ? 0 : i].num) != 0;
	if (skipped)
		snprintf(x->message, sizeof x->message, "%zu of %zu seeds have no orbit at E = %g", skipped, nseeds, E);
	fflush(stdout);
	dps_view_status st = explore_run(x, &dps_interrupt_flag, ascii);
	dps_table *t = st == DPS_VIEW_OK ? explore_seeds_table(x) : NULL;
	explore_free(x);
	free(x);
	if (st == DPS_VIEW_NOTERM) {
		/* TERM itself is untrusted text for the terminal: only its length said */
		const char *term = getenv("TERM");
		return call_error(c, -1, "needs a terminal that can move its cursor, and this one cannot (TERM %s): "
		                  "set TERM to the terminal's type, or use poincare", !term || !*term ? "unset"
		                  : strcmp(term, "dumb") == 0 ? "is dumb" : "has no cursor addressing");
	}
	if (!t)
		return call_error(c, -1, "out of memory");
	if (dps_interrupt_flag) {
		/* Ctrl-C: the orbits are kept (t = explore(...) still gives t), the statement stops */
		if (call_warn(c, -1, "interrupted: the %zu orbit%s shown %s returned", t->nrows,
		              t->nrows == 1 ? "" : "s", t->nrows == 1 ? "is" : "are")) {
			dps_table_free(t);
			return -1;
		}
		c->partial = 1;
	}
	return analysis_result(c, t, out);
}
