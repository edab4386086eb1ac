/* complete.c: tab completion from the one built-in table: the first word
 * of a statement completes to commands, functions, keywords and variables;
 * after a command, to its argument names (`nnm mo` -> `mode=`); after help,
 * to topics; inside a string, to file names. */
#include <stdlib.h>
#include <string.h>

#include <readline/readline.h>

#include "lang/command.h"
#include "lang/help.h"
#include "lang/lex.h"
#include "ui/complete.h"

static dps_interp *interp;

/* The candidates of one completion, gathered up front: only those that
 * complete the word typed.  Readline sorts them and drops duplicates
 * (rl_ignore_completion_duplicates), in n log n: Tab among 100000
 * variables answers at once. */
static struct {
	char **v;
	size_t n, cap;
	size_t next;
	const char *word;
	size_t word_len;
} cand;

static void cand_clear(void)
{
	for (size_t i = 0; i < cand.n; i++)
		free(cand.v[i]);
	cand.n = cand.next = 0;
}

static void cand_add(const char *s, const char *suffix)
{
	if (strncmp(s, cand.word, cand.word_len) != 0)
		return;
	if (cand.n == cand.cap) {
		size_t cap = cand.cap ? 2 * cand.cap : 64;
		char **nv = realloc(cand.v, cap * sizeof *nv);
		if (!nv)
			return;
		cand.v = nv;
		cand.cap = cap;
	}
	size_t a = strlen(s), b = strlen(suffix);
	char *p = malloc(a + b + 1);
	if (!p)
		return;
	memcpy(p, s, a);
	memcpy(p + a, suffix, b + 1);
	cand.v[cand.n++] = p;
}

static void add_var(const char *name, void *ud)
{
	(void)ud;
	cand_add(name, "");
}

static void add_builtins(int commands_only)
{
	for (size_t g = 0; dps_builtin_groups[g]; g++)
		for (const dps_builtin *b = dps_builtin_groups[g]; b->name; b++)
			if (!commands_only || b->is_command)
				cand_add(b->name, "");
}

static char *generator(const char *text, int state)
{
	(void)text, (void)state;
	return cand.next < cand.n ? strdup(cand.v[cand.next++]) : NULL;
}

/* The first word of the statement that the cursor is in, or "" */
static void statement_head(int start, char *head, size_t n)
{
	int s = start;
	while (s > 0 && !strchr(";{}\n", rl_line_buffer[s - 1]))
		s--;
	while (rl_line_buffer[s] == ' ' || rl_line_buffer[s] == '\t')
		s++;
	size_t k = 0;
	while (s < start && k + 1 < n && (rl_line_buffer[s] == '_' || (rl_line_buffer[s] >= 'a' && rl_line_buffer[s] <= 'z')
	                                  || (rl_line_buffer[s] >= 'A' && rl_line_buffer[s] <= 'Z')
	                                  || (rl_line_buffer[s] >= '0' && rl_line_buffer[s] <= '9')))
		head[k++] = rl_line_buffer[s++];
	head[k] = '\0';
	/* the head is only a head when something follows it before the cursor */
	if (s >= start)
		head[0] = '\0';
}

static char **complete(const char *text, int start, int end)
{
	(void)end;
	rl_attempted_completion_over = 1;
	int quotes = 0;
	for (int i = 0; i < start; i++)
		if (rl_line_buffer[i] == '"' && (i == 0 || rl_line_buffer[i - 1] != '\\'))
			quotes++;
	if (quotes % 2 == 1) {
		rl_completion_append_character = '\0';
		return rl_completion_matches(text, rl_filename_completion_function);
	}
	cand_clear();
	cand.word = text;
	cand.word_len = strlen(text);
	char head[64];
	statement_head(start, head, sizeof head);
	rl_completion_append_character = ' ';
	if (strcmp(head, "help") == 0) {
		add_builtins(0);
		for (size_t i = 0; dps_help_topic(i); i++)
			cand_add(dps_help_topic(i), "");
		for (size_t i = 0; dps_keyword(i); i++)
			cand_add(dps_keyword(i), "");
	} else if (head[0] && dps_command_find(head)) {
		const dps_builtin *b = dps_command_find(head);
		for (int i = 0; i < b->nparams; i++)
			cand_add(b->params[i].name, "=");
		rl_completion_append_character = '\0';
		dps_each_var(interp, add_var, NULL);
	} else {
		if (!head[0]) {
			for (size_t i = 0; dps_keyword(i); i++)
				cand_add(dps_keyword(i), "");
		}
		add_builtins(0);
		dps_each_var(interp, add_var, NULL);
	}
	return rl_completion_matches(text, generator);
}

void complete_install(dps_interp *in)
{
	interp = in;
	rl_attempted_completion_function = complete;
	rl_completer_word_break_characters = " \t\n\"=(),;[]{}+-*/^:<>%";
	rl_completer_quote_characters = "\"";
}
