#!/bin/sh
# lab.sh: the lab sheet can be followed from help alone.  `help` names
# `help lab`; `help lab` names the sheet, which exists under scripts/ (the
# sheet's own numbers are checked by its asserts, in scripts.sh); every
# "help NAME" its "Read:" lines name has help; and its "Type:" lines, typed
# in order into one session, run without an error or a warning.
set -u
dps=${DPS:-$(pwd)/src/dps}
srcdir=${DPS_SRCDIR:-.}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/dps-lab.XXXXXX") || exit 99
trap 'rm -rf "$tmp"' EXIT INT TERM
fail=0
"$dps" -e help | grep -q 'help lab' || { echo "FAIL: help does not name help lab"; fail=1; }
sheet=$("$dps" -e 'help lab' | grep -o 'dps lab/[a-z0-9-]*\.dps' | head -n 1)
sheet=${sheet#dps }
[ -n "$sheet" ] && [ -f "$srcdir/scripts/$sheet" ] || { echo "FAIL: help lab names no sheet under scripts/ ('$sheet')"; exit 1; }
sheet=$srcdir/scripts/$sheet
for name in $(sed -n 's/^print "Read: \(.*\)"$/\1/p' "$sheet" | grep -o 'help [a-z]*' | sed 's/^help //'); do
	"$dps" -e "help $name" >/dev/null 2>"$tmp/err" || { echo "FAIL: the sheet says 'help $name': $(cat "$tmp/err")"; fail=1; }
done
sed -n 's/^print "Type: \(.*\)"$/\1/p' "$sheet" | sed 's/\\"/"/g' >"$tmp/typed"
[ "$(wc -l <"$tmp/typed")" -ge 6 ] || { echo "FAIL: the sheet has too few Type: lines"; exit 1; }
(cd "$tmp" && LC_ALL=C.UTF-8 COLUMNS=80 LINES=24 NO_COLOR=1 "$dps" --plot=text <"$tmp/typed" >"$tmp/out" 2>"$tmp/err")
rc=$?
if [ $rc != 0 ] || [ -s "$tmp/err" ]; then
	echo "FAIL: the sheet's Type: lines, typed in order: exit status $rc"
	cat "$tmp/typed" "$tmp/err"
	fail=1
fi
[ $fail = 0 ] && echo "PASS: the lab sheet ${sheet#"$srcdir"/}: $(wc -l <"$tmp/typed") typed lines run, its help exists"
exit $fail
