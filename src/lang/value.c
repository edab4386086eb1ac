/* value.c: constructing, sharing and printing values. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "lang/ast.h"
#include "lang/interp.h"
#include "lang/print.h"
#include "lang/value.h"

value value_num(double x)
{
	return (value){V_NUM, x, NULL};
}

static value wrap(dps_vkind k, void *o)
{
	if (!o)
		return VNONE;
	((dps_obj *)o)->refs = 1;
	return (value){k, 0, o};
}

value value_str(const char *s, size_t len)
{
	dps_str *p = malloc(sizeof *p + len + 1);
	if (p) {
		p->len = len;
		memcpy(p->s, s, len);
		p->s[len] = '\0';
	}
	return wrap(V_STR, p);
}

value value_strz(const char *s)
{
	return value_str(s, strlen(s));
}

value value_list(size_t cap)
{
	dps_list *p = calloc(1, sizeof *p);
	if (p && cap) {
		p->v = malloc(cap * sizeof *p->v);
		if (!p->v) {
			free(p);
			p = NULL;
		} else {
			p->cap = cap;
		}
	}
	return wrap(V_LIST, p);
}

value value_table(dps_table *t)
{
	dps_tableval *p = malloc(sizeof *p);
	if (!p) {
		dps_table_free(t);
		return VNONE;
	}
	p->t = t;
	return wrap(V_TABLE, p);
}

value value_row(value table, size_t i)
{
	dps_row *p = malloc(sizeof *p);
	if (!p)
		return VNONE;
	p->table = value_ref(table);
	p->i = i;
	return wrap(V_ROW, p);
}

value value_func(const struct dps_node *def, struct dps_arena *arena)
{
	dps_func *p = malloc(sizeof *p);
	if (p) {
		p->def = def;
		p->arena = dps_arena_ref(arena);
	}
	return wrap(V_FUNC, p);
}

value value_builtin(const struct dps_builtin *b)
{
	dps_builtinval *p = malloc(sizeof *p);
	if (p)
		p->b = b;
	return wrap(V_BUILTIN, p);
}

value value_object(const dps_objtype *type, void *ptr)
{
	dps_object *p = malloc(sizeof *p);
	if (!p) {
		type->destroy(ptr);
		return VNONE;
	}
	p->type = type;
	p->p = ptr;
	return wrap(V_OBJECT, p);
}

value value_ref(value v)
{
	if (v.o)
		v.o->refs++;
	return v;
}

void value_unref(value v)
{
	if (!v.o || --v.o->refs > 0)
		return;
	switch (v.kind) {
	case V_LIST: {
		dps_list *l = as_list(v);
		for (size_t i = 0; i < l->n; i++)
			value_unref(l->v[i]);
		free(l->v);
		break;
	}
	case V_TABLE:
		dps_table_free(as_table(v));
		break;
	case V_ROW:
		value_unref(as_row(v)->table);
		break;
	case V_FUNC:
		dps_arena_unref(((dps_func *)v.o)->arena);
		break;
	case V_OBJECT: {
		dps_object *ob = (dps_object *)v.o;
		ob->type->destroy(ob->p);
		break;
	}
	default:
		break;
	}
	free(v.o);
}

/* The weight of an element in its list's size: itself and what it holds. */
static size_t weight(value v)
{
	size_t n = value_elements(v);
	return n == SIZE_MAX ? n : n + 1;
}

static size_t add_sat(size_t a, size_t b)
{
	return a > SIZE_MAX - b ? SIZE_MAX : a + b;
}

size_t value_elements(value v)
{
	return v.kind == V_LIST ? as_list(v)->size : 0;
}

int list_push(value list, value item)
{
	dps_list *l = as_list(list);
	if (l->n == l->cap) {
		size_t cap = l->cap ? 2 * l->cap : 8;
		value *nv = realloc(l->v, cap * sizeof *nv);
		if (!nv) {
			value_unref(item);
			return -1;
		}
		l->v = nv;
		l->cap = cap;
	}
	l->v[l->n++] = item;
	if (item.kind == V_LIST && as_list(item)->depth + 1 > l->depth)
		l->depth = as_list(item)->depth + 1;
	l->size = add_sat(l->size, weight(item));
	return 0;
}

/* The depth may stay above the truth when the deepest element goes: a
 * bound is all it is used for. */
