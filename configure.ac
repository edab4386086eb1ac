dnl dps: normal modes of a double compound pendulum, in a terminal.
AC_PREREQ([2.69])
AC_INIT([dps], [0.2.0], [], [dps])
AC_CONFIG_SRCDIR([src/core/model.c])
AC_CONFIG_AUX_DIR([build-aux])
AC_CONFIG_MACRO_DIR([m4])
AC_CONFIG_HEADERS([config.h])
AM_INIT_AUTOMAKE([foreign -Wall -Werror subdir-objects parallel-tests color-tests])
AM_SILENT_RULES([yes])
AC_PROG_CC
AS_IF([test "x$ac_cv_prog_cc_c11" = xno],
      [AC_MSG_ERROR([a C11 compiler is required])])
AC_PROG_RANLIB
AM_PROG_AR

AC_SEARCH_LIBS([cos], [m])
AC_SEARCH_LIBS([pthread_create], [pthread])

dnl ---------------------------------------------------------------------------
dnl Warnings.  -Wall -Wextra always; --enable-werror makes them errors (CI).
dnl ---------------------------------------------------------------------------
AC_ARG_ENABLE([werror],
  [AS_HELP_STRING([--enable-werror], [treat compiler warnings as errors])],
  [], [enable_werror=no])
WARN_CFLAGS="-Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wno-unused-parameter"
AS_IF([test "x$enable_werror" = xyes], [WARN_CFLAGS="$WARN_CFLAGS -Werror"])
AC_SUBST([WARN_CFLAGS])

AC_ARG_ENABLE([sanitizers],
  [AS_HELP_STRING([--enable-sanitizers], [build with AddressSanitizer and UBSan])],
  [], [enable_sanitizers=no])
