# tests: C unit tests of the core (tests/unit), script tests (tests/lang),
# the paper scripts (tests/paper), tmux-driven REPL tests (tests/tui).
# Each part lists itself in its own fragment.
include $(srcdir)/tests/unit/core.mk
include $(srcdir)/tests/unit/approx.mk
include $(srcdir)/tests/unit/beyond.mk
include $(srcdir)/tests/unit/plot.mk
include $(srcdir)/tests/lang/lang.mk
