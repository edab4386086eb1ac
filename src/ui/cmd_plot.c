/* cmd_plot.c: the plot language: series(), heatmap(), rods() build plot
 * pieces; `plot` draws them (viewer, text or nothing, per --plot); `animate`
 * plays a simulate table (the pendulum moving) or a list of Poincare
 * sections (the map as E rises). */
#include <errno.h>
#include <langinfo.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include "lang/analysis.h"
#include "lang/eval.h"
#include "ui/cmd_plot.h"
#include "ui/plot.h"
#include "ui/viewer.h"

/* ------------------------------------------------------------------ */
/* Plot pieces as language objects                                      */

typedef struct {
	double *x, *y;
	size_t n;
	char *label;
	dps_plot_style style;
} series_obj;

static void series_destroy(void *p)
{
	series_obj *s = p;
	free(s->x);
	free(s->y);
	free(s->label);
	free(s);
}

static const dps_objtype series_type = {"a series", series_destroy};

typedef struct {
	dps_heatmap h;
	double *z, *levels;
} heatmap_obj;

static void heatmap_destroy(void *p)
{
	heatmap_obj *m = p;
	free(m->z);
	free(m->levels);
	free(m);
}

static const dps_objtype heatmap_type = {"a heatmap", heatmap_destroy};

static int is_series(value v)
{
	return v.kind == V_OBJECT && ((dps_object *)v.o)->type == &series_type;
}

static int is_heatmap(value v)
{
	return v.kind == V_OBJECT && ((dps_object *)v.o)->type == &heatmap_type;
}

static void *obj_ptr(value v)
{
	return ((dps_object *)v.o)->p;
}

/* A variadic call's named argument, or NULL. */
static const value *named(const dps_call *c, const char *name, size_t *at)
{
	for (size_t i = 0; i < c->nextra; i++)
		if (c->extra_name[i] && strcmp(c->extra_name[i], name) == 0) {
			if (at)
				*at = i;
			return &c->extra[i];
		}
	return NULL;
}

static int bad_extra(dps_call *c, size_t i, const char *fmt, const char *what)
{
	return dps_fail(c->in, c->extra_loc[i], "%s: %s %s", c->b->name, fmt, what);
}

/* Every named argument must be one of these. */
static int check_names(dps_call *c, const char *const *allowed)
{
	for (size_t i = 0; i < c->nextra; i++) {
		if (!c->extra_name[i])
			continue;
		size_t k;
		for (k = 0; allowed[k] && strcmp(allowed[k], c->extra_name[i]) != 0; k++)
			;
		if (!allowed[k]) {
			char list[200] = "";
			size_t used = 0;
			for (k = 0; allowed[k] && used + 2 < sizeof list; k++)
				used += (size_t)snprintf(list + used, sizeof list - used, "%s%s", k ? ", " : "", allowed[k]);
			return dps_fail(c->in, c->extra_loc[i], "%s: unknown argument '%s' (it takes %s)", c->b->name,
			                c->extra_name[i], list);
		}
	}
	return 0;
}

static int opt_str(dps_call *c, const char *name, const char **out)
{
	size_t at;
	const value *v = named(c, name, &at);
	if (!v)
		return 0;
	if (v->kind != V_STR)
		return bad_extra(c, at, name, "must be a string");
	*out = as_str(*v)->s;
	return 0;
}

static int opt_num(dps_call *c, const char *name, double *out)
{
	size_t at;
	const value *v = named(c, name, &at);
	if (!v)
		return 0;
	if (v->kind != V_NUM)
		return bad_extra(c, at, name, "must be a number");
	*out = v->num;
	return 0;
}

/* A whole number from lo to hi (hi = INFINITY: no upper end); *out is
 * left as it is when the option is absent. */
static int opt_count(dps_call *c, const char *name, double lo, double hi, double *out)
{
	size_t at;
	double x = 0;
	if (!named(c, name, &at))
		return 0;
	if (opt_num(c, name, &x))
		return -1;
	if (x >= lo && x <= hi && x == floor(x)) {
		*out = x;
		return 0;
	}
	if (isinf(hi))
		return dps_fail(c->in, c->extra_loc[at], "%s: %s must be a whole number, at least %g (it is %g)",
		                c->b->name, name, lo, x);
	return dps_fail(c->in, c->extra_loc[at], "%s: %s must be a whole number from %g to %g (it is %g)",
	                c->b->name, name, lo, hi, x);
}

/* A list of numbers as a malloc'd array (a number counts as a list of one). */
static int numbers(dps_call *c, size_t at, value v, double **out, size_t *n)
{
	size_t cnt = v.kind == V_NUM ? 1 : v.kind == V_LIST ? as_list(v)->n : 0;
	if (v.kind != V_NUM && v.kind != V_LIST)
		return dps_fail(c->in, c->extra_loc[at], "%s: needs a list of numbers, not %s", c->b->name,
		                value_kind_article(v));
	double *x = malloc((cnt ? cnt : 1) * sizeof *x);
	if (!x)
		return call_error(c, -1, "out of memory");
	for (size_t i = 0; i < cnt; i++) {
		value e = v.kind == V_NUM ? v : as_list(v)->v[i];
		if (e.kind != V_NUM) {
			free(x);
			return dps_fail(c->in, c->extra_loc[at], "%s: element %zu is %s, not a number", c->b->name, i + 1,
			                value_kind_article(e));
		}
		x[i] = e.num;
	}
	*out = x;
	*n = cnt;
	return 0;
}

