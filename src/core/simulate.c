/* simulate.c: a trajectory of the exact Eqs. (6)-(7), sampled every dt,
 * with the energy (1)-(2) alongside: held to its start by projection, or,
 * without it, a check of the integration. */
#include <math.h>

#include "core/integrate.h"

static const char *const simulate_cols[] = {"t", "phi", "psi", "dphi", "dpsi", "E"};
#define SIMULATE_NCOLS 6

dps_status dps_simulate(const dps_rods *r, const double y0[4], double tend, double dt, int conserve,
                        const dps_tol *tol, dps_control *ctl, dps_table **out)
{
	*out = NULL;
	dps_control_begin(ctl);
	if (dps_rods_check(r) != DPS_OK || dps_tol_check(tol) != DPS_OK || !isfinite(tend)
	    || !isfinite(dt) || tend < 0 || dt <= 0)
		return DPS_EPARAM;
	for (int i = 0; i < DPS_NSTATE; i++)
		if (!(fabs(y0[i]) <= (i < DPS_DPHI ? DPS_ANGLE_MAX : DPS_VELOCITY_MAX)))
			return DPS_EPARAM;
	/* rows at k dt, then tend itself unless the last k dt is tend to rounding */
	double steps = floor(tend / dt * (1.0 + 1e-12));
	int add_tend = tend - steps * dt > 1e-9 * dt;
	double rows = steps + 1.0 + add_tend;
	const int stream = ctl && ctl->row_sink;
	if (stream ? rows > DPS_TABLE_MAX_STREAMED : rows * SIMULATE_NCOLS > (double)DPS_TABLE_MAX_CELLS)
		return DPS_ENOMEM;
	size_t nrows = (size_t)rows;

	dps_integ *in;
	dps_status st = dps_integ_new_kind(r, tol, dps_integrator_of(ctl), &in);
	if (st != DPS_OK)
		return st;
	dps_table *t = dps_table_new(SIMULATE_NCOLS, simulate_cols);
	if (!t) {
		dps_integ_free(in, ctl);
		return DPS_ENOMEM;
	}
	if (stream) {
		t->sink = ctl->row_sink;
		t->sink_ud = ctl->row_sink_ud;
	}
	dps_integ_conserve_energy(in, conserve);
	st = dps_integ_start(in, y0, DPS_EVENT_NONE);
	int wound = 0;
	for (size_t k = 0; k < nrows && st == DPS_OK; k++) {
		double tk = k + 1 == nrows ? tend : (double)k * dt;
		double row[SIMULATE_NCOLS];
		st = dps_integ_advance(in, tk, tend, row + 1, ctl);
		if (st != DPS_OK)
			break;
		row[0] = tk;
		row[5] = dps_energy(r, row + 1);
		for (int a = DPS_PHI; a <= DPS_PSI && !wound; a++)
			if (fabs(row[1 + a]) > DPS_ANGLE_MAX && ctl) {
				wound = 1;
				dps_note_add(ctl, "%s passes %g rad at t = %.6g (the rods spin): from there the angles "
				             "carry errors of about rtol x |angle|", a == DPS_PHI ? "phi" : "psi",
				             DPS_ANGLE_MAX, tk);
			}
		if (dps_table_add_row(t, row) != 0)
			st = stream ? DPS_EINTERRUPTED : DPS_ENOMEM;
		if (ctl && ctl->progress && (k % 1024 == 0 || k + 1 == nrows))
			ctl->progress(ctl->ud, k + 1, nrows);
	}
	dps_integ_free(in, ctl);
	if (st != DPS_OK && st != DPS_EINTEGRATOR && st != DPS_EINTERRUPTED) {
		dps_table_free(t);
		return st;
	}
	/* on failure the rows computed so far are kept, up to ctl->t_reached */
	*out = t;
	return st;
}
