/* plot.h: the whole API of the plotting core: a plot description (series,
 * heatmap, ranges), its rendering to a grid of cells, the text printer, the
 * gnuplot/TSV writers and the pendulum-rods helper.  Pure: no terminal, no
 * globals.  The ncurses viewer is in viewer.h.  Typical use, columns of a
 * row-major dps_table t plotted in place:
 *
 *     dps_series s = {t->data + jt, t->data + jphi, t->nrows, t->ncols,
 *                     "φ", DPS_STYLE_LINES, DPS_COLOUR_DEFAULT, 0};
 *     dps_plot p;
 *     dps_plot_init(&p);
 *     p.title = "simulate", p.xlabel = "τ", p.series = &s, p.nseries = 1;
 *     dps_render_opts o;
 *     dps_render_opts_init(&o);
 *     dps_text_size(cols, lines, &o.width, &o.height);
 *     o.utf8 = locale_is_utf8, o.colour = dps_colour_default(isatty(1), term, no_color);
 *     dps_plot_print(&p, &o, stdout);
 */
#ifndef DPS_PLOT_H
#define DPS_PLOT_H

#include <signal.h>
#include <stddef.h>
#include <stdio.h>
#include <wchar.h>

/* Colour indices of a cell; DPS_COLOUR_DEFAULT is the terminal's own
 * colour, the others are the 8 ANSI colours in ANSI order (index - 1). */
typedef enum {
	DPS_COLOUR_DEFAULT = 0,
	DPS_COLOUR_BLACK, DPS_COLOUR_RED, DPS_COLOUR_GREEN, DPS_COLOUR_YELLOW,
	DPS_COLOUR_BLUE, DPS_COLOUR_MAGENTA, DPS_COLOUR_CYAN, DPS_COLOUR_WHITE,
	DPS_NCOLOURS
} dps_colour;

typedef enum {
	DPS_STYLE_LINES = 0,  /* consecutive points joined (braille), broken at nan */
	DPS_STYLE_POINTS,     /* one marker glyph per point (series-specific glyph) */
	DPS_STYLE_DOTS,       /* one braille dot per point: sparse scatter */
	DPS_STYLE_DENSITY     /* hits per cell shaded " ░▒▓█": many thousands of points */
} dps_plot_style;

/* One data series.  x and y are borrowed: x[i*stride], y[i*stride] for
 * i < n (stride 0 means 1), so a column of a row-major table plots as is.
 * Non-finite points are skipped (and break lines). */
typedef struct {
	const double *x, *y;
	size_t n;
	size_t stride;
	const char *label;     /* UTF-8, borrowed; NULL or "" = not in the legend */
	dps_plot_style style;
	dps_colour colour;     /* DPS_COLOUR_DEFAULT = picked from the series index */
	int marker;            /* 0 = picked from the index where needed, else a marker of
	                        * style.h's table, drawn on lines (spaced) and dots too */
} dps_series;

/* z sampled on an nx-by-ny grid, z[j*nx + i] at x = xs[i], y = ys[j]
 * (ascending, from x0 to x1 and y0 to y1: any spacing, logspace's too), or
 * where xs, ys are NULL at x = x0 + i (x1-x0)/(nx-1), y = y0 + j
 * (y1-y0)/(ny-1): row j = 0 is y0.  Borrowed.  nlevels contour
 * lines are drawn at levels[] (borrowed); levels == NULL with nlevels > 0
 * asks for about nlevels nice levels chosen from the z range.  The colour
 * scale spans [zmin, zmax] when zmin < zmax (values beyond take the end
 * colours, as for Fig. 2c's -2 < E < -1), else the finite z range. */
typedef struct {
	const double *z;
	size_t nx, ny;
	double x0, x1, y0, y1;
	const double *levels;
	size_t nlevels;
	double zmin, zmax;
	const double *xs, *ys;
} dps_heatmap;

typedef enum { DPS_PLOT_XY = 0, DPS_PLOT_HEATMAP } dps_plot_kind;

