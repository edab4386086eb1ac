# lib.sh: what the tmux-driven REPL tests share.  Each test sources it, gets
# a private tmux server (-L, no config), a 100x30 pane (TUI_W x TUI_H when
# set), TERM=tmux-256color,
# LANG=C.UTF-8, a fresh HOME and history file, and helpers that poll the
# screen instead of sleeping.  Exit 77 (skip) without tmux.
set -u
if ! command -v tmux >/dev/null 2>&1; then
	echo "SKIP: tmux is not installed"
	exit 77
fi
dps=${DPS:-$(pwd)/src/dps}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/dps-tui.XXXXXX") || exit 99
sock=dps-test-$$
mkdir -p "$tmp/home" "$tmp/work"
hist=$tmp/state/dps/history

tm() { tmux -L "$sock" -f /dev/null "$@"; }
cleanup() {
	tm kill-server >/dev/null 2>&1
	rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 1' INT TERM HUP

fail() {
	echo "FAIL: $*"
	echo "--- screen:"
	tm capture-pane -p -t dps 2>/dev/null | sed -e :a -e '/^\n*$/{$d;N;ba' -e '}'
	exit 1
}

# pane W H COMMAND: the session "dps", a W x H pane in $tmp/work running
# COMMAND (any session before it ended).  A new tmux server now and then
# exits at once while others start beside it (make -j2 check: "server
# exited unexpectedly"): tried up to three times.
pane() {
	tm kill-session -t dps >/dev/null 2>&1
	_tries=0
	until tm new-session -d -s dps -x "$1" -y "$2" -c "$tmp/work" "$3"; do
		_tries=$((_tries + 1))
		[ $_tries -lt 3 ] || fail "cannot start tmux"
		sleep 0.5
	done
}

# start [VAR=value ...]: run dps -q in the pane, in $tmp/work, with the
# variables given; when dps ends the pane shows "[dps exited N]" and stays.
# $dps_pid is dps's process id.
start() {
	tm kill-session -t dps >/dev/null 2>&1
	rm -f "$tmp/pid"
	{
		# a Ctrl-C for dps must not end this shell too (the reset handler
		# leaves dps's own disposition as the default)
		echo "trap : INT"
		echo 'unset LC_ALL LC_NUMERIC LC_CTYPE LANGUAGE'
		echo "export TERM=tmux-256color LANG=C.UTF-8 HOME='$tmp/home' XDG_STATE_HOME='$tmp/state' DPS_HISTFILE='$hist'"
		for v in "$@"; do echo "export '$v'"; done
		echo "sh -c 'echo \$\$ >\"\$0\"; exec \"\$1\" -q' '$tmp/pid' '$dps'"
		echo 'echo "[dps exited $?]"'
		echo 'exec sleep 60'
	} >"$tmp/run.sh"
	pane "${TUI_W:-100}" "${TUI_H:-30}" "sh '$tmp/run.sh'"
	wait_line 'dps>'
	dps_pid=$(cat "$tmp/pid")
}

# shell_pane: an interactive bash in the pane (job control), at its prompt
shell_pane() {
	pane "${TUI_W:-100}" "${TUI_H:-30}" "env -u LC_ALL TERM=tmux-256color LANG=C.UTF-8 HOME='$tmp/home' DPS_HISTFILE='$hist' PS1='sh$ ' bash --norc --noprofile -i"
	wait_line 'sh$'
}

# start_shell [DPS ARGS]: an interactive bash in the pane (job control, for
# Ctrl-Z and fg) that runs dps -q ARGS; skips (77) without bash.
start_shell() {
	command -v bash >/dev/null 2>&1 || { echo "SKIP: no bash for job control"; exit 77; }
	shell_pane
	type_text "'$dps' -q $*"
	keys Enter
	wait_line 'dps>'
}

# the screen, wrapped lines joined, trailing blanks dropped
screen() { tm capture-pane -p -J -t dps 2>/dev/null | sed 's/ *$//'; }

# wait_for TEXT [SECONDS]: poll the screen until it shows TEXT (fixed string)
wait_for() {
	_limit=$(( ${2:-5} * 20 ))
	_i=0
	while ! screen | grep -qF -- "$1"; do
		_i=$((_i + 1))
		[ "$_i" -gt "$_limit" ] && fail "no '$1' on the screen after ${2:-5} s"
		sleep 0.05
	done
}

# count TEXT: how many lines of the screen contain TEXT
count() { screen | grep -cF -- "$1"; }

# keys ARGS: tmux send-keys to the pane (words like Enter, Tab, C-c, Up)
keys() { tm send-keys -t dps "$@" || fail "send-keys $*"; }
# type TEXT: literal text, no key names
type_text() { tm send-keys -t dps -l -- "$1" || fail "send-keys -l $1"; }

# enter TEXT: type TEXT at the prompt "dps>", wait until the screen shows
# it there, then Enter.  Waiting for the next prompt straight after typing
# can meet the old prompt's line before the echo replaces it (CI, two jobs
# on a loaded machine: help.sh read the PAGER's file before help ran).
enter() {
	type_text "$1"
	wait_line "dps> $1"
	keys Enter
}

# wait_line LINE [SECONDS]: poll until a whole line of the screen is LINE
wait_line() {
	_limit=$(( ${2:-5} * 20 ))
	_i=0
	while ! screen | grep -qxF -- "$1"; do
		_i=$((_i + 1))
		[ "$_i" -gt "$_limit" ] && fail "no line '$1' on the screen after ${2:-5} s"
		sleep 0.05
	done
}
