#!/bin/sh
# History across sessions: Ctrl-D exits with status 0 and keeps the
# history; the next session's up-arrow shows the last statement of the one
# before; a statement entered twice is kept once, the newer copy; the
# file keeps the newest 1000 statements; two sessions at once both keep
# theirs.
. "${DPS_SRCDIR:-$(dirname "$0")/../..}/tests/tui/lib.sh"
start
type_text 'y = 5'
keys Enter
type_text 'print y + 1'
keys Enter
wait_line '6'
type_text 'y = 5'
keys Enter
type_text 'print y * 2'
keys Enter
wait_line '10'
keys C-d
wait_for '[dps exited 0]'
grep -qx 'print y \* 2' "$hist" || fail "the history file lacks the last statement"

start
keys Up
wait_line 'dps> print y * 2'
keys Up
wait_line 'dps> y = 5'
keys Up
wait_line 'dps> print y + 1'
keys Up
# y = 5 was entered twice: only its newer copy is left, so nothing older
wait_line 'dps> print y + 1'
keys C-u C-d
wait_for '[dps exited 0]'
[ "$(grep -cx 'y = 5' "$hist")" = 1 ] || fail "'y = 5' is in the history file more than once"
[ "$(grep -cx 'print y + 1' "$hist")" = 1 ] || fail "'print y + 1' is in the history file more than once"

# two sessions at once: the one that ends last keeps the other's statements
start
tm new-session -d -s two -x 100 -y 30 -c "$tmp/work" "sh '$tmp/run.sh'" || fail "cannot start tmux"
tm send-keys -t two -l 'from_two = 2' && tm send-keys -t two Enter
enter 'from_one = 1'
wait_line 'dps>'
i=0
until grep -qx 'from_two = 2' "$hist"; do
	i=$((i + 1))
	[ "$i" -gt 100 ] && fail "the second session did not append its statement"
	sleep 0.05
done
tm send-keys -t two C-d
i=0
until tm capture-pane -p -t two | grep -qF '[dps exited 0]'; do
	i=$((i + 1))
	[ "$i" -gt 100 ] && fail "the second session did not end"
	sleep 0.05
done
keys C-d
wait_for '[dps exited 0]'
grep -qx 'from_one = 1' "$hist" || fail "the first session's statement is lost"
grep -qx 'from_two = 2' "$hist" || fail "the second session's statement is lost"

# capped: a file of 1200 statements keeps the newest 1000
i=1
while [ $i -le 1200 ]; do echo "print $i"; i=$((i + 1)); done >"$hist"
start
keys Up
wait_line 'dps> print 1200'
keys C-u
type_text 'print 1201'
keys Enter
wait_line '1201'
keys C-d
wait_for '[dps exited 0]'
n=$(grep -c '^print' "$hist")
[ "$n" = 1000 ] || fail "$n statements in the history file, not 1000"
grep -qx 'print 1201' "$hist" || fail "the newest statement is not in the history file"
grep -qx 'print 202' "$hist" || fail "print 202 should be the oldest kept"
grep -qx 'print 201' "$hist" && fail "print 201 should have been dropped"
exit 0
