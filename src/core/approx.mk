# src/core: Lindstedt-Poincare and harmonic balance (approx.h).
