#!/bin/sh
# The README's session ("A session") is a transcript of the REPL: its
# lines after a prompt are typed into dps -q in a terminal and the screen
# must then read as the block does, prompts (with the mu and lambda they
# show) and printed digits alike, so that the README cannot drift from the
# program.
. "${DPS_SRCDIR:-$(dirname "$0")/../..}/tests/tui/lib.sh"
readme=${DPS_SRCDIR:-.}/README
# the indented block under the "A session" heading, after "$ src/dps -q"
awk '/^A session$/ { in_s = 1; next }
	in_s && /^    \$ src\/dps -q$/ { block = 1; next }
	block && !/^    / { exit }
	block { print substr($0, 5) }' "$readme" >"$tmp/want"
sed -n 's/^dps[^>]*> //p' "$tmp/want" >"$tmp/typed"
[ "$(wc -l <"$tmp/typed")" -ge 3 ] && grep -qv '^dps[^>]*> ' "$tmp/want" ||
	fail "no session in $readme (A session, then '    \$ src/dps -q', prompts and output)"
start
n=0
while IFS= read -r line; do
	n=$((n + 1))
	type_text "$line"
	keys Enter
	# the statement has run when the next prompt (or the end) shows
	i=0
	until [ "$(screen | grep -c '^dps[^>]*>')" -gt "$n" ] || screen | grep -qF '[dps exited'; do
		i=$((i + 1))
		[ "$i" -gt 600 ] && fail "line $n of the session did not finish in 30 s: $line"
		sleep 0.05
	done
done <"$tmp/typed"
wait_for '[dps exited 0]'
screen | sed -n '/^dps[^>]*>/,$p' | sed '/^\[dps exited 0\]$/,$d' | sed -e :a -e '/^\n*$/{$d;N;ba' -e '}' >"$tmp/got"
if ! cmp -s "$tmp/want" "$tmp/got"; then
	echo "FAIL: the screen differs from the README's session (- README, + screen):"
	diff -u "$tmp/want" "$tmp/got"
	exit 1
fi
echo "the README's session: $n statements, $(wc -l <"$tmp/want") lines, as shown"
