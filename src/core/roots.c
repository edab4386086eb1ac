/* roots.c: regula falsi with the Illinois modification (roots.h). */
#include <math.h>

#include "core/roots.h"

void dps_illinois_init(dps_illinois *s, double a, double fa, double b, double fb)
{
	*s = (dps_illinois){.a = a, .fa = fa, .b = b, .fb = fb, .side = 0};
}

double dps_illinois_next(const dps_illinois *s)
{
	return s->fa != s->fb ? s->a - s->fa * (s->b - s->a) / (s->fb - s->fa) : 0.5 * (s->a + s->b);
}

void dps_illinois_update(dps_illinois *s, double x, double fx)
{
	if ((fx > 0) == (s->fa > 0)) {
		s->a = x;
		s->fa = fx;
		if (s->side == -1)
			s->fb *= 0.5;
		s->side = -1;
	} else {
		s->b = x;
		s->fb = fx;
		if (s->side == 1)
			s->fa *= 0.5;
		s->side = 1;
	}
}

double dps_illinois_width(const dps_illinois *s)
{
	return fabs(s->b - s->a);
}
