#!/bin/sh
# tests/errors/save-atomic.sh: save writes a temp file and renames it, so a
# write that fails leaves the old file whole and no temp file behind.  The
# failure is a file size limit (ulimit -f, SIGXFSZ ignored: EFBIG), which
# holds even for root, unlike a read-only directory.
set -u
dps=${DPS:-$(pwd)/src/dps}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/dps-save.XXXXXX") || exit 99
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 99
fail=0
printf 'old\t1\n' > t.tsv
big='t = simulate(phi0=0.1, psi0=0.1, tend=100, dt=0.01)'
(trap '' XFSZ; ulimit -f 4; exec ${DPS_WRAPPER:-} "$dps" -e "$big" -e 'save t "t.tsv"') 2> err
rc=$?
want="<eval>:1:8: error: cannot save 't.tsv': File too large"
if [ "$rc" != 1 ] || [ "$(head -n 1 err)" != "$want" ]; then
	echo "FAIL: a save past the size limit: status $rc, stderr:"; cat err; fail=1
fi
if [ "$(cat t.tsv)" != "$(printf 'old\t1')" ]; then
	echo "FAIL: the old t.tsv was changed by the failed save"; fail=1
fi
if [ "$(ls -A)" != "$(printf 'err\nt.tsv')" ]; then
	echo "FAIL: the failed save left a temp file:" $(ls -A); fail=1
fi
# and without the limit the same save replaces it
${DPS_WRAPPER:-} "$dps" -e "$big" -e 'save t "t.tsv"' -e 'u = load("t.tsv")' -e 'assert len(u) == 10001'
[ $? = 0 ] && [ "$(head -n 1 t.tsv)" = "$(printf 't\tphi\tpsi\tdphi\tdpsi\tE')" ] ||
	{ echo "FAIL: save did not replace t.tsv"; fail=1; }
[ $fail = 0 ] && echo "ok: a failed save leaves the old file whole; a good one replaces it"
exit $fail
