/* export.c: a plot's data as TSV and as a self-contained gnuplot script
 * (data inline as datablocks), both through lang's one writer, so that a
 * file is replaced atomically and readers never see half of it. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lang/outfile.h"
#include "ui/contour.h"
#include "ui/grid.h"
#include "ui/geometry.h"
#include "ui/scale.h"
#include "ui/style.h"

static double at(const double *v, const dps_series *s, size_t i)
{
	return v[i * (s->stride ? s->stride : 1)];
}

/* A label as one TSV field: tabs and newlines would split it. */
static void put_field(FILE *f, const char *s)
{
	for (; *s; s++)
		fputc(*s == '\t' || *s == '\n' || *s == '\r' ? ' ' : *s, f);
}

/* %.17g reads back to the same double; nan and inf print as such. */
static void put_number(FILE *f, double v)
{
	if (isnan(v))
		fputs("nan", f);
	else if (isinf(v))
		fputs(v > 0 ? "inf" : "-inf", f);
	else
		fprintf(f, "%.17g", v);
}

static void heatmap_xy(const dps_heatmap *h, size_t i, size_t j, double *x, double *y)
{
	*x = heatmap_at(h, 0, (double)i);
	*y = heatmap_at(h, 1, (double)j);
}

int dps_plot_tsv(const dps_plot *p, FILE *f)
{
	const dps_heatmap *h = p->kind == DPS_PLOT_HEATMAP ? p->heatmap : NULL;
	if (h) {
		fputs("x\ty\tz\n", f);
		for (size_t j = 0; j < h->ny; j++)
			for (size_t i = 0; i < h->nx; i++) {
				double x, y;
				heatmap_xy(h, i, j, &x, &y);
				put_number(f, x), fputc('\t', f);
				put_number(f, y), fputc('\t', f);
				put_number(f, h->z[j * h->nx + i]), fputc('\n', f);
			}
	}
	if (p->nseries)
		fputs(h ? "\nseries\tx\ty\n" : "series\tx\ty\n", f);
	for (size_t k = 0; k < p->nseries; k++) {
		const dps_series *s = &p->series[k];
		for (size_t i = 0; i < s->n; i++) {
			if (s->label && *s->label)
				put_field(f, s->label);
			else
				fprintf(f, "%zu", k + 1);
			fputc('\t', f);
			put_number(f, at(s->x, s, i)), fputc('\t', f);
			put_number(f, at(s->y, s, i)), fputc('\n', f);
		}
	}
	return ferror(f) ? -1 : 0;
}

/* The text that make_text gives p, written to path through lang's one
 * writer (outfile.h: a regular file replaced atomically keeping its mode,
 * devices and FIFOs written in place, links kept); -1, errno set, on
 * failure. */
static int write_text(const dps_plot *p, const char *path, int (*make_text)(const dps_plot *, FILE *))
{
	char why[256];
	dps_outfile *out = dps_outfile_open(path, why, sizeof why);
	if (!out)
		return -1;
	const int made = make_text(p, dps_outfile_stream(out)) == 0;
	return dps_outfile_close(out, made, why, sizeof why);
}

int dps_plot_write_tsv(const dps_plot *p, const char *path)
{
	return write_text(p, path, dps_plot_tsv);
}

/* ------------------------------------------------------------------------
 * gnuplot
 * ---------------------------------------------------------------------- */
/* A label from a script or a file as a gnuplot string expression that
 * reads back as exactly that text and runs nothing.  gnuplot expands
 * `command` and @macro inside double quotes, never inside single quotes,
 * which have no escapes at all.  So: single quotes; a quote and a newline
 * (a line break in the label) concatenated as "'" and "\n", the only
 * double-quoted texts, with nothing in them to expand (gnuplot 5.4 reads
 * '' as a quote, but not two of them in a row); other control characters
 * spelled out as in the text plots (grid_escape), as gnuplot would send
 * them raw to its terminal; malformed UTF-8 as U+FFFD. */
static void put_gp_string(FILE *f, const char *s)
{
	fputc('\'', f);
	for (const unsigned char *p = (const unsigned char *)s; p && *p;) {
		wchar_t ch = grid_utf8_next(&p);
		char esc[8];
		if (ch == L'\n')
			fputs("'.\"\\n\".'", f);
		else if (grid_escape(ch, esc))
			fputs(esc, f);
		else if (ch == L'\'')
			fputs("'.\"'\".'", f);
		else
			grid_utf8_put(f, ch);
	}
	fputc('\'', f);
}

