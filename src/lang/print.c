/* print.c: writes tables as aligned text (names escaped) or TSV (as they are). */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "lang/escape.h"
#include "lang/format.h"
#include "lang/interp.h"
#include "lang/print.h"
#include "lang/value.h"

#define ELIDE_HEAD 10
#define ELIDE_TAIL 5
/* table() and load make at most 256 columns; wider tables print their first 256 */
#define TABLE_MAX_COLS 256

/* A cell as %.*g shows it (format_g: snprintf's bytes, several times
 * faster), never "-0"; NaN and infinities as format_number.  Its length. */
static size_t cell_text(char *buf, size_t n, double x, int digits)
{
	if (isnan(x) || isinf(x)) {
		format_number(buf, n, x);
		return strlen(buf);
	}
	return format_g(buf, x == 0 ? 0.0 : x, digits);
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

/* A line of n bytes ending in a newline, written at once but for the
 * newline: a write that fails drops what the stream held, and the newline
 * written after it stays in the stream, so that the statement's last flush
 * (eval.c) fails again and says why (errno). */
static void write_line(FILE *f, const char *line, size_t n)
{
	fwrite(line, 1, n - 1, f);
	fputc('\n', f);
}

/* The cells of the rows shown, each formatted once (formatting is most of
 * the cost of printing: with snprintf, formatting twice, for the widths
 * and then for the rows, took 3.1 us a row of 7 columns), kept one after
 * another in text: the r-th row shown starts at text[start[r]], its cell j
 * is len[r * nc + j] bytes long.  The rows kept are bounded:
 * PRINT_KEEP_ROWS rows and PRINT_KEEP_CELLS cells at most (their starts 8
 * bytes a row, their lengths a byte a cell, beside the table's own 8 a
 * cell: 32 MB each at most) and PRINT_KEEP_BYTES of text; the rows after
 * those are formatted again when printed. */
#define PRINT_KEEP_BYTES ((size_t)1 << 27)
#define PRINT_KEEP_ROWS ((size_t)1 << 22)
#define PRINT_KEEP_CELLS ((size_t)1 << 25)
#define CELL_MAX 64
_Static_assert(CELL_MAX >= FORMAT_G_MAX, "a cell holds format_g's text");
typedef struct {
	const dps_table *t;
	size_t from, to, nc, nshown;
	int elide, digits;
	char *text;
	size_t used, cap;
	size_t *start;          /* of each row kept */
	unsigned char *len;     /* of each cell kept (< CELL_MAX) */
	size_t nkept;           /* rows kept */
} cells;

/* The table row of the r-th row shown. */
static size_t row_of(const cells *cs, size_t r)
{
	return cs->elide && r >= ELIDE_HEAD ? cs->to - ELIDE_TAIL + (r - ELIDE_HEAD) : cs->from + r;
}

/* Format every cell shown, keeping the rows that fit, and the columns'
 * widths.  -1 when Ctrl-C stopped it. */
static int cells_format(cells *cs, size_t *width)
{
	char buf[CELL_MAX];
	const size_t nc = cs->nc, n = cs->nshown;
	size_t nk = n < PRINT_KEEP_ROWS ? n : PRINT_KEEP_ROWS;
	if (nk > PRINT_KEEP_CELLS / nc)
		nk = PRINT_KEEP_CELLS / nc;
	size_t cap = nk * nc < PRINT_KEEP_BYTES / 16 ? nk * nc * 16 : PRINT_KEEP_BYTES;
	cs->start = malloc(nk * sizeof *cs->start);
	cs->len = cs->start ? malloc(nk * nc) : NULL;
	cs->text = cs->len ? malloc(cap + 1) : NULL;
	cs->cap = cs->text ? cap : 0;
	int keep = cs->text != NULL;
	for (size_t r = 0; r < n; r++) {
		if (dps_interrupt_flag)
			return -1;
		keep = keep && r < nk;
		const size_t i = row_of(cs, r), at = cs->used;
		for (size_t j = 0; j < nc; j++) {
			const size_t len = cell_text(buf, sizeof buf, dps_table_get(cs->t, i, j), cs->digits);
			if (len > width[j])
				width[j] = len;
			if (keep && cs->used + len > cs->cap) {
				/* grow up to the bound, else keep no more rows */
				size_t c2 = cs->cap < PRINT_KEEP_BYTES / 2 ? 2 * cs->cap : PRINT_KEEP_BYTES;
				char *t = c2 >= cs->used + len ? realloc(cs->text, c2 + 1) : NULL;
				if (t) {
					cs->text = t;
					cs->cap = c2;
				} else
					keep = 0;
			}
			if (keep) {
				memcpy(cs->text + cs->used, buf, len);
				cs->used += len;
				cs->len[r * nc + j] = (unsigned char)len;
			}
		}
		if (keep) {
			cs->start[r] = at;
			cs->nkept = r + 1;
		}
	}
	return 0;
}

/* The rows shown of the columns cols[0..k) under their header, each line
 * built in line (long enough for the widths) and written at once. */
static int print_block(FILE *f, const cells *cs, const size_t *cols, size_t k, const size_t *width,
                       const char *const *name, char *line)
{
	char scratch[CELL_MAX];
	for (size_t c = 0; c < k; c++)
		fprintf(f, "%s%*s", c ? "  " : "", (int)width[cols[c]], name[cols[c]]);
	fputc('\n', f);
	for (size_t r = 0; r < cs->nshown; r++) {
		if (dps_interrupt_flag || ferror(f))
			return -1;
		if (cs->elide && r == ELIDE_HEAD)
			fprintf(f, "  ... %zu more rows ...\n", cs->to - cs->from - ELIDE_HEAD - ELIDE_TAIL);
		/* where the row's cells start (kept), or each formatted again */
		const int kept = r < cs->nkept;
		size_t at[TABLE_MAX_COLS + 1];
		if (kept) {
			at[0] = cs->start[r];
			for (size_t j = 0; j < cs->nc; j++)
				at[j + 1] = at[j] + cs->len[r * cs->nc + j];
		}
		char *p = line;
		for (size_t c = 0; c < k; c++) {
			const size_t j = cols[c];
			const char *s = scratch;
			size_t len;
			if (kept) {
				s = cs->text + at[j];
				len = cs->len[r * cs->nc + j];
			} else {
				len = cell_text(scratch, sizeof scratch, dps_table_get(cs->t, row_of(cs, r), j), cs->digits);
			}
			const size_t pad = (c ? 2 : 0) + width[j] - len;
			memset(p, ' ', pad);
			memcpy(p + pad, s, len);
			p += pad + len;
		}
		*p++ = '\n';
		write_line(f, line, (size_t)(p - line));
	}
	return 0;
}

int table_print(FILE *f, const dps_table *t, size_t from, size_t to, int mode, int digits)
{
	size_t nc = t->ncols;
	size_t width[TABLE_MAX_COLS], cols[TABLE_MAX_COLS];
	const char *name[TABLE_MAX_COLS];
	char *escaped[TABLE_MAX_COLS], *line = NULL;
	int rc = -1;
	if (nc > TABLE_MAX_COLS)
		nc = TABLE_MAX_COLS;
	cells cs = {.t = t, .from = from, .to = to, .nc = nc, .digits = digits};
	cs.elide = mode == TABLE_ELIDE && to - from > ELIDE_HEAD + ELIDE_TAIL + 1;
	cs.nshown = cs.elide ? ELIDE_HEAD + ELIDE_TAIL : to - from;
	size_t linelen = 1;
	for (size_t j = 0; j < nc; j++) {
		escaped[j] = escaped_name(t->names[j]);
		name[j] = escaped[j] ? escaped[j] : t->names[j];
		width[j] = strlen(name[j]);
	}
	if (nc > 0 && cells_format(&cs, width))
		goto done;
	for (size_t j = 0; j < nc; j++)
		linelen += 2 + width[j];
	if (!(line = malloc(linelen)))
		goto done;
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
		if (print_block(f, &cs, cols, k, width, name, line))
			goto done;
	} while (next < nc);
	if (to == from)
		fputs("(no rows)\n", f);
	rc = 0;
done:
	for (size_t j = 0; j < nc; j++)
		free(escaped[j]);
	free(line);
	free(cs.text);
	free(cs.len);
	free(cs.start);
	return rc;
}

