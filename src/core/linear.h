/* linear.h: nothing beyond dps_core.h; dps_linear_modes is declared there. */
#include "core/dps_core.h"
