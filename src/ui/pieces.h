/* pieces.h: the plot pieces as language values: a series (from series()
 * or rods()) and a heatmap (from heatmap()), the objects plot and animate
 * take; and the list of numbers both pieces are made from. */
#ifndef DPS_PIECES_H
#define DPS_PIECES_H

#include "lang/command.h"
#include "ui/plot.h"

/* A new series value owning x and y (malloc'd, n points; freed here on
 * failure); label NULL or "" for none.  VNONE when out of memory. */
value piece_series_new(double *x, double *y, size_t n, const char *label, dps_plot_style style);
/* Give series v its own colour and marker (0: picked from its index). */
void piece_series_look(value v, dps_colour colour, int marker);
/* A new heatmap value owning h's z and levels (malloc'd, freed here on
 * failure).  VNONE when out of memory. */
value piece_heatmap_new(const dps_heatmap *h);

/* v as a series to draw, its arrays borrowed from v: 0, or -1 when v is
 * not a series. */
int piece_series(value v, dps_series *out);
/* v's heatmap, borrowed, or NULL when v is not one. */
const dps_heatmap *piece_heatmap(value v);

/* A number or a list of numbers (as a list of one) as a malloc'd array of
 * *n; 0, or -1 after an error of c's at loc. */
int piece_numbers(dps_call *c, dps_loc loc, value v, double **out, size_t *n);

#endif
