#!/bin/sh
# search.sh: where dps finds a script (man page, FILES AND ENVIRONMENT):
# the working directory (for include: the including file's folder), then
# DPS_PATH's absolute directories in order, then the installed scripts
# ($DPS_PKGDATADIR); an absolute name or one with a . or .. component is
# never searched; a place that cannot be checked ends the search; errors
# name every place tried.  And `dps --list-scripts` (= `help scripts`): the
# directories in that order, their .dps files with the first comment line,
# a name an earlier directory holds marked, control characters replaced.
# Every expectation is written out here, from the files this test makes.
set -u
dps=${DPS:-$(pwd)/src/dps}
pkg=${DPS_PKGDATADIR:-/usr/local/share/dps}
unset DPS_PATH
tmp=$(mktemp -d "${TMPDIR:-/tmp}/dps-search.XXXXXX") || exit 99
trap 'rm -rf "$tmp"' EXIT INT TERM
t=$tmp
mkdir "$t/cwd" "$t/one" "$t/two" "$t/two/sub" "$t/cwd/rel" "$t/cwd/inc" "$t/one/inc" "$t/two/deep" \
	"$t/two/deep/a" "$t/two/deep/a/b" "$t/two/deep/a/b/c" || exit 99
w() { printf '%s\n' "$2" >"$t/$1" || exit 99; }
w cwd/x.dps 'print "cwd x"'
w one/x.dps 'print "one x"'
w one/y.dps '# y.dps: the one in one
print "one y"'
w two/y.dps '# y.dps: the one in two
print "two y"'
w two/z.dps 'print "two z"'
w cwd/rel/z.dps 'print "cwd/rel z"'
w two/sub/w.dps '#!/usr/bin/dps
# w.dps: a script with a "#!" line first
print "two sub w"'
w two/dot.dps 'print "two dot"'
w two/.hidden.dps '# hidden'
w two/notes.txt '# not a script'
w two/ctl.dps "$(printf '# ctl.dps: bell\007 and escape\033[31m here')"
w two/deep/a/b/three.dps '# three levels down'
w two/deep/a/b/c/four.dps '# four levels down: not listed'
ln -s ../two "$t/two/loop" || exit 99
ln -s self.dps "$t/one/self.dps" || exit 99
w two/self.dps 'print "two self"'
w one/inc/a.dps 'include "b.dps"'
w one/inc/b.dps 'print "one/inc b"'
w cwd/b.dps 'print "cwd b"'
w two/top.dps 'include "inc/a.dps"'

fail=0
n=0
# check NAME WANT-STATUS WANT-OUTPUT DPS-ARGS...: stdout and stderr together
check() {
	name=$1 want_rc=$2 want=$3
	shift 3
	n=$((n + 1))
	got=$(cd "$t/cwd" && LC_ALL=C.UTF-8 "$dps" --plot=none "$@" 2>&1 </dev/null)
	rc=$?
	if [ "$rc" != "$want_rc" ] || [ "$got" != "$want" ]; then
		echo "FAIL: $name: exit status $rc (want $want_rc)"
		printf '  got:  %s\n  want: %s\n' "$got" "$want"
		fail=1
	fi
}

check "the working directory comes first" 0 "cwd x" x.dps
export DPS_PATH="$t/one:$t/two"
check "the working directory before DPS_PATH" 0 "cwd x" x.dps
check "DPS_PATH in order" 0 "one y" y.dps
check "DPS_PATH's second directory" 0 "two z" z.dps
check "a folder in a search directory" 0 "two sub w" sub/w.dps
DPS_PATH=":rel::$t/two/" check "relative and empty DPS_PATH entries skipped" 0 "two z" z.dps
check "./ is never searched" 1 "dps: cannot read './y.dps': No such file or directory" ./y.dps
check "an absolute name is never searched" 1 \
	"dps: cannot read '/nonexistent-dps-dir/y.dps': No such file or directory" /nonexistent-dps-dir/y.dps
check "a .. component is never searched" 1 \
	"dps: cannot read 'inc/../y.dps': No such file or directory" inc/../y.dps
check "a . component is never searched" 1 \
	"dps: cannot read 'inc/./dot.dps': No such file or directory" inc/./dot.dps
