/* approx_priv.h: helpers shared by lp.c, hb.c and approx.c (not API):
 * interruption, branch notes and the time grid of the history tables. */
#ifndef DPS_APPROX_PRIV_H
#define DPS_APPROX_PRIV_H

#include "core/approx.h"

/* Nonzero when the caller raised ctl->interrupt (ctl may be NULL). */
int approx_interrupted(const dps_control *ctl);

/* printf-style into ctl->note (ignored when ctl is NULL). */
void approx_note(dps_control *ctl, const char *fmt, ...)
#if defined(__GNUC__)
	__attribute__((format(printf, 2, 3)))
/* pi, since strict C11 <math.h> has no M_PI */
#define APPROX_PI 3.14159265358979323846

#endif
	;

/* Clear ctl->note (ctl may be NULL). */
void approx_note_clear(dps_control *ctl);

/* The rows t = 0, dt, ..., tend of a history: DPS_EPARAM unless tend >= 0
 * and dt > 0 are finite, DPS_ENOMEM beyond the table size limit. */
dps_status approx_grid(double tend, double dt, size_t ncols, size_t *nrows);

/* pi, since strict C11 <math.h> has no M_PI */
#define APPROX_PI 3.14159265358979323846

#endif
