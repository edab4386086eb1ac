/* plot_opts.h: the options plot and animate share (title=, xlabel=,
 * ylabel=, xrange=, yrange=, aspect=, width=, height=, and plot's hline=,
 * vline=), read from a call the table has bound and checked, their limits
 * checked here, and put on a plot. */
#ifndef DPS_PLOT_OPTS_H
#define DPS_PLOT_OPTS_H

#include "lang/command.h"
#include "ui/plot.h"

/* Strings borrowed from the call; hl and vl malloc'd. */
typedef struct {
	const char *title, *xlabel, *ylabel;
	double xr[2], yr[2];   /* nan when not set */
	double aspect;         /* 0 when not set */
	double width, height;  /* 0 when not set */
	int xlog, ylog;        /* 1: a log axis */
	double *hl, *vl;
	size_t nhl, nvl;
} plot_opts;

/* Those of c's options its built-in has.  0, or -1 after an error (o then
 * holds nothing to free). */
int plot_opts_read(dps_call *c, plot_opts *o);
void plot_opts_free(plot_opts *o);

/* Put o on p: what o sets replaces what p has (ranges, aspect), the texts
 * and lines always. */
void plot_opts_apply(dps_plot *p, const plot_opts *o);

/* Option k, when given, is a whole number from lo to hi (hi = INFINITY:
 * no upper end).  0, or -1 after the error. */
int plot_opt_whole(dps_call *c, int k, double lo, double hi);

#endif
