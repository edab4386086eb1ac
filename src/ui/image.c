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
#include <time.h>
#include <unistd.h>

#include "lang/interp.h"
#include "lang/outfile.h"
#include "ui/image.h"

extern char **environ;

/* The cairo terminals of Debian's gnuplot-nox, at a size for slides and
 * papers (the svg and pdf ones scale; png is 1600 x 1000 pixels), and how
 * each file begins (an SVG: with its XML declaration, then <svg within
 * the first lines), so that whatever else gnuplot writes with exit 0 (a
 * wrapper's message, a different terminal) never replaces a file. */
static const struct {
	const char *ext, *terminal, *magic;
	int near;           /* magic within the first 1024 bytes, not at the start */
	const char *end;    /* within the last 1024 bytes: the file was written whole */
	size_t nend;
} kinds[] = {
	{".png", "pngcairo size 1600,1000 font ',16' linewidth 2", "\x89PNG\r\n\x1a\n", 0,
	 "\0\0\0\0IEND\xae\x42\x60\x82", 12},   /* the IEND chunk, its CRC: the last 12 bytes */
	{".svg", "svg size 1600,1000 dynamic font ',16' linewidth 2", "<svg", 1, "</svg>", 6},
	{".pdf", "pdfcairo size 16cm,10cm font ',10' linewidth 2", "%PDF-", 0, "%%EOF", 5},
};

/* The most an image may take (a 1600 x 1000 PNG is tens of kB, an SVG of
 * a million points some 50 MB): a gnuplot writing without end is stopped
 * there instead of filling the disk. */
#define IMAGE_MAX ((off_t)1 << 30)

/* The kind of path's ending, or -1. */
static int image_kind(const char *path)
{
	const size_t n = strlen(path);
	for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++) {
		const size_t e = strlen(kinds[k].ext);
		if (n > e && strcasecmp(path + n - e, kinds[k].ext) == 0)
			return (int)k;
	}
	return -1;
}

const char *dps_image_terminal(const char *path)
{
	const int k = image_kind(path);
	return k < 0 ? NULL : kinds[k].terminal;
}

const char *dps_image_misnamed(const char *path)
{
	static const char *const others[] = {".jpg", ".jpeg", ".gif", ".bmp", ".tif", ".tiff", ".webp",
	                                     ".eps", ".ps", ".emf"};
	const char *base = strrchr(path, '/');
	base = base ? base + 1 : path;
	const char *dot = strrchr(base, '.');
	if (!dot)
		return NULL;
	for (size_t k = 0; k < sizeof others / sizeof others[0]; k++)
		if (strcasecmp(dot, others[k]) == 0)
			return "dps draws .png, .svg and .pdf images (any other name gets the gnuplot script)";
	if (dot == base)
		for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++)
			if (strcasecmp(dot, kinds[k].ext) == 0)
				return "no name before the image's ending";
	return NULL;
}

/* Whether the file open on fd (size bytes) begins and ends as kind k's
 * files do (a PNG with its IEND chunk last, an SVG closed, a PDF with
 * %%EOF): not whole proof of an image, but a message, a cut file or a
 * header alone are told from one. */
static int looks_like(int fd, off_t size, int k)
{
	char head[1024], tail[1024];
	const ssize_t n = pread(fd, head, sizeof head, 0);
	const off_t from = size > (off_t)sizeof tail ? size - (off_t)sizeof tail : 0;
	const ssize_t nt = pread(fd, tail, sizeof tail, from);
	if (n <= 0 || nt <= 0)
		return 0;
	const char *m = kinds[k].magic;
	const int begins = kinds[k].near ? memmem(head, (size_t)n, m, strlen(m)) != NULL
	                                 : (size_t)n >= strlen(m) && memcmp(head, m, strlen(m)) == 0;
	const size_t ne = kinds[k].nend;
	const int ends = k == 0 ? (size_t)nt >= ne && memcmp(tail + nt - (ssize_t)ne, kinds[k].end, ne) == 0
	                        : memmem(tail, (size_t)nt, kinds[k].end, ne) != NULL;
	return begins && ends;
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

/* Wait for gnuplot to end, into *st: 0, or -1 (errno).  Ctrl-C, SIGTERM or
 * SIGHUP meanwhile (the interrupt flag) end it: SIGTERM, then SIGKILL when
 * it is still there 2 s later (a gnuplot that never ends, or a wrapper
 * that ignores SIGTERM, must not hang dps); an output past IMAGE_MAX
 * (fd out) ends it at once, *too_big set.  Polled every 10 ms. */
static int wait_gnuplot(pid_t pid, int out, int *st, int *too_big)
{
	int polls = -1;   /* 10 ms polls since SIGTERM; -1: not sent */
	*too_big = 0;
	for (;;) {
		const pid_t r = waitpid(pid, st, WNOHANG);
		if (r == pid)
			return 0;
		if (r < 0 && errno != EINTR)
			return -1;
		struct stat sb;
		if (!*too_big && fstat(out, &sb) == 0 && S_ISREG(sb.st_mode) && sb.st_size > IMAGE_MAX) {
			*too_big = 1;
			kill(pid, SIGKILL);
			return waitpid(pid, st, 0) == pid ? 0 : -1;
		}
		if (dps_interrupt_flag && polls < 0) {
			kill(pid, SIGTERM);
			polls = 0;
		} else if (polls >= 0 && ++polls == 200) {
			kill(pid, SIGKILL);
			return waitpid(pid, st, 0) == pid ? 0 : -1;
		}
		nanosleep(&(struct timespec){0, 10000000}, NULL);
	}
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
	/* the flag at every turn: a signal may cut a write short (a partial
	 * count, not EINTR) and the next one would block again */
	while (done < len && !dps_interrupt_flag) {
		const ssize_t k = write(in[1], text + done, len - done);
		if (k < 0 && errno == EINTR && !dps_interrupt_flag)
			continue;
		if (k <= 0)
			break;
		done += (size_t)k;
	}
	close(in[1]);
	sigaction(SIGPIPE, &old, NULL);
	int st, too_big;
	if (wait_gnuplot(pid, out, &st, &too_big) != 0) {
		snprintf(why, nwhy, "%s", strerror(errno));
		return -1;
	}
	if (too_big) {
		snprintf(why, nwhy, "gnuplot wrote more than %lld bytes (stopped)", (long long)IMAGE_MAX);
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
	const int kind = image_kind(path);
	if (kind < 0) {
		snprintf(why, nwhy, "not an image name (.png, .svg or .pdf)");
		return -1;
	}
	const char *terminal = kinds[kind].terminal;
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
	/* a regular file (the temporary) must have come out with an image in it */
	struct stat sb;
	const int regular = ok && fstat(fileno(o), &sb) == 0 && S_ISREG(sb.st_mode);
	if (regular && sb.st_size == 0) {
		snprintf(why, nwhy, "gnuplot wrote nothing");
		ok = 0;
	} else if (regular && !looks_like(fileno(o), sb.st_size, kind)) {
		snprintf(why, nwhy, "gnuplot wrote no %s image", kinds[kind].ext + 1);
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
