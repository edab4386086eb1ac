#!/bin/sh
# Tables in the REPL: aligned columns under a header; a long one shows its
# first and last rows with the count of the others between; one wider than
# the terminal comes as blocks of columns that fit, each after the first
# column.  Batch prints every row, and in a pipe a table is one block.
. "${DPS_SRCDIR:-$(dirname "$0")/../..}/tests/tui/lib.sh"
start
type_text 'linear'
keys Enter
wait_line 'mode         omega         ratio'
# mu = lambda = 1: omega1 = 0.85569, ratio 1.4305 (Eqs. 15-16)
wait_line '   1  0.8556945494   1.430500874'
keys C-l
type_text 'simulate phi0=0.1 psi0=0.1 tend=10'
keys Enter
wait_line '  ... 986 more rows ...'
wait_for '   0             0.1             0.1'
wait_for '  10  -0.06315740317'
wait_line 'dps>'
[ "$(screen | grep -c '^ *[0-9]')" = 15 ] || fail "not 10 + 5 rows shown"
keys C-d
wait_for '[dps exited 0]'

n=$(printf 'simulate phi0=0.1 psi0=0.1 tend=10\n' | "$dps" | wc -l)
[ "$n" = 1002 ] || fail "batch printed $n lines, not a header and 1001 rows"

# compare's 8 columns take 100: at 80 columns, two blocks of at most 80,
# the second after A1 again, holding between them every column and number
# of the one block a pipe gets
cmd='compare method="hb" mode=1 A1=0.1:0.1:0.3'
pane 80 24 "env TERM=tmux-256color LANG=C.UTF-8 HOME='$tmp/home' DPS_HISTFILE='$hist' '$dps' -q; sleep 60"
wait_line 'dps>'
type_text "$cmd"
keys Enter
wait_line ' A1   omega_shoot  limit'
wait_line 'dps>'
got=$(screen | awk -v c="dps> $cmd" '$0 == c { on = 1; next } /^dps>/ { on = 0 } on && NF')
[ "$(printf '%s\n' "$got" | LC_ALL=C.UTF-8 wc -L)" -le 80 ] || fail "a line of the wide table is over 80 columns"
[ "$(printf '%s\n' "$got" | grep -c '^ A1 ')" = 2 ] || fail "not two blocks, each under A1: $got"
want=$(printf '%s\n' "$cmd" | "$dps" | tr -s ' ' '\n' | sed '/^$/d' | sort)
have=$(printf '%s\n' "$got" | tr -s ' ' '\n' | sed '/^$/d' | sort -u)
[ "$(printf '%s\n' "$want" | sort -u)" = "$have" ] || fail "the blocks do not hold the same columns and numbers as the pipe's table"
[ "$(printf '%s\n' "$cmd" | "$dps" | head -n 1 | wc -w)" = 8 ] || fail "in a pipe the table is not one block"
