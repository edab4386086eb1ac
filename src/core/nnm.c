/* nnm.c: nonlinear normal modes (Sec. 3.2.1, Figs. 4-5): for each A1 the
 * orbit from rest at (A1, A2) that passes phi = psi = 0 at its quarter
 * period, on the family of the linear mode (Eq. 16) followed continuously
 * from it with the rules of shooting (family.h): landed on each |A1| in
 * increasing order, ending at the first fold in A1. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/family.h"
#include "core/integrate.h"

/* Continuation steps allowed besides one per requested A1: a whole family
 * takes 2 to 44 (measured over the rods of tests/unit/family_test). */
#define NNM_STEPS 2000
/* The first continuation step (as nnmcont's default). */
#define NNM_DS 0.02

static const char *const nnm_cols[] = {"A1", "A2", "omega", "period", "E", "return_err", "dE"};
#define NNM_NCOLS 7

static int cmp_double(const void *a, const void *b)
{
	const double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

/* The index of v in the sorted at[0..n), or n. */
static size_t find(const double *at, size_t n, double v)
{
	size_t lo = 0, hi = n;
	while (lo < hi) {
		size_t m = lo + (hi - lo) / 2;
		if (at[m] < v)
			lo = m + 1;
		else
			hi = m;
	}
	return lo < n && at[lo] == v ? lo : n;
}

/* ctl->note for an end before the requested A1 = missing. */
static void nnm_note(dps_control *ctl, int mode, const dps_fam_result *e, double missing,
                     const dps_levels *lv, double Eend)
{
	char why[80], at[DPS_NUM_CHARS], end[DPS_NUM_CHARS];
	dps_note_clear(ctl);
	/* the end to 8 digits at least (it is computed), more when the A1
	 * asked is that close to it */
	dps_num_pair(missing, e->x[0], 8, at, end);
	if (fabs(missing) < e->x[0]) {
		dps_note_add(ctl, "mode %d: no orbit found at A1 = %s (the family goes on to A1 = %s)", mode, at, end);
		return;
	}
	if (e->why == DPS_FAM_ENERGY && isnan(Eend))
		snprintf(why, sizeof why, lv->Es < lv->Esep ? "the separatrix energy Es = %.6g of Eq. 12"
		                                            : "the separatrix energy Esep = %.6g of Eq. 11",
		         dps_levels_saddle(lv));
	else if (e->why == DPS_FAM_ENERGY)
		snprintf(why, sizeof why, "Eend = %.6g", Eend);
	else
		dps_fam_end_string(e, why, sizeof why);
	dps_note_add(ctl, "mode %d ends at A1 = %s, E = %.6g (%.55s): no orbit at A1 = %s", mode, end, e->E, why,
	             at);
}

dps_status dps_nnm(const dps_rods *r, int mode, const double *A1, size_t n,
                   const dps_tol *tol, dps_control *ctl, dps_table **out)
{
	return dps_nnm_to(r, mode, A1, n, NAN, tol, ctl, out);
}

dps_status dps_nnm_to(const dps_rods *r, int mode, const double *A1, size_t n, double Eend,
                      const dps_tol *tol, dps_control *ctl, dps_table **out)
{
	*out = NULL;
	dps_control_begin(ctl);
	if (dps_rods_check(r) != DPS_OK || (mode != 1 && mode != 2) || n == 0)
		return DPS_EPARAM;
	for (size_t i = 0; i < n; i++)
		if (!isfinite(A1[i]) || fabs(A1[i]) < DPS_AMPLITUDE_MIN || fabs(A1[i]) >= DPS_PI)
			return DPS_EPARAM;
	if ((double)n * NNM_NCOLS > (double)DPS_TABLE_MAX_CELLS)
		return DPS_ENOMEM;
	/* the family at -A1 is the mirror image: (phi, psi) -> -(phi, psi) */
	double *at = malloc(n * sizeof *at);
	dps_table *t = dps_table_new(NNM_NCOLS, nnm_cols);
	if (!at || !t) {
		free(at);
		dps_table_free(t);
		return DPS_ENOMEM;
	}
	for (size_t i = 0; i < n; i++)
		at[i] = fabs(A1[i]);
	qsort(at, n, sizeof *at, cmp_double);
	size_t nat = 0;
	for (size_t i = 0; i < n; i++)
		if (nat == 0 || at[i] != at[nat - 1])
			at[nat++] = at[i];
	const dps_cont_opts o = {.mode = mode, .by = DPS_CONT_A1, .at = at, .nat = nat, .Eend = Eend,
	                         .ds = NNM_DS, .maxsteps = NNM_STEPS + nat};
	dps_table *f = NULL;
	dps_fam_result e = {.why = DPS_FAM_DONE};
	dps_status st = dps_family_follow(r, &o, 1, tol, ctl, &f, NULL, &e);
	if (st != DPS_OK && st != DPS_EINTERRUPTED) {
		free(at);
		dps_table_free(t);
		return st;
	}
	/* row j of the follower is the one landed on at[j'] with at[j'] = its A1 */
	size_t *row = malloc(nat * sizeof *row);
	for (size_t j = 0; row && j < nat; j++)
		row[j] = f->nrows;
	for (size_t i = 0; row && i < f->nrows; i++) {
		size_t j = find(at, nat, dps_table_get(f, i, DPS_FAM_A1));
		if (j < nat)
			row[j] = i;
	}
	/* the rows in the order asked, up to the first that is not on the family */
	size_t i = 0;
	for (; row && i < n && st != DPS_ENOMEM; i++) {
		const size_t k = row[find(at, nat, fabs(A1[i]))];
		if (k == f->nrows)
			break;
		const double sg = A1[i] < 0 ? -1.0 : 1.0;
		const double v[NNM_NCOLS] = {A1[i], sg * dps_table_get(f, k, DPS_FAM_A2),
		                             dps_table_get(f, k, DPS_FAM_OMEGA),
		                             dps_table_get(f, k, DPS_FAM_PERIOD_COL),
		                             dps_table_get(f, k, DPS_FAM_E),
		                             dps_table_get(f, k, DPS_FAM_RETURN_ERR),
		                             dps_table_get(f, k, DPS_FAM_DE)};
		if (dps_table_add_row(t, v) != 0)
			st = DPS_ENOMEM;
	}
	if (!row)
		st = DPS_ENOMEM;
	if (st == DPS_OK && i < n) {
		st = DPS_EBRANCH;
		if (ctl) {
			dps_levels lv;
			dps_levels_of(r, &lv);
			nnm_note(ctl, mode, &e, A1[i], &lv, Eend);
		}
	} else if (st == DPS_OK)
		dps_note_clear(ctl);
	free(row);
	free(at);
	dps_table_free(f);
	if (st == DPS_ENOMEM) {
		dps_table_free(t);
		return st;
	}
	*out = t;
	return st;
}
