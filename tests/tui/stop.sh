#!/bin/sh
# Ctrl-Z at the prompt stops dps with the terminal given back to the shell;
# after fg the prompt and the half-typed line come back and editing goes
# on.  Needs a shell with job control in the pane: bash (skipped without).
. "${DPS_SRCDIR:-$(dirname "$0")/../..}/tests/tui/lib.sh"
start_shell
type_text 'print 3'
# the line must be on the screen first: the tty driver turns C-z into
# SIGTSTP at once, before a slow dps (a loaded machine) has read the text
wait_for 'dps> print 3'
keys C-z
wait_for 'Stopped'
wait_line 'sh$'
type_text 'fg'
keys Enter
# the line is drawn again under the shell's messages
i=0
until [ "$(count 'dps> print 3')" = 2 ]; do
	i=$((i + 1))
	[ "$i" -gt 200 ] && fail "after fg the line was not drawn again"
	sleep 0.05
done
type_text '4'
keys Enter
wait_line '34'
keys C-d
type_text 'echo "[dps exited $?]"'
keys Enter
wait_for '[dps exited 0]'
