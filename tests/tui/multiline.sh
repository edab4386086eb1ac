#!/bin/sh
# Multi-line input: an open { gives the continuation prompt "...> " until
# the closing }, and the whole statement is one history entry, in this
# session and in the next.
. "${DPS_SRCDIR:-$(dirname "$0")/../..}/tests/tui/lib.sh"
start
type_text 'def sq(x) {'
keys Enter
wait_line '...>'
type_text 'return x * x'
keys Enter
wait_line '...> return x * x'
type_text '}'
keys Enter
wait_line '...> }'
type_text 'print sq(7)'
keys Enter
wait_line '49'
# an open ( continues too
type_text 'print max(3,'
keys Enter
wait_line '...>'
type_text '8)'
keys Enter
wait_line '8'
keys C-l Up Up
wait_line 'dps> print sq(7)'
keys Up
wait_line 'dps> def sq(x) {'
wait_line 'return x * x'
wait_line '}'
keys C-u C-d
wait_for '[dps exited 0]'

start
keys Up Up Up
wait_line 'dps> def sq(x) {'
wait_line 'return x * x'
keys Enter
type_text 'print sq(9)'
keys Enter
wait_line '81'
keys C-d
wait_for '[dps exited 0]'
