/* plot_table.c: the plot commands' table (plot_table.h): plot and
 * animate take any positional arguments (what to draw) and key=value
 * options (DPS_OPTIONS), series() its values and options, rods() and
 * heatmap() fixed parameters.  The binder (lang/call.c) checks each
 * option's type from here; the commands check their limits. */
#include "ui/plot_state.h"
#include "ui/plot_table.h"

/* The options plot and animate share, the same in both tables. */
#define OPT_TITLE {.name = "title", .type = P_STR, .help = "text above the plot"}
#define OPT_XLABEL {.name = "xlabel", .type = P_STR, .help = "text along the x axis"}
#define OPT_YLABEL {.name = "ylabel", .type = P_STR, .help = "text along the y axis"}
#define OPT_XRANGE {.name = "xrange", .type = P_RANGE, .help = "[low, high] instead of the automatic x range"}
#define OPT_YRANGE {.name = "yrange", .type = P_RANGE, .help = "[low, high] instead of the automatic y range"}
#define OPT_ASPECT {.name = "aspect", .type = P_NUM, .def = "0", .own_check = 1, \
	.help = "0 fills the area, else 1e-6 to 1e6 (1 = equal scales)"}
#define OPT_WIDTH {.name = "width", .type = P_INT, .own_check = 1, \
	.help = "text plot columns, 10 to 1000 (else the terminal's)"}
#define OPT_HEIGHT {.name = "height", .type = P_INT, .own_check = 1, \
	.help = "text plot lines, 5 to 1000 (else the terminal's)"}

#define OPT_XLOG {.name = "xlog", .type = P_NUM, .own_check = 1, \
	.help = "1: a log10 x axis (points with x <= 0 left out, warned of; a heatmap's grid above 0)"}
#define OPT_YLOG {.name = "ylog", .type = P_NUM, .own_check = 1, \
	.help = "1: a log10 y axis (points with y <= 0 left out, warned of; a heatmap's grid above 0)"}

static const dps_param p_plot[] = {
	[PLOT_TITLE] = OPT_TITLE,
	[PLOT_XLABEL] = OPT_XLABEL,
	[PLOT_YLABEL] = OPT_YLABEL,
	[PLOT_XRANGE] = OPT_XRANGE,
	[PLOT_YRANGE] = OPT_YRANGE,
	[PLOT_ASPECT] = OPT_ASPECT,
	[PLOT_HLINE] = {.name = "hline", .type = P_NUMLIST, .own_check = 1,
	                .help = "horizontal lines at these y (finite)"},
	[PLOT_VLINE] = {.name = "vline", .type = P_NUMLIST, .own_check = 1,
	                .help = "vertical lines at these x (finite)"},
	[PLOT_WIDTH] = OPT_WIDTH,
	[PLOT_HEIGHT] = OPT_HEIGHT,
	[PLOT_XLOG] = OPT_XLOG,
	[PLOT_YLOG] = OPT_YLOG,
	[PLOT_EXPORT] = {.name = "export", .type = P_STR,
	                 .help = "also write the figure: NAME.png, .svg or .pdf drawn by gnuplot, else its gnuplot script"},
	[PLOT_SAVE] = {.name = "save", .type = P_STR, .help = "also write the data as TSV"},
};

/* set: the options plot takes from it when not given (plot_state.c) */
static const dps_param p_set[] = {
	OPT_TITLE, OPT_XLABEL, OPT_YLABEL, OPT_XRANGE, OPT_YRANGE, OPT_ASPECT, OPT_WIDTH, OPT_HEIGHT, OPT_XLOG, OPT_YLOG,
};

static const dps_param p_animate[] = {
	[ANIM_TITLE] = OPT_TITLE,
	[ANIM_XLABEL] = OPT_XLABEL,
	[ANIM_YLABEL] = OPT_YLABEL,
	[ANIM_XRANGE] = OPT_XRANGE,
	[ANIM_YRANGE] = OPT_YRANGE,
	[ANIM_ASPECT] = OPT_ASPECT,
	[ANIM_WIDTH] = OPT_WIDTH,
	[ANIM_HEIGHT] = OPT_HEIGHT,
	[ANIM_FPS] = {.name = "fps", .type = P_NUM, .own_check = 1,
	              .help = "frames a second, 0.1 to 100 (else 25 for T, 2 for L)"},
	[ANIM_STEP] = {.name = "step", .type = P_INT, .def = "1", .own_check = 1,
	               .help = "rows of T a frame, a whole number from 1"},
	[ANIM_FRAMES] = {.name = "frames", .type = P_INT, .def = "6", .own_check = 1,
	                 .help = "frames printed in text mode, evenly spread"},
};

