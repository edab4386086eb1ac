/* plot_golden_test.c: the canvas and the text printer against golden text files
 * (tests/unit/golden/NAME.txt) at fixed sizes, UTF-8 and ASCII, with and
 * without colour.  DPS_GOLDEN_UPDATE=1 rewrites the files instead. */
#if !defined _XOPEN_SOURCE || _XOPEN_SOURCE < 700  /* open_memstream, M_PI */
#undef _XOPEN_SOURCE
#define _XOPEN_SOURCE 700
#endif
#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ui/plot.h"

static int failures;

static char *render(const dps_plot *p, int w, int h, int utf8, int colour, size_t *len)
{
	char *buf = NULL;
	FILE *f = open_memstream(&buf, len);
	dps_render_opts o;
	dps_render_opts_init(&o);
	o.width = w, o.height = h, o.utf8 = utf8, o.colour = colour;
	if (!f || dps_plot_print(p, &o, f, colour) < 0) {
		fprintf(stderr, "render failed\n");
		exit(1);
	}
	fclose(f);
	return buf;
}

static void golden(const char *name, const dps_plot *p, int w, int h, int utf8, int colour)
{
	size_t len;
	char *got = render(p, w, h, utf8, colour, &len);
	const char *srcdir = getenv("srcdir") ? getenv("srcdir") : ".";
	char path[512];
	snprintf(path, sizeof path, "%s/tests/unit/golden/%s.txt", srcdir, name);
	if (getenv("DPS_GOLDEN_UPDATE")) {
		FILE *f = fopen(path, "w");
		if (!f || fwrite(got, 1, len, f) != len || fclose(f) != 0) {
			perror(path);
			exit(1);
		}
		free(got);
		return;
	}
	FILE *f = fopen(path, "r");
	char *want = calloc(len + 2, 1);
	size_t n = f ? fread(want, 1, len + 1, f) : 0;
	if (f)
		fclose(f);
	if (n != len || memcmp(want, got, len) != 0) {
		char out[512];
		snprintf(out, sizeof out, "%s.out", name);
		FILE *o = fopen(out, "w");
		if (o) {
			fwrite(got, 1, len, o);
			fclose(o);
		}
		fprintf(stderr, "FAIL %s: output differs from %s (got it in %s)\n", name, path, out);
		failures++;
	}
	free(want);
	free(got);
}

/* Time histories like Fig. 8: phi(tau), psi(tau) of a two-mode motion. */
static void case_time_history(void)
{
	enum { N = 301 };
	static double t[N], phi[N], psi[N];
	for (int i = 0; i < N; i++) {
		t[i] = 0.1 * i;
		phi[i] = 0.2 * cos(0.80178 * t[i]) + 0.1 * cos(2.1213 * t[i]);
		psi[i] = 0.3 * cos(0.80178 * t[i]) - 0.15 * cos(2.1213 * t[i]);
	}
	dps_series s[2] = {
		{t, phi, N, 0, "φ", DPS_STYLE_LINES, DPS_COLOUR_DEFAULT},
		{t, psi, N, 0, "ψ", DPS_STYLE_LINES, DPS_COLOUR_DEFAULT},
	};
	dps_plot p;
	dps_plot_init(&p);
	p.title = "time histories";
	p.xlabel = "τ";
	p.ylabel = "angle";
	p.series = s, p.nseries = 2;
	golden("lines_utf8", &p, 72, 20, 1, 0);
	golden("lines_utf8_ansi", &p, 72, 20, 1, 1);
	golden("lines_ascii", &p, 72, 20, 0, 0);
}

/* A Poincaré-like section: thousands of points on nested invariant curves
 * (one orbit per series) shown as a density and as coloured dots. */
static void case_section(void)
{
	enum { ORBITS = 4, PER = 2000 };
	static double x[ORBITS][PER], y[ORBITS][PER];
	dps_series s[ORBITS];
	static const char *names[ORBITS] = {"ψ0=0.1", "ψ0=0.2", "ψ0=0.3", "ψ0=0.4"};
	for (int k = 0; k < ORBITS; k++) {
		double r = 0.1 * (k + 1);
		for (int i = 0; i < PER; i++) {
			double a = i * 2.399963 * (1 + 0.1 * k);  /* golden-angle steps */
			x[k][i] = r * cos(a) * (1 + 0.3 * r * sin(3 * a));
			y[k][i] = 1.5 * r * sin(a);
		}
		dps_series one = {x[k], y[k], PER, 0, names[k], DPS_STYLE_DENSITY, DPS_COLOUR_DEFAULT};
		s[k] = one;
	}
	dps_plot p;
	dps_plot_init(&p);
	p.title = "Poincaré section E = -1.8";
	p.xlabel = "ψ";
	p.ylabel = "dψ/dτ";
	p.series = s, p.nseries = ORBITS;
	golden("density_utf8", &p, 64, 22, 1, 0);
	golden("density_ascii", &p, 64, 22, 0, 0);
	for (int k = 0; k < ORBITS; k++)
		s[k].style = DPS_STYLE_DOTS;
	golden("dots_utf8_ansi", &p, 64, 22, 1, 1);
}