static const char *gp_colour(dps_colour c, size_t k)
{
	static const char *const names[DPS_NCOLOURS] = {
		NULL, "black", "red", "web-green", "goldenrod", "blue", "magenta", "dark-cyan", "gray"
	};
	static const char *const palette[6] = {"red", "blue", "web-green", "magenta", "dark-cyan", "goldenrod"};
	return c > DPS_COLOUR_DEFAULT && c < DPS_NCOLOURS ? names[c] : palette[k % 6];
}

/* Whether series k has a point gnuplot can draw. */
static int series_drawable(const dps_series *s)
{
	for (size_t i = 0; i < s->n; i++)
		if (isfinite(at(s->x, s, i)) && isfinite(at(s->y, s, i)))
			return 1;
	return 0;
}

/* Series k as datablock $s<k>; a blank line where a point is not finite
 * breaks the line there, as in the text plot. */
static void gp_series_block(FILE *f, const dps_series *s, size_t k)
{
	fprintf(f, "$s%zu << EOD\n", k + 1);
	for (size_t i = 0; i < s->n; i++) {
		double x = at(s->x, s, i), y = at(s->y, s, i);
		if (!isfinite(x) || !isfinite(y)) {
			fputc('\n', f);
			continue;
		}
		put_number(f, x), fputc(' ', f);
		put_number(f, y), fputc('\n', f);
	}
	fputs("EOD\n", f);
}

static void gp_heat_block(FILE *f, const dps_heatmap *h)
{
	fputs("$heat << EOD\n", f);
	for (size_t j = 0; j < h->ny; j++) {
		for (size_t i = 0; i < h->nx; i++) {
			double x, y, z = h->z[j * h->nx + i];
			heatmap_xy(h, i, j, &x, &y);
			put_number(f, x), fputc(' ', f);
			put_number(f, y), fputc(' ', f);
			if (isfinite(z))
				put_number(f, z);
			else
				fputs("NaN", f);
			fputc('\n', f);
		}
		fputc('\n', f);
	}
	fputs("EOD\n", f);
}

static void gp_text(FILE *f, const char *what, const char *s)
{
	if (!s || !*s)
		return;
	fprintf(f, "set %s ", what);
	put_gp_string(f, s);
	fputs(" noenhanced\n", f);
}

/* The fixed ends; both ends when the data alone would give gnuplot an
 * empty range (it warns on stderr and picks its own). */
static void gp_range(FILE *f, const char *axis, double lo, double hi, double dlo, double dhi)
{
	double a = isfinite(lo) ? lo : dlo, b = isfinite(hi) ? hi : dhi, wa = a, wb = b;
	scale_widen(&wa, &wb);
	if (wa != a || wb != b)
		lo = wa, hi = wb;
	if (!isfinite(lo) && !isfinite(hi))
		return;
	fprintf(f, "set %srange [", axis);
	if (isfinite(lo))
		put_number(f, lo);
	fputc(':', f);
	if (isfinite(hi))
		put_number(f, hi);
	fputs("]\n", f);
}

static void gp_series_plot(FILE *f, const dps_series *s, size_t k, int heat)
{
	fprintf(f, "$s%zu using 1:2%s with ", k + 1, heat ? ":(0)" : "");
	switch (s->style) {
	case DPS_STYLE_LINES:
		if (s->marker)
			fprintf(f, "linespoints dt %zu pt %d pi 10", k % 4 + 1, style_marker_gnuplot(s->marker));
		else
			fprintf(f, "lines dt %zu", k % 4 + 1);
		break;
	case DPS_STYLE_POINTS:
		if (s->marker)
			fprintf(f, "points pt %d", style_marker_gnuplot(s->marker));
		else
			fprintf(f, "points pt %zu", k % 6 + 1);
		break;
	case DPS_STYLE_DOTS:
	case DPS_STYLE_DENSITY:
		if (s->marker)
			fprintf(f, "points pt %d ps 0.6", style_marker_gnuplot(s->marker));
		else
			fputs("points pt 7 ps 0.2", f);
		break;
	}
	fprintf(f, " lc rgb \"%s\"", gp_colour(s->colour, k));
	if (heat)
		fputs(" nocontours", f);
	if (s->label && *s->label) {
		fputs(" title ", f);
		put_gp_string(f, s->label);
		fputs(" noenhanced", f);
	} else {
		fputs(" notitle", f);
	}
}

