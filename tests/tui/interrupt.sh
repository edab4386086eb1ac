#!/bin/sh
# Ctrl-C: during a long nnm it stops the command within a second and the
# session goes on with its variables; at the prompt it clears the line; at
# a continuation prompt it drops the unfinished statement.
. "${DPS_SRCDIR:-$(dirname "$0")/../..}/tests/tui/lib.sh"
start

type_text 'x = 42'
keys Enter
# about 20 s of work uninterrupted; Ctrl-C once its progress bar shows
type_text 'nnm mode=1 A1=0.001:0.0001:0.7'
keys Enter
wait_for '/6991'
keys C-c
t0=$(date +%s%N)
wait_for 'error: nnm: interrupted' 2
wait_line 'dps>' 2
t1=$(date +%s%N)
ms=$(( (t1 - t0) / 1000000 ))
# 150-300 ms on an idle machine, up to 1.4 s seen with `make -j8 check`
# on two cores (the time includes this script's polling); a command that
# did not poll the flag would take about 20 s
[ "$ms" -lt 2500 ] || fail "the prompt came back after $ms ms"
echo "prompt back $ms ms after Ctrl-C"
type_text 'print x'
keys Enter
wait_line '42'

# at the prompt: the typed line is dropped, a fresh prompt shown
type_text 'print 999'
wait_line 'dps> print 999'   # read by readline before the signal, not after
keys C-c
wait_line 'dps> print 999^C'
wait_line 'dps>'
type_text 'print 5'
keys Enter
wait_line '5'
screen | grep -qx '999' && fail "the cleared line ran"

# at a continuation prompt: the open block is dropped
type_text 'if 1 {'
keys Enter
wait_line '...>'
type_text 'print 7'
wait_line '...> print 7'
keys C-c
wait_line '...> print 7^C'
type_text 'print 6'
keys Enter
wait_line '6'
screen | grep -qx '7' && fail "the dropped block ran"
keys C-d
wait_for '[dps exited 0]'