static int parse_style(dps_call *c, dps_plot_style *style)
{
	const char *s = NULL;
	size_t at = 0;
	if (opt_str(c, "style", &s))
		return -1;
	if (!s)
		return 0;
	named(c, "style", &at);
	static const char *const names[] = {"lines", "points", "dots", "density"};
	for (int k = 0; k < 4; k++)
		if (strcmp(s, names[k]) == 0) {
			*style = (dps_plot_style)k;
			return 0;
		}
	return bad_extra(c, at, "style must be lines, points, dots or density, not", s);
}

static value make_series(double *x, double *y, size_t n, const char *label, dps_plot_style style)
{
	series_obj *s = calloc(1, sizeof *s);
	if (!s) {
		free(x);
		free(y);
		return VNONE;
	}
	s->x = x;
	s->y = y;
	s->n = n;
	s->style = style;
	s->label = label && *label ? strdup(label) : NULL;
	return value_object(&series_type, s);
}

/* A table column by name as a malloc'd array. */
static int column(dps_call *c, size_t at, const dps_table *t, const char *name, double **out)
{
	long j = dps_table_col(t, name);
	if (j < 0)
		return dps_fail(c->in, c->extra_loc[at], "%s: the table has no column '%s'", c->b->name, name);
	double *x = malloc((t->nrows ? t->nrows : 1) * sizeof *x);
	if (!x)
		return call_error(c, -1, "out of memory");
	for (size_t i = 0; i < t->nrows; i++)
		x[i] = dps_table_get(t, i, (size_t)j);
	*out = x;
	return 0;
}

/* A row of a table and its value in the column that groups the rows. */
typedef struct {
	double key;
	size_t row;
} keyed_row;

/* By key (nan after every number, all nans one group), then by row. */
static int keyed_row_cmp(const void *pa, const void *pb)
{
	const keyed_row *a = pa, *b = pb;
	int na = isnan(a->key), nb = isnan(b->key);
	if (na != nb)
		return na - nb;
	if (!na && a->key != b->key)
		return a->key < b->key ? -1 : 1;
	return (a->row > b->row) - (a->row < b->row);
}

/* A group of rows: sorted[begin..end), in row order from first. */
typedef struct {
	size_t begin, end, first;
} row_group;

/* Groups in the order of their first row. */
static int row_group_cmp(const void *pa, const void *pb)
{
	size_t a = ((const row_group *)pa)->first, b = ((const row_group *)pb)->first;
	return (a > b) - (a < b);
}

/* The points (x, y) split by the value of g, one series per value, in the
 * order of first appearance, labelled "NAME value": a list, or VNONE on
 * no memory.  Sorting keeps it O(n log n) (a million distinct values are
 * a million series, made in a second). */
static value split_by(const double *x, const double *y, const double *g, size_t n, const char *name,
                      dps_plot_style style)
{
	keyed_row *sorted = malloc((n ? n : 1) * sizeof *sorted);
	row_group *groups = malloc((n ? n : 1) * sizeof *groups);
	value list = value_list(4);
	if (!sorted || !groups || !list.o)
		goto fail;
	for (size_t i = 0; i < n; i++)
		sorted[i] = (keyed_row){g[i], i};
	qsort(sorted, n, sizeof *sorted, keyed_row_cmp);
	size_t ngroups = 0;
	for (size_t i = 0; i < n; i++)
		if (i == 0 || keyed_row_cmp(&(keyed_row){sorted[i - 1].key, 0}, &(keyed_row){sorted[i].key, 0}) != 0)
			groups[ngroups++] = (row_group){i, n, sorted[i].row};
	for (size_t k = 0; k + 1 < ngroups; k++)
		groups[k].end = groups[k + 1].begin;
	qsort(groups, ngroups, sizeof *groups, row_group_cmp);
	for (size_t k = 0; k < ngroups; k++) {
		size_t m = groups[k].end - groups[k].begin;
		double *gx = malloc(m * sizeof *gx), *gy = malloc(m * sizeof *gy);
		if (!gx || !gy) {
			free(gx);
			free(gy);
			goto fail;
		}
		for (size_t i = 0; i < m; i++) {
			size_t row = sorted[groups[k].begin + i].row;
			gx[i] = x[row];
			gy[i] = y[row];
		}
		char lab[128];
		snprintf(lab, sizeof lab, "%s %g", name, sorted[groups[k].begin].key);
		value s = make_series(gx, gy, m, lab, style);
		if (!s.o || list_push(list, s))
			goto fail;
	}
	free(sorted);
	free(groups);
	return list;
fail:
	free(sorted);
	free(groups);
	value_unref(list);
	return VNONE;
}

/* series(x, y) or series(t, "xcol", "ycol"), with label=, style=, and by="col"
 * to split a table into one series per value of a column (a list then). */
