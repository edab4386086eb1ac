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
#include "lang/escape.h"
#include "lang/interp.h"
#include "lang/lex.h"
#include "ui/complete.h"
#include "ui/jobctl.h"
#include "ui/progress.h"
#include "ui/repl.h"
#include "ui/session.h"

#define HISTORY_MAX 1000
#define PROMPT2 "...> "

static char histfile[4096];
/* --no-warnings also silences what is said about the history file */
static int history_quiet;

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
/* The history file cannot be used (a directory, /dev/full, a path below a
 * file): said once, and the session's history is kept in memory only. */
static void history_unusable(int err)
{
	char shown[300];
	dps_escape(shown, sizeof shown, histfile, strlen(histfile));
	if (!history_quiet)
		fprintf(stderr, "dps: warning: cannot use the history file '%s': %s (this session's history will "
		        "not be saved)\n", shown, strerror(err));
	histfile[0] = '\0';
}

/* append_history needs the file to exist: made 0600 when it does not (at
 * the start, or when something removed it since). */
static void history_create(void)
{
	if (!histfile[0])
		return;
	int fd = open(histfile, O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0600);
	if (fd < 0)
		history_unusable(errno);
	else
		close(fd);
}

/* A device (DPS_HISTFILE=/dev/null) is written to but has nothing to read:
 * readline refuses to read anything but a regular file. */
static void history_load(void)
{
	clear_history();
	struct stat st;
	int err = histfile[0] && (stat(histfile, &st) != 0 || S_ISREG(st.st_mode)) ? read_history(histfile) : 0;
	if (err && err != ENOENT)
		history_unusable(err);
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
	else {
		histfile[0] = '\0';
		if (!history_quiet)
			fputs("dps: warning: no history file: DPS_HISTFILE, XDG_STATE_HOME and HOME are all unset "
		      "(this session's history will not be saved)\n", stderr);
	}
	using_history();
	stifle_history(HISTORY_MAX);
	/* with these, a file that begins with a "#TIME" line reads as
	 * multi-line entries; an older file of plain lines still reads */
	history_comment_char = '#';
	history_write_timestamps = 1;
	if (histfile[0]) {
		make_parent_dirs(histfile);
		history_create();
	}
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
	history_create();
	int err = histfile[0] ? append_history(1, histfile) : 0;
	if (err)
		history_unusable(err);
}

/* At the end the file is rewritten: this session's entries and any other
 * session's, deduplicated, the newest HISTORY_MAX kept. */
