#!/bin/sh
# repl_latency.sh: the REPL's answer time for the commands issue 19 names
# over the paper's ranges, "nnm mode=1 A1=0.01:0.01:0.7" (70 points at the
# default tolerances, for each integrator) and "poincare" of 8 orbits x 200
# crossings at E = -0.8 (W2's starts there, on 1 and 2 threads), measured
# as the wall time of "dps -e" (program start included), best and median
# of 11 runs.  The goal is under 50 ms.
DPS=${DPS:-src/dps}
t0=$(date +%s%N); "$DPS" -e '1' >/dev/null; t1=$(date +%s%N)
echo "REPL: dps -e '1' alone (program start) takes $(( (t1 - t0) / 1000 )) us"
# time LABEL VAR=VALUE COMMAND: best and median of 11 runs
time_cmd() {
	label=$1 env=$2 cmd=$3 times=
	for i in 1 2 3 4 5 6 7 8 9 10 11; do
		t0=$(date +%s%N)
		env "$env" "$DPS" -e "$cmd" >/dev/null || exit 1
		t1=$(date +%s%N)
		times="$times $(( (t1 - t0) / 1000 ))"
	done
	echo "$times" | tr ' ' '\n' | grep . | sort -n | awk -v label="$label" -v cmd="$cmd" '
		{ t[NR] = $1 }
		END { printf "REPL %s (%s): best %.1f ms, median %.1f ms over %d runs of dps -e\n",
		      cmd, label, t[1] / 1000, t[int((NR + 1) / 2)] / 1000, NR }'
}
for integ in dop853 cvode; do
	time_cmd "$integ" DPS_INTEGRATOR=$integ 'nnm mode=1 A1=0.01:0.01:0.7'
done
for th in 1 2; do
	time_cmd "$th thread(s)" DPS_THREADS=$th 'poincare E=-0.8 psi0=linspace(-7*pi/8, 7*pi/8, 8) crossings=200'
done
