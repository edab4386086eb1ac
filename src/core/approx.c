/* approx.c: what Lindstedt-Poincare and harmonic balance share: the checks of
 * their histories, and their validity against shooting
 * (the 1 % limits the paper quotes for Figs. 9 and 11). */
#include <math.h>

#include "core/approx_priv.h"

dps_status approx_grid(double tend, double dt, size_t ncols, size_t *nrows)
{
	if (!isfinite(tend) || !isfinite(dt) || tend < 0 || dt <= 0)
		return DPS_EPARAM;
	/* the 1e-9 keeps tend itself when tend/dt is an integer up to rounding */
	double m = floor(tend / dt + 1e-9) + 1.0;
	if (m * (double)ncols > (double)DPS_TABLE_MAX_CELLS)
		return DPS_ENOMEM;
	*nrows = (size_t)m;
	return DPS_OK;
}

dps_status dps_approx_validity(const dps_table *approx, const dps_table *shoot, double limit,
                               double *A1_limit, dps_table **out)
{
	*out = NULL;
	*A1_limit = NAN;
	if (approx->ncols < 3 || shoot->ncols < 3 || !(limit > 0))
		return DPS_EPARAM;
	/* a branch that ended early (DPS_EBRANCH) is compared where both have rows */
	const size_t n = approx->nrows < shoot->nrows ? approx->nrows : shoot->nrows;
	for (size_t i = 0; i < n; i++) {
		double a = dps_table_get(approx, i, 0), s = dps_table_get(shoot, i, 0);
		if (!(fabs(a - s) <= 1e-12 * fmax(fabs(a), fabs(s))))
			return DPS_EPARAM;
	}
	static const char *const names[] = {"A1", "dA2", "domega"};
	dps_table *t = dps_table_new(3, names);
	if (!t)
		return DPS_ENOMEM;
	for (size_t i = 0; i < n; i++) {
		double row[3];
		row[0] = dps_table_get(approx, i, 0);
		for (size_t j = 1; j < 3; j++) {
			double s = dps_table_get(shoot, i, j);
			row[j] = fabs(dps_table_get(approx, i, j) - s) / fabs(s);
		}
		if (isnan(*A1_limit) && (row[1] > limit || row[2] > limit))
			*A1_limit = row[0];
		if (dps_table_add_row(t, row) != 0) {
			dps_table_free(t);
			return DPS_ENOMEM;
		}
	}
	*out = t;
	return DPS_OK;
}
