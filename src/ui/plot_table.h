/* plot_table.h: the table of the plot commands (plot, animate) and of the
 * functions that make plot pieces (series, rods, heatmap), registered by
 * main before any parsing; the functions it names, and where their
 * options stand in it. */
#ifndef DPS_PLOT_TABLE_H
#define DPS_PLOT_TABLE_H

#include "lang/command.h"

extern const dps_builtin dps_plot_commands[];

/* plot's options, in the order its messages list them */
enum {
	PLOT_TITLE, PLOT_XLABEL, PLOT_YLABEL, PLOT_XRANGE, PLOT_YRANGE, PLOT_ASPECT, PLOT_HLINE, PLOT_VLINE,
	PLOT_WIDTH, PLOT_HEIGHT, PLOT_XLOG, PLOT_YLOG, PLOT_EXPORT, PLOT_SAVE
};
/* animate's */
enum {
	ANIM_TITLE, ANIM_XLABEL, ANIM_YLABEL, ANIM_XRANGE, ANIM_YRANGE, ANIM_ASPECT, ANIM_WIDTH, ANIM_HEIGHT,
	ANIM_FPS, ANIM_STEP, ANIM_FRAMES
};
/* explore's */
enum { EXPLORE_E, EXPLORE_CROSSINGS, EXPLORE_PSI0, EXPLORE_DPSI0 };
/* series' */
enum { SERIES_LABEL, SERIES_STYLE, SERIES_BY, SERIES_MARKER, SERIES_COLOR };

int cmd_plot(dps_call *c, value *out);      /* cmd_plot.c */
int cmd_animate(dps_call *c, value *out);   /* cmd_animate.c */
int cmd_explore(dps_call *c, value *out);   /* cmd_explore.c */
int fn_series(dps_call *c, value *out);     /* series.c */
int fn_rods(dps_call *c, value *out);
int fn_heatmap(dps_call *c, value *out);    /* heatmap.c */

#endif
