/* main.c: the command line of dps (LANGUAGE.md): options, then -e
 * statements, a script file, the script on stdin, or the REPL. */
#include <errno.h>
#include <getopt.h>
#include <locale.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "config.h"
#include "core/dps_core.h"
#include "core/procs.h"
#include "lang/escape.h"
#include "lang/help.h"
#include "lang/print.h"
#include "lang/interp.h"
#include "lang/names.h"
#include "lang/readfile.h"
#include "lang/scriptpath.h"
#include "ui/pager.h"
#include "ui/plot_state.h"
#include "ui/plot_table.h"
#include "ui/progress.h"
#include "ui/ranks.h"
#include "ui/repl.h"
#include "ui/session.h"

/* The exit statuses (--help, the man page's EXIT STATUS): main alone
 * decides which one a run ends with. */
enum {
	EXIT_OK = 0,
	EXIT_ERROR = 1,         /* an error in the script (--strict: a warning), no memory */
	EXIT_USAGE = 2,         /* a bad option */
	EXIT_SIGNAL = 128,      /* plus the signal that ended the session (SIGHUP, SIGTERM) */
	EXIT_INTERRUPTED = 130, /* Ctrl-C, as a shell reports SIGINT */
};

static void usage(FILE *f)
{
	fputs("Usage: dps [OPTIONS] [FILE.dps [ARG...]]\n"
	      "Normal modes of a double compound pendulum: a REPL and a scripting language.\n"
	      "\n"
	      "  -e, --eval=STATEMENTS   run these statements (repeatable, in order), then FILE\n"
	      "      --tsv               print every table as TSV on stdout, nothing else there\n"
	      "      --plot=MODE         auto (viewer on a terminal, else text), tui, text, none\n"
	      "      --ascii             plots in ASCII characters, no braille (the setting ascii)\n"
	      "      --figures=DIR       also write every plot as DIR/NAME-N.png, .svg (gnuplot)\n"
	      "                          and .gp, NAME the script's (make figures)\n"
	      "      --no-warnings       do not show warnings (they go to stderr by default)\n"
	      "      --strict            make every warning an error (exit status 1)\n"
	      "      --warnings          accepted and ignored (warnings are shown by default)\n"
	      "  -i, --interactive       after the -e statements and FILE, stay in the REPL\n"
	      "                          with their variables (even after an error)\n"
	      "  -q, --quiet             no banner in the REPL\n"
	      "      --list-scripts      list the scripts found by name from any directory\n"
	      "  -h, --help              show this help and exit\n"
	      "  -V, --version           show the version and exit\n"
	      "\n"
	      "With no FILE and no -e, dps reads statements: the REPL on a terminal, else the\n"
	      "script from standard input.  A FILE not in the working directory is looked\n"
	      "for in DPS_PATH, then in the installed scripts (dps --list-scripts).\n"
	      "Type `help` in dps for the commands.\n"
	      "Exit status: 0 success, 1 an error in the script (with --strict, a warning),\n"
	      "2 a usage error, 130 interrupted.\n",
	      f);
}

/* What getopt_long refused in arg: a missing argument, an argument given
 * to a long option that takes none, or an unknown option. */
static void usage_error(const char *arg, int missing, const struct option *longopts)
{
	if (missing) {
		fprintf(stderr, "dps: option '%s' needs an argument\n", arg);
		return;
	}
	if (strncmp(arg, "--", 2) == 0) {
		size_t n = strcspn(arg + 2, "=");
		for (const struct option *o = longopts; o->name; o++)
			if (arg[2 + n] == '=' && strlen(o->name) == n && strncmp(o->name, arg + 2, n) == 0) {
				fprintf(stderr, "dps: option '--%s' takes no argument\n", o->name);
				return;
			}
		fprintf(stderr, "dps: unknown option '%.*s'\n", (int)n + 2, arg);
		return;
	}
	fprintf(stderr, "dps: unknown option '-%c'\n", optopt);
}

