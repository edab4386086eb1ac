#!/bin/sh
# tests/errors/stream.sh: batch --tsv streams the rows of a simulate or a
# poincare that is a statement of its own at top level (written as
# computed, a poincare orbit once it and those before it are whole; none
# kept).  The reference is the same script with each such statement in a
# block (if 1 { ... }), where the table is kept and printed whole, or the
# table kept in a variable and printed: stdout
# must be byte for byte the same, and stderr the same messages (their
# columns differ by the block's).  Memory: under ulimit -v 30000 KiB, far
# below the 48 MB a 1000001-row table holds, the streamed run prints all
# of its rows and the kept one is refused (out of memory); so do
# 450000 points of poincare in 20000 KiB.  After a streamed table, _ is an
# error that says why.
set -u
dps=${DPS:-$(pwd)/src/dps}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/dps-stream.XXXXXX") || exit 99
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 99
fail=0
bad() { echo "FAIL: $*"; fail=1; }

# same NAME SCRIPT-LINES...: streamed and kept runs agree
same() {
	name=$1
	shift
	printf '%s\n' "$@" > s.dps
	sed 's/^\(simulate .*\|poincare .*\)$/if 1 { \1 }/' s.dps > k.dps
	"$dps" --plot=none --tsv s.dps > s.out 2> s.err < /dev/null
	src=$?
	"$dps" --plot=none --tsv k.dps > k.out 2> k.err < /dev/null
	krc=$?
	grep -E ': (warning|error): ' s.err | sed 's/^[^:]*:[0-9]*:[0-9]*: //' > s.msg
	grep -E ': (warning|error): ' k.err | sed 's/^[^:]*:[0-9]*:[0-9]*: //' > k.msg
	if [ $src != $krc ] || ! cmp -s s.out k.out || ! cmp -s s.msg k.msg || [ ! -s s.out ]; then
		bad "$name: streamed (status $src) and kept (status $krc) differ"
		diff s.out k.out | head -n 5
		diff s.msg k.msg | head -n 5
	else
		echo "ok: $name ($(wc -l < s.out) lines, status $src)"
	fi
}

same "100001 rows" 'simulate phi0=0.3 psi0=-0.2 tend=1000 dt=0.01'
same "tables, text and a loop between" 'print "start"' \
	'simulate phi0=0.3 psi0=-0.2 tend=10 dt=0.5' 'nnm mode=1 A1=0.1:0.1:0.3' \
	'for k in 1:2 { simulate phi0=0.1*k psi0=0 tend=2 dt=1 }' 'printf "end %d\n", 3' \
	'simulate phi0=0.2 psi0=0.1 tend=3 dt=1 project=0'
# the rods spin past 1000 rad: a warning after the rows
same "a warning" 'simulate phi0=1 psi0=1 dphi0=12 dpsi0=-9 tend=200 dt=0.5' 'linear'

# poincare: each orbit's points leave once it and those before it are
# done (2 threads: out of order), the same bytes
DPS_THREADS=2
export DPS_THREADS
same "poincare, 2 threads" 'poincare E=-1.8 psi0=0.05:0.05:0.9 crossings=300'
same "poincare, orbits skipped and a table between" 'poincare E=-1.9 psi0=[0.2, 3, 0.4] crossings=40' \
	'linear' 'poincare E=-1.2 psi0=[0.1, 0.2] dpsi0=[0.3, -0.1] crossings=30'
# an orbit at rest at the bottom finds no point: the header alone, a warning
same "poincare, no points" 'linear' 'poincare E=-2 psi0=0 crossings=3' 'linear'
# and the table kept in a variable prints the same bytes
printf 'p = poincare(E=-1.8, psi0=0.05:0.05:0.9, crossings=300)\np\n' > v.dps
"$dps" --plot=none --tsv v.dps > v.out 2> v.err < /dev/null
"$dps" --plot=none --tsv -e 'poincare E=-1.8 psi0=0.05:0.05:0.9 crossings=300' > s.out 2> s.err < /dev/null
cmp -s v.out s.out && [ "$(wc -l < s.out)" = 5401 ] || bad "poincare streamed and kept in a variable differ"

