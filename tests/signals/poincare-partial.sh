#!/bin/sh
# tests/signals/poincare-partial.sh: Ctrl-C in p = poincare(...) keeps the
# orbits finished before it, each whole (2000 crossings; the one stopped is
# dropped), says so in a warning, and stops the run: in batch exit 130
# after the warning and the error; streamed by --tsv, the finished orbits
# are written, whole; in the REPL (tmux; skipped without it) p is there at
# the next prompt.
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

# streamed (batch --tsv, a statement of its own): the finished orbits are
# on stdout, whole, byte for byte those of a run of just them (kept), then the
# same warning (their points written) and status
"$dps" --plot=none --tsv -e 'poincare E=-1.9 psi0=0.01:0.01:2 crossings=2000' > "$tmp/out" 2> "$tmp/err" &
pid=$!
sleep 1.5
kill -s INT "$pid"
wait "$pid"
rc=$?
k=$(sed -n 's/^<eval>:1:1: warning: poincare: interrupted: orbits 1 to \([0-9]*\) of 200 finished, their \([0-9]*\) points written$/\1 \2/p' "$tmp/err")
orbits=${k% *}
if [ "$rc" = 130 ] && [ -n "$k" ] && [ "${k#* }" = $((orbits * 2000)) ] && [ "$orbits" -gt 0 ] \
   && [ "$(sed -n 2p "$tmp/err")" = "<eval>:1:1: error: interrupted" ] \
   && "$dps" --plot=none --tsv -e "if 1 { poincare E=-1.9 psi0=(0.01:0.01:2)[1:$orbits] crossings=2000 }" > "$tmp/ref" 2> /dev/null \
   && cmp -s "$tmp/ref" "$tmp/out"; then
	echo "ok: batch --tsv, streamed: the $orbits finished orbits written whole, exit 130"
else
	echo "FAIL: batch --tsv, streamed: status $rc (want 130), $(wc -l < "$tmp/out") lines; stderr:"
	cat "$tmp/err"
	fail=1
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
