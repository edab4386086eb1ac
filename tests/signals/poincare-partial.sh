#!/bin/sh
# tests/signals/poincare-partial.sh: Ctrl-C in p = poincare(...) keeps the
# orbits finished before it, each whole (2000 crossings; the one stopped is
# dropped), says so in a warning, and stops the run: in batch exit 130
# after the warning and the error; in the REPL (tmux; skipped without it)
# p is there at the next prompt.
set -u
dps=${DPS:-$(pwd)/src/dps}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/dps-partial.XXXXXX") || exit 99
sock="$tmp/tmux.sock"
trap 'tmux -S "$sock" kill-server 2> /dev/null; rm -rf "$tmp"' EXIT
fail=0
stmt='p = poincare(E=-1.9, psi0=0.01:0.01:2, crossings=2000); print "not reached"'

"$dps" -e "$stmt" > "$tmp/out" 2> "$tmp/err" &
pid=$!
sleep 1.5
kill -s INT "$pid"
wait "$pid"
rc=$?
if [ "$rc" != 130 ] || [ -s "$tmp/out" ] \
   || ! sed -n 1p "$tmp/err" | grep -Eq '^<eval>:1:5: warning: poincare: interrupted: orbits 1 to [0-9]+ of 200 finished, their [0-9]+000 points kept$' \
   || [ "$(sed -n 2p "$tmp/err")" != "<eval>:1:1: error: interrupted" ]; then
	echo "FAIL: batch: status $rc (want 130); stdout:"
	cat "$tmp/out"
	echo "stderr:"
	cat "$tmp/err"
	fail=1
else
	echo "ok: batch: the finished orbits are said, exit 130"
fi

if command -v tmux > /dev/null; then
	tmux -S "$sock" new-session -d -x 150 -y 40 \
		"env TERM=xterm LC_ALL=C.UTF-8 DPS_HISTFILE='$tmp/history' '$dps' -q" || exit 99
	sleep 0.5
	tmux -S "$sock" send-keys 'p = poincare(E=-1.9, psi0=0.01:0.01:2, crossings=2000)' Enter
	sleep 1.5
	tmux -S "$sock" send-keys C-c
	sleep 0.5
	# every orbit in p is whole: its points are a multiple of 2000, and the
	# orbit numbers are 1, 2, ... without a gap
	tmux -S "$sock" send-keys 'print len(p) > 0, len(p) % 2000, max(p.orbit) == len(p) / 2000' Enter
	sleep 0.5
	tmux -S "$sock" capture-pane -p | sed '/^$/d' > "$tmp/got"
	if grep -q 'warning: poincare: interrupted: orbits 1 to' "$tmp/got" && grep -qx '1 0 1' "$tmp/got"; then
		echo "ok: REPL: p keeps the finished orbits"
	else
		echo "FAIL: REPL session:"
		cat "$tmp/got"
		fail=1
	fi
else
	echo "skip: REPL part (no tmux)"
fi
exit $fail
