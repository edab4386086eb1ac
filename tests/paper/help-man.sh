#!/bin/sh
# help-man.sh: the command table and man/dps.1 agree.  For every command
# (dps --list-names) and the plot pieces series, rods, heatmap, the man page
# has a subsection ".SS NAME" that gives, as the table says them
# (dps --list-params):
#   - each parameter with its default: "NAME (default X)" or
#     "NAME (required)" (an empty default is written "");
#   - each key=value option of a built-in that takes any arguments (plot,
#     animate, series) as "NAME=";
#   - the columns, as a line "Columns: ...".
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

"$dps" --list-names >"$tmp/names" || { echo "FAIL: dps --list-names: exit status $?"; exit 1; }
"$dps" --list-params >"$tmp/params" || { echo "FAIL: dps --list-params: exit status $?"; exit 1; }
names=$(awk '$1 == "command" { print $2 }' "$tmp/names")
[ -n "$names" ] || { echo "FAIL: dps --list-names lists no commands"; exit 1; }
for f in series rods heatmap; do
	grep -qx "function $f" "$tmp/names" && names="$names $f"
done

fail=0
checked=0
for name in $names; do
	if ! grep -q "^\.SS $name\$" "$tmp/man.txt"; then
		echo "FAIL: $name: no '.SS $name' in man/dps.1"
		fail=1
		continue
	fi
	# the subsection: from ".SS name" to the next .SS or .SH
	awk -v n="$name" '
		/^\.S[SH] / { on = ($0 == ".SS " n); next }
		on' "$tmp/man.txt" >"$tmp/sec"
	# what the man page must say, one line each: the exact line, or (for
	# an option) "=KEY=", a text the section must hold
	awk -F '\t' -v n="$name" '
		$2 != n { next }
		$3 == "param" && $6 == "required" { print $4 " (required)" }
		$3 == "param" && $6 == "default" { print $4 " (default " ($7 == "" ? "\"\"" : $7) ")" }
		$3 == "option" { print "=" $4 "=" }
		$3 == "columns" { print "Columns: " $4 }' "$tmp/params" >"$tmp/want"
	while IFS= read -r want; do
		checked=$((checked + 1))
		case $want in
		=*=)
			key=${want#=}
			if ! grep -qF -- "$key" "$tmp/sec"; then
				echo "FAIL: $name: the table has the option '$key' but the man page's $name section does not"
				fail=1
			fi ;;
		*)
			if ! grep -qF -x -- "$want" "$tmp/sec"; then
				echo "FAIL: $name: the man page does not give '$want'"
				fail=1
			fi ;;
		esac
	done <"$tmp/want"
done
[ $fail = 0 ] && echo "PASS: the command table and man/dps.1 agree on $(echo $names | wc -w) commands ($checked checks)"
exit $fail
