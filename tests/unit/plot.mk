# tests/unit/plot.mk
# The plotting core: golden text plots, ticks, exports; the viewer under tmux.
check_PROGRAMS += tests/unit/plot_golden_test
tests_unit_plot_golden_test_LDADD = $(PLOT_LIBS)
TESTS += tests/unit/plot_golden_test
EXTRA_DIST += tests/unit/golden
check_PROGRAMS += tests/unit/ticks_test
tests_unit_ticks_test_LDADD = $(PLOT_LIBS)
TESTS += tests/unit/ticks_test
