/* names.h: every name the language knows, for tools (dps --list-names). */
#ifndef DPS_NAMES_H
#define DPS_NAMES_H

#include <stdio.h>

#include "lang/interp.h"

/* One line "KIND NAME" per name, KIND being keyword, command, function,
 * variable (those a session starts with) or topic (of help), in that order
 * and each kind sorted.  -1 when out of memory (a name may be missing). */
int dps_names_print(FILE *f, dps_interp *in);

/* The parameters and columns of every built-in, in the table's order, one
 * line each, fields separated by tabs:
 *   KIND NAME param PARAM TYPE required
 *   KIND NAME param PARAM TYPE default VALUE       (VALUE may be empty)
 *   KIND NAME option PARAM TYPE unset               (a DPS_OPTIONS option)
 *   KIND NAME option PARAM TYPE default VALUE
 *   KIND NAME columns COLUMNS                       (space-separated)
 * KIND is command or function; TYPE any, number, integer, numbers (a
 * number or a list of them), list, string, table or range.  -1 when a
 * write failed. */
int dps_params_print(FILE *f);

#endif
