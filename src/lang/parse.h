/* parse.h: the parser: tokens to syntax trees, one top-level statement at
 * a time. */
#ifndef DPS_PARSE_H
#define DPS_PARSE_H

#include "lang/ast.h"
#include "lang/diag.h"

typedef struct dps_parser dps_parser;

/* A parser at the start of src, its errors into e; NULL (e set) on no
 * memory. */
dps_parser *dps_parser_new(const dps_source *src, dps_error *e);
void dps_parser_free(dps_parser *P);
/* The next top-level statement, its nodes in arena a: 1 and *out; 0 at the
 * end of the source; -1 on a syntax error, with e set (e->incomplete when
 * more input could complete it: the REPL then asks for another line). */
int dps_parse_statement(dps_parser *P, dps_arena *a, dps_node **out);

#endif
