#!/bin/sh
# tests/errors/locale.sh: a script means the same in every locale.  Under
# ISO-8859-1 (de_DE.ISO-8859-1, built here with localedef into a private
# LOCPATH) the byte 0xE4 is a letter for <ctype.h>, yet in a script it is
# the same "invalid UTF-8" error as under C.UTF-8, μ and λ are still mu
# and lambda, and a UTF-8 byte order mark is skipped.  Skips (77) when the
# locale cannot be built.
set -u
dps=${DPS:-$(pwd)/src/dps}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/dps-locale.XXXXXX") || exit 99
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 99
mkdir loc
if ! localedef -i de_DE -f ISO-8859-1 loc/de_DE.ISO-8859-1 > /dev/null 2>&1 ||
   [ "$(LOCPATH=$tmp/loc LC_ALL=de_DE.ISO-8859-1 locale charmap 2>/dev/null)" != ISO-8859-1 ]; then
	echo "SKIP: cannot build de_DE.ISO-8859-1 (localedef, /usr/share/i18n)"
	exit 77
fi
fail=0
printf 'x\344 = 1\nprint x\344\n' > latin.dps
printf '\357\273\277mu = 2\nprint \316\274 * \316\273\n' > bom.dps
for loc in C.UTF-8 de_DE.ISO-8859-1 C; do
	LOCPATH=$tmp/loc LC_ALL=$loc "$dps" latin.dps > out 2> err
	rc=$?
	if [ $rc != 1 ] || [ "$(head -n 1 err)" != "latin.dps:1:2: error: invalid UTF-8 byte 0xe4 in source" ]; then
		echo "FAIL: under $loc the byte 0xE4 in a name: status $rc, stderr: $(head -n 1 err)"
		fail=1
	fi
	LOCPATH=$tmp/loc LC_ALL=$loc "$dps" bom.dps > out 2> err
	if [ $? != 0 ] || [ "$(cat out)" != 2 ]; then
		echo "FAIL: under $loc a BOM and mu * lambda: $(cat out) $(cat err)"
		fail=1
	fi
done
[ $fail = 0 ] && echo "ok: C.UTF-8, ISO-8859-1 and C read the scripts alike"
exit $fail
