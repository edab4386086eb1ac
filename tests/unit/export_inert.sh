#!/bin/sh
# export_inert.sh: what dps writes into a gnuplot script stays text.  The
# title, axis labels, series labels (one from a TSV header read with load)
# and the export file's name carry backquotes, system(...), @macros,
# quotes, backslashes, a newline and an escape sequence; gnuplot runs the
# exported script: no command runs (no pwned-* file appears) and every
# text comes out as it went in, the escape sequence spelled out, never
# sent raw.  (The data stay low, clear of the key, which gnuplot's dumb
# terminal draws over data.)  Skips (77) without gnuplot.
command -v gnuplot >/dev/null 2>&1 || { echo "SKIP: gnuplot is not installed"; exit 77; }
dps=${DPS:-$(pwd)/src/dps}
work=$(mktemp -d "${TMPDIR:-/tmp}/dps-inert.XXXXXX") || exit 99
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 99
fail() { echo "FAIL: $*"; exit 1; }

printf 'x\ty\tk`touch pwned-header`\n1\t1\t1\n2\t1.5\t1\n' > h.tsv
cat > inert.dps <<'DPS'
t = load("h.tsv")
by = columns(t)[3]
esc = format("%c", 27)
plot series(t, "x", "y", by=by), series([1, 2], [2, 2.5], label="it's \"q\" back\\slash `touch pwned-label`"),
	title="T`touch pwned-title` @GPVAL_TERM system(\"touch pwned-sys\") first\nsecond",
	xlabel="x" + esc + "[31mred", ylabel="y '' `touch pwned-ylabel` @GPVAL_TERM",
	yrange=[0, 10], export="fig `touch pwned-name` 'q\".gp"
DPS
LC_ALL=C.UTF-8 "$dps" --plot=none inert.dps || fail "dps could not export"
gp="fig \`touch pwned-name\` 'q\".gp"
[ -f "$gp" ] || fail "no file named $gp"
# the y label is drawn rotated: gnuplot's show says what it holds
gnuplot -e "set terminal dumb size 200,40; set output 'out.txt'" "$gp" -e 'show ylabel' 2> gnuplot.err ||
	fail "gnuplot failed: $(cat gnuplot.err)"
ls pwned-* >/dev/null 2>&1 && fail "gnuplot ran commands from the labels: $(ls pwned-*)"
grep -v -e '^$' -e '^	ylabel is ' gnuplot.err && fail "gnuplot complained"
grep -qF "ylabel is \"y '' \`touch pwned-ylabel\` @GPVAL_TERM\"" gnuplot.err ||
	fail "the y label is not the text: $(cat gnuplot.err)"
for text in 'T`touch pwned-title` @GPVAL_TERM system("touch pwned-sys") first' 'second' \
	'x\x1b[31mred' "it's \"q\" back\\slash \`touch pwned-label\`" 'k`touch pwned-header` 1'; do
	grep -qF -- "$text" out.txt || fail "gnuplot did not show the text: $text"
done
grep -q "$(printf '\033')" out.txt && fail "an escape character reached gnuplot's output"
echo "gnuplot ran the script: no command ran, every text came through"
