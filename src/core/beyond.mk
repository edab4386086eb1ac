# src/core: beyond the paper (beyond.h): variational equations, Floquet
# multipliers, NNM continuation, frequency-energy data, Lyapunov exponents.
src_core_libdpscore_a_SOURCES += \
	src/core/beyond.h \
	src/core/variational.c src/core/variational.h \
	src/core/floquet.c \
	src/core/quarter.c src/core/quarter.h \
	src/core/family.h src/core/follow.c src/core/family.c \
	src/core/fep.c \
	src/core/lyapunov.c