static int fn_series(dps_call *c, value *out)
{
	static const char *const allowed[] = {"label", "style", "by", NULL};
	if (check_names(c, allowed))
		return -1;
	value pos[3];
	size_t at[3], npos = 0;
	for (size_t i = 0; i < c->nextra; i++)
		if (!c->extra_name[i]) {
			if (npos == 3)
				return dps_fail(c->in, c->extra_loc[i], "series: too many values (x, y or table, x, y)");
			at[npos] = i;
			pos[npos++] = c->extra[i];
		}
	const char *label = NULL, *by = NULL;
	dps_plot_style style = DPS_STYLE_LINES;
	if (opt_str(c, "label", &label) || opt_str(c, "by", &by) || parse_style(c, &style))
		return -1;
	double *x = NULL, *y = NULL;
	size_t n = 0, ny = 0;
	if (npos == 3 && pos[0].kind == V_TABLE) {
		const dps_table *t = as_table(pos[0]);
		if (pos[1].kind != V_STR || pos[2].kind != V_STR)
			return dps_fail(c->in, c->extra_loc[at[pos[1].kind != V_STR ? 1 : 2]],
			                "series: with a table, x and y are column names (strings)");
		if (column(c, at[1], t, as_str(pos[1])->s, &x))
			return -1;
		if (column(c, at[2], t, as_str(pos[2])->s, &y)) {
			free(x);
			return -1;
		}
		n = ny = t->nrows;
		if (by) {
			double *g;
			size_t byat = 0;
			named(c, "by", &byat);
			if (column(c, byat, t, by, &g)) {
				free(x);
				free(y);
				return -1;
			}
			value list = split_by(x, y, g, n, label ? label : by, style);
			free(g);
			free(x);
			free(y);
			int bad = !list.o;
			if (bad)
				return call_error(c, -1, "out of memory");
			*out = list;
			return 0;
		}
	} else if (npos == 2) {
		if (numbers(c, at[0], pos[0], &x, &n))
			return -1;
		if (numbers(c, at[1], pos[1], &y, &ny)) {
			free(x);
			return -1;
		}
	} else {
		return call_error(c, -1, "needs x and y lists, or a table and two column names");
	}
	if (n != ny) {
		free(x);
		free(y);
		return call_error(c, -1, "x has %zu values but y %zu", n, ny);
	}
	*out = make_series(x, y, n, label, style);
	return out->o ? 0 : call_error(c, -1, "out of memory");
}

/* rods(phi, psi): the pendulum drawn as its two rods (Fig. 7) for the current lambda */
static int fn_rods(dps_call *c, value *out)
{
	dps_rods r;
	if (analysis_rods(c, &r))
		return -1;
	double *x = malloc(3 * sizeof *x), *y = malloc(3 * sizeof *y);
	if (!x || !y) {
		free(x);
		free(y);
		return call_error(c, -1, "out of memory");
	}
	dps_rods_points(call_num(c, 0), call_num(c, 1), r.lambda, x, y);
	*out = make_series(x, y, 3, c->given[2] ? call_str(c, 2) : NULL, DPS_STYLE_LINES);
	return out->o ? 0 : call_error(c, -1, "out of memory");
}

static int double_cmp(const void *pa, const void *pb)
{
	double a = *(const double *)pa, b = *(const double *)pb;
	return (a > b) - (a < b);
}

/* Sorted distinct values of a column of finite numbers (O(n log n)). */
static size_t distinct(const double *v, size_t n, double *out)
{
	memcpy(out, v, n * sizeof *v);
	qsort(out, n, sizeof *out, double_cmp);
	size_t m = 0;
	for (size_t i = 0; i < n; i++)
		if (m == 0 || out[i] != out[m - 1])
			out[m++] = out[i];
	return m;
}

static size_t index_in(const double *v, size_t n, double x)
{
	size_t lo = 0, hi = n;
	while (lo + 1 < hi) {
		size_t mid = (lo + hi) / 2;
		if (v[mid] <= x)
			lo = mid;
		else
			hi = mid;
	}
	return lo;
}