/* The shortest of %.15g, %.16g, %.17g that reads back as x. */
static size_t exact_text(char *buf, double x)
{
	size_t n = 0;
	for (int digits = 15; digits <= 17; digits++) {
		n = format_g(buf, x, digits);
		if (strtod(buf, NULL) == x)
			break;
	}
	return n;
}

void table_print_tsv_header(FILE *f, const dps_table *t)
{
	for (size_t j = 0; j < t->ncols; j++)
		fprintf(f, "%s%s", j ? "\t" : "", t->names[j]);
	fputc('\n', f);
}

/* A row built in one line (a tab or newline after each cell) and written
 * at once (write_line). */
void table_print_tsv_row(FILE *f, const double *row, size_t ncols, int exact)
{
	char line[4096];
	char *p = line;
	for (size_t j = 0; j < ncols; j++) {
		double x = row[j];
		if (p - line > (ptrdiff_t)(sizeof line - CELL_MAX - 1)) {
			fwrite(line, 1, (size_t)(p - line), f);
			p = line;
		}
		if (isnan(x) || isinf(x)) {
			format_number(p, CELL_MAX, x);
			p += strlen(p);
		} else if (exact)
			p += exact_text(p, x == 0 ? 0.0 : x);
		else
			p += format_g(p, x == 0 ? 0.0 : x, 15);
		*p++ = j + 1 < ncols ? '\t' : '\n';
	}
	if (!ncols)
		*p++ = '\n';
	write_line(f, line, (size_t)(p - line));
}

int table_print_tsv(FILE *f, const dps_table *t, int exact)
{
	table_print_tsv_header(f, t);
	for (size_t i = 0; i < t->nrows; i++) {
		if (dps_interrupt_flag || ferror(f))
			return -1;
		table_print_tsv_row(f, t->data + i * t->ncols, t->ncols, exact);
	}
	return 0;
}
