/* names.h: every name the language knows, for tools (dps --list-names). */
#ifndef DPS_NAMES_H
#define DPS_NAMES_H

#include <stdio.h>

#include "lang/interp.h"

/* One line "KIND NAME" per name, KIND being keyword, command, function,
 * variable (those a session starts with) or topic (of help), in that order
 * and each kind sorted.  -1 when out of memory (a name may be missing). */
int dps_names_print(FILE *f, dps_interp *in);

#endif
