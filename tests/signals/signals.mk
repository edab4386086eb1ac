# tests/signals: SIGINT, SIGTERM, SIGHUP and SIGPIPE in batch runs; errors
# and Ctrl-C in the REPL (tmux).
TESTS += tests/signals/signals.sh tests/signals/repl-errors.sh tests/signals/poincare-partial.sh
EXTRA_DIST += tests/signals/signals.sh tests/signals/repl-errors.sh tests/signals/poincare-partial.sh
