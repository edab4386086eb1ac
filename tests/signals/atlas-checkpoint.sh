#!/bin/sh
# tests/signals/atlas-checkpoint.sh: the atlas's table is the same bit for
# bit on 1 and 2 threads; a run killed (SIGKILL) or stopped (Ctrl-C) keeps
# the rows of the cells it finished in its checkpoint, and a rerun with the
# same arguments computes only the others (each cell once in the file) and
# prints the table of the run that was never stopped, a line cut by the
# kill dropped; a checkpoint of other arguments, in use by another run, or
# edited (a row changed or moved: its check; a cell twice, a line that is no row) is refused
# and left as it is.  The reference is a run without checkpoint.
set -u
dps=${DPS:-$(pwd)/src/dps}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/dps-atlas.XXXXXX") || exit 99
trap 'rm -rf "$tmp"' EXIT
fail=0
grid='atlas mu=[0.5, 1, 2] lambda=[0.5, 1, 2] mode=2'

bad() {
	echo "FAIL: $*"
	fail=1
}

# lines FILE: its lines (0 when it does not exist yet)
lines() {
	if [ -f "$1" ]; then wc -l <"$1" | tr -d ' '; else echo 0; fi
}

# wait_rows FILE N PID: until FILE has N lines (2 of them the key and the
# header) or PID ends; at most 60 s.  1 when PID ended first.
wait_rows() {
	k=0
	while [ "$(lines "$1")" -lt "$2" ]; do
		kill -0 "$3" 2>/dev/null || return 1
		k=$((k + 1))
		[ $k -lt 1200 ] || return 1
		sleep 0.05
	done
	return 0
}

DPS_THREADS=1 "$dps" --tsv -e "$grid" >"$tmp/ref" 2>"$tmp/err" || { cat "$tmp/err"; exit 1; }
[ "$(lines "$tmp/ref")" = 10 ] || bad "the reference has $(lines "$tmp/ref") lines, not a header and 9 rows"
DPS_THREADS=2 "$dps" --tsv -e "$grid" >"$tmp/two" 2>&1
if cmp -s "$tmp/ref" "$tmp/two"; then echo "ok: 1 and 2 threads give the same table"; else bad "2 threads differ"; fi

# SIGKILL after two cells; a cut line as a kill during a write leaves it
ck=$tmp/ck.tsv
DPS_THREADS=2 "$dps" --tsv -e "$grid checkpoint=\"$ck\"" >/dev/null 2>&1 &
pid=$!
if wait_rows "$ck" 4 $pid; then
	kill -s KILL $pid
	wait $pid 2>/dev/null
	kept=$(($(lines "$ck") - 2))
	if [ $kept -ge 2 ] && [ $kept -lt 9 ]; then echo "ok: SIGKILL kept $kept of 9 rows"; else bad "SIGKILL kept $kept rows"; fi
else
	wait $pid
	bad "the run ended before two cells were in its checkpoint"
fi
printf '0.5\t0.5\t2\t0.99' >>"$ck"
DPS_THREADS=2 "$dps" --tsv -e "$grid checkpoint=\"$ck\"" >"$tmp/resumed" 2>"$tmp/err"
rc=$?
if [ $rc = 0 ] && cmp -s "$tmp/ref" "$tmp/resumed" && [ "$(lines "$ck")" = 11 ] && [ ! -s "$tmp/err" ]; then
	echo "ok: the rerun gives the same table, each cell once in the checkpoint"
else
	bad "rerun after SIGKILL: status $rc, $(lines "$ck") lines in the checkpoint"
	cat "$tmp/err"
	diff "$tmp/ref" "$tmp/resumed"
fi
if [ "$(cut -f1-3 "$ck" | sed 1,2d | sort | uniq -d)" != "" ] || [ "$(tail -c 1 "$ck" | od -An -c | tr -d ' ')" != '\n' ]; then
	bad "the checkpoint repeats a cell or does not end with a newline"
fi
cp "$ck" "$tmp/ck.before"
DPS_THREADS=1 "$dps" --tsv -e "$grid checkpoint=\"$ck\"" >"$tmp/again" 2>&1
if cmp -s "$tmp/ref" "$tmp/again" && cmp -s "$ck" "$tmp/ck.before"; then
	echo "ok: a finished checkpoint gives the table again, unchanged"
else
	bad "a finished checkpoint"
fi

