/* pieces.c: the series and heatmap objects (pieces.h). */
#include <stdlib.h>
#include <string.h>

#include "lang/eval.h"
#include "ui/pieces.h"

typedef struct {
	double *x, *y;
	size_t n;
	char *label;
	dps_plot_style style;
	dps_colour colour;
	int marker;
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

/* The heatmap and the arrays it owns (h.z, h.levels, h.xs and h.ys point
 * into them). */
typedef struct {
	dps_heatmap h;
	double *z, *levels, *xs, *ys;
} heatmap_obj;

static void heatmap_destroy(void *p)
{
	heatmap_obj *m = p;
	free(m->z);
	free(m->levels);
	free(m->xs);
	free(m->ys);
	free(m);
}

static const dps_objtype heatmap_type = {"a heatmap", heatmap_destroy};

static void *object_of(value v, const dps_objtype *type)
{
	if (v.kind != V_OBJECT || ((dps_object *)v.o)->type != type)
		return NULL;
	return ((dps_object *)v.o)->p;
}

value piece_series_new(double *x, double *y, size_t n, const char *label, dps_plot_style style)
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

value piece_heatmap_new(const dps_heatmap *h)
{
	heatmap_obj *m = calloc(1, sizeof *m);
	if (!m) {
		free((double *)h->z);
		free((double *)h->levels);
		free((double *)h->xs);
		free((double *)h->ys);
		return VNONE;
	}
	m->h = *h;
	m->z = (double *)h->z;
	m->levels = (double *)h->levels;
	m->xs = (double *)h->xs;
	m->ys = (double *)h->ys;
	return value_object(&heatmap_type, m);
}

void piece_series_look(value v, dps_colour colour, int marker)
{
	series_obj *s = object_of(v, &series_type);
	if (s)
		s->colour = colour, s->marker = marker;
}

int piece_series(value v, dps_series *out)
{
	const series_obj *s = object_of(v, &series_type);
	if (!s)
		return -1;
	*out = (dps_series){s->x, s->y, s->n, 0, s->label, s->style, s->colour, s->marker};
	return 0;
}

const dps_heatmap *piece_heatmap(value v)
{
	const heatmap_obj *m = object_of(v, &heatmap_type);
	return m ? &m->h : NULL;
}

int piece_numbers(dps_call *c, dps_loc loc, value v, double **out, size_t *n)
{
	size_t cnt = v.kind == V_NUM ? 1 : v.kind == V_LIST ? as_list(v)->n : 0;
	if (v.kind != V_NUM && v.kind != V_LIST)
		return dps_fail(c->in, loc, "%s: needs a list of numbers, not %s", c->b->name, value_kind_article(v));
	double *x = malloc((cnt ? cnt : 1) * sizeof *x);
	if (!x)
		return call_error(c, -1, "out of memory");
	for (size_t i = 0; i < cnt; i++) {
		value e = v.kind == V_NUM ? v : as_list(v)->v[i];
		if (e.kind != V_NUM) {
			free(x);
			return dps_fail(c->in, loc, "%s: element %zu is %s, not a number", c->b->name, i + 1,
			                value_kind_article(e));
		}
		x[i] = e.num;
	}
	*out = x;
	*n = cnt;
	return 0;
}
