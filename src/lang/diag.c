/* diag.c: counts the sources and prints located diagnostics (one format for
 * every error: lexer, parser, evaluator and commands alike, and one for
 * every warning), and decides what becomes of a warning. */
#include <stdlib.h>
#include <string.h>

#include "lang/diag.h"
#include "lang/escape.h"

/* Those nobody holds, until dps_sources_collect(). */
static dps_source *unheld;

static char *dup_bytes(const char *s, size_t n)
{
	char *p = malloc(n + 1);
	if (p) {
		memcpy(p, s, n);
		p[n] = '\0';
	}
	return p;
}

static void source_free(dps_source *s)
{
	free(s->name);
	free(s->path);
	free(s->text);
	free(s);
}

dps_source *dps_source_new(const char *name, const char *path, const char *text, size_t len)
{
	dps_source *s = calloc(1, sizeof *s);
	if (!s)
		return NULL;
	s->name = dup_bytes(name, strlen(name));
	s->path = path ? dup_bytes(path, strlen(path)) : NULL;
	s->text = dup_bytes(text, len);
	s->len = len;
	s->refs = 1;
	if (!s->name || !s->text || (path && !s->path)) {
		source_free(s);
		return NULL;
	}
	return s;
}

const dps_source *dps_source_ref(const dps_source *s)
{
	((dps_source *)s)->refs++;
	return s;
}

void dps_source_unref(const dps_source *cs)
{
	dps_source *s = (dps_source *)cs;
	if (s && --s->refs == 0) {
		s->next = unheld;
		unheld = s;
	}
}

void dps_sources_collect(void)
{
	while (unheld) {
		dps_source *n = unheld->next;
		source_free(unheld);
		unheld = n;
	}
}

/* A message quotes what it is about (a column name from a file, a string,
 * a path): any control character in it is escaped before it can reach a
 * terminal. */
void dps_error_vset(dps_error *e, dps_loc loc, const char *fmt, va_list ap)
{
	e->loc = loc;
	char raw[sizeof e->msg];
	vsnprintf(raw, sizeof raw, fmt, ap);
	dps_escape(e->msg, sizeof e->msg, raw, strlen(raw));
}

void dps_error_set(dps_error *e, dps_loc loc, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	dps_error_vset(e, loc, fmt, ap);
	va_end(ap);
}

/* Bytes from line to the start of character col (1-based), at most n. */
static size_t col_offset(const char *line, size_t n, int col)
{
	size_t i = 0;
	for (int c = 1; i < n && c < col; c++)
		do
			i++;
		while (i < n && ((unsigned char)line[i] & 0xC0) == 0x80);
	return i;
}

/* Bytes s[0..n) as a terminal may show them (escape.h), tabs kept; or,
 * blank, the line under them: a tab for a tab, a space for every other
 * column, so that a caret below lines up in any terminal.  A character kept
 * is one column whatever its bytes; an escape is as many as it has. */
static void put_line(FILE *f, const char *s, size_t n, int blank)
{
	const char *p = s, *end = s + n;
	while (p < end) {
		char buf[5];
		const char *shown;
		size_t k;
		if (*p == '\t') {
			fputc('\t', f);
			p++;
			continue;
		}
		const char *at = p;
		p += dps_escape_char(p, end, DPS_ESC_HEX, buf, &shown, &k);
		if (!blank)
			fwrite(shown, 1, k, f);
		else
			fprintf(f, "%*s", (int)(shown == at ? 1 : k), "");
	}
}

void (*dps_diag_before)(void);

/* "FILE:LINE:COL: KIND: MSG" (or "dps: KIND: MSG" without a source); the
 * file's name is shown escaped, as anything else from outside. */
static void print_head(FILE *f, const dps_loc *loc, const char *kind, const char *msg)
{
	if (dps_diag_before)
		dps_diag_before();
	if (loc->src) {
		put_line(f, loc->src->name, strlen(loc->src->name), 0);
		fprintf(f, ":%d:%d: %s: %s\n", loc->line, loc->col, kind, msg);
	} else {
		fprintf(f, "dps: %s: %s\n", kind, msg);
	}
}

void dps_warning_print(FILE *f, dps_loc loc, const char *msg)
{
	print_head(f, &loc, "warning", msg);
}

int dps_warn(dps_warn_mode mode, dps_error *e, dps_loc loc, const char *fmt, ...)
{
	if (mode == DPS_WARN_SILENT)
		return 0;
	char msg[sizeof e->msg - 16];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	if (mode == DPS_WARN_ERROR) {
		dps_error_set(e, loc, "%s (--strict)", msg);
		return -1;
	}
	fflush(stdout);
	dps_warning_print(stderr, loc, msg);
	return 0;
}

#define QUOTE_MAX 200   /* a longer line is quoted only around the error */

/* The caret line keeps the source line's tabs so that it lines up in any
 * terminal; every other character, whatever its bytes, becomes one space. */
void dps_error_print(FILE *f, const dps_error *e)
{
	const dps_source *s = e->loc.src;
	print_head(f, &e->loc, "error", e->msg);
	if (!s)
		return;
	if (e->loc.offset < 0 || (size_t)e->loc.offset > s->len)
		return;
	const char *line = s->text + e->loc.offset;
	size_t n = strcspn(line, "\n");
	size_t at = col_offset(line, n, e->loc.col);
	size_t from = 0;
	if (n > QUOTE_MAX) {
		from = at > QUOTE_MAX / 2 ? col_offset(line, n, e->loc.col - QUOTE_MAX / 2) : 0;
		size_t to = col_offset(line + from, n - from, QUOTE_MAX) + from;
		fputs(from ? "..." : "", f);
		put_line(f, line + from, to - from, 0);
		fputs(to < n ? "...\n" : "\n", f);
		if (from)
			fputs("   ", f);
	} else {
		put_line(f, line, n, 0);
		fputc('\n', f);
	}
	put_line(f, line + from, at - from, 1);
	fputs("^\n", f);
}
