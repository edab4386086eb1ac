/* format.c: C formats %d %i %u %x %o %c %f %e %g %s with flags, width and
 * precision, checked against the values given: a wrong count or type is a
 * located error, never undefined behaviour. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lang/format.h"

/* Widths and precisions beyond this are refused: each one is memory. */
#define FORMAT_MAX_WIDTH 10000

typedef struct {
	char *s;
	size_t n, cap;
	int bad;         /* 1: no memory, 2: longer than DPS_MAX_STRING, 3: Ctrl-C */
} strbuf;

static void sb_add(strbuf *b, const char *s, size_t n)
{
	if (b->bad)
		return;
	if (b->n + n > DPS_MAX_STRING) {
		b->bad = 2;
		return;
	}
	if (b->n + n + 1 > b->cap) {
		size_t cap = b->cap ? b->cap : 64;
		while (cap < b->n + n + 1)
			cap *= 2;
		char *ns = realloc(b->s, cap);
		if (!ns) {
			b->bad = 1;
			return;
		}
		b->s = ns;
		b->cap = cap;
	}
	memcpy(b->s + b->n, s, n);
	b->n += n;
	b->s[b->n] = '\0';
}

static ssize_t sb_write(void *cookie, const char *buf, size_t n)
{
	strbuf *b = cookie;
	sb_add(b, buf, n);
	return b->bad ? -1 : (ssize_t)n;
}

/* A value as %s shows it: like print, lists in brackets.  It is printed
 * straight into b, so that printing stops at the first byte past the
 * limit (a list holding one long string many times) or at Ctrl-C. */
static void sb_value(strbuf *b, value v)
{
	FILE *f = fopencookie(b, "w", (cookie_io_functions_t){.write = sb_write});
	if (!f) {
		b->bad = 1;
		return;
	}
	if (value_print(f, v) && dps_interrupt_flag)
		b->bad = 3;
	fclose(f);
}

