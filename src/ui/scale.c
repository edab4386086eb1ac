/* scale.c: intervals and positions in them (scale.h).  The plain formulas
 * are used when their intermediate results are finite, so ordinary plots
 * come out to the bit as they always did; halves otherwise. */
#include <float.h>
#include <math.h>

#include "ui/scale.h"

double scale_half(double lo, double hi)
{
	double d = hi - lo;
	return isfinite(d) ? 0.5 * d : 0.5 * hi - 0.5 * lo;
}

int scale_drawable(double lo, double hi)
{
	if (!isfinite(lo) || !isfinite(hi) || !(lo < hi))
		return 0;
	double half = scale_half(lo, hi), mag = fmax(fabs(lo), fabs(hi));
	return half > 0.5e-9 * mag && half > 0.5e3 * DBL_MIN;
}

void scale_widen(double *lo, double *hi)
{
	if (!isfinite(*lo) || !isfinite(*hi)) {
		*lo = -1, *hi = 1;
		return;
	}
	if (*lo > *hi) {
		double t = *lo;
		*lo = *hi, *hi = t;
	}
	if (scale_drawable(*lo, *hi))
		return;
	double c = 0.5 * *lo + 0.5 * *hi;
	double d = fabs(c) > 1e-300 ? 0.1 * fabs(c) : 1;
	/* near +-DBL_MAX the interval goes toward zero */
	*lo = c - d, *hi = c + d;
	if (!isfinite(*hi))
		*hi = c, *lo = c - 2 * d;
	else if (!isfinite(*lo))
		*lo = c, *hi = c + 2 * d;
}

double scale_frac(double v, double lo, double hi)
{
	double num = v - lo, den = hi - lo;
	if (isfinite(num) && isfinite(den))
		return num / den;
	return (0.5 * v - 0.5 * lo) / (0.5 * hi - 0.5 * lo);
}

double scale_at(double lo, double hi, double f)
{
	double d = hi - lo;
	if (isfinite(d))
		return lo + f * d;
	return (1 - f) * lo + f * hi;
}
