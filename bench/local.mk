# bench: the paper's workloads, timed (make bench); never part of make check.
