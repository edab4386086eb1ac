/* grid.h: allocating a dps_grid and putting glyphs and UTF-8 text on it
 * (one cell per code point).  Internal to the plotting core. */
#ifndef DPS_GRID_H
#define DPS_GRID_H

#include <stdio.h>

#include "ui/plot.h"

/* All blanks; 0, or -1 on no memory. */
int grid_alloc(dps_grid *g, int w, int h);
/* Outside the grid is ignored. */
void grid_put(dps_grid *g, int x, int y, wchar_t ch, unsigned char fg, unsigned char attr);
/* Cells the UTF-8 string s takes (in ASCII: phi for φ, ? for the unknown). */
int grid_text_width(const char *s, int utf8);
/* s at (x, y); returns its width. */
int grid_text(dps_grid *g, int x, int y, const char *s, int utf8, unsigned char fg, unsigned char attr);

/* UTF-8, decoded and encoded here so that nothing depends on the process
 * locale.  The next code point of s (advanced); U+FFFD for a malformed,
 * overlong or surrogate sequence. */
wchar_t grid_utf8_next(const unsigned char **s);
/* One code point to f; 0, or -1 on a write error. */
int grid_utf8_put(FILE *f, wchar_t wc);
/* How a control character (C0, DEL, C1) of a label is shown: \n, \t,
 * \r or \xHH in out, and 1; 0 for a character shown as itself. */
int grid_escape(wchar_t ch, char out[8]);

#endif