DPS_PATH="rel:$t/one" check "every place tried, and the skipped entries, in the error" 1 \
	"dps: cannot read 'nope.dps': No such file or directory (tried nope.dps, $t/one/nope.dps, $pkg/nope.dps; DPS_PATH entries not absolute, skipped: 'rel')" \
	nope.dps
check "a place that cannot be checked ends the search" 1 \
	"dps: cannot read 'self.dps': Too many levels of symbolic links (tried self.dps, $t/one/self.dps)" self.dps
DPS_PATH="$t/o$(printf '\033')ne" check "control characters of DPS_PATH are not sent to the terminal" 1 \
	"dps: cannot read 'nope.dps': No such file or directory (tried nope.dps, $t/o?ne/nope.dps, $pkg/nope.dps)" nope.dps
DPS_PATH="$t/o$(printf '\377\302\233')ne" check "a byte that is not UTF-8, and a C1 control, are not sent either" 1 \
	"dps: cannot read 'nope.dps': No such file or directory (tried nope.dps, $t/o??ne/nope.dps, $pkg/nope.dps)" nope.dps
check "include: the search path after the working directory, then beside the including file" 0 \
	"one/inc b" -e 'include "inc/a.dps"'
check "include from a script found on the search path" 0 "one/inc b" top.dps
check "include from -e: the working directory first" 0 "cwd x" -e 'include "x.dps"'
check "include from -e: every place tried" 1 \
	"<eval>:1:9: error: cannot include 'nope.dps': No such file or directory (tried nope.dps, $t/one/nope.dps, $t/two/nope.dps, $pkg/nope.dps)
include \"nope.dps\"
        ^" -e 'include "nope.dps"'
w one/inc/c.dps 'include "nope.dps"'
check "include: every place tried, from a file found on the search path" 1 \
	"$t/one/inc/c.dps:1:9: error: cannot include 'nope.dps': No such file or directory (tried $t/one/inc/nope.dps, $t/one/nope.dps, $t/two/nope.dps, $pkg/nope.dps)
include \"nope.dps\"
        ^" inc/c.dps

# the listing: DPS_PATH's directories (a relative one skipped, a missing one
# said so), then the installed directory, which may or may not be there
DPS_PATH="$t/one:rel:$t/missing:$t/two"
export DPS_PATH
header="Scripts that \`dps NAME\` and \`include \"NAME\"\` find from any directory, when
NAME is not in the working directory (for include: beside the including
file).  DPS_PATH's directories come first, then the installed scripts:"
cat >"$t/want" <<EOF
$header

$t/one:
  inc/a.dps
  inc/b.dps
  inc/c.dps
  x.dps
  y.dps               the one in one

rel: skipped, DPS_PATH entries must be absolute

$t/missing: No such file or directory

$t/two:
  ctl.dps             bell? and escape?[31m here
  deep/a/b/three.dps  three levels down
  dot.dps
  self.dps
  sub/w.dps           a script with a "#!" line first
  top.dps
  y.dps               (not reached: $t/one/y.dps comes first)
  z.dps
EOF
(cd "$t/cwd" && "$dps" --list-scripts) >"$t/got" 2>&1 || { echo "FAIL: dps --list-scripts: exit status $?"; fail=1; }
# the installed directory's part depends on what is installed: only its
# first line is checked here (installed.sh checks the rest)
lines=$(wc -l <"$t/want")
last=$(sed -n "$((lines + 2))p" "$t/got")
case $last in
"$pkg (installed):" | "$pkg: No such file or directory") ;;
*)
	echo "FAIL: --list-scripts: the installed directory is not listed last as '$pkg': '$last'"
	fail=1 ;;
esac
n=$((n + 1))
if ! head -n "$lines" "$t/got" | diff -u "$t/want" -; then
	echo "FAIL: dps --list-scripts"
	fail=1
fi
n=$((n + 1))
(cd "$t/cwd" && "$dps" -e 'help scripts') >"$t/help" 2>&1
if ! cmp -s "$t/got" "$t/help"; then
	echo "FAIL: help scripts differs from dps --list-scripts"
	diff -u "$t/got" "$t/help"
	fail=1
fi
[ $fail = 0 ] && echo "PASS: $n checks of the script search path and its listing"
exit $fail
