/* value.h: the values of the language: none, number, string, list, table,
 * table row, function, built-in, and opaque objects (plots use them).
 * Heap values are reference-counted: value_ref() to share, value_unref() to
 * drop; a function that returns a value gives the caller one reference. */
#ifndef DPS_VALUE_H
#define DPS_VALUE_H

#include <stddef.h>
#include <stdio.h>

#include "core/table.h"

typedef enum { V_NONE, V_NUM, V_STR, V_LIST, V_TABLE, V_ROW, V_FUNC, V_BUILTIN, V_OBJECT } dps_vkind;

struct dps_node;
struct dps_arena;
struct dps_builtin;

typedef struct dps_obj {
	int refs;
} dps_obj;

typedef struct value {
	dps_vkind kind;
	double num;              /* V_NUM */
	dps_obj *o;              /* every other kind but V_NONE */
} value;

typedef struct {
	dps_obj h;
	size_t len;
	char s[];                /* NUL-terminated */
} dps_str;

typedef struct {
	dps_obj h;
	size_t n, cap;
	size_t depth;            /* levels of lists inside (0: none); list_push keeps it */
	size_t size;             /* elements, counting those of the lists inside, each
	                          * time a shared one appears; list_push keeps it */
	value *v;
} dps_list;

/* Lists nest at most this deep: printing, comparing and freeing them recurse. */
#define DPS_MAX_LIST_NESTING 1000
/* A list holds at most this many elements, counting those of the lists
 * inside it: x = [x, x] ten times over shares one list a thousand times,
 * and printing or adding to it touches every one of them. */
#define DPS_MAX_LIST 10000000

typedef struct {
	dps_obj h;
	dps_table *t;            /* owned */
} dps_tableval;

typedef struct {
	dps_obj h;
	value table;             /* a V_TABLE reference */
	size_t i;                /* 0-based row */
} dps_row;

typedef struct {
	dps_obj h;
	const struct dps_node *def;   /* the N_DEF node */
	struct dps_arena *arena;      /* which holds it: a reference */
} dps_func;

typedef struct {
	dps_obj h;
	const struct dps_builtin *b;
} dps_builtinval;

/* An opaque object: a type with a name and a destructor. */
typedef struct dps_objtype {
	const char *name;
	void (*destroy)(void *p);
} dps_objtype;

typedef struct {
	dps_obj h;
	const dps_objtype *type;
	void *p;
} dps_object;

#define VNONE ((value){V_NONE, 0, NULL})

/* Strings longer than this (bytes) are refused before they are built. */
#define DPS_MAX_STRING (64u << 20)

value value_num(double x);
/* These return VNONE (o NULL) on no memory: callers check o. */
value value_str(const char *s, size_t len);
value value_strz(const char *s);
value value_list(size_t cap);
value value_table(dps_table *t);          /* takes ownership of t */
value value_row(value table, size_t i);   /* takes a new reference to table */
value value_func(const struct dps_node *def, struct dps_arena *arena);   /* takes a new reference to arena */
value value_builtin(const struct dps_builtin *b);
value value_object(const dps_objtype *type, void *p);   /* takes ownership of p */

value value_ref(value v);
void value_unref(value v);

int list_push(value list, value item);    /* takes item's reference; -1 on no memory */
/* Replace element i (0-based) of a list nobody else holds; takes item. */
void list_set(value list, size_t i, value item);
/* 1 when a list holding v would nest deeper than DPS_MAX_LIST_NESTING. */
int list_too_deep(value v);
/* 1 when list with item added (in place of element *old, or NULL) would
 * hold more than DPS_MAX_LIST elements. */
int list_too_big(value list, value item, const value *old);
/* The elements an operation on v touches: a list's size, else 0. */
size_t value_elements(value v);

static inline dps_str *as_str(value v) { return (dps_str *)v.o; }
static inline dps_list *as_list(value v) { return (dps_list *)v.o; }
static inline dps_table *as_table(value v) { return ((dps_tableval *)v.o)->t; }
static inline dps_row *as_row(value v) { return (dps_row *)v.o; }

const char *value_kind_name(dps_vkind k);
/* A kind name for messages: "a number", "a list", ... */
const char *value_kind_article(value v);
int value_truthy(value v);
int value_equal(value a, value b);

/* Numbers as text for people: %.12g, "nan", "inf", "-inf". */
void format_number(char *buf, size_t n, double x);
/* A count for a message, whole up to 1e15, else "about 1e+300" (a range
 * 1:1e-300:2 has that many elements, 301 digits of them). */
void format_count(char *buf, size_t n, double x);
/* Print a value for people (print statement): strings raw, lists [a, b],
 * tables aligned (see table_print).  0, or -1 when Ctrl-C
 * (dps_interrupt_flag) or a failed write (ferror) stopped it part way. */
int value_print(FILE *f, value v);

#endif
