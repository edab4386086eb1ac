#!/bin/sh
# Ctrl-Z and the plot viewer.  In the viewer it stops dps with the terminal
# given back (the shell's prompt shows, not the plot), and fg draws the
# viewer again; so does a SIGTSTP sent from outside.  After the viewer has
# left, Ctrl-Z during a long command and fg leave the terminal as the REPL
# had it: no old plot drawn over the command, and Ctrl-C still stops it.
# Needs a shell with job control in the pane: bash (skipped without).
. "${DPS_SRCDIR:-$(dirname "$0")/../..}/tests/tui/lib.sh"
start_shell --plot=tui
viewer='h help  q back'

# Ctrl-Z in the viewer: stopped, the shell's screen back; fg: the viewer
type_text 'plot series([0, 1, 2], [0, 1, 4]), title="stop me"'
keys Enter
wait_for "$viewer"
keys C-z
wait_for 'Stopped'
wait_line 'sh$'
screen | grep -qF "$viewer" && fail "the viewer is still on the screen after Ctrl-Z"
type_text 'fg'
keys Enter
wait_for "$viewer"
wait_for 'stop me'
keys +
wait_for 'x 0.182..1.818'   # zoomed in from the data (0..2) a cell clear of the frame

# SIGTSTP from outside while the viewer waits for a key: the same
pid=$(ps -o pid= --ppid "$(tm display-message -p -t dps '#{pane_pid}')" | tr -d ' ')
[ -n "$pid" ] || fail "no dps process under the shell"
kill -TSTP "$pid"
wait_line 'sh$'
screen | grep -qF "$viewer" && fail "the viewer is still on the screen after SIGTSTP"
type_text 'fg'
keys Enter
wait_for 'x 0.182..1.818'   # zoomed in from the data (0..2) a cell clear of the frame
keys q
wait_line 'dps>'
keys C-l
wait_line 'dps>'

# After the viewer: Ctrl-Z during a long command, fg, then Ctrl-C stops it
type_text 'nnm mode=1 A1=0.001:0.0001:0.7'
keys Enter
wait_for '/6991'
keys C-z
wait_for 'Stopped'
wait_line 'sh$'
type_text 'fg'
keys Enter
wait_for '/6991'
screen | grep -qF "$viewer" && fail "fg drew the old plot over the command"
keys C-c
wait_for 'error: nnm: interrupted' 5
wait_line 'dps>'
screen | grep -qF "$viewer" && fail "the old plot is on the screen"
type_text 'print 6 * 7'
keys Enter
wait_line '42'
keys C-d
type_text 'echo "[dps exited $?]"'
keys Enter
wait_for '[dps exited 0]'