/* A plot.  Every pointer is borrowed for the duration of the call that
 * takes the plot; nothing is kept or freed.  Start from dps_plot_init
 * (ranges NAN = automatic), then fill in what is needed. */
typedef struct {
	dps_plot_kind kind;
	const char *title, *xlabel, *ylabel;   /* UTF-8, NULL = none */
	double xmin, xmax, ymin, ymax;          /* NAN = automatic (each end on its own) */
	double aspect;          /* 0 = fill the area; > 0: one y unit is `aspect` x units long (1 = equal) */
	int xlog, ylog;         /* log axes (not for heatmaps): points <= 0 on one are not drawn (and
	                         * break lines), a fixed end <= 0 counts as automatic */
	const dps_series *series;
	size_t nseries;
	const dps_heatmap *heatmap;             /* DPS_PLOT_HEATMAP only; series are drawn over it */
	const double *hlines;   /* reference lines y = hlines[k] (e.g. 0 for f(A2)); borrowed */
	size_t nhlines;
	const double *vlines;   /* reference lines x = vlines[k] */
	size_t nvlines;
} dps_plot;

/* Everything automatic, no title, no series. */
void dps_plot_init(dps_plot *p);

/* ------------------------------------------------------------------------
 * Rendering to a cell grid.
 * ---------------------------------------------------------------------- */
/* FAINT: a grid dot (drawn dim where the terminal can, and never taken
 * for data: a legend may cover it). */
enum { DPS_ATTR_BOLD = 1, DPS_ATTR_FAINT = 2 };

typedef struct {
	wchar_t ch;            /* never U+2800: blank cells are L' ' */
	unsigned char fg, bg;  /* dps_colour */
	unsigned char attr;    /* DPS_ATTR_* */
} dps_cell;

/* w*h cells, row-major, owned by the grid (dps_grid_free). */
typedef struct {
	int w, h;
	dps_cell *cells;
} dps_grid;

typedef struct {
	int width, height;  /* cells (see dps_text_size) */
	int utf8;           /* braille/blocks/box glyphs; 0 = ASCII only */
	int colour;         /* colours will be shown (ANSI for text); 0 = mono: heatmaps use shades */
	int legend;         /* draw the legend (when some series has a label) */
	int grid;           /* dotted grid lines at the ticks */
	/* Polled while drawing (every 256 points and lines, every heatmap
	 * row): nonzero stops it with DPS_PLOT_INTERRUPTED.  May be NULL. */
	const volatile sig_atomic_t *interrupt;
} dps_render_opts;

/* utf8 = 1, colour = 0, legend = 1, grid = 0, interrupt = NULL, 80x24. */
void dps_render_opts_init(dps_render_opts *o);

/* Resolve the ranges as dps_plot_render would draw them for this size
 * (automatic ends from data, widened when empty, nice-rounded, aspect). */
void dps_plot_ranges(const dps_plot *p, const dps_render_opts *o,
                     double *xmin, double *xmax, double *ymin, double *ymax);

enum { DPS_PLOT_INTERRUPTED = -2 };

/* Render into g (allocated here; free with dps_grid_free even on failure).
 * 0 on success, -1 on no memory, DPS_PLOT_INTERRUPTED. */
int dps_plot_render(const dps_plot *p, const dps_render_opts *o, dps_grid *g);
void dps_grid_free(dps_grid *g);

/* Where the data went on a rendered grid: the inner plot area (inside the
 * box) and the ranges it shows.  Grid cells, (0, 0) top left. */
typedef struct {
	int left, top, w, h;    /* the area: columns left .. left+w-1, rows top .. top+h-1 */
	int sx, sy;             /* pixels per cell (braille 2 x 4, ASCII 1 x 1) */
	double xmin, xmax, ymin, ymax;   /* data values, also on a log axis */
	int xlog, ylog;         /* log axes: positions go with log10 of the data */
} dps_plot_map;

