/* render.c: dps_plot to a cell grid: the geometry for the grid's size,
 * the data painted on the plot area's canvas and composed into cells, the
 * frame, then the legend; a second pass with rows kept below the plot
 * when the legend has no empty corner inside. */
#include <math.h>
#include <string.h>

#include "ui/canvas.h"
#include "ui/geometry.h"
#include "ui/grid.h"
#include "ui/legend.h"
#include "ui/paint.h"

void dps_plot_init(dps_plot *p)
{
	memset(p, 0, sizeof *p);
	p->xmin = p->xmax = p->ymin = p->ymax = NAN;
}

void dps_render_opts_init(dps_render_opts *o)
{
	memset(o, 0, sizeof *o);
	o->width = 80, o->height = 24;
	o->utf8 = 1;
	o->legend = 1;
}

void dps_text_size(long ncols, long nrows, int *w, int *h)
{
	*w = ncols < 1 ? 80 : ncols > DPS_TEXT_MAX ? DPS_TEXT_MAX : (int)ncols;
	*h = nrows < 1 ? 24 : nrows > DPS_TEXT_MAX ? DPS_TEXT_MAX : (int)nrows;
}

/* One pass with legend_rows kept below; *legend_done as legend_draw. */
static int render_pass(const dps_plot *p, const dps_render_opts *o, int w, int h,
                       int legend_rows, dps_grid *g, dps_plot_map *m, int *legend_done)
{
	geometry G;
	geometry_compute(p, w, h, legend_rows, &G);
	if (m)
		geometry_map(&G, o->utf8, m);
	if (grid_alloc(g, w, h) < 0)
		return -1;
	canvas c;
	if (canvas_init(&c, G.pw, G.ph, o->utf8) < 0) {
		canvas_free(&c);
		return -1;
	}
	if (paint_data(p, &G, &c, o->grid, o->colour, o->interrupt) < 0) {
		canvas_free(&c);
		return DPS_PLOT_INTERRUPTED;
	}
	canvas_compose(&c, g, G.left + 1, G.top + 1, o->colour, HEAT_LEVELS);
	canvas_free(&c);
	paint_frame(g, p, &G, o->utf8, o->colour);
	*legend_done = !o->legend || legend_draw(g, p, &G, o->utf8, o->colour, legend_rows > 0);
	return 0;
}

int dps_plot_render_map(const dps_plot *p, const dps_render_opts *o, dps_grid *g, dps_plot_map *m)
{
	int w, h, done;
	dps_text_size(o->width, o->height, &w, &h);
	g->cells = NULL;
	int rc = render_pass(p, o, w, h, 0, g, m, &done);
	if (rc < 0 || done)
		return rc;
	dps_grid_free(g);
	return render_pass(p, o, w, h, legend_rows_below(p, o->utf8, w, h), g, m, &done);
}

int dps_plot_render(const dps_plot *p, const dps_render_opts *o, dps_grid *g)
{
	return dps_plot_render_map(p, o, g, NULL);
}
