# src/core: Lindstedt-Poincare and harmonic balance (approx.h).
src_core_libdpscore_a_SOURCES += \
	src/core/approx.h src/core/approx_priv.h src/core/approx.c \
	src/core/lp.c src/core/hb.c
