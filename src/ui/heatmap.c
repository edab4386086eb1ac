/* heatmap.c: heatmap(t, x, y, z, levels, zmin, zmax), a shaded grid
 * with contour lines (Fig. 2) from a table of grid points such as emap's. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lang/eval.h"
#include "ui/pieces.h"
#include "ui/plot_table.h"

static int double_cmp(const void *pa, const void *pb)
{
	double a = *(const double *)pa, b = *(const double *)pb;
	return (a > b) - (a < b);
}

/* Sorted distinct values of a column of finite numbers (O(n log n)). */
static size_t distinct(const double *v, size_t n, double *out)
{
	memcpy(out, v, n * sizeof *v);
	qsort(out, n, sizeof *out, double_cmp);
	size_t m = 0;
	for (size_t i = 0; i < n; i++)
		if (m == 0 || out[i] != out[m - 1])
			out[m++] = out[i];
	return m;
}

static size_t index_in(const double *v, size_t n, double x)
{
	size_t lo = 0, hi = n;
	while (lo + 1 < hi) {
		size_t mid = (lo + hi) / 2;
		if (v[mid] <= x)
			lo = mid;
		else
			hi = mid;
	}
	return lo;
}

/* heatmap(t, x="phi0", y="psi0", z="E", levels=[...]) from a grid table (emap) */
int fn_heatmap(dps_call *c, value *out)
{
	const dps_table *t = as_table(c->arg[0]);
	double *x = NULL, *y = NULL, *ux = NULL, *uy = NULL, *grid = NULL, *levels = NULL;
	size_t nlev = 0;
	int rc = -1;
	const char *cx = call_str(c, 1), *cy = call_str(c, 2), *cz = call_str(c, 3);
	long jx = dps_table_col(t, cx), jy = dps_table_col(t, cy), jz = dps_table_col(t, cz);
	if (jx < 0 || jy < 0 || jz < 0) {
		int i = jx < 0 ? 1 : jy < 0 ? 2 : 3;
		return call_error(c, i, "the table has no column '%s'", call_str(c, i));
	}
	size_t n = t->nrows;
	if (n < 4)
		return call_error(c, 0, "needs a grid of at least 2 x 2 points (the table has %zu rows)", n);
	x = malloc(n * sizeof *x);
	y = malloc(n * sizeof *y);
	ux = malloc(n * sizeof *ux);
	uy = malloc(n * sizeof *uy);
	if (!x || !y || !ux || !uy) {
		call_error(c, -1, "out of memory");
		goto done;
	}
	for (size_t i = 0; i < n; i++) {
		x[i] = dps_table_get(t, i, (size_t)jx);
		y[i] = dps_table_get(t, i, (size_t)jy);
		if (!isfinite(x[i]) || !isfinite(y[i])) {
			int ix = !isfinite(x[i]);
			call_error(c, 0, "the table is not a grid: row %zu has %s = %g", i + 1,
			           ix ? cx : cy, ix ? x[i] : y[i]);
			goto done;
		}
	}
	size_t nx = distinct(x, n, ux), ny = distinct(y, n, uy);
	if (nx < 2 || ny < 2 || nx * ny != n) {
		call_error(c, 0, "the table is not a full grid: %zu x %zu distinct values for %zu rows", nx, ny, n);
		goto done;
	}
	grid = malloc(n * sizeof *grid);
	char *seen = calloc(n, 1);
	if (!grid || !seen) {
		free(seen);
		call_error(c, -1, "out of memory");
		goto done;
	}
	for (size_t i = 0; i < n; i++) {
		size_t cell = index_in(uy, ny, y[i]) * nx + index_in(ux, nx, x[i]);
		if (seen[cell]) {
			free(seen);
			call_error(c, 0, "the table is not a full grid: row %zu repeats %s = %g, %s = %g", i + 1, cx, x[i],
			           cy, y[i]);
			goto done;
		}
		seen[cell] = 1;
		grid[cell] = dps_table_get(t, i, (size_t)jz);
	}
	free(seen);
	if (c->given[4]) {
		value lv = c->arg[4];
		if (lv.kind == V_NUM) {
			nlev = lv.num >= 1 && lv.num <= 50 ? (size_t)lv.num : 0;
			if (!nlev) {
				call_error(c, 4, "levels must be a count from 1 to 50 or a list of values");
				goto done;
			}
		} else if (lv.kind == V_LIST) {
			if (piece_numbers(c, c->arg_loc[4], lv, &levels, &nlev))
				goto done;
			for (size_t k = 0; k < nlev; k++)
				if (!isfinite(levels[k])) {
					call_error(c, 4, "levels: element %zu is %g, not a finite number", k + 1, levels[k]);
					goto done;
				}
		} else {
			call_error(c, 4, "levels must be a count or a list of values, not %s", value_kind_article(lv));
			goto done;
		}
	}
	/* a colour scale fixed by zmin < zmax (e.g. Fig. 2c's -2 < E < -1), else from the data */
	double zmin = call_num(c, 5), zmax = call_num(c, 6);
	if (c->given[5] != c->given[6]) {
		call_error(c, c->given[5] ? 5 : 6, "zmin and zmax fix the colour scale together: give both");
		goto done;
	}
	if (c->given[5] && !(isfinite(zmin) && isfinite(zmax) && zmin < zmax)) {
		call_error(c, 5, "zmin and zmax must be finite, zmin < zmax (they are %g, %g)", zmin, zmax);
		goto done;
	}
	if (!c->given[5])
		zmin = zmax = 0;
	/* the samples where they are, whatever their spacing (logspace's) */
	const dps_heatmap h = {grid, nx, ny, ux[0], ux[nx - 1], uy[0], uy[ny - 1], levels, nlev, zmin, zmax, ux, uy};
	grid = levels = ux = uy = NULL;   /* the heatmap owns them now */
	*out = piece_heatmap_new(&h);
	rc = out->o ? 0 : call_error(c, -1, "out of memory");
done:
	free(x);
	free(y);
	free(ux);
	free(uy);
	free(grid);
	free(levels);
	return rc;
}

