#!/bin/sh
# man-examples.sh: every example in man/dps.1 (the lines between .EX and .EE)
# runs and exits 0 with nothing on stderr.  A block whose lines start with
# "$ " is a shell session: each such line runs in the source tree with `dps`
# being the built program.  Any other block is dps source, run through
# `dps --plot=text` on standard input.  troff escapes are undone first
# (\e is a backslash, \- a minus, \& nothing).
set -u
dps=${DPS:-$(pwd)/src/dps}
srcdir=${DPS_SRCDIR:-.}
man=$srcdir/man/dps.1
tmp=$(mktemp -d "${TMPDIR:-/tmp}/dps-man.XXXXXX") || exit 99
trap 'rm -rf "$tmp"' EXIT INT TERM
# split the examples into tmp/ex-N, one file per block, with its line number
awk -v dir="$tmp" '
	/^\.EE/ { inex = 0; close(f); next }
	inex { gsub(/\\e/, "\001"); gsub(/\\-/, "-"); gsub(/\\&/, ""); gsub(/\001/, "\\"); print > f; next }
	/^\.EX/ { inex = 1; n++; f = sprintf("%s/ex-%03d", dir, n); printf "# man/dps.1:%d\n", NR > f }
' "$man"
n=0
fail=0
mkdir "$tmp/bin" "$tmp/run"
printf '#!/bin/sh\nexec "%s" "$@"\n' "$dps" >"$tmp/bin/dps"
chmod +x "$tmp/bin/dps"
for ex in "$tmp"/ex-*; do
	n=$((n + 1))
	where=$(head -n 1 "$ex")
	if sed -n 2p "$ex" | grep -q '^\$ '; then
		sed -n 's/^\$ //p' "$ex" >"$tmp/cmds"
		(cd "$srcdir" && PATH="$tmp/bin:$PATH" LC_ALL=C.UTF-8 COLUMNS=80 LINES=24 NO_COLOR=1 \
			sh -e "$tmp/cmds" >"$tmp/out" 2>"$tmp/err" </dev/null)
	else
		(cd "$tmp/run" && LC_ALL=C.UTF-8 COLUMNS=80 LINES=24 NO_COLOR=1 \
			"$dps" --plot=text <"$ex" >"$tmp/out" 2>"$tmp/err")
	fi
	rc=$?
	if [ $rc != 0 ] || [ -s "$tmp/err" ]; then
		echo "FAIL: example at ${where#\# }: exit status $rc"
		sed 1d "$ex"
		cat "$tmp/err"
		fail=1
	fi
done
[ $n -gt 0 ] || { echo "FAIL: no examples (.EX ... .EE) in $man"; exit 1; }
[ $fail = 0 ] && echo "PASS: all $n examples of man/dps.1 run"
exit $fail
