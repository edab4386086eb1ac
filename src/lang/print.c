/* print.c: writes tables as aligned text or TSV. */
#include <math.h>
#include <string.h>

#include "lang/eval.h"
#include "lang/print.h"
#include "lang/value.h"

#define ELIDE_HEAD 10
#define ELIDE_TAIL 5
/* table() and load make at most 256 columns; wider tables print their first 256 */
#define TABLE_MAX_COLS 256

static void cell_text(char *buf, size_t n, double x)
{
	if (isnan(x) || isinf(x))
		format_number(buf, n, x);
	else
		snprintf(buf, n, "%.10g", x == 0 ? 0.0 : x);
}

int table_print(FILE *f, const dps_table *t, size_t from, size_t to, int mode)
{
	size_t nc = t->ncols;
	size_t width[TABLE_MAX_COLS];
	char buf[64];
	if (nc > TABLE_MAX_COLS)
		nc = TABLE_MAX_COLS;
	int elide = mode == TABLE_ELIDE && to - from > ELIDE_HEAD + ELIDE_TAIL + 1;
	for (size_t j = 0; j < nc; j++) {
		width[j] = strlen(t->names[j]);
		for (size_t i = from; i < to; i++) {
			if (dps_interrupt_flag)
				return -1;
			if (elide && i == from + ELIDE_HEAD)
				i = to - ELIDE_TAIL;
			cell_text(buf, sizeof buf, dps_table_get(t, i, j));
			size_t w = strlen(buf);
			if (w > width[j])
				width[j] = w;
		}
	}
	for (size_t j = 0; j < nc; j++)
		fprintf(f, "%s%*s", j ? "  " : "", (int)width[j], t->names[j]);
	fputc('\n', f);
	for (size_t i = from; i < to; i++) {
		if (dps_interrupt_flag || ferror(f))
			return -1;
		if (elide && i == from + ELIDE_HEAD) {
			fprintf(f, "  ... %zu more rows ...\n", to - from - ELIDE_HEAD - ELIDE_TAIL);
			i = to - ELIDE_TAIL;
		}
		for (size_t j = 0; j < nc; j++) {
			cell_text(buf, sizeof buf, dps_table_get(t, i, j));
			fprintf(f, "%s%*s", j ? "  " : "", (int)width[j], buf);
		}
		fputc('\n', f);
	}
	if (to == from)
		fputs("(no rows)\n", f);
	return 0;
}

int table_print_tsv(FILE *f, const dps_table *t)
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
			else
				snprintf(buf, sizeof buf, "%.15g", x == 0 ? 0.0 : x);
			fprintf(f, "%s%s", j ? "\t" : "", buf);
		}
		fputc('\n', f);
	}
	return 0;
}
