/* frequency_energy.c: frequency-energy data of both NNM families
 * (frequency_energy.h): each family continued and landed on the requested
 * energies, with its stability and the internal resonances p:q it passes,
 * where its frequency and the other family's at the same energy are in the
 * ratio q:p. */
#include <math.h>
#include <stdio.h>

#include "core/control.h"
#include "core/family.h"
#include "core/frequency_energy.h"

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
/* Rows of the two families landed on the same requested E (each to the
 * Newton tolerance) match to this, relative. */
#define FEP_SAME_E 1e-8

/* The frequency of family t's first orbit at energy e (the one before any
 * fold in E: the rows landed on each E come in the order the family meets
 * them), NAN when it has none: the family ended below e. */
static double omega_at(const dps_table *t, double e)
{
	for (size_t i = 0; t && i < t->nrows; i++)
		if (fabs(dps_table_get(t, i, 4) - e) <= FEP_SAME_E * fmax(1.0, fabs(e)))
			return dps_table_get(t, i, 2);
	return NAN;
}

dps_status dps_fep(const dps_rods *r, const double *E, size_t n, const dps_tol *tol,
                   dps_control *ctl, dps_table **out)
{
	*out = NULL;
	if (dps_rods_check(r) != DPS_OK || n == 0)
		return DPS_EPARAM;
	dps_linear lm;
	dps_linear_modes(r, &lm);
	dps_table *t = dps_table_new(FEP_NCOLS, fep_cols), *c[2] = {NULL, NULL};
	if (!t)
		return DPS_ENOMEM;
	dps_status st = DPS_OK;
	dps_fam_result end[2] = {{.worst = 0}, {.worst = 0}};
	for (int mode = 1; mode <= 2 && st == DPS_OK; mode++) {
		const dps_cont_opts o = {.mode = mode, .by = DPS_CONT_E, .at = E, .nat = n,
		                         .Eend = NAN, .ds = 0.02, .maxsteps = 2000};
		st = dps_family_follow(r, &o, 0, tol, ctl, &c[mode - 1], NULL, &end[mode - 1]);
	}
	/* the note: where each family ends (an energy past it has no row) */
	if (ctl) {
		char why[2][100];
		dps_note_clear(ctl);
		dps_note_add(ctl, "mode 1 ends at E = %.6g (%s); mode 2 ends at E = %.6g (%s)", end[0].E,
		             dps_fam_end_string(&end[0], why[0], sizeof why[0]), end[1].E,
		             dps_fam_end_string(&end[1], why[1], sizeof why[1]));
		const int m = end[1].worst > end[0].worst;
		ctl->row_err = end[m].worst;
		ctl->row_err_A1 = end[m].worst_A1;
	}
	for (int mode = 1; mode <= 2 && (st == DPS_OK || st == DPS_EINTERRUPTED); mode++) {
		const dps_table *own = c[mode - 1], *other = c[2 - mode];
		/* rho from the linear frequencies at Emin (Eq. 15), where both start */
		double rho0 = lm.omega[2 - mode] / lm.omega[mode - 1];
		for (size_t i = 0; own && i < own->nrows; i++) {
			const double e = dps_table_get(own, i, 4), om = dps_table_get(own, i, 2);
			const double rho = omega_at(other, e) / om;
			double row[FEP_NCOLS] = {mode, e, om, dps_table_get(own, i, 7), rho, 0, 0,
			                         dps_table_get(own, i, 0), dps_table_get(own, i, 1),
			                         dps_table_get(own, i, 3)};
			if (!isnan(rho0) && !isnan(rho))
				fep_resonance(rho0, rho, &row[5], &row[6]);
			rho0 = rho;
			if (dps_table_add_row(t, row) != 0) {
				st = DPS_ENOMEM;
				break;
			}
		}
	}
	dps_table_free(c[0]);
	dps_table_free(c[1]);
	if (st != DPS_OK && st != DPS_EINTERRUPTED) {
		dps_table_free(t);
		return st;
	}
	*out = t;
	return st;
}
