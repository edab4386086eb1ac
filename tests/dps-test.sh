#!/bin/sh
# dps-test.sh: runs one script test.  For tests/lang/NAME.dps it copies the
# script (and its helpers NAME_*) to a fresh directory, runs
#   dps --plot=text NAME.dps  there, and compares stdout with NAME.out and
# stderr with NAME.err (when those exist).  The exit status must be 1 when
# NAME.err exists, else 0, unless the script's first line says
# "# exit: N".  Exit 0 pass, 1 fail (Automake's protocol).
set -u
test_path=$1
dir=$(cd "$(dirname "$test_path")" && pwd)
base=$(basename "$test_path")
name=${base%.dps}
dps=${DPS:-$(pwd)/src/dps}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/dps-test.XXXXXX") || exit 99
trap 'rm -rf "$tmp"' EXIT INT TERM
cp "$dir/$base" "$tmp/" || exit 99
for helper in "$dir/${name}"_*; do
	[ -e "$helper" ] && cp -R "$helper" "$tmp/"
done
want_rc=0
[ -f "$dir/$name.err" ] && want_rc=1
first=$(head -n 1 "$dir/$base")
case $first in
"# exit: "*) want_rc=${first#\# exit: } ;;
esac
args=
[ -f "$dir/$name.args" ] && args=$(cat "$dir/$name.args")
cd "$tmp" || exit 99
# shellcheck disable=SC2086
LC_ALL=C.UTF-8 COLUMNS=80 LINES=24 NO_COLOR=1 ${DPS_WRAPPER:-} "$dps" --plot=text $args "$base" >out 2>err </dev/null
rc=$?
fail=0
if [ "$rc" != "$want_rc" ]; then
	echo "FAIL: $name: exit status $rc, expected $want_rc"
	fail=1
fi
if [ -f "$dir/$name.out" ]; then
	if ! diff -u "$dir/$name.out" out; then
		echo "FAIL: $name: stdout differs from $name.out"
		fail=1
	fi
fi
if [ -f "$dir/$name.err" ]; then
	if ! diff -u "$dir/$name.err" err; then
		echo "FAIL: $name: stderr differs from $name.err"
		fail=1
	fi
elif [ -s err ]; then
	echo "FAIL: $name: unexpected stderr:"
	cat err
	fail=1
fi
[ $fail = 0 ] && echo "PASS: $name"
exit $fail
