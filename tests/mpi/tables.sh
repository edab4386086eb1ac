#!/bin/sh
# tests/mpi/tables.sh: the tables of atlas, poincare, fscan and lyapunov
# (every user of the parallel map) from mpirun -n 1, -n 2 and -n 3 are
# byte for byte those of one process without mpirun (the reference, one
# thread), and so is a file the run saves (written by rank 0 alone); a
# poincare streamed by --tsv is the same as kept.
set -u
. "${DPS_SRCDIR:-.}/tests/mpi/mpirun.sh"

# check NAME STATEMENTS: the reference, then 1, 2 and 3 ranks
check() {
	DPS_THREADS=1 "$dps" --tsv -e "$2" >"$tmp/ref" 2>"$tmp/ref.err" || { bad "$1: the reference failed"; cat "$tmp/ref.err"; return; }
	[ "$(wc -l <"$tmp/ref")" -gt 2 ] || bad "$1: the reference has no rows"
	for n in 1 2 3; do
		mpirun_dps $n --tsv -e "$2" >"$tmp/out" 2>"$tmp/err"
		rc=$?
		if [ $rc = 0 ] && cmp -s "$tmp/ref" "$tmp/out" && cmp -s "$tmp/ref.err" "$tmp/err"; then
			echo "ok: $1 on $n ranks is the same"
		else
			bad "$1 on $n ranks: status $rc"
			diff "$tmp/ref" "$tmp/out" | head -5
			diff "$tmp/ref.err" "$tmp/err" | head -5
		fi
	done
}
check atlas 'atlas mu=[0.5, 2] lambda=[0.5, 1, 2] mode=2'
check poincare 'poincare E=-1.8 psi0=[0.1, 0.3, 0.5, 0.7, 0.9] crossings=30'
# 24 orbits, the first of them (at phi0 = 2.8) slow, more than the window
# of 3 ranks (12): streamed (--tsv, a statement of its own), ranks wait
# for the first to leave (measured: 11 requests told later); kept (in a
# block), the same bytes
stream='poincare phi0=[2.8, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1,
	0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1] psi0=-0.5:0.05:0.65 crossings=200'
check "poincare streamed" "$stream"
cp "$tmp/ref" "$tmp/streamed"
check "poincare kept" "if 1 { $stream }"
cmp -s "$tmp/ref" "$tmp/streamed" || bad "poincare: the streamed reference is not the kept one"
check fscan 'fscan A1=0.3 A2=-0.6:0.1:0.6'
check lyapunov 'lyapunov E=[-1.5, -1] psi0=[0.2, 0.6, 1] tend=50'

# save: one file, rank 0's, the table of the reference
mpirun_dps 3 -e "t = atlas(mu=[0.5, 2], lambda=1, mode=1); save t \"$tmp/saved.tsv\"" >"$tmp/out" 2>&1
DPS_THREADS=1 "$dps" -e "t = atlas(mu=[0.5, 2], lambda=1, mode=1); save t \"$tmp/ref.tsv\"" >/dev/null 2>&1
if [ -s "$tmp/saved.tsv" ] && cmp -s "$tmp/ref.tsv" "$tmp/saved.tsv" && [ "$(ls "$tmp" | grep -c saved)" = 1 ]; then
	echo "ok: save under 3 ranks writes the reference's file"
else
	bad "save under 3 ranks"
	cat "$tmp/out"
fi
exit $fail
