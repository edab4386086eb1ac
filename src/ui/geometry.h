/* geometry.h: where everything of a plot goes on a grid of one size: the
 * title and label rows, the box, the inner plot area, the axes' ranges
 * and ticks, the colour bar; and the map between the area's cells and
 * data coordinates (plot.h makes it public as dps_plot_map).  Internal to
 * the plotting core. */
#ifndef DPS_GEOMETRY_H
#define DPS_GEOMETRY_H

#include <math.h>

#include "ui/plot.h"
#include "ui/ticks.h"

/* Point i of a series (stride 0 means 1). */
static inline double series_x(const dps_series *s, size_t i)
{
	return s->x[i * (s->stride ? s->stride : 1)];
}

static inline double series_y(const dps_series *s, size_t i)
{
	return s->y[i * (s->stride ? s->stride : 1)];
}

/* A data value in axis coordinates: its log10 on a log axis (NAN when it
 * is not positive), itself on a linear one; and back. */
static inline double axis_u(double v, int log)
{
	return !log ? v : v > 0 ? log10(v) : NAN;
}

static inline double axis_v(double u, int log)
{
	return log ? pow(10, u) : u;
}

/* Ranges and ticks are in axis coordinates. */
typedef struct {
	int title_row, ylabel_row;      /* -1 = none */
	int top, bottom;                /* border rows */
	int left, right;                /* border columns */
	int pw, ph;                     /* inner plot area in cells */
	int xtick_row, xlabel_row, legend_row;
	int cbar_col;                   /* -1 = no colour bar */
	int xlog, ylog;
	double xmin, xmax, ymin, ymax;  /* axis coordinates */
	double zmin, zmax;
	ticks xt, yt, zt;
} geometry;

/* Bounds of the finite data (a heatmap's extents); +inf/-inf when none. */
void plot_data_bounds(const dps_plot *p, double *x0, double *x1, double *y0, double *y1);

/* The geometry of p on a w x h grid with legend_rows rows kept below the
 * plot for the legend. */
void geometry_compute(const dps_plot *p, int w, int h, int legend_rows, geometry *G);

/* The column (x) or row (y) of a value, 0 at the inner area's first
 * column / top row (not rounded). */
double geometry_col(const geometry *G, double x);
double geometry_row(const geometry *G, double y);

/* The map of a geometry (dps_plot_map) drawn with braille pixels (utf8)
 * or one pixel per cell. */
void geometry_map(const geometry *G, int utf8, dps_plot_map *m);

#endif
