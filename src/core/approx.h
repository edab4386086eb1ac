/* approx.h: the approximate analyses of the normal modes, included alongside
 * dps_core.h: Lindstedt-Poincare (Sect. 3.2.2, Eqs. 21-42), harmonic
 * balance (Sect. 3.3, Eqs. 43-50, and its general odd-harmonic form) and the
 * comparison of either with shooting.  Tables are owned by the caller. */
#ifndef DPS_APPROX_H
#define DPS_APPROX_H

#include "core/dps_core.h"

/* ---------------------------------------------------------------------------
 * Lindstedt-Poincare on the cubic truncation (21)-(22) in the normal
 * coordinates phi = X + Y, psi = b1 X + b2 Y (Eq. 23), eps absorbed in A, B.
 * ------------------------------------------------------------------------- */

/* The secular coefficients: with X0 = A cos, Y0 = B cos (Eq. 35)
 *   Omega11 = (w1[0] A^3 + w1[1] A^2 B + w1[2] A B^2 + w1[3] B^3) / A   (Eq. 40)
 *   Omega21 = (w2[0] A^3 + w2[1] A^2 B + w2[2] A B^2 + w2[3] B^3) / B   (Eq. 41)
 * and Omega_k = Omega_k0 + Omega_k1 (Eq. 29, eps absorbed). */
typedef struct {
	double omega0[2];   /* Omega10, Omega20: the linear frequencies (Eq. 15) */
	double b[2];        /* b1, b2 (Eq. 16) */
	double w1[4];
	double w2[4];
} dps_lp_coef;

/* DPS_EPARAM when the rods are invalid. */
dps_status dps_lp_coefficients(const dps_rods *r, dps_lp_coef *c);

/* Omega1, Omega2 at amplitudes (A, B) of X, Y; Omega1 = Omega10 when A = 0
 * (X is then absent), likewise Omega2. */
void dps_lp_frequencies(const dps_lp_coef *c, double A, double B, double *Omega1, double *Omega2);

/* NNM of mode `mode` (1 or 2) as in Fig. 9: for each A1 = A + B, the (A, B)
 * with Omega1 = Omega2 on the branch of the linear mode (B small for NNM1,
 * A small for NNM2), continued along A1[0..n) (each nonzero).
 * Columns A1 A2 omega A B Omega1 Omega2 (A2 = b1 A + b2 B, omega = Omega1).
 * DPS_EBRANCH with the rows found and ctl->note when the branch is lost. */
dps_status dps_lp(const dps_rods *r, int mode, const double *A1, size_t n, dps_control *ctl,
                  dps_table **out);

/* Eq. (42) from rest at phi(0) = A1, psi(0) = A2: X = A cos(Omega1 tau),
 * Y = B cos(Omega2 tau).  Columns t phi psi X Y at t = 0, dt, ..., tend. */
dps_status dps_lp_history(const dps_rods *r, double A1, double A2, double tend, double dt,
                          dps_table **out);

/* ---------------------------------------------------------------------------
 * Harmonic balance.
 *   harmonics = 0: the paper's Eqs. (45)-(50): phi = Abar1 cos w tau +
 *     Bbar1 cos 3w tau, psi = Abar2 cos w tau + Bbar2 cos 3w tau (eps = 1),
 *     Abar1 + Bbar1 = A1 (Eq. 46a).  Columns A1 A2 omega Abar1 Bbar1 Abar2 Bbar2.
 *   harmonics = H >= 1: phi = sum a_k cos((2k-1) w tau), psi likewise with
 *     c_k, balanced on the exact Eqs. (6)-(7) by alternating frequency-time,
 *     sum a_k = A1.  Columns A1 A2 omega a1 a3 ... c1 c3 ...
 * Followed from the linear mode along A1[0..n) (each nonzero).  DPS_EBRANCH
 * with the rows found and ctl->note when continuation fails. */
#define DPS_HB_MAX_HARMONICS 32
dps_status dps_hb(const dps_rods *r, int mode, const double *A1, size_t n, int harmonics,
                  dps_control *ctl, dps_table **out);

/* phi = sum a[k] cos((2k-1) omega tau), psi = sum c[k] cos(...), k < H
 * (the paper's form is H = 2 with a = {Abar1, Bbar1}, c = {Abar2, Bbar2}).
 * Columns t phi psi at t = 0, dt, ..., tend. */
dps_status dps_hb_history(size_t H, const double *a, const double *c, double omega, double tend,
                          double dt, dps_table **out);

/* ---------------------------------------------------------------------------
 * Validity: an approximation's table (columns A1 A2 omega first) against a
 * shooting table (A1 A2 omega, as dps_nnm returns) at the same A1 values,
 * compared over the rows both have (either may have ended with DPS_EBRANCH).
 * Fills a table A1 dA2 domega (relative deviations |x - shoot|/|shoot|) and
 * *A1_limit = the first A1 where either exceeds `limit` (NAN when none).
 * DPS_EPARAM when the A1 columns differ (beyond 1e-12 relative) or limit <= 0.
 * ------------------------------------------------------------------------- */
dps_status dps_approx_validity(const dps_table *approx, const dps_table *shoot, double limit,
                               double *A1_limit, dps_table **out);

#endif