int dps_format(dps_interp *in, dps_loc loc, const value *args, size_t n, char **out, size_t *len)
{
	if (n == 0 || args[0].kind != V_STR)
		return dps_fail(in, loc, "the format must be a string, not %s", n ? value_kind_article(args[0]) : "nothing");
	const char *f = as_str(args[0])->s;
	strbuf b = {0};
	size_t next = 1;
	while (*f) {
		if (*f != '%') {
			const char *p = strchr(f, '%');
			size_t k = p ? (size_t)(p - f) : strlen(f);
			sb_add(&b, f, k);
			f += k;
			continue;
		}
		if (f[1] == '%') {
			sb_add(&b, "%", 1);
			f += 2;
			continue;
		}
		/* %[flags][width][.precision]conversion, as C reads it: a flag may
		 * come any number of times (%0000005d is %05d); the spec given to
		 * the C library has each flag once and the numbers as numbers */
		char flags[6] = "";
		size_t nflags = 0;
		for (f++; *f && strchr("-+ #0", *f); f++)
			if (!strchr(flags, *f))
				flags[nflags++] = *f;
		long width = -1, prec = -1;
		for (; *f >= '0' && *f <= '9'; f++)
			width = (width < 0 ? 0 : width > FORMAT_MAX_WIDTH ? FORMAT_MAX_WIDTH + 1 : width * 10) + (*f - '0');
		if (*f == '.')
			for (prec = 0, f++; *f >= '0' && *f <= '9'; f++)
				prec = (prec > FORMAT_MAX_WIDTH ? FORMAT_MAX_WIDTH + 1 : prec * 10) + (*f - '0');
		if (width > FORMAT_MAX_WIDTH || prec > FORMAT_MAX_WIDTH) {
			free(b.s);
			return dps_fail(in, loc, "a width or precision in the format is more than %d", FORMAT_MAX_WIDTH);
		}
		char spec[48];
		size_t k = (size_t)snprintf(spec, 32, "%%%s", flags);
		if (width >= 0)
			k += (size_t)snprintf(spec + k, 32 - k, "%ld", width);
		if (prec >= 0)
			k += (size_t)snprintf(spec + k, 32 - k, ".%ld", prec);
		char conv = *f;
		if (!conv || !strchr("diuxXocfFeEgGs", conv)) {
			free(b.s);
			if (!conv)
				return dps_fail(in, loc, "the format ends inside a '%%' conversion");
			return dps_fail(in, loc, "unknown conversion '%%%c' in the format (use %%d %%f %%e %%g %%s)", conv);
		}
		f++;
		if (next >= n) {
			free(b.s);
			return dps_fail(in, loc, "the format needs more values than the %zu given", n - 1);
		}
		value v = args[next++];
		char *piece = NULL;
		int w = 0;
		if (conv == 's') {
			if (v.kind == V_STR) {
				spec[k++] = 's';
				spec[k] = '\0';
				char *tmp = NULL;
				int m = asprintf(&tmp, spec, as_str(v)->s);
				if (m < 0) {
					free(b.s);
					return dps_fail(in, loc, "out of memory");
				}
				sb_add(&b, tmp, (size_t)m);
				free(tmp);
			} else {
				sb_value(&b, v);
			}
			continue;
		}
		if (v.kind != V_NUM) {
			free(b.s);
			return dps_fail(in, loc, "'%%%c' needs a number, but value %zu is %s", conv, next - 1, value_kind_article(v));
		}
		if (strchr("diuxXoc", conv)) {
			if (!isfinite(v.num) || v.num != floor(v.num) || fabs(v.num) > 9.2e18) {
				free(b.s);
				return dps_fail(in, loc, "'%%%c' needs a whole number, but value %zu is %g", conv, next - 1, v.num);
			}
			if (conv == 'c' || conv == 'u' || conv == 'x' || conv == 'X' || conv == 'o') {
				if (v.num < 0) {
					free(b.s);
					return dps_fail(in, loc, "'%%%c' needs a number >= 0, but value %zu is %g", conv, next - 1, v.num);
				}
			}
			/* strings never hold a NUL byte: everything that takes one (file
			 * names, messages, the C library) would see it end there */
			if (conv == 'c' && (v.num < 1 || v.num > 255)) {
				free(b.s);
				return dps_fail(in, loc, "'%%c' needs a character code from 1 to 255 (a string holds no NUL byte), "
				                "but value %zu is %g", next - 1, v.num);
			}
			if (conv == 'c') {
				spec[k++] = 'c';
				spec[k] = '\0';
				w = asprintf(&piece, spec, (int)v.num);
			} else {
				spec[k++] = 'l';
				spec[k++] = 'l';
				spec[k++] = conv;
				spec[k] = '\0';
				if (conv == 'd' || conv == 'i')
					w = asprintf(&piece, spec, (long long)v.num);
				else
					w = asprintf(&piece, spec, (unsigned long long)v.num);
			}
		} else {
			spec[k++] = conv;
			spec[k] = '\0';
			w = asprintf(&piece, spec, v.num);
		}
		if (w < 0) {
			free(b.s);
			return dps_fail(in, loc, "out of memory");
		}
		sb_add(&b, piece, (size_t)w);
		free(piece);
	}
	if (next < n) {
		free(b.s);
		return dps_fail(in, loc, "the format uses %zu value%s but %zu were given", next - 1, next - 1 == 1 ? "" : "s", n - 1);
	}
	if (b.bad) {
		free(b.s);
		if (b.bad == 3)
			return dps_fail(in, loc, "interrupted");
		if (b.bad == 2)
			return dps_fail(in, loc, "the text would be longer than the limit of %u bytes", DPS_MAX_STRING);
		return dps_fail(in, loc, "out of memory");
	}
	if (dps_charge(in, loc, (double)b.n)) {
		free(b.s);
		return -1;
	}
	if (!b.s)
		sb_add(&b, "", 0);
	*out = b.s;
	*len = b.n;
	return 0;
}
