# tests/errors: the table of bad inputs (cases: script, exit status, exact
# stderr), run by tests/errors/run.sh; save-atomic.sh checks that a failed
# save leaves the old file whole, writer.sh the writer's policy for links,
# FIFOs, devices, stdout and modes, output.sh that a failed write to stdout
# fails the run, limits.sh that memory and work follow what a run does,
# locale.sh that scripts read alike in every locale, environment.sh that
# DPS_INTEGRATOR and DPS_THREADS are passed down and bad values said,
# stream.sh that batch --tsv streams simulate's and poincare's rows, the
# same bytes in little memory.
ERRORS_SH = tests/errors/save-atomic.sh tests/errors/writer.sh tests/errors/output.sh \
	tests/errors/limits.sh tests/errors/locale.sh tests/errors/environment.sh \
	tests/errors/stream.sh
TESTS += tests/errors/run.sh $(ERRORS_SH)
EXTRA_DIST += tests/errors/run.sh tests/errors/cases $(ERRORS_SH)

# make check-valgrind: the script tests and the bad-input table with every
# run of dps under valgrind (errors or definite/indirect leaks fail a test).
EXTRA_DIST += tests/errors/valgrind.sh tests/errors/valgrind.supp
check-valgrind: all
	DPS_WRAPPER='$(SHELL) $(abs_top_srcdir)/tests/errors/valgrind.sh' \
	  $(MAKE) $(AM_MAKEFLAGS) check TESTS='$(LANG_TESTS) tests/errors/run.sh'
.PHONY: check-valgrind

# The REPL's promise, tested on the interpreter: an error leaves the session
# and its variables intact.
check_PROGRAMS += tests/unit/repl_state_test
tests_unit_repl_state_test_LDADD = src/lang/libdpslang.a $(CORE_LIBS)
TESTS += tests/unit/repl_state_test
