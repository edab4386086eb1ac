/* lex.h: the tokens of the dps language and the lexer that makes them.
 * Bytes are classified the same in every locale: names are ASCII letters,
 * digits and _ (and the aliases of mu and lambda); the text is UTF-8. */
#ifndef DPS_LEX_H
#define DPS_LEX_H

#include <stddef.h>

#include "lang/diag.h"

typedef enum {
	T_EOF = 0, T_NEWLINE, T_NUM, T_STR, T_NAME,
	/* keywords */
	T_IF, T_ELSE, T_FOR, T_IN, T_WHILE, T_BREAK, T_CONTINUE, T_DEF, T_RETURN,
	T_PRINT, T_PRINTF, T_ASSERT, T_INCLUDE, T_HELP, T_QUIT, T_EXIT, T_SAVE,
	T_AND, T_OR, T_NOT, T_TRUE, T_FALSE, T_NONE,
	/* punctuation */
	T_LPAREN, T_RPAREN, T_LBRACK, T_RBRACK, T_LBRACE, T_RBRACE,
	T_COMMA, T_SEMI, T_DOT, T_COLON, T_ASSIGN,
	T_EQ, T_NE, T_LT, T_LE, T_GT, T_GE,
	T_PLUS, T_MINUS, T_STAR, T_SLASH, T_PERCENT, T_CARET,
	T_PLUS_ASSIGN, T_MINUS_ASSIGN, T_STAR_ASSIGN, T_SLASH_ASSIGN,   /* x += 1 ... */
	T_NTOKENS
} dps_tok_kind;

typedef struct {
	dps_tok_kind kind;
	dps_loc loc;
	double num;      /* T_NUM */
	char *str;       /* T_STR (unescaped) and T_NAME, NUL-terminated; the
	                  * token's own buffer, reused by the next token lexed
	                  * into it (dps_token_free releases it) */
	size_t len;      /* of str */
	size_t cap;      /* of the buffer */
} dps_token;

void dps_token_free(dps_token *t);

#define DPS_MAX_BRACKET_DEPTH 256

/* The lexer makes one token at a time, on demand: the parser keeps only a
 * few in hand, so memory does not grow with the length of a script. */
typedef struct {
	const dps_source *src;
	const char *p, *end;      /* next byte; the end of the text */
	int line, col, line_offset;
	int depth;                /* open brackets */
	char brackets[DPS_MAX_BRACKET_DEPTH];
	dps_loc opener[DPS_MAX_BRACKET_DEPTH];   /* where each stands */
	dps_tok_kind last;        /* the last token made; T_NEWLINE at the start */
	dps_loc last_loc;
	int at_end;               /* the final NEWLINE made: EOF next */
	int in_string;            /* the text ended inside a string */
	dps_error *e;
} dps_lexer;

/* Start at the beginning of src (a UTF-8 byte order mark there is skipped). */
void dps_lexer_init(dps_lexer *L, const dps_source *src, dps_error *e);
/* The next token into t: 0, or -1 with L->e set (e->incomplete when the
 * text ends inside a string or an open bracket, or after an operator).
 * The text ends with T_NEWLINE then T_EOF, T_EOF again after that. */
int dps_lex_next(dps_lexer *L, dps_token *t);

/* A statement typed a line at a time (the REPL): state carried from line
 * to line, so that each line is lexed once. */
typedef struct {
	int depth;
	char brackets[DPS_MAX_BRACKET_DEPTH];
	dps_tok_kind last;
	int in_string;
} dps_lex_state;

/* Lex one more line (text without its newline) of the statement st holds
 * (zeroed for the first).  1 when it needs more lines to be parsed (an
 * open bracket, a string open at the end, a trailing operator), 0 when it
 * may be complete or has an error (the parser then tells which: a line
 * after one that ended inside a string is that error). */
int dps_lex_line(dps_lex_state *st, const char *text, size_t len);

/* "'+'", "a number", "end of input": for messages. */
const char *dps_tok_describe(dps_tok_kind k);
/* The i-th keyword ("if", "for", ...), NULL past the last: the one list,
 * for `help if`, tab completion and dps --list-names (and so for the
 * editor and shell support files). */
const char *dps_keyword(size_t i);

#endif
