/* lex.c: turns source text into tokens.  Newlines end statements, except
 * inside ( or [ and after a binary operator or a comma (LANGUAGE.md). */
#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lang/lex.h"

#define MAX_BRACKET_DEPTH 256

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
	[T_PERCENT] = "'%'", [T_CARET] = "'^'",
};

const char *dps_tok_describe(dps_tok_kind k)
{
	return (k >= 0 && k < T_NTOKENS && tok_names[k]) ? tok_names[k] : "a token";
}

const char *dps_keyword(size_t i)
{
	return i < sizeof keywords / sizeof keywords[0] ? keywords[i].word : NULL;
}

typedef struct {
	const dps_source *src;
	const char *p;        /* next byte */
	int line, col, line_offset;
	char brackets[MAX_BRACKET_DEPTH];
	size_t opener[MAX_BRACKET_DEPTH];   /* token index of each open bracket */
	int depth;
	dps_tokens *out;
	dps_error *e;
} lexer;

static dps_loc here(const lexer *L)
{
	return (dps_loc){L->src, L->line, L->col, L->line_offset};
}

/* Length of the UTF-8 sequence at p, or 0 when it is not valid UTF-8. */
static int utf8_len(const unsigned char *p)
{
	if (p[0] < 0x80)
		return 1;
	int n = (p[0] & 0xE0) == 0xC0 ? 2 : (p[0] & 0xF0) == 0xE0 ? 3 : (p[0] & 0xF8) == 0xF0 ? 4 : 0;
	if (n == 0 || (n == 2 && p[0] < 0xC2))
		return 0;
	for (int i = 1; i < n; i++)
		if ((p[i] & 0xC0) != 0x80)
			return 0;
	return n;
}

static void advance(lexer *L, int bytes)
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

static int push(lexer *L, dps_tok_kind k, dps_loc loc, double num, const char *s, size_t len)
{
	dps_tokens *t = L->out;
	if (t->n == t->cap) {
		size_t cap = t->cap ? 2 * t->cap : 256;
		dps_token *nt = realloc(t->tok, cap * sizeof *nt);
		if (!nt) {
			dps_error_set(L->e, loc, "out of memory");
			return -1;
		}
		t->tok = nt;
		t->cap = cap;
	}
	dps_token *tk = &t->tok[t->n];
	memset(tk, 0, sizeof *tk);
	tk->kind = k;
	tk->loc = loc;
	tk->num = num;
	if (s) {
		tk->str = malloc(len + 1);
		if (!tk->str) {
			dps_error_set(L->e, loc, "out of memory");
			return -1;
		}
		memcpy(tk->str, s, len);
		tk->str[len] = '\0';
		tk->len = len;
	}
	t->n++;
	return 0;
}

static dps_tok_kind last_kind(const lexer *L)
{
	return L->out->n ? L->out->tok[L->out->n - 1].kind : T_NEWLINE;
}

/* A newline after one of these continues the statement. */
static int continues_line(dps_tok_kind k)
{
	switch (k) {
	case T_COMMA: case T_ASSIGN: case T_COLON: case T_EQ: case T_NE: case T_LT:
	case T_LE: case T_GT: case T_GE: case T_PLUS: case T_MINUS: case T_STAR:
	case T_SLASH: case T_PERCENT: case T_CARET: case T_AND: case T_OR: case T_NOT:
		return 1;
	default:
		return 0;
	}
}

