/* scope.h: a table of variables (name -> value), for globals and locals. */
#ifndef DPS_SCOPE_H
#define DPS_SCOPE_H

#include "lang/value.h"

typedef struct dps_scope {
	size_t n, cap;      /* cap is a power of two, or 0 */
	char **keys;
	value *vals;
} dps_scope;

dps_scope *scope_new(void);
void scope_free(dps_scope *s);
value *scope_get(dps_scope *s, const char *name);        /* NULL when absent */
int scope_set(dps_scope *s, const char *name, value v);  /* takes v; -1 on no memory */

#endif
