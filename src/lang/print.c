/* print.c: writes tables as aligned text (names escaped) or TSV (as they are). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lang/escape.h"
#include "lang/interp.h"
#include "lang/print.h"
#include "lang/value.h"

#define ELIDE_HEAD 10
#define ELIDE_TAIL 5
/* table() and load make at most 256 columns; wider tables print their first 256 */
#define TABLE_MAX_COLS 256

static void cell_text(char *buf, size_t n, double x, int digits)
{
	if (isnan(x) || isinf(x))
		format_number(buf, n, x);
	else
		snprintf(buf, n, "%.*g", digits, x == 0 ? 0.0 : x);
}

/* A column name as people see it: a name from a file may hold control
 * characters, shown escaped (escape.h).  NULL: show the name itself. */
static char *escaped_name(const char *name)
{
	size_t len = strlen(name);
	if (!dps_needs_escape(name, len))
		return NULL;
	size_t n = dps_escape(NULL, 0, name, len) + 1;
	char *s = malloc(n);
	if (s)
		dps_escape(s, n, name, len);
	return s;
}

int (*dps_table_width)(void);

/* Rows [from, to) of the columns cols[0..k) under their header. */
static int print_block(FILE *f, const dps_table *t, size_t from, size_t to, int elide, int digits,
                       const size_t *cols, size_t k, const size_t *width, const char *const *name)
{
	char buf[64];
	for (size_t c = 0; c < k; c++)
		fprintf(f, "%s%*s", c ? "  " : "", (int)width[cols[c]], name[cols[c]]);
	fputc('\n', f);
	for (size_t i = from; i < to; i++) {
		if (dps_interrupt_flag || ferror(f))
			return -1;
		if (elide && i == from + ELIDE_HEAD) {
			fprintf(f, "  ... %zu more rows ...\n", to - from - ELIDE_HEAD - ELIDE_TAIL);
			i = to - ELIDE_TAIL;
		}
		for (size_t c = 0; c < k; c++) {
			cell_text(buf, sizeof buf, dps_table_get(t, i, cols[c]), digits);
			fprintf(f, "%s%*s", c ? "  " : "", (int)width[cols[c]], buf);
		}
		fputc('\n', f);
	}
	return 0;
}

int table_print(FILE *f, const dps_table *t, size_t from, size_t to, int mode, int digits)
{
	size_t nc = t->ncols;
	size_t width[TABLE_MAX_COLS], cols[TABLE_MAX_COLS];
	const char *name[TABLE_MAX_COLS];
	char *escaped[TABLE_MAX_COLS];
	char buf[64];
	int rc = -1;
	if (nc > TABLE_MAX_COLS)
		nc = TABLE_MAX_COLS;
	for (size_t j = 0; j < nc; j++) {
		escaped[j] = escaped_name(t->names[j]);
		name[j] = escaped[j] ? escaped[j] : t->names[j];
	}
	int elide = mode == TABLE_ELIDE && to - from > ELIDE_HEAD + ELIDE_TAIL + 1;
	for (size_t j = 0; j < nc; j++) {
		width[j] = strlen(name[j]);
		for (size_t i = from; i < to; i++) {
			if (dps_interrupt_flag)
				goto done;
			if (elide && i == from + ELIDE_HEAD)
				i = to - ELIDE_TAIL;
			cell_text(buf, sizeof buf, dps_table_get(t, i, j), digits);
			size_t w = strlen(buf);
			if (w > width[j])
				width[j] = w;
		}
	}
	/* wider than the terminal: blocks of columns that fit, each after the
	 * first column again (A1, E, mode: what tells the rows apart), one
	 * under the other, instead of lines the terminal wraps into pairs */
	const int w = dps_table_width ? dps_table_width() : 0;
	size_t next = 0;
	do {
		size_t k = 0, used = 0;
		if (next > 0) {
			cols[k++] = 0;
			used = width[0];
			fputc('\n', f);
		}
		/* at least one column not shown yet, then as many as fit */
		while (next < nc && (k == (next > 0) || w <= 0 || used + 2 + width[next] <= (size_t)w)) {
			used += (k ? 2 : 0) + width[next];
			cols[k++] = next++;
		}
		if (print_block(f, t, from, to, elide, digits, cols, k, width, name))
			goto done;
	} while (next < nc);
	if (to == from)
		fputs("(no rows)\n", f);
	rc = 0;
done:
	for (size_t j = 0; j < nc; j++)
		free(escaped[j]);
	return rc;
}

/* The shortest of %.15g, %.16g, %.17g that reads back as x. */
static void exact_text(char *buf, size_t n, double x)
{
	for (int digits = 15; digits <= 17; digits++) {
		snprintf(buf, n, "%.*g", digits, x);
		if (strtod(buf, NULL) == x)
			return;
	}
}

int table_print_tsv(FILE *f, const dps_table *t, int exact)
{
	char buf[64];
	for (size_t j = 0; j < t->ncols; j++)
		fprintf(f, "%s%s", j ? "\t" : "", t->names[j]);
	fputc('\n', f);
	for (size_t i = 0; i < t->nrows; i++) {
		if (dps_interrupt_flag || ferror(f))
			return -1;
		for (size_t j = 0; j < t->ncols; j++) {
			double x = dps_table_get(t, i, j);
			if (isnan(x) || isinf(x))
				format_number(buf, sizeof buf, x);
			else if (exact)
				exact_text(buf, sizeof buf, x == 0 ? 0.0 : x);
			else
				snprintf(buf, sizeof buf, "%.15g", x == 0 ? 0.0 : x);
			fprintf(f, "%s%s", j ? "\t" : "", buf);
		}
		fputc('\n', f);
	}
	return 0;
}