/* heatmap(t, x="phi0", y="psi0", z="E", levels=[...]) from a grid table (emap) */
static int fn_heatmap(dps_call *c, value *out)
{
	const dps_table *t = as_table(c->arg[0]);
	double *x = NULL, *y = NULL, *ux = NULL, *uy = NULL, *grid = NULL, *levels = NULL;
	size_t nlev = 0;
	int rc = -1;
	dps_call cc = *c;   /* to read the levels list with the variadic helper */
	const char *cx = call_str(c, 1), *cy = call_str(c, 2), *cz = call_str(c, 3);
	long jx = dps_table_col(t, cx), jy = dps_table_col(t, cy), jz = dps_table_col(t, cz);
	if (jx < 0 || jy < 0 || jz < 0) {
		int i = jx < 0 ? 1 : jy < 0 ? 2 : 3;
		return call_error(c, i, "the table has no column '%s'", call_str(c, i));
	}
	size_t n = t->nrows;
	if (n < 4)
		return call_error(c, 0, "needs a grid of at least 2 x 2 points (the table has %zu rows)", n);
	x = malloc(n * sizeof *x);
	y = malloc(n * sizeof *y);
	ux = malloc(n * sizeof *ux);
	uy = malloc(n * sizeof *uy);
	if (!x || !y || !ux || !uy) {
		call_error(c, -1, "out of memory");
		goto done;
	}
	for (size_t i = 0; i < n; i++) {
		x[i] = dps_table_get(t, i, (size_t)jx);
		y[i] = dps_table_get(t, i, (size_t)jy);
		if (!isfinite(x[i]) || !isfinite(y[i])) {
			int ix = !isfinite(x[i]);
			call_error(c, 0, "the table is not a grid: row %zu has %s = %g", i + 1,
			           ix ? cx : cy, ix ? x[i] : y[i]);
			goto done;
		}
	}
	size_t nx = distinct(x, n, ux), ny = distinct(y, n, uy);
	if (nx < 2 || ny < 2 || nx * ny != n) {
		call_error(c, 0, "the table is not a full grid: %zu x %zu distinct values for %zu rows", nx, ny, n);
		goto done;
	}
	grid = malloc(n * sizeof *grid);
	char *seen = calloc(n, 1);
	if (!grid || !seen) {
		free(seen);
		call_error(c, -1, "out of memory");
		goto done;
	}
	for (size_t i = 0; i < n; i++) {
		size_t cell = index_in(uy, ny, y[i]) * nx + index_in(ux, nx, x[i]);
		if (seen[cell]) {
			free(seen);
			call_error(c, 0, "the table is not a full grid: row %zu repeats %s = %g, %s = %g", i + 1, cx, x[i],
			           cy, y[i]);
			goto done;
		}
		seen[cell] = 1;
		grid[cell] = dps_table_get(t, i, (size_t)jz);
	}
	free(seen);
	if (c->given[4]) {
		value lv = c->arg[4];
		if (lv.kind == V_NUM) {
			nlev = lv.num >= 1 && lv.num <= 50 ? (size_t)lv.num : 0;
			if (!nlev) {
				call_error(c, 4, "levels must be a count from 1 to 50 or a list of values");
				goto done;
			}
		} else if (lv.kind == V_LIST) {
			cc.nextra = 1;
			cc.extra = &c->arg[4];
			cc.extra_loc = &c->arg_loc[4];
			if (numbers(&cc, 0, lv, &levels, &nlev))
				goto done;
			for (size_t k = 0; k < nlev; k++)
				if (!isfinite(levels[k])) {
					call_error(c, 4, "levels: element %zu is %g, not a finite number", k + 1, levels[k]);
					goto done;
				}
		} else {
			call_error(c, 4, "levels must be a count or a list of values, not %s", value_kind_article(lv));
			goto done;
		}
	}
	/* a colour scale fixed by zmin < zmax (e.g. Fig. 2c's -2 < E < -1), else from the data */
	double zmin = call_num(c, 5), zmax = call_num(c, 6);
	if (c->given[5] != c->given[6]) {
		call_error(c, c->given[5] ? 5 : 6, "zmin and zmax fix the colour scale together: give both");
		goto done;
	}
	if (c->given[5] && !(isfinite(zmin) && isfinite(zmax) && zmin < zmax)) {
		call_error(c, 5, "zmin and zmax must be finite, zmin < zmax (they are %g, %g)", zmin, zmax);
		goto done;
	}
	if (!c->given[5])
		zmin = zmax = 0;
	heatmap_obj *m = calloc(1, sizeof *m);
	if (!m) {
		call_error(c, -1, "out of memory");
		goto done;
	}
	m->z = grid;
	m->levels = levels;
	m->h = (dps_heatmap){grid, nx, ny, ux[0], ux[nx - 1], uy[0], uy[ny - 1], levels, nlev, zmin, zmax};
	grid = levels = NULL;
	*out = value_object(&heatmap_type, m);
	rc = out->o ? 0 : call_error(c, -1, "out of memory");
done:
	free(x);
	free(y);
	free(ux);
	free(uy);
	free(grid);
	free(levels);
	return rc;
}

/* ------------------------------------------------------------------ */
/* Drawing                                                              */

static int utf8_locale(void)
{
	const char *cs = nl_langinfo(CODESET);
	return cs && strcmp(cs, "UTF-8") == 0;
}

/* The text size: set sizes, else the terminal's, else COLUMNS/LINES, else 80x24. */
static void text_size(int fd, double w_opt, double h_opt, int *w, int *h)
{
	long cols = 0, rows = 0;
	struct winsize ws;
	if (isatty(fd) && ioctl(fd, TIOCGWINSZ, &ws) == 0) {
		cols = ws.ws_col;
		rows = ws.ws_row > 3 ? ws.ws_row - 2 : ws.ws_row;   /* leave room for the prompt */
	} else {
		const char *c = getenv("COLUMNS"), *l = getenv("LINES");
		cols = c ? strtol(c, NULL, 10) : 0;
		rows = l ? strtol(l, NULL, 10) : 0;
	}
	if (w_opt > 0)   /* set, and checked by read_opts */
		cols = (long)w_opt;
	if (h_opt > 0)
		rows = (long)h_opt;
	dps_text_size(cols, rows, w, h);
}

/* The most work drawing p at w x h takes, in the units of the fuzz cap
 * (eval.h): one per 100 cells, and per point or line one plus one per 100
 * pixels its segment may cross; a heatmap's contours walk its grid once
 * per level. */
