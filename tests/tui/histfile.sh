#!/bin/sh
# An unusable history file is said once on stderr and the REPL goes on
# (history in memory only): a directory, /dev/full (the first append fails),
# XDG_STATE_HOME naming a file, and none of DPS_HISTFILE, XDG_STATE_HOME,
# HOME set.  DPS_THREADS and DPS_INTEGRATOR that cannot be used are said
# once too (before, all of these were ignored without a word); /dev/null
# as the history file is no warning.
. "${DPS_SRCDIR:-$(dirname "$0")/../..}/tests/tui/lib.sh"

# session VAR=value ...: start, run two statements, expect the warning
# (WANT, a fixed string) exactly once on the screen, leave with status 0
session() {
	want=$1
	shift
	start "$@"
	type_text 'x = 6 * 7'
	keys Enter
	type_text 'print x'
	keys Enter
	wait_line '42'
	wait_for "$want"
	[ "$(count "$want")" = 1 ] || fail "the warning '$want' came $(count "$want") times"
	keys C-d
	wait_for '[dps exited 0]'
}

mkdir "$tmp/histdir"
session "dps: warning: cannot use the history file '$tmp/histdir': Is a directory" "DPS_HISTFILE=$tmp/histdir"
session "dps: warning: cannot use the history file '/dev/full': No space left on device" "DPS_HISTFILE=/dev/full"
: > "$tmp/plainfile"
session "dps: warning: cannot use the history file '$tmp/plainfile/dps/history': Not a directory" \
	"DPS_HISTFILE=" "XDG_STATE_HOME=$tmp/plainfile"
session "dps: warning: no history file: DPS_HISTFILE, XDG_STATE_HOME and HOME are all unset" \
	"DPS_HISTFILE=" "XDG_STATE_HOME=" "HOME="
session "dps: warning: DPS_THREADS must be a whole number from 1 to 64, not 'garbage'" "DPS_THREADS=garbage"
session "dps: warning: DPS_INTEGRATOR must be dop853 or cvode, not 'garbage': using dop853" "DPS_INTEGRATOR=garbage"

# DPS_HISTFILE=/dev/null, the usual way to keep no history, is no warning
start "DPS_HISTFILE=/dev/null"
type_text 'print 6 * 7'
keys Enter
wait_line '42'
keys C-d
wait_for '[dps exited 0]'
[ "$(count 'warning')" = 0 ] || fail "DPS_HISTFILE=/dev/null gave a warning"
