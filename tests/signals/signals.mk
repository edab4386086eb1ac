# tests/signals: SIGINT, SIGTERM, SIGHUP and SIGPIPE in batch runs; errors
# and Ctrl-C in the REPL (tmux); the atlas killed and resumed from its
# checkpoint.
TESTS += tests/signals/signals.sh tests/signals/repl-errors.sh tests/signals/poincare-partial.sh \
	tests/signals/atlas-checkpoint.sh
EXTRA_DIST += tests/signals/signals.sh tests/signals/repl-errors.sh tests/signals/poincare-partial.sh \
	tests/signals/atlas-checkpoint.sh
