#!/bin/sh
# fuzz/run.sh SECONDS: runs the built harness (./fuzz/fuzz-script, from the
# build directory) for that long on the corpus fuzz/corpus, first seeded with
# the scripts of scripts/ (and its subdirectories), tests/lang/ and the cases
# of tests/errors/cases.
# Exit status: libFuzzer's (0 when nothing crashed); findings go to fuzz/.
set -eu
seconds=${1:-60}
srcdir=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p fuzz/corpus
if [ -z "$(ls fuzz/corpus)" ]; then
	for f in "$srcdir"/scripts/*.dps "$srcdir"/scripts/*/*.dps "$srcdir"/tests/lang/*.dps "$srcdir"/fuzz/seeds/*; do
		[ -f "$f" ] && cp "$f" "fuzz/corpus/$(basename "$f")"
	done
	# each table case's script (the generated ones are too big to be good seeds)
	awk -v dir=fuzz/corpus '
		/^=== / { name = $2; out = dir "/case-" name; script = 1; skip = 0; next }
		/^--- / { script = 0; if (!skip) close(out); next }
		script && /^!/ { skip = 1; next }
		script && !skip { print > out }
	' "$srcdir/tests/errors/cases" || true
fi
exec ./fuzz/fuzz-script -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
	-max_len=8192 -dict="$srcdir/fuzz/dps.dict" -artifact_prefix=fuzz/ \
	-print_final_stats=1 fuzz/corpus "$srcdir/fuzz/seeds"
