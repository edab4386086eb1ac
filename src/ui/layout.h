/* layout.h: what the layout knows that the exports need too.  Internal to
 * the plotting core. */
#ifndef DPS_LAYOUT_H
#define DPS_LAYOUT_H

#include "ui/plot.h"

/* Bounds of the finite data (a heatmap's extents); +inf/-inf when none. */
void plot_data_bounds(const dps_plot *p, double *x0, double *x1, double *y0, double *y1);

#endif
