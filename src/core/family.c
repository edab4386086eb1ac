/* family.c: the NNM families (family.h): the quarter-period condition of
 * quarter.h followed from the linear mode of Eq. (16), and
 * dps_nnm_continue on it. */
#include <math.h>

#include "core/control.h"
#include "core/family.h"
#include "core/quarter.h"

dps_status dps_family_follow(const dps_rods *r, const dps_cont_opts *o, int shooting,
                             const dps_tol *tol, dps_control *ctl, dps_table **out,
                             dps_table **fold_out, dps_fam_result *res)
{
	double Eend;
	dps_status st = dps_cont_begin(r, o, shooting, ctl, out, fold_out, &Eend);
	if (st != DPS_OK)
		return st;
	dps_linear lm;
	dps_linear_modes(r, &lm);
	const double b = lm.ratio[o->mode - 1], Tlin = 2.0 * DPS_PI / lm.omega[o->mode - 1];
	dps_quarter q;
	st = dps_quarter_new(&q, r, Tlin, tol, dps_integrator_of(ctl), ctl);
	if (st != DPS_OK)
		return st;
	/* the linear mode (Eq. 16) at amplitude DPS_CONT_START, A1 held fixed,
	 * followed the way A1 and b A1 grow; shooting starts at the first
	 * requested A1 when it is smaller */
	double A1_0 = DPS_CONT_START / sqrt(1 + b * b);
	if (shooting)
		A1_0 = fmin(A1_0, o->at[0]);
	const dps_fam_seed seed = {.x = {A1_0, b * A1_0, 1.0}, .t = {1.0, b, 0.0}, .hold = 0};
	const dps_fam_residual hook = dps_quarter_hook(&q);
	st = dps_cont_follow(r, o, shooting, Tlin, &seed, &hook, tol, ctl, out, fold_out, res);
	if (st == DPS_ESOLVER)
		dps_note_add(ctl, "mode %d: Newton found no orbit at the linear mode's A1 = %.3g (Eq. 16)", o->mode,
		             A1_0);
	dps_quarter_free(&q);
	return st;
}

dps_status dps_nnm_continue(const dps_rods *r, const dps_cont_opts *o, const dps_tol *tol,
                            dps_control *ctl, dps_table **out, dps_table **fold_out)
{
	return dps_family_follow(r, o, 0, tol, ctl, out, fold_out, NULL);
}
