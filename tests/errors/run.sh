#!/bin/sh
# tests/errors/run.sh [CASES]: the bad-input table's driver.  CASES (default:
# cases beside this script) holds one case per block:
#   === NAME
#   script lines, written to bad.dps in a fresh directory; or directives:
#     !sh CMD      the script is CMD's output (NUL bytes, huge lines ...)
#     !setup CMD   run CMD in the directory first (files, modes)
#     !run ARGS    run dps ARGS (shell words) instead of dps bad.dps
#   --- STATUS     the exit status dps must give
#   the exact stderr expected, up to the next ===, a line "+++" or the end
#   +++            then, if present, the exact stdout expected
# Each case runs as  $DPS_WRAPPER $DPS --plot=none ...  <  /dev/null,
# killed after DPS_CASE_TIMEOUT seconds (default 300): a case that hangs
# fails instead of stopping the table.
# An expected text may name the installed scripts' directory, the script
# search path's last place, as @pkgdatadir@ (make check exports the real one
# as DPS_PKGDATADIR); DPS_PATH is unset so that only that place is searched.
# Prints ok/FAIL per case; exit 0 when all pass (Automake's protocol).
set -u
cases=${1:-$(dirname "$0")/cases}
dps=${DPS:-$(pwd)/src/dps}
pkgdatadir=${DPS_PKGDATADIR:-/usr/local/share/dps}
unset DPS_PATH
limit=
command -v timeout >/dev/null 2>&1 && limit="timeout -s KILL ${DPS_CASE_TIMEOUT:-300}"
work=$(mktemp -d "${TMPDIR:-/tmp}/dps-errors.XXXXXX") || exit 99
trap 'chmod -R u+w "$work"; rm -rf "$work"' EXIT INT TERM
# split the table: one directory per case, with files script, directives,
# status, err and (when given) out
awk -v dir="$work" -v pkgdatadir="$pkgdatadir" '
	function file(name) { return dir "/" n "/" name }
	/^=== / { n++; system("mkdir -p " dir "/" n); print $2 > file("name"); part = "script"; next }
	/^--- / { part = "err"; print $2 > file("status"); printf "" > file("err"); next }
	/^\+\+\+$/ && part == "err" { part = "out"; printf "" > file("out"); next }
	part == "script" && /^!/ { print > file("directives"); next }
	part == "err" || part == "out" { gsub(/@pkgdatadir@/, pkgdatadir) }
	part != "" { print > file(part) }
' "$cases" || exit 99
fail=0 total=0
for d in "$work"/*/; do
	name=$(cat "$d/name")
	total=$((total + 1))
	run=bad.dps
	(
		cd "$d" || exit 99
		mkdir run && cd run || exit 99
		[ -f ../script ] && cp ../script bad.dps
		if [ -f ../directives ]; then
			while IFS= read -r line; do
				case $line in
				"!sh "*) sh -c "${line#!sh }" > bad.dps || exit 99 ;;
				"!setup "*) sh -c "${line#!setup }" || exit 99 ;;
				"!run "*) printf '%s\n' "${line#!run }" > ../args ;;
				esac
			done < ../directives
		fi
		[ -f ../args ] && run=$(cat ../args)
		eval "set -- $run"
		LC_ALL=C.UTF-8 NO_COLOR=1 $limit ${DPS_WRAPPER:-} "$dps" --plot=none "$@" > ../got-out 2> ../got-err < /dev/null
		echo $? > ../got-status
	) || { echo "FAIL: $name: could not set up"; fail=$((fail + 1)); continue; }
	bad=
	[ "$(cat "$d/got-status")" = "$(cat "$d/status")" ] ||
		bad="exit status $(cat "$d/got-status"), expected $(cat "$d/status")"
	cmp -s "$d/err" "$d/got-err" || bad="${bad:+$bad; }stderr differs"
	[ -f "$d/out" ] && ! cmp -s "$d/out" "$d/got-out" && bad="${bad:+$bad; }stdout differs"
	if [ -n "$bad" ]; then
		echo "FAIL: $name: $bad"
		diff -u "$d/err" "$d/got-err" | sed 's/^/    /'
		[ -f "$d/out" ] && diff -u "$d/out" "$d/got-out" | sed 's/^/    /'
		fail=$((fail + 1))
	else
		echo "ok: $name"
	fi
done
echo "$((total - fail)) of $total cases pass"
[ "$fail" = 0 ]
