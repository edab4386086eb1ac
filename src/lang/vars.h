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
 * letter added, dropped, changed or two swapped; not a name that only adds
 * to it before or after, lambda1 or mylambda), else NULL. */
const char *dps_setting_near(const char *name);
/* The number of edits (insert, delete, change, swap two neighbours) from a
 * to b when it is at most 2, else 3: for the did-you-mean of every name. */
int dps_edit_distance(const char *a, const char *b);

/* Did-you-mean: offer every name that could have been meant; the nearest
 * stays (the first of equals).  A name of one or two characters is near
 * none (x and y are one edit apart, and neither was meant), one of three or
 * four is near what is one edit away, a longer one two. */
typedef struct dps_near {
	const char *name;     /* as written */
	const char *best;     /* NULL while none is near */
	int dist;
} dps_near;
void dps_near_init(dps_near *n, const char *name);
void dps_near_offer(dps_near *n, const char *candidate);
#endif
