/* style.c: the series' look (style.h). */
#include <string.h>

#include "ui/style.h"

static const unsigned char series_palette[6] = {
	DPS_COLOUR_RED, DPS_COLOUR_BLUE, DPS_COLOUR_GREEN,
	DPS_COLOUR_MAGENTA, DPS_COLOUR_CYAN, DPS_COLOUR_YELLOW
};
/* By series index: ASCII glyphs (lines, dots and markers alike) and UTF-8
 * markers, ten of each, all distinct, so that the nine orbits of a
 * Poincare section differ. */
#define LOOKS 10
static const wchar_t series_glyph_ascii[LOOKS] = {L'*', L'+', L'o', L'x', L'#', L'%', L'@', L'=', L'$', L'&'};
static const wchar_t series_marker_utf8[LOOKS] = {L'•', L'○', L'×', L'+', L'◇', L'△', L'□', L'▽', L'*', L'■'};
static const unsigned char series_pattern[4] = {0xFF, 0x0F, 0x55, 0x3F};

/* The markers by name: glyph in UTF-8, in ASCII, gnuplot's pointtype
 * (pngcairo's: 1 plus, 2 cross, 3 star, 4 square, 5 box, 6 circle, 7 disc,
 * 8 triangle, 12 diamond). */
static const struct {
	const char *name;
	wchar_t utf8, ascii;
	int gp;
} markers[STYLE_NMARKERS] = {
	{"dot", L'•', L'*', 7}, {"circle", L'○', L'o', 6}, {"square", L'□', L'#', 4}, {"box", L'■', L'%', 5},
	{"triangle", L'△', L'^', 8}, {"diamond", L'◇', L'&', 12}, {"plus", L'+', L'+', 1}, {"cross", L'×', L'x', 2},
	{"star", L'*', L'$', 3}, {"disc", L'●', L'@', 7},
};
const char style_marker_names[] = "dot, circle, square, box, triangle, diamond, plus, cross, star, disc";

int style_marker_parse(const char *name)
{
	for (int k = 0; k < STYLE_NMARKERS; k++)
		if (strcmp(markers[k].name, name) == 0)
			return k + 1;
	return 0;
}

wchar_t style_marker_glyph(int marker, int utf8)
{
	if (marker < 1 || marker > STYLE_NMARKERS)
		return utf8 ? L'•' : L'*';
	return utf8 ? markers[marker - 1].utf8 : markers[marker - 1].ascii;
}

int style_marker_gnuplot(int marker)
{
	return marker >= 1 && marker <= STYLE_NMARKERS ? markers[marker - 1].gp : 7;
}

/* In dps_colour's order from DPS_COLOUR_BLACK. */
static const char *const colour_names[DPS_NCOLOURS - 1] = {
	"black", "red", "green", "yellow", "blue", "magenta", "cyan", "white"
};
const char style_colour_names[] = "red, green, blue, magenta, cyan, yellow, black, white";

int style_colour_parse(const char *name)
{
	for (int k = 0; k < DPS_NCOLOURS - 1; k++)
		if (strcmp(colour_names[k], name) == 0)
			return k + 1;
	return -1;
}

/* Lines are one kind, points another, dots and density a third. */
static int kind_of(dps_plot_style s)
{
	return s == DPS_STYLE_LINES ? 0 : s == DPS_STYLE_POINTS ? 1 : 2;
}

void style_census_take(const dps_plot *p, style_census *census)
{
	census->of_kind[0] = census->of_kind[1] = census->of_kind[2] = 0;
	census->asked = 0;
	for (size_t j = 0; j < p->nseries; j++) {
		census->of_kind[kind_of(p->series[j].style)] += p->series[j].n > 0;
		if (p->series[j].marker >= 1 && p->series[j].marker <= STYLE_NMARKERS)
			census->asked |= 1u << p->series[j].marker;
	}
}

/* Whether glyph g is a marker some series asked for. */
static int asked_for(const style_census *census, wchar_t g, int utf8)
{
	for (int m = 1; m <= STYLE_NMARKERS; m++)
		if ((census->asked >> m & 1) && style_marker_glyph(m, utf8) == g)
			return 1;
	return 0;
}

void style_look(const dps_plot *p, const style_census *census, size_t k, int utf8, int colour,
                series_look *look)
{
	const dps_series *s = &p->series[k];
	/* another series with points is drawn the same kind of way */
	int twin = census->of_kind[kind_of(s->style)] > (s->n > 0);
	look->colour = s->colour > DPS_COLOUR_DEFAULT && s->colour < DPS_NCOLOURS
	               ? (unsigned char)s->colour : series_palette[k % 6];
	/* the glyph of its place, or the next one no series asked for */
	size_t g = k % LOOKS;
	for (int tries = 0; census->asked && !s->marker && tries < LOOKS; tries++, g = (g + 1) % LOOKS)
		if (!asked_for(census, utf8 ? series_marker_utf8[g] : series_glyph_ascii[g], utf8))
			break;
	look->line_glyph = series_glyph_ascii[g];
	look->pattern = utf8 ? series_pattern[k % 4] : 0xFF;
	look->marker = utf8 ? series_marker_utf8[g] : series_glyph_ascii[g];
	if (s->marker) {   /* a marker asked for is drawn, in colour too */
		look->marker = style_marker_glyph(s->marker, utf8);
		look->marks = s->style == DPS_STYLE_LINES ? MARKS_SPACED : MARKS_EVERY;
	} else if (s->style == DPS_STYLE_POINTS)
		look->marks = MARKS_EVERY;
	else if (colour || !twin)
		look->marks = MARKS_NONE;
	else if (!utf8 && (s->style == DPS_STYLE_LINES || s->style == DPS_STYLE_DOTS))
		look->marks = MARKS_NONE;   /* the glyph tells them apart */
	else
		look->marks = s->style == DPS_STYLE_LINES ? MARKS_SPACED : MARKS_EVERY;
}
