#!/bin/sh
# repl_nnm.sh: the REPL's answer time for "nnm mode=1 A1=0.01:0.01:0.7"
# (70 points at the default tolerances), measured as the wall time of
# "dps -e" (program start included), best and median of 11 runs, for each
# integrator.  The goal is under 50 ms.
DPS=${DPS:-src/dps}
cmd='nnm mode=1 A1=0.01:0.01:0.7'
t0=$(date +%s%N); "$DPS" -e '1' >/dev/null; t1=$(date +%s%N)
echo "REPL: dps -e '1' alone (program start) takes $(( (t1 - t0) / 1000 )) us"
for integ in dop853 cvode; do
	times=
	for i in 1 2 3 4 5 6 7 8 9 10 11; do
		t0=$(date +%s%N)
		DPS_INTEGRATOR=$integ "$DPS" -e "$cmd" >/dev/null || exit 1
		t1=$(date +%s%N)
		times="$times $(( (t1 - t0) / 1000 ))"
	done
	echo "$times" | tr ' ' '\n' | grep . | sort -n | awk -v integ="$integ" -v cmd="$cmd" '
		{ t[NR] = $1 }
		END { printf "REPL %s (%s): best %.1f ms, median %.1f ms over %d runs of dps -e\n",
		      cmd, integ, t[1] / 1000, t[int((NR + 1) / 2)] / 1000, NR }'
done
