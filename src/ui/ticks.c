/* ticks.c: tick steps, tick values and tick labels.  Values are k*step
 * with tiny ones clamped to 0 (gnuplot's CheckZero), labels the shortest
 * exact format, so they never read -0 or carry binary noise. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ui/ticks.h"

double ticks_step(double lo, double hi, int maxn)
{
	static const double mant[3] = {1, 2, 5};
	if (maxn < 2)
		maxn = 2;
	int e = (int)floor(log10((hi - lo) / maxn)) - 1;
	for (;; e++) {
		for (int m = 0; m < 3; m++) {
			double s = mant[m] * pow(10, e);
			double n = floor(hi / s + 1e-9) - ceil(lo / s - 1e-9) + 1;
			if (n <= maxn)
				return s;
		}
	}
}

void ticks_widen(double *lo, double *hi)
{
	if (!isfinite(*lo) || !isfinite(*hi)) {
		*lo = -1, *hi = 1;
		return;
	}
	if (*lo > *hi) {
		double t = *lo;
		*lo = *hi, *hi = t;
	}
	double mag = fmax(fabs(*lo), fabs(*hi));
	if (*hi - *lo > 1e-9 * mag && *hi - *lo > 1e3 * DBL_MIN)
		return;
	double c = 0.5 * (*lo + *hi);
	double d = fabs(c) > 1e-300 ? 0.1 * fabs(c) : 1;
	*lo = c - d, *hi = c + d;
}

/* The exponent-format label of v with p mantissa decimals, trailing zeros
 * and the exponent's '+' and leading zeros dropped: 2.50e+11 -> 2.5e11. */
static void format_exp(double v, int p, char *buf, int size)
{
	char tmp[48];
	snprintf(tmp, sizeof tmp, "%.*e", p, v);
	char *e = strchr(tmp, 'e');
	char *m_end = e;
	if (memchr(tmp, '.', (size_t)(e - tmp))) {
		while (m_end[-1] == '0')
			m_end--;
		if (m_end[-1] == '.')
			m_end--;
	}
	int ex = 0;
	sscanf(e + 1, "%d", &ex);
	snprintf(buf, (size_t)size, "%.*se%d", (int)(m_end - tmp), tmp, ex);
}

/* Decimals that show every multiple of step exactly (step is 1, 2 or 5
 * times a power of ten). */
static int fixed_decimals(double step)
{
	int d = -(int)floor(log10(step) + 1e-9);
	return d > 0 ? d : 0;
}

static int exp_decimals(double maxabs, double step)
{
	int p = (int)floor(log10(maxabs) + 1e-9) - (int)floor(log10(step) + 1e-9);
	return p > 0 ? p : 0;
}

void ticks_format(double v, double step, char *buf, int size)
{
	if (v == 0) {
		snprintf(buf, (size_t)size, "0");
		return;
	}
	char fixed[64], expo[64];
	snprintf(fixed, sizeof fixed, "%.*f", fixed_decimals(step), v);
	format_exp(v, exp_decimals(fabs(v), step), expo, sizeof expo);
	snprintf(buf, (size_t)size, "%s", strlen(expo) < strlen(fixed) ? expo : fixed);
}

void ticks_nice(double lo, double hi, int maxn, ticks *t)
{
	ticks_widen(&lo, &hi);
	if (maxn > TICKS_MAX)
		maxn = TICKS_MAX;
	double s = ticks_step(lo, hi, maxn);
	double k0 = ceil(lo / s - 1e-9), k1 = floor(hi / s + 1e-9);
	t->step = s;
	t->n = 0;
	double maxabs = 0;
	for (double k = k0; k <= k1 && t->n < TICKS_MAX; k++) {
		double v = k * s;
		if (fabs(v) < 1e-9 * s)
			v = 0;
		t->value[t->n++] = v + 0.0;  /* + 0.0 turns -0 into 0 */
		maxabs = fmax(maxabs, fabs(v));
	}
	/* One format for all labels, so they line up: fixed unless the
	 * exponent form is shorter for the widest value. */
	int fd = fixed_decimals(s);
	int ep = maxabs > 0 ? exp_decimals(maxabs, s) : 0;
	int wfix = 0, wexp = 0;
	for (int i = 0; i < t->n; i++) {
		char a[64], b[64];
		snprintf(a, sizeof a, "%.*f", fd, t->value[i]);
		format_exp(t->value[i], ep, b, sizeof b);
		wfix = fmax(wfix, (int)strlen(a));
		wexp = fmax(wexp, (int)strlen(b));
	}
	int use_exp = wexp < wfix;
	t->width = 0;
	for (int i = 0; i < t->n; i++) {
		char *l = t->label[i];
		if (t->value[i] == 0)
			snprintf(l, TICKS_LABEL, "0");
		else if (use_exp)
			format_exp(t->value[i], ep, l, TICKS_LABEL);
		else
			snprintf(l, TICKS_LABEL, "%.*f", fd, t->value[i]);
		int w = (int)strlen(l);
		if (w > t->width)
			t->width = w;
	}
}
