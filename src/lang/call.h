/* call.h: calls of user functions and built-ins: the arguments evaluated,
 * bound to the parameters by one binder for both (call.c), and the call. */
#ifndef DPS_CALL_H
#define DPS_CALL_H

#include "lang/ast.h"
#include "lang/command.h"
#include "lang/interp.h"

/* The arguments of a call, evaluated, in the order given; each value a
 * reference the list holds. */
typedef struct {
	value *v;
	const char **name;   /* NULL for a positional argument */
	dps_loc *loc;        /* where each was given: its name, else its value */
	size_t n;
} call_args;

/* Evaluate the arguments of a call, print or printf node: 0, or -1 with
 * in->err set (nothing to free then). */
int call_args_eval(dps_interp *in, const dps_node *call, call_args *a);
void call_args_free(call_args *a);

/* Call f (a function or a built-in) at loc with a: 0 and a new reference
 * in *out, or -1 with in->err set.  Both may take values out of a. */
int call_value(dps_interp *in, value f, dps_loc loc, call_args *a, value *out);
int call_builtin(dps_interp *in, const dps_builtin *b, dps_loc loc, call_args *a, value *out);

#endif
