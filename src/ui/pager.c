/* pager.c: wrapping and paging long text (pager.h).  The external pager
 * runs with dps's Ctrl-C handler replaced by one that does nothing (the
 * pager answers Ctrl-C itself; a handler, unlike SIG_IGN, is not inherited
 * across exec), and SIGPIPE the same (a pager that quits early is not an
 * error).  The built-in one reads keys from the terminal in non-canonical
 * mode: space a page, Enter a line, q, Esc or Ctrl-C back, Ctrl-Z stops. */
#include <errno.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include "lang/interp.h"
#include "ui/jobctl.h"
#include "ui/pager.h"

static int is_lead(char c)
{
	return ((unsigned char)c & 0xC0) != 0x80;
}

/* Columns of s[0..n): one per UTF-8 character. */
static size_t cols_of(const char *s, size_t n)
{
	size_t c = 0;
	for (size_t i = 0; i < n; i++)
		c += is_lead(s[i]);
	return c;
}

/* Where a continued line starts: after the last gap of two or more
 * spaces that ends left of the middle (the description column of
 * "  name       text"), else under the line's own indent. */
static size_t hanging_indent(const char *s, size_t n, int width)
{
	size_t lead = strspn(s, " ");
	if (lead > n)
		lead = n;
	size_t indent = lead, col = 0;
	for (size_t i = 0; i < n; i++) {
		if (i > lead && s[i] != ' ' && s[i - 1] == ' ' && i >= 2 && s[i - 2] == ' '
		    && col < (size_t)width / 2)
			indent = col;
		col += is_lead(s[i]);
	}
	return indent;
}

static void wrap_line(FILE *out, const char *s, size_t n, int width, size_t *lines)
{
	if (cols_of(s, n) <= (size_t)width) {
		fwrite(s, 1, n, out);
		fputc('\n', out);
		++*lines;
		return;
	}
	size_t indent = hanging_indent(s, n, width);
	if (indent > (size_t)width / 2)
		indent = 0;   /* a line indented past the middle: continued at the margin */
	size_t lead = strspn(s, " ");
	size_t pos = 0;
	for (int first = 1; pos < n; first = 0) {
		size_t avail = first ? (size_t)width : (size_t)width - indent;
		size_t i = pos, col = 0, space = 0;
		while (i < n && col < avail) {
			if (s[i] == ' ' && i > lead)
				space = i;
			i++;
			while (i < n && !is_lead(s[i]))
				i++;
			col++;
		}
		size_t end = i >= n || s[i] == ' ' ? i : space > pos ? space : i;
		if (!first)
			fprintf(out, "%*s", (int)indent, "");
		size_t e = end;
		while (e > pos && s[e - 1] == ' ')
			e--;
		fwrite(s + pos, 1, e - pos, out);
		fputc('\n', out);
		++*lines;
		pos = end;
		while (pos < n && s[pos] == ' ')
			pos++;
	}
}

char *pager_wrap(const char *text, size_t len, int width, size_t *lines)
{
	char *buf = NULL;
	size_t size = 0;
	FILE *out = open_memstream(&buf, &size);
	if (!out)
		return NULL;
	if (width < 20)
		width = 20;   /* narrower wraps no better */
	*lines = 0;
	for (size_t pos = 0; pos < len;) {
		const char *nl = memchr(text + pos, '\n', len - pos);
		size_t n = nl ? (size_t)(nl - (text + pos)) : len - pos;
		wrap_line(out, text + pos, n, width, lines);
		pos += n + (nl != NULL);
	}
	if (fclose(out) != 0) {
		free(buf);
		return NULL;
	}
	return buf;
}

static void do_nothing(int sig)
{
	(void)sig;
}

/* text through $PAGER: 0, or -1 when it could not be run (127: the
 * shell found no such command, and said so). */
static int external_pager(const char *pager, FILE *f, const char *text)
{
	struct sigaction quiet, old_int, old_pipe;
	memset(&quiet, 0, sizeof quiet);
	quiet.sa_handler = do_nothing;
	sigemptyset(&quiet.sa_mask);
	sigaction(SIGINT, &quiet, &old_int);
	sigaction(SIGPIPE, &quiet, &old_pipe);
	/* less: quit when it fits, keep colours, leave the screen as it is */
	int set_less = getenv("LESS") == NULL;
	if (set_less)
		setenv("LESS", "FRX", 1);
	fflush(f);
	FILE *p = popen(pager, "w");
	int st = -1;
	if (p) {
		fputs(text, p);
		st = pclose(p);
	}
	if (set_less)
		unsetenv("LESS");
	sigaction(SIGINT, &old_int, NULL);
	sigaction(SIGPIPE, &old_pipe, NULL);
	return st == -1 || (WIFEXITED(st) && WEXITSTATUS(st) == 127) ? -1 : 0;
}

