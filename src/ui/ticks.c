/* ticks.c: tick steps, tick values and tick labels.  Values are k*step
 * with tiny ones clamped to 0 (gnuplot's CheckZero), labels the shortest
 * exact format, so they never read -0 or carry binary noise. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ui/scale.h"
#include "ui/ticks.h"

double ticks_step(double lo, double hi, int maxn)
{
	static const double mant[3] = {1, 2, 5};
	if (maxn < 2)
		maxn = 2;
	scale_widen(&lo, &hi);
	/* lo and hi are then within 1e9 maxn steps of zero, and the first
	 * step tried is a tenth of (hi - lo) / maxn: less than the answer,
	 * which is at least (hi - lo) / (maxn + 1).  The loop is short. */
	int e = (int)floor(log10(scale_half(lo, hi)) + log10(2.0 / maxn)) - 1;
	for (; e <= DBL_MAX_10_EXP; e++) {
		for (int m = 0; m < 3; m++) {
			double s = mant[m] * pow(10, e);
			if (!isfinite(s))
				break;
			double n = floor(hi / s + 1e-9) - ceil(lo / s - 1e-9) + 1;
			if (n <= maxn)
				return s;
		}
	}
	/* [-DBL_MAX, DBL_MAX] with maxn 2: three multiples of 1e308 */
	return 1e308;
}

/* The exponent-format label of v with p mantissa decimals, trailing zeros
 * and the exponent's '+' and leading zeros dropped: 2.50e+11 -> 2.5e11. */
static void format_exp(double v, int p, char *buf, int size)
{
	char tmp[64];
	snprintf(tmp, sizeof tmp, "%.*e", p < 0 ? 0 : p > 17 ? 17 : p, v);
	char *e = strchr(tmp, 'e');
	if (!e) {   /* inf, nan: no exponent to tidy */
		snprintf(buf, (size_t)size, "%s", tmp);
		return;
	}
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

void ticks_nice(double lo, double hi, int maxn, ticks *t)
{
	scale_widen(&lo, &hi);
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
		char b[64];
		format_exp(t->value[i], ep, b, sizeof b);
		wexp = fmax(wexp, (int)strlen(b));
	}
	/* From 1e21 up the widest fixed label has 22 digits or more, and
	 * printing it costs one digit each, up to 309: skip it when the
	 * exponent form is shorter than that anyway (the same choice). */
	if (!(maxabs >= 1e21 && wexp < 22)) {
		for (int i = 0; i < t->n; i++) {
			char a[64];
			snprintf(a, sizeof a, "%.*f", fd, t->value[i]);
			wfix = fmax(wfix, (int)strlen(a));
		}
	} else {
		wfix = 22;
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

/* ------------------------------------------------------------------------
 * Log axes: lo and hi are exponents (log10 of the data).
 * ---------------------------------------------------------------------- */
/* m 10^k, as text: "0.02", "500" when every tick is within 1e-3 .. 1e3
 * (plain), else "2e-5", "1e12" (and "1" for 10^0). */
static void log_label(int m, int k, int plain, char *buf)
{
	if (!plain && k != 0)
		snprintf(buf, TICKS_LABEL, "%de%d", m, k);
	else if (k >= 0)
		snprintf(buf, TICKS_LABEL, "%.0f", m * pow(10, k));
	else
		snprintf(buf, TICKS_LABEL, "%.*f", -k, m * pow(10, k));
}

/* The ticks m 10^k for the mantissas m of mant[] (1 first) and every k*d
 * in [lo, hi]; their count, or TICKS_MAX + 1 when there would be more. */
static int log_ticks(double lo, double hi, double d, const int *mant, int nmant, ticks *t)
{
	double k0 = ceil(lo / d - 1e-9) - 1, k1 = floor(hi / d + 1e-9);
	int n = 0, plain = lo > -3.5 && hi < 3.5;
	for (double j = k0; j <= k1; j++) {
		for (int i = 0; i < nmant; i++) {
			double u = j * d + log10(mant[i]) + 0.0;
			if (u < lo - 1e-9 || u > hi + 1e-9)
				continue;
			if (n == TICKS_MAX)
				return TICKS_MAX + 1;
			t->value[n] = u;
			log_label(mant[i], (int)(j * d), plain, t->label[n]);
			n++;
		}
	}
	t->n = n;
	t->step = d;
	t->width = 0;
	for (int i = 0; i < n; i++)
		if ((int)strlen(t->label[i]) > t->width)
			t->width = (int)strlen(t->label[i]);
	return n;
}

/* The 1-2-5 number after d (itself one). */
static double next_125(double d)
{
	double p = pow(10, floor(log10(d) + 1e-9)), m = d / p;
	return (m < 1.5 ? 2 : m < 3.5 ? 5 : 10) * p;
}

void ticks_log(double lo, double hi, int maxn, ticks *t)
{
	static const int decade[1] = {1}, one_two_five[3] = {1, 2, 5};
	scale_widen(&lo, &hi);
	if (maxn > TICKS_MAX)
		maxn = TICKS_MAX;
	if (maxn < 2)
		maxn = 2;
	double whole = floor(hi + 1e-9) - ceil(lo - 1e-9) + 1;   /* decades 10^k inside */
	if (whole >= 2) {
		/* 1, 2 and 5 times each decade when there is room, else every
		 * d-th decade, d = 1, 2, 5, 10 ... (a few steps: at most 632
		 * decades between the smallest and the largest double) */
		if (3 * whole <= maxn && log_ticks(lo, hi, 1, one_two_five, 3, t) <= maxn)
			return;
		for (double d = 1;; d = next_125(d))
			if (log_ticks(lo, hi, d, decade, 1, t) <= maxn)
				return;
	}
	int n = log_ticks(lo, hi, 1, one_two_five, 3, t);
	if (n >= 2 && n <= maxn)
		return;
	/* less than a decade or two: linear ticks of the data, placed on the
	 * log axis */
	ticks lin;
	ticks_nice(pow(10, lo), pow(10, hi), maxn, &lin);
	t->n = 0;
	t->width = 0;
	for (int i = 0; i < lin.n; i++) {
		if (!(lin.value[i] > 0))
			continue;
		t->value[t->n] = log10(lin.value[i]);
		memcpy(t->label[t->n], lin.label[i], TICKS_LABEL);
		if ((int)strlen(lin.label[i]) > t->width)
			t->width = (int)strlen(lin.label[i]);
		t->n++;
	}
	t->step = lin.step;
}
