#!/bin/sh
# bench/stream_memory.sh: the memory and time of a long Poincare section
# in batch --tsv, streamed (a statement of its own: each orbit written once
# it and those before it are whole) and kept (the same statement in a
# block: the table gathered, then printed), with peak RSS from
# /usr/bin/time.  The target (issue 19): streamed, a peak that does not
# grow with the section's length; kept, one copy of the table (64 bytes a
# point) besides the program.  900 orbits x 1000 crossings (rtol 1e-8, to
# keep the run short; the memory is that of the points, not of the
# accuracy); STREAM_ORBITS sets the orbits (a multiple of 10 up to 1000).
set -u
dps=${DPS:-$(pwd)/src/dps}
orbits=${STREAM_ORBITS:-900}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/dps-streambench.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
if [ ! -x /usr/bin/time ]; then
	echo "stream_memory: skipped (no /usr/bin/time for the peak RSS)"
	exit 0
fi
sec="rtol = 1e-8; poincare E=-1.8 psi0=(0.001:0.001:1)[1:$orbits] crossings=1000"
# run NAME SCRIPT: its peak RSS (KB) and wall time (s), and the points
run() {
	/usr/bin/time -f '%M %e' -o "$tmp/$1.time" "$dps" --plot=none --tsv -e "$2" > "$tmp/$1.out" 2> /dev/null
	read -r rss wall < "$tmp/$1.time"
	points=$(($(wc -l < "$tmp/$1.out") - 1))
	printf 'stream_memory: %-8s %8d points  peak RSS %7d KB  %7.2f s\n' "$1" "$points" "$rss" "$wall"
}
echo "stream_memory: load $(cut -d ' ' -f 1-3 /proc/loadavg 2>/dev/null)"
run short "rtol = 1e-8; poincare E=-1.8 psi0=(0.001:0.001:1)[1:$((orbits / 10))] crossings=1000"
short_rss=$rss
run streamed "$sec"
s_rss=$rss
s_wall=$wall
run kept "if 1 { $sec }"
cmp -s "$tmp/streamed.out" "$tmp/kept.out" || echo "stream_memory: FAIL: streamed and kept output differ"
awk -v sr="$short_rss" -v s="$s_rss" -v sw="$s_wall" -v k="$rss" -v kw="$wall" -v p="$points" 'BEGIN {
	printf "stream_memory: streamed peak, 10x the points: %.2fx; kept/streamed peak RSS %.1fx, wall %.2fx; ", s / sr, k / s, kw / sw
	printf "the table is %.0f KB\n", p * 64 / 1024
}'
