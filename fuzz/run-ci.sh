#!/bin/sh
# fuzz/run-ci.sh: the bounded fuzzing run of CI, from a configured build
# directory (the current one): builds the harness and fuzzes for FUZZ_TIME
# seconds (default 60).  Fails when clang is missing or an input crashes.
set -eu
command -v clang >/dev/null || { echo "fuzz: clang is needed (apt-get install clang)" >&2; exit 1; }
exec make fuzz FUZZ_TIME="${FUZZ_TIME:-60}"
