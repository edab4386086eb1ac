/* ops.h: what the operators do to values: arithmetic and comparisons
 * (element-wise on lists, + joining strings), ranges, indexing and
 * columns.  Each returns 0 and a new reference in *out, or -1 with a
 * located error in in->err; the operands stay the caller's. */
#ifndef DPS_OPS_H
#define DPS_OPS_H

#include "lang/interp.h"

/* a op b for a binary operator's token kind (lex.h). */
int ops_binary(dps_interp *in, int op, value a, value b, dps_loc loc, value *out);

/* A bound or the step of a range a:h:b must be a number (step: is the
 * step): 0, or -1 after an error at loc. */
int ops_range_check(dps_interp *in, value v, dps_loc loc, int step);
/* The list a, a+h, ..., up to b (LANGUAGE.md); loc is the range's, hloc
 * its step's (the range's when it has none). */
int ops_range(dps_interp *in, double a, double h, double b, dps_loc loc, dps_loc hloc, value *out);

/* The 0-based position of the 1-based index iv into n elements, checked. */
int ops_index_of(dps_interp *in, value iv, size_t n, dps_loc loc, size_t *at);
/* x[iv]: an element, a row, a byte, or (iv a list) the elements gathered. */
int ops_index(dps_interp *in, value x, value iv, dps_loc loc, value *out);
/* x.name: a table's column as a list, a row's value. */
int ops_member(dps_interp *in, value x, const char *name, dps_loc loc, value *out);

#endif
