/* format_g_test.c: format_g (lang/format.c), the hand-written %.*g that
 * prints aligned tables, against the C library's own snprintf "%.*g",
 * which is the reference: the same bytes for every precision 0-17 on edge
 * cases (zeros, infinities, NaNs, subnormals, the largest and smallest
 * doubles, powers of ten and their neighbours, the switch between the f
 * and e styles, carries such as 9.9999999995), on random bit patterns (every
 * exponent), on random values over 1e-30..1e30 (the range format_g computes
 * itself, and past it), on decimal rounding boundaries and their
 * neighbours, and on exact binary ties c / 2^k (round half to even).
 * DPS_FORMAT_G_N=n sets the random values of each kind (default 10000, each
 * at all 18 precisions: some 2 million comparisons). */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "lang/format.h"

static uint64_t rng = 0x9e3779b97f4a7c15ull;

/* splitmix64 */
static uint64_t next_u64(void)
{
	uint64_t z = (rng += 0x9e3779b97f4a7c15ull);
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
	return z ^ (z >> 31);
}

static double uniform(void)
{
	return (double)(next_u64() >> 11) * 0x1p-53;
}

static long compared, differ;

/* x at precision p, both ways; the first few differences are shown. */
static void compare(double x, int p)
{
	char want[64], got[FORMAT_G_MAX + 8];
	int wn = snprintf(want, sizeof want, "%.*g", p, x);
	memset(got, 'X', sizeof got);
	size_t gn = format_g(got, x, p);
	compared++;
	if (wn < 0 || gn != (size_t)wn || gn >= FORMAT_G_MAX || strcmp(got, want) != 0) {
		if (differ++ < 20) {
			uint64_t bits;
			memcpy(&bits, &x, sizeof bits);
			printf("FAIL: %%.%dg of %a (bits %016llx): snprintf \"%s\", format_g \"%.*s\" (%zu bytes)\n", p, x,
			       (unsigned long long)bits, want, (int)(gn < FORMAT_G_MAX ? gn : FORMAT_G_MAX), got, gn);
		}
	}
}

static void all_precisions(double x)
{
	for (int p = 0; p <= 17; p++) {
		compare(x, p);
		compare(-x, p);
	}
}

/* The decimal string s read as a double, and its neighbours. */
static void around(const char *s)
{
	double x = strtod(s, NULL);
	all_precisions(x);
	all_precisions(nextafter(x, INFINITY));
	all_precisions(nextafter(x, 0));
}

int main(void)
{
	const char *nenv = getenv("DPS_FORMAT_G_N");
	long n = nenv ? atol(nenv) : 10000;
	if (n < 1)
		n = 1;

	/* edge cases */
	const double edge[] = {0.0, 1.0, 0.5, 0.1, 2.5, 1.5, 0.25, 0.125, 9.5, 10.0, 100.0, 1e-4, 1e-5, 1e16, 1e17,
	                       1e21, 1e22, 1e23, 1e-22, 1e-23, 123456789012.0, 9.9999999995, 0.00099999999995,
	                       DBL_MAX, DBL_MIN, DBL_TRUE_MIN, DBL_MIN / 3, 0x1p-1000, 0x1p1000, 0x1p52, 0x1p53,
	                       0x1p63, 0x1p64, 0x1p127, 0x1p128, M_PI, M_E, 1.0 / 3, 2.0 / 3};
	for (size_t i = 0; i < sizeof edge / sizeof edge[0]; i++) {
		all_precisions(edge[i]);
		all_precisions(nextafter(edge[i], INFINITY));
		all_precisions(nextafter(edge[i], 0));
	}
	const double special[] = {INFINITY, -INFINITY, NAN, -NAN, -0.0};
	for (size_t i = 0; i < sizeof special / sizeof special[0]; i++)
		for (int p = 0; p <= 17; p++)
			compare(special[i], p);
	/* powers of ten and halfway points 5 10^j, with their neighbours */
	for (int j = -40; j <= 40; j++) {
		char s[32];
		snprintf(s, sizeof s, "1e%d", j);
		around(s);
		snprintf(s, sizeof s, "5e%d", j);
		around(s);
		snprintf(s, sizeof s, "9.5e%d", j);
		around(s);
	}
	check(differ == 0, "format_g: edge cases, powers of ten and their neighbours, at precisions 0-17 (%ld compared)",
	      compared);

	/* random bit patterns: every exponent, subnormals, NaNs */
	long before = compared, bad = differ;
	for (long i = 0; i < n; i++) {
		uint64_t b = next_u64();
		double x;
		memcpy(&x, &b, sizeof x);
		all_precisions(x);
	}
	check(differ == bad, "format_g: %ld random bit patterns (%ld compared)", n, compared - before);

	/* random values, log-uniform over 1e-30..1e30 */
	before = compared, bad = differ;
	for (long i = 0; i < n; i++)
		all_precisions(pow(10.0, -30 + 60 * uniform()) * (1 + uniform()));
	check(differ == bad, "format_g: %ld random values over 1e-30..1e30 (%ld compared)", n, compared - before);

	/* decimal rounding boundaries: p + 1 digits ending in 5, and the
	 * doubles nearest them on each side; and 99..9 with p + 1 nines (the
	 * carry to the next power of ten) */
	before = compared, bad = differ;
	for (long i = 0; i < n / 4; i++) {
		int p = 1 + (int)(next_u64() % 17), j = (int)(next_u64() % 61) - 30;
		char s[64];
		unsigned long long lo = 1;
		for (int d = 1; d < p; d++)
			lo *= 10;
		unsigned long long a = lo + next_u64() % (9 * lo);   /* p digits */
		snprintf(s, sizeof s, "%llu5e%d", a, j);
		around(s);
		snprintf(s, sizeof s, "%.*s%se%d", p + 1, "999999999999999999", "", j);
		around(s);
	}
	check(differ == bad, "format_g: %ld decimal rounding boundaries and their neighbours (%ld compared)", n / 4,
	      compared - before);

	/* exact binary ties: c / 2^k and c 2^k (c odd) have a last digit 5
	 * where they are rounded at one digit fewer than they have */
	before = compared, bad = differ;
	for (long i = 0; i < n; i++) {
		int bitsc = 1 + (int)(next_u64() % 53), k = (int)(next_u64() % 70);
		uint64_t c = (next_u64() >> (64 - bitsc)) | 1;
		all_precisions(ldexp((double)c, -k));
		all_precisions(ldexp((double)c, k));
	}
	check(differ == bad, "format_g: %ld exact binary ties c / 2^k and c 2^k (%ld compared)", 2 * n,
	      compared - before);

	printf("%ld comparisons, %ld different\n", compared, differ);
	return check_done();
}
