# tests/unit/core.mk
EXTRA_DIST += tests/unit/check.h
check_PROGRAMS += tests/unit/simulate_test
tests_unit_simulate_test_LDADD = $(CORE_LIBS)
TESTS += tests/unit/simulate_test
check_PROGRAMS += tests/unit/model_test
tests_unit_model_test_LDADD = $(CORE_LIBS)
TESTS += tests/unit/model_test
EXTRA_DIST += tests/unit/reference.h
check_PROGRAMS += tests/unit/nnm_test
tests_unit_nnm_test_LDADD = $(CORE_LIBS)
TESTS += tests/unit/nnm_test
check_PROGRAMS += tests/unit/poincare_test
tests_unit_poincare_test_LDADD = $(CORE_LIBS)
TESTS += tests/unit/poincare_test
