#!/bin/sh
# atlas_cells.sh: cells per second of the atlas on 1 and 2 threads (the
# parallel map dealing cells out as threads free up), over the 18 cells of
# a 3 x 3 grid of the rods, both modes (cells differ in cost by about 10x),
# best of 3 runs of "dps -e" each, and the speed-up.  Issue 17 asks for at
# least 1.8x on 2 processes.
DPS=${DPS:-src/dps}
cmd='atlas mu=[0.5, 1, 2] lambda=[0.5, 1, 2]'
cells=18
best() {
	b=
	for i in 1 2 3; do
		t0=$(date +%s%N)
		DPS_THREADS=$1 "$DPS" -e "$cmd" >/dev/null || exit 1
		t1=$(date +%s%N)
		t=$(( (t1 - t0) / 1000 ))
		if [ -z "$b" ] || [ "$t" -lt "$b" ]; then b=$t; fi
	done
	echo "$b"
}
t1=$(best 1)
t2=$(best 2)
awk -v t1="$t1" -v t2="$t2" -v n=$cells -v cmd="$cmd" 'BEGIN {
	printf "atlas (%s, %d cells): 1 thread %.2f s (%.2f cells/s), 2 threads %.2f s (%.2f cells/s), speed-up %.2fx\n",
	       cmd, n, t1 / 1e6, n / (t1 / 1e6), t2 / 1e6, n / (t2 / 1e6), t1 / t2 }'
