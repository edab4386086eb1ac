/* paint.h: drawing a plot whose geometry is known: its data onto the
 * canvas of the plot area, its frame (box, ticks, labels, titles, colour
 * bar) onto the grid.  Internal to the plotting core. */
#ifndef DPS_PAINT_H
#define DPS_PAINT_H

#include <signal.h>

#include "ui/canvas.h"
#include "ui/geometry.h"

/* Colour levels of a heatmap. */
#define HEAT_LEVELS 6

/* Reference lines (and the grid lines when grid), the heatmap and its
 * contours, then the series (their looks for colour or not: style.h),
 * onto c (G's plot area).  0, or -1 when *interrupt was raised (polled
 * every 256 points and lines, every heatmap row; interrupt may be NULL). */
int paint_data(const dps_plot *p, const geometry *G, canvas *c, int grid, int colour,
               const volatile sig_atomic_t *interrupt);

/* The box with its ticks and their labels, the titles and the colour bar. */
void paint_frame(dps_grid *g, const dps_plot *p, const geometry *G, int utf8, int colour);

#endif
