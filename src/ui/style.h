/* style.h: how series k of a plot looks: its colour, the glyph of its
 * ASCII lines, its dash pattern and its marker, picked from its index so
 * that a plot reads in colour, in monochrome (on paper) and in ASCII.
 * Internal to the plotting core. */
#ifndef DPS_STYLE_H
#define DPS_STYLE_H

#include <stddef.h>
#include <wchar.h>

#include "ui/plot.h"

typedef enum {
	MARKS_NONE = 0,   /* no markers on the line or the dots */
	MARKS_SPACED,     /* on a line, one every few cells along it */
	MARKS_EVERY       /* at every point: style points, or dots and density
	                   * drawn as shapes */
} style_marks;

typedef struct {
	unsigned char colour;   /* dps_colour, for colour output */
	wchar_t line_glyph;     /* an ASCII line's glyph (and an ASCII dot's) */
	unsigned char pattern;  /* on/off pattern of 8 pixels of a braille line */
	wchar_t marker;         /* the marker glyph */
	style_marks marks;
} series_look;

/* The markers a series may be given (marker="circle"): 1 .. STYLE_NMARKERS
 * in series.marker; 0 for none given. */
#define STYLE_NMARKERS 10
/* The marker named, or 0 when there is none of that name. */
int style_marker_parse(const char *name);
/* Its glyph in UTF-8 or ASCII, and gnuplot's pointtype for it. */
wchar_t style_marker_glyph(int marker, int utf8);
int style_marker_gnuplot(int marker);
/* The names, "dot, circle, ...", for messages and help. */
extern const char style_marker_names[];
/* The colour named (red, green, blue ...), or -1. */
int style_colour_parse(const char *name);
extern const char style_colour_names[];

/* How many series of a plot have points, of each kind (lines; points;
 * dots and density): taken once per plot, so that each look is O(1). */
typedef struct {
	size_t of_kind[3];
	unsigned asked;   /* bit m: marker m was asked for by a series (marker=) */
} style_census;

void style_census_take(const dps_plot *p, style_census *census);

/* The look of series k of p in UTF-8 or ASCII, in colour or not.  Without
 * colour, when another series of the same kind (lines; dots and density)
 * would look the same, braille lines get spaced markers and braille dots
 * or density get the series' marker at every point (ASCII lines and dots
 * have a glyph of their own already). */
void style_look(const dps_plot *p, const style_census *census, size_t k, int utf8, int colour,
                series_look *look);

#endif
