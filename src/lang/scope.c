/* scope.c: open-addressing hash tables of variables. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "lang/scope.h"

static uint32_t hash(const char *s)
{
	uint32_t h = 2166136261u;   /* FNV-1a */
	while (*s)
		h = (h ^ (unsigned char)*s++) * 16777619u;
	return h;
}

dps_scope *scope_new(void)
{
	return calloc(1, sizeof(dps_scope));
}

void scope_free(dps_scope *s)
{
	if (!s)
		return;
	for (size_t i = 0; i < s->cap; i++)
		if (s->keys[i]) {
			free(s->keys[i]);
			value_unref(s->vals[i]);
		}
	free(s->keys);
	free(s->vals);
	free(s);
}

static size_t slot(const dps_scope *s, const char *name)
{
	size_t i = hash(name) & (s->cap - 1);
	while (s->keys[i] && strcmp(s->keys[i], name) != 0)
		i = (i + 1) & (s->cap - 1);
	return i;
}

value *scope_get(dps_scope *s, const char *name)
{
	if (!s->cap)
		return NULL;
	size_t i = slot(s, name);
	return s->keys[i] ? &s->vals[i] : NULL;
}

static int grow(dps_scope *s)
{
	size_t cap = s->cap ? 2 * s->cap : 16;
	char **keys = calloc(cap, sizeof *keys);
	value *vals = calloc(cap, sizeof *vals);
	if (!keys || !vals) {
		free(keys);
		free(vals);
		return -1;
	}
	dps_scope old = *s;
	s->keys = keys;
	s->vals = vals;
	s->cap = cap;
	for (size_t i = 0; i < old.cap; i++)
		if (old.keys[i]) {
			size_t j = slot(s, old.keys[i]);
			s->keys[j] = old.keys[i];
			s->vals[j] = old.vals[i];
		}
	free(old.keys);
	free(old.vals);
	return 0;
}

int scope_set(dps_scope *s, const char *name, value v)
{
	if ((s->n + 1) * 2 > s->cap && grow(s)) {
		value_unref(v);
		return -1;
	}
	size_t i = slot(s, name);
	if (s->keys[i]) {
		value_unref(s->vals[i]);
		s->vals[i] = v;
		return 0;
	}
	size_t len = strlen(name) + 1;
	s->keys[i] = malloc(len);
	if (!s->keys[i]) {
		value_unref(v);
		return -1;
	}
	memcpy(s->keys[i], name, len);
	s->vals[i] = v;
	s->n++;
	return 0;
}
