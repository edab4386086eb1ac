#!/bin/sh
# tests/signals/signals.sh: signals in batch.  Ctrl-C (SIGINT) 0.3 s into a
# long command stops it within a second with exit 130 and a located
# "...: interrupted" error; SIGTERM and SIGHUP end a run promptly with
# 128 + the signal; a closed pipe (dps ... | head -1) ends dps quietly.
set -u
dps=${DPS:-$(pwd)/src/dps}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/dps-signals.XXXXXX") || exit 99
trap 'rm -rf "$tmp"' EXIT
fail=0

now() { date +%s%N; }

# stop SIGNAL STATUS MESSAGE STATEMENT: run STATEMENT, send SIGNAL after
# 0.3 s, expect STATUS within 1 s and MESSAGE in the first line of stderr.
stop() {
	sig=$1 want=$2 msg=$3 stmt=$4
	"$dps" -e "$stmt" > "$tmp/out" 2> "$tmp/err" &
	pid=$!
	sleep 0.3
	t0=$(now)
	kill -s "$sig" "$pid"
	wait "$pid"
	rc=$?
	ms=$((($(now) - t0) / 1000000))
	first=$(head -n 1 "$tmp/err")
	if [ "$rc" != "$want" ] || [ "$ms" -gt 1000 ] || [ "$first" != "$msg" ]; then
		echo "FAIL: SIG$sig to '$stmt': status $rc (want $want) after $ms ms; stderr:"
		cat "$tmp/err"
		fail=1
	else
		echo "ok: SIG$sig stops '$stmt' in $ms ms, status $rc"
	fi
}

stop INT 130 "<eval>:1:1: error: nnm: interrupted" "nnm mode=1 A1=0.001:0.001:3"
stop INT 130 "<eval>:1:1: error: poincare: interrupted" "poincare E=-1.9 psi0=0.1 crossings=100000"
stop INT 130 "<eval>:1:1: error: simulate: interrupted" "simulate phi0=1 psi0=1.2 tend=1e6 dt=1"
stop INT 130 "<eval>:1:8: error: fscan: interrupted" "x = 1; fscan(A1=0.3, A2=-1:0.000001:1)"
stop INT 130 "<eval>:1:1: error: interrupted" "while 1 { x = 1 }"
# a text plot of 100000 points zigzagging over 1000 x 1000 cells: 3 s to draw
stop INT 130 "<eval>:1:29: error: plot: interrupted" \
	"x = linspace(0, 1, 100000); plot series(x, sin(x * 1e6)), width=1000, height=1000"
if "$dps" -e 'help hb' > /dev/null 2>&1; then
	stop INT 130 "<eval>:1:1: error: hb: interrupted" "hb mode=1 A1=0.001:0.00001:0.7 harmonics=12"
else
	echo "skip: no hb command in this build"
fi
stop TERM 143 "<eval>:1:1: error: nnm: interrupted" "nnm mode=1 A1=0.001:0.001:3"
stop HUP 129 "<eval>:1:1: error: interrupted" "while 1 { x = 1 }"

# A reader that goes away: no message, whatever the status (SIGPIPE's 141).
for stmt in 'for i in 1:1000000 { print i }' 'simulate phi0=1 psi0=1 tend=1e4 dt=0.01'; do
	"$dps" -e "$stmt" 2> "$tmp/err" | head -n 1 > /dev/null
	if [ -s "$tmp/err" ]; then
		echo "FAIL: '$stmt' | head -1 wrote to stderr:"
		cat "$tmp/err"
		fail=1
	else
		echo "ok: '$stmt' | head -1 ends quietly"
	fi
done
exit $fail
