#!/bin/sh
# tests/errors/limits.sh: work and memory follow what a run really does.
# Under an address-space limit (ulimit -v) far below what keeping every
# token and tree took: a 26 MB script of 1.2 million statements runs (it
# took 3 GB), a 14 KB file included 1000 times in a loop runs (880 MB).
# Under a CPU-time limit (ulimit -t) far above what linear work takes: a
# def of 100000 parameters and a call naming 30000 of them (quadratic:
# 23.5 s and 6.5 s).  A script of exactly 64 MiB is read, one byte more is
# refused, as a script and as an include.  One statement of more than a
# million parts is refused as the parser passes the limit.
set -u
dps=${DPS:-$(pwd)/src/dps}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/dps-limits.XXXXXX") || exit 99
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 99
fail=0
memory=300000   # KiB of address space: dps itself needs about 30000
cpu=10          # seconds

# check NAME WANT-STATUS WANT-STDOUT LIMIT ARGS...: LIMIT is a ulimit option
check() {
	name=$1 want_rc=$2 want_out=$3 limit=$4
	shift 4
	(ulimit $limit; exec "$dps" "$@") > out 2> err
	rc=$?
	if [ $rc != "$want_rc" ] || [ "$(cat out)" != "$want_out" ]; then
		echo "FAIL: $name: status $rc (want $want_rc), stdout '$(head -c 200 out)', stderr:"
		head -n 5 err
		fail=1
	else
		echo "ok: $name"
	fi
}

# a sanitizer build reserves terabytes of address space for its shadow
# memory: it cannot start under any such limit, and the memory checks skip
if (ulimit -v $memory; exec "$dps" -e 'x = 1') > /dev/null 2>&1; then
	awk 'BEGIN { for (i = 0; i < 1200000; i++) print "x = 1 + 2 * 3 - 4 / 5"; print "print x" }' > long.dps
	check "a 26 MB script in 300 MB" 0 6.2 "-v $memory" long.dps

	awk 'BEGIN { for (i = 0; i < 740; i++) print "y = y + 2 * 3 - 5" }' > part.dps
	printf 'y = 0\nfor i in 1:1000 { include "part.dps" }\nprint y\n' > loop.dps
	check "a 14 KB file included 1000 times in 300 MB" 0 740000 "-v $memory" loop.dps
	lim="-v $memory"
else
	echo "skip: dps does not start under ulimit -v $memory (a sanitizer build): no memory checks"
	lim="-t $cpu"
fi

awk 'BEGIN {
	printf "def f("
	for (i = 0; i < 100000; i++) printf "a%d, ", i
	print "b) { return a69999 + a99999 + b }"
	printf "print f("
	for (i = 0; i < 70000; i++) printf "%d, ", i
	for (i = 70000; i < 100000; i++) printf "a%d=%d, ", i, i
	print "b=7)"
}' > params.dps
check "def of 100000 parameters, 30000 named in a call, in ${cpu} s" 0 170005 "-t $cpu" params.dps

# one statement of 10 million parts (20 MB on one line) is refused with
# the limit's own message as soon as the parser passes it, in 300 MB (it
# took 2.3 GB and 16 s: 200 bytes a part while parsed and run)
awk 'BEGIN { printf "printf \"\""; for (i = 0; i < 10000000; i++) printf ", 1"; print "" }' > huge.dps
check "a statement of 10 million parts, refused in 300 MB" 1 "" "$lim" huge.dps
grep -q '^huge.dps:1:[0-9]*: error: this statement has more than 1000000 parts' err ||
	{ echo "FAIL: a statement of 10 million parts: $(head -c 300 err)"; fail=1; }

# exactly 64 MiB: a statement and a comment filling the rest
size=67108864
printf 'print "read"\n' > max.dps
head -c $((size - 14)) /dev/zero | tr '\0' '#' >> max.dps
echo >> max.dps
check "a script of exactly 64 MiB" 0 read "$lim" max.dps
cp max.dps over.dps
echo >> over.dps
check "a script of 64 MiB and a byte" 1 "" "$lim" over.dps
[ "$(cat err)" = "dps: cannot read 'over.dps': larger than 64 MiB" ] || { echo "FAIL: 64 MiB + 1: $(cat err)"; fail=1; }
check "an include of 64 MiB and a byte" 1 "" "$lim" -e 'include "over.dps"'
[ "$(head -n 1 err)" = "<eval>:1:9: error: cannot include 'over.dps': larger than 64 MiB" ] ||
	{ echo "FAIL: include of 64 MiB + 1: $(cat err)"; fail=1; }
exit $fail
