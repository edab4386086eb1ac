/* integrator.h: the integrator the core's tests run with.  The core reads
 * no environment; a test passes this in dps_control.integrator: DOP853,
 * or CVODE when cvode_tests.sh runs the tests with DPS_INTEGRATOR=cvode. */
#ifndef DPS_TEST_INTEGRATOR_H
#define DPS_TEST_INTEGRATOR_H

#include <stdlib.h>
#include <string.h>

#include "core/dps_core.h"

static inline int test_integrator(void)
{
	const char *e = getenv("DPS_INTEGRATOR");
	return e && strcmp(e, "cvode") == 0 ? DPS_INTEGRATOR_CVODE : DPS_INTEGRATOR_DOP853;
}

#endif
