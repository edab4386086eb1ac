/* ast.h: syntax trees.  Nodes live in arenas, one per top-level statement,
 * freed when the statement has run unless a function defined in it holds
 * the arena (a reference count): a function defined on one REPL line still
 * runs on the next, and a script or an include in a loop does not keep
 * every tree it ran. */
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
	const struct dps_name_index *params;   /* N_DEF: the parameters by name */
} dps_node;

typedef struct dps_arena dps_arena;

/* A new arena with one reference, for a tree parsed from src (which it
 * holds: its nodes' locations point into it). */
dps_arena *dps_arena_new(const dps_source *src);
void *dps_arena_alloc(dps_arena *a, size_t size);   /* zeroed; NULL on no memory */
char *dps_arena_strdup(dps_arena *a, const char *s, size_t len);
dps_arena *dps_arena_ref(dps_arena *a);
/* Drop a reference; the last frees the arena and every node in it. */
void dps_arena_unref(dps_arena *a);

/* The positions of n names (in arena a, which keeps it): found in O(1), so
 * that a def of 100000 parameters, or a call naming 30000 arguments, is
 * linear.  NULL on no memory; *dup is the position of the first name that
 * repeats one before it, n when none does. */
typedef struct dps_name_index dps_name_index;
dps_name_index *dps_name_index_new(dps_arena *a, const char *const *names, size_t n, size_t *dup);
/* The position of name among the names the index was made of, or -1. */
long dps_name_index_find(const dps_name_index *ix, const char *const *names, const char *name);

#endif
