/* diag.h: source texts, locations and the formatters of located
 * diagnostics: errors as "FILE:LINE:COL: error: MESSAGE", the source line
 * and a caret; warnings as the one line "FILE:LINE:COL: warning: MESSAGE",
 * and the one place that decides what becomes of a warning. */
#ifndef DPS_DIAG_H
#define DPS_DIAG_H

#include <stdarg.h>
#include <stdio.h>

/* A source text, counted: whoever runs it holds a reference, and so does
 * every arena of a tree parsed from it (a function defined in it), so that
 * any diagnostic can quote it.  One that nobody holds any more is freed by
 * dps_sources_collect(), not at once: an error raised inside a function
 * that the end of its own call frees still quotes its line. */
typedef struct dps_source {
	char *name;      /* as shown in diagnostics: path, "<eval>", "<stdin>" */
	char *path;      /* for includes: the file's path, or NULL */
	char *text;      /* NUL-terminated copy */
	size_t len;      /* bytes, excluding the terminating NUL */
	int refs;        /* a count, changed through const pointers too */
	struct dps_source *next;   /* among those nobody holds */
} dps_source;

typedef struct {
	const dps_source *src;
	int line;        /* from 1 */
	int col;         /* from 1, in characters */
	int offset;      /* byte offset of the start of the line */
} dps_loc;

/* A pending error: what failed and where.  msg is empty when there is none. */
typedef struct {
	dps_loc loc;
	char msg[512];
	int incomplete;  /* a syntax error because the input ended too soon */
	int interrupted; /* stopped by Ctrl-C */
} dps_error;

/* A source (text copied, len bytes) with one reference; NULL on no memory. */
dps_source *dps_source_new(const char *name, const char *path, const char *text, size_t len);
const dps_source *dps_source_ref(const dps_source *s);
void dps_source_unref(const dps_source *s);   /* NULL is ignored */
/* Free the sources nobody holds any more: between statements, at the end. */
void dps_sources_collect(void);

void dps_error_set(dps_error *e, dps_loc loc, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
void dps_error_vset(dps_error *e, dps_loc loc, const char *fmt, va_list ap);

/* When set, called before every diagnostic is printed: the ui erases its
 * progress bar there, so that a message never starts after one. */
extern void (*dps_diag_before)(void);

/* Print e to f in the contract's format, with the source line and a caret. */
void dps_error_print(FILE *f, const dps_error *e);

/* What a warning becomes (design/LANGUAGE.md v2): shown on stderr (the
 * default), silenced (--no-warnings) or turned into an error (--strict). */
typedef enum { DPS_WARN_SHOW = 0, DPS_WARN_SILENT, DPS_WARN_ERROR } dps_warn_mode;

/* Print a warning at loc to f, one line in the contract's format. */
void dps_warning_print(FILE *f, dps_loc loc, const char *msg);

/* Every warning goes through here: DPS_WARN_SHOW prints it on stderr
 * (stdout flushed first, so that the two keep their order in one file)
 * and returns 0; DPS_WARN_SILENT returns 0; DPS_WARN_ERROR sets e to the
 * message marked "(--strict)" and returns -1, for the caller to fail. */
int dps_warn(dps_warn_mode mode, dps_error *e, dps_loc loc, const char *fmt, ...)
	__attribute__((format(printf, 4, 5)));

#endif
