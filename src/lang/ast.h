/* ast.h: syntax trees.  Nodes live in arenas that are kept until exit, so a
 * function defined on one REPL line can still run on the next. */
#ifndef DPS_AST_H
#define DPS_AST_H

#include <stddef.h>

#include "lang/diag.h"

typedef enum {
	/* expressions */
	N_NUM, N_STR, N_NAME, N_NONE, N_LIST, N_RANGE, N_BINOP, N_NEG, N_NOT, N_AND, N_OR,
	N_CALL, N_INDEX, N_MEMBER,
	/* statements */
	N_BLOCK, N_ASSIGN, N_EXPR, N_PRINT, N_PRINTF, N_IF, N_FOR, N_WHILE, N_BREAK,
	N_CONTINUE, N_DEF, N_RETURN, N_ASSERT, N_INCLUDE, N_HELP, N_QUIT, N_SAVE, N_COMMAND
} dps_node_kind;

typedef struct dps_node {
	dps_node_kind kind;
	dps_loc loc;
	int op;                   /* N_BINOP: the operator's token kind */
	double num;               /* N_NUM */
	const char *str;          /* N_STR text, N_NAME / N_MEMBER / N_DEF / N_FOR / N_COMMAND name */
	size_t len;               /* of str */
	struct dps_node *a, *b, *c;   /* children; see parse.c for each kind */
	struct dps_node **items;  /* list items, call arguments, block statements, parameters */
	const char **names;       /* argument / parameter names (NULL for positional) */
	dps_loc *name_locs;       /* where each name stands */
	size_t n;
} dps_node;

typedef struct dps_arena dps_arena;

dps_arena *dps_arena_new(void);
void *dps_arena_alloc(dps_arena *a, size_t size);   /* zeroed; NULL on no memory */
char *dps_arena_strdup(dps_arena *a, const char *s, size_t len);
/* Keep an arena until dps_arenas_free() at exit. */
void dps_arena_keep(dps_arena *a);
void dps_arena_free(dps_arena *a);
void dps_arenas_free(void);

#endif
