#!/bin/sh
# Pasting a script (bracketed paste, on in readline 8.2): the lines arrive
# as one block, a tab in them is text, not completion; Enter runs the
# whole block, and later lines see what earlier ones defined.
. "${DPS_SRCDIR:-$(dirname "$0")/../..}/tests/tui/lib.sh"
start
printf 'a = 3\nif a > 2 {\n\tprint "big", a\n}\nprint a * 2\n' >"$tmp/paste.dps"
tm load-buffer -b script "$tmp/paste.dps" || fail "load-buffer"
tm paste-buffer -p -d -b script -t dps || fail "paste-buffer"
wait_line 'print a * 2'
screen | grep -q '^big' && fail "the paste ran before Enter"
keys Enter
wait_line 'big 3'
wait_line '6'
wait_line 'dps>'
# an unfinished block pasted: the continuation prompt asks for the rest
printf 'for i in [1, 2] {\n\tprint 10 * i\n' >"$tmp/paste.dps"
tm load-buffer -b script "$tmp/paste.dps" || fail "load-buffer"
tm paste-buffer -p -d -b script -t dps || fail "paste-buffer"
keys Enter
wait_line '...>'
type_text '}'
keys Enter
wait_line '20'
keys C-d
wait_for '[dps exited 0]'
