#!/bin/sh
# explore gives the terminal back (the shell's screen, no mouse reports,
# the tty cooked and echoing) when SIGTERM or SIGHUP ends dps in the
# middle of it, on q, and on Ctrl-Z (fg takes it again); and it draws at 80x24 in colour, in monochrome
# (NO_COLOR) and in ASCII (LANG=C, still in colour).  Needs bash in the pane for the tty's
# modes after dps (skipped without).
. "${DPS_SRCDIR:-$(dirname "$0")/../..}/tests/tui/lib.sh"
command -v bash >/dev/null 2>&1 || { echo "SKIP: no bash in the pane"; exit 77; }
TUI_W=80
TUI_H=24

given_back() {
	flags=$(tm display-message -p -t dps '#{alternate_on} #{mouse_any_flag} #{mouse_sgr_flag}')
	[ "$flags" = "0 0 0" ] || fail "after $1 the terminal is not given back (alternate, mouse, sgr: $flags)"
	type_text 'stty -a | tr " " "\n" | grep -x -e -icanon -e icanon -e -echo -e echo | tr "\n" " "; echo'
	keys Enter
	wait_line 'icanon echo'
}

# explore_in_shell: dps -q in the pane's bash, explore with an orbit coming
explore_in_shell() {
	shell_pane
	type_text "'$dps' -q"
	keys Enter
	wait_line 'dps>'
	type_text 'explore E=-1.5 crossings=20000'
	keys Enter
	wait_for 'h help'
	keys Enter
	wait_for '1 orbit (computing)'
	pid=$(ps -o pid= --ppid "$(tm display-message -p -t dps '#{pane_pid}')" | tr -d ' ')
	[ -n "$pid" ] || fail "no dps process under the shell"
}

for sig in TERM:143 HUP:129; do
	explore_in_shell
	kill -"${sig%:*}" "$pid"
	wait_line 'sh$' 5
	type_text 'echo "[dps exited $?]"'
	keys Enter
	wait_for "[dps exited ${sig#*:}]"
	given_back "SIG${sig%:*}"
done

# q while an orbit is still coming: at once, and the prompt back
explore_in_shell
keys q
wait_line 'dps>' 2
keys C-d
wait_line 'sh$'
given_back q

# Ctrl-Z: the shell's screen back, no mouse reports; fg: explore again, with them
explore_in_shell
keys C-z
wait_for 'Stopped'
wait_line 'sh$'
flags=$(tm display-message -p -t dps '#{alternate_on} #{mouse_any_flag} #{mouse_sgr_flag}')
[ "$flags" = "0 0 0" ] || fail "after Ctrl-Z the terminal is not given back ($flags)"
type_text 'fg'
keys Enter
wait_for '1 orbit'
flags=$(tm display-message -p -t dps '#{alternate_on} #{mouse_any_flag} #{mouse_sgr_flag}')
[ "$flags" = "1 1 1" ] || fail "after fg explore is not back with SGR mouse reports ($flags)"
keys q
wait_line 'dps>'
keys C-d
wait_line 'sh$'
given_back "Ctrl-Z, fg and q"

# a click where terminfo's kmous is SGR's own (xterm: curses reads the report)
start TERM=xterm-256color
type_text 'explore E=-1.5'
keys Enter
wait_for 'h help'
type_text "$(printf '\033[<0;31;12M\033[<0;31;12m')"
wait_for '1 orbit'
keys q
wait_line 'dps>'
flags=$(tm display-message -p -t dps '#{alternate_on} #{mouse_any_flag} #{mouse_sgr_flag}')
[ "$flags" = "0 0 0" ] || fail "after q (TERM=xterm-256color) the terminal is not given back ($flags)"

# the looks: colour by default, none with NO_COLOR, ASCII alone in LANG=C
for look in colour NO_COLOR=1 LANG=C; do
	if [ $look = colour ]; then start; else start "$look"; fi
	type_text 'explore E=-1.5'
	keys Enter
	wait_for 'h help'
	keys Enter n
	wait_for 'NNM1 stable' 20
	tm capture-pane -p -e -t dps >"$tmp/look"
	coloured=$(grep -c "$(printf '\033')\[3[1-7]m" "$tmp/look")
	case $look in
	NO_COLOR=1) [ "$coloured" = 0 ] || fail "colours drawn with NO_COLOR=1" ;;
	*) [ "$coloured" -gt 0 ] || fail "no colours drawn ($look)" ;;
	esac
	if [ $look = LANG=C ]; then
		screen | LC_ALL=C grep -q '[^ -~]' && fail "characters beyond ASCII drawn with LANG=C"
	else
		braille=$(printf '\342\240\|\342\241\|\342\242\|\342\243')
		screen | LC_ALL=C grep -q "$braille" || fail "no braille drawn in UTF-8 ($look)"
	fi
	keys q
	wait_line 'dps>'
done
keys C-d
wait_for '[dps exited 0]'
