AC_PREREQ([2.69])
AC_INIT([bendrig], [0.1.0], [], [bendrig])
AC_CONFIG_SRCDIR([src/cli/main.c])
AC_CONFIG_AUX_DIR([build-aux])
AC_CONFIG_HEADERS([config.h])
AM_INIT_AUTOMAKE([foreign subdir-objects -Wall])
AM_SILENT_RULES([yes])

AC_PROG_CC
AM_PROG_AR
AC_PROG_RANLIB
PKG_PROG_PKG_CONFIG

dnl Report every missing prerequisite at once, with its Debian package.
missing=""
PKG_CHECK_MODULES([YAML], [yaml-0.1], [], [missing="$missing libyaml-dev"])
PKG_CHECK_MODULES([CAIRO], [cairo], [], [missing="$missing libcairo2-dev"])
PKG_CHECK_MODULES([PANGO], [pangocairo], [], [missing="$missing libpango1.0-dev"])
PKG_CHECK_MODULES([GSL], [gsl], [], [missing="$missing libgsl-dev"])
PKG_CHECK_MODULES([EXPAT], [expat], [], [missing="$missing libexpat1-dev"])
PKG_CHECK_MODULES([XLSXWRITER], [xlsxwriter], [], [missing="$missing libxlsxwriter-dev"])
if test -n "$missing"; then
  AC_MSG_ERROR([missing prerequisites; on Debian run: apt-get install$missing])
fi
AC_SEARCH_LIBS([sqrt], [m])

AC_ARG_ENABLE([asan],
  [AS_HELP_STRING([--enable-asan], [build with AddressSanitizer and LeakSanitizer])],
  [], [enable_asan=no])
AC_ARG_ENABLE([ubsan],
  [AS_HELP_STRING([--enable-ubsan], [build with UndefinedBehaviorSanitizer])],
  [], [enable_ubsan=no])
AC_ARG_ENABLE([fuzzing],
  [AS_HELP_STRING([--enable-fuzzing], [build libFuzzer targets (needs clang)])],
  [], [enable_fuzzing=no])
SAN_CFLAGS=""
AS_IF([test "x$enable_asan" = xyes],
  [SAN_CFLAGS="$SAN_CFLAGS -fsanitize=address -fno-omit-frame-pointer"])
AS_IF([test "x$enable_ubsan" = xyes],
  [SAN_CFLAGS="$SAN_CFLAGS -fsanitize=undefined,float-cast-overflow -fno-sanitize-recover=undefined,float-cast-overflow"])
AS_IF([test "x$enable_fuzzing" = xyes],
  [SAN_CFLAGS="$SAN_CFLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer"])
AC_SUBST([SAN_CFLAGS])
AM_CONDITIONAL([FUZZING], [test "x$enable_fuzzing" = xyes])

AC_CONFIG_FILES([Makefile])
AC_OUTPUT
