/* style.h: how series k looks: its colour, its ASCII line glyph, its
 * marker and its dash pattern, picked from the series' index so that a
 * plot still reads in monochrome and in ASCII.  Internal to the plotting
 * core. */
#ifndef DPS_STYLE_H
#define DPS_STYLE_H

#include <stddef.h>
#include <wchar.h>

#include "ui/plot.h"

unsigned char style_colour(const dps_series *s, size_t k);
/* The glyph an ASCII line of series k is drawn with. */
wchar_t style_line_glyph(size_t k);
/* The marker of series k's points. */
wchar_t style_marker(size_t k, int utf8);
/* The on/off pattern of 8 pixels series k's lines are drawn with. */
unsigned char style_pattern(size_t k, int utf8);

#endif
