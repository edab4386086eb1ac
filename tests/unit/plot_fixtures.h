/* plot_fixtures.h: the plots the plotting tests share (golden text, the
 * exports, the viewer demo), shaped like the paper's figures. */
#ifndef DPS_PLOT_FIXTURES_H
#define DPS_PLOT_FIXTURES_H

#include "ui/plot.h"

typedef enum {
	FIX_TIME_HISTORY,   /* phi(tau), psi(tau) as in Figs. 8, 10 */
	FIX_SECTION,        /* a Poincare section, density style (Fig. 3) */
	FIX_SECTION_DOTS,   /* the same as coloured braille dots, one per orbit */
	FIX_SECTION_NINE,   /* nine orbits as dots, as the tour's Poincare section */
	FIX_ENERGY_MAP,     /* Eq. (8) over (phi0, psi0) with level lines (Fig. 2b) */
	FIX_ENERGY_MAP_LOW, /* its part -2 < E < -1, colour scale fixed (Fig. 2c) */
	FIX_RODS,           /* mode shapes as two rods (Fig. 7) */
	FIX_FSCAN,          /* f(A2) with the zero line and a nan gap (Fig. 4) */
	FIX_SINGLE_POINT,
	FIX_ALL_EQUAL,
	FIX_LOG_DEVIATION,  /* shooting's deviations 1e-12 .. 1e-2 on a log y axis, one
	                     * with a zero (left out), markers and colours given */
	FIX_COUNT
} plot_fixture_id;

/* The plot; its data live in static storage owned by the fixtures. */
const dps_plot *plot_fixture(plot_fixture_id id);

#endif
