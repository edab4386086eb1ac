/* check.h: the one reporting helper of the unit tests: check() prints
 * "ok: ..." or "FAIL: ...", CHECK() reports only failures, and the program
 * exits 1 (check_done) if any failed. */
#ifndef DPS_TEST_CHECK_H
#define DPS_TEST_CHECK_H

#include <stdarg.h>
#include <stdio.h>

static int check_failures;

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
static inline void check(int ok, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	fputs(ok ? "ok: " : "FAIL: ", stdout);
	vprintf(fmt, ap);
	putchar('\n');
	va_end(ap);
	if (!ok)
		check_failures++;
}

/* CHECK(cond, fmt, ...): for many small checks, quiet when they pass and
 * located (file:line) when they fail. */
#define CHECK(cond, ...) check_located((cond), __FILE__, __LINE__, __VA_ARGS__)

#if defined(__GNUC__)
__attribute__((format(printf, 4, 5)))
#endif
static inline void check_located(int ok, const char *file, int line, const char *fmt, ...)
{
	if (ok)
		return;
	va_list ap;
	va_start(ap, fmt);
	printf("FAIL: %s:%d: ", file, line);
	vprintf(fmt, ap);
	putchar('\n');
	va_end(ap);
	check_failures++;
}

static inline int check_done(void)
{
	return check_failures ? 1 : 0;
}

#endif
