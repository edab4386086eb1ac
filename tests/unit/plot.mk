# tests/unit/plot.mk
# The plotting core: golden text plots, ticks, exports; the viewer under tmux.
# Plots shaped like the paper's figures, shared by the tests below.
check_LIBRARIES += tests/unit/libplotfixtures.a
tests_unit_libplotfixtures_a_SOURCES = tests/unit/plot_fixtures.c tests/unit/plot_fixtures.h
PLOT_TEST_LIBS = tests/unit/libplotfixtures.a $(PLOT_LIBS)

check_PROGRAMS += tests/unit/plot_golden_test
tests_unit_plot_golden_test_LDADD = $(PLOT_TEST_LIBS)
TESTS += tests/unit/plot_golden_test
EXTRA_DIST += tests/unit/golden
check_PROGRAMS += tests/unit/ticks_test
tests_unit_ticks_test_LDADD = $(PLOT_LIBS)
TESTS += tests/unit/ticks_test
check_PROGRAMS += tests/unit/export_test
tests_unit_export_test_LDADD = $(PLOT_TEST_LIBS)
TESTS += tests/unit/export_test
# Labels written into a gnuplot script run nothing (gnuplot runs it).
TESTS += tests/unit/export_inert.sh
EXTRA_DIST += tests/unit/export_inert.sh
TESTS += tests/unit/export_image.sh
EXTRA_DIST += tests/unit/export_image.sh
check_PROGRAMS += tests/unit/textplot_test
tests_unit_textplot_test_LDADD = $(PLOT_LIBS)
TESTS += tests/unit/textplot_test
# The viewer's keys without a terminal.
check_PROGRAMS += tests/unit/view_test
tests_unit_view_test_LDADD = $(PLOT_LIBS)
TESTS += tests/unit/view_test
# explore's state and keys without a terminal.
check_PROGRAMS += tests/unit/explore_test
tests_unit_explore_test_SOURCES = tests/unit/explore_test.c src/ui/explore.c src/ui/explore_nnm.c
tests_unit_explore_test_CFLAGS = $(AM_CFLAGS) -pthread
tests_unit_explore_test_LDADD = $(PLOT_LIBS) $(CORE_LIBS)
tests_unit_explore_test_LDFLAGS = $(AM_LDFLAGS) -pthread
TESTS += tests/unit/explore_test
# The viewer under tmux (skips without it).
check_PROGRAMS += tests/unit/viewer_demo
tests_unit_viewer_demo_LDADD = $(PLOT_TEST_LIBS)
TESTS += tests/unit/viewer_tmux.sh
EXTRA_DIST += tests/unit/viewer_tmux.sh
