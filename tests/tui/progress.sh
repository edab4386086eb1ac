#!/bin/sh
# The progress bar (TERMINAL-NOTES.md §4).  A Poincare section of long
# orbits moves it crossing by crossing, not only when an orbit ends; it
# shows the time taken; Ctrl-C erases it, so the error starts its own line
# (in the REPL and in batch, where the run ends with status 130); in a pipe
# there is none.
. "${DPS_SRCDIR:-$(dirname "$0")/../..}/tests/tui/lib.sh"
# one thread: the orbits run one after the other, 20000 crossings each
start DPS_THREADS=1
section='poincare E=-0.8 psi0=0:0.05:0.2 crossings=20000'
type_text "$section"
keys Enter
wait_for '/100000' 10
# a count that is not a whole number of orbits: the bar moved within one
i=0
until screen | grep -E '\] [0-9]+/100000' | grep -vqE '\] (0|[0-9]*[02468]0000)/100000'; do
	i=$((i + 1))
	[ "$i" -gt 200 ] && fail "the bar did not move within an orbit"
	sleep 0.05
done
wait_for ' s, ~' 10    # the time taken and the time left, after a second
keys C-c
wait_line '<stdin>:1:1: error: poincare: interrupted' 5
wait_line 'dps>'
screen | grep -qF '/100000' && fail "the bar is still on the screen after Ctrl-C"
keys C-d
wait_for '[dps exited 0]'

# batch (-e): the same, and status 130
pane 80 24 "env TERM=tmux-256color LANG=C.UTF-8 DPS_THREADS=1 '$dps' -e '$section'; echo \"[dps exited \$?]\"; sleep 60"
wait_for '/100000' 10
keys C-c
wait_line '<eval>:1:1: error: poincare: interrupted' 5
wait_for '[dps exited 130]'
screen | grep -qF '/100000' && fail "the bar is still on the screen after Ctrl-C in batch"

# stderr in a pipe or a file: no bar, whatever the terminal
pane 80 24 "env TERM=tmux-256color LANG=C.UTF-8 DPS_THREADS=1 '$dps' -e 'poincare E=-0.8 psi0=0:0.05:0.2 crossings=3000' 2>'$tmp/err' | tail -1; echo \"[dps exited \$?]\"; sleep 60"
wait_for '[dps exited 0]' 30
[ -s "$tmp/err" ] && fail "stderr in a file got: $(od -c "$tmp/err" | head -3)"
echo "progress bar tests passed"
