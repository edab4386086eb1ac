# tests/paper: every script under scripts/ runs in batch with its assertions.
PAPER_TESTS = \
	tests/paper/scripts.sh
TESTS += $(PAPER_TESTS)
EXTRA_DIST += $(PAPER_TESTS) scripts
