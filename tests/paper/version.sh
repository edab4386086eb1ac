#!/bin/sh
# version.sh: `dps --version` prints "dps VERSION" with the VERSION of
# AC_INIT in configure.ac (the one source of the version), and `-V` agrees;
# the man page's header and debian/changelog's newest entry say the same.
set -u
dps=${DPS:-$(pwd)/src/dps}
srcdir=${DPS_SRCDIR:-.}
want=$(sed -n 's/^AC_INIT(\[dps\], *\[\([^]]*\)\].*/\1/p' "$srcdir/configure.ac")
[ -n "$want" ] || { echo "FAIL: no AC_INIT([dps], [VERSION]) in configure.ac"; exit 1; }
fail=0
for opt in --version -V; do
	got=$("$dps" $opt) || { echo "FAIL: dps $opt: exit status $?"; fail=1; continue; }
	if [ "$got" != "dps $want" ]; then
		echo "FAIL: dps $opt printed '$got', configure.ac says 'dps $want'"
		fail=1
	fi
done
# the man page's header names the same version
if ! grep -q "^\.TH DPS 1 .*\"dps $want\"" "$srcdir/man/dps.1"; then
	echo "FAIL: man/dps.1's .TH line does not say \"dps $want\""
	fail=1
fi
# the Debian package's version (a native package: no Debian revision)
deb=$(sed -n '1s/^dps (\([^)]*\)) .*/\1/p' "$srcdir/debian/changelog")
if [ "$deb" != "$want" ]; then
	echo "FAIL: debian/changelog's newest entry is version '$deb', configure.ac says '$want':"
	echo "  add an entry first, e.g. dch -v $want 'Release $want.' (devscripts), or by hand"
	fail=1
fi
[ $fail = 0 ] && echo "PASS: dps --version = dps $want"
exit $fail
