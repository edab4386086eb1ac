# tests/mpi: the MPI backend (configure --with-mpi): the same tables bit for
# bit from one process and from mpirun -n 1, 2 and 3, errors on any rank
# stopping the run, an atlas killed under MPI and resumed.  They skip (77)
# in a build without MPI (DPS_MPIRUN, configure's, empty).
MPI_TESTS = tests/mpi/tables.sh tests/mpi/stops.sh
TESTS += $(MPI_TESTS)
EXTRA_DIST += $(MPI_TESTS) tests/mpi/mpirun.sh
# only these: .ci/run's MPI build
check-mpi:
	$(MAKE) $(AM_MAKEFLAGS) check TESTS='$(MPI_TESTS)'
.PHONY: check-mpi
