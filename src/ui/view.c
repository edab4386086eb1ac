/* view.c: the viewer's state and keys (view.h): the ranges that zoom and
 * pan move, the toggles, the frame clock of an animation and the text of
 * the status line.  No curses and no clock of its own: the shell passes
 * keys, the time and the screen size in. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ui/scale.h"
#include "ui/view.h"

#define KEY_CTRL_C 3
#define KEY_CTRL_Z 26
#define KEY_ESCAPE 27

static void view_base(view *v, int width, int height, int utf8, int colour)
{
	memset(v, 0, sizeof *v);
	v->width = width, v->height = height;
	v->utf8 = utf8, v->colour = colour;
	v->legend = 1;
	v->fps = 1;
}

void view_init_plot(view *v, const dps_plot *p, int width, int height, int utf8, int colour, double now)
{
	view_base(v, width, height, utf8, colour);
	v->plot = p;
	v->due = now + 1 / v->fps;
}

static int view_load_frame(view *v)
{
	dps_plot_init(&v->frame);
	if (v->frame_fn(v->frame_ud, v->k, &v->frame) < 0)
		return -1;
	v->plot = &v->frame;
	return 0;
}

int view_init_animation(view *v, dps_frame_fn fn, void *ud, size_t nframes, double fps,
                        int width, int height, int utf8, int colour, double now)
{
	view_base(v, width, height, utf8, colour);
	v->frame_fn = fn;
	v->frame_ud = ud;
	v->nframes = nframes;
	v->fps = fps > 0 && isfinite(fps) ? fps : 10;
	v->due = now + 1 / v->fps;
	return view_load_frame(v);
}

void view_resize(view *v, int width, int height)
{
	v->width = width, v->height = height;
}

static dps_render_opts view_render_opts(const view *v)
{
	dps_render_opts ro;
	dps_render_opts_init(&ro);
	ro.width = v->width;
	ro.height = v->height - 1;      /* the last line is the status line */
	ro.utf8 = v->utf8;
	ro.colour = v->colour;
	ro.legend = v->legend;
	ro.grid = v->grid;
	ro.interrupt = v->interrupt;
	return ro;
}

static dps_plot view_plot(const view *v)
{
	dps_plot p = *v->plot;
	if (v->zoomed)
		p.xmin = v->x0, p.xmax = v->x1, p.ymin = v->y0, p.ymax = v->y1;
	return p;
}

int view_too_small(const view *v)
{
	return v->width < 20 || v->height < 8;
}

/* The crosshair's cell, kept inside the plot area of m. */
static void cursor_cell(const view *v, const dps_plot_map *m, int *col, int *row)
{
	*col = v->ccol < 0 ? m->left + m->w / 2 : v->ccol;
	*row = v->crow < 0 ? m->top + m->h / 2 : v->crow;
	*col = *col < m->left ? m->left : *col >= m->left + m->w ? m->left + m->w - 1 : *col;
	*row = *row < m->top ? m->top : *row >= m->top + m->h ? m->top + m->h - 1 : *row;
}

/* Whether v->laid is the layout of the plot as v would draw it now. */
static int laid_current(const view *v)
{
	return v->laid.valid && v->laid.plot == v->plot && v->laid.k == v->k
	       && v->laid.width == v->width && v->laid.height == v->height
	       && v->laid.legend == v->legend && v->laid.grid == v->grid
	       && v->laid.zoomed == v->zoomed
	       && (!v->zoomed || (v->laid.x0 == v->x0 && v->laid.x1 == v->x1
	                          && v->laid.y0 == v->y0 && v->laid.y1 == v->y1));
}

static void laid_keep(view *v, const dps_plot_map *m)
{
	v->laid.valid = 1;
	v->laid.plot = v->plot, v->laid.k = v->k;
	v->laid.width = v->width, v->laid.height = v->height;
	v->laid.legend = v->legend, v->laid.grid = v->grid, v->laid.zoomed = v->zoomed;
	v->laid.x0 = v->x0, v->laid.x1 = v->x1, v->laid.y0 = v->y0, v->laid.y1 = v->y1;
	v->laid.map = *m;
}

/* The plot drawn into g (when g is not NULL) and where its area is, in m:
 * 0, or -1 (no memory). */
static int view_lay_out(view *v, dps_grid *g, dps_plot_map *m)
{
	v->cells_laid += (double)v->width * v->height;
	dps_render_opts ro = view_render_opts(v);
	dps_plot p = view_plot(v);
	dps_grid scratch;
	int rc = dps_plot_render_map(&p, &ro, g ? g : &scratch, m);
	if (!g)
		dps_grid_free(&scratch);
	return rc;
}

