/* tsv.c: tables in files (tsv.h): save writes one through the one
 * writer of files (outfile.h), load reads one back, checking every line. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lang/escape.h"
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
	int stopped = table_print_tsv(dps_outfile_stream(of), t, 1);
	if (dps_outfile_close(of, !stopped, why, nwhy))
		return -1;
	if (stopped)
		snprintf(why, nwhy, "interrupted");
	return stopped ? -1 : 0;
}

/* Split s in place at sep into at most max fields.  A CSV field (sep ',')
 * loses the blanks around it and one pair of double quotes, as
 * spreadsheets write names: "A1","A2". */
static size_t split_fields(char *s, char sep, char **field, size_t max)
{
	size_t n = 0;
	for (;;) {
		char *t = strchr(s, sep);
		if (t)
			*t = '\0';
		if (sep == ',') {
			while (*s == ' ')
				s++;
			size_t l = strlen(s);
			while (l && s[l - 1] == ' ')
				s[--l] = '\0';
			if (l >= 2 && s[0] == '"' && s[l - 1] == '"') {
				s[l - 1] = '\0';
				s++;
			}
		}
		if (n < max)
			field[n] = s;
		n++;
		if (!t)
			break;
		s = t + 1;
	}
	return n;
}

/* A number as written in a table: decimal (strtod would also read 0x10 as
 * 16), within the range of doubles both ways.  0, or -1 and why. */
static int read_number(const char *s, int lineno, size_t col, double *x, char *why, size_t nwhy)
{
	char shown[64];
	dps_escape(shown, sizeof shown, s, strlen(s) > 40 ? 40 : strlen(s));
	char *endp;
	errno = 0;
	*x = strtod(s, &endp);
	if (endp == s || *endp || strpbrk(s, "xX")) {
		snprintf(why, nwhy, "line %d, column %zu: '%s' is not a %snumber", lineno, col, shown,
		         endp != s && !*endp ? "decimal " : "");
		return -1;
	}
	if (errno == ERANGE && isinf(*x)) {
		snprintf(why, nwhy, "line %d, column %zu: '%s' is beyond the range of numbers (about 1.8e308)", lineno,
		         col, shown);
		return -1;
	}
	if (errno == ERANGE && *x == 0) {
		snprintf(why, nwhy, "line %d, column %zu: '%s' is too small for a number: it would read as 0 "
		         "(the smallest is about 4.9e-324)", lineno, col, shown);
		return -1;
	}
	return 0;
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

/* The header's names: each given, none twice (as table() wants them), and
 * none with a control character or bytes that are not UTF-8 (a name is
 * printed in every table and in messages). */
static int check_names(char **field, size_t n, int lineno, char *why, size_t nwhy)
{
	for (size_t j = 0; j < n; j++) {
		if (!field[j][0]) {
			snprintf(why, nwhy, "column %zu of the header (line %d) has no name", j + 1, lineno);
			return -1;
		}
		if (dps_needs_escape(field[j], strlen(field[j]))) {
			char shown[80];
			dps_escape(shown, sizeof shown, field[j], strlen(field[j]) > 40 ? 40 : strlen(field[j]));
			snprintf(why, nwhy, "column %zu of the header (line %d) is named '%s', with a control character or "
			         "a byte that is not UTF-8", j + 1, lineno, shown);
			return -1;
		}
		for (size_t k = 0; k < j; k++)
			if (strcmp(field[k], field[j]) == 0) {
				snprintf(why, nwhy, "the header (line %d) names column '%.60s' twice", lineno, field[j]);
				return -1;
			}
	}
	return 0;
}

/* A file holds one table: a header line of names, then rows of numbers,
 * nothing after a blank line but more blank lines; lines that begin with
 * # are comments.  Fields are separated by tabs, or by commas (CSV) when
 * the header has commas and no tab.  A number too large for a double
 * (1e400) or too small (1e-400) is an error, not inf or 0, and so is one
 * that is not decimal (0x10); "inf" and "nan" read as written. */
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
	char sep = '\t';
	while (line < end) {
		char *nl = memchr(line, '\n', (size_t)(end - line));
		if (nl)
			*nl = '\0';
		lineno++;
		size_t l = strlen(line);
		if (l && line[l - 1] == '\r')
			line[--l] = '\0';
		if (line[0] == '#') {   /* a comment, as gnuplot and numpy write them */
			line = nl ? nl + 1 : end;
			continue;
		}
		if (l == 0) {
			if (nl && !all_blank(nl + 1, end)) {
				snprintf(why, nwhy, "line %d is empty, and more follows: a file holds one table", lineno);
				goto fail;
			}
			break;
		}
		if (!t)   /* the header says how fields are separated: tabs, else commas */
			sep = strchr(line, '\t') || !strchr(line, ',') ? '\t' : ',';
		size_t nf = split_fields(line, sep, field, MAXC);
		if (nf > MAXC) {
			snprintf(why, nwhy, "line %d has more than %d columns", lineno, MAXC);
			goto fail;
		}
		if (!t) {
			if (check_names(field, nf, lineno, why, nwhy))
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
			for (size_t j = 0; j < nf; j++)
				if (read_number(field[j], lineno, j + 1, &row[j], why, nwhy))
					goto fail;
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