static double draw_work(const dps_plot *p, int w, int h)
{
	double pixels = 2.0 * w + 4.0 * h, points = (double)(p->nhlines + p->nvlines), cells = (double)w * h;
	for (size_t k = 0; k < p->nseries; k++)
		points += (double)p->series[k].n;
	const dps_heatmap *hm = p->kind == DPS_PLOT_HEATMAP ? p->heatmap : NULL;
	if (hm)
		cells += (double)hm->nx * (double)hm->ny * (double)(hm->nlevels + 1);
	return cells / 100 + points * (1 + pixels / 100);
}

static int interrupted(dps_call *c)
{
	call_error(c, -1, "interrupted");
	c->in->err.interrupted = 1;
	return -1;
}

/* Show p as the --plot mode says.  0, or -1 after an error. */
static int show(dps_call *c, const dps_plot *p, double w_opt, double h_opt)
{
	dps_interp *in = c->in;
	dps_plot_mode mode = in->plot_mode;
	if (mode == PLOT_NONE)
		return 0;
	FILE *f = in->tsv ? in->text : in->out;
	dps_render_opts o;
	dps_render_opts_init(&o);
	text_size(fileno(f), w_opt, h_opt, &o.width, &o.height);
	if (dps_charge(in, c->loc, draw_work(p, o.width, o.height)))
		return -1;
	if (mode == PLOT_AUTO)
		mode = !in->tsv && isatty(STDOUT_FILENO) && isatty(STDIN_FILENO) ? PLOT_TUI : PLOT_TEXT;
	if (mode == PLOT_TUI) {
		dps_view_opts vo = {"dps-plot", &dps_interrupt_flag};
		fflush(stdout);
		dps_view_status st = dps_view_plot(p, &vo);
		if (st == DPS_VIEW_OK)
			return 0;
		if (st == DPS_VIEW_INTERRUPTED) {
			dps_interrupt_flag = 0;   /* Ctrl-C in the viewer only leaves it */
			return 0;
		}
		if (st == DPS_VIEW_ENOMEM)
			return call_error(c, -1, "out of memory");
	}
	o.utf8 = utf8_locale();
	o.colour = dps_colour_default(isatty(fileno(f)), getenv("TERM"), getenv("NO_COLOR"));
	o.interrupt = &dps_interrupt_flag;
	int rc = dps_plot_print(p, &o, f);
	if (rc == DPS_PLOT_INTERRUPTED)
		return interrupted(c);
	if (rc)
		return call_error(c, -1, "cannot draw the plot (out of memory or a write error)");
	fflush(f);
	return 0;
}

/* The options common to plot and animate; strings are borrowed from c. */
typedef struct {
	const char *title, *xlabel, *ylabel, *export_gp, *save_tsv;
	double xr[2], yr[2], aspect, width, height;
	double *hl, *vl;
	size_t nhl, nvl;
} plot_opts;

static int range_opt(dps_call *c, const char *name, double r[2])
{
	size_t at;
	const value *v = named(c, name, &at);
	r[0] = r[1] = NAN;
	if (!v)
		return 0;
	if (v->kind != V_LIST || as_list(*v)->n != 2 || as_list(*v)->v[0].kind != V_NUM
	    || as_list(*v)->v[1].kind != V_NUM)
		return bad_extra(c, at, name, "must be a list [low, high]");
	r[0] = as_list(*v)->v[0].num;
	r[1] = as_list(*v)->v[1].num;
	if (!isfinite(r[0]) || !isfinite(r[1]))
		return bad_extra(c, at, name, "must have finite ends");
	if (!(r[0] < r[1]))
		return bad_extra(c, at, name, "must have low < high");
	return 0;
}

static int lines_opt(dps_call *c, const char *name, double **out, size_t *n)
{
	size_t at;
	const value *v = named(c, name, &at);
	*out = NULL;
	*n = 0;
	if (!v)
		return 0;
	if (numbers(c, at, *v, out, n))
		return -1;
	for (size_t i = 0; i < *n; i++)
		if (!isfinite((*out)[i])) {
			dps_fail(c->in, c->extra_loc[at], "%s: %s: element %zu is %g, not a finite number", c->b->name, name,
			         i + 1, (*out)[i]);
			free(*out);
			*out = NULL;
			return -1;
		}
	return 0;
}

static int read_opts(dps_call *c, plot_opts *o)
{
	memset(o, 0, sizeof *o);
	o->width = o->height = 0;
	if (opt_str(c, "title", &o->title) || opt_str(c, "xlabel", &o->xlabel) || opt_str(c, "ylabel", &o->ylabel)
	    || opt_str(c, "export", &o->export_gp) || opt_str(c, "save", &o->save_tsv)
	    || opt_num(c, "aspect", &o->aspect)
	    || opt_count(c, "width", DPS_TEXT_MIN_WIDTH, DPS_TEXT_MAX, &o->width)
	    || opt_count(c, "height", DPS_TEXT_MIN_HEIGHT, DPS_TEXT_MAX, &o->height)
	    || range_opt(c, "xrange", o->xr) || range_opt(c, "yrange", o->yr))
		return -1;
	/* beyond these the other axis would be shown a million times too long */
	if (!(o->aspect == 0 || (o->aspect >= 1e-6 && o->aspect <= 1e6))) {
		size_t at = 0;
		named(c, "aspect", &at);
		return dps_fail(c->in, c->extra_loc[at], "%s: aspect must be 0 (fill the area) or from 1e-6 to 1e6 "
		                "(1 = equal scales; it is %g)", c->b->name, o->aspect);
	}
	if (lines_opt(c, "hline", &o->hl, &o->nhl))
		return -1;
	if (lines_opt(c, "vline", &o->vl, &o->nvl)) {
		free(o->hl);
		return -1;
	}
	return 0;
}

