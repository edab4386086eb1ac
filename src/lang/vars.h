/* vars.h: the variables a session starts with, in one table: the settings
 * the commands read (mu, lambda, rtol, atol, digits), which a typo must not
 * silently miss, and the constants (pi, e, nan, inf), which no statement
 * may rebind. */
#ifndef DPS_VARS_H
#define DPS_VARS_H

#include <stddef.h>

typedef enum { DPS_VAR_SETTING, DPS_VAR_CONSTANT } dps_var_kind;

typedef struct {
	const char *name;
	dps_var_kind kind;
	double value;         /* a new session's */
	const char *help;     /* one line, for show */
} dps_start_var;

/* The i-th of them, NULL past the last. */
const dps_start_var *dps_start_var_at(size_t i);
/* 1 when name is a constant (pi, e, nan, inf). */
int dps_is_constant(const char *name);
/* The setting that name is a near miss of (a slip a person makes: the same
 * letters in another case, or, for a setting of four letters or more, one
 * letter added, dropped, changed or two swapped), else NULL. */
const char *dps_setting_near(const char *name);
/* The number of edits (insert, delete, change, swap two neighbours) from a
 * to b when it is at most 2, else 3: for the did-you-mean of every name. */
int dps_edit_distance(const char *a, const char *b);

#endif
