# fuzz/fuzz.mk: `make fuzz` builds the libFuzzer harness of the language
# (fuzz/fuzz_script.c over the lang and core sources, with clang, ASan and
# UBSan) and runs it for FUZZ_TIME seconds on seeds from scripts/ and tests/.
FUZZ_CC = clang
FUZZ_FLAGS = -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
FUZZ_TIME = 60
FUZZ_INPUTS = fuzz/fuzz_script.c $(src_lang_libdpslang_a_SOURCES) $(src_core_libdpscore_a_SOURCES)
EXTRA_DIST += fuzz/README fuzz/fuzz_script.c fuzz/fuzz.mk fuzz/run.sh fuzz/run-ci.sh fuzz/dps.dict fuzz/seeds

fuzz/fuzz-script: $(FUZZ_INPUTS)
	@mkdir -p fuzz
	cd $(srcdir) && $(FUZZ_CC) $(FUZZ_FLAGS) -std=c11 -D_GNU_SOURCE -DDPS_PKGDATADIR='"$(pkgdatadir)"' \
	  -Isrc -I$(abs_top_builddir) \
	  $(SUNDIALS_CPPFLAGS) -o $(abs_top_builddir)/fuzz/fuzz-script \
	  `for f in $(FUZZ_INPUTS); do case $$f in *.c) echo $$f;; esac; done` \
	  $(SUNDIALS_LIBS) $(LIBS)

fuzz: fuzz/fuzz-script
	$(SHELL) $(srcdir)/fuzz/run.sh $(FUZZ_TIME)

clean-local: clean-fuzz
clean-fuzz:
	rm -rf fuzz/fuzz-script fuzz/corpus fuzz/crash-* fuzz/timeout-* fuzz/oom-* fuzz/leak-*
.PHONY: fuzz clean-fuzz