static void apply_opts(dps_plot *p, const plot_opts *o)
{
	p->title = o->title;
	p->xlabel = o->xlabel;
	p->ylabel = o->ylabel;
	p->xmin = o->xr[0];
	p->xmax = o->xr[1];
	p->ymin = o->yr[0];
	p->ymax = o->yr[1];
	if (o->aspect > 0)
		p->aspect = o->aspect;
	p->hlines = o->hl;
	p->nhlines = o->nhl;
	p->vlines = o->vl;
	p->nvlines = o->nvl;
}

static int add_series(dps_call *c, size_t at, value v, dps_series **s, size_t *n, size_t *cap)
{
	if (v.kind == V_LIST) {
		for (size_t i = 0; i < as_list(v)->n; i++)
			if (add_series(c, at, as_list(v)->v[i], s, n, cap))
				return -1;
		return 0;
	}
	if (!is_series(v))
		return dps_fail(c->in, c->extra_loc[at], "plot: %s is not a series (use series(x, y) or rods(phi, psi))",
		                value_kind_article(v));
	if (*n == *cap) {
		size_t nc = *cap ? 2 * *cap : 8;
		dps_series *ns = realloc(*s, nc * sizeof *ns);
		if (!ns)
			return call_error(c, -1, "out of memory");
		*s = ns;
		*cap = nc;
	}
	series_obj *so = obj_ptr(v);
	(*s)[(*n)++] = (dps_series){so->x, so->y, so->n, 0, so->label, so->style, DPS_COLOUR_DEFAULT};
	return 0;
}

static const char *const plot_names[] = {"title", "xlabel", "ylabel", "xrange", "yrange", "aspect", "hline",
                                         "vline", "width", "height", "export", "save", NULL};

static int cmd_plot(dps_call *c, value *out)
{
	(void)out;
	if (check_names(c, plot_names))
		return -1;
	plot_opts o;
	if (read_opts(c, &o))
		return -1;
	dps_series *s = NULL;
	size_t n = 0, cap = 0;
	const dps_heatmap *hm = NULL;
	int rc = -1;
	/* positional: series, lists of series, a heatmap, or a pair of lists x, y */
	for (size_t i = 0; i < c->nextra; i++) {
		if (c->extra_name[i])
			continue;
		value v = c->extra[i];
		if (is_heatmap(v)) {
			if (hm) {
				dps_fail(c->in, c->extra_loc[i], "plot: only one heatmap per plot");
				goto done;
			}
			hm = &((heatmap_obj *)obj_ptr(v))->h;
			continue;
		}
		if (v.kind == V_LIST && (as_list(v)->n == 0 || as_list(v)->v[0].kind == V_NUM)) {
			dps_fail(c->in, c->extra_loc[i], "plot: a list of numbers is not a series: use series(x, y)");
			goto done;
		}
		if (add_series(c, i, v, &s, &n, &cap))
			goto done;
	}
	if (!n && !hm) {
		call_error(c, -1, "nothing to plot: give series(x, y), rods(phi, psi) or heatmap(t, ...)");
		goto done;
	}
	dps_plot p;
	dps_plot_init(&p);
	p.series = s;
	p.nseries = n;
	if (hm) {
		p.kind = DPS_PLOT_HEATMAP;
		p.heatmap = hm;
	}
	apply_opts(&p, &o);
	if (o.export_gp && dps_plot_write_gnuplot(&p, o.export_gp)) {
		call_error(c, -1, "cannot write '%s': %s", o.export_gp, strerror(errno));
		goto done;
	}
	if (o.save_tsv && dps_plot_write_tsv(&p, o.save_tsv)) {
		call_error(c, -1, "cannot write '%s': %s", o.save_tsv, strerror(errno));
		goto done;
	}
	rc = show(c, &p, o.width, o.height);
done:
	free(s);
	free(o.hl);
	free(o.vl);
	return rc;
}

/* ------------------------------------------------------------------ */
/* Animation                                                            */

typedef struct {
	dps_call *c;
	const dps_table *sim;        /* a simulate table: the pendulum */
	const dps_list *sections;    /* or a list of poincare tables */
	size_t step;                 /* rows of sim per frame */
	double lambda;
	plot_opts o;
	/* the frame being shown */
	double rx[3], ry[3];
	dps_series *s;
	size_t ns, cap;
	char title[160];
} anim;

