# src/core: beyond the paper: variational equations and Floquet multipliers
# (floquet.h), NNM continuation (continuation.h), frequency-energy data
# (frequency_energy.h), Lyapunov exponents (lyapunov.h), atlases over the
# rods (atlas.h), bifurcations and branches of the families (branch.h).
src_core_libdpscore_a_SOURCES += \
	src/core/floquet.h src/core/variational.c src/core/variational.h src/core/floquet.c \
	src/core/continuation.h src/core/quarter.c src/core/quarter.h \
	src/core/family.h src/core/follow.c src/core/family.c \
	src/core/frequency_energy.h src/core/frequency_energy.c \
	src/core/lyapunov.h src/core/lyapunov.c \
	src/core/atlas.h src/core/atlas.c \
	src/core/branch.h src/core/branch.c src/core/branch_brake.h src/core/branch_brake.c src/core/branch_twin.c
# the rotations of one rod above its separatrix energy (rotate.h)
src_core_libdpscore_a_SOURCES += src/core/rotate.h src/core/rotate.c
