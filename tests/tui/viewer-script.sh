#!/bin/sh
# The viewer during a script (scripts/paper.dps, 28 plots): q goes on to
# the next plot; Ctrl-Z stops dps with the shell's screen back and fg shows
# the same plot again; Ctrl-C stops the whole script, status 130, with the
# terminal restored.  In the REPL, Ctrl-C in the viewer stops the statement
# (what follows the plot does not run) and the prompt comes back with the
# variables kept.  Needs a shell with job control in the pane: bash
# (skipped without).
. "${DPS_SRCDIR:-$(dirname "$0")/../..}/tests/tui/lib.sh"
command -v bash >/dev/null 2>&1 || { echo "SKIP: no bash for job control"; exit 77; }
viewer='h help  q back'
shell_pane
type_text "'$dps' '$DPS_SRCDIR/scripts/paper.dps'"
keys Enter
wait_for 'Fig. 2b' 20
wait_for "$viewer"
keys q
wait_for 'Fig. 2c' 20
wait_for "$viewer"
keys C-z
wait_for 'Stopped'
wait_line 'sh$'
screen | grep -qF "$viewer" && fail "the viewer is still on the screen after Ctrl-Z"
type_text 'fg'
keys Enter
wait_for 'Fig. 2c'
wait_for "$viewer"
keys C-c
wait_line 'sh$' 5
type_text 'echo "[dps exited $?]"'
keys Enter
wait_for '[dps exited 130]'
screen | grep -qF "$viewer" && fail "the viewer is still on the screen after Ctrl-C"
screen | grep -qF 'error: interrupted' || fail "no 'interrupted' error after Ctrl-C"
screen | grep -qF '== Fig. 3' && fail "the script went on after Ctrl-C"

# the REPL: Ctrl-C in the viewer stops the statement, the session goes on
type_text "'$dps' -q"
keys Enter
wait_line 'dps>'
type_text 'n = 42; plot series([0, 1, 2], [0, 1, 4]), title="stop here"; print "went on"'
keys Enter
wait_for 'stop here'
keys C-c
wait_for 'error: interrupted'
wait_line 'dps>'
screen | grep -qx 'went on' && fail "the statement went on after Ctrl-C in the viewer"
type_text 'print n'
keys Enter
wait_line '42'
keys C-d
type_text 'echo "[repl exited $?]"'
keys Enter
wait_for '[repl exited 0]'