/* The energy map of Fig. 2b: Eq. (8) for mu = lambda = 1 with the levels
 * Emin..Emax = -2, -1, 1, 2 as contours. */
static void case_energy_map(void)
{
	enum { NX = 61, NY = 61 };
	static double z[NX * NY];
	for (int j = 0; j < NY; j++)
		for (int i = 0; i < NX; i++) {
			double phi = -M_PI + 2 * M_PI * i / (NX - 1), psi = -M_PI + 2 * M_PI * j / (NY - 1);
			z[j * NX + i] = -1.5 * cos(phi) - 0.5 * cos(psi);
		}
	static const double levels[3] = {-1.5, -1, 1};
	dps_heatmap hm = {z, NX, NY, -M_PI, M_PI, -M_PI, M_PI, levels, 3};
	dps_plot p;
	dps_plot_init(&p);
	p.kind = DPS_PLOT_HEATMAP;
	p.heatmap = &hm;
	p.title = "E(φ0, ψ0), μ = λ = 1";
	p.xlabel = "φ0";
	p.ylabel = "ψ0";
	golden("heatmap_utf8_ansi", &p, 72, 24, 1, 1);
	golden("heatmap_utf8", &p, 72, 24, 1, 0);
	golden("heatmap_ascii", &p, 72, 24, 0, 0);
}

/* Mode shapes (Fig. 7): the rods at the two extremes of linear Mode 1. */
static void case_rods(void)
{
	static double x[2][3], y[2][3];
	dps_rods_points(0.4, 0.4 * 1.5, 4.0 / 3, x[0], y[0]);
	dps_rods_points(-0.4, -0.4 * 1.5, 4.0 / 3, x[1], y[1]);
	dps_series s[4] = {
		{x[0], y[0], 3, 0, "A1 = 0.4", DPS_STYLE_LINES, DPS_COLOUR_DEFAULT},
		{x[1], y[1], 3, 0, "A1 = -0.4", DPS_STYLE_LINES, DPS_COLOUR_DEFAULT},
		{x[0], y[0], 3, 0, NULL, DPS_STYLE_POINTS, DPS_COLOUR_DEFAULT},
		{x[1], y[1], 3, 0, NULL, DPS_STYLE_POINTS, DPS_COLOUR_DEFAULT},
	};
	dps_plot p;
	dps_plot_init(&p);
	dps_rods_frame(&p, 4.0 / 3);
	p.title = "mode 1, λ = 4/3";
	p.series = s, p.nseries = 4;
	golden("rods_utf8", &p, 60, 24, 1, 0);
	golden("rods_ascii", &p, 60, 24, 0, 0);
}

/* f(A2) as in Fig. 4 with the zero line, a nan gap and points over lines;
 * then the degenerate inputs: a single point, all-equal values. */
static void case_edges(void)
{
	enum { N = 41 };
	static double a2[N], f[N];
	for (int i = 0; i < N; i++) {
		a2[i] = -1 + 0.05 * i;
		f[i] = i == 17 || i == 18 ? NAN : 0.3 * sin(2.5 * a2[i]) + 0.05;
	}
	dps_series s[2] = {
		{a2, f, N, 0, "f(A2)", DPS_STYLE_LINES, DPS_COLOUR_DEFAULT},
		{a2, f, N, 0, NULL, DPS_STYLE_POINTS, DPS_COLOUR_DEFAULT},
	};
	static const double zero = 0;
	dps_plot p;
	dps_plot_init(&p);
	p.title = "f(A2), A1 = 0.2";
	p.xlabel = "A2";
	p.series = s, p.nseries = 2;
	p.hlines = &zero, p.nhlines = 1;
	golden("fscan_utf8", &p, 60, 16, 1, 0);

	static const double one_x = 0.7, one_y = -2.5;
	dps_series one = {&one_x, &one_y, 1, 0, "single", DPS_STYLE_POINTS, DPS_COLOUR_DEFAULT};
	dps_plot_init(&p);
	p.series = &one, p.nseries = 1;
	golden("single_point_ascii", &p, 40, 10, 0, 0);

	static const double eq_x[4] = {1, 2, 3, 4}, eq_y[4] = {3, 3, 3, 3};
	dps_series flat = {eq_x, eq_y, 4, 0, NULL, DPS_STYLE_LINES, DPS_COLOUR_DEFAULT};
	p.series = &flat;
	golden("all_equal_utf8", &p, 40, 10, 1, 0);
}

int main(void)
{
	setlocale(LC_CTYPE, "C.UTF-8");
	case_time_history();
	case_section();
	case_energy_map();
	case_rods();
	case_edges();
	return failures ? 1 : 0;
}