static int run_text(dps_interp *in, const char *name, const char *path, const char *text, size_t len)
{
	char real[4096];
	const char *rp = path && dps_realpath(path, real, sizeof real) ? real : NULL;
	dps_source *src = dps_source_new(name, rp, text, len);
	if (!src) {
		fputs("dps: out of memory\n", stderr);
		return EXIT_ERROR;
	}
	int rc = EXIT_OK;
	int failed = dps_run_source(in, src);
	progress_clear();   /* a run that stopped part way leaves no bar behind */
	if (failed) {
		fflush(stdout);
		dps_error_print(stderr, &in->err);
		rc = in->err.interrupted ? EXIT_INTERRUPTED : EXIT_ERROR;
	}
	dps_source_unref(src);
	return rc;
}

/* *unread is set when the file could not be read at all. */
static int run_file(dps_interp *in, const char *name, int *unread)
{
	char *text;
	size_t len;
	char path[4096], why[1400];
	if (strcmp(name, "-") == 0)
		return run_file(in, "/dev/stdin", unread);
	if (dps_script_find(NULL, name, path, sizeof path, why, sizeof why)
	    || dps_read_file(path, &text, &len, why, sizeof why)) {
		char shown[1024], why_shown[1600];   /* a name from the command line is shown escaped */
		dps_escape(shown, sizeof shown, name, strlen(name));
		dps_escape(why_shown, sizeof why_shown, why, strlen(why));
		fprintf(stderr, "dps: cannot read '%s': %s\n", shown, why_shown);
		*unread = 1;
		return dps_interrupt_flag ? EXIT_INTERRUPTED : EXIT_ERROR;
	}
	int rc = run_text(in, path, path, text, len);
	free(text);
	return rc;
}

static int run_stdin(dps_interp *in)
{
	char *text;
	size_t len;
	char why[256];
	if (dps_read_file("/dev/stdin", &text, &len, why, sizeof why)) {
		fprintf(stderr, "dps: cannot read standard input: %s\n", why);
		return dps_interrupt_flag ? EXIT_INTERRUPTED : EXIT_ERROR;
	}
	int rc = run_text(in, "<stdin>", NULL, text, len);
	free(text);
	return rc;
}

/* A warning about the environment, told once at the start, as every
 * warning: silenced by --no-warnings, an error (1) with --strict; the value
 * quoted is escaped. */
static int env_warning(const dps_interp *in, const char *var, const char *given, const char *want,
                       const char *instead)
{
	if (in->warnings == DPS_WARN_SILENT)
		return 0;
	char shown[200];
	dps_escape(shown, sizeof shown, given, strlen(given));
	if (in->warnings == DPS_WARN_ERROR) {
		fprintf(stderr, "dps: error: %s must be %s, not '%s' (--strict)\n", var, want, shown);
		return 1;
	}
	fprintf(stderr, "dps: warning: %s must be %s, not '%s': using %s\n", var, want, shown, instead);
	return 0;
}

/* The environment the core must not read itself, read once here and
 * passed down through the interpreter into every analysis's dps_control:
 * DPS_THREADS (a whole number from 1 to DPS_THREADS_MAX) and
 * DPS_INTEGRATOR (dop853 or cvode).  Unset or empty means the default.
 * 1 when a bad value is an error (--strict). */
static int read_environment(dps_interp *in)
{
	int bad = 0;
	const char *e = getenv("DPS_THREADS");
	if (e && *e) {
		char *end;
		errno = 0;
		long n = strtol(e, &end, 10);
		if (*end || errno || n < 1 || n > DPS_THREADS_MAX) {
			char want[64];
			snprintf(want, sizeof want, "a whole number from 1 to %d", DPS_THREADS_MAX);
			bad |= env_warning(in, "DPS_THREADS", e, want, "the processors");
		} else {
			in->threads = (int)n;
		}
	}
	e = getenv("DPS_INTEGRATOR");
	if (e && *e) {
		if (strcmp(e, "dop853") == 0)
			in->integrator = DPS_INTEGRATOR_DOP853;
		else if (strcmp(e, "cvode") == 0)
			in->integrator = DPS_INTEGRATOR_CVODE;
		else
			bad |= env_warning(in, "DPS_INTEGRATOR", e, "dop853 or cvode", "dop853");
	}
	return bad;
}

/* --figures=DIR: the images of every plot in DIR, named for the script
 * (its file name without the directory and .dps; "dps" for -e and stdin).
 * 1 on no memory. */
