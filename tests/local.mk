# tests: C unit tests of the core (tests/unit), script tests (tests/lang),
# the paper scripts (tests/paper), tmux-driven REPL tests (tests/tui).
