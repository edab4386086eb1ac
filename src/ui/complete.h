/* complete.h: tab completion for the REPL. */
#ifndef DPS_COMPLETE_H
#define DPS_COMPLETE_H

#include "lang/interp.h"

void complete_install(dps_interp *in);

#endif
