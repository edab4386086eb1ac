/* frequency_energy.c: frequency-energy data of both NNM families
 * (frequency_energy.h): each family continued and landed on the requested
 * energies, with its stability and the internal resonances p:q it passes,
 * where its frequency and the other family's at the same energy are in the
 * ratio q:p. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "core/branch.h"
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
                                       "A1", "A2", "period", "branch", "parent", "type", "bp", "bq",
                                       "family", "V1", "V2"};
#define FEP_NCOLS 18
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

/* The orbits the branches have listed: 2 DPS_ORBIT_KEY numbers each
 * (branch.h). */
typedef struct {
	double *k;
	size_t n, cap;
} listed_orbits;

static int listed_add(listed_orbits *l, const double *key)
{
	if (l->n == l->cap) {
		const size_t cap = l->cap ? 2 * l->cap : 64;
		double *k = realloc(l->k, cap * 2 * DPS_ORBIT_KEY * sizeof *k);
		if (!k)
			return -1;
		l->k = k, l->cap = cap;
	}
	for (int j = 0; j < 2 * DPS_ORBIT_KEY; j++)
		l->k[2 * DPS_ORBIT_KEY * l->n + (size_t)j] = key[j];
	l->n++;
	return 0;
}

/* The branches of family `mode` at its bifurcation points of type 4 and
 * 5 up to q = qmax (branch.h), both families of each, landed on E[0..n):
 * rows into t, numbered from *id on; other[] the other family's rows, for
 * rho.  A branch that cannot start is counted in *skipped.  An orbit is
 * listed once: a row that is an orbit already listed (by any branch of
 * *seen, or earlier in its own, from either end, or its mirror image:
 * dps_branch_same_orbit;
 * other types have other periods) is left out, and a branch whose every row away
 * from the points (dps_branch_far) is left out is counted in *twins and
 * takes no id (family 2 as family 1 traversed the other way; a branch
 * joining two points, found from both). */
static dps_status fep_branches(const dps_rods *r, int mode, int qmax, const double *E, size_t n,
                               const dps_table *other, const dps_tol *tol, dps_control *ctl, dps_table *t,
                               listed_orbits *seen, int *id, int *skipped, int *twins)
{
	const dps_cont_opts ob = {.mode = mode, .by = DPS_CONT_STEPS, .Eend = NAN, .ds = 0.02,
	                          .maxsteps = 2000, .qmax = qmax};
	dps_table *b = NULL;
	dps_status st = dps_bif(r, &ob, tol, ctl, &b);
	double *points = st == DPS_OK ? malloc(2 * (b->nrows + 1) * sizeof *points) : NULL;
	if (st == DPS_OK && !points)
		st = DPS_ENOMEM;
	for (size_t kf = 0; st == DPS_OK && kf < 2 * b->nrows; kf++) {
		const size_t k = kf / 2;
		const int family = 1 + (int)(kf % 2);
		const double type = dps_table_get(b, k, DPS_BIF_TYPE);
		/* at +1 (a pitchfork, or +1 keeping S) one branch splits off: family 1 */
		const int plus = type == DPS_BIF_PITCHFORK || type == DPS_BIF_PLUS;
		if (!(type == DPS_BIF_DOUBLING || type == DPS_BIF_RESONANCE || (plus && family == 1)))
			continue;
		const dps_cont_opts oe = {.mode = mode, .by = DPS_CONT_E, .at = E, .nat = n, .Eend = NAN,
		                          .ds = 0.02, .maxsteps = 2000};
		dps_table *br = NULL;
		st = dps_branch(r, &oe, b, k, family, tol, ctl, &br);
		if (st == DPS_EBRANCH || st == DPS_ESOLVER) {
			++*skipped;
			st = DPS_OK;
			continue;
		}
		if (!br)
			continue;
		const size_t np = dps_bif_points_like(b, k, points);
		/* which rows are orbits listed before (by a branch, or by this one
		 * from the other end); and is the branch, away from the points,
		 * all such */
		unsigned char *listed = calloc(br->nrows + 1, 1);
		double *keys = malloc((br->nrows + 1) * 2 * DPS_ORBIT_KEY * sizeof *keys);
		if (!listed || !keys)
			st = DPS_ENOMEM;
		if (st == DPS_OK)
			st = dps_branch_keys(r, tol, ctl, br, NULL, br->nrows, keys);
		size_t far = 0, far_listed = 0;
		for (size_t i = 0; st == DPS_OK && i < br->nrows; i++) {
			const double *key = keys + 2 * DPS_ORBIT_KEY * i;
			int before = dps_branch_listed(seen->k, seen->n, key, 1);
			for (size_t j = 0; j < i && !before; j++)
				before = !listed[j] && dps_branch_same_orbit(keys + 2 * DPS_ORBIT_KEY * j, key, 1);
			listed[i] = (unsigned char)before;
			if (dps_branch_far(points, np, dps_table_get(br, i, DPS_FAM_A1), dps_table_get(br, i, DPS_FAM_A2))) {
				far++;
				far_listed += listed[i];
			}
		}
		if (st != DPS_OK || (far > 0 && far_listed == far)) {
			*twins += st == DPS_OK;
			free(listed);
			free(keys);
			dps_table_free(br);
			continue;
		}
		++*id;
		for (size_t i = 0; i < br->nrows && st == DPS_OK; i++) {
			if (listed[i])
				continue;
			if (listed_add(seen, keys + 2 * DPS_ORBIT_KEY * i) != 0) {
				st = DPS_ENOMEM;
				break;
			}
			const double e = dps_table_get(br, i, DPS_FAM_E), om = dps_table_get(br, i, DPS_FAM_OMEGA);
			const double row[FEP_NCOLS] = {mode, e, om, dps_table_get(br, i, DPS_FAM_STABLE),
			                               omega_at(other, e) / om, 0, 0, dps_table_get(br, i, DPS_FAM_A1),
			                               dps_table_get(br, i, DPS_FAM_A2),
			                               dps_table_get(br, i, DPS_FAM_PERIOD_COL), *id, mode, type,
			                               dps_table_get(b, k, DPS_BIF_P), dps_table_get(b, k, DPS_BIF_Q),
			                               family, dps_table_get(br, i, DPS_BRANCH_V1),
			                               dps_table_get(br, i, DPS_BRANCH_V2)};
			if (dps_table_add_row(t, row) != 0)
				st = DPS_ENOMEM;
		}
		free(listed);
		free(keys);
		dps_table_free(br);
	}
	free(points);
	dps_table_free(b);
	return st;
}

