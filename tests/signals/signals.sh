#!/bin/sh
# tests/signals/signals.sh: signals in batch.  Ctrl-C (SIGINT) 0.3 s into a
# long command stops it within a second with exit 130 and a located
# "...: interrupted" error; SIGTERM and SIGHUP end a run promptly with
# 128 + the signal; so does Ctrl-C on a blocked FIFO and while a big table
# is printed or saved, and no statement runs after it; a closed pipe
# (dps ... | head -1) ends dps quietly.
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

stop INT 130 "<eval>:1:1: error: nnm: interrupted" "nnm mode=1 A1=0.00001:0.00001:1"
stop INT 130 "<eval>:1:1: error: poincare: interrupted" "poincare E=-1.9 psi0=0.1 crossings=100000"
stop INT 130 "<eval>:1:1: error: simulate: interrupted" "simulate phi0=1 psi0=1.2 tend=1e6 dt=1"
# 1e5 points: a few seconds of work, and a list built in a few ms, so that
# the signal lands in fscan even on a loaded machine (2e6 points took longer
# than 0.3 s to build under load, and the signal came before fscan began)
stop INT 130 "<eval>:1:8: error: fscan: interrupted" "x = 1; fscan(A1=0.3, A2=-1:0.00002:1)"
stop INT 130 "<eval>:1:1: error: interrupted" "while 1 { x = 1 }"
# a text plot of 100000 points zigzagging over 1000 x 1000 cells: 3 s to draw
stop INT 130 "<eval>:1:29: error: plot: interrupted" \
	"x = linspace(0, 1, 100000); plot series(x, sin(x * 1e6)), width=1000, height=1000"
if "$dps" -e 'help hb' > /dev/null 2>&1; then
	stop INT 130 "<eval>:1:1: error: hb: interrupted" "hb mode=1 A1=0.001:0.00001:0.7 harmonics=12"
else
	echo "skip: no hb command in this build"
fi
stop TERM 143 "<eval>:1:1: error: nnm: interrupted" "nnm mode=1 A1=0.00001:0.00001:1"
stop HUP 129 "<eval>:1:1: error: interrupted" "while 1 { x = 1 }"

# Ctrl-C while dps waits on a FIFO nobody writes to (or reads from): the
# blocked open is interrupted, and so is the run (130), whether the FIFO is
# included, loaded, saved to or the script itself.
mkfifo "$tmp/fifo" || exit 99
stop INT 130 "<eval>:1:9: error: cannot include '$tmp/fifo': interrupted" "include \"$tmp/fifo\""
stop INT 130 "<eval>:1:10: error: load: cannot load '$tmp/fifo': interrupted" "t = load(\"$tmp/fifo\")"
stop INT 130 "<eval>:1:19: error: cannot save '$tmp/fifo': interrupted" "save table(a=[1]) \"$tmp/fifo\""
"$dps" "$tmp/fifo" 2> "$tmp/err" &
pid=$!
sleep 0.3
kill -s INT $pid
wait $pid
rc=$?
if [ $rc != 130 ] || [ "$(cat "$tmp/err")" != "dps: cannot read '$tmp/fifo': interrupted" ]; then
	echo "FAIL: SIGINT while the script is read from a FIFO: status $rc, stderr:"
	cat "$tmp/err"
	fail=1
else
	echo "ok: SIGINT while the script is read from a FIFO: status 130"
fi

# A signal while a big table is being printed or saved: the print stops
# within a second, the run ends with 128 + the signal, and no statement
# after it runs ("after" never printed).  The signal is sent once the work
# is under way: the first output is on stdout, or the temporary of the save
# exists.
big='t = emap(phi0=linspace(-3, 3, 2000), psi0=linspace(-3, 3, 2000))'
# mid SIGNAL STATUS WHAT STATEMENT [OPTION]: WHAT is "output" or "temp"
mid() {
	sig=$1 want=$2 what=$3 stmt=$4 opt=${5:-}
	mkdir "$tmp/mid" && cd "$tmp/mid" || exit 99
	printf 'old\n' > t.tsv
	"$dps" $opt -e "$big" -e "$stmt" -e 'print "after"' > out 2> err &
	pid=$!
	i=0
	while [ $i -lt 200 ]; do
		if [ $what = output ]; then
			[ -s out ] && break
		else
			ls -A | grep -q '^\.dps-' && break
		fi
		sleep 0.05
		i=$((i + 1))
	done
	t0=$(now)
	kill -s "$sig" "$pid"
	wait "$pid"
	rc=$?
	ms=$((($(now) - t0) / 1000000))
	if [ "$rc" != "$want" ] || [ "$ms" -gt 1000 ] || grep -q after out || ! grep -q interrupted err \
	   || [ "$(cat t.tsv)" != old ] || ls -A | grep -q '^\.dps-'; then
		echo "FAIL: SIG$sig during '$stmt' $opt: status $rc (want $want) after $ms ms; stderr:"
		cat err
		tail -c 100 out
		ls -A
		fail=1
	else
		echo "ok: SIG$sig stops '$stmt' $opt in $ms ms, status $rc, nothing after it runs"
	fi
	cd "$tmp" && rm -rf "$tmp/mid"
}
mid INT 130 output 'print t'
mid INT 130 output 't'
mid TERM 143 output 'print t'
mid INT 130 temp 'save t "t.tsv"'
mid TERM 143 temp 'save t "t.tsv"'
mid INT 130 output 'print t' --tsv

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
