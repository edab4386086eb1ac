/* repl.c: the REPL as small steps: read a line (readline's callback
 * interface, so Ctrl-C can clear it), gather lines until the statement is
 * complete, run it, report.  History persists in $DPS_HISTFILE or
 * $XDG_STATE_HOME/dps/history. */
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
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
#include "ui/jobctl.h"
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

/* Keep only the newest copy of every entry. */
static void history_dedupe(void)
{
	for (int i = history_length - 1; i > 0; i--) {
		HIST_ENTRY *h = history_get(history_base + i);
		if (!h)
			continue;
		for (int j = i - 1; j >= 0; j--) {
			HIST_ENTRY *o = history_get(history_base + j);
			if (o && strcmp(o->line, h->line) == 0) {
				free_history_entry(remove_history(j));
				i--;
			}
		}
	}
}

/* The file as it is now (other sessions may have appended to it),
 * deduplicated and capped.  Entries are preceded by a "#TIME" line, so
 * that a statement of several lines reads back as one entry. */
static void history_load(void)
{
	clear_history();
	if (histfile[0])
		read_history(histfile);
	history_dedupe();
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
	/* with these, a file that begins with a "#TIME" line reads as
	 * multi-line entries; an older file of plain lines still reads */
	history_comment_char = '#';
	history_write_timestamps = 1;
	if (histfile[0])
		make_parent_dirs(histfile);
	history_load();
}

/* One entry per statement, the newest copy kept, the file appended at once
 * so that a crash or a second session loses nothing.  Trailing blanks (a
 * completion's space, a paste's last newline) are not part of it; a line
 * that would read back as a "#TIME" line gets a leading space. */
static void history_remember(const char *stmt)
{
	size_t n = strlen(stmt);
	while (n > 0 && strchr(" \t\r\n", stmt[n - 1]))
		n--;
	char *e = malloc(2 * n + 1);
	if (!e)
		return;
	size_t k = 0;
	for (size_t i = 0; i < n; i++) {
		if ((i == 0 || stmt[i - 1] == '\n') && stmt[i] == '#' && stmt[i + 1] >= '0' && stmt[i + 1] <= '9')
			e[k++] = ' ';
		e[k++] = stmt[i];
	}
	e[k] = '\0';
	for (int i = history_length - 1; i >= 0; i--) {
		HIST_ENTRY *h = history_get(history_base + i);
		if (h && strcmp(h->line, e) == 0)
			free_history_entry(remove_history(i));
	}
	add_history(e);
	free(e);
	if (histfile[0]) {
		int fd = open(histfile, O_WRONLY | O_CREAT | O_APPEND, 0600);
		if (fd >= 0)
			close(fd);
		append_history(1, histfile);
	}
}

/* At the end the file is rewritten: this session's entries and any other
 * session's, deduplicated, the newest HISTORY_MAX kept. */
static void history_close(void)
{
	if (histfile[0]) {
		history_load();
		write_history(histfile);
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

/* Ctrl-C at the prompt: the line is dropped, "^C" shown after it. */
static void drop_line(void)
{
	rl_point = rl_end;
	rl_redisplay();
	fputs("^C", rl_outstream);
	fflush(rl_outstream);
	rl_free_line_state();
	rl_callback_sigcleanup();
	rl_cleanup_after_signal();
	rl_callback_handler_remove();
	fputc('\n', rl_outstream);
	fflush(rl_outstream);
}

/* Ctrl-Z and window size changes while at the prompt.  These handlers are
 * there only while a line is read: during a statement, SIGTSTP stops dps
 * as usual and SIGWINCH stays free for ncurses (the plot viewer). */
static volatile sig_atomic_t got_stop, got_winch;

static void on_prompt_signal(int sig)
{
	if (sig == SIGTSTP)
		got_stop = 1;
	else
		got_winch = 1;
}

/* Give the terminal back, stop; after fg take it again and redraw. */
static void stop_at_prompt(void)
{
	if (rl_deprep_term_function)
		rl_deprep_term_function();
	jobctl_stop();
	if (rl_prep_term_function)
		rl_prep_term_function(1);
	rl_on_new_line();
	rl_redisplay();
}

/* The signals dps answers at the prompt are blocked except inside pselect,
 * so each is either seen before waiting or ends the wait: never lost
 * between the test of the flags and the wait, never delivered while
 * readline is half-way through a key. */
static int read_line(const char *prompt, char **out)
{
	static const int sigs[] = {SIGINT, SIGHUP, SIGTERM, SIGTSTP, SIGWINCH};
	sigset_t block, old;
	sigemptyset(&block);
	for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++)
		sigaddset(&block, sigs[i]);
	sigprocmask(SIG_BLOCK, &block, &old);
	struct sigaction sa, old_tstp, old_winch;
	memset(&sa, 0, sizeof sa);
	sigemptyset(&sa.sa_mask);
	sa.sa_handler = on_prompt_signal;
	sigaction(SIGTSTP, NULL, &old_tstp);
	if (old_tstp.sa_handler != SIG_IGN)   /* no job control: Ctrl-Z stays ignored */
		sigaction(SIGTSTP, &sa, NULL);
	sigaction(SIGWINCH, &sa, &old_winch);
	got_stop = got_winch = 0;
	session_interrupt_reset();   /* a Ctrl-C that came after the last statement ended */
	have_line = got_eof = 0;
	got_line = NULL;
	static int initialized;   /* readline initializes itself at the first install */
	if (initialized)
		rl_resize_terminal();   /* the window may have changed while a statement ran */
	initialized = 1;
	rl_callback_handler_install(prompt, on_line);
	int result = -1;
	while (result < 0) {
		int fd = fileno(rl_instream);
		if (session_hangup) {
			rl_callback_handler_remove();
			result = READ_HANGUP;
			break;
		}
		if (dps_interrupt_flag) {
			session_interrupt_reset();
			drop_line();
			result = READ_INTERRUPT;
			break;
		}
		if (got_stop) {
			got_stop = 0;
			stop_at_prompt();
		}
		if (got_winch) {
			got_winch = 0;
			rl_resize_terminal();
		}
		fd_set fds;
		FD_ZERO(&fds);
		FD_SET(fd, &fds);
		int r = pselect(fd + 1, &fds, NULL, NULL, NULL, &old);
		if (r < 0 && errno == EINTR)
			continue;
		if (r < 0) {
			rl_callback_handler_remove();
			result = READ_EOF;
			break;
		}
		rl_callback_read_char();
		if (have_line)
			result = got_eof ? READ_EOF : READ_LINE;
	}
	sigaction(SIGTSTP, &old_tstp, NULL);
	sigaction(SIGWINCH, &old_winch, NULL);
	sigprocmask(SIG_SETMASK, &old, NULL);
	if (result == READ_LINE)
		*out = got_line;
	return result;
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
	if (!isatty(STDOUT_FILENO))
		rl_outstream = stderr;   /* `dps | tee log`: prompts on the terminal, results in the log */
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
		if (r == READ_HANGUP) {
			status = 128 + session_hangup;
			break;
		}
		if (r == READ_INTERRUPT) {
			free(buf);
			buf = NULL;
			len = 0;
			continue;
		}
		if (r == READ_EOF) {
			fputc('\n', rl_outstream);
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
		if (session_hangup) {
			status = 128 + session_hangup;
			break;
		}
	}
	free(buf);
	history_close();
	return status;
}
