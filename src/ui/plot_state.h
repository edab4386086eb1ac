/* plot_state.h: what the plot commands keep for a session, in the
 * interpreter's ui slot: the defaults of plot's options (`set width=100`,
 * `unset "width"`, listed by show) and the last plot (`replot`). */
#ifndef DPS_PLOT_STATE_H
#define DPS_PLOT_STATE_H

#include "lang/command.h"

/* The defaults set, put in c where c was not given them (as if given
 * there, located at the call): plot and animate call it first. */
void plot_state_defaults(dps_call *c);

/* c, a plot that was drawn, kept for replot: its positional values and the
 * options given[] says were given (before the defaults; not export= and
 * save=).  0, or -1 after c's error (no memory). */
int plot_state_remember(dps_call *c, const int *given);

int cmd_set(dps_call *c, value *out);
int cmd_unset(dps_call *c, value *out);
int cmd_replot(dps_call *c, value *out);

#endif
