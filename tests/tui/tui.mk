# tests/tui: the REPL driven through tmux (completion, multi-line input,
# Ctrl-C, Ctrl-Z also in and after the plot viewer, history, signals, locale,
# paste, tables, NO_COLOR, --ascii, vt100 and dumb terminals), explore
# (keys, mouse, restore) and batch stdin.
# Each skips (77) when tmux is missing.
TUI_TESTS = \
	tests/tui/complete.sh \
	tests/tui/multiline.sh \
	tests/tui/interrupt.sh \
	tests/tui/history.sh \
	tests/tui/hangup.sh \
	tests/tui/locale.sh \
	tests/tui/paste.sh \
	tests/tui/stop.sh \
	tests/tui/viewer-stop.sh \
	tests/tui/viewer-script.sh \
	tests/tui/progress.sh \
	tests/tui/help.sh \
	tests/tui/interactive.sh \
	tests/tui/readme-session.sh \
	tests/tui/plot-interrupt.sh \
	tests/tui/table.sh \
	tests/tui/pipe.sh \
	tests/tui/scale.sh \
	tests/tui/terminals.sh \
	tests/tui/histfile.sh \
	tests/tui/explore.sh \
	tests/tui/explore-restore.sh
TESTS += $(TUI_TESTS)
EXTRA_DIST += $(TUI_TESTS) tests/tui/lib.sh
