#!/bin/sh
# scripts.sh: runs every .dps file under scripts/ (scripts/paper/, the tour,
# scripts/beyond/ when it exists: whatever is there) in batch with text
# plots, from a fresh temporary directory so that nothing is written next to
# the scripts (make distcheck's tree is read-only).  Each must exit 0 with
# nothing on stderr, or with exactly the warnings of its expected stderr,
# tests/paper/warnings/PATH.err for scripts/PATH.dps (the script's path as
# given from the top directory); a failed assertion exits 1 and fails the test.
set -u
dps=${DPS:-$(pwd)/src/dps}
srcdir=${DPS_SRCDIR:-.}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/dps-scripts.XXXXXX") || exit 99
trap 'rm -rf "$tmp"' EXIT INT TERM
list=$(cd "$srcdir" && find scripts -name '*.dps' | LC_ALL=C sort)
[ -n "$list" ] || { echo "no scripts under $srcdir/scripts"; exit 99; }
fail=0
for s in $list; do
	start=$(date +%s)
	(cd "$tmp" && LC_ALL=C.UTF-8 COLUMNS=80 LINES=24 NO_COLOR=1 \
		"$dps" --plot=text "$srcdir/$s" >"$tmp/out" 2>"$tmp/err" </dev/null)
	rc=$?
	secs=$(( $(date +%s) - start ))
	want=$srcdir/tests/paper/warnings/${s#scripts/}
	want=${want%.dps}.err
	sed "s|^$srcdir/||" "$tmp/err" > "$tmp/err.top"
	if [ -f "$want" ] && ! cmp -s "$want" "$tmp/err.top"; then
		echo "FAIL: $s: stderr differs from ${want#"$srcdir"/}"
		diff -u "$want" "$tmp/err.top"
		fail=1
	elif [ "$rc" != 0 ] || { [ ! -f "$want" ] && [ -s "$tmp/err" ]; }; then
		echo "FAIL: $s: exit status $rc (${secs} s)"
		cat "$tmp/err"
		fail=1
	else
		echo "PASS: $s (${secs} s, $(wc -l <"$tmp/out") lines)"
	fi
	leftover=$(ls -A "$tmp" | grep -v '^out$' | grep -v '^err$' | grep -v '^err.top$')
	if [ -n "$leftover" ]; then
		echo "FAIL: $s left files behind: $leftover"
		fail=1
		(cd "$tmp" && rm -rf $leftover)
	fi
done
exit $fail