static const dps_param p_explore[] = {
	[EXPLORE_E] = {.name = "E", .type = P_NUM, .help = "energy of the section, in [Emin, Emax] (Eqs. 9-10)"},
	[EXPLORE_CROSSINGS] = {.name = "crossings", .type = P_INT, .def = "200", .own_check = 1,
	                       .help = "points per orbit, 10 to 20000 (c and C halve and double it)"},
	[EXPLORE_PSI0] = {.name = "psi0", .type = P_NUMLIST, .def = "none",
	                  .help = "seeds to start with: psi of each, rad (e.g. t.psi0 of a table explore returned)"},
	[EXPLORE_DPSI0] = {.name = "dpsi0", .type = P_NUMLIST, .def = "0",
	                   .help = "dpsi of each seed (one for all, or one per psi0)"},
};

static const dps_param p_series[] = {
	[SERIES_LABEL] = {.name = "label", .type = P_STR, .help = "legend text (with by=, before each value)"},
	[SERIES_STYLE] = {.name = "style", .type = P_STR, .def = "lines", .help = "lines, points, dots or density"},
	[SERIES_BY] = {.name = "by", .type = P_STR, .help = "a column: one series per value of it (a list)"},
	[SERIES_MARKER] = {.name = "marker", .type = P_STR,
	                   .help = "dot, circle, square, box, triangle, diamond, plus, cross, star or disc: "
	                           "at every point (spaced along lines)"},
	[SERIES_COLOR] = {.name = "color", .type = P_STR,
	                  .help = "red, green, blue, magenta, cyan, yellow, black or white (else by its place)"},
};

static const dps_param p_rods[] = {
	{.name = "phi", .type = P_NUM, .help = "angle of the upper rod, rad"},
	{.name = "psi", .type = P_NUM, .help = "angle of the lower rod, rad"},
	{.name = "label", .type = P_STR, .def = "", .help = "legend text"},
};

static const dps_param p_heatmap[] = {
	{.name = "t", .type = P_TABLE, .help = "a grid table, e.g. from emap"},
	{.name = "x", .type = P_STR, .def = "phi0", .help = "column along x"},
	{.name = "y", .type = P_STR, .def = "psi0", .help = "column along y"},
	{.name = "z", .type = P_STR, .def = "E", .help = "column shaded"},
	{.name = "levels", .type = P_ANY, .def = "0", .help = "contour levels: a list of values, or a count of nice levels"},
	{.name = "zmin", .type = P_NUM, .def = "nan", .help = "low end of a fixed colour scale (with zmax)"},
	{.name = "zmax", .type = P_NUM, .def = "nan", .help = "high end of a fixed colour scale (with zmin)"},
};

