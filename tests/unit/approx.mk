# tests/unit/approx.mk: Lindstedt-Poincare and harmonic balance.
check_PROGRAMS += tests/unit/lp_test tests/unit/hb_test
TESTS += tests/unit/lp_test tests/unit/hb_test
tests_unit_lp_test_LDADD = $(CORE_LIBS)
tests_unit_hb_test_LDADD = $(CORE_LIBS)