/* One key from the terminal, or -1 when it is gone (or SIGTERM/SIGHUP). */
static int read_key(void)
{
	unsigned char c;
	for (;;) {
		ssize_t r = read(STDIN_FILENO, &c, 1);
		if (r == 1)
			return c;
		if (r < 0 && errno == EINTR && !dps_interrupt_flag)
			continue;
		return -1;
	}
}

static int raw_keys(const struct termios *saved)
{
	struct termios t = *saved;
	t.c_lflag &= ~(tcflag_t)(ICANON | ECHO | ISIG);
	t.c_cc[VMIN] = 1;
	t.c_cc[VTIME] = 0;
	return tcsetattr(STDIN_FILENO, TCSADRAIN, &t);
}

/* rows - 1 lines a page, a prompt on the last row; the first page a line
 * less, so that the line that asked for the text stays in sight. */
static int builtin_pager(FILE *f, const char *text, size_t nlines, int rows, int cols)
{
	struct termios saved;
	if (tcgetattr(STDIN_FILENO, &saved) != 0 || raw_keys(&saved) != 0)
		return fputs(text, f) == EOF ? -1 : 0;
	const char *p = text;
	size_t shown = 0, want = (size_t)rows - 2;
	int rc = 0;
	while (*p && rc == 0) {
		for (; *p && shown < want; shown++) {
			size_t n = strcspn(p, "\n");
			fwrite(p, 1, n + (p[n] == '\n'), f);
			p += n + (p[n] == '\n');
		}
		if (!*p)
			break;
		char prompt[160];
		snprintf(prompt, sizeof prompt, "-- %zu%% -- space: page, Enter: line, q: back --",
		         100 * shown / nlines);
		fprintf(f, "\033[7m%.*s\033[m", cols - 1, prompt);
		if (fflush(f) != 0)
			rc = -1;
		int key = rc ? -1 : read_key();
		fputs("\r\033[K", f);
		if (key == ' ' || key == 'f')
			want = shown + (size_t)rows - 1;
		else if (key == '\r' || key == '\n' || key == 'j')
			want = shown + 1;
		else if (key == 26) {   /* Ctrl-Z: the terminal back as it was, stop */
			tcsetattr(STDIN_FILENO, TCSADRAIN, &saved);
			jobctl_stop();
			raw_keys(&saved);
		} else if (key == 'q' || key == 'Q' || key == 27 || key == 3 || key < 0)
			break;
	}
	/* what was typed at the pager (the rest of an arrow key) is not input */
	tcsetattr(STDIN_FILENO, TCSAFLUSH, &saved);
	return fflush(f) == 0 && rc == 0 ? 0 : -1;
}

int pager_show(FILE *f, const char *text, size_t len)
{
	int fd = fileno(f);
	const char *term = getenv("TERM");
	struct winsize ws;
	if (!isatty(fd) || (term && strcmp(term, "dumb") == 0) || ioctl(fd, TIOCGWINSZ, &ws) != 0
	    || ws.ws_col == 0 || ws.ws_row == 0)
		return fwrite(text, 1, len, f) == len ? 0 : -1;
	size_t lines;
	char *wrapped = pager_wrap(text, len, ws.ws_col, &lines);
	if (!wrapped)
		return fwrite(text, 1, len, f) == len ? 0 : -1;
	int rc;
	const char *pager = getenv("PAGER");
	if (lines + 1 < ws.ws_row || !isatty(STDIN_FILENO) || ws.ws_row < 3)
		rc = fputs(wrapped, f) == EOF ? -1 : 0;
	else if (!(pager && *pager) || external_pager(pager, f, wrapped) != 0)
		rc = builtin_pager(f, wrapped, lines, ws.ws_row, ws.ws_col);
	else
		rc = 0;
	free(wrapped);
	return rc;
}

int pager_width(void)
{
	struct winsize ws;
	const char *term = getenv("TERM");
	if (!isatty(STDOUT_FILENO) || (term && strcmp(term, "dumb") == 0) || ioctl(STDOUT_FILENO, TIOCGWINSZ, &ws) != 0)
		return 0;
	return ws.ws_col;
}
