/* approx_priv.h: what lp.c and hb.c share besides control.h (not API): the
 * time grid of their history tables. */
#ifndef DPS_APPROX_PRIV_H
#define DPS_APPROX_PRIV_H

#include "core/approx.h"
#include "core/control.h"

/* The rows t = 0, dt, ..., tend of a history: DPS_EPARAM unless tend >= 0
 * and dt > 0 are finite, DPS_ENOMEM beyond the table size limit. */
dps_status approx_grid(double tend, double dt, size_t ncols, size_t *nrows);

#endif
