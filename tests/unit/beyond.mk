# tests/unit/beyond.mk: the analyses beyond the paper (src/core/floquet.h,
# continuation.h, frequency_energy.h, lyapunov.h, rotate.h) and the follower (family.h)
check_PROGRAMS += tests/unit/floquet_test
tests_unit_floquet_test_LDADD = $(CORE_LIBS)
TESTS += tests/unit/floquet_test
check_PROGRAMS += tests/unit/continuation_test
tests_unit_continuation_test_LDADD = $(CORE_LIBS)
TESTS += tests/unit/continuation_test
check_PROGRAMS += tests/unit/lyapunov_test
tests_unit_lyapunov_test_LDADD = $(CORE_LIBS)
TESTS += tests/unit/lyapunov_test
check_PROGRAMS += tests/unit/family_test
tests_unit_family_test_LDADD = $(CORE_LIBS)
TESTS += tests/unit/family_test
check_PROGRAMS += tests/unit/follow_test
tests_unit_follow_test_LDADD = $(CORE_LIBS)
TESTS += tests/unit/follow_test
check_PROGRAMS += tests/unit/branch_test
tests_unit_branch_test_LDADD = $(CORE_LIBS)
TESTS += tests/unit/branch_test
check_PROGRAMS += tests/unit/rotate_test
tests_unit_rotate_test_LDADD = $(CORE_LIBS)
TESTS += tests/unit/rotate_test
