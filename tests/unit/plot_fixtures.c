/* plot_fixtures.c: deterministic plots shaped like the paper's figures
 * for the plotting tests; data in static storage, rebuilt on each call. */
#if !defined _XOPEN_SOURCE || _XOPEN_SOURCE < 700  /* M_PI */
#undef _XOPEN_SOURCE
#define _XOPEN_SOURCE 700
#endif
#include <math.h>

#include "plot_fixtures.h"

static dps_plot plot;

/* Two-mode motion, mu = 1, lambda = 4/3 frequencies (Eq. 19). */
static void time_history(void)
{
	enum { N = 301 };
	static double t[N], phi[N], psi[N];
	static dps_series s[2];
	for (int i = 0; i < N; i++) {
		t[i] = 0.1 * i;
		phi[i] = 0.2 * cos(0.80178 * t[i]) + 0.1 * cos(2.1213 * t[i]);
		psi[i] = 0.3 * cos(0.80178 * t[i]) - 0.15 * cos(2.1213 * t[i]);
	}
	dps_series a = {t, phi, N, 0, "φ", DPS_STYLE_LINES, DPS_COLOUR_DEFAULT, 0};
	dps_series b = {t, psi, N, 0, "ψ", DPS_STYLE_LINES, DPS_COLOUR_DEFAULT, 0};
	s[0] = a, s[1] = b;
	plot.title = "time histories";
	plot.xlabel = "τ";
	plot.ylabel = "angle";
	plot.series = s, plot.nseries = 2;
}

/* Thousands of points on nested invariant curves, one orbit per series. */
/* orbits (at most 9) rings of points */
static void section(dps_plot_style style, int orbits)
{
	enum { MAX_ORBITS = 9, PER = 2000 };
	static double x[MAX_ORBITS][PER], y[MAX_ORBITS][PER];
	static dps_series s[MAX_ORBITS];
	static const char *names[MAX_ORBITS] = {"ψ0=0.1", "ψ0=0.2", "ψ0=0.3", "ψ0=0.4", "ψ0=0.5",
	                                        "ψ0=0.6", "ψ0=0.7", "ψ0=0.8", "ψ0=0.9"};
	for (int k = 0; k < orbits; k++) {
		double r = 0.1 * (k + 1);
		for (int i = 0; i < PER; i++) {
			double a = i * 2.399963 * (1 + 0.1 * k);  /* golden-angle steps */
			x[k][i] = r * cos(a) * (1 + 0.3 * r * sin(3 * a));
			y[k][i] = 1.5 * r * sin(a);
		}
		dps_series one = {x[k], y[k], PER, 0, names[k], style, DPS_COLOUR_DEFAULT, 0};
		s[k] = one;
	}
	plot.title = "Poincaré section E = -1.8";
	plot.xlabel = "ψ";
	plot.ylabel = "dψ/dτ";
	plot.series = s, plot.nseries = (size_t)orbits;
}

/* Eq. (8) at rest for mu = lambda = 1, with the levels -1.5, Esep, Es;
 * low: the region -2 < E < -1 around the centre (Fig. 2c), its colour
 * scale fixed to that interval. */
static void energy_map(int low)
{
	enum { NX = 61, NY = 61 };
	static double z[NX * NY];
	static const double levels[3] = {-1.5, -1, 1};
	static dps_heatmap hm;
	for (int j = 0; j < NY; j++)
		for (int i = 0; i < NX; i++) {
			double phi = -M_PI + 2 * M_PI * i / (NX - 1), psi = -M_PI + 2 * M_PI * j / (NY - 1);
			z[j * NX + i] = -1.5 * cos(phi) - 0.5 * cos(psi);
		}
	static const double low_levels[4] = {-1.8, -1.6, -1.4, -1.2};
	dps_heatmap h = {z, NX, NY, -M_PI, M_PI, -M_PI, M_PI, levels, 3, 0, 0, NULL, NULL};
	if (low) {
		h.levels = low_levels, h.nlevels = 4;
		h.zmin = -2, h.zmax = -1;
		plot.xmin = plot.ymin = -1.6;
		plot.xmax = plot.ymax = 1.6;
	}
	hm = h;
	plot.kind = DPS_PLOT_HEATMAP;
	plot.heatmap = &hm;
	plot.title = "E(φ0, ψ0), μ = λ = 1";
	plot.xlabel = "φ0";
	plot.ylabel = "ψ0";
}