static int frame_pendulum(anim *a, size_t k, dps_plot *p)
{
	const dps_table *t = a->sim;
	size_t row = k * a->step;
	long jt = dps_table_col(t, "t"), jp = dps_table_col(t, "phi"), js = dps_table_col(t, "psi");
	dps_rods_points(dps_table_get(t, row, (size_t)jp), dps_table_get(t, row, (size_t)js), a->lambda, a->rx, a->ry);
	a->s[0] = (dps_series){a->rx, a->ry, 3, 0, NULL, DPS_STYLE_LINES, DPS_COLOUR_DEFAULT};
	dps_rods_frame(p, a->lambda);
	apply_opts(p, &a->o);
	dps_rods_frame(p, a->lambda);
	snprintf(a->title, sizeof a->title, "%s%st = %.2f", a->o.title ? a->o.title : "", a->o.title ? "   " : "",
	         jt >= 0 ? dps_table_get(t, row, (size_t)jt) : (double)row);
	p->title = a->title;
	p->series = a->s;
	p->nseries = 1;
	return 0;
}

/* A section's orbits as series: columns orbit, psi, dpsi (and E for the title). */
static int frame_section(anim *a, size_t k, dps_plot *p)
{
	const dps_table *t = as_table(a->sections->v[k]);
	long jo = dps_table_col(t, "orbit"), jx = dps_table_col(t, "psi"), jy = dps_table_col(t, "dpsi");
	long je = dps_table_col(t, "E");
	a->ns = 0;
	/* rows of one orbit are consecutive in a poincare table */
	for (size_t i = 0; i < t->nrows;) {
		size_t j = i;
		while (j < t->nrows && dps_table_get(t, j, (size_t)jo) == dps_table_get(t, i, (size_t)jo))
			j++;
		if (a->ns == a->cap) {
			size_t nc = a->cap ? 2 * a->cap : 16;
			dps_series *ns = realloc(a->s, nc * sizeof *ns);
			if (!ns)
				return -1;
			a->s = ns;
			a->cap = nc;
		}
		a->s[a->ns++] = (dps_series){t->data + i * t->ncols + jx, t->data + i * t->ncols + jy, j - i, t->ncols,
		                             NULL, DPS_STYLE_DOTS, DPS_COLOUR_DEFAULT};
		i = j;
	}
	apply_opts(p, &a->o);
	snprintf(a->title, sizeof a->title, "%s%sE = %.4g", a->o.title ? a->o.title : "", a->o.title ? "   " : "",
	         je >= 0 && t->nrows ? dps_table_get(t, 0, (size_t)je) : (double)k);
	p->title = a->title;
	p->xlabel = a->o.xlabel ? a->o.xlabel : "psi";
	p->ylabel = a->o.ylabel ? a->o.ylabel : "dpsi";
	p->series = a->s;
	p->nseries = a->ns;
	return 0;
}

static int anim_frame(void *ud, size_t k, dps_plot *p)
{
	anim *a = ud;
	return a->sim ? frame_pendulum(a, k, p) : frame_section(a, k, p);
}

static const char *const animate_names[] = {"title", "xlabel", "ylabel", "xrange", "yrange", "aspect", "width",
                                            "height", "fps", "step", "frames", NULL};

static int cmd_animate(dps_call *c, value *out)
{
	(void)out;
	if (check_names(c, animate_names))
		return -1;
	size_t at = 0, npos = 0;
	value what = VNONE;
	for (size_t i = 0; i < c->nextra; i++)
		if (!c->extra_name[i]) {
			at = i;
			what = c->extra[i];
			npos++;
		}
	if (npos != 1)
		return call_error(c, -1, "needs one table from simulate, or a list of poincare tables");
	anim a = {.c = c};
	dps_rods r;
	if (analysis_rods(c, &r))
		return -1;
	a.lambda = r.lambda;
	size_t nframes;
	double fps = 0, step = 1, text_frames = 6;
	if (opt_num(c, "fps", &fps) || opt_count(c, "step", 1, INFINITY, &step)
	    || opt_count(c, "frames", 1, INFINITY, &text_frames))
		return -1;
	if (named(c, "fps", NULL) && !(fps >= 0.1 && fps <= 100)) {
		size_t fat = 0;
		named(c, "fps", &fat);
		return dps_fail(c->in, c->extra_loc[fat], "animate: fps must be from 0.1 to 100 (it is %g)", fps);
	}
	if (what.kind == V_TABLE) {
		a.sim = as_table(what);
		if (dps_table_col(a.sim, "phi") < 0 || dps_table_col(a.sim, "psi") < 0 || a.sim->nrows == 0)
			return dps_fail(c->in, c->extra_loc[at], "animate: the table needs rows with columns phi and psi (from simulate)");
		/* a step beyond the table is one frame */
		a.step = step < (double)a.sim->nrows ? (size_t)step : a.sim->nrows;
		nframes = (a.sim->nrows + a.step - 1) / a.step;
		if (fps == 0)
			fps = 25;
	} else if (what.kind == V_LIST && as_list(what)->n > 0) {
		a.sections = as_list(what);
		for (size_t k = 0; k < a.sections->n; k++) {
			value v = a.sections->v[k];
			if (v.kind != V_TABLE || dps_table_col(as_table(v), "orbit") < 0 || dps_table_col(as_table(v), "psi") < 0
			    || dps_table_col(as_table(v), "dpsi") < 0)
				return dps_fail(c->in, c->extra_loc[at], "animate: element %zu is not a poincare table", k + 1);
		}
		nframes = a.sections->n;
		if (fps == 0)
			fps = 2;
	} else {
		return dps_fail(c->in, c->extra_loc[at], "animate: needs a simulate table or a list of poincare tables, not %s",
		                value_kind_article(what));
	}
	if (read_opts(c, &a.o))
		return -1;
	a.s = calloc(1, sizeof *a.s);
	a.cap = 1;
	int rc = 0;
	if (!a.s) {
		rc = call_error(c, -1, "out of memory");
		goto done;
	}
	dps_plot_mode mode = c->in->plot_mode;
	if (mode == PLOT_NONE)
		goto done;
	if (mode == PLOT_AUTO)
		mode = !c->in->tsv && isatty(STDOUT_FILENO) && isatty(STDIN_FILENO) ? PLOT_TUI : PLOT_TEXT;
	if (mode == PLOT_TUI) {
		dps_view_opts vo = {"dps-anim", &dps_interrupt_flag};
		fflush(stdout);
		dps_view_status st = dps_view_animate(anim_frame, &a, nframes, fps, &vo);
		if (st == DPS_VIEW_INTERRUPTED)
			dps_interrupt_flag = 0;
		if (st == DPS_VIEW_ENOMEM)
			rc = call_error(c, -1, "out of memory");
		if (st != DPS_VIEW_NOTERM)
			goto done;
	}
	/* text: a sequence of frames, at most `frames` of them, evenly spread */
	size_t shown = text_frames < (double)nframes ? (size_t)text_frames : nframes;
	for (size_t i = 0; i < shown && rc == 0; i++) {
		if (dps_interrupt_flag) {
			rc = interrupted(c);
			break;
		}
		size_t k = shown == 1 ? 0 : i * (nframes - 1) / (shown - 1);
		dps_plot p;
		dps_plot_init(&p);
		if (anim_frame(&a, k, &p)) {
			rc = call_error(c, -1, "out of memory");
			break;
		}
		rc = show(c, &p, a.o.width, a.o.height);
	}
done:
	free(a.s);
	free(a.o.hl);
	free(a.o.vl);
	return rc;
}