const dps_builtin dps_plot_commands[] = {
	{.name = "plot", .is_command = 1, DPS_PARAMS(p_plot), .arity = DPS_OPTIONS, .fn = cmd_plot,
	 .summary = "draw series, rods and heatmaps", .equations = "Figs. 2-12",
	 .help = "plot S1, S2, ...: each S is series(x, y, label=, style=), series(t, \"x\", \"y\", by=\"col\") "
	 "(a list of series), rods(phi, psi) or one heatmap(t, ...).  --plot=auto opens the viewer on a "
	 "terminal (q back, arrows pan, + - zoom, a autoscale, l legend, g grid, c crosshair, h help, s save, Ctrl-Z "
	 "stop), else prints text, width x height characters (as set, else the terminal's size, else "
	 "COLUMNS x LINES).  xlog=1, ylog=1: log axes.",
	 .example = "plot series([0, 1, 2], [0, 1, 4], label=\"y = x^2\"), width=40, height=12"},
	{.name = "replot", .is_command = 1, DPS_PARAMS(p_plot), .arity = DPS_OPTIONS, .fn = cmd_replot,
	 .summary = "draw the last plot again, with more series or other options",
	 .help = "replot [S...], [options]: the last plot's series and options (not its export= and save=), the "
	 "series given here added, the options given here in place of its own; the defaults of set fill in the "
	 "rest, as for plot.",
	 .example = "plot series([1, 2, 3], [1, 4, 9]), width=40, height=12; replot ylog=1"},
	{.name = "set", .is_command = 1, DPS_PARAMS(p_set), .arity = DPS_OPTIONS, .fn = cmd_set,
	 .summary = "defaults for the options of plot and animate (set width=100)",
	 .help = "set OPTION=value, ...: plot and animate take these options from here when not given (title, "
	 "xlabel, ylabel, xrange, yrange, aspect, width, height, xlog, ylog), checked now as plot checks them; "
	 "show lists them, unset drops them.",
	 .example = "set width=60, height=16"},
	{.name = "unset", .is_command = 1, .arity = DPS_OPTIONS, .fn = cmd_unset,
	 .summary = "drop defaults set: unset \"width\", or all of them",
	 .help = "unset \"NAME\", ...: drops those defaults of set (names as strings); unset alone drops them all.",
	 .example = "unset \"width\""},
	{.name = "animate", .is_command = 1, DPS_PARAMS(p_animate), .arity = DPS_OPTIONS, .fn = cmd_animate,
	 .summary = "animate the pendulum or Poincare sections as E rises", .equations = "Animations 1-2",
	 .help = "animate T: the pendulum moving, from a simulate table.  animate L: a list of poincare "
	 "tables, one frame each.  In the viewer: space pause, . step, > faster, < slower, q back.  In "
	 "text mode, `frames` frames are printed.",
	 .example = "animate simulate(phi0=0.5, psi0=0.7, tend=1, dt=0.5), frames=1, width=30, height=12"},
	{.name = "explore", .is_command = 1, DPS_PARAMS(p_explore), .fn = cmd_explore,
	 .summary = "the Poincare section live: click to seed orbits, turn the energy", .equations = "Fig. 3, Animations 1-2",
	 .columns = "orbit psi0 dpsi0 phi0 E mu lambda crossings mode stable lambda_max",
	 .help = "A full-screen section dphi = 0 (+ to -) at energy E, axes psi and dpsi, inside the energy "
	 "boundary of the allowed region (Eq. 8 with dphi = 0).  Enter, space or a mouse click seeds an orbit at "
	 "the cursor (arrows move it): phi from E as poincare's dpsi0= seeds take it, its crossings drawn as they "
	 "are computed.  Keys: + - energy up, down by (Emax - Emin)/40, ] [ by a tenth of that; M m mu, L l lambda "
	 "times, over 1.1; C c crossings doubled, halved (the orbits are computed again from their seeds at the "
	 "new values, seeds with no orbit there dropped, and a message says so); n the fixed points of NNM1 and "
	 "NNM2 at this E (fep's, a brake orbit crosses at (psi, dpsi) = (A2, 0) where phi = A1 turns back) "
	 "labelled stable or unstable by their Floquet multipliers; o selects the orbit nearest the cursor and "
	 "measures its lambda_max (as lyapunov, over t = 200), t shows its phi(t), psi(t) from the seed (t again: "
	 "back); u x drop the last orbit, all; s saves the "
	 "points as explore-N.tsv and the seeds as explore-N-seeds.tsv; e exports the figure as explore-N.png "
	 "(explore-N.gp without gnuplot); h help; q or Esc leaves, Ctrl-C leaves and stops the script, Ctrl-Z "
	 "suspends.  The result has one row per orbit: its seed (psi0, dpsi0, phi0), E, mu, lambda and crossings "
	 "as they were on leaving, mode 0 for a seed, 1 or 2 for an NNM fixed point with stable 1 or 0, "
	 "lambda_max of the orbits selected; poincare "
	 "E=t.E[1] psi0=t.psi0 dpsi0=t.dpsi0 crossings=t.crossings[1] replays it, explore(E=..., psi0=t.psi0, "
	 "dpsi0=t.dpsi0) goes on with it.  Without a terminal (a pipe, --plot=text or none) it is an error.",
	 .example = "t = explore(E=-1.5)"},
	{.name = "series", DPS_PARAMS(p_series), .arity = DPS_OPTIONS, .fn = fn_series,
	 .summary = "series(x, y) or series(t, \"x\", \"y\", by=\"col\"): a plot series (marker=, color=)"},
	{.name = "rods", DPS_PARAMS(p_rods), .fn = fn_rods,
	 .summary = "rods(phi, psi): the pendulum as two rods, for plot (Fig. 7)", .equations = "Fig. 7"},
	{.name = "heatmap", DPS_PARAMS(p_heatmap), .fn = fn_heatmap,
	 .summary = "heatmap(t, x, y, z, levels): a shaded grid for plot (Fig. 2)", .equations = "Fig. 2"},
	{0},
};