# other arguments: refused, the file left as it is
"$dps" -e "atlas mu=[0.5, 1, 2] lambda=[0.5, 1, 2] mode=1 checkpoint=\"$ck\"" >/dev/null 2>"$tmp/err"
rc=$?
want="<eval>:1:48: error: atlas: cannot use the checkpoint '$ck': it was written for other arguments (its line 1 has another key)"
if [ $rc = 1 ] && [ "$(head -n 1 "$tmp/err")" = "$want" ] && cmp -s "$ck" "$tmp/ck.before"; then
	echo "ok: a checkpoint of other arguments is refused"
else
	bad "other arguments: status $rc"
	cat "$tmp/err"
fi
"$dps" -e "rtol = 1e-12; $grid checkpoint=\"$ck\"" >/dev/null 2>"$tmp/err"
if [ $? = 1 ] && grep -q 'another key' "$tmp/err"; then
	echo "ok: so is one of other tolerances"
else
	bad "other tolerances were not refused"
fi

# a checkpoint edited by hand: a row of no cell of the grid, a cell twice,
# a line that is no row: each refused with its line, the file as it was
# refuse WHAT MESSAGE: the error for the checkpoint $tmp/ed.tsv
refuse() {
	cp "$tmp/ed.tsv" "$tmp/ed.before"
	"$dps" -e "$grid checkpoint=\"$tmp/ed.tsv\"" >/dev/null 2>"$tmp/err"
	rc=$?
	if [ $rc = 1 ] && [ "$(head -n 1 "$tmp/err")" = "<eval>:1:48: error: atlas: $2" ] && cmp -s "$tmp/ed.tsv" "$tmp/ed.before"; then
		echo "ok: $1 is refused"
	else
		bad "$1: status $rc"
		cat "$tmp/err"
	fi
}
sed '3s/^0\.5	/0.25	/' "$ck" >"$tmp/ed.tsv"
refuse "a row moved to another cell" "cannot use the checkpoint '$tmp/ed.tsv': line 3 was changed after dps wrote it (its check does not match)"
# a number changed (omega1, column 4, a value Eq. 15 fixes): tester 4 saw
# it printed as the atlas's own, exit 0
awk -F'\t' -v OFS='\t' 'NR == 4 { $4 = 0.5 } { print }' "$ck" >"$tmp/ed.tsv"
refuse "a number changed" "cannot use the checkpoint '$tmp/ed.tsv': line 4 was changed after dps wrote it (its check does not match)"
{ sed -n 1,3p "$ck"; sed -n 3p "$ck"; } >"$tmp/ed.tsv"
refuse "a cell twice" "the checkpoint '$tmp/ed.tsv' has two rows (lines 3 and 4) for mu = $(sed -n 3p "$ck" | cut -f1), lambda = $(sed -n 3p "$ck" | cut -f2), mode 2"
{ sed -n 1,2p "$ck"; printf '1\t2\n'; } >"$tmp/ed.tsv"
refuse "a line that is no row" "cannot use the checkpoint '$tmp/ed.tsv': line 3 is not a row of 20 numbers and its check"

# Ctrl-C: status 130, the rows kept; a second run on the same file while
# the first runs is refused
ck2=$tmp/ck2.tsv
DPS_THREADS=1 "$dps" -e "$grid checkpoint=\"$ck2\"" >/dev/null 2>"$tmp/err" &
pid=$!
if wait_rows "$ck2" 3 $pid; then
	"$dps" -e "$grid checkpoint=\"$ck2\"" >/dev/null 2>"$tmp/err2"
	rc2=$?
	kill -s INT $pid
	wait $pid
	rc=$?
	kept=$(($(lines "$ck2") - 2))
	if [ $rc = 130 ] && [ "$(head -n 1 "$tmp/err")" = "<eval>:1:1: error: atlas: interrupted" ] && [ $kept -ge 1 ]; then
		echo "ok: Ctrl-C stops the atlas (130) with $kept rows kept"
	else
		bad "Ctrl-C: status $rc, $kept rows"
		cat "$tmp/err"
	fi
	if [ $rc2 = 1 ] && grep -q "cannot use the checkpoint '$ck2': another run is using it" "$tmp/err2"; then
		echo "ok: a checkpoint in use is refused"
	else
		bad "a second run on a checkpoint in use: status $rc2"
		cat "$tmp/err2"
	fi
else
	wait $pid
	bad "the run ended before a cell was in its checkpoint"
fi
DPS_THREADS=2 "$dps" --tsv -e "$grid checkpoint=\"$ck2\"" >"$tmp/resumed" 2>&1
if cmp -s "$tmp/ref" "$tmp/resumed"; then
	echo "ok: the rerun after Ctrl-C gives the same table"
else
	bad "rerun after Ctrl-C"
fi
exit $fail
