/* legend.h: drawing a plot's legend.  Internal to the plotting core. */
#ifndef DPS_LEGEND_H
#define DPS_LEGEND_H

#include "ui/geometry.h"

/* Rows the legend takes below a w x h plot, entries side by side; at most
 * a quarter of the height (the entries that do not fit are left out). */
int legend_rows_below(const dps_plot *p, int utf8, int w, int h);

/* The legend of p on g, whose data are drawn: below the plot (in the rows
 * G kept for it), or else inside the area in its emptiest corner.  1 when
 * done (or there is nothing to show), 0 when inside it would cover data
 * or does not fit: the caller renders again with rows kept below. */
int legend_draw(dps_grid *g, const dps_plot *p, const geometry *G, int utf8, int colour, int below);

#endif
