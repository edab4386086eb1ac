/* image.c: a plot as an image file (image.h), drawn by gnuplot from the
 * script export.c writes: the script goes to gnuplot's standard input and
 * the image comes back on its standard output, straight into lang's one
 * writer of files, so the image is put in place as every other file dps
 * writes (atomically, links kept) and a failed run leaves the old file.
 * gnuplot is run without a shell, by name from PATH: the path of the
 * image never reaches a command line or the script. */
#include <errno.h>
#include <signal.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "lang/interp.h"
#include "lang/outfile.h"
#include "ui/image.h"

extern char **environ;

/* The cairo terminals of Debian's gnuplot-nox, at a size for slides and
 * papers (the svg and pdf ones scale; png is 1600 x 1000 pixels). */
static const struct {
	const char *ext, *terminal;
} kinds[] = {
	{".png", "pngcairo size 1600,1000 font ',16' linewidth 2"},
	{".svg", "svg size 1600,1000 dynamic font ',16' linewidth 2"},
	{".pdf", "pdfcairo size 16cm,10cm font ',10' linewidth 2"},
};

const char *dps_image_terminal(const char *path)
{
	const size_t n = strlen(path);
	for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++) {
		const size_t e = strlen(kinds[k].ext);
		if (n > e && strcasecmp(path + n - e, kinds[k].ext) == 0)
			return kinds[k].terminal;
	}
	return NULL;
}

/* The gnuplot script of p for terminal, in memory (free it). */
static char *image_script(const dps_plot *p, const char *terminal, size_t *len)
{
	char *text = NULL;
	FILE *m = open_memstream(&text, len);
	if (!m)
		return NULL;
	fprintf(m, "set terminal %s\n", terminal);
	const int bad = dps_plot_gnuplot(p, m) != 0;
	if (fclose(m) != 0 || bad) {
		free(text);
		return NULL;
	}
	return text;
}

/* gnuplot's first line of complaint, from err, into why. */
static void first_complaint(FILE *err, char *why, size_t nwhy)
{
	char line[200] = "";
	rewind(err);
	while (fgets(line, sizeof line, err))
		if (strspn(line, " \t\n^") < strlen(line))
			break;
	line[strcspn(line, "\n")] = '\0';
	snprintf(why, nwhy, "gnuplot failed%s%s", line[0] ? ": " : "", line);
}

/* Run gnuplot with text on its input and out on its output, errors into
 * err: 0 when it ran and exited 0, else -1 with why filled. */
static int run_gnuplot(const char *text, size_t len, int out, FILE *err, char *why, size_t nwhy)
{
	int in[2];
	if (pipe(in) != 0) {
		snprintf(why, nwhy, "%s", strerror(errno));
		return -1;
	}
	posix_spawn_file_actions_t fa;
	posix_spawn_file_actions_init(&fa);
	posix_spawn_file_actions_adddup2(&fa, in[0], STDIN_FILENO);
	posix_spawn_file_actions_adddup2(&fa, out, STDOUT_FILENO);
	posix_spawn_file_actions_adddup2(&fa, fileno(err), STDERR_FILENO);
	posix_spawn_file_actions_addclose(&fa, in[1]);
	char *argv[] = {"gnuplot", NULL};
	pid_t pid;
	const int rc = posix_spawnp(&pid, "gnuplot", &fa, NULL, argv, environ);
	posix_spawn_file_actions_destroy(&fa);
	close(in[0]);
	if (rc != 0) {
		close(in[1]);
		snprintf(why, nwhy, "gnuplot cannot be run (%s): it draws image files; install the Debian package "
		         "gnuplot-nox", strerror(rc));
		return -1;
	}
	/* gnuplot that stops early (a bad terminal) closes the pipe: EPIPE,
	 * not the signal */
	struct sigaction quiet = {.sa_handler = SIG_IGN}, old;
	sigemptyset(&quiet.sa_mask);
	sigaction(SIGPIPE, &quiet, &old);
	size_t done = 0;
	while (done < len) {
		const ssize_t k = write(in[1], text + done, len - done);
		if (k < 0 && errno == EINTR && !dps_interrupt_flag)
			continue;
		if (k <= 0)
			break;
		done += (size_t)k;
	}
	close(in[1]);
	sigaction(SIGPIPE, &old, NULL);
	int st;
	while (waitpid(pid, &st, 0) < 0)
		if (errno != EINTR) {
			snprintf(why, nwhy, "%s", strerror(errno));
			return -1;
		}
	if (dps_interrupt_flag) {
		snprintf(why, nwhy, "interrupted");
		return -1;
	}
	if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) {
		first_complaint(err, why, nwhy);
		return -1;
	}
	return 0;
}

int dps_plot_write_image(const dps_plot *p, const char *path, char *why, size_t nwhy)
{
	const char *terminal = dps_image_terminal(path);
	if (!terminal) {
		snprintf(why, nwhy, "not an image name (.png, .svg or .pdf)");
		return -1;
	}
	size_t len;
	char *text = image_script(p, terminal, &len);
	if (!text) {
		snprintf(why, nwhy, "out of memory");
		return -1;
	}
	FILE *err = tmpfile();
	dps_outfile *of = err ? dps_outfile_open(path, why, nwhy) : NULL;
	if (!of) {
		if (!err)
			snprintf(why, nwhy, "no temporary file for gnuplot's messages: %s", strerror(errno));
		else
			fclose(err);
		free(text);
		return -1;
	}
	FILE *o = dps_outfile_stream(of);
	int ok = fflush(o) == 0 && run_gnuplot(text, len, fileno(o), err, why, nwhy) == 0;
	/* a regular file (the temporary) must have come out with something in it */
	struct stat sb;
	if (ok && fstat(fileno(o), &sb) == 0 && S_ISREG(sb.st_mode) && sb.st_size == 0) {
		snprintf(why, nwhy, "gnuplot wrote nothing");
		ok = 0;
	}
	free(text);
	fclose(err);
	char why_close[256];
	if (dps_outfile_close(of, ok, why_close, sizeof why_close) != 0 && ok) {
		snprintf(why, nwhy, "%s", why_close);
		return -1;
	}
	return ok ? 0 : -1;
}
