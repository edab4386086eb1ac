# tests/errors: the table of bad inputs (cases: script, exit status, exact
# stderr), run by tests/errors/run.sh; save-atomic.sh checks that a failed
# save leaves the old file whole.
TESTS += tests/errors/run.sh
EXTRA_DIST += tests/errors/run.sh tests/errors/cases
