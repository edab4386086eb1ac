#!/bin/sh
# Piped stdin is a script: no prompt, no echo, no terminal escapes; only
# what the statements print.
. "${DPS_SRCDIR:-$(dirname "$0")/../..}/tests/tui/lib.sh"
printf 'print 1\n' | "$dps" >"$tmp/out" 2>"$tmp/err"
rc=$?
[ "$rc" = 0 ] || fail "exit status $rc"
printf '1\n' | cmp -s - "$tmp/out" || { od -c "$tmp/out"; fail "stdout is not exactly '1'"; }
[ -s "$tmp/err" ] && { cat "$tmp/err"; fail "something on stderr"; }

# a multi-line statement, with a TERM that readline would use
printf 'if 1 {\n  print 2\n}\n' | TERM=tmux-256color "$dps" >"$tmp/out" 2>&1
printf '2\n' | cmp -s - "$tmp/out" || { od -c "$tmp/out"; fail "stdout is not exactly '2'"; }
exit 0