/* Where the plot area is on the screen as it would be drawn now: the last
 * layout when nothing it depends on has changed since, else laid out
 * afresh (and kept).  0, or -1 (no memory). */
static int view_map(view *v, dps_plot_map *m)
{
	if (laid_current(v)) {
		*m = v->laid.map;
		return 0;
	}
	if (view_lay_out(v, NULL, m) != 0)
		return -1;
	laid_keep(v, m);
	return 0;
}

int view_render(view *v, dps_grid *g)
{
	dps_plot_map m;
	int rc = view_lay_out(v, g, &m);
	if (rc != 0)
		return rc;
	laid_keep(v, &m);
	if (v->cursor) {
		int col, row;
		cursor_cell(v, &m, &col, &row);
		dps_cell *c = &g->cells[row * g->w + col];
		c->ch = v->utf8 ? L'╋' : L'+';
		c->attr = DPS_ATTR_BOLD;
	}
	return 0;
}

/* The crosshair's readout: where it is, and the nearest point drawn. */
static void cursor_status(view *v, char *line, size_t size)
{
	dps_plot p = view_plot(v);
	dps_plot_map m;
	if (view_map(v, &m) != 0) {
		snprintf(line, size, "cannot place the crosshair (out of memory)");
		return;
	}
	int col, row;
	cursor_cell(v, &m, &col, &row);
	double x, y, bx = NAN, by = NAN, best = INFINITY;
	const char *label = NULL;
	dps_map_data(&m, col, row, &x, &y);
	for (size_t k = 0; k < p.nseries; k++) {
		const dps_series *s = &p.series[k];
		size_t stride = s->stride ? s->stride : 1;
		for (size_t i = 0; i < s->n; i++) {
			double sx = s->x[i * stride], sy = s->y[i * stride];
			int pc, pr;
			if (!isfinite(sx) || !isfinite(sy) || !dps_map_cell(&m, sx, sy, &pc, &pr))
				continue;
			double d = (double)(pc - col) * (pc - col) + 4.0 * (pr - row) * (pr - row);
			if (d < best)
				best = d, bx = sx, by = sy, label = s->label;
		}
	}
	int n = snprintf(line, size, "+ x %.6g  y %.6g", x, y);
	if (n >= 0 && (size_t)n < size && isfinite(best))
		n += snprintf(line + n, size - (size_t)n, "   nearest %.10g, %.10g%s%s", bx, by,
		              label && *label ? "  " : "", label && *label ? label : "");
	if (n >= 0 && (size_t)n < size)
		snprintf(line + n, size - (size_t)n, "   c off");
}

void view_status(view *v, char *line, size_t size)
{
	int n = 0;
	if (v->nframes)
		n = snprintf(line, size, " frame %zu/%zu  %.3g fps%s  ", v->k + 1, v->nframes,
		             v->fps, v->paused ? "  paused" : "");
	if (n < 0 || (size_t)n >= size)
		return;
	if (v->message[0]) {
		snprintf(line + n, size - (size_t)n, "%s", v->message);
	} else if (v->cursor) {
		cursor_status(v, line + n, size - (size_t)n);
	} else if (v->help) {
		snprintf(line + n, size - (size_t)n, "%s",
		         v->nframes ? "q back  ^C stop  space pause  . step  > faster  < slower  arrows pan  + - zoom  a auto  l legend  g grid  s save"
		                    : "q back  ^C stop  arrows pan  + - zoom  a auto  l legend  g grid  c crosshair  s save TSV  h help");
	} else {
		dps_render_opts ro = view_render_opts(v);
		dps_plot p = view_plot(v);
		double x0, x1, y0, y1;
		dps_plot_ranges(&p, &ro, &x0, &x1, &y0, &y1);
		snprintf(line + n, size - (size_t)n, "x %.4g..%.4g  y %.4g..%.4g  h help  q back",
		         x0, x1, y0, y1);
	}
}

/* Fix the ranges to what is shown now, so zoom and pan can move them. */
static void view_fix_ranges(view *v)
{
	if (v->zoomed)
		return;
	dps_render_opts ro = view_render_opts(v);
	dps_plot_ranges(v->plot, &ro, &v->x0, &v->x1, &v->y0, &v->y1);
	v->zoomed = 1;
}

/* The ranges move only to where they can still be drawn: a zoom or pan
 * past the doubles (about 3200 presses of - from [0, 1]) or below a
 * billionth of the values stops, and says so. */
