#!/bin/sh
# make figures: every plot of scripts/paper/ as a PNG and an SVG, each a
# real image with content (tests/paper/image_check.py, the standard library
# of Python: chunks, CRCs, size, not blank); Figs. 9, 11 and 12 in the
# paper's colours (NNM1 red, NNM2 blue, the linear modes green: those
# pixels present, the PNG decoded).  Skipped (77) without gnuplot's cairo
# terminals or python3.
set -u
srcdir=${DPS_SRCDIR:-$(dirname "$0")/../..}
command -v gnuplot >/dev/null 2>&1 || { echo "SKIP: no gnuplot (Debian: gnuplot-nox)"; exit 77; }
command -v python3 >/dev/null 2>&1 || { echo "SKIP: no python3 to check the images"; exit 77; }
gnuplot -e 'set terminal pngcairo' </dev/null >/dev/null 2>&1 || { echo "SKIP: gnuplot has no pngcairo"; exit 77; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/dps-figures.XXXXXX") || exit 99
trap 'rm -rf "$tmp"' EXIT INT TERM
make -s figures FIGURES_DIR="$tmp" >"$tmp.log" 2>&1 || { cat "$tmp.log"; rm -f "$tmp.log"; echo "FAIL: make figures"; exit 1; }
rm -f "$tmp.log"
fail=0
n=0
for s in "$srcdir"/scripts/paper/*.dps; do
	name=$(basename "$s" .dps)
	plots=$(grep -c '^ *plot ' "$s")
	[ "$plots" -gt 0 ] || continue
	[ -s "$tmp/$name-1.png" ] && [ -s "$tmp/$name-1.svg" ] || { echo "FAIL: no $name-1.png and .svg"; fail=1; }
done
red=ff0000 blue=0000ff green=00c000
for f in "$tmp"/*.png "$tmp"/*.svg; do
	want=
	case $(basename "$f") in
	fig08-09-lp-3.*|fig10-12-hb-3.*) want="$red $blue $green" ;;   # Figs. 9 and 11
	fig10-12-hb-4.*) want="$red $blue" ;;                          # Fig. 12
	esac
	# shellcheck disable=SC2086
	python3 "$srcdir/tests/paper/image_check.py" "$f" $want || fail=1
	n=$((n + 1))
done
[ "$n" -ge 40 ] || { echo "FAIL: only $n images"; fail=1; }
exit $fail
