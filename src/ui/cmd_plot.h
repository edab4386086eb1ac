/* cmd_plot.h: the plot commands (plot, animate) and plot-piece functions
 * (series, rods, heatmap), registered by main before any parsing. */
#ifndef DPS_CMD_PLOT_H
#define DPS_CMD_PLOT_H

#include "lang/command.h"

extern const dps_builtin dps_plot_commands[];

#endif
