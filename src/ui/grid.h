/* grid.h: allocating a dps_grid and putting glyphs and UTF-8 text on it
 * (one cell per code point).  Internal to the plotting core. */
#ifndef DPS_GRID_H
#define DPS_GRID_H

#include "ui/plot.h"

/* All blanks; 0, or -1 on no memory. */
int grid_alloc(dps_grid *g, int w, int h);
/* Outside the grid is ignored. */
void grid_put(dps_grid *g, int x, int y, wchar_t ch, unsigned char fg, unsigned char attr);
/* Cells the UTF-8 string s takes (in ASCII: phi for φ, ? for the unknown). */
int grid_text_width(const char *s, int utf8);
/* s at (x, y); returns its width. */
int grid_text(dps_grid *g, int x, int y, const char *s, int utf8, unsigned char fg, unsigned char attr);

#endif
