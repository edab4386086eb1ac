#!/bin/sh
# viewer_tmux.sh: the viewer in a real terminal (tmux): open a plot, zoom,
# pan, resize, save, q back with the terminal restored (no interrupt);
# Ctrl-C leaves cleanly too, with the program's interrupt raised; Ctrl-Z
# is ignored where SIGTSTP is (tests/tui/viewer-stop.sh stops and
# continues it); an animation pauses and steps; TERM=dumb is refused.
# Skips (77) without tmux.  Polls the screen instead of sleeping.
command -v tmux >/dev/null 2>&1 || { echo "tmux not installed"; exit 77; }
# make check runs tests from the top build directory (not srcdir)
demo=$PWD/tests/unit/viewer_demo
test -x "$demo" || { echo "no $demo"; exit 1; }
work=$(mktemp -d /tmp/dps-viewer-XXXXXX) || exit 1
# one tmux server per session: a new one on a just-killed socket races
n=0
T=
cleanup() { [ -n "$T" ] && $T kill-server 2>/dev/null; rm -rf "$work"; }
trap cleanup EXIT

screen() { $T capture-pane -p -t S; }
# wait_for TEXT: up to 10 s for TEXT on the screen.
wait_for() {
	i=0
	while [ $i -lt 100 ]; do
		screen | grep -qF -- "$1" && return 0
		sleep 0.1
		i=$((i + 1))
	done
	echo "FAIL: timed out waiting for: $1"
	screen
	exit 1
}
# session TERM ARGS: a fresh server running the demo in an 80x24 pane.
session() {
	[ -n "$T" ] && $T kill-server 2>/dev/null
	n=$((n + 1))
	T="tmux -L dpsplot-$$-$n -f /dev/null"
	$T new-session -d -s S -x 80 -y 24 -c "$work" \
		"env TERM=$1 LANG=C.UTF-8 LC_ALL= NO_COLOR= $demo $2" || exit 1
}
start() { session tmux-256color "$1"; }
keys() { $T send-keys -t S "$@" || { echo "FAIL: send-keys $*"; exit 1; }; }

# A plot: zoom, pan, resize, autoscale, save, back.  The data end at 0 and
# 30; autoscale keeps them one cell clear of the frame (0.44 at 80 columns).
start plot
wait_for "time histories"
wait_for "x -0.4412..30.44"
keys +
wait_for "x 2.647..27.35"
keys Right
wait_for "x 5.118..29.82"
$T resize-window -t S -x 60 -y 15
wait_for "x 5.118..29.82"
width=$(screen | LC_ALL=C.UTF-8 wc -L)
[ "$width" -le 60 ] || { echo "FAIL: $width columns after resizing to 60"; screen; exit 1; }
screen | grep -q '┘' || { echo "FAIL: no plot box after resize"; screen; exit 1; }
keys a
wait_for "x -0.625..30.62"   # the data, a cell clear of the frame at 60 columns
keys s
wait_for "saved dps-plot-1.tsv"
[ -s "$work/dps-plot-1.tsv" ] || { echo "FAIL: dps-plot-1.tsv not written"; exit 1; }
head -1 "$work/dps-plot-1.tsv" | grep -q '^series	x	y$' || { echo "FAIL: TSV header"; exit 1; }
keys c
wait_for "nearest "
screen | grep -q '╋' || { echo "FAIL: no crosshair on the plot"; screen; exit 1; }
keys Left Left
wait_for "nearest "
# with the crosshair the terminal reports mouse presses (SGR), and a click
# puts it there: beside the plot area's left edge, at the edge (x < 1 of
# the data's 0..30 at 60 columns); without it, no reports
[ "$($T display-message -p -t S '#{mouse_any_flag}#{mouse_sgr_flag}')" = 11 ] ||
	{ echo "FAIL: no SGR mouse reports asked with the crosshair"; exit 1; }
$T send-keys -t S -l "$(printf '\033[<0;1;6M\033[<0;1;6m')"
i=0
until screen | grep -qE '^\+ x -?0\.[0-9]+ '; do
	i=$((i + 1))
	[ $i -gt 100 ] && { echo "FAIL: a click did not move the crosshair to the left edge"; screen; exit 1; }
	sleep 0.1
done
keys c
wait_for "h help  q back"
[ "$($T display-message -p -t S '#{mouse_any_flag}#{mouse_sgr_flag}')" = 00 ] ||
	{ echo "FAIL: mouse reports still asked without the crosshair"; exit 1; }
keys h
wait_for "+ - zoom"
# leaving with the crosshair shown gives the mouse back too
keys c
wait_for "nearest "
keys q
wait_for "viewer: ok"
wait_for "tty: sane"
[ "$($T display-message -p -t S '#{mouse_any_flag}#{mouse_sgr_flag}')" = 00 ] ||
	{ echo "FAIL: mouse reports still asked after q with the crosshair"; exit 1; }
screen | grep -qF "interrupt raised" && { echo "FAIL: q raised the interrupt"; screen; exit 1; }

# Ctrl-C inside the viewer ends it, raises the program's SIGINT (its
# handler sets the flag) and restores the terminal.
start plot
wait_for "time histories"
keys C-c
wait_for "viewer: ok, interrupt raised"
wait_for "tty: sane"

# The animation plays, pauses, steps.
start anim
wait_for "pendulum"
wait_for "fps"
keys Space
wait_for "paused"
frame=$(screen | sed -n 's/.*frame \([0-9]*\)\/400.*/\1/p' | head -1)
keys .
wait_for "frame $((frame + 1))/400"
keys '>'
wait_for "15 fps"
keys Escape
wait_for "viewer: ok"
wait_for "tty: sane"

# Ctrl-Z where SIGTSTP is ignored (no job control): the viewer goes on.
[ -n "$T" ] && $T kill-server 2>/dev/null
n=$((n + 1))
T="tmux -L dpsplot-$$-$n -f /dev/null"
$T new-session -d -s S -x 80 -y 24 -c "$work" \
	"env TERM=tmux-256color LANG=C.UTF-8 LC_ALL= NO_COLOR= sh -c 'trap \"\" TSTP; exec \"\$0\" plot' $demo" || exit 1
wait_for "x -0.4412..30.44"
keys C-z
keys +
wait_for "x 2.647..27.35"
keys q
wait_for "viewer: ok"

# A heatmap shows its colour bar labels.
start heatmap
wait_for "E(φ0, ψ0)"
keys q
wait_for "viewer: ok"

# The terminal goes away under the viewer (SIGHUP ignored by the demo):
# getch() fails from then on, and the viewer must end, not spin.
for what in plot anim; do
	start $what
	wait_for "h help"
	pid=$($T display-message -p -t S '#{pane_pid}')
	$T kill-server
	i=0
	while kill -0 "$pid" 2>/dev/null && [ $i -lt 50 ]; do sleep 0.1; i=$((i + 1)); done
	if kill -0 "$pid" 2>/dev/null; then
		echo "FAIL: viewer ($what) still running 5 s after its terminal closed"
		ps -o pid,stat,pcpu,args -p "$pid"
		kill "$pid"
		exit 1
	fi
done

# No terminal at all (no controlling tty, stdin not a tty): refused.
if command -v setsid >/dev/null 2>&1; then
	out=$(TERM=xterm setsid "$demo" plot </dev/null 2>&1)
	case $out in
	*"viewer: noterm"*) ;;
	*) echo "FAIL: without a terminal: $out"; exit 1 ;;
	esac
fi

# No cursor addressing: refused, so the caller can print text.
session dumb plot
wait_for "viewer: noterm"
echo "viewer tests passed"
