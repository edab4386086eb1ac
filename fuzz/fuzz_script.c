/* fuzz_script.c: the libFuzzer harness of the language and its plots.
 * Each input is a script: lexed, parsed and run in a fresh interpreter
 * under a work cap (dps_interp.work_limit), with file access off and all
 * output discarded.  plot and animate draw as text, or, when the input has
 * a `#keys` line, in the headless viewer driven by those keys; export= and
 * save= produce their file's text without writing a file. */
#include <locale.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <sys/time.h>

#include "fuzz/headless_viewer.h"
#include "lang/interp.h"
#include "lang/readfile.h"
#include "ui/plot_table.h"
#include "ui/plot.h"

/* About 0.1 s of the slowest work per input under the sanitizers. */
#define FUZZ_WORK_LIMIT 1e5
/* The work cap counts time in tau, not the steps a fast orbit needs per
 * unit of it (a poincare from dphi0 = 51, far above Emax, ran 13 s under
 * the sanitizers): past this much CPU an input is interrupted as Ctrl-C
 * does, well inside libFuzzer's -timeout=10, which counts wall time (2 s
 * of CPU took 14 s on a machine loaded five times over).  A loop that
 * does not heed the interrupt still meets that timeout: a bug the fuzzer
 * should see. */
#define FUZZ_CPU_SECONDS 1

static void on_cpu_budget(int sig)
{
	(void)sig;
	dps_interrupt_flag = 1;
}

/* From `seconds` of CPU on, again every quarter second: a script that
 * goes on after an interrupted command is stopped in its next one. */
static void cpu_budget(int seconds)
{
	const struct itimerval v = {.it_interval = {0, seconds ? 250000 : 0}, .it_value = {seconds, 0}};
	setitimer(ITIMER_PROF, &v, NULL);
}

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* The plot files, linked with -Wl,--wrap (fuzz.mk): their text is made
 * and thrown away, no file is touched. */
int __wrap_dps_plot_write_tsv(const dps_plot *p, const char *path);
int __wrap_dps_plot_write_gnuplot(const dps_plot *p, const char *path);
int __wrap_dps_plot_write_image(const dps_plot *p, const char *path, char *why, size_t nwhy);

static FILE *sink;

int __wrap_dps_plot_write_tsv(const dps_plot *p, const char *path)
{
	(void)path;
	return dps_plot_tsv(p, sink);
}

int __wrap_dps_plot_write_gnuplot(const dps_plot *p, const char *path)
{
	(void)path;
	return dps_plot_gnuplot(p, sink);
}

/* an image: its gnuplot script made, gnuplot not run */
int __wrap_dps_plot_write_image(const dps_plot *p, const char *path, char *why, size_t nwhy)
{
	(void)path, (void)why, (void)nwhy;
	return dps_plot_gnuplot(p, sink);
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
	(void)argc, (void)argv;
	sink = fopen("/dev/null", "w");
	dps_file_access = 0;      /* inputs may name any path: read or write none */
	setlocale(LC_CTYPE, "C.UTF-8");   /* text plots in UTF-8 (the viewer does ASCII too) */
	struct sigaction sa;
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_cpu_budget;
	sigemptyset(&sa.sa_mask);
	sa.sa_flags = SA_RESTART;
	if (sigaction(SIGPROF, &sa, NULL) != 0)
		return -1;
	if (dps_builtins_register(dps_plot_commands) != 0)
		return -1;
	return sink ? 0 : -1;
}

/* The key script: the rest of the first line that starts with "#keys"
 * (a comment to the language). */
static const uint8_t *find_keys(const uint8_t *data, size_t size, size_t *n)
{
	static const char mark[] = "#keys";
	const size_t m = sizeof mark - 1;
	for (size_t i = 0; i + m <= size; i++) {
		if ((i > 0 && data[i - 1] != '\n') || memcmp(data + i, mark, m) != 0)
			continue;
		const uint8_t *k = data + i + m, *end = memchr(k, '\n', size - i - m);
		*n = (size_t)((end ? end : data + size) - k);
		return k;
	}
	*n = 0;
	return NULL;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	dps_interp *in = dps_interp_new(0, NULL);
	if (!in)
		return 0;
	cpu_budget(FUZZ_CPU_SECONDS);
	size_t nkeys;
	const uint8_t *keys = find_keys(data, size, &nkeys);
	headless_viewer_start(sink, keys, nkeys);
	in->out = in->text = sink;
	in->plot_mode = keys ? PLOT_TUI : PLOT_TEXT;
	in->warnings = DPS_WARN_SILENT;   /* stderr stays quiet */
	in->work_limit = FUZZ_WORK_LIMIT;
	dps_source *src = dps_source_new("<fuzz>", NULL, (const char *)data, size);
	if (src && dps_run_source(in, src))
		dps_error_print(sink, &in->err);   /* the caret code is under test too */
	dps_source_unref(src);
	dps_interp_free(in);
	dps_sources_collect();
	cpu_budget(0);
	dps_interrupt_flag = 0;
	return 0;
}
