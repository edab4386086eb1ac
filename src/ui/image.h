/* image.h: a plot as an image file (.png, .svg, .pdf), drawn by gnuplot
 * (Debian's gnuplot-nox has the cairo terminals) and written through
 * lang's one writer of files (outfile.h). */
#ifndef DPS_IMAGE_H
#define DPS_IMAGE_H

#include <stddef.h>

#include "ui/plot.h"

/* The gnuplot terminal for an image of this name (by its extension, any
 * case), or NULL when it is not one. */
const char *dps_image_terminal(const char *path);

/* Why path is no name for export= (NULL when it is one): an image format
 * dps does not draw (.jpg, .gif, .eps ...: it would get a gnuplot script
 * under that name), or an image ending with no name before it. */
const char *dps_image_misnamed(const char *path);

/* p drawn into the image path names: 0, or -1 with why filled (gnuplot
 * missing, naming its package; gnuplot's own first complaint; the
 * writer's reason), the old file left as it was. */
int dps_plot_write_image(const dps_plot *p, const char *path, char *why, size_t nwhy);

#endif