/* dps_plot_render, and the map of what it drew in m (may be NULL). */
int dps_plot_render_map(const dps_plot *p, const dps_render_opts *o, dps_grid *g, dps_plot_map *m);
/* The cell in which the point (x, y) is drawn: 1, or 0 when it is outside
 * the area (or not finite). */
int dps_map_cell(const dps_plot_map *m, double x, double y, int *col, int *row);
/* The data coordinates a cell stands for (its middle). */
void dps_map_data(const dps_plot_map *m, int col, int row, double *x, double *y);

/* ------------------------------------------------------------------------
 * Text printer.
 * ---------------------------------------------------------------------- */
/* Text plot sizes in cells.  The largest is wider and taller than any
 * terminal in use (a 4K screen in a 6-pixel font is 640 columns) and a
 * million cells at most: a plot of that size takes about 20 MB and a
 * fraction of a second.  The smallest a user may set still has room for
 * tick labels and a box. */
#define DPS_TEXT_MAX 1000
#define DPS_TEXT_MIN_WIDTH 10
#define DPS_TEXT_MIN_HEIGHT 5

/* The size to use from what the caller found (COLUMNS/LINES or a set size):
 * anything < 1 (unknown, a zero from a pipe) falls back to 80x24, anything
 * beyond DPS_TEXT_MAX is cut to it. */
void dps_text_size(long ncols, long nrows, int *w, int *h);

/* Whether a text plot should be in colour by default: on a terminal, not
 * TERM=dumb, and NO_COLOR unset or empty (no-color.org).  The caller
 * passes isatty(), getenv("TERM") and getenv("NO_COLOR"); an explicit
 * user setting beats this. */
int dps_colour_default(int is_tty, const char *term, const char *no_color);

/* g as UTF-8 (or, with utf8 = 0, ASCII: other characters print as '?')
 * with ANSI SGR colours only when ansi is nonzero (the caller decides:
 * never when NO_COLOR is set non-empty, not by default off a tty).  SGR is
 * emitted only where the colour changes and reset at each line end;
 * trailing blanks are trimmed.  0 on success, -1 on a write error. */
int dps_grid_print(const dps_grid *g, FILE *f, int utf8, int ansi);

/* Render and print in one go, in colour (ANSI) exactly when o->colour;
 * 0, -1 on no memory / write error, or DPS_PLOT_INTERRUPTED (nothing
 * printed). */
int dps_plot_print(const dps_plot *p, const dps_render_opts *o, FILE *f);

/* ------------------------------------------------------------------------
 * Files (written atomically: a temporary file beside, then rename).
 * On failure they return -1 and leave errno set; no partial file remains.
 * ---------------------------------------------------------------------- */
/* The plot's data as TSV: a header `series<TAB>x<TAB>y` then one line per
 * point (series = its label or its 1-based index); heatmaps as `x y z`. */
int dps_plot_write_tsv(const dps_plot *p, const char *path);

/* A gnuplot script with the data inline (datablocks) that gnuplot renders
 * unchanged in any terminal: `gnuplot -p path` or `load "path"`. */
int dps_plot_write_gnuplot(const dps_plot *p, const char *path);

/* The texts of those two files, to f; 0, or -1 on a write error. */
int dps_plot_tsv(const dps_plot *p, FILE *f);
int dps_plot_gnuplot(const dps_plot *p, FILE *f);

/* ------------------------------------------------------------------------
 * The pendulum drawn as two rods (mode shapes, Fig. 7; animation).
 * ---------------------------------------------------------------------- */
/* Pivot O, end A of rod 1 (length 1) and end B of rod 2 (length lambda)
 * for angles phi, psi from the downward vertical: x[0..2], y[0..2]. */
void dps_rods_points(double phi, double psi, double lambda, double x[3], double y[3]);

/* Set p up for rods of this lambda: fixed ranges ±1.05(1+lambda), equal aspect. */
void dps_rods_frame(dps_plot *p, double lambda);

#endif
