/* eval.h: the tree-walking evaluator: expressions and statements.  The
 * interpreter it runs in is interp.h. */
#ifndef DPS_EVAL_H
#define DPS_EVAL_H

#include "lang/ast.h"
#include "lang/interp.h"

/* Evaluate expression n: 0 and a new reference in *out, or -1 with
 * in->err set. */
int eval_expr(dps_interp *in, const dps_node *n, value *out);
/* Run a function's body in the scope set up for it: 0 and what it returns
 * (VNONE when it ends without a return), or -1 with in->err set. */
int eval_body(dps_interp *in, const dps_node *body, value *out);
/* Run a top-level statement of the tree in arena a: 0, or -1 with in->err
 * set (a break, continue or return outside what it belongs to included). */
int eval_statement(dps_interp *in, const dps_node *stmt, struct dps_arena *a);

#endif
