/* fuzz_script.c: the libFuzzer harness of the language.  Each input is a
 * script: lexed, parsed and run in a fresh interpreter under a work cap
 * (dps_interp.work_limit), with file access off and all output discarded. */
#include <stdint.h>
#include <stdio.h>

#include "lang/interp.h"
#include "lang/readfile.h"

/* About 0.1 s of the slowest work per input under the sanitizers. */
#define FUZZ_WORK_LIMIT 1e5

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static FILE *sink;

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
	(void)argc, (void)argv;
	sink = fopen("/dev/null", "w");
	dps_file_access = 0;      /* inputs may name any path: read or write none */
	return sink ? 0 : -1;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	dps_interp *in = dps_interp_new(0, NULL);
	if (!in)
		return 0;
	in->out = in->text = sink;
	in->plot_mode = PLOT_NONE;
	in->warnings = DPS_WARN_SILENT;   /* stderr stays quiet */
	in->work_limit = FUZZ_WORK_LIMIT;
	dps_source *src = dps_source_new("<fuzz>", NULL, (const char *)data, size);
	if (src && dps_run_source(in, src))
		dps_error_print(sink, &in->err);   /* the caret code is under test too */
	dps_source_unref(src);
	dps_interp_free(in);
	dps_sources_collect();
	dps_interrupt_flag = 0;
	return 0;
}