static void history_close(void)
{
	if (histfile[0]) {
		history_load();
		int err = histfile[0] ? write_history(histfile) : 0;
		if (err)
			history_unusable(err);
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
	/* the window may have changed while a statement ran: its size read
	 * again, without rl_resize_terminal's redisplay, which writes the old
	 * prompt once more where a terminal cannot erase it (TERM=dumb showed
	 * "dps> dps>") */
	if (initialized)
		rl_reset_screen_size();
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

/* The lines of the statement being typed, joined by newlines. */
typedef struct {
	char *s;
	size_t len, cap;
	dps_lex_state lex;   /* the lexer's state at its end */
} pending;

static int append(pending *p, const char *line)
{
	size_t n = strlen(line);
	if (p->len + n + 2 > p->cap) {
		size_t cap = p->cap ? p->cap : 256;
		while (cap < p->len + n + 2)
			cap *= 2;
		char *ns = realloc(p->s, cap);
		if (!ns)
			return -1;
		p->s = ns;
		p->cap = cap;
	}
	if (p->len)
		p->s[p->len++] = '\n';
	memcpy(p->s + p->len, line, n + 1);
	p->len += n;
	return 0;
}

static void pending_clear(pending *p)
{
	free(p->s);
	memset(p, 0, sizeof *p);
}

/* The statement typed so far, parsed once its lines may be complete: each
 * line is lexed once, with the state of those before it, and the whole
 * parsed only when the lexer sees it closed, so that pasting a long
 * statement a line at a time costs its length, not its length squared.
 * The parse is the one that runs: 1 when more lines could complete the
 * statement (nothing kept); 0 with *src and either *prog or, after a
 * syntax error, *prog NULL and e set; -1 when out of memory. */
static int parse_typed(pending *p, const char *line, dps_source **src, dps_program **prog, dps_error *e)
{
	if (dps_lex_line(&p->lex, line, strlen(line)))
		return 1;
	*prog = NULL;
	if (!(*src = dps_source_new("<stdin>", NULL, p->s, p->len)))
		return -1;
	if (dps_program_parse(*src, e, prog) && e->incomplete) {
		dps_source_unref(*src);
		dps_sources_collect();
		return 1;
	}
	return 0;
}

/* A rod ratio as the prompt and banner show it: 4 digits (a reminder of
 * what the next command computes for, not the value), "?" when it is not
 * a number; 0 when it is exactly the default, 1. */
static int rod_text(dps_interp *in, const char *name, char *buf, size_t size)
{
	value v;
	if (dps_get_var(in, name, &v) != 0 || v.kind != V_NUM) {
		snprintf(buf, size, "?");
		return 1;
	}
	snprintf(buf, size, "%.4g", v.num);
	return v.num != 1;
}

/* "dps> ", with each rod ratio that is not its default 1 (the paper's
 * first rods): "dps lambda=1.333> ", "dps mu=0.5 lambda=2> ". */
static void make_prompt(dps_interp *in, char *buf, size_t size)
{
	char mu[32], lambda[32];
	int show_mu = rod_text(in, "mu", mu, sizeof mu);
	int show_lambda = rod_text(in, "lambda", lambda, sizeof lambda);
	snprintf(buf, size, "dps%s%s%s%s> ", show_mu ? " mu=" : "", show_mu ? mu : "",
	         show_lambda ? " lambda=" : "", show_lambda ? lambda : "");
}

static int blank(const char *s)
{
	return s[strspn(s, " \t\r\n")] == '\0';
}

void repl_run(dps_interp *in, int quiet)
{
	in->interactive = 1;
	rl_readline_name = "dps";
	rl_change_environment = 0;   /* keep LINES/COLUMNS out of the environment (ncurses reads them) */
	if (!isatty(STDOUT_FILENO))
		rl_outstream = stderr;   /* `dps | tee log`: prompts on the terminal, results in the log */
	complete_install(in);
	history_quiet = in->warnings == DPS_WARN_SILENT;
	history_open();
	if (!quiet) {
		char mu[32], lambda[32];
		rod_text(in, "mu", mu, sizeof mu);
		rod_text(in, "lambda", lambda, sizeof lambda);
		printf("%s: normal modes of a double pendulum, mu = %s, lambda = %s.\n"
		       "Type help for the commands, quit to leave.\n", PACKAGE_STRING, mu, lambda);
	}
	pending stmt = {0};
	for (;;) {
		char *line = NULL, prompt[96];
		make_prompt(in, prompt, sizeof prompt);
		int r = read_line(stmt.len ? PROMPT2 : prompt, &line);
		if (r == READ_HANGUP)
			break;
		if (r == READ_INTERRUPT) {
			pending_clear(&stmt);
			continue;
		}
		if (r == READ_EOF) {
			fputc('\n', rl_outstream);
			break;
		}
		if (append(&stmt, line)) {
			free(line);
			fputs("dps: out of memory\n", stderr);
			break;
		}
		if (blank(stmt.s)) {
			free(line);
			pending_clear(&stmt);
			continue;
		}
		dps_source *src = NULL;
		dps_program *prog;
		dps_error syntax = {0};
		int more = parse_typed(&stmt, line, &src, &prog, &syntax);
		free(line);
		if (more < 0) {
			fputs("dps: out of memory\n", stderr);
			break;
		}
		if (more)
			continue;   /* an open bracket or string, an unfinished if: read another line */
		history_remember(stmt.s);
		pending_clear(&stmt);
		session_interrupt_reset();
		if (!prog)
			in->err = syntax;
		int failed = !prog || dps_program_run(in, prog);
		progress_clear();   /* a command that stopped part way leaves no bar behind */
		if (failed) {
			fflush(stdout);
			dps_error_print(stderr, &in->err);
		}
		/* what the statement did not keep (a def keeps its tree and text) */
		dps_program_free(prog);
		dps_source_unref(src);
		dps_sources_collect();
		fflush(stdout);
		if (in->quit || session_hangup)
			break;
	}
	pending_clear(&stmt);
	history_close();
}
