# src/lang: lexer, parser, evaluator, values, the command table.
noinst_LIBRARIES += src/lang/libdpslang.a
src_lang_libdpslang_a_SOURCES = \
	src/lang/diag.c src/lang/diag.h \
	src/lang/escape.c src/lang/escape.h \
	src/lang/lex.c src/lang/lex.h \
	src/lang/ast.c src/lang/ast.h \
	src/lang/parse.c src/lang/parse.h \
	src/lang/value.c src/lang/value.h \
	src/lang/scope.c src/lang/scope.h \
	src/lang/vars.c src/lang/vars.h \
	src/lang/interp.c src/lang/interp.h \
	src/lang/eval.c src/lang/eval.h \
	src/lang/call.c src/lang/call.h \
	src/lang/ops.c src/lang/ops.h \
	src/lang/format.c src/lang/format.h \
	src/lang/print.c src/lang/print.h \
	src/lang/readfile.c src/lang/readfile.h \
	src/lang/tsv.c src/lang/tsv.h \
	src/lang/scriptpath.c src/lang/scriptpath.h \
	src/lang/outfile.c src/lang/outfile.h \
	src/lang/command.c src/lang/command.h \
	src/lang/builtins.c \
	src/lang/help.c src/lang/help.h \
	src/lang/names.c src/lang/names.h \
	src/lang/cmd_shared.c src/lang/cmd_shared.h \
	src/lang/cmd_paper.c \
	src/lang/cmd_approx.c \
	src/lang/cmd_beyond.c \
	src/lang/cmd_branch.c \
	src/lang/cmd_rotate.c \
	src/lang/cmd_session.c \
	src/lang/checkpoint.c src/lang/checkpoint.h \
	src/lang/cmd_atlas.c
