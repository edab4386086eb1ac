/* check.h: the one reporting helper of the core's unit tests: each check
 * prints "ok: ..." or "FAIL: ..." and the program exits 1 if any failed. */
#ifndef DPS_TEST_CHECK_H
#define DPS_TEST_CHECK_H

#include <stdarg.h>
#include <stdio.h>

static int check_failures;

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
static void check(int ok, const char *fmt, ...)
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

static int check_done(void)
{
	return check_failures ? 1 : 0;
}

#endif
