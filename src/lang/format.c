/* format.c: C formats %d %i %u %x %o %c %f %e %g %s with flags, width and
 * precision, checked against the values given: a wrong count or type is a
 * located error, never undefined behaviour. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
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

/* %.*g by hand.  snprintf's %.10g was 92 % of printing an aligned table's
 * instructions (callgrind); this gives the same bytes in a fraction of the
 * time, from the exact value of the double, with unsigned 128-bit
 * arithmetic: |x| = m 2^e, and the P digits are m 2^e 10^s rounded to an
 * integer (s = P - 1 - X, X the decimal exponent), half to even as the C
 * library rounds in the default rounding mode (dps never sets another).
 * Values whose numerator or denominator would not fit in 128 bits (at 10
 * digits |x| below about 1e-22 or above 1e37; at 17, below 1e-16),
 * precisions above 17 and compilers without the type go to snprintf.
 * tests/unit/format_g_test compares the two. */
#ifdef __SIZEOF_INT128__
__extension__ typedef unsigned __int128 u128;

/* 5^0 .. 5^27, all below 2^64 */
static const uint64_t pow5[28] = {
	1ull, 5ull, 25ull, 125ull, 625ull, 3125ull, 15625ull, 78125ull, 390625ull, 1953125ull, 9765625ull,
	48828125ull, 244140625ull, 1220703125ull, 6103515625ull, 30517578125ull, 152587890625ull,
	762939453125ull, 3814697265625ull, 19073486328125ull, 95367431640625ull, 476837158203125ull,
	2384185791015625ull, 11920928955078125ull, 59604644775390625ull, 298023223876953125ull,
	1490116119384765625ull, 7450580596923828125ull,
};
static const uint64_t pow10[19] = {
	1ull, 10ull, 100ull, 1000ull, 10000ull, 100000ull, 1000000ull, 10000000ull, 100000000ull,
	1000000000ull, 10000000000ull, 100000000000ull, 1000000000000ull, 10000000000000ull,
	100000000000000ull, 1000000000000000ull, 10000000000000000ull, 100000000000000000ull,
	1000000000000000000ull,
};

/* The number of bits of v (0 for 0). */
static int bits128(u128 v)
{
	uint64_t hi = (uint64_t)(v >> 64), lo = (uint64_t)v;
	return hi ? 128 - __builtin_clzll(hi) : lo ? 64 - __builtin_clzll(lo) : 0;
}

/* q = floor(m 2^e 10^s) and how its remainder compares with one half (-1,
 * 0, 1).  0 when it cannot be done exactly in 128 bits (or q >= 2^64). */
static int scale(uint64_t m, int e, int s, uint64_t *q, int *half)
{
	u128 num, den;
	if (s >= 0) {
		if (s > 32)
			return 0;
		u128 p = s < 28 ? (u128)pow5[s] : (u128)pow5[27] * pow5[s - 27];
		num = (u128)m * p;   /* below 2^53 5^32 < 2^128 */
		e += s;
		den = 1;
	} else {
		if (s < -27)
			return 0;
		num = m;
		den = pow5[-s];
		e += s;
	}
	/* now |x| 10^s = num 2^e / den */
	if (e >= 0) {
		if (e >= 128 - bits128(num))
			return 0;
		num <<= e;
	} else {
		if (-e >= 128 - bits128(den))
			return 0;
		den <<= -e;
	}
	u128 qq, r;
	if (den == 1) {
		qq = num;
		r = 0;
	} else if ((den & (den - 1)) == 0) {
		qq = num >> (bits128(den) - 1);
		r = num & (den - 1);
	} else {
		qq = num / den;
		r = num - qq * den;
	}
	if (qq >> 64)
		return 0;
	*q = (uint64_t)qq;
	/* r < den < 2^127 (den's bits were checked against num's shift or
	 * against 128), so 2 r does not overflow */
	*half = 2 * r < den ? -1 : 2 * r > den;
	return 1;
}

