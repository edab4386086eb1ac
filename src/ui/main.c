/* main.c: command line of dps. */
#include <stdio.h>

#include "config.h"
#include "core/dps_core.h"

int main(void)
{
	dps_rods r = {1, 1};
	dps_linear lm;
	dps_linear_modes(&r, &lm);
	printf("%s %.6f %.6f\n", PACKAGE_STRING, lm.omega[0], lm.omega[1]);
	return 0;
}
