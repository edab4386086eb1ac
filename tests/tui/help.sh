#!/bin/sh
# help on an 80x24 terminal: wrapped at words to the width (the words on
# the screen are those of the unwrapped text, in order: none cut, none
# lost), paged when longer than the screen (the built-in pager without
# $PAGER: space a page, q back to the prompt; $PAGER when set); written as
# it is when stdout is not a terminal.
. "${DPS_SRCDIR:-$(dirname "$0")/../..}/tests/tui/lib.sh"
session() {
	pane 80 24 "env -u PAGER TERM=tmux-256color LANG=C.UTF-8 HOME='$tmp/home' DPS_HISTFILE='$hist' $1 '$dps' -q; echo \"[dps exited \$?]\"; sleep 60"
	wait_line 'dps>'
}
# the lines after the last "dps> $1" up to the next prompt, as words
words_after() {
	tm capture-pane -p -t dps | awk -v cmd="dps> $1" '$0 == cmd { keep = 1; next }
		/^dps>/ { keep = 0 } keep { print }' | tr -s ' \n' '\n\n' | sed '/^$/d'
}
widest() { tm capture-pane -p -t dps | sed 's/ *$//' | LC_ALL=C.UTF-8 wc -L; }

session ''
# a help that fits on one screen (no pager) and has lines to wrap
enter 'help fscan'
wait_line 'dps>'
"$dps" -e 'help fscan' | tr -s ' \n' '\n\n' | sed '/^$/d' >"$tmp/want"
words_after 'help fscan' >"$tmp/got"
cmp -s "$tmp/want" "$tmp/got" || fail "help fscan wrapped is not the same words: $(diff "$tmp/want" "$tmp/got" | head -5)"
[ "$(widest)" -le 80 ] || fail "a line of help fscan is wider than 80 columns"
[ "$("$dps" -e 'help fscan' | LC_ALL=C.UTF-8 wc -L)" -gt 80 ] || fail "help fscan has no line to wrap: the test proves nothing"

# help (57 lines): a page, the pager's prompt, space for the rest, back
keys C-l
type_text 'help'
keys Enter
wait_for '-- space: page, Enter: line, q: back --'
screen | grep -qx 'dps> help' || fail "the first page does not start under the command"
i=0
until screen | grep -qF 'help NAME for any command'; do
	i=$((i + 1))
	[ "$i" -gt 10 ] && fail "space did not page to the end"
	keys Space
	sleep 0.3
done
wait_line 'dps>'
keys C-l
type_text 'help'
keys Enter
wait_for '-- space: page, Enter: line, q: back --'
keys q
wait_line 'dps>'
screen | grep -qF 'help NAME for any command' && fail "q did not leave the pager"
type_text 'print 6 * 7'
keys Enter
wait_line '42'

# $PAGER is used when set: it gets the text wrapped to the width
session "PAGER='cat >\"$tmp/paged\"'"
enter 'help'
wait_line 'dps>'
grep -qF 'Analysis commands' "$tmp/paged" || fail "PAGER did not get the help"
[ "$(LC_ALL=C.UTF-8 wc -L <"$tmp/paged")" -le 80 ] || fail "the text given to PAGER is not wrapped"

# not a terminal: the text as it is, no pager
"$dps" -e help >"$tmp/piped" </dev/null
"$dps" -e help | cmp -s - "$tmp/piped" || fail "help in a pipe and in a file differ"
grep -q '^-- ' "$tmp/piped" && fail "the pager's prompt went into a file"
[ "$(wc -l <"$tmp/piped")" -gt 24 ] || fail "help is short: the paging test proves nothing"
echo "help tests passed"
