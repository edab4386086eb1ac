/* show.h: a plot shown as --plot says: in the viewer, as text (at the
 * size asked, else the terminal's), or not at all. */
#ifndef DPS_SHOW_H
#define DPS_SHOW_H

#include "lang/command.h"
#include "lang/interp.h"
#include "ui/plot.h"

/* The --plot mode, auto resolved: the viewer when stdin and stdout are a
 * terminal (and not --tsv), else text. */
dps_plot_mode plot_mode(const dps_interp *in);

/* Show p; w_opt, h_opt > 0 are the text size asked (checked).  0, or -1
 * after an error of c's. */
int plot_show(dps_call *c, const dps_plot *p, double w_opt, double h_opt);

/* The setting ascii (1: the ASCII canvas, --ascii): 0, or -1 after c's
 * error when it is neither 0 nor 1. */
int plot_ascii(dps_call *c, int *ascii);

/* c's error "interrupted" (Ctrl-C), marked as such; -1. */
int plot_interrupted(dps_call *c);

#endif
