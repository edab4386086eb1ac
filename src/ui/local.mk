# src/ui: the program: main, REPL, completion, session (signals), progress,
# the plot commands.
bin_PROGRAMS += src/dps
src_dps_SOURCES = \
	src/ui/main.c \
	src/ui/repl.c src/ui/repl.h \
	src/ui/complete.c src/ui/complete.h \
	src/ui/session.c src/ui/session.h \
	src/ui/progress.c src/ui/progress.h \
	src/ui/pager.c src/ui/pager.h \
	src/ui/ranks.c src/ui/ranks.h \
	$(PLOT_COMMAND_SOURCES)
# the plot commands and the plot pieces as language values (the fuzz
# harness builds them too)
PLOT_COMMAND_SOURCES = \
	src/ui/plot_table.c src/ui/plot_table.h \
	src/ui/pieces.c src/ui/pieces.h \
	src/ui/series.c \
	src/ui/heatmap.c \
	src/ui/plot_opts.c src/ui/plot_opts.h \
	src/ui/plot_state.c src/ui/plot_state.h \
	src/ui/show.c src/ui/show.h \
	src/ui/cmd_plot.c \
	src/ui/cmd_animate.c \
	src/ui/cmd_explore.c \
	src/ui/explore.c src/ui/explore.h \
	src/ui/explore_nnm.c
src_dps_LDADD = src/ui/libdpsplot.a src/lang/libdpslang.a $(CORE_LIBS) $(READLINE_LIBS) $(NCURSESW_LIBS)
# The plotting core and the viewer list themselves here.
include $(srcdir)/src/ui/plot.mk
