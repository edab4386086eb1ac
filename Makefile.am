# One non-recursive Makefile; each directory's part lives in its local.mk so
# that its sources and tests are listed next to them.
ACLOCAL_AMFLAGS = -I m4
AM_CPPFLAGS = -D_GNU_SOURCE -I$(top_srcdir)/src -I$(top_builddir) $(SUNDIALS_CPPFLAGS) $(NCURSESW_CFLAGS) \
	-DDPS_PKGDATADIR='"$(pkgdatadir)"'
AM_CFLAGS = -std=c11 $(WARN_CFLAGS) $(SAN_CFLAGS)
AM_LDFLAGS = $(SAN_CFLAGS)
ARFLAGS = cr

bin_PROGRAMS =
noinst_LIBRARIES =
noinst_PROGRAMS =
check_PROGRAMS =
check_LIBRARIES =
TESTS =
EXTRA_DIST = bootstrap README HACKING NEWS COPYING .ci/run .ci/deb .ci/mpi
CLEANFILES =
dist_man_MANS = man/dps.1

include $(srcdir)/src/core/local.mk
include $(srcdir)/src/lang/local.mk
include $(srcdir)/src/ui/local.mk
include $(srcdir)/scripts/local.mk
include $(srcdir)/completion/local.mk
include $(srcdir)/editors/local.mk
include $(srcdir)/tests/local.mk
include $(srcdir)/bench/local.mk
include $(srcdir)/fuzz/fuzz.mk
include $(srcdir)/debian/local.mk

# make figures: every plot of the paper's scripts as an image for slides and
# papers, FIGURES_DIR/NAME-N.png (1600 x 1000), .svg and .gp, NAME the script and
# N its plots in order, drawn by gnuplot's cairo terminals (dps --figures);
# tests/paper/figures.sh checks them.
FIGURES_DIR = figures
figures: src/dps$(EXEEXT)
	@mkdir -p '$(FIGURES_DIR)'
	@for f in $(srcdir)/scripts/paper/*.dps; do \
	  echo "  FIGURES  $$f"; \
	  src/dps$(EXEEXT) --plot=none --figures='$(FIGURES_DIR)' "$$f" >/dev/null || exit 1; \
	done
# The README's figures, one a figure group, redrawn small from their scripts
# (800 x 500) into doc/figures/ (committed: make readme-figures after a
# change to the plots or the scripts).
README_FIGURES = fig02-energy-1 fig03-poincare-1 fig04-fscan-1 fig05-06-nnm-branches-1 \
	fig07-mode-shapes-1 fig08-09-lp-3 fig10-12-hb-3
readme-figures: figures
	@mkdir -p $(srcdir)/doc/figures
	@for f in $(README_FIGURES); do \
	  echo "  README   doc/figures/$$f.png"; \
	  gnuplot -e "set terminal pngcairo size 800,500 font ',10' linewidth 1; set output '$(srcdir)/doc/figures/$$f.png'" \
	    '$(FIGURES_DIR)/'$$f.gp || exit 1; \
	done
EXTRA_DIST += doc/figures
.PHONY: figures readme-figures

# Directories in EXTRA_DIST come whole: drop what test runs left in them.
dist-hook:
	find $(distdir) \( -name '*.log' -o -name '*.trs' -o -name '*.o' \) -exec rm -f {} +
