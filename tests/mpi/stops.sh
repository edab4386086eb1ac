#!/bin/sh
# tests/mpi/stops.sh: under mpirun, an error on any rank stops every rank
# with its message, told once: Ctrl-C on rank 1 during an atlas (the cell
# it computes fails, rank 0 tells it), an error of the script (every
# rank's, rank 0 tells it), rank 1 stopped alone outside the parallel map
# (it tells its own); and an atlas whose rank 0 is killed (SIGKILL) under
# mpirun resumes from its checkpoint on another number of ranks to the
# table of one process.
set -u
. "${DPS_SRCDIR:-.}/tests/mpi/mpirun.sh"
grid='atlas mu=[0.5, 1, 2] lambda=[0.5, 1, 2] mode=2'

# pid_of RANK: the pid of that rank of the run now going, after up to 20 s
pid_of() {
	k=0
	while [ $k -lt 400 ]; do
		p=$(ranks | awk -v r="$1" '$2 == r { print $1 }')
		[ -n "$p" ] && { echo "$p"; return 0; }
		k=$((k + 1))
		sleep 0.05
	done
	return 1
}

# lines FILE: its lines (0 when it does not exist yet)
lines() {
	if [ -f "$1" ]; then wc -l <"$1" | tr -d ' '; else echo 0; fi
}

# ended PID: waits for the mpirun PID at most 20 s; 1 when it still runs
ended() {
	k=0
	while kill -0 "$1" 2>/dev/null; do
		k=$((k + 1))
		[ $k -lt 400 ] || { kill -s KILL "$1"; return 1; }
		sleep 0.05
	done
	return 0
}

# stop_rank1 DELAY N ARGS...: mpirun_dps N ARGS (stdout and stderr to
# $tmp/out and $tmp/err) with SIGINT to rank 1 after DELAY seconds; rc its
# status; fails when the run did not end within 20 s
stop_rank1() {
	delay=$1
	shift
	mpirun_dps "$@" >"$tmp/out" 2>"$tmp/err" &
	run=$!
	if p=$(pid_of 1); then
		sleep "$delay"
		kill -s INT "$p"
	fi
	ended $run || return 1
	wait $run
	rc=$?
	return 0
}

# Ctrl-C on rank 1 once the atlas has begun (its first cells take a
# second and more)
if stop_rank1 1 2 -e "$grid"; then
	if [ $rc != 0 ] && [ "$(grep -c '^<eval>:1:1: error: atlas: interrupted$' "$tmp/err")" = 1 ]; then
		echo "ok: Ctrl-C on rank 1 stops the atlas (status $rc), told once"
	else
		bad "Ctrl-C on rank 1: status $rc"
		cat "$tmp/err"
	fi
else
	bad "Ctrl-C on rank 1 did not stop the run"
fi

# an error of every rank: told once, status 1
mpirun_dps 3 -e 'print 1' -e 'y = nosuch' >"$tmp/out" 2>"$tmp/err"
rc=$?
if [ $rc = 1 ] && [ "$(cat "$tmp/out")" = 1 ] && [ "$(grep -c "error: unknown name 'nosuch'" "$tmp/err")" = 1 ]; then
	echo "ok: an error of the script stops all three ranks (status 1), told once"
else
	bad "an error of the script: status $rc"
	cat "$tmp/out" "$tmp/err"
fi

# rank 1 alone: it tells its own error and stops the run
if stop_rank1 0.5 2 -e 'x = 0' -e 'while x < 1e12 { x += 1 }'; then
	if [ $rc != 0 ] && grep -q '^dps: process 1 of 2 failed alone:$' "$tmp/err" \
	   && grep -q '^<eval>:1:1: error: interrupted$' "$tmp/err"; then
		echo "ok: rank 1 failing alone stops the run (status $rc) with its message"
	else
		bad "rank 1 failing alone: status $rc"
		cat "$tmp/err"
	fi
else
	bad "rank 1 failing alone did not stop the run"
fi

# kill rank 0 (SIGKILL) once two cells are in the checkpoint; mpirun
# stops the others; the rerun on 3 ranks gives the table of one process
DPS_THREADS=1 "$dps" --tsv -e "$grid" >"$tmp/ref" 2>&1 || bad "the reference failed"
ck=$tmp/ck.tsv
mpirun_dps 2 --tsv -e "$grid checkpoint=\"$ck\"" >/dev/null 2>&1 &
run=$!
p=$(pid_of 0)
k=0
while [ "$(lines "$ck")" -lt 4 ] && [ $k -lt 1200 ] && kill -0 $run 2>/dev/null; do
	k=$((k + 1))
	sleep 0.05
done
kill -s KILL "$p" 2>/dev/null
ended $run || bad "mpirun went on after rank 0 was killed"
wait $run 2>/dev/null
kept=$(($(lines "$ck") - 2))
if [ $kept -ge 2 ] && [ $kept -lt 9 ]; then echo "ok: SIGKILL of rank 0 kept $kept of 9 rows"; else bad "SIGKILL of rank 0 kept $kept rows"; fi
mpirun_dps 3 --tsv -e "$grid checkpoint=\"$ck\"" >"$tmp/resumed" 2>"$tmp/err"
rc=$?
if [ $rc = 0 ] && cmp -s "$tmp/ref" "$tmp/resumed" && [ "$(lines "$ck")" = 11 ] && [ ! -s "$tmp/err" ] \
   && [ "$(cut -f1-3 "$ck" | sed 1,2d | sort | uniq -d)" = "" ]; then
	echo "ok: the rerun on 3 ranks gives the same table, each cell once in the checkpoint"
else
	bad "rerun on 3 ranks: status $rc, $(lines "$ck") lines in the checkpoint"
	cat "$tmp/err"
	diff "$tmp/ref" "$tmp/resumed"
fi
exit $fail