# --strict makes that warning an error: the streamed run has printed the
# rows before it (the kept one none), then the same error and status
printf 'simulate phi0=1 psi0=1 dphi0=12 dpsi0=-9 tend=200 dt=0.5\n' > w.dps
"$dps" --plot=none --tsv --strict w.dps > w.out 2> w.err < /dev/null
rc=$?
[ $rc = 1 ] && [ "$(wc -l < w.out)" = 402 ] && grep -q 'error: simulate: phi passes 1000 rad' w.err \
	|| bad "--strict: status $rc, $(wc -l < w.out) lines"
# a poincare's skipped seed, a warning after its orbits: the same
"$dps" --plot=none --tsv --strict -e 'poincare E=-1.9 psi0=[0.2, 3] crossings=3' -e 'print 1' > w.out 2> w.err
rc=$?
[ $rc = 1 ] && [ "$(wc -l < w.out)" = 4 ] && grep -q 'error: poincare: 3 of 6 rows: 1 of 2 psi0 skipped' w.err \
	&& [ "$(grep -c error w.err)" = 1 ] || bad "--strict poincare: status $rc, $(wc -l < w.out) lines"

# _ is not kept
"$dps" --plot=none --tsv -e 'simulate phi0=0.1 psi0=0.1 tend=2 dt=1' -e 'print len(_)' > u.out 2> u.err
rc=$?
[ $rc = 1 ] && [ "$(head -n 1 u.err)" = "<eval>:1:11: error: _ is not kept after a table streamed by --tsv: assign the table to a variable (t = simulate ..., t = poincare ...) to keep it" ] \
	|| { bad "_ after a streamed table: status $rc"; cat u.err; }
# ... until something sets it again
"$dps" --plot=none --tsv -e 'simulate phi0=0.1 psi0=0.1 tend=2 dt=1' -e 'linear' -e 'print len(_)' > u.out 2> u.err \
	&& [ "$(cat u.err)" = 2 ] || bad "_ set by a later table: '$(cat u.err)'"

# fits WHAT MEMORY LINES STATEMENT: the statement streamed prints its LINES
# in MEMORY KiB of address space, and kept (in a block) is refused there
fits() {
	(ulimit -v $2; exec "$dps" --plot=none --tsv -e "$4") > m.out 2> m.err
	rc=$?
	[ $rc = 0 ] && [ "$(wc -l < m.out)" = $3 ] && [ ! -s m.err ] \
		|| { bad "$1 streamed in $2 KiB: status $rc, $(wc -l < m.out) lines"; head -n 3 m.err; return; }
	(ulimit -v $2; exec "$dps" --plot=none --tsv -e "if 1 { $4 }") > m.out 2> m.err
	rc=$?
	if [ $rc = 1 ] && grep -q 'out of memory' m.err; then
		echo "ok: $1 streamed in $2 KiB of address space, refused when kept"
	else
		bad "$1 kept in $2 KiB: status $rc (the limit is not tight enough to test)"
	fi
}

# a sanitizer build cannot start under an address-space limit (limits.sh)
if (ulimit -v 20000; exec "$dps" -e 'x = 1') > /dev/null 2>&1; then
	fits "1000001 rows" 30000 1000002 'simulate phi0=0.3 psi0=-0.2 tend=1e4 dt=0.01'
	# 900 orbits x 500 crossings (rtol 1e-4, a few seconds): 450000 points,
	# 28.8 MB kept; streamed, a window of 8 orbits of 32 KB waits at most
	fits "450000 poincare points" 20000 450001 \
		'rtol = 1e-4; atol = 1e-4; poincare E=-1.8 psi0=0.001:0.001:0.9 crossings=500'
else
	echo "skip: dps does not start under ulimit -v 20000 (a sanitizer build): no memory check"
fi
exit $fail
