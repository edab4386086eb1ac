# tests/paper: every script under scripts/ runs in batch with its assertions,
# and the documentation is checked against the program: the man page's
# examples run, `help` and the man page agree, --version matches configure.ac,
# the lab sheet can be followed from help (its typed lines run); an included
# script gives the session its rods back; make figures writes real images.
PAPER_TESTS = \
	tests/paper/scripts.sh \
	tests/paper/man-examples.sh \
	tests/paper/lab.sh \
	tests/paper/help-man.sh \
	tests/paper/version.sh \
	tests/paper/rods-kept.sh \
	tests/paper/figures.sh
TESTS += $(PAPER_TESTS)
EXTRA_DIST += $(PAPER_TESTS) scripts tests/paper/warnings tests/paper/image_check.py