SAN_CFLAGS=
AS_IF([test "x$enable_sanitizers" = xyes],
  [SAN_CFLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"])
AC_SUBST([SAN_CFLAGS])

dnl ---------------------------------------------------------------------------
dnl SUNDIALS >= 6.  Debian ships no pkg-config files for it, so probe headers
dnl and libraries (see design/SUNDIALS-6.4-NOTES.md).
dnl ---------------------------------------------------------------------------
AC_ARG_VAR([SUNDIALS_CPPFLAGS], [preprocessor flags for SUNDIALS headers])
AC_ARG_VAR([SUNDIALS_LDFLAGS], [linker flags (-L...) for SUNDIALS libraries])
dps_save_CPPFLAGS=$CPPFLAGS
dps_save_LDFLAGS=$LDFLAGS
dps_save_LIBS=$LIBS
CPPFLAGS="$CPPFLAGS $SUNDIALS_CPPFLAGS"
LDFLAGS="$LDFLAGS $SUNDIALS_LDFLAGS"
m4_foreach_w([sun_hdr],
  [sundials/sundials_context.h nvector/nvector_serial.h sunmatrix/sunmatrix_dense.h
   sunlinsol/sunlinsol_dense.h sunnonlinsol/sunnonlinsol_fixedpoint.h
   cvode/cvode.h arkode/arkode_erkstep.h kinsol/kinsol.h],
  [AC_CHECK_HEADER(sun_hdr, [],
     [AC_MSG_ERROR([SUNDIALS header ]sun_hdr[ not found (Debian: apt-get install libsundials-dev)])])])
AC_COMPUTE_INT([sundials_major], [SUNDIALS_VERSION_MAJOR],
               [#include <sundials/sundials_config.h>], [sundials_major=0])
AC_MSG_CHECKING([SUNDIALS major version])
AC_MSG_RESULT([$sundials_major])
AS_IF([test "$sundials_major" -lt 6],
      [AC_MSG_ERROR([SUNDIALS >= 6 is required (Debian: apt-get install libsundials-dev)])])
LIBS=
AC_SEARCH_LIBS([SUNContext_Create], [sundials_core], [], [])
AC_SEARCH_LIBS([N_VNew_Serial], [sundials_nvecserial], [],
  [AC_MSG_ERROR([libsundials_nvecserial not found (Debian: apt-get install libsundials-dev)])])
AC_SEARCH_LIBS([SUNDenseMatrix], [sundials_sunmatrixdense], [],
  [AC_MSG_ERROR([libsundials_sunmatrixdense not found (Debian: apt-get install libsundials-dev)])])
AC_SEARCH_LIBS([SUNLinSol_Dense], [sundials_sunlinsoldense], [],
  [AC_MSG_ERROR([libsundials_sunlinsoldense not found (Debian: apt-get install libsundials-dev)])])
AC_SEARCH_LIBS([SUNNonlinSol_FixedPoint], [sundials_sunnonlinsolfixedpoint], [],
  [AC_MSG_ERROR([libsundials_sunnonlinsolfixedpoint not found (Debian: apt-get install libsundials-dev)])])
AC_SEARCH_LIBS([CVodeCreate], [sundials_cvode], [],
  [AC_MSG_ERROR([libsundials_cvode not found (Debian: apt-get install libsundials-dev)])])
AC_SEARCH_LIBS([ERKStepCreate], [sundials_arkode], [],
  [AC_MSG_ERROR([libsundials_arkode not found (Debian: apt-get install libsundials-dev)])])
AC_SEARCH_LIBS([KINCreate], [sundials_kinsol], [],
  [AC_MSG_ERROR([libsundials_kinsol not found (Debian: apt-get install libsundials-dev)])])
SUNDIALS_LIBS="$SUNDIALS_LDFLAGS $LIBS"
CPPFLAGS=$dps_save_CPPFLAGS
LDFLAGS=$dps_save_LDFLAGS
LIBS=$dps_save_LIBS
AC_SUBST([SUNDIALS_LIBS])

dnl ---------------------------------------------------------------------------
dnl GNU readline and ncursesw.
dnl ---------------------------------------------------------------------------
AC_CHECK_HEADER([readline/readline.h], [],
  [AC_MSG_ERROR([readline/readline.h not found (Debian: apt-get install libreadline-dev)])])
dps_save_LIBS=$LIBS
LIBS=
AC_SEARCH_LIBS([readline], [readline], [],
  [AC_MSG_ERROR([libreadline not found (Debian: apt-get install libreadline-dev)])])
READLINE_LIBS=$LIBS
LIBS=$dps_save_LIBS
AC_SUBST([READLINE_LIBS])

PKG_PROG_PKG_CONFIG
PKG_CHECK_MODULES([NCURSESW], [ncursesw], [],
  [dps_save_LIBS=$LIBS
   LIBS=
   AC_SEARCH_LIBS([add_wch], [ncursesw], [],
     [AC_MSG_ERROR([ncursesw not found (Debian: apt-get install libncurses-dev)])])
   NCURSESW_LIBS=$LIBS
   LIBS=$dps_save_LIBS])
dps_save_CPPFLAGS=$CPPFLAGS
CPPFLAGS="$CPPFLAGS $NCURSESW_CFLAGS"
AC_CHECK_HEADER([curses.h], [],
  [AC_MSG_ERROR([curses.h not found (Debian: apt-get install libncurses-dev)])])
CPPFLAGS=$dps_save_CPPFLAGS

dnl ---------------------------------------------------------------------------
dnl The bash completion (make install): bash-completion's completionsdir from
dnl pkg-config, under this prefix (so /usr gives /usr/share/bash-completion/
dnl completions and /usr/local the /usr/local one, which bash-completion also
dnl reads), else DATADIR/bash-completion/completions.
dnl ---------------------------------------------------------------------------
AC_ARG_WITH([bash-completion-dir],
  [AS_HELP_STRING([--with-bash-completion-dir=DIR],
    [install the bash completion in DIR (default: bash-completion's completionsdir under this prefix, else DATADIR/bash-completion/completions)])],
  [bashcompletiondir=$withval],
  [AS_IF([test -n "$PKG_CONFIG"],
     [bashcompletiondir=`$PKG_CONFIG --define-variable=prefix='${prefix}' --define-variable=datadir='${datadir}' \
                          --variable=completionsdir bash-completion 2>/dev/null`])])
AS_IF([test -z "$bashcompletiondir" || test "x$bashcompletiondir" = xyes || test "x$bashcompletiondir" = xno],
      [bashcompletiondir='${datadir}/bash-completion/completions'])
AC_MSG_CHECKING([where the bash completion goes])
AC_MSG_RESULT([$bashcompletiondir])
AC_SUBST([bashcompletiondir])

dnl ---------------------------------------------------------------------------
dnl MPI (issue 17), off by default: --with-mpi builds the backend of processes
dnl of the parallel map (src/core/parallel_mpi.c).  The flags: MPI_CFLAGS and
dnl MPI_LIBS when given, else what the wrapper $MPICC (default mpicc) says it
dnl adds (Open MPI's --showme, MPICH's -compile-info/-link-info), else
dnl pkg-config's mpi-c.
dnl ---------------------------------------------------------------------------
AC_ARG_WITH([mpi],
  [AS_HELP_STRING([--with-mpi], [deal the cells of atlas, poincare, fscan and lyapunov out to MPI processes (Debian: libopenmpi-dev openmpi-bin)])],
  [], [with_mpi=no])
AC_ARG_VAR([MPICC], [the MPI compiler wrapper whose flags --with-mpi uses (default mpicc)])
AC_ARG_VAR([MPI_CFLAGS], [preprocessor flags for mpi.h (--with-mpi)])
AC_ARG_VAR([MPI_LIBS], [linker flags for the MPI library (--with-mpi)])
AS_IF([test "x$with_mpi" != xno], [
  AS_IF([test -z "$MPI_CFLAGS$MPI_LIBS"], [
    AC_PATH_PROG([dps_mpicc], [${MPICC:-mpicc}])
    AS_IF([test -n "$dps_mpicc"], [
      MPI_CFLAGS=`$dps_mpicc --showme:compile 2>/dev/null || $dps_mpicc -compile-info 2>/dev/null | sed 's/^[[^ ]]* //'`
      MPI_LIBS=`$dps_mpicc --showme:link 2>/dev/null || $dps_mpicc -link-info 2>/dev/null | sed 's/^[[^ ]]* //'`])
    AS_IF([test -z "$MPI_LIBS" && test -n "$PKG_CONFIG" && $PKG_CONFIG --exists mpi-c], [
      MPI_CFLAGS=`$PKG_CONFIG --cflags mpi-c`
      MPI_LIBS=`$PKG_CONFIG --libs mpi-c`])])
  dps_save_CPPFLAGS=$CPPFLAGS
  dps_save_LIBS=$LIBS
  CPPFLAGS="$CPPFLAGS $MPI_CFLAGS"
  LIBS="$MPI_LIBS $LIBS"
  AC_CHECK_HEADER([mpi.h], [],
    [AC_MSG_ERROR([--with-mpi: mpi.h not found (Debian: apt-get install libopenmpi-dev openmpi-bin, or ./bootstrap --with-mpi; else set MPICC or MPI_CFLAGS and MPI_LIBS)])])
  AC_MSG_CHECKING([whether a program calling MPI_Init links])
  AC_LINK_IFELSE([AC_LANG_PROGRAM([[#include <mpi.h>]], [[return MPI_Init(0, 0);]])],
    [AC_MSG_RESULT([yes])],
    [AC_MSG_RESULT([no])
     AC_MSG_ERROR([--with-mpi: cannot link with MPI (MPI_LIBS='$MPI_LIBS'; Debian: apt-get install libopenmpi-dev)])])
  CPPFLAGS=$dps_save_CPPFLAGS
  LIBS=$dps_save_LIBS
  AC_DEFINE([DPS_MPI], [1], [Define to 1 for the MPI backend of the parallel map.])
  AC_PATH_PROG([DPS_MPIRUN], [mpirun])
  AS_IF([test -z "$DPS_MPIRUN"],
    [AC_MSG_WARN([--with-mpi: no mpirun, the MPI tests will skip (Debian: apt-get install openmpi-bin)])])],
  [MPI_CFLAGS= MPI_LIBS= DPS_MPIRUN=])
AM_CONDITIONAL([DPS_MPI], [test "x$with_mpi" != xno])
AC_SUBST([MPI_CFLAGS])
AC_SUBST([MPI_LIBS])
AC_SUBST([DPS_MPIRUN])

AC_PATH_PROG([TMUX], [tmux])
AC_PATH_PROG([VALGRIND], [valgrind])

AC_CONFIG_FILES([Makefile])
AC_OUTPUT
