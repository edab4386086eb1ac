#!/bin/sh
# Ctrl-C while the viewer draws a plot that takes seconds (3 million points
# zigzagging over the pane): the drawing stops within a second, the prompt
# comes back and the session keeps its variables.
. "${DPS_SRCDIR:-$(dirname "$0")/../..}/tests/tui/lib.sh"
start
type_text 'x = linspace(0, 1, 3000000); y = sin(x * 1e7); n = 42'
keys Enter
wait_line 'dps>' 20
type_text 'plot series(x, y)'
keys Enter
sleep 1
keys C-c
t0=$(date +%s%N)
wait_line 'dps>' 5
ms=$(( ($(date +%s%N) - t0) / 1000000 ))
# about 10 s to draw on an idle machine
[ "$ms" -lt 2500 ] || fail "the prompt came back $ms ms after Ctrl-C"
echo "prompt back $ms ms after Ctrl-C"
type_text 'print n'
keys Enter
wait_line '42'
