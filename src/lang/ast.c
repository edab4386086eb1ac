/* ast.c: arenas for syntax trees, and the name index of a def's parameters. */
#include <stdlib.h>
#include <string.h>

#include "lang/ast.h"

typedef struct chunk {
	struct chunk *next;
	size_t used, size;
	max_align_t data[];
} chunk;

struct dps_arena {
	chunk *head;
	int refs;
	const dps_source *src;
};

dps_arena *dps_arena_new(const dps_source *src)
{
	dps_arena *a = calloc(1, sizeof(dps_arena));
	if (a) {
		a->refs = 1;
		a->src = dps_source_ref(src);
	}
	return a;
}

void *dps_arena_alloc(dps_arena *a, size_t size)
{
	size = (size + sizeof(max_align_t) - 1) / sizeof(max_align_t) * sizeof(max_align_t);
	if (!a->head || a->head->used + size > a->head->size) {
		/* small chunks for small statements: most top-level statements
		 * are a few nodes, and each has its own arena */
		size_t csize = a->head ? 16384 : 1024;
		if (size > csize)
			csize = size;
		chunk *c = malloc(sizeof *c + csize);
		if (!c)
			return NULL;
		c->next = a->head;
		c->used = 0;
		c->size = csize;
		a->head = c;
	}
	void *p = (char *)a->head->data + a->head->used;
	a->head->used += size;
	memset(p, 0, size);
	return p;
}

char *dps_arena_strdup(dps_arena *a, const char *s, size_t len)
{
	char *p = dps_arena_alloc(a, len + 1);
	if (p) {
		memcpy(p, s, len);
		p[len] = '\0';
	}
	return p;
}

dps_arena *dps_arena_ref(dps_arena *a)
{
	a->refs++;
	return a;
}

void dps_arena_unref(dps_arena *a)
{
	if (!a || --a->refs > 0)
		return;
	while (a->head) {
		chunk *n = a->head->next;
		free(a->head);
		a->head = n;
	}
	dps_source_unref(a->src);
	free(a);
}

struct dps_name_index {
	size_t mask;       /* slots - 1, slots a power of two above 2n */
	size_t *slot;      /* position + 1; 0 empty */
};

static size_t name_hash(const char *s)
{
	size_t h = 2166136261u;   /* FNV-1a */
	while (*s)
		h = (h ^ (unsigned char)*s++) * 16777619u;
	return h;
}

dps_name_index *dps_name_index_new(dps_arena *a, const char *const *names, size_t n, size_t *dup)
{
	dps_name_index *ix = dps_arena_alloc(a, sizeof *ix);
	size_t slots = 8;
	while (slots < 2 * n)
		slots *= 2;
	if (!ix || !(ix->slot = dps_arena_alloc(a, slots * sizeof *ix->slot)))
		return NULL;
	ix->mask = slots - 1;
	*dup = n;
	for (size_t k = 0; k < n; k++) {
		size_t i = name_hash(names[k]) & ix->mask;
		while (ix->slot[i] && strcmp(names[ix->slot[i] - 1], names[k]) != 0)
			i = (i + 1) & ix->mask;
		if (ix->slot[i]) {
			*dup = k;
			break;
		}
		ix->slot[i] = k + 1;
	}
	return ix;
}

long dps_name_index_find(const dps_name_index *ix, const char *const *names, const char *name)
{
	for (size_t i = name_hash(name) & ix->mask; ix->slot[i]; i = (i + 1) & ix->mask)
		if (strcmp(names[ix->slot[i] - 1], name) == 0)
			return (long)ix->slot[i] - 1;
	return -1;
}
