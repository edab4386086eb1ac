/* fep.c: frequency-energy data of both NNM families (beyond.h): each
 * family continued and landed on the requested energies, with its
 * stability and the internal resonances p:q it passes. */
#include <math.h>
#include <stdio.h>

#include "core/beyond.h"

static int gcd(int a, int b)
{
	return b ? gcd(b, a % b) : a;
}

/* The lowest-order p/q (p, q <= 5, coprime) that rho passes from rho0:
 * strictly between them, or equal to rho. */
static void fep_resonance(double rho0, double rho, double *p, double *q)
{
	*p = *q = 0;
	int best = 99;
	for (int b = 1; b <= 5; b++)
		for (int a = 1; a <= 5; a++) {
			const double x = (double)a / b;
			if (gcd(a, b) != 1 || a + b >= best)
				continue;
			if ((rho0 - x) * (rho - x) < 0 || rho == x) {
				*p = a;
				*q = b;
				best = a + b;
			}
		}
}

static const char *const fep_cols[] = {"mode", "E", "omega", "stable", "rho", "p", "q",
                                       "A1", "A2", "period"};
#define FEP_NCOLS 10

dps_status dps_fep(const dps_rods *r, const double *E, size_t n, const dps_tol *tol,
                   dps_control *ctl, dps_table **out)
{
	*out = NULL;
	if (dps_rods_check(r) != DPS_OK || n == 0)
		return DPS_EPARAM;
	dps_linear lm;
	dps_linear_modes(r, &lm);
	dps_table *t = dps_table_new(FEP_NCOLS, fep_cols);
	if (!t)
		return DPS_ENOMEM;
	dps_status st = DPS_OK;
	char first[sizeof ctl->note] = "";
	for (int mode = 1; mode <= 2 && st == DPS_OK; mode++) {
		const dps_cont_opts o = {.mode = mode, .by = DPS_CONT_E, .at = E, .nat = n,
		                         .Eend = NAN, .ds = 0.02, .maxsteps = 2000};
		dps_table *c;
		st = dps_nnm_continue(r, &o, tol, ctl, &c, NULL);
		if (st != DPS_OK && st != DPS_EINTERRUPTED)
			break;
		/* the other family's linear frequency (Eq. 15) */
		const double other = lm.omega[2 - mode];
		double rho0 = other / lm.omega[mode - 1];
		for (size_t i = 0; i < c->nrows; i++) {
			const double om = dps_table_get(c, i, 2), rho = other / om;
			double row[FEP_NCOLS] = {mode, dps_table_get(c, i, 4), om, dps_table_get(c, i, 7), rho,
			                         0, 0, dps_table_get(c, i, 0), dps_table_get(c, i, 1),
			                         dps_table_get(c, i, 3)};
			fep_resonance(rho0, rho, &row[5], &row[6]);
			rho0 = rho;
			if (dps_table_add_row(t, row) != 0) {
				st = DPS_ENOMEM;
				break;
			}
		}
		dps_table_free(c);
		/* each continuation restarts ctl->note: keep both ends */
		if (ctl && mode == 1)
			snprintf(first, sizeof first, "%s", ctl->note);
		else if (ctl) {
			char second[sizeof ctl->note];
			snprintf(second, sizeof second, "%s", ctl->note);
			snprintf(ctl->note, sizeof ctl->note, "%.78s | %.78s", first, second);
		}
	}
	if (st != DPS_OK && st != DPS_EINTERRUPTED) {
		dps_table_free(t);
		return st;
	}
	*out = t;
	return st;
}
