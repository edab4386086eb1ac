/* contour.c: marching squares over a dps_heatmap: for each grid square the
 * corners above the level pick which edges the line crosses; the saddle
 * cases are split by the mean of the four corners. */
#include <math.h>

#include "ui/contour.h"
#include "ui/scale.h"

/* Where z = level on the edge from corner a to corner b, as a fraction. */
static double edge_frac(double za, double zb, double level)
{
	return za == zb ? 0.5 : (level - za) / (zb - za);
}

/* An evenly spaced grid by the plain formula while it cannot overflow
 * (extents near +-DBL_MAX), so ordinary maps stay as they were. */
double heatmap_at(const dps_heatmap *h, int axis, double f)
{
	const double *v = axis ? h->ys : h->xs;
	const size_t n = axis ? h->ny : h->nx;
	const double a = axis ? h->y0 : h->x0, b = axis ? h->y1 : h->x1;
	if (n < 2)
		return a;
	if (v) {
		double k = floor(f);
		size_t i = !(k > 0) ? 0 : k >= (double)(n - 1) ? n - 2 : (size_t)k;
		return v[i] + (f - (double)i) * (v[i + 1] - v[i]);
	}
	double d = (b - a) / (double)(n - 1);
	return isfinite(d) ? a + f * d : scale_at(a, b, f / (double)(n - 1));
}

static double grid_x(const dps_heatmap *h, double fi)
{
	return heatmap_at(h, 0, fi);
}

static double grid_y(const dps_heatmap *h, double fj)
{
	return heatmap_at(h, 1, fj);
}

void contour_level(const dps_heatmap *h, double level,
                   void (*seg)(void *ud, double xa, double ya, double xb, double yb), void *ud)
{
	if (h->nx < 2 || h->ny < 2)
		return;
	for (size_t j = 0; j + 1 < h->ny; j++) {
		for (size_t i = 0; i + 1 < h->nx; i++) {
			/* corners counter-clockwise from (i, j) */
			double z[4] = {h->z[j * h->nx + i], h->z[j * h->nx + i + 1],
			               h->z[(j + 1) * h->nx + i + 1], h->z[(j + 1) * h->nx + i]};
			if (!isfinite(z[0]) || !isfinite(z[1]) || !isfinite(z[2]) || !isfinite(z[3]))
				continue;
			double cx[4] = {0, 1, 1, 0}, cy[4] = {0, 0, 1, 1};
			/* crossing point on each edge k (corner k to corner k+1) */
			double ex[4], ey[4];
			int cross[4], ncross = 0;
			for (int k = 0; k < 4; k++) {
				int a = k, b = (k + 1) % 4;
				cross[k] = (z[a] > level) != (z[b] > level);
				if (!cross[k])
					continue;
				double t = edge_frac(z[a], z[b], level);
				ex[k] = cx[a] + t * (cx[b] - cx[a]);
				ey[k] = cy[a] + t * (cy[b] - cy[a]);
				ncross++;
			}
			int pair[2][2], npair = 0;
			if (ncross == 2) {
				int k0 = -1, k1 = -1;
				for (int k = 0; k < 4; k++)
					if (cross[k]) {
						if (k0 < 0)
							k0 = k;
						else
							k1 = k;
					}
				pair[0][0] = k0, pair[0][1] = k1, npair = 1;
			} else if (ncross == 4) {
				/* saddle: join the edges around the corners on the
				 * side the centre is not on */
				int centre_above = 0.25 * (z[0] + z[1] + z[2] + z[3]) > level;
				int corner0_above = z[0] > level;
				if (centre_above == corner0_above) {
					pair[0][0] = 0, pair[0][1] = 1;
					pair[1][0] = 2, pair[1][1] = 3;
				} else {
					pair[0][0] = 3, pair[0][1] = 0;
					pair[1][0] = 1, pair[1][1] = 2;
				}
				npair = 2;
			}
			for (int p = 0; p < npair; p++) {
				int a = pair[p][0], b = pair[p][1];
				seg(ud, grid_x(h, (double)i + ex[a]), grid_y(h, (double)j + ey[a]),
				    grid_x(h, (double)i + ex[b]), grid_y(h, (double)j + ey[b]));
			}
		}
	}
}
