# debian/local.mk: the Debian package.  `make deb` builds it from the release
# tarball, so from exactly what make dist ships and never in this tree (whose
# build dpkg-buildpackage's clean would remove): unpacked in deb-build/,
# built by dpkg-buildpackage -us -uc -b, checked by lintian (errors and
# warnings fail; LINTIAN=: skips it), and the .deb, .buildinfo and .changes
# moved here.  ./bootstrap --with-deb installs the tools.
EXTRA_DIST += debian/changelog debian/control debian/copyright debian/docs debian/rules \
	debian/source/format debian/local.mk
LINTIAN = lintian
DPKG_BUILDPACKAGE_FLAGS = -us -uc -b -Jauto

deb: dist-gzip
	rm -rf deb-build
	mkdir deb-build
	tar -C deb-build -xzf $(distdir).tar.gz
	cd deb-build/$(distdir) && dpkg-buildpackage $(DPKG_BUILDPACKAGE_FLAGS)
	$(LINTIAN) --fail-on error,warning deb-build/*.deb
	mv deb-build/*.deb deb-build/*.buildinfo deb-build/*.changes .
	rm -rf deb-build $(distdir).tar.gz

# What dh_auto_test runs (debian/rules): the core's numbers against the
# paper's and independent integrations (what Debian's flags -O2 -fstack-
# protector-strong -D_FORTIFY_SOURCE=2 ... could change), the language's
# golden outputs and the bad-input table (exact messages, with the search
# path of prefix /usr), the version in debian/changelog, and the install
# tests.  Left to the project's own CI: the tmux REPL and viewer tests (no
# tmux among the build dependencies), the signal tests (timing), the paper
# scripts (the smoke test of .ci/run runs them installed), and the slower
# beyond-the-paper unit tests.
DEB_CHECK_TESTS = tests/unit/model_test tests/unit/simulate_test tests/unit/nnm_test \
	tests/unit/lp_test tests/unit/hb_test $(LANG_TESTS) tests/errors/run.sh \
	tests/paper/version.sh $(INSTALL_TESTS)

clean-local: clean-deb
clean-deb:
	rm -rf deb-build
.PHONY: deb clean-deb
