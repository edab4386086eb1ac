# fuzz/fuzz.mk: `make fuzz` builds the libFuzzer harness of the language and
# its plots (fuzz/fuzz_script.c over the lang, core and plotting sources and
# the plot commands, with clang, ASan and UBSan; the headless viewer stands in for
# the ncurses one) and runs it for FUZZ_TIME seconds on seeds from scripts/
# and tests/.
FUZZ_CC = clang
FUZZ_FLAGS = -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
FUZZ_TIME = 60
# the plot files are wrapped: their text is made, no file written
FUZZ_WRAP = -Wl,--wrap=dps_plot_write_tsv -Wl,--wrap=dps_plot_write_gnuplot -Wl,--wrap=dps_plot_write_image
FUZZ_HARNESS = fuzz/fuzz_script.c fuzz/headless_viewer.c fuzz/headless_viewer.h
FUZZ_INPUTS = $(FUZZ_HARNESS) $(PLOT_COMMAND_SOURCES) \
	$(PLOT_CORE_SOURCES) \
	$(src_lang_libdpslang_a_SOURCES) $(src_core_libdpscore_a_SOURCES)
EXTRA_DIST += fuzz/README $(FUZZ_HARNESS) fuzz/fuzz.mk fuzz/run.sh fuzz/run-ci.sh fuzz/dps.dict fuzz/seeds

fuzz/fuzz-script: $(FUZZ_INPUTS)
	@mkdir -p fuzz
	cd $(srcdir) && $(FUZZ_CC) $(FUZZ_FLAGS) -std=c11 -D_GNU_SOURCE -DDPS_PKGDATADIR='"$(pkgdatadir)"' \
	  -I. -Isrc -I$(abs_top_builddir) \
	  $(SUNDIALS_CPPFLAGS) -o $(abs_top_builddir)/fuzz/fuzz-script \
	  `for f in $(FUZZ_INPUTS); do case $$f in *.c) echo $$f;; esac; done` \
	  $(FUZZ_WRAP) $(SUNDIALS_LIBS) $(LIBS)

fuzz: fuzz/fuzz-script
	$(SHELL) $(srcdir)/fuzz/run.sh $(FUZZ_TIME)

clean-local: clean-fuzz
clean-fuzz:
	rm -rf fuzz/fuzz-script fuzz/corpus fuzz/crash-* fuzz/timeout-* fuzz/oom-* fuzz/leak-* fuzz/slow-unit-*
.PHONY: fuzz clean-fuzz
