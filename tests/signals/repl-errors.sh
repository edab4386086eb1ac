#!/bin/sh
# tests/signals/repl-errors.sh: the REPL in tmux.  A syntax error, an unknown
# name, Ctrl-C in a long command and a bad mu each print their located error
# and the session goes on with x intact (the prompt then shows the bad mu).
# Skips (77) without tmux.
set -u
command -v tmux > /dev/null || exit 77
dps=${DPS:-$(pwd)/src/dps}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/dps-repl.XXXXXX") || exit 99
sock="$tmp/tmux.sock"
trap 'tmux -S "$sock" kill-server 2> /dev/null; rm -rf "$tmp"' EXIT
tmux -S "$sock" new-session -d -x 100 -y 40 \
	"env TERM=xterm LC_ALL=C.UTF-8 DPS_HISTFILE='$tmp/history' '$dps' -q" || exit 99
type() { tmux -S "$sock" send-keys "$@"; sleep 0.5; }
screen() { tmux -S "$sock" capture-pane -p | sed '/^$/d'; }
# until TEXT: poll the screen (up to 20 s: the machine may be loaded) until
# it shows TEXT, so that no key is sent before the output it follows
until_shown() {
	_i=0
	while ! screen | grep -qF -- "$1"; do
		_i=$((_i + 1))
		[ $_i -le 400 ] || { echo "FAIL: no '$1' on the screen after 20 s"; screen; exit 1; }
		sleep 0.05
	done
}
until_shown 'dps>'
type 'x = 5' Enter
type 'y = x +)' Enter
type 'print nosuch' Enter
until_shown "unknown name 'nosuch'"
type 'nnm mode=1 A1=0.00001:0.00001:1' Enter
type C-c
until_shown 'error: nnm: interrupted'
type 'print x + 1' Enter
type 'mu = nan; linear' Enter
type 'print x * 2' Enter
until_shown '10'
# the last prompt too, before the screen is compared
_i=0
while [ "$(screen | tail -n 1)" != 'dps mu=nan>' ] && [ $_i -lt 400 ]; do
	_i=$((_i + 1))
	sleep 0.05
done
screen > "$tmp/got"
cat > "$tmp/want" <<'END'
dps> x = 5
dps> y = x +)
<stdin>:1:8: error: unmatched ')'
y = x +)
       ^
dps> print nosuch
<stdin>:1:7: error: unknown name 'nosuch'
print nosuch
      ^
dps> nnm mode=1 A1=0.00001:0.00001:1
<stdin>:1:1: error: nnm: interrupted
nnm mode=1 A1=0.00001:0.00001:1
^
dps> print x + 1
6
dps> mu = nan; linear
<stdin>:1:11: error: linear: mu must be a finite number > 0 (it is nan)
mu = nan; linear
          ^
dps mu=nan> print x * 2
10
dps mu=nan>
END
diff -u "$tmp/want" "$tmp/got" || { echo "FAIL: the REPL session differs"; exit 1; }
echo "ok: errors and Ctrl-C in the REPL leave the session and x intact"
