/* roots.h: the one root finder of the core (internal): regula falsi with
 * the Illinois modification on a bracket where a function changes sign.
 * The caller drives it (asks for a trial, evaluates, hands the value
 * back), so that an evaluation may be as costly or as fallible as it is:
 * the event value on a step's dense output (integrate.c), or a point
 * corrected onto an NNM family (follow.c). */
#ifndef DPS_ROOTS_H
#define DPS_ROOTS_H

/* The bracket [a, b], a < b, with f(a) = fa and f(b) = fb of opposite
 * signs (one of them may be zero). */
typedef struct {
	double a, fa, b, fb;
	int side;   /* the end replaced by the last update: -1 a, 1 b, 0 none yet */
} dps_illinois;

void dps_illinois_init(dps_illinois *s, double a, double fa, double b, double fb);

/* The next trial: the secant root of the bracket (its midpoint when fa =
 * fb).  Rounding may put it on an end, or an ulp past it: that end is
 * then replaced by itself and the halving moves the other. */
double dps_illinois_next(const dps_illinois *s);

/* f(x) = fx at a trial x inside the bracket, fx != 0 (a zero is the root:
 * the caller stops there): x replaces the end where f has fx's sign, and
 * when the same end is replaced twice running the other end's value is
 * halved, so the secant moves the stale end too (superlinear where plain
 * regula falsi would creep from one side). */
void dps_illinois_update(dps_illinois *s, double x, double fx);

/* |b - a|. */
double dps_illinois_width(const dps_illinois *s);

#endif