static void view_move(view *v, double x0, double x1, double y0, double y1, const char *limit)
{
	if (scale_drawable(x0, x1) && scale_drawable(y0, y1)) {
		v->x0 = x0, v->x1 = x1, v->y0 = y0, v->y1 = y1;
		return;
	}
	snprintf(v->message, sizeof v->message, "%s", limit);
}

static void view_zoom(view *v, double factor)
{
	view_fix_ranges(v);
	double cx = 0.5 * v->x0 + 0.5 * v->x1, hx = scale_half(v->x0, v->x1) * factor;
	double cy = 0.5 * v->y0 + 0.5 * v->y1, hy = scale_half(v->y0, v->y1) * factor;
	view_move(v, cx - hx, cx + hx, cy - hy, cy + hy, factor < 1 ? "cannot zoom in further" : "cannot zoom out further");
}

static void view_pan(view *v, double fx, double fy)
{
	view_fix_ranges(v);
	double dx = 2 * fx * scale_half(v->x0, v->x1), dy = 2 * fy * scale_half(v->y0, v->y1);
	view_move(v, v->x0 + dx, v->x1 + dx, v->y0 + dy, v->y1 + dy, "cannot pan further");
}

static int view_step(view *v)
{
	v->k = (v->k + 1) % v->nframes;
	return view_load_frame(v);
}

/* The crosshair a cell on, kept inside the plot area. */
static void cursor_move(view *v, int dc, int dr)
{
	dps_plot_map m;
	if (view_map(v, &m) != 0)
		return;
	int col, row;
	cursor_cell(v, &m, &col, &row);
	v->ccol = col + dc, v->crow = row + dr;
	cursor_cell(v, &m, &v->ccol, &v->crow);
}

void view_click(view *v, int col, int row)
{
	dps_plot_map m;
	if (!v->cursor || view_map(v, &m) != 0)
		return;
	v->ccol = col, v->crow = row;
	cursor_cell(v, &m, &v->ccol, &v->crow);   /* a click beside the area: its edge */
}

view_action view_key(view *v, int key, double now)
{
	if (key != VIEW_KEY_RESIZE)
		v->message[0] = 0;
	switch (key) {
	case 'q': case KEY_ESCAPE: return VIEW_QUIT;
	case KEY_CTRL_C: return VIEW_INTERRUPT;
	case KEY_CTRL_Z: return VIEW_SUSPEND;
	case 's': return VIEW_SAVE;
	case VIEW_KEY_LEFT: v->cursor ? cursor_move(v, -1, 0) : view_pan(v, -0.1, 0); break;
	case VIEW_KEY_RIGHT: v->cursor ? cursor_move(v, 1, 0) : view_pan(v, 0.1, 0); break;
	case VIEW_KEY_UP: v->cursor ? cursor_move(v, 0, -1) : view_pan(v, 0, 0.1); break;
	case VIEW_KEY_DOWN: v->cursor ? cursor_move(v, 0, 1) : view_pan(v, 0, -0.1); break;
	case 'c':
		v->cursor = !v->nframes && !v->cursor;   /* not in animations: the frames move */
		v->ccol = v->crow = -1;
		break;
	case '+': case '=': view_zoom(v, 0.8); break;
	case '-': case '_': view_zoom(v, 1.25); break;
	case 'a': v->zoomed = 0; break;
	case 'l': v->legend = !v->legend; break;
	case 'g': v->grid = !v->grid; break;
	case 'h': v->help = !v->help; break;
	case ' ':
		if (v->nframes) {
			v->paused = !v->paused;
			v->due = now + 1 / v->fps;
		}
		break;
	case '.': case 'n':
		if (v->nframes) {
			v->paused = 1;
			if (view_step(v) < 0)
				return VIEW_ENOMEM;
		}
		break;
	case '>': if (v->fps < 60) v->fps *= 1.5; break;
	case '<': if (v->fps > 0.2) v->fps /= 1.5; break;
	default: break;
	}
	return view_time(v, now);
}

view_action view_time(view *v, double now)
{
	if (!v->nframes || v->paused || now < v->due)
		return VIEW_REDRAW;
	v->due += 1 / v->fps;
	if (v->due < now)
		v->due = now + 1 / v->fps;
	return view_step(v) < 0 ? VIEW_ENOMEM : VIEW_REDRAW;
}

int view_wait_ms(const view *v, double now)
{
	if (!v->nframes || v->paused)
		return -1;
	double ms = ceil(1000 * (v->due - now));
	return ms < 1 ? 1 : ms > 1e6 ? 1000000 : (int)ms;
}
