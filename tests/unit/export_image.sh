#!/bin/sh
# export_image.sh: plot ..., export="NAME.png" (.svg, .pdf, any case) draws
# the figure through gnuplot into that file: a 1600 x 1000 PNG, an SVG
# holding the title and both series' colours, a PDF; texts with backquotes
# run nothing; without gnuplot on PATH it is an error naming the Debian
# package and the old file stays as it was, as it does when gnuplot fails.
# Skips (77) without gnuplot.
command -v gnuplot >/dev/null 2>&1 || { echo "SKIP: gnuplot is not installed"; exit 77; }
dps=${DPS:-$(pwd)/src/dps}
work=$(mktemp -d "${TMPDIR:-/tmp}/dps-image.XXXXXX") || exit 99
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 99
fail() { echo "FAIL: $*"; exit 1; }
fig='plot series([0, 1, 2], [0, 1, 4], label="up"), series([0, 1, 2], [4, 1, 0], label="down"), title="Fig. `touch pwned`"'

"$dps" --plot=none -e "$fig, export=\"f.png\"" || fail "png: exit status $?"
# the signature, then IHDR's width and height (big-endian at bytes 16-23)
[ "$(head -c 8 f.png | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || fail "f.png is not a PNG"
[ "$(od -An -tu1 -j16 -N8 f.png | tr -s ' ' | sed 's/^ //')" = "0 0 6 64 0 0 3 232" ] ||
	fail "f.png is not 1600 x 1000: $(od -An -tu1 -j16 -N8 f.png)"
[ "$(wc -c < f.png)" -gt 10000 ] || fail "f.png is nearly empty ($(wc -c < f.png) bytes)"
echo "ok: a 1600 x 1000 PNG of $(wc -c < f.png) bytes"

"$dps" --plot=none -e "$fig, export=\"f.SVG\"" || fail "svg: exit status $?"
grep -q '<svg' f.SVG || fail "f.SVG is not an SVG"
grep -q 'Fig. `touch pwned`' f.SVG || fail "the title is not in the SVG as written"
# the two series in two colours (export.c's palette for series 1 and 2)
[ "$(grep -o "stroke=.rgb([0-9, ]*)" f.SVG | tr -d "\"' " | sort -u | wc -l)" -ge 2 ] ||
	fail "the SVG does not draw two coloured series"
echo "ok: an SVG with the title and two coloured series"

"$dps" --plot=none -e "$fig, export=\"f.pdf\"" || fail "pdf: exit status $?"
[ "$(head -c 5 f.pdf)" = "%PDF-" ] || fail "f.pdf is not a PDF"
echo "ok: a PDF"
[ -e pwned ] && fail "a backquote in the title ran a command"

# no gnuplot: an error naming the package, the old file untouched
cp f.png old.png
mkdir empty
PATH=$work/empty "$dps" --plot=none -e "$fig, export=\"f.png\"" 2> err && fail "no gnuplot: exit status 0"
grep -q "cannot write 'f.png': gnuplot cannot be run .*gnuplot-nox" err || fail "no gnuplot: $(cat err)"
cmp -s f.png old.png || fail "no gnuplot: the old f.png changed"
# a gnuplot that fails: its complaint, the old file untouched, no temporary left
printf '#!/bin/sh\ncat >/dev/null; echo "bad terminal" >&2; exit 1\n' > empty/gnuplot
chmod +x empty/gnuplot
PATH=$work/empty:/usr/bin:/bin "$dps" --plot=none -e "$fig, export=\"f.png\"" 2> err && fail "failing gnuplot: exit status 0"
grep -q "cannot write 'f.png': gnuplot failed: bad terminal" err || fail "failing gnuplot: $(cat err)"
cmp -s f.png old.png || fail "failing gnuplot: the old f.png changed"
ls -A | grep -q '^\.dps-' && fail "a temporary was left behind: $(ls -A)"
echo "ok: without gnuplot, or with one that fails, an error and the old file kept"

# a gnuplot that writes something else with exit 0: an error, the old file kept
printf '#!/bin/sh\ncat >/dev/null; echo "not a png at all"; exit 0\n' > empty/gnuplot
PATH=$work/empty:/usr/bin:/bin "$dps" --plot=none -e "$fig, export=\"f.png\"" 2> err && fail "garbage gnuplot: exit status 0"
grep -q "cannot write 'f.png': gnuplot wrote no png image" err || fail "garbage gnuplot: $(cat err)"
cmp -s f.png old.png || fail "garbage gnuplot: the old f.png changed"
# a PNG's signature and header alone (cut before its IEND chunk): refused too
printf '#!/bin/sh\ncat >/dev/null; printf "\\211PNG\\r\\n\\032\\n\\000\\000\\000\\rIHDR"; exit 0\n' > empty/gnuplot
PATH=$work/empty:/usr/bin:/bin "$dps" --plot=none -e "$fig, export=\"f.png\"" 2> err && fail "cut PNG: exit status 0"
grep -q "cannot write 'f.png': gnuplot wrote no png image" err || fail "cut PNG: $(cat err)"
cmp -s f.png old.png || fail "cut PNG: the old f.png changed"
echo "ok: a gnuplot that writes no PNG, or a PNG cut short, replaces nothing"

# sigterm_export WHAT SCRIPT: dps draws SCRIPT's plot into f.png with the
# gnuplot of empty/, gets SIGTERM after 1 s and must be gone within 10 s,
# with an error saying interrupted and the old f.png kept; $i: the tenths
# of a second it took
sigterm_export() {
	PATH=$work/empty:/usr/bin:/bin "$dps" --plot=none -e "$2, export=\"f.png\"" 2> err &
	pid=$!
	sleep 1
	kill -TERM $pid
	i=0
	while kill -0 $pid 2>/dev/null; do
		i=$((i + 1))
		[ $i -le 100 ] || { kill -9 $pid; fail "$1: dps still there 10 s after SIGTERM"; }
		sleep 0.1
	done
	wait $pid && fail "$1: exit status 0"
	grep -q "interrupted" err || fail "$1: $(cat err)"
	cmp -s f.png old.png || fail "$1: the old f.png changed"
}

# a gnuplot that never ends (and ignores SIGTERM): SIGTERM to dps ends it
# within the 2 s grace, with an error, the old file kept, nothing left
printf '#!/bin/sh\ntrap "" TERM\ncat >/dev/null\nwhile :; do sleep 1; done\n' > empty/gnuplot
sigterm_export "hung gnuplot" "$fig"
ls -A | grep -q '^\.dps-' && fail "a temporary was left behind: $(ls -A)"
echo "ok: SIGTERM ends a gnuplot that never ends ($i tenths of a second)"

# one that never reads a script longer than the pipe holds (100001 points):
# dps blocked in write(2), a signal cut it short and the write went on
printf '#!/bin/sh\nexec sleep 1000\n' > empty/gnuplot
sigterm_export "unread script" "x = 0:0.001:100; plot series(x, x)"
echo "ok: SIGTERM ends an export whose gnuplot reads nothing ($i tenths of a second)"
exit 0
