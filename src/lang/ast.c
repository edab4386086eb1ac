/* ast.c: arenas for syntax trees. */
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
	struct dps_arena *next_kept;
};

static dps_arena *kept;

dps_arena *dps_arena_new(void)
{
	return calloc(1, sizeof(dps_arena));
}

void *dps_arena_alloc(dps_arena *a, size_t size)
{
	size = (size + sizeof(max_align_t) - 1) / sizeof(max_align_t) * sizeof(max_align_t);
	if (!a->head || a->head->used + size > a->head->size) {
		size_t csize = size > 16384 ? size : 16384;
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

void dps_arena_keep(dps_arena *a)
{
	a->next_kept = kept;
	kept = a;
}

void dps_arena_free(dps_arena *a)
{
	if (!a)
		return;
	while (a->head) {
		chunk *n = a->head->next;
		free(a->head);
		a->head = n;
	}
	free(a);
}

void dps_arenas_free(void)
{
	while (kept) {
		dps_arena *n = kept->next_kept;
		dps_arena_free(kept);
		kept = n;
	}
}
