#!/bin/sh
# help-man.sh: `help` inside dps and man/dps.1 agree.  For every command that
# `dps -e help` lists (and the plot pieces series, rods, heatmap) the man
# page has a subsection ".SS NAME" that gives
#   - each argument of `help NAME` with its default: "NAME (default X)" or
#     "NAME (required)" (an empty default is written "");
#   - the columns of `help NAME` as a line "Columns: ...";
#   - for a command that takes free-form options (plot, animate), every
#     "key=" its help text names.
# The man source is compared after its font macros and escapes are removed.
set -u
dps=${DPS:-$(pwd)/src/dps}
srcdir=${DPS_SRCDIR:-.}
man=$srcdir/man/dps.1
tmp=$(mktemp -d "${TMPDIR:-/tmp}/dps-helpman.XXXXXX") || exit 99
trap 'rm -rf "$tmp"' EXIT INT TERM

# the man page as plain text lines: macro names, quotes and escapes dropped
sed -e 's/^\.\(B\|I\|BR\|RB\|BI\|IB\|IR\|RI\) //' \
    -e 's/\\f[BIRP]//g' -e 's/\\(dq/\x01/g' -e 's/"//g' -e 's/\x01/"/g' \
    -e 's/\\(en/-/g' -e 's/\\-/-/g' -e 's/\\~/ /g' -e 's/\\&//g' -e "s/\\\\('e/e/g" -e 's/  */ /g' \
    "$man" >"$tmp/man.txt"

"$dps" -e help >"$tmp/help" || { echo "FAIL: dps -e help: exit status $?"; exit 1; }
names=$(awk '/^Analysis commands/ { on = 1; next } /^Functions:/ { on = 0 } on && /^  [a-z]/ { print $1 }' "$tmp/help")
[ -n "$names" ] || { echo "FAIL: dps -e help lists no commands"; exit 1; }
for f in series rods heatmap; do
	grep -q "^  $f " "$tmp/help" && names="$names $f"
done

fail=0
checked=0
for name in $names; do
	# the subsection: from ".SS name" to the next .SS or .SH
	awk -v n="$name" '
		/^\.S[SH] / { on = ($0 == ".SS " n); next }
		on' "$tmp/man.txt" >"$tmp/sec"
	if ! grep -q "^\.SS $name\$" "$tmp/man.txt"; then
		echo "FAIL: $name: no '.SS $name' in man/dps.1"
		fail=1
		continue
	fi
	"$dps" -e "help $name" >"$tmp/h" || { echo "FAIL: help $name: exit status $?"; fail=1; continue; }
	# arguments: "  NAME  (default X)  text" or "  NAME  (required)  text";
	# X may hold one level of parentheses, as min(Esep,Es)
	awk '/^arguments:/ { on = 1; next } /^[^ ]/ { on = 0 }
	     on && match($0, /\((default ([^()]|\([^()]*\))*|required)\)/) {
	         split($0, w, " "); d = substr($0, RSTART, RLENGTH)
	         if (d == "(default )") d = "(default \"\")"
	         print w[1] " " d }' "$tmp/h" >"$tmp/args"
	while IFS= read -r want; do
		checked=$((checked + 1))
		if ! grep -qF -x -- "$want" "$tmp/sec"; then
			echo "FAIL: $name: the man page does not give '$want'"
			fail=1
		fi
	done <"$tmp/args"
	cols=$(sed -n 's/^columns: //p' "$tmp/h")
	if [ -n "$cols" ]; then
		checked=$((checked + 1))
		if ! grep -qF -x -- "Columns: $cols" "$tmp/sec"; then
			echo "FAIL: $name: the man page does not give 'Columns: $cols'"
			fail=1
		fi
	fi
	if [ ! -s "$tmp/args" ]; then
		for key in $(sed 1d "$tmp/h" | grep -o '[a-z][a-z]*=' | sort -u); do
			checked=$((checked + 1))
			if ! grep -qF -- "$key" "$tmp/sec"; then
				echo "FAIL: $name: help names '$key' but the man page's $name section does not"
				fail=1
			fi
		done
	fi
done
[ $fail = 0 ] && echo "PASS: help and man/dps.1 agree on $(echo $names | wc -w) commands ($checked checks)"
exit $fail
