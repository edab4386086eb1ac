#!/bin/sh
# tests/errors/environment.sh: DPS_INTEGRATOR and DPS_THREADS, read by main
# and passed down (the core reads no environment).  cvode reaches the core:
# its last digits differ from DOP853's, while the two agree to 1e-9 (both
# integrate Eqs. (6)-(7) at rtol = atol = 1e-13); dop853 and unset are the
# same.  A value that cannot be used is said once on stderr, the default is
# taken, and the results are those of the default.
set -u
dps=${DPS:-$(pwd)/src/dps}
fail=0
sim='simulate phi0=1 psi0=1.2 tend=50 dt=50'
run() { env "$@" "$dps" --tsv -e "$sim" 2> "$tmp_err"; }
tmp_err=$(mktemp "${TMPDIR:-/tmp}/dps-env.XXXXXX") || exit 99
trap 'rm -f "$tmp_err"' EXIT
bad() { echo "FAIL: $*"; fail=1; }

default=$(run DPS_INTEGRATOR=) || bad "default run"
dop=$(run DPS_INTEGRATOR=dop853) || bad "dop853 run"
cvode=$(run DPS_INTEGRATOR=cvode) || bad "cvode run"
[ "$dop" = "$default" ] || bad "dop853 differs from the default"
[ "$cvode" != "$dop" ] || bad "DPS_INTEGRATOR=cvode gave DOP853's digits: it did not reach the core"
# the final state (phi, psi, dphi, dpsi, E at t = 50) of both agrees to 1e-9
echo "$dop
$cvode" | awk -F'\t' 'NR == 3 { for (i = 2; i <= 6; i++) a[i] = $i }
	NR == 6 { for (i = 2; i <= 6; i++) { d = $i - a[i]; if (d < 0) d = -d; if (d > 1e-9) exit 1 } }' ||
	bad "cvode and dop853 disagree beyond 1e-9: $dop / $cvode"

garbage=$(run DPS_INTEGRATOR=garbage)
[ "$garbage" = "$dop" ] || bad "DPS_INTEGRATOR=garbage did not take dop853"
[ "$(cat "$tmp_err")" = "dps: warning: DPS_INTEGRATOR must be dop853 or cvode, not 'garbage': using dop853" ] ||
	bad "DPS_INTEGRATOR=garbage: stderr '$(cat "$tmp_err")'"

pc='poincare E=-1 psi0=[-0.5, 0.2, 0.6] crossings=5'
one=$(DPS_THREADS=1 "$dps" --tsv -e "$pc" 2> "$tmp_err") && [ ! -s "$tmp_err" ] || bad "DPS_THREADS=1"
for v in garbage 0 65 -3 '2 '; do
	got=$(DPS_THREADS="$v" "$dps" --tsv -e "$pc" 2> "$tmp_err")
	[ "$got" = "$one" ] || bad "DPS_THREADS='$v' changed the results"
	[ "$(cat "$tmp_err")" = "dps: warning: DPS_THREADS must be a whole number from 1 to 64, not '$v': using the processors" ] ||
		bad "DPS_THREADS='$v': stderr '$(cat "$tmp_err")'"
done
# ~/ in a file name is $HOME: save and load there
home=$(mktemp -d "${TMPDIR:-/tmp}/dps-home.XXXXXX") || exit 99
got=$(HOME=$home "$dps" -e 't = table(x=[0.1, 1/3]); save t "~/t.tsv"; print all(load("~/t.tsv").x == t.x)' 2>&1)
[ "$got" = 1 ] && [ -f "$home/t.tsv" ] || bad "save and load of ~/t.tsv with HOME=$home: '$got'"
rm -rf "$home"
# COLUMNS, LINES under the least size width= and height= take: that least
# (tester 6: COLUMNS=3 LINES=2 drew a broken frame), the same as width=10 height=5
small=$(COLUMNS=3 LINES=2 "$dps" --plot=text -e 'plot series([0, 1], [0, 1])' 2>&1)
least=$("$dps" --plot=text -e 'plot series([0, 1], [0, 1]) width=10 height=5' 2>&1)
[ "$small" = "$least" ] || bad "COLUMNS=3 LINES=2 is not the least size: '$small' / '$least'"
[ $fail = 0 ] && echo "ok: DPS_INTEGRATOR and DPS_THREADS reach the core; bad values are said once; ~/ is HOME; COLUMNS, LINES at least 10 x 5"
exit $fail
