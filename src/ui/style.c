/* style.c: the series' look by index (style.h). */
#include "ui/style.h"

static const unsigned char series_palette[6] = {
	DPS_COLOUR_RED, DPS_COLOUR_BLUE, DPS_COLOUR_GREEN,
	DPS_COLOUR_MAGENTA, DPS_COLOUR_CYAN, DPS_COLOUR_YELLOW
};
static const wchar_t series_glyph_ascii[8] = {L'*', L'+', L'o', L'x', L'#', L'%', L'@', L'='};
static const wchar_t series_marker_utf8[6] = {L'•', L'○', L'×', L'+', L'◇', L'△'};
static const unsigned char series_pattern[4] = {0xFF, 0x0F, 0x55, 0x3F};

unsigned char style_colour(const dps_series *s, size_t k)
{
	return s->colour > DPS_COLOUR_DEFAULT && s->colour < DPS_NCOLOURS
	       ? (unsigned char)s->colour : series_palette[k % 6];
}

wchar_t style_line_glyph(size_t k)
{
	return series_glyph_ascii[k % 8];
}

wchar_t style_marker(size_t k, int utf8)
{
	return utf8 ? series_marker_utf8[k % 6] : series_glyph_ascii[k % 8];
}

unsigned char style_pattern(size_t k, int utf8)
{
	return utf8 ? series_pattern[k % 4] : 0xFF;
}
