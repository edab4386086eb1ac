# tests/signals: SIGINT, SIGTERM, SIGHUP and SIGPIPE in batch runs.
TESTS += tests/signals/signals.sh
EXTRA_DIST += tests/signals/signals.sh
