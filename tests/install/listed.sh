#!/bin/sh
# listed.sh: make install puts every script of the tree under $(pkgdatadir):
# each .dps file under scripts/ is in scripts/local.mk's list (which make
# check passes as DPS_SCRIPTS_INSTALLED), and each listed file exists.  The
# staged install itself is checked by installed.sh (make installcheck).
set -u
srcdir=${DPS_SRCDIR:-.}
listed=${DPS_SCRIPTS_INSTALLED:-}
[ -n "$listed" ] || { echo "SKIP: DPS_SCRIPTS_INSTALLED is not set (run through make check)"; exit 77; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/dps-listed.XXXXXX") || exit 99
trap 'rm -rf "$tmp"' EXIT INT TERM
(cd "$srcdir" && find scripts -name '*.dps' | LC_ALL=C sort) >"$tmp/tree"
printf '%s\n' $listed | LC_ALL=C sort >"$tmp/listed"
fail=0
for s in $(LC_ALL=C comm -23 "$tmp/tree" "$tmp/listed"); do
	echo "FAIL: $s is in the tree but make install leaves it out: list it in scripts/local.mk"
	fail=1
done
for s in $(LC_ALL=C comm -13 "$tmp/tree" "$tmp/listed"); do
	echo "FAIL: scripts/local.mk lists $s, which is not in the tree"
	fail=1
done
[ $fail = 0 ] && echo "PASS: all $(wc -l <"$tmp/tree") scripts of the tree are installed"
exit $fail
