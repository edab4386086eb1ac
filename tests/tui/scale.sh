#!/bin/sh
# The REPL's work grows with its input, not with its square.  A function of
# 5000 lines pasted a line at a time (no bracketed paste: each line arrives
# as its own Enter) ends with dps under 100 MB (re-reading and keeping
# every prefix took 1.4 GB and 35 s); Tab among 100000 variables offers
# the 11 that fit at once (comparing each with every other stalled 14 s).
. "${DPS_SRCDIR:-$(dirname "$0")/../..}/tests/tui/lib.sh"
start
awk 'BEGIN {
	print "def long() {"
	print "s = 0"
	for (i = 0; i < 5000; i++) printf "s = s + 1   # a line of a long pasted function, line %d\n", i
	print "return s"
	print "}"
}' > "$tmp/long.dps"
tm load-buffer -b script "$tmp/long.dps" || fail "load-buffer"
tm paste-buffer -d -b script -t dps || fail "paste-buffer"
type_text 'print long()'
keys Enter
wait_line '5000' 60
peak=$(awk '/^VmHWM:/ { print $2 }' "/proc/$dps_pid/status")
[ -n "$peak" ] && [ "$peak" -lt 100000 ] || fail "the REPL peaked at ${peak:-?} kB after the paste"

awk 'BEGIN { for (i = 0; i < 100000; i++) printf "var%d = %d\n", i, i }' > "$tmp/work/vars.dps"
type_text 'include "vars.dps"'
keys Enter
type_text 'print var99999'
keys Enter
wait_line '99999' 20
type_text 'print var9999'
keys Tab Tab
wait_for 'var99998' 5
keys C-u C-d
wait_for '[dps exited 0]'
