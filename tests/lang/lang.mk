# tests/lang: .dps scripts with expected stdout (.out) and stderr (.err),
# run by tests/dps-test.sh; one per construct and per error.
LANG_TESTS = \
	tests/lang/arith.dps \
	tests/lang/lists.dps \
	tests/lang/control.dps \
	tests/lang/functions.dps \
	tests/lang/printf.dps \
	tests/lang/tables.dps \
	tests/lang/approx.dps \
	tests/lang/sections.dps \
	tests/lang/conveniences.dps \
	tests/lang/session.dps \
	tests/lang/plot_state.dps \
	tests/lang/atlas.dps \
	tests/lang/bif_order.dps \
	tests/lang/branch_half.dps \
	tests/lang/rotate_z.dps \
	tests/lang/nnmcont_z.dps \
	tests/lang/err_unknown_name.dps \
	tests/lang/err_syntax.dps \
	tests/lang/err_command_arg.dps \
	tests/lang/err_missing_arg.dps \
	tests/lang/err_assert.dps \
	tests/lang/err_range.dps \
	tests/lang/err_energy.dps \
	tests/lang/err_mu.dps \
	tests/lang/err_recursion.dps \
	tests/lang/err_include_cycle.dps
# Run by make check and the sanitizer build, not under valgrind
# (check-valgrind takes LANG_TESTS): 20, 4, 5 and 3 s natively, branches
# that are whole loops (branch_twin follows its loop twice: family 2, then
# family 1 landed on its energies) and rotations followed to their folds.
LANG_SLOW_TESTS = tests/lang/branch_twin.dps tests/lang/branch_on_family.dps tests/lang/rotate_fold.dps \
	tests/lang/fep_mirror.dps
TESTS += $(LANG_TESTS) $(LANG_SLOW_TESTS)
EXTRA_DIST += tests/lang

# The one binder of arguments and the table's key=value options, tested on
# the interpreter with a command of its own.
check_PROGRAMS += tests/unit/bind_test
tests_unit_bind_test_LDADD = src/lang/libdpslang.a $(CORE_LIBS)
TESTS += tests/unit/bind_test

# format_g, the %.*g of aligned tables, against the C library's snprintf.
check_PROGRAMS += tests/unit/format_g_test
tests_unit_format_g_test_LDADD = src/lang/libdpslang.a $(CORE_LIBS)
TESTS += tests/unit/format_g_test
