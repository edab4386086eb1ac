/* tsv.c: tables in files (tsv.h): save writes one through the one
 * writer of files (outfile.h), load reads one back, checking every line. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lang/outfile.h"
#include "lang/print.h"
#include "lang/readfile.h"
#include "lang/tsv.h"

int dps_save_tsv(const dps_table *t, const char *path, char *why, size_t nwhy)
{
	if (!dps_file_access) {
		snprintf(why, nwhy, "file access is off");
		return -1;
	}
	dps_outfile *of = dps_outfile_open(path, why, nwhy);
	if (!of)
		return -1;
	int stopped = table_print_tsv(dps_outfile_stream(of), t);
	if (dps_outfile_close(of, !stopped, why, nwhy))
		return -1;
	if (stopped)
		snprintf(why, nwhy, "interrupted");
	return stopped ? -1 : 0;
}

/* Split s in place at tabs into at most max fields. */
static size_t split_tabs(char *s, char **field, size_t max)
{
	size_t n = 0;
	for (;;) {
		if (n < max)
			field[n] = s;
		n++;
		char *t = strchr(s, '\t');
		if (!t)
			break;
		*t = '\0';
		s = t + 1;
	}
	return n;
}

/* The line number of byte p of text. */
static int line_of(const char *text, const char *p)
{
	int n = 1;
	for (const char *q = text; q < p; q++)
		n += *q == '\n';
	return n;
}

/* Only blank lines from p to end. */
static int all_blank(const char *p, const char *end)
{
	for (; p < end; p++)
		if (*p != '\n' && *p != '\r')
			return 0;
	return 1;
}

/* The header's names: each given, none twice (as table() wants them). */
static int check_names(char **field, size_t n, char *why, size_t nwhy)
{
	for (size_t j = 0; j < n; j++) {
		if (!field[j][0]) {
			snprintf(why, nwhy, "column %zu of the header (line 1) has no name", j + 1);
			return -1;
		}
		for (size_t k = 0; k < j; k++)
			if (strcmp(field[k], field[j]) == 0) {
				snprintf(why, nwhy, "the header (line 1) names column '%.60s' twice", field[j]);
				return -1;
			}
	}
	return 0;
}

/* A file holds one table: a header line of names, then rows of numbers,
 * nothing after a blank line but more blank lines.  A number too large for
 * a double (1e400) is an error, not inf; "inf" and "nan" read as written. */
int dps_load_tsv(const char *path, dps_table **out, char *why, size_t nwhy)
{
	char *text;
	size_t len;
	if (dps_read_file(path, &text, &len, why, nwhy))
		return -1;
	enum { MAXC = 256 };
	char *field[MAXC];
	double row[MAXC];
	dps_table *t = NULL;
	const char *nul = memchr(text, '\0', len);
	if (nul) {
		snprintf(why, nwhy, "line %d holds a NUL byte (this is not a text file)", line_of(text, nul));
		goto fail;
	}
	char *line = text, *end = text + len;
	if (len >= 3 && memcmp(text, "\xEF\xBB\xBF", 3) == 0)
		line += 3;   /* a byte order mark, as some spreadsheets write */
	int lineno = 0;
	while (line < end) {
		char *nl = memchr(line, '\n', (size_t)(end - line));
		if (nl)
			*nl = '\0';
		lineno++;
		size_t l = strlen(line);
		if (l && line[l - 1] == '\r')
			line[--l] = '\0';
		if (l == 0) {
			if (nl && !all_blank(nl + 1, end)) {
				snprintf(why, nwhy, "line %d is empty, and more follows: a file holds one table", lineno);
				goto fail;
			}
			break;
		}
		size_t nf = split_tabs(line, field, MAXC);
		if (nf > MAXC) {
			snprintf(why, nwhy, "line %d has more than %d columns", lineno, MAXC);
			goto fail;
		}
		if (!t) {
			if (check_names(field, nf, why, nwhy))
				goto fail;
			t = dps_table_new(nf, (const char *const *)field);
			if (!t) {
				snprintf(why, nwhy, "out of memory");
				goto fail;
			}
		} else {
			if (nf != t->ncols) {
				snprintf(why, nwhy, "line %d has %zu fields, the header %zu", lineno, nf, t->ncols);
				goto fail;
			}
			for (size_t j = 0; j < nf; j++) {
				char *endp;
				errno = 0;
				row[j] = strtod(field[j], &endp);
				if (endp == field[j] || *endp) {
					snprintf(why, nwhy, "line %d, column %zu: '%.40s' is not a number", lineno, j + 1, field[j]);
					goto fail;
				}
				if (errno == ERANGE && isinf(row[j])) {
					snprintf(why, nwhy, "line %d, column %zu: '%.40s' is beyond the range of numbers (about 1.8e308)",
					         lineno, j + 1, field[j]);
					goto fail;
				}
			}
			if (dps_table_add_row(t, row)) {
				snprintf(why, nwhy, "out of memory");
				goto fail;
			}
		}
		line = nl ? nl + 1 : end;
	}
	if (!t) {
		snprintf(why, nwhy, "the file is empty (no header line)");
		goto fail;
	}
	free(text);
	*out = t;
	return 0;
fail:
	dps_table_free(t);
	free(text);
	return -1;
}