/* The two extremes of linear Mode 1 for lambda = 4/3 (ratio 1.5, Eq. 20). */
static void rods(void)
{
	static double x[2][3], y[2][3];
	static dps_series s[4];
	dps_rods_points(0.4, 0.4 * 1.5, 4.0 / 3, x[0], y[0]);
	dps_rods_points(-0.4, -0.4 * 1.5, 4.0 / 3, x[1], y[1]);
	dps_series a = {x[0], y[0], 3, 0, "A1 = 0.4", DPS_STYLE_LINES, DPS_COLOUR_DEFAULT, 0};
	dps_series b = {x[1], y[1], 3, 0, "A1 = -0.4", DPS_STYLE_LINES, DPS_COLOUR_DEFAULT, 0};
	dps_series c = {x[0], y[0], 3, 0, NULL, DPS_STYLE_POINTS, DPS_COLOUR_DEFAULT, 0};
	dps_series d = {x[1], y[1], 3, 0, NULL, DPS_STYLE_POINTS, DPS_COLOUR_DEFAULT, 0};
	s[0] = a, s[1] = b, s[2] = c, s[3] = d;
	dps_rods_frame(&plot, 4.0 / 3);
	plot.title = "mode 1, λ = 4/3";
	plot.series = s, plot.nseries = 4;
}

static void fscan(void)
{
	enum { N = 41 };
	static double a2[N], f[N];
	static dps_series s[2];
	static const double zero = 0;
	for (int i = 0; i < N; i++) {
		a2[i] = -1 + 0.05 * i;
		f[i] = i == 17 || i == 18 ? NAN : 0.3 * sin(2.5 * a2[i]) + 0.05;
	}
	dps_series a = {a2, f, N, 0, "f(A2)", DPS_STYLE_LINES, DPS_COLOUR_DEFAULT, 0};
	dps_series b = {a2, f, N, 0, NULL, DPS_STYLE_POINTS, DPS_COLOUR_DEFAULT, 0};
	s[0] = a, s[1] = b;
	plot.title = "f(A2), A1 = 0.2";
	plot.xlabel = "A2";
	plot.series = s, plot.nseries = 2;
	plot.hlines = &zero, plot.nhlines = 1;
}

static void single_point(void)
{
	static const double x = 0.7, y = -2.5;
	static const dps_series s = {&x, &y, 1, 0, "single", DPS_STYLE_POINTS, DPS_COLOUR_DEFAULT, 0};
	plot.series = &s, plot.nseries = 1;
}

static void all_equal(void)
{
	static const double x[4] = {1, 2, 3, 4}, y[4] = {3, 3, 3, 3};
	static const dps_series s = {x, y, 4, 0, NULL, DPS_STYLE_LINES, DPS_COLOUR_DEFAULT, 0};
	plot.series = &s, plot.nseries = 1;
}

static void log_deviation(void)
{
	enum { N = 21 };
	static double it[N], dev[N], res[N];
	static dps_series s[2];
	for (int i = 0; i < N; i++) {
		it[i] = i;
		dev[i] = pow(10, -2 - 0.5 * i);       /* 1e-2 down to 1e-12 */
		res[i] = i == 10 ? 0 : 3 * pow(10, -1 - 0.4 * i);
	}
	dps_series a = {it, dev, N, 0, "deviation", DPS_STYLE_LINES, DPS_COLOUR_RED, 2};   /* circle */
	dps_series b = {it, res, N, 0, "residual", DPS_STYLE_POINTS, DPS_COLOUR_BLUE, 3};  /* square */
	s[0] = a, s[1] = b;
	plot.title = "shooting";
	plot.xlabel = "iteration";
	plot.series = s, plot.nseries = 2;
	plot.ylog = 1;
}

const dps_plot *plot_fixture(plot_fixture_id id)
{
	dps_plot_init(&plot);
	switch (id) {
	case FIX_TIME_HISTORY: time_history(); break;
	case FIX_SECTION: section(DPS_STYLE_DENSITY, 4); break;
	case FIX_SECTION_DOTS: section(DPS_STYLE_DOTS, 4); break;
	case FIX_SECTION_NINE: section(DPS_STYLE_DOTS, 9); break;
	case FIX_ENERGY_MAP: energy_map(0); break;
	case FIX_ENERGY_MAP_LOW: energy_map(1); break;
	case FIX_RODS: rods(); break;
	case FIX_FSCAN: fscan(); break;
	case FIX_SINGLE_POINT: single_point(); break;
	case FIX_ALL_EQUAL: all_equal(); break;
	case FIX_LOG_DEVIATION: log_deviation(); break;
	case FIX_COUNT: break;
	}
	return &plot;
}
