/* kernel.h: the floor for W1 and W2 (workloads.c): a minimal hand-written
 * DOP853 on the 4 states of Eqs. (6)-(7) alone, no tangent system, no
 * checks beyond the step-size control, one process, one thread, used the
 * way a careful engineer would use it for these two computations (the
 * yardstick of issue 19; make bench prints dps/kernel). */
#ifndef DPS_BENCH_KERNEL_H
#define DPS_BENCH_KERNEL_H

/* W1's computation for one branch: for A1[0..n) in increasing order, the
 * A2 of the orbit from rest at (A1, A2) whose psi is 0 where phi first
 * is (the quarter period: the NNM condition of Sec. 3.2.1, as the
 * reference's ref_nnm states it), by the secant method seeded from the
 * previous points (the first from the linear mode's ratio b, Eq. 16).
 * rtol as dps's, atol relative to the amplitudes.  Returns the RHS
 * evaluations, or -1 when a point is not found. */
long kernel_nnm(double mu, double la, double b, const double *A1, int n, double rtol, double *A2);

/* W2's computation for one orbit: from rest at (phi0, psi0), the first
 * ncross crossings of dphi = 0 from + to - (the Poincare section of
 * Sec. 3.2), each row (t, phi, psi, dphi, dpsi) into out.  Returns the RHS
 * evaluations, or -1 when a crossing is not found by t = tmax. */
long kernel_poincare(double mu, double la, double phi0, double psi0, int ncross, double rtol,
                     double tmax, double (*out)[5]);

#endif
