/* plot_golden_test.c: the canvas and the text printer against golden text files
 * (tests/unit/golden/NAME.txt) at fixed sizes, UTF-8 and ASCII, with and
 * without colour.  DPS_GOLDEN_UPDATE=1 rewrites the files instead. */
#if !defined _XOPEN_SOURCE || _XOPEN_SOURCE < 700  /* open_memstream */
#undef _XOPEN_SOURCE
#define _XOPEN_SOURCE 700
#endif
#include <locale.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <wchar.h>

#include "plot_fixtures.h"

static int failures;

static char *render(const dps_plot *p, int w, int h, int utf8, int colour, int grid, size_t *len)
{
	char *buf = NULL;
	FILE *f = open_memstream(&buf, len);
	dps_render_opts o;
	dps_render_opts_init(&o);
	o.width = w, o.height = h, o.utf8 = utf8, o.colour = colour, o.grid = grid;
	if (!f || dps_plot_print(p, &o, f) < 0) {
		fprintf(stderr, "render failed\n");
		exit(1);
	}
	fclose(f);
	return buf;
}

static void golden(const char *name, const dps_plot *p, int w, int h, int utf8, int colour, int grid)
{
	size_t len;
	char *got = render(p, w, h, utf8, colour, grid, &len);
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

/* Without colour, each labelled series of p has its own mark in the
 * legend (the middle of the sample before each label, which starts with
 * prefix), and no mark is blank: so a printed plot tells them apart. */
static void distinct_marks(const char *name, const dps_plot *p, int utf8, const char *prefix)
{
	size_t len;
	char *got = render(p, 64, 22, utf8, 0, 0, &len);
	wchar_t text[8192], want[64], marks[64];
	size_t n = 0, wl = mbstowcs(want, prefix, 64);
	if (!got || mbstowcs(text, got, 8192) >= 8192 || wl >= 64) {
		fprintf(stderr, "FAIL %s: cannot render or read\n", name);
		failures++;
		free(got);
		return;
	}
	for (const wchar_t *at = text; (at = wcsstr(at, want)) && n < 64; at += wl)
		marks[n++] = at - text >= 3 ? at[-3] : L' ';
	size_t labelled = 0;
	for (size_t k = 0; k < p->nseries; k++)
		labelled += p->series[k].label && *p->series[k].label;
	int ok = n == labelled && n > 1;
	for (size_t i = 0; i < n; i++) {
		ok &= marks[i] != L' ';
		for (size_t j = 0; j < i; j++)
			ok &= marks[i] != marks[j];
	}
	if (!ok) {
		fprintf(stderr, "FAIL %s: %zu legend entries for %zu labelled series, marks \"%.*ls\" (want all distinct)\n",
		        name, n, labelled, (int)n, marks);
		failures++;
	}
	free(got);
}

int main(void)
{
	static const struct {
		const char *name;
		plot_fixture_id id;
		int w, h, utf8, colour, grid;
	} cases[] = {
		{"lines_utf8", FIX_TIME_HISTORY, 72, 20, 1, 0, 0},
		{"lines_utf8_ansi", FIX_TIME_HISTORY, 72, 20, 1, 1, 0},
		{"lines_ascii", FIX_TIME_HISTORY, 72, 20, 0, 0, 0},
		{"density_utf8", FIX_SECTION, 64, 22, 1, 0, 0},
		{"density_ascii", FIX_SECTION, 64, 22, 0, 0, 0},
		{"dots_utf8_ansi", FIX_SECTION_DOTS, 64, 22, 1, 1, 0},
		{"section9_utf8", FIX_SECTION_NINE, 64, 22, 1, 0, 0},
		{"section9_ascii", FIX_SECTION_NINE, 64, 22, 0, 0, 0},
		{"heatmap_utf8_ansi", FIX_ENERGY_MAP, 72, 24, 1, 1, 0},
		{"heatmap_utf8", FIX_ENERGY_MAP, 72, 24, 1, 0, 0},
		{"heatmap_ascii", FIX_ENERGY_MAP, 72, 24, 0, 0, 0},
		{"heatmap_low_utf8_ansi", FIX_ENERGY_MAP_LOW, 72, 24, 1, 1, 0},
		{"heatmap_low_utf8", FIX_ENERGY_MAP_LOW, 72, 24, 1, 0, 0},
		{"rods_utf8", FIX_RODS, 60, 24, 1, 0, 0},
		{"rods_ascii", FIX_RODS, 60, 24, 0, 0, 0},
		{"fscan_utf8", FIX_FSCAN, 60, 16, 1, 0, 0},
		{"single_point_ascii", FIX_SINGLE_POINT, 40, 10, 0, 0, 0},
		{"all_equal_utf8", FIX_ALL_EQUAL, 40, 10, 1, 0, 0},
		/* the grid's faint dots, not braille; the data over them */
		{"grid_utf8", FIX_TIME_HISTORY, 72, 20, 1, 0, 1},
		{"grid_utf8_ansi", FIX_TIME_HISTORY, 72, 20, 1, 1, 1},
		{"grid_ascii", FIX_TIME_HISTORY, 72, 20, 0, 0, 1},
		/* narrow: ticks inside the data's range, the legend off the data */
		{"lines_narrow_utf8", FIX_TIME_HISTORY, 40, 14, 1, 0, 0},
		{"lines_narrow30_utf8", FIX_TIME_HISTORY, 30, 12, 1, 0, 0},
		/* a log y axis (1e-12 .. 1e-2), markers asked for, colours given */
		{"log_utf8", FIX_LOG_DEVIATION, 64, 20, 1, 0, 0},
		{"log_ascii", FIX_LOG_DEVIATION, 64, 20, 0, 0, 0},
		{"log_utf8_ansi", FIX_LOG_DEVIATION, 64, 20, 1, 1, 0},
	};
	/* The printer does not depend on the locale; set it anyway so a
	 * regression that starts to would still pass the same everywhere. */
	setlocale(LC_CTYPE, "C.UTF-8");
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
		golden(cases[i].name, plot_fixture(cases[i].id), cases[i].w, cases[i].h,
		       cases[i].utf8, cases[i].colour, cases[i].grid);
	distinct_marks("section9_utf8 marks", plot_fixture(FIX_SECTION_NINE), 1, "ψ0=");
	distinct_marks("section9_ascii marks", plot_fixture(FIX_SECTION_NINE), 0, "psi0=");
	distinct_marks("density_utf8 marks", plot_fixture(FIX_SECTION), 1, "ψ0=");
	distinct_marks("rods_utf8 marks", plot_fixture(FIX_RODS), 1, "A1 = ");
	/* markers asked for (dot, circle) are not given to the other series */
	static const double x[3] = {0, 1, 2}, y[4][3] = {{0, 1, 2}, {1, 2, 3}, {2, 3, 4}, {3, 4, 5}};
	dps_series asked[4] = {
		{x, y[0], 3, 0, "line 1", DPS_STYLE_LINES, DPS_COLOUR_DEFAULT, 1},
		{x, y[1], 3, 0, "line 2", DPS_STYLE_LINES, DPS_COLOUR_DEFAULT, 0},
		{x, y[2], 3, 0, "line 3", DPS_STYLE_LINES, DPS_COLOUR_DEFAULT, 2},
		{x, y[3], 3, 0, "line 4", DPS_STYLE_LINES, DPS_COLOUR_DEFAULT, 0},
	};
	dps_plot mixed;
	dps_plot_init(&mixed);
	mixed.series = asked, mixed.nseries = 4;
	distinct_marks("asked markers utf8", &mixed, 1, "line ");
	distinct_marks("asked markers ascii", &mixed, 0, "line ");
	return failures ? 1 : 0;
}
