#!/bin/sh
# SIGHUP (the terminal goes away, as when ssh drops) and SIGTERM end the
# session and save its history, also in the middle of a long command.
# The file is appended after each statement and rewritten, deduplicated,
# at the end: a statement entered twice is in it once only when the end
# was reached.
. "${DPS_SRCDIR:-$(dirname "$0")/../..}/tests/tui/lib.sh"

# wait_gone: dps has exited within 3 s
wait_gone() {
	_i=0
	while kill -0 "$dps_pid" 2>/dev/null; do
		_i=$((_i + 1))
		[ "$_i" -gt 60 ] && fail "dps still runs 3 s after $1"
		sleep 0.05
	done
}

start
type_text 'print 1'
keys Enter
type_text 'q = 2'
keys Enter
type_text 'print 1'
keys Enter
# the second 'print 1' may not have run yet when the screen shows a prompt
i=0
until [ "$(grep -cx 'print 1' "$hist")" = 2 ]; do
	i=$((i + 1))
	[ "$i" -gt 100 ] && fail "each statement is not appended at once"
	sleep 0.05
done
wait_line 'dps>'
tm kill-session -t dps   # the pane's terminal closes: SIGHUP
wait_gone SIGHUP
[ "$(grep -cx 'print 1' "$hist")" = 1 ] || fail "after SIGHUP the history was not rewritten"
grep -qx 'q = 2' "$hist" || fail "after SIGHUP the history lost 'q = 2'"

start
type_text 'w = 3'
keys Enter
type_text 'w = 3'
keys Enter
type_text 'nnm mode=1 A1=0.001:0.0001:0.7'
keys Enter
wait_for '/6991'
kill -TERM "$dps_pid"
wait_for '[dps exited 143]'
[ "$(grep -cx 'w = 3' "$hist")" = 1 ] || fail "after SIGTERM the history was not rewritten"
grep -qx 'nnm mode=1 A1=0.001:0.0001:0.7' "$hist" || fail "after SIGTERM the history lost the command"
