#!/bin/sh
# The viewer and the REPL on terminals other than a colour UTF-8 one:
# NO_COLOR leaves no colour escape on the viewer's screen (there are some
# without it); --ascii and ascii = 1 draw it without braille; on vt100 (no
# alternate screen) q leaves no status line behind; TERM=dumb shows one
# prompt after a statement, not two.
. "${DPS_SRCDIR:-$(dirname "$0")/../..}/tests/tui/lib.sh"
viewer='h help  q back'
two='t = 0:0.05:6; plot series(t, sin(t), label="phi"), series(t, cos(t), label="psi")'

# the screen with its escapes (tmux re-encodes what the terminal was told)
escapes() { tm capture-pane -p -e -t dps 2>/dev/null; }
# braille on the screen: U+2800..U+28FF, UTF-8 bytes E2 A0..A3 xx
braille() { screen | LC_ALL=C grep -q "$(printf '\342[\240-\243]')"; }
# lines carrying an SGR colour: 30-37, 38;..., 39, 40-49, 90-97, 100-107
colour_lines() {
	escapes | grep -cE "$(printf '\033')\\[([0-9;]*;)?(3[0-9]|4[0-9]|9[0-7]|10[0-7])(;[0-9;]*)?m"
}

# colour by default, so that the count below can fail
start
type_text "$two"
keys Enter
wait_for "$viewer"
[ "$(colour_lines)" -gt 0 ] || fail "no colour on the viewer's screen without NO_COLOR"
braille || fail "no braille in a UTF-8 viewer"
keys q
wait_line 'dps>'
# ascii = 1: the viewer draws in ASCII
type_text "ascii = 1; $two"
keys Enter
wait_for "$viewer"
braille && fail "braille in the viewer with ascii = 1"
screen | grep -qF '+---' || fail "no ASCII frame with ascii = 1"
keys q
keys C-d
wait_for '[dps exited 0]'

# NO_COLOR: not one colour escape; --ascii as ascii = 1
tm kill-session -t dps >/dev/null 2>&1
pane 100 30 "env NO_COLOR=1 TERM=tmux-256color LANG=C.UTF-8 HOME='$tmp/home' DPS_HISTFILE='$hist' '$dps' -q --ascii; sleep 60"
wait_line 'dps>'
type_text "$two"
keys Enter
wait_for "$viewer"
n=$(colour_lines)
[ "$n" = 0 ] || fail "$n lines carry colour escapes with NO_COLOR"
braille && fail "braille in the viewer with --ascii"
keys q
wait_line 'dps>'

# vt100: no smcup, so the viewer's screen stays unless cleared; after q
# nothing of it is left, and the next output is not written over it
pane 100 30 "env TERM=vt100 LANG=C.UTF-8 HOME='$tmp/home' DPS_HISTFILE='$hist' '$dps' -q; sleep 60"
wait_line 'dps>'
type_text "$two"
keys Enter
wait_for "$viewer"
keys q
wait_line 'dps>'
screen | grep -qF "$viewer" && fail "the status line stays on vt100 after q"
screen | grep -qF 'phi' && fail "the plot stays on vt100 after q"
type_text 'print 12345'
keys Enter
wait_line '12345'
[ "$(count 'dps>')" = 2 ] || fail "not two prompts after q and a print on vt100"

# TERM=dumb: one prompt a line, after a statement printing nothing, after
# one printing a line and after a table
pane 100 30 "env TERM=dumb LANG=C.UTF-8 HOME='$tmp/home' DPS_HISTFILE='$hist' '$dps' -q; sleep 60"
wait_line 'dps>'
for s in 'x = 1' 'print 2' 'linear'; do
	type_text "$s"
	keys Enter
	wait_for "dps> $s"
done
wait_line '   2   2.295165972  -2.097167541'
sleep 0.3   # a doubled prompt would be written right after the first
wait_line 'dps>'
screen | grep -qF 'dps> dps>' && fail "a doubled prompt on TERM=dumb"
[ "$(count 'dps>')" = 4 ] || fail "not one prompt a statement on TERM=dumb"
exit 0
