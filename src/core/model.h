/* model.h: nothing beyond dps_core.h; the model's API is declared there. */
#include "core/dps_core.h"
