#!/bin/sh
# Tab completion in the REPL: command argument names, commands, variables,
# file names inside a string.
. "${DPS_SRCDIR:-$(dirname "$0")/../..}/tests/tui/lib.sh"
touch "$tmp/work/pendulum_setup.dps"
start

# after a command, its argument names with "="
type_text 'nnm mo'
keys Tab
wait_line 'dps> nnm mode='
type_text '1 A'
keys Tab
wait_line 'dps> nnm mode=1 A1='
keys C-u

# the first word: commands and keywords
type_text 'hel'
keys Tab
wait_line 'dps> help'
keys C-u

# a variable the session defined
type_text 'amplitude = 0.25'
keys Enter
type_text 'print ampl'
keys Tab
wait_line 'dps> print amplitude'
keys Enter
wait_line '0.25'

# a file name inside a string, from the working directory; the quote closes
type_text 'include "pendulum_se'
keys Tab
wait_line 'dps> include "pendulum_setup.dps"'
keys C-u

# help topics: `help poinc` completes to the poincare command
type_text 'help poinc'
keys Tab
wait_line 'dps> help poincare'
keys C-u C-d
wait_for '[dps exited 0]'
