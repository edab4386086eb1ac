/* canvas.h: the pixel layers under a plot area: braille dots (2x4 per
 * cell, or 1x1 with one ASCII glyph per series), marker glyphs, hit counts
 * for density plots and a 1x2 half-block colour layer for heatmaps, and
 * their composition into grid cells.  Internal to the plotting core. */
#ifndef DPS_CANVAS_H
#define DPS_CANVAS_H

#include "ui/plot.h"

typedef struct {
	int w, h;             /* cells */
	int sx, sy;           /* pixels per cell: 2x4 (braille) or 1x1 (ASCII) */
	int utf8;
	unsigned char *dots;  /* braille bits per cell */
	wchar_t *glyph;       /* ASCII line glyph per cell (utf8 == 0) */
	unsigned char *line_colour;
	wchar_t *mark;        /* point markers */
	unsigned char *mark_colour;
	unsigned *count;      /* density hits */
	unsigned char *count_colour;
	signed char *heat;    /* 2 per cell (upper, lower): level, -1 = none */
	unsigned char *grid;  /* a grid dot, shown where nothing else is */
} canvas;

/* 0, or -1 on no memory (canvas_free is still safe). */
int canvas_init(canvas *c, int w, int h, int utf8);
void canvas_free(canvas *c);

/* A line drawing pen: colour, ASCII glyph, and an 8-pixel on/off pattern
 * (bit k set = pixel k of every 8 drawn) whose phase runs on along a
 * polyline so dashes stay even across segments.  Start it zeroed apart
 * from colour, glyph and pattern. */
typedef struct {
	unsigned char colour;
	wchar_t glyph;
	unsigned char pattern;
	unsigned phase;
	int drawn, last_x, last_y;  /* last pixel, not drawn twice */
} canvas_pen;

/* Pixel (px, py), 0,0 top-left; outside is ignored. */
void canvas_pixel(canvas *c, int px, int py, canvas_pen *pen);
/* The segment between two points in pixel coordinates, clipped to the
 * canvas (Liang-Barsky) and rasterised with Bresenham. */
void canvas_line(canvas *c, double x0, double y0, double x1, double y1, canvas_pen *pen);
void canvas_mark(canvas *c, int cx, int cy, wchar_t ch, unsigned char colour);
void canvas_hit(canvas *c, int cx, int cy, unsigned char colour);
/* A grid dot in cell (cx, cy): under everything else, its own glyph
 * (a middle dot, '.' in ASCII), faint, so it is never read as data. */
void canvas_grid(canvas *c, int cx, int cy);
/* Heat pixel: cx, half-row hy in [0, 2h); level >= 0. */
void canvas_heat(canvas *c, int cx, int hy, int level);

/* Colour of heat level k of nlevels for colour output. */
unsigned char canvas_heat_colour(int level, int nlevels);
/* Shade glyph of a fraction in (0, 1] (" ░▒▓█" or ASCII " .:=#"). */
wchar_t canvas_shade(double frac, int utf8);

/* Compose into g at (x0, y0): markers over lines over density over heat
 * over grid dots. */
void canvas_compose(const canvas *c, dps_grid *g, int x0, int y0, int colour, int nheat);

#endif
