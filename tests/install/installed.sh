#!/bin/sh
# installed.sh (make installcheck, and so make distcheck): the installed dps
# against the tree it came from.
#   - the program, the man page, the bash completion and the Vim and nano
#     files are where configure put them, each the same as in the tree;
#   - the scripts under $(pkgdatadir) are exactly the tree's .dps files
#     under scripts/, byte for byte;
#   - from an empty directory, every installed script runs by name
#     (`dps paper/fig04-fscan.dps`): exit 0, nothing on stderr but the
#     warnings the tree's test expects of it (tests/paper/warnings/);
#   - `dps --list-scripts` lists each with its first comment line, read
#     here from the tree's file;
#   - the man page renders without a warning (where man is there).
# With DESTDIR the program's own $(pkgdatadir) is not where the files are:
# DPS_PATH points there instead (distcheck's install, under a prefix in a
# temporary directory, checks the program's own).
# The make variables come from the environment (tests/install/install.mk).
set -u
srcdir=${DPS_SRCDIR:?}
D=${DESTDIR:-}
dps=$D${bindir:?}/dps
pkg=$D${pkgdatadir:?}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/dps-installed.XXXXXX") || exit 99
trap 'rm -rf "$tmp"' EXIT INT TERM
fail=0
checks=0
if [ -n "$D" ]; then
	DPS_PATH=$pkg
	export DPS_PATH
else
	unset DPS_PATH
fi

# installed FILE-IN-THE-TREE INSTALLED-PATH
installed() {
	checks=$((checks + 1))
	if [ ! -f "$2" ]; then
		echo "FAIL: $1 is not installed as $2"
		fail=1
	elif ! cmp -s "$srcdir/$1" "$2"; then
		echo "FAIL: $2 differs from the tree's $1"
		fail=1
	fi
}
checks=$((checks + 1))
[ -x "$dps" ] || { echo "FAIL: no program $dps"; exit 1; }
installed man/dps.1 "$D${mandir:?}/man1/dps.1"
installed completion/dps "$D${bashcompletiondir:?}/dps"
installed editors/vim/ftdetect/dps.vim "$D${vimfilesdir:?}/ftdetect/dps.vim"
installed editors/vim/syntax/dps.vim "$D$vimfilesdir/syntax/dps.vim"
installed editors/nano/dps.nanorc "$D${nanodir:?}/dps.nanorc"

# the same set of scripts, the same bytes
(cd "$srcdir/scripts" && find . -name '*.dps' | sed 's|^\./||' | LC_ALL=C sort) >"$tmp/tree"
(cd "$pkg" && find . -name '*.dps' | sed 's|^\./||' | LC_ALL=C sort) >"$tmp/installed" ||
	{ echo "FAIL: no installed scripts in $pkg"; exit 1; }
checks=$((checks + 1))
if ! cmp -s "$tmp/tree" "$tmp/installed"; then
	echo "FAIL: the installed scripts (+) are not the tree's (-):"
	diff "$tmp/tree" "$tmp/installed" | sed -n 's/^</  -/p; s/^>/  +/p'
	fail=1
fi
for s in $(cat "$tmp/tree"); do
	[ -f "$pkg/$s" ] && installed "scripts/$s" "$pkg/$s"
done

# the program looks where the files are: its own directory comes last in
# the listing, and it is this one unless DESTDIR moved it
mkdir "$tmp/empty"
cd "$tmp/empty" || exit 99
"$dps" --list-scripts >"$tmp/list" 2>&1 || { echo "FAIL: dps --list-scripts: exit status $?"; fail=1; }
checks=$((checks + 1))
if [ -z "$D" ] && ! grep -qxF "$pkgdatadir (installed):" "$tmp/list"; then
	echo "FAIL: dps --list-scripts does not list $pkgdatadir as the installed scripts:"
	sed 's/^/  /' "$tmp/list"
	fail=1
fi
# each with its first comment line, "NAME:" dropped
for s in $(cat "$tmp/tree"); do
	checks=$((checks + 1))
	want=$(sed -n '1{s/^#[# ]*//; s/^[^ :]*\.dps: *//; s/[ 	]*$//; p;}' "$srcdir/scripts/$s")
	if ! awk -v n="$s" -v w="$want" '$1 == n { sub(/^ *[^ ]+ */, ""); if ($0 == w) found = 1 }
	                                   END { exit !found }' "$tmp/list"; then
		echo "FAIL: dps --list-scripts does not list '$s' with '$want'"
		fail=1
	fi
done

# every installed script runs by name from an empty directory
for s in $(cat "$tmp/tree"); do
	checks=$((checks + 1))
	start=$(date +%s)
	LC_ALL=C.UTF-8 COLUMNS=80 LINES=24 NO_COLOR=1 "$dps" --plot=text "$s" >"$tmp/out" 2>"$tmp/err" </dev/null
	rc=$?
	secs=$(($(date +%s) - start))
	# the warnings a script means to show are those the tree's test expects
	# (tests/paper/warnings/PATH.err), the installed file named as there
	want=$srcdir/tests/paper/warnings/${s%.dps}.err
	[ -f "$want" ] || want=/dev/null
	sed "s|^$pkg/|scripts/|" "$tmp/err" >"$tmp/err.tree"
	if [ $rc != 0 ] || ! cmp -s "$want" "$tmp/err.tree"; then
		echo "FAIL: dps $s from $tmp/empty: exit status $rc (${secs} s), stderr not as $want"
		sed 's/^/  /' "$tmp/err"
		fail=1
	else
		echo "ok: dps $s (${secs} s, $(wc -l <"$tmp/out") lines)"
	fi
	leftover=$(ls -A "$tmp/empty")
	if [ -n "$leftover" ]; then
		echo "FAIL: dps $s left files behind: $leftover"
		fail=1
		find "$tmp/empty" -mindepth 1 -delete
	fi
done

# the installed man page renders as lintian renders it, without a warning
if command -v man >/dev/null 2>&1; then
	checks=$((checks + 1))
	LC_ALL=C.UTF-8 MANROFFSEQ='' MANWIDTH=80 man --warnings -E UTF-8 -l -Tutf8 -Z "$D$mandir/man1/dps.1" \
		>/dev/null 2>"$tmp/man.err"
	if [ -s "$tmp/man.err" ]; then
		echo "FAIL: man $D$mandir/man1/dps.1 warns:"
		sed 's/^/  /' "$tmp/man.err"
		fail=1
	fi
else
	echo "note: no man here, so the installed man page is not rendered"
fi

[ $fail = 0 ] && echo "PASS: the install in ${D:-$pkgdatadir} ($(wc -l <"$tmp/tree") scripts, $checks checks)"
exit $fail
