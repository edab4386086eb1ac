/* contour.h: level lines of a sampled field by marching squares.
 * Internal to the plotting core. */
#ifndef DPS_CONTOUR_H
#define DPS_CONTOUR_H

#include "ui/plot.h"

/* The grid's x (axis 0) or y (axis 1) at a fractional index f: between
 * its samples, linearly. */
double heatmap_at(const dps_heatmap *h, int axis, double f);

/* Calls seg for every segment of the line z = level, in data coordinates.
 * Squares with a non-finite corner are skipped. */
void contour_level(const dps_heatmap *h, double level,
                   void (*seg)(void *ud, double xa, double ya, double xb, double yb), void *ud);

#endif
