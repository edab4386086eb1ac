/* lex.c: turns source text into tokens.  Newlines end statements, except
 * inside ( or [ and after a binary operator or a comma (LANGUAGE.md). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lang/escape.h"
#include "lang/lex.h"

static const struct {
	const char *word;
	dps_tok_kind kind;
} keywords[] = {
	{"if", T_IF}, {"else", T_ELSE}, {"for", T_FOR}, {"in", T_IN}, {"while", T_WHILE},
	{"break", T_BREAK}, {"continue", T_CONTINUE}, {"def", T_DEF}, {"return", T_RETURN},
	{"print", T_PRINT}, {"printf", T_PRINTF}, {"assert", T_ASSERT},
	{"include", T_INCLUDE}, {"help", T_HELP}, {"quit", T_QUIT}, {"exit", T_EXIT},
	{"save", T_SAVE}, {"and", T_AND}, {"or", T_OR}, {"not", T_NOT},
	{"true", T_TRUE}, {"false", T_FALSE}, {"none", T_NONE},
};

static const char *const tok_names[T_NTOKENS] = {
	[T_EOF] = "end of input", [T_NEWLINE] = "end of line", [T_NUM] = "a number",
	[T_STR] = "a string", [T_NAME] = "a name",
	[T_IF] = "'if'", [T_ELSE] = "'else'", [T_FOR] = "'for'", [T_IN] = "'in'",
	[T_WHILE] = "'while'", [T_BREAK] = "'break'", [T_CONTINUE] = "'continue'",
	[T_DEF] = "'def'", [T_RETURN] = "'return'", [T_PRINT] = "'print'",
	[T_PRINTF] = "'printf'", [T_ASSERT] = "'assert'", [T_INCLUDE] = "'include'",
	[T_HELP] = "'help'", [T_QUIT] = "'quit'", [T_EXIT] = "'exit'", [T_SAVE] = "'save'",
	[T_AND] = "'and'", [T_OR] = "'or'", [T_NOT] = "'not'", [T_TRUE] = "'true'",
	[T_FALSE] = "'false'", [T_NONE] = "'none'",
	[T_LPAREN] = "'('", [T_RPAREN] = "')'", [T_LBRACK] = "'['", [T_RBRACK] = "']'",
	[T_LBRACE] = "'{'", [T_RBRACE] = "'}'", [T_COMMA] = "','", [T_SEMI] = "';'",
	[T_DOT] = "'.'", [T_COLON] = "':'", [T_ASSIGN] = "'='", [T_EQ] = "'=='",
	[T_NE] = "'!='", [T_LT] = "'<'", [T_LE] = "'<='", [T_GT] = "'>'", [T_GE] = "'>='",
	[T_PLUS] = "'+'", [T_MINUS] = "'-'", [T_STAR] = "'*'", [T_SLASH] = "'/'",
	[T_PERCENT] = "'%'", [T_CARET] = "'^'", [T_PLUS_ASSIGN] = "'+='", [T_MINUS_ASSIGN] = "'-='",
	[T_STAR_ASSIGN] = "'*='", [T_SLASH_ASSIGN] = "'/='",
};

const char *dps_tok_describe(dps_tok_kind k)
{
	return (k >= 0 && k < T_NTOKENS && tok_names[k]) ? tok_names[k] : "a token";
}

const char *dps_keyword(size_t i)
{
	return i < sizeof keywords / sizeof keywords[0] ? keywords[i].word : NULL;
}

/* ASCII only: <ctype.h> follows the locale, where 0xE4 may be a letter. */
static int is_digit(int c) { return c >= '0' && c <= '9'; }
static int is_alpha(int c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
static int is_name_char(int c) { return is_alpha(c) || is_digit(c) || c == '_'; }
static int is_print(int c) { return c >= 0x20 && c < 0x7f; }

static dps_loc here(const dps_lexer *L)
{
	return (dps_loc){L->src, L->line, L->col, L->line_offset};
}

static void advance(dps_lexer *L, int bytes)
{
	for (int i = 0; i < bytes; i++) {
		if (*L->p == '\n') {
			L->line++;
			L->col = 1;
			L->line_offset = (int)(L->p + 1 - L->src->text);
		} else if (((unsigned char)*L->p & 0xC0) != 0x80) {
			L->col++;
		}
		L->p++;
	}
}

/* Room for n bytes and a NUL in t's own buffer. */
static int reserve(dps_lexer *L, dps_token *t, size_t n)
{
	if (n + 1 <= t->cap)
		return 0;
	size_t cap = t->cap ? t->cap : 32;
	while (cap < n + 1)
		cap *= 2;
	char *ns = realloc(t->str, cap);
	if (!ns) {
		dps_error_set(L->e, t->loc, "out of memory");
		return -1;
	}
	t->str = ns;
	t->cap = cap;
	return 0;
}

/* Store len bytes as t's text. */
static int set_text(dps_lexer *L, dps_token *t, const char *s, size_t len)
{
	if (reserve(L, t, len))
		return -1;
	memcpy(t->str, s, len);
	t->str[len] = '\0';
	t->len = len;
	return 0;
}

static int make(dps_lexer *L, dps_token *t, dps_tok_kind k, dps_loc loc)
{
	t->kind = k;
	t->loc = loc;
	t->len = 0;
	L->last = k;
	L->last_loc = loc;
	return 0;
}

void dps_token_free(dps_token *t)
{
	free(t->str);
	memset(t, 0, sizeof *t);
}

/* A newline after one of these continues the statement. */
static int continues_line(dps_tok_kind k)
{
	switch (k) {
	case T_COMMA: case T_ASSIGN: case T_COLON: case T_EQ: case T_NE: case T_LT:
	case T_LE: case T_GT: case T_GE: case T_PLUS: case T_MINUS: case T_STAR:
	case T_SLASH: case T_PERCENT: case T_CARET: case T_AND: case T_OR: case T_NOT:
	case T_PLUS_ASSIGN: case T_MINUS_ASSIGN: case T_STAR_ASSIGN: case T_SLASH_ASSIGN:
		return 1;
	default:
		return 0;
	}
}

static int lex_number(dps_lexer *L, dps_token *t)
{
	dps_loc loc = here(L);
	const char *s = L->p;
	const char *q = s;
	while (is_digit((unsigned char)*q))
		q++;
	if (*q == '.') {
		q++;
		while (is_digit((unsigned char)*q))
			q++;
	}
	if (*q == 'e' || *q == 'E') {
		const char *r = q + 1;
		if (*r == '+' || *r == '-')
			r++;
		if (is_digit((unsigned char)*r)) {
			while (is_digit((unsigned char)*r))
				r++;
			q = r;
		} else {
			dps_error_set(L->e, loc, "malformed number: exponent has no digits");
			return -1;
		}
	}
	if (is_alpha((unsigned char)*q) || *q == '_') {
		dps_error_set(L->e, loc, "malformed number: '%c' after the digits", *q);
		return -1;
	}
	char buf[128];
	size_t n = (size_t)(q - s);
	if (n >= sizeof buf) {
		dps_error_set(L->e, loc, "number too long");
		return -1;
	}
	memcpy(buf, s, n);
	buf[n] = '\0';
	advance(L, (int)n);
	make(L, t, T_NUM, loc);
	t->num = strtod(buf, NULL);   /* LC_NUMERIC is always "C" */
	return 0;
}

static int lex_string(dps_lexer *L, dps_token *t)
{
	dps_loc loc = here(L);
	advance(L, 1);
	t->loc = loc;
	t->len = 0;
	if (set_text(L, t, "", 0))
		return -1;
	for (;;) {
		unsigned char c = (unsigned char)*L->p;
		if (L->p == L->end) {
			dps_error_set(L->e, loc, "unterminated string");
			L->e->incomplete = 1;
			L->in_string = 1;
			return -1;
		}
		if (c == '\0') {
			dps_error_set(L->e, here(L), "NUL byte in source");
			return -1;
		}
		if (c == '\n') {
			dps_error_set(L->e, loc, "unterminated string (a string ends on its line)");
			return -1;
		}
		if (c == '"')
			break;
		char out = (char)c;
		int len = 1;
		if (c == '\\') {
			dps_loc eloc = here(L);
			switch (L->p + 1 < L->end ? L->p[1] : '\0') {
			case 'n': out = '\n'; break;
			case 't': out = '\t'; break;
			case '"': out = '"'; break;
			case '\\': out = '\\'; break;
			default:
				dps_error_set(L->e, eloc, "unknown escape '\\%c' in string (use \\n \\t \\\" \\\\)",
				              L->p + 1 < L->end && is_print((unsigned char)L->p[1]) ? L->p[1] : ' ');
				return -1;
			}
			len = 2;
		} else if (c >= 0x80) {
			len = dps_utf8_len((const unsigned char *)L->p, (const unsigned char *)L->end);
			if (len == 0) {
				dps_error_set(L->e, here(L), "invalid UTF-8 in string");
				return -1;
			}
		}
		if (reserve(L, t, t->len + (size_t)len))
			return -1;
		if (c == '\\' || c < 0x80)
			t->str[t->len++] = out;
		else
			for (int i = 0; i < len; i++)
				t->str[t->len++] = L->p[i];
		t->str[t->len] = '\0';
		advance(L, len);
	}
	advance(L, 1);
	t->kind = T_STR;
	L->last = T_STR;
	L->last_loc = loc;
	return 0;
}

/* The name characters at p: 1 for ASCII, 2 for an alias (alias set), 0 when
 * p does not continue a name. */
static int name_char(const dps_lexer *L, const unsigned char *p, const char **alias)
{
	*alias = NULL;
	if (is_name_char(*p))
		return 1;
	if ((const char *)p + 1 >= L->end)
		return 0;
	if (p[0] == 0xCE && p[1] == 0xBC)   /* μ U+03BC */
		*alias = "mu";
	else if (p[0] == 0xC2 && p[1] == 0xB5)   /* µ U+00B5 micro sign */
		*alias = "mu";
	else if (p[0] == 0xCE && p[1] == 0xBB)   /* λ U+03BB */
		*alias = "lambda";
	return *alias ? 2 : 0;
}

static int lex_name(dps_lexer *L, dps_token *t)
{
	dps_loc loc = here(L);
	char buf[256];
	size_t n = 0;
	for (;;) {
		const char *alias;
		int len = L->p < L->end ? name_char(L, (const unsigned char *)L->p, &alias) : 0;
		if (!len)
			break;
		size_t add = alias ? strlen(alias) : 1;
		if (n + add >= sizeof buf) {
			dps_error_set(L->e, loc, "name too long (at most %d characters)", (int)sizeof buf - 1);
			return -1;
		}
		if (alias)
			memcpy(buf + n, alias, add);
		else
			buf[n] = *L->p;
		n += add;
		advance(L, len);
	}
	buf[n] = '\0';
	for (size_t i = 0; i < sizeof keywords / sizeof keywords[0]; i++)
		if (keywords[i].word[0] == buf[0] && strcmp(buf, keywords[i].word) == 0)
			return make(L, t, keywords[i].kind, loc);
	make(L, t, T_NAME, loc);
	return set_text(L, t, buf, n);
}

static int open_bracket(dps_lexer *L, char c, dps_loc loc)
{
	if (L->depth >= DPS_MAX_BRACKET_DEPTH) {
		dps_error_set(L->e, loc, "brackets nested too deeply (at most %d)", DPS_MAX_BRACKET_DEPTH);
		return -1;
	}
	L->opener[L->depth] = loc;
	L->brackets[L->depth++] = c;
	return 0;
}

static int close_bracket(dps_lexer *L, char c, dps_loc loc)
{
	char want = c == ')' ? '(' : c == ']' ? '[' : '{';
	if (L->depth == 0 || L->brackets[L->depth - 1] != want) {
		dps_error_set(L->e, loc, "unmatched '%c'", c);
		return -1;
	}
	L->depth--;
	return 0;
}

void dps_lexer_init(dps_lexer *L, const dps_source *src, dps_error *e)
{
	memset(L, 0, sizeof *L);
	L->src = src;
	L->p = src->text;
	L->end = src->text + src->len;
	L->line = L->col = 1;
	L->last = T_NEWLINE;
	L->e = e;
	/* a byte order mark, as some editors write: not part of the script */
	if (src->len >= 3 && memcmp(src->text, "\xEF\xBB\xBF", 3) == 0)
		L->p += 3;
}

/* The end of the text: an open bracket or a trailing operator means the
 * statement goes on (the REPL asks for another line). */
static int lex_end(dps_lexer *L, dps_token *t)
{
	if (L->at_end)
		return make(L, t, T_EOF, here(L));
	if (L->depth > 0) {
		dps_error_set(L->e, L->opener[L->depth - 1], "'%c' is never closed", L->brackets[L->depth - 1]);
		L->e->incomplete = 1;
		return -1;
	}
	if (continues_line(L->last) && L->last_loc.src) {
		dps_error_set(L->e, L->last_loc, "the statement ends after %s", dps_tok_describe(L->last));
		L->e->incomplete = 1;
		return -1;
	}
	L->at_end = 1;
	return make(L, t, T_NEWLINE, here(L));
}

int dps_lex_next(dps_lexer *L, dps_token *t)
{
	while (L->p < L->end) {
		unsigned char c = (unsigned char)*L->p;
		dps_loc loc = here(L);
		if (c == '\0') {
			dps_error_set(L->e, loc, "NUL byte in source");
			return -1;
		}
		if (c == ' ' || c == '\t' || c == '\r') {
			advance(L, 1);
			continue;
		}
		if (c == '#') {
			while (L->p < L->end && *L->p != '\n')
				advance(L, 1);
			continue;
		}
		size_t left = (size_t)(L->end - L->p);
		if (c == '\\' && left > 1 && (L->p[1] == '\n' || (L->p[1] == '\r' && left > 2 && L->p[2] == '\n'))) {
			advance(L, L->p[1] == '\n' ? 2 : 3);   /* explicit line continuation */
			continue;
		}
		if (c == '\n') {
			int in_parens = L->depth > 0 && L->brackets[L->depth - 1] != '{';
			dps_tok_kind k = L->last;
			advance(L, 1);
			if (!in_parens && !continues_line(k) && k != T_NEWLINE && k != T_LBRACE)
				return make(L, t, T_NEWLINE, loc);
			continue;
		}
		unsigned char c1 = left > 1 ? (unsigned char)L->p[1] : 0;
		if (is_digit(c) || (c == '.' && is_digit(c1) && L->last != T_NAME && L->last != T_RPAREN
		                    && L->last != T_RBRACK))
			return lex_number(L, t);
		if (c == '"')
			return lex_string(L, t);
		const char *alias;
		if (is_alpha(c) || c == '_' || name_char(L, (const unsigned char *)L->p, &alias) == 2)
			return lex_name(L, t);
		dps_tok_kind k = T_EOF;
		int len = 1;
		switch (c) {
		case '(': k = T_LPAREN; break;
		case ')': k = T_RPAREN; break;
		case '[': k = T_LBRACK; break;
		case ']': k = T_RBRACK; break;
		case '{': k = T_LBRACE; break;
		case '}': k = T_RBRACE; break;
		case ',': k = T_COMMA; break;
		case ';': k = T_SEMI; break;
		case '.': k = T_DOT; break;
		case ':': k = T_COLON; break;
		/* x += 1 and friends; ** is ^, as in Python and gnuplot */
		case '+': k = c1 == '=' ? (len = 2, T_PLUS_ASSIGN) : T_PLUS; break;
		case '-': k = c1 == '=' ? (len = 2, T_MINUS_ASSIGN) : T_MINUS; break;
		case '*':
			k = c1 == '=' ? (len = 2, T_STAR_ASSIGN) : c1 == '*' ? (len = 2, T_CARET) : T_STAR;
			break;
		case '/': k = c1 == '=' ? (len = 2, T_SLASH_ASSIGN) : T_SLASH; break;
		case '%': k = T_PERCENT; break;
		case '^': k = T_CARET; break;
		case '=': k = c1 == '=' ? (len = 2, T_EQ) : T_ASSIGN; break;
		case '!':
			if (c1 == '=') {
				k = T_NE;
				len = 2;
			}
			break;
		case '<': k = c1 == '=' ? (len = 2, T_LE) : T_LT; break;
		case '>': k = c1 == '=' ? (len = 2, T_GE) : T_GT; break;
		default: break;
		}
		if (k == T_EOF) {
			int ul = dps_utf8_len((const unsigned char *)L->p, (const unsigned char *)L->end);
			if (ul == 0)
				dps_error_set(L->e, loc, "invalid UTF-8 byte 0x%02x in source", c);
			else if (c >= 0x80)
				dps_error_set(L->e, loc, "unexpected character '%.*s'", ul, L->p);
			else if (c == '!')
				dps_error_set(L->e, loc, "unexpected character '!' (use 'not' or '!=')");
			else if (is_print(c))
				dps_error_set(L->e, loc, "unexpected character '%c'", c);
			else
				dps_error_set(L->e, loc, "unexpected control character 0x%02x", c);
			return -1;
		}
		if ((k == T_LPAREN || k == T_LBRACK || k == T_LBRACE) && open_bracket(L, (char)c, loc))
			return -1;
		if ((k == T_RPAREN || k == T_RBRACK || k == T_RBRACE) && close_bracket(L, (char)c, loc))
			return -1;
		advance(L, len);
		return make(L, t, k, loc);
	}
	return lex_end(L, t);
}

int dps_lex_line(dps_lex_state *st, const char *text, size_t len)
{
	if (st->in_string)
		return 0;
	dps_source src = {.name = "", .text = (char *)text, .len = len};
	dps_error e = {0};
	dps_lexer L;
	dps_lexer_init(&L, &src, &e);
	L.depth = st->depth;
	memcpy(L.brackets, st->brackets, sizeof L.brackets);
	L.last = st->last == T_EOF ? T_NEWLINE : st->last;   /* zeroed: the first line */
	if (L.last != T_NEWLINE)
		L.last_loc = (dps_loc){&src, 1, 1, 0};   /* an operator that ended the line before */
	dps_token t = {0};
	while (dps_lex_next(&L, &t) == 0 && !L.at_end)
		;
	dps_token_free(&t);
	st->depth = L.depth;
	memcpy(st->brackets, L.brackets, sizeof st->brackets);
	st->last = L.last;
	st->in_string = L.in_string;
	return e.incomplete;
}
