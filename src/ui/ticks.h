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
 * of it in [lo, hi] (maxn >= 2), for any lo and hi (made drawable with
 * scale_widen first); finite, and at most 1e308 (three multiples when
 * [lo, hi] is nearly [-DBL_MAX, DBL_MAX] and maxn is 2). */
double ticks_step(double lo, double hi, int maxn);

/* The ticks k*step inside [lo, hi] (made drawable with scale_widen), at
 * most maxn (or three, as above), labelled with the shortest fixed or
 * exponent format that shows every one exactly. */
void ticks_nice(double lo, double hi, int maxn, ticks *t);

/* Ticks of a log axis: lo and hi are exponents (log10 of the data ends),
 * the values too; labels are the data (1e-12, 0.01, 500).  Every d-th
 * decade (d = 1, 2, 5, 10 ...) as fits maxn; over a few decades also 2
 * and 5 times each; within less than one, nice linear values. */
void ticks_log(double lo, double hi, int maxn, ticks *t);

#endif