static void gp_levels(FILE *f, const dps_heatmap *h)
{
	if (h->levels && h->nlevels) {
		fputs("set contour base\nset cntrparam levels discrete ", f);
		for (size_t k = 0; k < h->nlevels; k++) {
			if (k)
				fputc(',', f);
			put_number(f, h->levels[k]);
		}
		fputc('\n', f);
	} else if (h->nlevels) {
		fprintf(f, "set contour base\nset cntrparam levels auto %zu\n", h->nlevels);
	}
}

int dps_plot_gnuplot(const dps_plot *p, FILE *f)
{
	const dps_heatmap *h = p->kind == DPS_PLOT_HEATMAP && p->heatmap && p->heatmap->nx
	                       && p->heatmap->ny ? p->heatmap : NULL;
	fputs("# written by dps.  In a window (a gnuplot with qt, wxt or x11): gnuplot -p FILE.  Debian's\n"
	      "# gnuplot-nox has none: gnuplot -e \"set term dumb\" FILE draws it as text, and\n"
	      "# gnuplot -e \"set term pngcairo; set output 'fig.png'\" FILE writes fig.png\n", f);
	for (size_t k = 0; k < p->nseries; k++)
		gp_series_block(f, &p->series[k], k);
	if (h)
		gp_heat_block(f, h);
	gp_text(f, "title", p->title);
	gp_text(f, "xlabel", p->xlabel);
	gp_text(f, "ylabel", p->ylabel);
	double dx0, dx1, dy0, dy1;
	plot_data_bounds(p, &dx0, &dx1, &dy0, &dy1);
	gp_range(f, "x", p->xmin, p->xmax, dx0, dx1);
	gp_range(f, "y", p->ymin, p->ymax, dy0, dy1);
	/* as the text plots: autoscaled data a little clear of the frame (gnuplot
	 * applies offsets to autoscaled ends only), the key over the data
	 * opaque */
	if (!h)
		fputs("set offsets graph 0.03, graph 0.03, graph 0.03, graph 0.03\nset key opaque\n", f);
	else   /* a heatmap fills its box, as in text */
		fputs("set autoscale xfix\nset autoscale yfix\n", f);
	if (p->xlog && !h)
		fputs("set logscale x\nset format x \"%g\"\n", f);
	if (p->ylog && !h)
		fputs("set logscale y\nset format y \"%g\"\n", f);
	if (p->aspect > 0) {
		fputs("set size ratio -", f);
		put_number(f, p->aspect);
		fputc('\n', f);
	}
	for (size_t k = 0; k < p->nhlines; k++) {
		fputs("set arrow from graph 0, first ", f);
		put_number(f, p->hlines[k]);
		fputs(" to graph 1, first ", f);
		put_number(f, p->hlines[k]);
		fputs(" nohead dt 3 lc rgb \"black\"\n", f);
	}
	for (size_t k = 0; k < p->nvlines; k++) {
		fputs("set arrow from first ", f);
		put_number(f, p->vlines[k]);
		fputs(", graph 0 to first ", f);
		put_number(f, p->vlines[k]);
		fputs(", graph 1 nohead dt 3 lc rgb \"black\"\n", f);
	}
	int n = 0;
	if (h) {
		fputs("set view map\nset palette rgb 33,13,10\n", f);
		if (h->zmin < h->zmax) {
			fputs("set cbrange [", f);
			put_number(f, h->zmin);
			fputc(':', f);
			put_number(f, h->zmax);
			fputs("]\n", f);
		}
		gp_levels(f, h);
		fputs("splot $heat using 1:2:3 with pm3d nocontours notitle", f);
		if (h->nlevels)
			fputs(", $heat using 1:2:3 with lines nosurface lc rgb \"black\" notitle", f);
		n = 1;
	} else {
		fputs("plot ", f);
	}
	for (size_t k = 0; k < p->nseries; k++) {
		if (!series_drawable(&p->series[k]))
			continue;
		if (n++)
			fputs(", \\\n     ", f);
		gp_series_plot(f, &p->series[k], k, h != NULL);
	}
	if (n == 0)  /* gnuplot refuses a plot command with nothing in it */
		fputs("NaN notitle", f);
	fputc('\n', f);
	return ferror(f) ? -1 : 0;
}

int dps_plot_write_gnuplot(const dps_plot *p, const char *path)
{
	return write_text(p, path, dps_plot_gnuplot);
}
