/* plot_state.h: what the plot commands keep for a session, in the
 * interpreter's ui slot: the defaults of plot's options (`set width=100`,
 * `unset "width"`, listed by show) and the last plot (`replot`). */
#ifndef DPS_PLOT_STATE_H
#define DPS_PLOT_STATE_H

#include "lang/command.h"
#include "ui/plot.h"

/* The defaults set, put in c where c was not given them (as if given
 * there, located at the call): plot and animate call it first. */
void plot_state_defaults(dps_call *c);

/* c, a plot that was drawn, kept for replot: its positional values and the
 * options given[] says were given (before the defaults; not export= and
 * save=).  0, or -1 after c's error (no memory). */
int plot_state_remember(dps_call *c, const int *given);

/* --figures=DIR for the script NAME: every plot drawn from now on is also
 * written as DIR/NAME-N.png and DIR/NAME-N.svg, with its gnuplot script
 * DIR/NAME-N.gp, N counting from 1 (make figures).  0, or -1 on no memory. */
int plot_state_figures(struct dps_interp *in, const char *dir, const char *name);
/* p, plot's figure: the images --figures asks for.  0, or -1 after c's
 * error. */
int plot_state_figure(dps_call *c, const dps_plot *p);

int cmd_set(dps_call *c, value *out);
int cmd_unset(dps_call *c, value *out);
int cmd_replot(dps_call *c, value *out);

#endif
