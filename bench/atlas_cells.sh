#!/bin/sh
# atlas_cells.sh: cells per second of the atlas on 1 and 2 processes
# (mpirun -n 1 and -n 2 when dps is built with MPI: DPS_MPIRUN, from
# configure; else 1 and 2 threads, the parallel map dealing cells out as
# threads free up), over the 18 cells of a 3 x 3 grid of the rods, both
# modes (cells differ in cost by about 10x), best of 3 runs of "dps -e"
# each, and the speed-up.  Issue 17 asks for at least 1.8x on 2 processes.
DPS=${DPS:-src/dps}
cmd='atlas mu=[0.5, 1, 2] lambda=[0.5, 1, 2]'
cells=18
if [ -n "${DPS_MPIRUN:-}" ]; then
	kind="mpirun -n"
	unit=process units=processes
	if [ "$(id -u)" = 0 ]; then
		OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
		export OMPI_ALLOW_RUN_AS_ROOT OMPI_ALLOW_RUN_AS_ROOT_CONFIRM
	fi
else
	kind=threads
	unit=thread units=threads
fi
# run N: the command on N processes or threads
run() {
	if [ -n "${DPS_MPIRUN:-}" ]; then
		"$DPS_MPIRUN" -n "$1" "$DPS" -e "$cmd"
	else
		DPS_THREADS=$1 "$DPS" -e "$cmd"
	fi
}
best() {
	b=
	for i in 1 2 3; do
		t0=$(date +%s%N)
		run "$1" >/dev/null || exit 1
		t1=$(date +%s%N)
		t=$(( (t1 - t0) / 1000 ))
		if [ -z "$b" ] || [ "$t" -lt "$b" ]; then b=$t; fi
	done
	echo "$b"
}
t1=$(best 1)
t2=$(best 2)
awk -v t1="$t1" -v t2="$t2" -v n=$cells -v cmd="$cmd" -v kind="$kind" -v unit="$unit" -v units="$units" 'BEGIN {
	printf "atlas (%s, %d cells, %s): 1 %s %.2f s (%.2f cells/s), 2 %s %.2f s (%.2f cells/s), speed-up %.2fx\n",
	       cmd, n, kind, unit, t1 / 1e6, n / (t1 / 1e6), units, t2 / 1e6, n / (t2 / 1e6), t1 / t2 }'
