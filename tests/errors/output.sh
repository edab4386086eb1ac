#!/bin/sh
# tests/errors/output.sh: a write to standard output that fails (here
# /dev/full: ENOSPC) ends the run with a located error and status 1, for a
# command's table, --tsv, print, printf and a text plot, and no statement
# after it runs.
set -u
dps=${DPS:-$(pwd)/src/dps}
[ -w /dev/full ] || { echo "SKIP: no /dev/full"; exit 77; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/dps-output.XXXXXX") || exit 99
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 99
fail=0
full="cannot write to standard output: No space left on device"

# expect STATUS FIRST-LINE-OF-STDERR ARGS...: dps ARGS > /dev/full
expect() {
	want_rc=$1 want=$2
	shift 2
	${DPS_WRAPPER:-} "$dps" "$@" > /dev/full 2> "$tmp/err" < /dev/null
	rc=$?
	first=$(head -n 1 "$tmp/err")
	if [ $rc != "$want_rc" ] || [ "$first" != "$want" ]; then
		echo "FAIL: dps $* > /dev/full: status $rc (want $want_rc), stderr:"
		cat "$tmp/err"
		fail=1
	else
		echo "ok: dps $* > /dev/full: $first"
	fi
}

expect 1 "<eval>:1:1: error: $full" -e linear
expect 1 "<eval>:1:1: error: $full" --tsv -e linear
expect 1 "<eval>:1:1: error: $full" --tsv -e 'simulate phi0=0.1 psi0=0.1 tend=1e3'
expect 1 "<eval>:1:1: error: $full" -e 'print 1'
expect 1 "<eval>:1:1: error: $full" -e 'printf "%d", 2'
expect 1 "<eval>:1:1: error: $full" -e 'levels'
expect 1 "<eval>:1:1: error: cannot write to standard output" --plot=text -e 'plot series([0, 1], [0, 1])'
# the failing statement ends the run: nothing after it runs
expect 1 "<eval>:1:1: error: $full" -e 'print 1' -e 'save table(a=[1]) "after.tsv"'
[ -e after.tsv ] && { echo "FAIL: a statement ran after the failed write"; fail=1; }
# a run that prints nothing succeeds
expect 0 "" -e 'x = 1'
exit $fail
