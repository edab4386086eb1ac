/* ticks.h: nice axis ticks and their labels (Heckbert-style 1-2-5 steps,
 * generated as k*step so no label reads -0 or 0.30000000000000004). */
#ifndef DPS_TICKS_H
#define DPS_TICKS_H

#define TICKS_MAX 32
#define TICKS_LABEL 24

typedef struct {
	int n;
	double step;
	double value[TICKS_MAX];
	char label[TICKS_MAX][TICKS_LABEL];
	int width;  /* longest label */
} ticks;

/* Smallest 1, 2 or 5 times a power of ten giving at most maxn multiples
 * of it in [lo, hi] (maxn >= 2; lo < hi, both finite). */
double ticks_step(double lo, double hi, int maxn);

/* A non-empty, finite range: an empty or degenerate one (hi - lo tiny
 * next to the values) is widened around its value. */
void ticks_widen(double *lo, double *hi);

/* The ticks k*step inside [lo, hi], at most maxn, labelled with the
 * shortest fixed or exponent format that shows every one exactly. */
void ticks_nice(double lo, double hi, int maxn, ticks *t);

/* One number formatted like a tick of spacing step (for colour bars). */
void ticks_format(double v, double step, char *buf, int size);

#endif
