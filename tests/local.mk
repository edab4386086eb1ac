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

# Script tests: each NAME.dps runs through tests/dps-test.sh.
TEST_EXTENSIONS = .dps .sh
DPS_LOG_COMPILER = $(SHELL) $(top_srcdir)/tests/dps-test.sh
SH_LOG_COMPILER = $(SHELL)
AM_TESTS_ENVIRONMENT = DPS='$(abs_top_builddir)/src/dps'; export DPS; \
	DPS_SRCDIR='$(abs_top_srcdir)'; export DPS_SRCDIR;
EXTRA_DIST += tests/dps-test.sh
