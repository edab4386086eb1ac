# src/ui: plotting canvas, text printer, ncurses viewer
# The pure plotting core (no terminal, no globals) and the viewer, in one
# library the program and the tests link.
noinst_LIBRARIES += src/ui/libdpsplot.a
# everything but the terminal (the fuzz harness has its own viewer)
PLOT_CORE_SOURCES = \
	src/ui/plot.h \
	src/ui/grid.c src/ui/grid.h \
	src/ui/scale.c src/ui/scale.h \
	src/ui/ticks.c src/ui/ticks.h \
	src/ui/canvas.c src/ui/canvas.h \
	src/ui/contour.c src/ui/contour.h \
	src/ui/style.c src/ui/style.h \
	src/ui/geometry.c src/ui/geometry.h \
	src/ui/paint.c src/ui/paint.h \
	src/ui/legend.c src/ui/legend.h \
	src/ui/render.c \
	src/ui/rods.c \
	src/ui/textplot.c \
	src/ui/export.c \
	src/ui/image.c src/ui/image.h \
	src/ui/view.c src/ui/view.h
# the curses shell, and stopping for Ctrl-Z (the REPL's prompt uses it too)
src_ui_libdpsplot_a_SOURCES = $(PLOT_CORE_SOURCES) src/ui/viewer.c src/ui/viewer.h src/ui/explore_screen.c \
	src/ui/jobctl.c src/ui/jobctl.h
PLOT_LIBS = src/ui/libdpsplot.a src/lang/libdpslang.a $(NCURSESW_LIBS) -lm
