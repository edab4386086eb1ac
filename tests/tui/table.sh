#!/bin/sh
# Tables in the REPL: aligned columns under a header; a long one shows its
# first and last rows with the count of the others between.  Batch prints
# every row.
. "${DPS_SRCDIR:-$(dirname "$0")/../..}/tests/tui/lib.sh"
start
type_text 'linear'
keys Enter
wait_line 'mode         omega         ratio'
# mu = lambda = 1: omega1 = 0.85569, ratio 1.4305 (Eqs. 15-16)
wait_line '   1  0.8556945494   1.430500874'
keys C-l
type_text 'simulate phi0=0.1 psi0=0.1 tend=10'
keys Enter
wait_line '  ... 986 more rows ...'
wait_for '   0             0.1             0.1'
wait_for '  10  -0.06315740317'
wait_line 'dps>'
[ "$(screen | grep -c '^ *[0-9]')" = 15 ] || fail "not 10 + 5 rows shown"
keys C-d
wait_for '[dps exited 0]'

n=$(printf 'simulate phi0=0.1 psi0=0.1 tend=10\n' | "$dps" | wc -l)
[ "$n" = 1002 ] || fail "batch printed $n lines, not a header and 1001 rows"