static const dps_param p_rods[] = {
	{"phi", P_NUM, NULL, "angle of the upper rod, rad"},
	{"psi", P_NUM, NULL, "angle of the lower rod, rad"},
	{"label", P_STR, "", "legend text"},
};
static const dps_param p_heatmap[] = {
	{"t", P_TABLE, NULL, "a grid table, e.g. from emap"},
	{"x", P_STR, "phi0", "column along x"},
	{"y", P_STR, "psi0", "column along y"},
	{"z", P_STR, "E", "column shaded"},
	{"levels", P_ANY, "0", "contour levels: a list of values, or a count of nice levels"},
	{"zmin", P_NUM, "nan", "low end of a fixed colour scale (with zmax)"},
	{"zmax", P_NUM, "nan", "high end of a fixed colour scale (with zmin)"},
};

const dps_builtin dps_plot_commands[] = {
	{"plot", 1, NULL, 0, 1, cmd_plot, "draw series, rods and heatmaps",
	 NULL, "Figs. 2-12",
	 "plot S1, S2, ... [title=\"...\"] [xlabel=\"...\"] [ylabel=\"...\"] [xrange=[a, b]] [yrange=[a, b]] "
	 "[aspect=1] [hline=0] [vline=x] [width=W height=H] [export=\"fig.gp\"] [save=\"fig.tsv\"].  "
	 "Each S is series(x, y, label=, style=), series(t, \"x\", \"y\", by=\"col\"), rods(phi, psi) or "
	 "heatmap(t, ...).  --plot=auto opens the viewer on a terminal (q back, arrows pan, + - zoom, "
	 "a autoscale, l legend, g grid, h help, s save, Ctrl-Z stop), else prints text at COLUMNS x LINES "
	 "(width 10 to 1000, height 5 to 1000).",
	 "plot series([0, 1, 2], [0, 1, 4], label=\"y = x^2\"), width=40, height=12"},
	{"animate", 1, NULL, 0, 1, cmd_animate, "animate the pendulum or Poincare sections as E rises",
	 NULL, "Animations 1-2",
	 "animate T: the pendulum moving, from a simulate table (step=rows per frame, fps=25, from 0.1 to 100).  "
	 "animate L: a list of poincare tables, one frame each (fps=2).  In the viewer: space pause, "
	 ". step, > faster, < slower, q back.  In text mode, `frames` frames (default 6) are printed.",
	 "animate simulate(phi0=0.5, psi0=0.7, tend=1, dt=0.5), frames=1, width=30, height=12"},
	{"series", 0, NULL, 0, 1, fn_series, "series(x, y) or series(t, \"x\", \"y\", by=\"col\"): a plot series",
	 NULL, NULL, "label=\"...\", style=\"lines\" | \"points\" | \"dots\" | \"density\".", NULL},
	{"rods", 0, p_rods, 3, 0, fn_rods, "rods(phi, psi): the pendulum as two rods, for plot (Fig. 7)",
	 NULL, "Fig. 7", NULL, NULL},
	{"heatmap", 0, p_heatmap, 7, 0, fn_heatmap, "heatmap(t, x, y, z, levels): a shaded grid for plot (Fig. 2)",
	 NULL, "Fig. 2", NULL, NULL},
	{NULL, 0, NULL, 0, 0, NULL, NULL, NULL, NULL, NULL, NULL},
};
