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

#include "plot_fixtures.h"

static int failures;

static char *render(const dps_plot *p, int w, int h, int utf8, int colour, size_t *len)
{
	char *buf = NULL;
	FILE *f = open_memstream(&buf, len);
	dps_render_opts o;
	dps_render_opts_init(&o);
	o.width = w, o.height = h, o.utf8 = utf8, o.colour = colour;
	if (!f || dps_plot_print(p, &o, f) < 0) {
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

int main(void)
{
	static const struct {
		const char *name;
		plot_fixture_id id;
		int w, h, utf8, colour;
	} cases[] = {
		{"lines_utf8", FIX_TIME_HISTORY, 72, 20, 1, 0},
		{"lines_utf8_ansi", FIX_TIME_HISTORY, 72, 20, 1, 1},
		{"lines_ascii", FIX_TIME_HISTORY, 72, 20, 0, 0},
		{"density_utf8", FIX_SECTION, 64, 22, 1, 0},
		{"density_ascii", FIX_SECTION, 64, 22, 0, 0},
		{"dots_utf8_ansi", FIX_SECTION_DOTS, 64, 22, 1, 1},
		{"heatmap_utf8_ansi", FIX_ENERGY_MAP, 72, 24, 1, 1},
		{"heatmap_utf8", FIX_ENERGY_MAP, 72, 24, 1, 0},
		{"heatmap_ascii", FIX_ENERGY_MAP, 72, 24, 0, 0},
		{"heatmap_low_utf8_ansi", FIX_ENERGY_MAP_LOW, 72, 24, 1, 1},
		{"heatmap_low_utf8", FIX_ENERGY_MAP_LOW, 72, 24, 1, 0},
		{"rods_utf8", FIX_RODS, 60, 24, 1, 0},
		{"rods_ascii", FIX_RODS, 60, 24, 0, 0},
		{"fscan_utf8", FIX_FSCAN, 60, 16, 1, 0},
		{"single_point_ascii", FIX_SINGLE_POINT, 40, 10, 0, 0},
		{"all_equal_utf8", FIX_ALL_EQUAL, 40, 10, 1, 0},
	};
	/* The printer does not depend on the locale; set it anyway so a
	 * regression that starts to would still pass the same everywhere. */
	setlocale(LC_CTYPE, "C.UTF-8");
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
		golden(cases[i].name, plot_fixture(cases[i].id), cases[i].w, cases[i].h,
		       cases[i].utf8, cases[i].colour);
	return failures ? 1 : 0;
}
