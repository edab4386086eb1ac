/* check.h: the one-line-per-check reporting of the approximation tests:
 * "ok: ..." or "FAIL: ...", and the exit status 1 after any failure. */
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

static int check_exit(void)
{
	return check_failures ? 1 : 0;
}

#endif
