# src/core: the numerics (no I/O).  Listed here, linked into every program.
noinst_LIBRARIES += src/core/libdpscore.a
src_core_libdpscore_a_SOURCES = \
	src/core/dps_core.h \
	src/core/status.c \
	src/core/control.c src/core/control.h \
	src/core/table.c src/core/table.h \
	src/core/model.c src/core/model.h \
	src/core/linear.c \
	src/core/roots.c src/core/roots.h \
	src/core/gauss.c src/core/gauss.h \
	src/core/integrate.c src/core/integrate.h \
	src/core/dop853.c src/core/dop853.h src/core/dop853_coef.h \
	src/core/sun.c src/core/sun.h \
	src/core/simulate.c \
	src/core/fscan.c \
	src/core/nnm.c \
	src/core/poincare.c \
	src/core/parallel.c src/core/parallel.h src/core/procs.h
# the processes of a run: MPI's ranks (configure --with-mpi), or one
if DPS_MPI
src_core_libdpscore_a_SOURCES += src/core/parallel_mpi.c src/core/parallel_mpi.h
else
src_core_libdpscore_a_SOURCES += src/core/procs_one.c
endif
AM_CPPFLAGS += $(MPI_CFLAGS)
CORE_LIBS = src/core/libdpscore.a $(SUNDIALS_LIBS) $(MPI_LIBS) $(LIBS)
# The approximations (Lindstedt-Poincare, harmonic balance) list themselves here.
include $(srcdir)/src/core/approx.mk
include $(srcdir)/src/core/beyond.mk