dps_status dps_fep(const dps_rods *r, const double *E, size_t n, int branches, const dps_tol *tol,
                   dps_control *ctl, dps_table **out, int *skipped, int *twins)
{
	*out = NULL;
	if (dps_rods_check(r) != DPS_OK || n == 0 || (branches != 0 && (branches < 2 || branches > DPS_CONT_QMAX)))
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
		static const char *const mode[2] = {"mode 1", "mode 2"};
		dps_fam_note_ends(ctl, mode, 6, end);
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
			                         dps_table_get(own, i, 3), mode, 0, 0, 0, 0, 0, 0, 0};
			if (!isnan(rho0) && !isnan(rho))
				fep_resonance(rho0, rho, &row[5], &row[6]);
			rho0 = rho;
			if (dps_table_add_row(t, row) != 0) {
				st = DPS_ENOMEM;
				break;
			}
		}
	}
	/* the branches after the backbones (ids 1 and 2), each family's in
	 * turn; their followers reset the note, which keeps the backbones' ends */
	int id = 2, skip = 0, twin = 0;
	listed_orbits seen = {NULL, 0, 0};
	char note[sizeof ctl->note] = "";
	if (ctl)
		snprintf(note, sizeof note, "%s", ctl->note);
	const double row_err = ctl ? ctl->row_err : 0, row_err_A1 = ctl ? ctl->row_err_A1 : 0;
	for (int mode = 1; branches && mode <= 2 && st == DPS_OK; mode++)
		st = fep_branches(r, mode, branches, E, n, c[2 - mode], tol, ctl, t, &seen, &id, &skip, &twin);
	free(seen.k);
	if (ctl && branches) {
		dps_note_clear(ctl);
		dps_note_add(ctl, "%s", note);
		ctl->row_err = row_err;
		ctl->row_err_A1 = row_err_A1;
	}
	if (skipped)
		*skipped = skip;
	if (twins)
		*twins = twin;
	dps_table_free(c[0]);
	dps_table_free(c[1]);
	if (st != DPS_OK && st != DPS_EINTERRUPTED) {
		dps_table_free(t);
		return st;
	}
	*out = t;
	return st;
}
