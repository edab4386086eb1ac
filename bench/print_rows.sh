#!/bin/sh
# print_rows.sh: the time a row of a printed table takes, aligned (the
# default) and --tsv, over a 1e6-row simulate (6 columns) written to
# /dev/null: the wall time of "dps -e" printing it, less that of the same
# run keeping the table in a variable (no printing), over the rows; best of
# 5 runs each.  Issue 19 asks for at most 1.5 us a row aligned.
DPS=${DPS:-src/dps}
sim='simulate(phi0=0.1, psi0=0.2, tend=1e4)'
rows=1000001
best() {
	b=
	for i in 1 2 3 4 5; do
		t0=$(date +%s%N)
		"$DPS" "$@" >/dev/null || exit 1
		t1=$(date +%s%N)
		t=$(( (t1 - t0) / 1000 ))
		if [ -z "$b" ] || [ "$t" -lt "$b" ]; then b=$t; fi
	done
	echo "$b"
}
t0=$(best -e "x = $sim")
ta=$(best -e "$sim")
tt=$(best --tsv -e "$sim")
awk -v t0="$t0" -v ta="$ta" -v tt="$tt" -v n=$rows -v sim="$sim" 'BEGIN {
	printf "print (%s, %d rows): computed alone %.2f s; aligned %.2f us a row (target <= 1.5), --tsv %.2f us a row\n",
	       sim, n, t0 / 1e6, (ta - t0) / n, (tt - t0) / n }'
