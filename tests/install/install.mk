# tests/install: installing dps.  In make check: every script of the tree is
# in the installed set (listed.sh), the script search path (search.sh), and
# the shell and editor support against the program's own lists (support.sh).
# make installcheck (and so distcheck) checks a staged install: every script
# there, the same as the tree's, runs by name from any directory.
INSTALL_TESTS = tests/install/listed.sh tests/install/search.sh tests/install/support.sh
TESTS += $(INSTALL_TESTS)
EXTRA_DIST += $(INSTALL_TESTS) tests/install/installed.sh

installcheck-local:
	DPS_SRCDIR='$(abs_top_srcdir)' DESTDIR='$(DESTDIR)' \
	  bindir='$(bindir)' pkgdatadir='$(pkgdatadir)' mandir='$(mandir)' \
	  bashcompletiondir='$(bashcompletiondir)' vimfilesdir='$(vimfilesdir)' nanodir='$(nanodir)' \
	  $(SHELL) $(srcdir)/tests/install/installed.sh