static int figures_begin(dps_interp *in, const char *dir, const char *file)
{
	char name[256] = "dps";
	if (file) {
		const char *b = strrchr(file, '/');
		b = b ? b + 1 : file;
		size_t n = strlen(b);
		if (n > 4 && strcmp(b + n - 4, ".dps") == 0)
			n -= 4;
		snprintf(name, sizeof name, "%.*s", (int)n, b);
	}
	if (plot_state_figures(in, dir, name) == 0)
		return 0;
	fputs("dps: out of memory\n", stderr);
	return 1;
}

/* What was printed last must be written too (coreutils' close_stdout):
 * `dps -e linear > /dev/full` fails, it does not report success. */
static int stdout_close_error(void)
{
	errno = 0;
	if (fflush(stdout) == 0 && !ferror(stdout))
		return 0;
	if (errno)
		fprintf(stderr, "dps: error: cannot write to standard output: %s\n", strerror(errno));
	else
		fputs("dps: error: cannot write to standard output\n", stderr);
	return 1;
}

static int run(int argc, char **argv)
{
	/* Only the character type follows the user's locale: LC_NUMERIC stays
	 * "C" so that 0.5 reads and prints the same everywhere. */
	setlocale(LC_CTYPE, "");

	static const struct option longopts[] = {
		{"eval", required_argument, NULL, 'e'},
		{"tsv", no_argument, NULL, 't'},
		{"plot", required_argument, NULL, 'p'},
		{"ascii", no_argument, NULL, 'A'},
		{"figures", required_argument, NULL, 'F'},
		{"warnings", no_argument, NULL, 'w'},
		{"no-warnings", no_argument, NULL, 'W'},
		{"strict", no_argument, NULL, 'S'},
		{"quiet", no_argument, NULL, 'q'},
		{"interactive", no_argument, NULL, 'i'},
		{"list-scripts", no_argument, NULL, 'L'},
		{"list-names", no_argument, NULL, 'N'},    /* for tools: not in --help */
		{"list-params", no_argument, NULL, 'P'},   /* for the man page test: not in --help */
		{"help", no_argument, NULL, 'h'},
		{"version", no_argument, NULL, 'V'},
		{NULL, 0, NULL, 0},
	};
	const char **evals = calloc((size_t)argc, sizeof *evals);
	const char *figures = NULL;
	int nevals = 0, tsv = 0, ascii = 0, quiet = 0, interactive = 0, list_names = 0, list_params = 0;
	dps_warn_mode warnings = DPS_WARN_SHOW;   /* the last of --no-warnings, --strict */
	dps_plot_mode plot = PLOT_AUTO;
	if (!evals)
		return EXIT_ERROR;
	int c;
	opterr = 0;   /* our messages name the program "dps", whatever argv[0] is */
	/* '+': stop at the first non-option, the script; its arguments are its own;
	 * ':': a missing option argument is told apart from an unknown option */
	while ((c = getopt_long(argc, argv, "+:e:iqhV", longopts, NULL)) != -1) {
		switch (c) {
		case 'e': evals[nevals++] = optarg; break;
		case 't': tsv = 1; break;
		case 'A': ascii = 1; break;
		case 'F':
			if (!*optarg) {   /* "" would put the images in / */
				fputs("dps: --figures needs a directory (--figures=. for this one)\n", stderr);
				free(evals);
				return EXIT_USAGE;
			}
			figures = optarg;
			break;
		case 'w': break;   /* the default since contract v2 */
		case 'W': warnings = DPS_WARN_SILENT; break;
		case 'S': warnings = DPS_WARN_ERROR; break;
		case 'q': quiet = 1; break;
		case 'i': interactive = 1; break;
		case 'N': list_names = 1; break;
		case 'P': list_params = 1; break;
		case 'L':
			dps_script_list(stdout);
			free(evals);
			return fflush(stdout) == 0 ? EXIT_OK : EXIT_ERROR;
		case 'p':
			if (strcmp(optarg, "auto") == 0) plot = PLOT_AUTO;
			else if (strcmp(optarg, "tui") == 0) plot = PLOT_TUI;
			else if (strcmp(optarg, "text") == 0) plot = PLOT_TEXT;
			else if (strcmp(optarg, "none") == 0) plot = PLOT_NONE;
			else {
				fprintf(stderr, "dps: --plot must be auto, tui, text or none, not '%s'\n", optarg);
				free(evals);
				return EXIT_USAGE;
			}
			break;
		case 'h':
			usage(stdout);
			free(evals);
			return EXIT_OK;
		case 'V':
			printf("%s\n", PACKAGE_STRING);
			free(evals);
			return EXIT_OK;
		default:
			usage_error(argv[optind - 1], c == ':', longopts);
			fputs("Try 'dps --help' for more information.\n", stderr);
			free(evals);
			return EXIT_USAGE;
		}
	}
	dps_builtins_register(dps_plot_commands);
	const char *file = optind < argc ? argv[optind] : NULL;
	int nargs = file ? argc - optind - 1 : 0;
	dps_interp *in = dps_interp_new(nargs, argv + argc - nargs);
	if (!in) {
		fputs("dps: out of memory\n", stderr);
		free(evals);
		return EXIT_ERROR;
	}
	if (list_names || list_params) {
		int bad = (list_names ? dps_names_print(stdout, in) : dps_params_print(stdout)) != 0;
		bad |= fflush(stdout) != 0;
		dps_interp_free(in);
		free(evals);
		return bad ? EXIT_ERROR : EXIT_OK;
	}
	if (dps_procs_size() > 1 && ((nevals == 0 && !file) || interactive)) {
		fprintf(stderr, "dps: error: a run of %d processes (mpirun) runs a script or -e statements, "
		        "not the REPL or standard input\n", dps_procs_size());
		dps_interp_free(in);
		free(evals);
		return EXIT_USAGE;
	}
	in->tsv = tsv;
	in->warnings = warnings;
	in->plot_mode = dps_procs_rank() > 0 ? PLOT_NONE : plot;   /* rank 0 plots */
	/* the setting, as `ascii = 1` would set it (replacing a number: no
	 * allocation, but checked as every store is) */
	if (ascii && dps_set_var(in, "ascii", value_num(1))) {
		fputs("dps: out of memory\n", stderr);
		dps_interp_free(in);
		free(evals);
		return EXIT_ERROR;
	}
	if (read_environment(in)) {
		dps_interp_free(in);
		free(evals);
		return EXIT_ERROR;
	}
	if (figures && figures_begin(in, figures, file)) {
		dps_interp_free(in);
		free(evals);
		return EXIT_ERROR;
	}
	if (tsv)
		in->text = stderr;   /* stdout carries nothing but the tables */
	session_begin(EXIT_INTERRUPTED);
	progress_begin(in);
	dps_help_show = pager_show;   /* help on a terminal: wrapped, paged */
	dps_table_width = pager_width;   /* tables on a terminal: column blocks that fit */

	int rc = EXIT_OK;
	for (int i = 0; i < nevals && rc == EXIT_OK && !in->quit; i++)
		rc = run_text(in, "<eval>", NULL, evals[i], strlen(evals[i]));
	int unread = 0;
	if (rc == EXIT_OK && !in->quit && file)
		rc = run_file(in, file, &unread);
	/* -i as python -i: the statements read next see what the script made,
	 * also after it failed or was interrupted; quit in it still quits, and
	 * a script that cannot be read (a typo in its name) is no session */
	if (interactive && !in->quit && !session_hangup && !unread) {
		session_interrupt_reset();
		rc = EXIT_OK;
	}
	if (rc == EXIT_OK && !in->quit && !session_hangup && ((nevals == 0 && !file) || interactive)) {
		if (isatty(STDIN_FILENO))
			repl_run(in, quiet);
		else
			rc = run_stdin(in);
	}
	if (rc == EXIT_OK && in->quit)
		rc = in->exit_code;   /* quit N */
	if (session_hangup)
		rc = EXIT_SIGNAL + session_hangup;   /* as if the signal had ended us */
	if (stdout_close_error() && rc == EXIT_OK)
		rc = EXIT_ERROR;
	progress_clear();
	dps_interp_free(in);
	dps_sources_collect();
	free(evals);
	return rc;
}

int main(int argc, char **argv)
{
	if (ranks_begin(&argc, &argv) != 0)
		return EXIT_ERROR;
	return ranks_end(run(argc, argv));
}
