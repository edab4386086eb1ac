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

# Directories in EXTRA_DIST come whole: drop what test runs left in them.
dist-hook:
	find $(distdir) \( -name '*.log' -o -name '*.trs' -o -name '*.o' \) -exec rm -f {} +