/* The digits of |x| rounded to p significant ones (in *q) and its decimal
 * exponent X after that rounding; 0 when scale cannot. */
static int digits_of(double ax, int p, uint64_t *q, int *X)
{
	uint64_t bits;
	memcpy(&bits, &ax, sizeof bits);
	const int be = (int)(bits >> 52);
	uint64_t m = bits & ((1ull << 52) - 1);
	int e;
	if (be == 0)
		e = -1074;
	else {
		m |= 1ull << 52;
		e = be - 1075;
	}
	/* floor(log2 |x|) then floor(log10 |x|), right or one too low (78913 /
	 * 2^18 is log10 2 to 2.6e-6 relative; the loop below corrects by one) */
	const int lg2 = e + 63 - __builtin_clzll(m);
	int k = lg2 >= 0 ? (lg2 * 78913) >> 18 : -((-lg2 * 78913 + (1 << 18) - 1) >> 18);
	uint64_t d;
	int half;
	for (int tries = 0;; tries++) {
		if (tries == 3 || !scale(m, e, p - 1 - k, &d, &half))
			return 0;
		if (d >= pow10[p])
			k++;
		else if (d < pow10[p - 1])
			k--;
		else
			break;
	}
	if (half > 0 || (half == 0 && (d & 1)))
		d++;
	if (d == pow10[p]) {
		d = pow10[p - 1];
		k++;
	}
	*q = d;
	*X = k;
	return 1;
}
#endif

size_t format_g(char *buf, double x, int prec)
{
	if (prec == 0)
		prec = 1;
	char *o = buf;
	if (signbit(x))
		*o++ = '-';
	const double ax = fabs(x);
	if (isnan(x) || isinf(x) || ax == 0) {
		strcpy(o, isnan(x) ? "nan" : isinf(x) ? "inf" : "0");
		return (size_t)(o - buf) + strlen(o);
	}
#ifdef __SIZEOF_INT128__
	uint64_t q;
	int X;
	if (prec <= 17 && digits_of(ax, prec, &q, &X)) {
		/* two digits at a time, from the last */
		static const char pairs[] = "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
		                            "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
		                            "8081828384858687888990919293949596979899";
		char dig[18];
		int left = prec;
		for (; left >= 2; left -= 2, q /= 100)
			memcpy(dig + left - 2, pairs + 2 * (q % 100), 2);
		if (left)
			dig[0] = (char)('0' + q);
		int nd = prec;
		while (nd > 1 && dig[nd - 1] == '0')
			nd--;
		if (X < -4 || X >= prec) {
			/* d[.ddd]e+XX */
			*o++ = dig[0];
			if (nd > 1) {
				*o++ = '.';
				memcpy(o, dig + 1, (size_t)nd - 1);
				o += nd - 1;
			}
			*o++ = 'e';
			*o++ = X < 0 ? '-' : '+';
			const int ae = abs(X);
			if (ae >= 100)
				*o++ = (char)('0' + ae / 100);
			*o++ = (char)('0' + ae / 10 % 10);
			*o++ = (char)('0' + ae % 10);
		} else if (X >= 0) {
			/* ddd[.ddd]: X + 1 digits before the point */
			const int ni = X + 1;
			memcpy(o, dig, (size_t)ni);
			o += ni;
			if (nd > ni) {
				*o++ = '.';
				memcpy(o, dig + ni, (size_t)(nd - ni));
				o += nd - ni;
			}
		} else {
			/* 0.000ddd */
			*o++ = '0';
			*o++ = '.';
			for (int i = 0; i < -X - 1; i++)
				*o++ = '0';
			memcpy(o, dig, (size_t)nd);
			o += nd;
		}
		*o = '\0';
		return (size_t)(o - buf);
	}
#endif
	const int n = snprintf(buf, FORMAT_G_MAX, "%.*g", prec, x);
	return n < 0 ? 0 : n < FORMAT_G_MAX ? (size_t)n : FORMAT_G_MAX - 1;   /* what buf holds */
}