void list_set(value list, size_t i, value item)
{
	dps_list *l = as_list(list);
	l->size = add_sat(l->size - weight(l->v[i]), weight(item));
	if (item.kind == V_LIST && as_list(item)->depth + 1 > l->depth)
		l->depth = as_list(item)->depth + 1;
	value_unref(l->v[i]);
	l->v[i] = item;
}

int list_too_deep(value v)
{
	return v.kind == V_LIST && as_list(v)->depth + 1 >= DPS_MAX_LIST_NESTING;
}

int list_too_big(value list, value item, const value *old)
{
	size_t now = as_list(list)->size - (old ? weight(*old) : 0);
	return add_sat(now, weight(item)) > DPS_MAX_LIST;
}

const char *value_kind_name(dps_vkind k)
{
	static const char *const names[] = {"none", "number", "string", "list", "table",
	                                    "row", "function", "function", "object"};
	return names[k];
}

const char *value_kind_article(value v)
{
	switch (v.kind) {
	case V_NONE: return "none";
	case V_NUM: return "a number";
	case V_STR: return "a string";
	case V_LIST: return "a list";
	case V_TABLE: return "a table";
	case V_ROW: return "a table row";
	case V_FUNC:
	case V_BUILTIN: return "a function";
	case V_OBJECT: return ((dps_object *)v.o)->type->name;
	}
	return "a value";
}

int value_truthy(value v)
{
	switch (v.kind) {
	case V_NONE: return 0;
	case V_NUM: return v.num != 0 && !isnan(v.num);
	case V_STR: return as_str(v)->len > 0;
	case V_LIST: return as_list(v)->n > 0;
	case V_TABLE: return as_table(v)->nrows > 0;
	default: return 1;
	}
}

int value_equal(value a, value b)
{
	if (a.kind != b.kind)
		return 0;
	switch (a.kind) {
	case V_NONE: return 1;
	case V_NUM: return a.num == b.num;
	case V_STR: return as_str(a)->len == as_str(b)->len && memcmp(as_str(a)->s, as_str(b)->s, as_str(a)->len) == 0;
	case V_LIST: {
		dps_list *x = as_list(a), *y = as_list(b);
		if (x->n != y->n)
			return 0;
		for (size_t i = 0; i < x->n; i++)
			if (!value_equal(x->v[i], y->v[i]))
				return 0;
		return 1;
	}
	default: return a.o == b.o;
	}
}

void format_number(char *buf, size_t n, double x)
{
	if (isnan(x))
		snprintf(buf, n, "nan");
	else if (isinf(x))
		snprintf(buf, n, x > 0 ? "inf" : "-inf");
	else
		snprintf(buf, n, "%.12g", x == 0 ? 0.0 : x);   /* never "-0" */
}

void format_count(char *buf, size_t n, double x)
{
	if (x < 1e15)
		snprintf(buf, n, "%.0f", x);
	else
		snprintf(buf, n, "about %.2g", x);
}

static int print_list(FILE *f, value v)
{
	dps_list *l = as_list(v);
	fputc('[', f);
	for (size_t i = 0; i < l->n; i++) {
		if (dps_interrupt_flag || ferror(f))
			return -1;
		if (i)
			fputs(", ", f);
		if (l->v[i].kind == V_STR) {
			fputc('"', f);
			fwrite(as_str(l->v[i])->s, 1, as_str(l->v[i])->len, f);
			fputc('"', f);
		} else if (value_print(f, l->v[i])) {
			return -1;
		}
	}
	fputc(']', f);
	return 0;
}

int value_print(FILE *f, value v)
{
	char buf[64];
	switch (v.kind) {
	case V_NONE:
		fputs("none", f);
		break;
	case V_NUM:
		format_number(buf, sizeof buf, v.num);
		fputs(buf, f);
		break;
	case V_STR:
		fwrite(as_str(v)->s, 1, as_str(v)->len, f);
		break;
	case V_LIST:
		return print_list(f, v);
	case V_TABLE:
		return table_print(f, as_table(v), 0, as_table(v)->nrows, TABLE_ALL, TABLE_DIGITS);
	case V_ROW:
		return table_print(f, as_table(as_row(v)->table), as_row(v)->i, as_row(v)->i + 1, TABLE_ALL, TABLE_DIGITS);
	case V_FUNC:
		fprintf(f, "<function %s>", ((dps_func *)v.o)->def->str);
		break;
	case V_BUILTIN:
		fputs("<built-in function>", f);
		break;
	case V_OBJECT:
		fprintf(f, "<%s>", ((dps_object *)v.o)->type->name);
		break;
	}
	return 0;
}
