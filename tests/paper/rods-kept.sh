#!/bin/sh
# rods-kept.sh: a script of scripts/paper/ or scripts/beyond/ included from a
# session leaves mu and lambda as it found them (each sets its own rods for
# its figures and gives the session's back at the end), and runs the same
# whatever rods the session had: with mu = 0.7, lambda = 1.3 set before the
# include it exits 0 and the rods are 0.7 and 1.3 after it.  (The tour and
# the lab sheet set rods for the reader on purpose.)
set -u
dps=${DPS:-$(pwd)/src/dps}
srcdir=${DPS_SRCDIR:-.}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/dps-rods.XXXXXX") || exit 99
trap 'rm -rf "$tmp"' EXIT INT TERM
list=$(cd "$srcdir" && find scripts/paper scripts/beyond -name '*.dps' | LC_ALL=C sort)
[ -n "$list" ] || { echo "no scripts under $srcdir/scripts"; exit 99; }
fail=0
for s in $list; do
	(cd "$tmp" && LC_ALL=C.UTF-8 "$dps" --plot=none --no-warnings -e 'mu = 0.7; lambda = 1.3' \
		-e "include \"$srcdir/$s\"" -e 'print mu, lambda' >"$tmp/out" 2>"$tmp/err" </dev/null)
	rc=$?
	last=$(tail -n 1 "$tmp/out")
	if [ $rc != 0 ] || [ "$last" != "0.7 1.3" ]; then
		echo "FAIL: $s: exit status $rc, rods after it '$last' (want '0.7 1.3')"
		head -n 3 "$tmp/err"
		fail=1
	else
		echo "ok: $s leaves mu = 0.7, lambda = 1.3"
	fi
done
exit $fail
