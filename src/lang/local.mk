# src/lang: lexer, parser, evaluator, values, the command table.
noinst_LIBRARIES += src/lang/libdpslang.a
src_lang_libdpslang_a_SOURCES =
