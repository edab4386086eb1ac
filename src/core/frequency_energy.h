/* frequency_energy.h: frequency-energy data of both NNM families, built on
 * their continuation (frequency_energy.c).  Same conventions as
 * dps_core.h. */
#ifndef DPS_FREQUENCY_ENERGY_H
#define DPS_FREQUENCY_ENERGY_H

#include "core/dps_core.h"

/* Frequency-energy data: both families landed on each E[i] (Emin < E <
 * Esep), columns mode E omega stable rho p q A1 A2 period (then those
 * below).  rho is the
 * other family's frequency at the same energy over this orbit's frequency
 * (omega_NNM2(E)/omega for mode 1, omega_NNM1(E)/omega for mode 2; the
 * other family's first orbit at E, before any fold in E; nan where that
 * family has ended below E): internal resonance is where they are
 * commensurate at one energy.  p, q (gcd 1, both <= 5) is set on the row
 * where rho passes p/q from the previous row of the same mode (the first
 * row from the linear ratio of Eq. 15), else 0, 0.  A family folding in E
 * gives several rows per E.  ctl->note names rows good to less than 1e-10
 * (else it is empty).  Columns branch parent type bp bq family V1 V2:
 * branch 1 and 2 the families (NNM1, NNM2; parent, type, bp, bq, family,
 * V1, V2 0).  With branches = qmax (2 to DPS_CONT_QMAX; 0: none) the
 * branches that split off each family at its bifurcation points of type 4
 * (-1) and 5 (p:q, q <= qmax) (dps_bif, dps_branch), both families of each
 * point (family 1 then 2), follow, landed on the same E: branch 3, 4, ...
 * in the order found, parent its family's mode (the column mode too),
 * type and bp:bq those of its point (dps_bif), family dps_branch's, A1 A2
 * V1 V2 the orbit's start, rho against the other family, p q 0; *skipped
 * (may be NULL) the branches that did not start (DPS_EBRANCH or
 * DPS_ESOLVER of dps_branch).  An orbit is listed once: a branch row whose
 * orbit an earlier row listed, from either end, or its mirror image
 * (dps_branch_same_orbit), is left out; *twins (may be NULL) the branches left out whole, every
 * row away from the points being such, which take no id. */
dps_status dps_fep(const dps_rods *r, const double *E, size_t n, int branches, const dps_tol *tol,
                   dps_control *ctl, dps_table **out, int *skipped, int *twins);

#endif
