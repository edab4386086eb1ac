/* headless_viewer.h: the fuzz harness's stand-in for the ncurses viewer
 * (it defines dps_view_plot and dps_view_animate of ui/viewer.h). */
#ifndef DPS_HEADLESS_VIEWER_H
#define DPS_HEADLESS_VIEWER_H

#include <stddef.h>
#include <stdio.h>

/* Before each input: where the views are printed, and the key script the
 * viewers of this input read in turn (see fuzz/README). */
void headless_viewer_start(FILE *sink, const unsigned char *keys, size_t n);

#endif
