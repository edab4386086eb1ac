/* rods.c: the pendulum drawn as two rods (Fig. 1a): O at the origin, y
 * up, angles from the downward vertical. */
#include <math.h>

#include "ui/plot.h"

void dps_rods_points(double phi, double psi, double lambda, double x[3], double y[3])
{
	x[0] = 0, y[0] = 0;
	x[1] = sin(phi), y[1] = -cos(phi);
	x[2] = x[1] + lambda * sin(psi), y[2] = y[1] - lambda * cos(psi);
}

void dps_rods_frame(dps_plot *p, double lambda)
{
	double r = 1.05 * (1 + fabs(lambda));
	p->xmin = p->ymin = -r;
	p->xmax = p->ymax = r;
	p->aspect = 1;
}
