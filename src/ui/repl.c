/* repl.c: the REPL as small steps: read a line (readline's callback
 * interface, so Ctrl-C can clear it), gather lines until the statement is
 * complete, run it, report.  History persists in $DPS_HISTFILE or
 * $XDG_STATE_HOME/dps/history. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/select.h>
#include <sys/stat.h>
#include <unistd.h>

#include <readline/history.h>
#include <readline/readline.h>

#include "config.h"
#include "lang/command.h"
#include "ui/complete.h"
#include "ui/repl.h"
#include "ui/session.h"

#define HISTORY_MAX 1000
#define PROMPT "dps> "
#define PROMPT2 "...> "

static char histfile[4096];

/* mkdir -p of the directory part of path */
static void make_parent_dirs(const char *path)
{
	char buf[4096];
	snprintf(buf, sizeof buf, "%s", path);
	for (char *p = buf + 1; *p; p++)
		if (*p == '/') {
			*p = '\0';
			mkdir(buf, 0700);
			*p = '/';
		}
}

static void history_open(void)
{
	const char *env = getenv("DPS_HISTFILE");
	const char *state = getenv("XDG_STATE_HOME");
	const char *home = getenv("HOME");
	if (env && *env)
		snprintf(histfile, sizeof histfile, "%s", env);
	else if (state && *state)
		snprintf(histfile, sizeof histfile, "%s/dps/history", state);
	else if (home && *home)
		snprintf(histfile, sizeof histfile, "%s/.local/state/dps/history", home);
	else
		histfile[0] = '\0';
	using_history();
	stifle_history(HISTORY_MAX);
	if (histfile[0]) {
		make_parent_dirs(histfile);
		read_history(histfile);
	}
}

/* One entry per statement, the newest copy kept, the file appended at once
 * so that a crash or a second session loses nothing. */
static void history_remember(const char *stmt)
{
	for (int i = history_length - 1; i >= 0; i--) {
		HIST_ENTRY *h = history_get(history_base + i);
		if (h && strcmp(h->line, stmt) == 0) {
			HIST_ENTRY *old = remove_history(i);
			if (old)
				free_history_entry(old);
		}
	}
	add_history(stmt);
	if (histfile[0]) {
		FILE *f = fopen(histfile, "a");
		if (f)
			fclose(f);
		append_history(1, histfile);
	}
}

/* At the end the file is rewritten from memory: deduplicated and capped. */
static void history_close(void)
{
	if (histfile[0]) {
		write_history(histfile);
		history_truncate_file(histfile, HISTORY_MAX);
	}
}

/* ------------------------------------------------------------------ */
/* Reading a line with the callback interface                          */

static char *got_line;
static int got_eof, have_line;

static void on_line(char *line)
{
	have_line = 1;
	if (!line)
		got_eof = 1;
	got_line = line;
	rl_callback_handler_remove();
}

enum { READ_LINE, READ_EOF, READ_INTERRUPT, READ_HANGUP };

static int read_line(const char *prompt, char **out)
{
	have_line = got_eof = 0;
	got_line = NULL;
	rl_callback_handler_install(prompt, on_line);
	while (!have_line) {
		fd_set fds;
		FD_ZERO(&fds);
		FD_SET(fileno(rl_instream), &fds);
		int r = select(fileno(rl_instream) + 1, &fds, NULL, NULL, NULL);
		if (r < 0 && errno == EINTR) {
			if (session_hangup) {
				rl_callback_handler_remove();
				return READ_HANGUP;
			}
			if (dps_interrupt_flag) {
				session_interrupt_reset();
				/* Ctrl-C at the prompt: drop the line, show a fresh prompt */
				rl_free_line_state();
				rl_callback_sigcleanup();
				rl_cleanup_after_signal();
				rl_callback_handler_remove();
				fputs("^C\n", stdout);
				fflush(stdout);
				return READ_INTERRUPT;
			}
			continue;
		}
		if (r < 0) {
			rl_callback_handler_remove();
			return READ_EOF;
		}
		rl_callback_read_char();
	}
	if (got_eof)
		return READ_EOF;
	*out = got_line;
	return READ_LINE;
}

/* ------------------------------------------------------------------ */

static int append(char **buf, size_t *len, const char *line)
{
	size_t n = strlen(line);
	char *nb = realloc(*buf, *len + n + 2);
	if (!nb)
		return -1;
	if (*len)
		nb[(*len)++] = '\n';
	memcpy(nb + *len, line, n + 1);
	*len += n;
	*buf = nb;
	return 0;
}

static int blank(const char *s)
{
	return s[strspn(s, " \t\r\n")] == '\0';
}

int repl_run(dps_interp *in, int quiet)
{
	in->interactive = 1;
	rl_readline_name = "dps";
	rl_change_environment = 0;   /* keep LINES/COLUMNS out of the environment (ncurses reads them) */
	complete_install(in);
	history_open();
	if (!quiet)
		printf("%s: normal modes of a double pendulum.  Type help for the commands, quit to leave.\n",
		       PACKAGE_STRING);
	char *buf = NULL;
	size_t len = 0;
	int status = 0;
	for (;;) {
		char *line = NULL;
		int r = read_line(len ? PROMPT2 : PROMPT, &line);
		if (r == READ_HANGUP)
			break;
		if (r == READ_INTERRUPT) {
			free(buf);
			buf = NULL;
			len = 0;
			continue;
		}
		if (r == READ_EOF) {
			fputc('\n', stdout);
			break;
		}
		int bad = append(&buf, &len, line);
		free(line);
		if (bad) {
			fputs("dps: out of memory\n", stderr);
			break;
		}
		if (blank(buf)) {
			free(buf);
			buf = NULL;
			len = 0;
			continue;
		}
		dps_source *src = dps_source_add("<stdin>", NULL, buf, len);
		if (!src) {
			fputs("dps: out of memory\n", stderr);
			break;
		}
		dps_error e = {0};
		if (dps_check_source(src, &e) && e.incomplete)
			continue;   /* an open bracket or string: read another line */
		history_remember(buf);
		free(buf);
		buf = NULL;
		len = 0;
		session_interrupt_reset();
		if (dps_run_source(in, src)) {
			session_progress_clear();
			fflush(stdout);
			dps_error_print(stderr, &in->err);
		}
		fflush(stdout);
		if (in->quit) {
			status = in->exit_code;
			break;
		}
		if (session_hangup)
			break;
	}
	free(buf);
	history_close();
	return status;
}
