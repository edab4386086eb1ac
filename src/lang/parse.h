/* parse.h: the parser: tokens to a syntax tree (a N_BLOCK of statements). */
#ifndef DPS_PARSE_H
#define DPS_PARSE_H

#include "lang/ast.h"
#include "lang/diag.h"

/* Parse a whole source into arena a.  NULL with e set on a syntax error;
 * e->incomplete when more input could complete it (the REPL then asks for
 * another line). */
dps_node *dps_parse(const dps_source *src, dps_arena *a, dps_error *e);

#endif
