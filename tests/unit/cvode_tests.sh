#!/bin/sh
# cvode_tests.sh: the core's unit tests with DPS_INTEGRATOR=cvode, so that
# CVODE, which stays selectable, keeps passing everything DOP853 passes.
# (The core reads no environment: each test passes the choice down in
# dps_control, tests/unit/integrator.h.)
status=0
for t in simulate_test model_test nnm_test extreme_test poincare_test section_test reentrant_test threads_test; do
	DPS_INTEGRATOR=cvode ./tests/unit/$t >tests/unit/cvode-$t.out 2>&1 || {
		echo "FAIL: $t with DPS_INTEGRATOR=cvode"
		grep FAIL tests/unit/cvode-$t.out
		status=1
	}
done
[ $status = 0 ] && echo "ok: every core unit test passes with DPS_INTEGRATOR=cvode"
exit $status
