/* style.c: the series' look (style.h). */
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

/* Lines are one kind, points another, dots and density a third. */
static int kind_of(dps_plot_style s)
{
	return s == DPS_STYLE_LINES ? 0 : s == DPS_STYLE_POINTS ? 1 : 2;
}

void style_census_take(const dps_plot *p, style_census *census)
{
	census->of_kind[0] = census->of_kind[1] = census->of_kind[2] = 0;
	for (size_t j = 0; j < p->nseries; j++)
		census->of_kind[kind_of(p->series[j].style)] += p->series[j].n > 0;
}

void style_look(const dps_plot *p, const style_census *census, size_t k, int utf8, int colour,
                series_look *look)
{
	const dps_series *s = &p->series[k];
	/* another series with points is drawn the same kind of way */
	int twin = census->of_kind[kind_of(s->style)] > (s->n > 0);
	look->colour = s->colour > DPS_COLOUR_DEFAULT && s->colour < DPS_NCOLOURS
	               ? (unsigned char)s->colour : series_palette[k % 6];
	look->line_glyph = series_glyph_ascii[k % LOOKS];
	look->pattern = utf8 ? series_pattern[k % 4] : 0xFF;
	look->marker = utf8 ? series_marker_utf8[k % LOOKS] : series_glyph_ascii[k % LOOKS];
	if (s->style == DPS_STYLE_POINTS)
		look->marks = MARKS_EVERY;
	else if (colour || !twin)
		look->marks = MARKS_NONE;
	else if (!utf8 && (s->style == DPS_STYLE_LINES || s->style == DPS_STYLE_DOTS))
		look->marks = MARKS_NONE;   /* the glyph tells them apart */
	else
		look->marks = s->style == DPS_STYLE_LINES ? MARKS_SPACED : MARKS_EVERY;
}
