/* lex.h: the tokens of the dps language and the lexer that makes them. */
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
	T_NTOKENS
} dps_tok_kind;

typedef struct {
	dps_tok_kind kind;
	dps_loc loc;
	double num;      /* T_NUM */
	char *str;       /* T_STR (unescaped) and T_NAME; owned by the token list */
	size_t len;      /* of str */
} dps_token;

typedef struct {
	dps_token *tok;
	size_t n, cap;
} dps_tokens;

/* Tokenize a whole source.  0 on success; -1 with e set (e->incomplete when
 * the text ends inside a string or an open bracket). */
int dps_lex(const dps_source *src, dps_tokens *out, dps_error *e);
void dps_tokens_free(dps_tokens *t);
/* "'+'", "a number", "end of input": for messages. */
const char *dps_tok_describe(dps_tok_kind k);
/* The i-th keyword ("if", "for", ...), NULL past the last: the one list,
 * for dps --list-names and so for the editor and shell support files. */
const char *dps_keyword(size_t i);

#endif
