# tests: C unit tests of the core (tests/unit), script tests (tests/lang),
# the paper scripts (tests/paper), tmux-driven REPL tests (tests/tui).
# Each part lists itself in its own fragment.
include $(srcdir)/tests/unit/core.mk
include $(srcdir)/tests/unit/approx.mk
include $(srcdir)/tests/unit/beyond.mk
include $(srcdir)/tests/unit/plot.mk
include $(srcdir)/tests/lang/lang.mk
include $(srcdir)/tests/errors/errors.mk
include $(srcdir)/tests/tui/tui.mk
include $(srcdir)/tests/paper/paper.mk
include $(srcdir)/tests/signals/signals.mk
include $(srcdir)/tests/install/install.mk
include $(srcdir)/tests/mpi/mpi.mk

# Script tests: each NAME.dps runs through tests/dps-test.sh.
TEST_EXTENSIONS = .dps .sh
DPS_LOG_COMPILER = $(SHELL) $(top_srcdir)/tests/dps-test.sh
SH_LOG_COMPILER = $(SHELL)
# The script search path: only the installed directory (the tests name it
# DPS_PKGDATADIR), never a DPS_PATH of whoever runs them; and the scripts
# make install puts there (scripts/local.mk).
AM_TESTS_ENVIRONMENT = DPS='$(abs_top_builddir)/src/dps'; export DPS; \
	DPS_SRCDIR='$(abs_top_srcdir)'; export DPS_SRCDIR; \
	DPS_PKGDATADIR='$(pkgdatadir)'; export DPS_PKGDATADIR; unset DPS_PATH; \
	DPS_SCRIPTS_INSTALLED='$(DPS_SCRIPTS_INSTALLED)'; export DPS_SCRIPTS_INSTALLED; \
	DPS_MPIRUN='$(DPS_MPIRUN)'; export DPS_MPIRUN;
EXTRA_DIST += tests/dps-test.sh
