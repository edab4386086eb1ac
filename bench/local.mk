# bench: the paper's workloads, timed (make bench); never part of make check.
# workloads runs W1 (NNM branches) and W2 (Poincare sections) with their
# accuracy against independent references; repl_latency.sh times the
# REPL's nnm and poincare commands through the program; print_rows.sh a
# printed table's time a row (aligned and TSV); atlas_cells.sh the
# atlas's cells per second on 1 and 2 processes (mpirun when built with
# MPI, else threads); mpi_sched (a build with MPI) the MPI scheduler's
# cost per item; explore_seed explore's time from a seed to its first
# points on the screen; statements each top-level statement of the paper's
# scripts as the REPL runs it (those over 50 ms).  kernel.c is the floor W1 and W2 are measured
# against (dps/kernel).
EXTRA_PROGRAMS = bench/workloads bench/explore_seed bench/statements
bench_workloads_SOURCES = bench/workloads.c bench/kernel.c bench/kernel.h
bench_workloads_CFLAGS = $(AM_CFLAGS) -pthread
bench_workloads_LDADD = $(CORE_LIBS)
bench_workloads_LDFLAGS = $(AM_LDFLAGS) -pthread
bench_explore_seed_SOURCES = bench/explore_seed.c src/ui/explore.c src/ui/explore_nnm.c
bench_explore_seed_CFLAGS = $(AM_CFLAGS) -pthread
bench_explore_seed_LDADD = src/ui/libdpsplot.a src/lang/libdpslang.a $(CORE_LIBS) $(NCURSESW_LIBS) -lm
bench_explore_seed_LDFLAGS = $(AM_LDFLAGS) -pthread
bench_statements_SOURCES = bench/statements.c $(PLOT_COMMAND_SOURCES)
bench_statements_CFLAGS = $(AM_CFLAGS) -pthread
bench_statements_LDADD = src/ui/libdpsplot.a src/lang/libdpslang.a $(CORE_LIBS) $(NCURSESW_LIBS) -lm
bench_statements_LDFLAGS = $(AM_LDFLAGS) -pthread
CLEANFILES += bench/workloads bench/explore_seed bench/statements
EXTRA_DIST += bench/repl_latency.sh bench/atlas_cells.sh bench/print_rows.sh
# stream_memory.sh: peak RSS and time of a long poincare, streamed and kept
EXTRA_DIST += bench/stream_memory.sh
# the MPI scheduler's cost per item, with many oversubscribed ranks
if DPS_MPI
EXTRA_PROGRAMS += bench/mpi_sched
CLEANFILES += bench/mpi_sched
BENCH_MPI = bench/mpi_sched
endif
bench_mpi_sched_SOURCES = bench/mpi_sched.c
bench_mpi_sched_CFLAGS = $(AM_CFLAGS) -pthread
bench_mpi_sched_LDADD = src/lang/libdpslang.a $(CORE_LIBS)
bench_mpi_sched_LDFLAGS = $(AM_LDFLAGS) -pthread
MPI_SCHED_RANKS = 8

BENCH_ARGS =
bench: bench/workloads bench/explore_seed bench/statements src/dps $(BENCH_MPI)
	bench/workloads $(BENCH_ARGS)
	bench/workloads w1 -pb -noref $(BENCH_ARGS)
	bench/workloads -i cvode $(BENCH_ARGS)
	DPS='$(abs_top_builddir)/src/dps' $(SHELL) $(srcdir)/bench/repl_latency.sh
	DPS='$(abs_top_builddir)/src/dps' $(SHELL) $(srcdir)/bench/print_rows.sh
	DPS='$(abs_top_builddir)/src/dps' DPS_MPIRUN='$(DPS_MPIRUN)' $(SHELL) $(srcdir)/bench/atlas_cells.sh
	bench/explore_seed
	bench/statements $(srcdir)/scripts/paper/*.dps
	DPS='$(abs_top_builddir)/src/dps' $(SHELL) $(srcdir)/bench/stream_memory.sh
	if [ -n '$(BENCH_MPI)' ]; then \
	  OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
	    $(DPS_MPIRUN) -n $(MPI_SCHED_RANKS) --oversubscribe bench/mpi_sched && \
	  OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
	    $(DPS_MPIRUN) -n $(MPI_SCHED_RANKS) --oversubscribe bench/mpi_sched 100000 \
	      "$${TMPDIR:-/tmp}/dps-mpi-sched-$$$$.tsv"; \
	else echo "mpi_sched: dps is built without MPI (configure --with-mpi): no scheduler to time"; fi
.PHONY: bench