static int lex_number(lexer *L)
{
	dps_loc loc = here(L);
	const char *s = L->p;
	const char *q = s;
	while (isdigit((unsigned char)*q))
		q++;
	if (*q == '.') {
		q++;
		while (isdigit((unsigned char)*q))
			q++;
	}
	if (*q == 'e' || *q == 'E') {
		const char *r = q + 1;
		if (*r == '+' || *r == '-')
			r++;
		if (isdigit((unsigned char)*r)) {
			while (isdigit((unsigned char)*r))
				r++;
			q = r;
		} else {
			dps_error_set(L->e, loc, "malformed number: exponent has no digits");
			return -1;
		}
	}
	if (isalpha((unsigned char)*q) || *q == '_') {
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
	double v = strtod(buf, NULL);   /* LC_NUMERIC is always "C" */
	advance(L, (int)n);
	return push(L, T_NUM, loc, v, NULL, 0);
}

static int lex_string(lexer *L)
{
	dps_loc loc = here(L);
	advance(L, 1);
	size_t cap = 64, n = 0;
	char *buf = malloc(cap);
	if (!buf) {
		dps_error_set(L->e, loc, "out of memory");
		return -1;
	}
	for (;;) {
		unsigned char c = (unsigned char)*L->p;
		if (c == '\0' && L->p == L->src->text + L->src->len) {
			free(buf);
			dps_error_set(L->e, loc, "unterminated string");
			L->e->incomplete = 1;
			return -1;
		}
		if (c == '\0') {
			free(buf);
			dps_error_set(L->e, here(L), "NUL byte in source");
			return -1;
		}
		if (c == '\n') {
			free(buf);
			dps_error_set(L->e, loc, "unterminated string (a string ends on its line)");
			return -1;
		}
		if (c == '"')
			break;
		char out = (char)c;
		int len = 1;
		if (c == '\\') {
			dps_loc eloc = here(L);
			switch (L->p[1]) {
			case 'n': out = '\n'; break;
			case 't': out = '\t'; break;
			case '"': out = '"'; break;
			case '\\': out = '\\'; break;
			default:
				free(buf);
				dps_error_set(L->e, eloc, "unknown escape '\\%c' in string (use \\n \\t \\\" \\\\)",
				              L->p[1] ? L->p[1] : ' ');
				return -1;
			}
			len = 2;
		} else if (c >= 0x80) {
			len = utf8_len((const unsigned char *)L->p);
			if (len == 0) {
				free(buf);
				dps_error_set(L->e, here(L), "invalid UTF-8 in string");
				return -1;
			}
		}
		if (n + 4 >= cap) {
			char *nb = realloc(buf, cap *= 2);
			if (!nb) {
				free(buf);
				dps_error_set(L->e, loc, "out of memory");
				return -1;
			}
			buf = nb;
		}
		if (c == '\\' || c < 0x80)
			buf[n++] = out;
		else
			for (int i = 0; i < len; i++)
				buf[n++] = L->p[i];
		advance(L, len);
	}
	advance(L, 1);
	int rc = push(L, T_STR, loc, 0, buf, n);
	free(buf);
	return rc;
}

static int lex_name(lexer *L)
{
	dps_loc loc = here(L);
	char buf[256];
	size_t n = 0;
	for (;;) {
		const unsigned char *p = (const unsigned char *)L->p;
		const char *alias = NULL;
		int len = 0;
		if (isalnum(*p) || *p == '_') {
			len = 1;
		} else if (p[0] == 0xCE && p[1] == 0xBC) {   /* μ U+03BC */
			alias = "mu", len = 2;
		} else if (p[0] == 0xC2 && p[1] == 0xB5) {   /* µ U+00B5 micro sign */
			alias = "mu", len = 2;
		} else if (p[0] == 0xCE && p[1] == 0xBB) {   /* λ U+03BB */
			alias = "lambda", len = 2;
		} else {
			break;
		}
		size_t add = alias ? strlen(alias) : 1;
		if (n + add >= sizeof buf) {
			dps_error_set(L->e, loc, "name too long (at most %d characters)", (int)sizeof buf - 1);
			return -1;
		}
		if (alias)
			memcpy(buf + n, alias, add);
		else
			buf[n] = (char)*p;
		n += add;
		advance(L, len);
	}
	buf[n] = '\0';
	for (size_t i = 0; i < sizeof keywords / sizeof keywords[0]; i++)
		if (strcmp(buf, keywords[i].word) == 0)
			return push(L, keywords[i].kind, loc, 0, NULL, 0);
	return push(L, T_NAME, loc, 0, buf, n);
}

static int open_bracket(lexer *L, char c, dps_loc loc)
{
	if (L->depth >= MAX_BRACKET_DEPTH) {
		dps_error_set(L->e, loc, "brackets nested too deeply (at most %d)", MAX_BRACKET_DEPTH);
		return -1;
	}
	L->opener[L->depth] = L->out->n;
	L->brackets[L->depth++] = c;
	return 0;
}

static int close_bracket(lexer *L, char c, dps_loc loc)
{
	char want = c == ')' ? '(' : c == ']' ? '[' : '{';
	if (L->depth == 0 || L->brackets[L->depth - 1] != want) {
		dps_error_set(L->e, loc, "unmatched '%c'", c);
		return -1;
	}
	L->depth--;
	return 0;
}

int dps_lex(const dps_source *src, dps_tokens *out, dps_error *e)
{
	lexer L = {.src = src, .p = src->text, .line = 1, .col = 1, .out = out, .e = e};
	memset(out, 0, sizeof *out);
	const char *end = src->text + src->len;
	while (L.p < end) {
		unsigned char c = (unsigned char)*L.p;
		dps_loc loc = here(&L);
		if (c == '\0') {
			dps_error_set(e, loc, "NUL byte in source");
			return -1;
		}
		if (c == ' ' || c == '\t' || c == '\r') {
			advance(&L, 1);
			continue;
		}
		if (c == '#') {
			while (L.p < end && *L.p != '\n')
				advance(&L, 1);
			continue;
		}
		if (c == '\\' && (L.p[1] == '\n' || (L.p[1] == '\r' && L.p[2] == '\n'))) {
			advance(&L, L.p[1] == '\n' ? 2 : 3);   /* explicit line continuation */
			continue;
		}
		if (c == '\n') {
			int in_parens = L.depth > 0 && L.brackets[L.depth - 1] != '{';
			dps_tok_kind k = last_kind(&L);
			if (!in_parens && !continues_line(k) && k != T_NEWLINE && k != T_LBRACE)
				if (push(&L, T_NEWLINE, loc, 0, NULL, 0))
					return -1;
			advance(&L, 1);
			continue;
		}
		if (isdigit(c) || (c == '.' && isdigit((unsigned char)L.p[1])
		                   && last_kind(&L) != T_NAME && last_kind(&L) != T_RPAREN
		                   && last_kind(&L) != T_RBRACK)) {
			if (lex_number(&L))
				return -1;
			continue;
		}
		if (c == '"') {
			if (lex_string(&L))
				return -1;
			continue;
		}
		if (isalpha(c) || c == '_' || (c == 0xCE && ((unsigned char)L.p[1] == 0xBC || (unsigned char)L.p[1] == 0xBB))
		    || (c == 0xC2 && (unsigned char)L.p[1] == 0xB5)) {
			if (lex_name(&L))
				return -1;
			continue;
		}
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
		case '+': k = T_PLUS; break;
		case '-': k = T_MINUS; break;
		case '*': k = T_STAR; break;
		case '/': k = T_SLASH; break;
		case '%': k = T_PERCENT; break;
		case '^': k = T_CARET; break;
		case '=': k = L.p[1] == '=' ? (len = 2, T_EQ) : T_ASSIGN; break;
		case '!':
			if (L.p[1] == '=') {
				k = T_NE;
				len = 2;
			}
			break;
		case '<': k = L.p[1] == '=' ? (len = 2, T_LE) : T_LT; break;
		case '>': k = L.p[1] == '=' ? (len = 2, T_GE) : T_GT; break;
		default: break;
		}
		if (k == T_EOF) {
			int ul = utf8_len((const unsigned char *)L.p);
			if (ul == 0)
				dps_error_set(e, loc, "invalid UTF-8 byte 0x%02x in source", c);
			else if (c >= 0x80)
				dps_error_set(e, loc, "unexpected character '%.*s'", ul, L.p);
			else if (c == '!')
				dps_error_set(e, loc, "unexpected character '!' (use 'not' or '!=')");
			else if (isprint(c))
				dps_error_set(e, loc, "unexpected character '%c'", c);
			else
				dps_error_set(e, loc, "unexpected control character 0x%02x", c);
			return -1;
		}
		if ((k == T_LPAREN || k == T_LBRACK || k == T_LBRACE) && open_bracket(&L, (char)c, loc))
			return -1;
		if ((k == T_RPAREN || k == T_RBRACK || k == T_RBRACE) && close_bracket(&L, (char)c, loc))
			return -1;
		if (push(&L, k, loc, 0, NULL, 0))
			return -1;
		advance(&L, len);
	}
	if (L.depth > 0) {
		dps_error_set(e, out->tok[L.opener[L.depth - 1]].loc, "'%c' is never closed",
		              L.brackets[L.depth - 1]);
		e->incomplete = 1;
		return -1;
	}
	if (continues_line(last_kind(&L)) && out->n) {
		dps_error_set(e, out->tok[out->n - 1].loc, "the statement ends after %s",
		              dps_tok_describe(last_kind(&L)));
		e->incomplete = 1;
		return -1;
	}
	dps_loc loc = here(&L);
	if (push(&L, T_NEWLINE, loc, 0, NULL, 0) || push(&L, T_EOF, loc, 0, NULL, 0))
		return -1;
	return 0;
}

void dps_tokens_free(dps_tokens *t)
{
	for (size_t i = 0; i < t->n; i++)
		free(t->tok[i].str);
	free(t->tok);
	memset(t, 0, sizeof *t);
}
