#!/bin/sh
# tests/errors/valgrind.sh PROGRAM ARG...: runs the program under valgrind's
# memcheck (make check-valgrind sets it as DPS_WRAPPER).  Any memory error or
# definite/indirect leak makes the exit status 97, with valgrind's report on
# stderr; otherwise the program's own status and output pass through.
log=$(mktemp "${TMPDIR:-/tmp}/dps-valgrind.XXXXXX") || exit 99
valgrind -q --error-exitcode=97 --leak-check=full --show-leak-kinds=definite,indirect \
	--errors-for-leak-kinds=definite,indirect \
	--suppressions="$(dirname "$0")/valgrind.supp" --log-file="$log" "$@"
rc=$?
[ "$rc" = 97 ] && cat "$log" >&2
rm -f "$log"
exit "$rc"
