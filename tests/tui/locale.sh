#!/bin/sh
# A comma-decimal locale (de_DE.UTF-8) must not change numbers: 0.5 still
# reads as one half and results print with a point, in the REPL (readline
# must not touch LC_NUMERIC) and in batch.  Skipped when the locale is not
# installed (as root: localedef -i de_DE -f UTF-8 de_DE.UTF-8).
. "${DPS_SRCDIR:-$(dirname "$0")/../..}/tests/tui/lib.sh"
de=$(locale -a 2>/dev/null | grep -ix 'de_DE\.utf-\{0,1\}8' | head -n 1)
if [ -z "$de" ] || [ "$(LC_ALL=$de locale decimal_point 2>/dev/null)" != "," ]; then
	echo "SKIP: no de_DE.UTF-8 locale (localedef -i de_DE -f UTF-8 de_DE.UTF-8)"
	exit 77
fi

start "LC_ALL=$de"
type_text 'x = 0.5'
keys Enter
type_text 'print x + 0.25, 1e-3'
keys Enter
wait_line '0.75 0.001'
type_text 'printf "%.3f|%g\n", x, 2.5'
keys Enter
wait_line '0.500|2.5'
type_text 'levels'
keys Enter
wait_for 'Emax'
screen | grep -q '[0-9],[0-9]' && fail "a number printed with a decimal comma"
keys C-d
wait_for '[dps exited 0]'

out=$(printf 'print 0.5 * 3\n' | LC_ALL=$de "$dps" 2>&1)
[ "$out" = "1.5" ] || fail "batch in $de printed '$out', not 1.5"
