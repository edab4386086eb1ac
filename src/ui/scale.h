/* scale.h: a data interval laid onto cells, total over the doubles: the
 * drawable interval made from any two numbers, and positions in it that
 * never overflow, even for an interval as wide as [-DBL_MAX, DBL_MAX].
 * Internal to the plotting core. */
#ifndef DPS_SCALE_H
#define DPS_SCALE_H

/* Whether [lo, hi] can be drawn as it is: finite, lo < hi, and wider than
 * 1e-9 of its largest value and 1e3 DBL_MIN, so that its ticks are
 * distinct multiples of a step (no more than 1e12 steps from zero). */
int scale_drawable(double lo, double hi);

/* A drawable interval from any two: put in order; an empty, too narrow or
 * non-finite one is replaced by one around its middle (or [-1, 1]). */
void scale_widen(double *lo, double *hi);

/* Half of hi - lo, finite for any finite lo and hi. */
double scale_half(double lo, double hi);

/* (v - lo) / (hi - lo) for finite v, lo, hi, computed so that no step
 * overflows (the quotient itself may, for v far outside a narrow
 * interval: +-inf then). */
double scale_frac(double v, double lo, double hi);

/* lo + f (hi - lo), finite for finite lo, hi and f in [0, 1]. */
double scale_at(double lo, double hi, double f);

#endif
