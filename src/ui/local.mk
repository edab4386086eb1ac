# src/ui: the program: main, REPL, plots, viewer.
bin_PROGRAMS += src/dps
src_dps_SOURCES = src/ui/main.c
src_dps_LDADD = src/ui/libdpsplot.a src/lang/libdpslang.a $(CORE_LIBS) $(READLINE_LIBS) $(NCURSESW_LIBS)
# The plotting core and the viewer list themselves here.
include $(srcdir)/src/ui/plot.mk
