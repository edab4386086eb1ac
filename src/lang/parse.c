/* parse.c: recursive-descent parser of the dps language.  Each function
 * carries its grammar rule; expressions follow LANGUAGE.md's precedence,
 * loosest first: range ':', or, and, not, comparisons, + -, * / %, unary -,
 * ^ (right), then call, index, member.  Tokens come from the lexer one at
 * a time and the parser returns one top-level statement at a time, so a
 * long script is never held as tokens or as one tree. */
#include <stdlib.h>
#include <string.h>

#include "lang/command.h"
#include "lang/lex.h"
#include "lang/parse.h"
#include "lang/vars.h"

#define MAX_NESTING 200
/* Tokens looked at ahead of the current one: NAME '=', and 'else' after
 * a newline (the lexer never makes two newlines in a row). */
#define LOOKAHEAD 4

struct dps_parser {
	dps_lexer L;
	dps_token ring[LOOKAHEAD];   /* the current token and those after it */
	size_t first, count;         /* where the current one is; how many are lexed */
	dps_token eof;               /* what a lexer error leaves: no more tokens */
	int lex_failed;
	dps_arena *arena;            /* of the statement being parsed */
	dps_error *e;
	int depth;
	size_t nodes;                /* of the statement being parsed */
};

/* The parts (nodes) one top-level statement may have.  Each costs about
 * 200 bytes while parsed and run (the node, its place in its parent's
 * lists, its value as an argument): so a statement stays under about
 * 250 MB however long its line (a 40 MB printf of 20 million arguments
 * took 4.5 GB and 33 s).  Data that large belongs in a file (load). */
#define PARSE_MAX_NODES 1000000

typedef struct dps_parser parser;

/* Token k after the current one.  The pointer lasts until the parser has
 * moved LOOKAHEAD tokens on: callers keep a token's kind and place, not
 * the pointer, across the parsing of anything long. */
static const dps_token *peek_at(parser *P, size_t k)
{
	while (!P->lex_failed && P->count <= k) {
		dps_token *t = &P->ring[(P->first + P->count) % LOOKAHEAD];
		if (dps_lex_next(&P->L, t)) {
			P->lex_failed = 1;
			P->eof.kind = T_EOF;
			P->eof.loc = P->L.e->loc;
			break;
		}
		P->count++;
	}
	return P->count > k ? &P->ring[(P->first + k) % LOOKAHEAD] : &P->eof;
}

static const dps_token *peek(parser *P)
{
	return peek_at(P, 0);
}

static int at(parser *P, dps_tok_kind k)
{
	return peek(P)->kind == k;
}

static const dps_token *next(parser *P)
{
	const dps_token *t = peek(P);
	if (t->kind != T_EOF && P->count) {
		P->first = (P->first + 1) % LOOKAHEAD;
		P->count--;
	}
	return t;
}

static int accept(parser *P, dps_tok_kind k)
{
	if (at(P, k)) {
		next(P);
		return 1;
	}
	return 0;
}

/* The first error stands (a lexer error is already there); one at the end
 * of the input means more input could complete the statement. */
static void *fail_at(parser *P, dps_loc loc, int at_eof, const char *fmt, const char *what)
{
	if (!P->e->msg[0]) {
		dps_error_set(P->e, loc, fmt, what);
		P->e->incomplete = at_eof;
	}
	return NULL;
}

static void *fail(parser *P, const dps_token *t, const char *fmt, const char *what)
{
	return fail_at(P, t->loc, t->kind == T_EOF, fmt, what);
}

static void *unexpected(parser *P, const char *wanted)
{
	const dps_token *t = peek(P);
	char buf[160];
	snprintf(buf, sizeof buf, "expected %s, found %s", wanted, dps_tok_describe(t->kind));
	return fail(P, t, "%s", buf);
}

static int expect(parser *P, dps_tok_kind k)
{
	if (accept(P, k))
		return 1;
	unexpected(P, dps_tok_describe(k));
	return 0;
}

static dps_node *node_new(parser *P, dps_node_kind kind, dps_loc loc)
{
	if (++P->nodes > PARSE_MAX_NODES) {
		if (!P->e->msg[0])
			dps_error_set(P->e, loc, "this statement has more than %d parts (numbers, names, operators): "
			              "put large data in a file and load() it", PARSE_MAX_NODES);
		return NULL;
	}
	dps_node *n = dps_arena_alloc(P->arena, sizeof *n);
	if (!n) {
		dps_error_set(P->e, loc, "out of memory");
		return NULL;
	}
	n->kind = kind;
	n->loc = loc;
	return n;
}

/* A growable vector of child nodes (and names) while parsing a list. */
typedef struct {
	dps_node **items;
	const char **names;
	dps_loc *locs;
	size_t n, cap;
} nodevec;

static int vec_push(parser *P, nodevec *v, dps_node *item, const char *name, dps_loc loc)
{
	if (v->n == v->cap) {
		size_t cap = v->cap ? 2 * v->cap : 8;
		dps_node **ni = realloc(v->items, cap * sizeof *ni);
		if (ni)
			v->items = ni;
		const char **nn = realloc(v->names, cap * sizeof *nn);
		if (nn)
			v->names = nn;
		dps_loc *nl = realloc(v->locs, cap * sizeof *nl);
		if (nl)
			v->locs = nl;
		if (!ni || !nn || !nl) {
			dps_error_set(P->e, loc, "out of memory");
			return -1;
		}
		v->cap = cap;
	}
	v->items[v->n] = item;
	v->names[v->n] = name;
	v->locs[v->n] = loc;
	v->n++;
	return 0;
}

/* Move a vector into the arena, onto node n. */
static int vec_finish(parser *P, nodevec *v, dps_node *n)
{
	int rc = 0;
	n->n = v->n;
	if (v->n) {
		n->items = dps_arena_alloc(P->arena, v->n * sizeof *n->items);
		n->names = dps_arena_alloc(P->arena, v->n * sizeof *n->names);
		n->name_locs = dps_arena_alloc(P->arena, v->n * sizeof *n->name_locs);
		if (!n->items || !n->names || !n->name_locs) {
			dps_error_set(P->e, n->loc, "out of memory");
			rc = -1;
		} else {
			memcpy(n->items, v->items, v->n * sizeof *n->items);
			memcpy(n->names, v->names, v->n * sizeof *n->names);
			memcpy(n->name_locs, v->locs, v->n * sizeof *n->name_locs);
		}
	}
	free(v->items);
	free(v->names);
	free(v->locs);
	memset(v, 0, sizeof *v);
	return rc;
}

static void vec_drop(nodevec *v)
{
	free(v->items);
	free(v->names);
	free(v->locs);
}

static const char *keep_str(parser *P, const dps_token *t)
{
	const char *s = dps_arena_strdup(P->arena, t->str ? t->str : "", t->len);
	if (!s)
		dps_error_set(P->e, t->loc, "out of memory");
	return s;
}

/* A keyword's own text: "save" for T_SAVE (dps_tok_describe gives "'save'"). */
static const char *keyword_text(parser *P, dps_tok_kind k)
{
	const char *d = dps_tok_describe(k);
	return dps_arena_strdup(P->arena, d + 1, strlen(d) - 2);
}

static int is_keyword(dps_tok_kind k)
{
	return k >= T_IF && k <= T_NONE;
}

/* pi, e, nan and inf keep their values: no assignment, loop variable,
 * function or parameter may take their names.  NULL after the error. */
static void *constant_bound(parser *P, dps_loc loc, const char *name)
{
	return fail_at(P, loc, 0, "'%s' is a constant and cannot be assigned to", name);
}

static dps_node *expr(parser *P);
static dps_node *statement(parser *P);
static dps_node *block(parser *P);

static int enter(parser *P)
{
	if (++P->depth > MAX_NESTING) {
		fail(P, peek(P), "%s", "nested too deeply (at most 200 levels)");
		return 0;
	}
	return 1;
}

/* argument -> [ NAME '=' ] expr   (of a call or a command statement); a
 * keyword names an argument too: plot's save="fig.tsv" */
static int argument(parser *P, nodevec *v)
{
	const char *name = NULL;
	dps_loc nloc = peek(P)->loc;
	if ((at(P, T_NAME) || is_keyword(peek(P)->kind)) && peek_at(P, 1)->kind == T_ASSIGN) {
		const dps_token *t = next(P);
		name = t->kind == T_NAME ? keep_str(P, t) : keyword_text(P, t->kind);
		next(P);
		if (!name)
			return -1;
	}
	dps_node *a = expr(P);
	return !a || vec_push(P, v, a, name, nloc) ? -1 : 0;
}

/* args -> ( NAME '=' expr | expr ) { ',' ... }   until ')' */
static int call_args(parser *P, dps_node *call)
{
	nodevec v = {0};
	if (!at(P, T_RPAREN)) {
		do {
			if (argument(P, &v)) {
				vec_drop(&v);
				return -1;
			}
		} while (accept(P, T_COMMA) && !at(P, T_RPAREN));
	}
	if (!expect(P, T_RPAREN)) {
		vec_drop(&v);
		return -1;
	}
	return vec_finish(P, &v, call);
}

/* primary -> NUM | STR | NAME | 'true' | 'false' | 'none' | '(' expr ')'
 *          | '[' [ expr { ',' expr } ] ']' */
static dps_node *primary(parser *P)
{
	const dps_token *t = peek(P);
	dps_loc loc = t->loc;
	dps_node *n;
	switch (t->kind) {
	case T_NUM:
		if (!(n = node_new(P, N_NUM, loc)))
			return NULL;
		n->num = next(P)->num;
		return n;
	case T_TRUE:
	case T_FALSE:
		if (!(n = node_new(P, N_NUM, loc)))
			return NULL;
		n->num = next(P)->kind == T_TRUE;
		return n;
	case T_NONE:
		next(P);
		return node_new(P, N_NONE, loc);
	case T_STR:
		if (!(n = node_new(P, N_STR, loc)) || !(n->str = keep_str(P, t)))
			return NULL;
		n->len = t->len;
		next(P);
		return n;
	case T_NAME:
		if (!(n = node_new(P, N_NAME, loc)) || !(n->str = keep_str(P, t)))
			return NULL;
		next(P);
		return n;
	case T_LPAREN:
		next(P);
		n = expr(P);
		if (n && at(P, T_COMMA))   /* print(1, 2), as Python 3 writes it */
			return fail(P, peek(P), "%s", "',' inside ( ): print and printf take no parentheses "
			            "(print a, b); a list is written [a, b]");
		if (!n || !expect(P, T_RPAREN))
			return NULL;
		return n;
	case T_LBRACK: {
		next(P);
		if (!(n = node_new(P, N_LIST, loc)))
			return NULL;
		nodevec v = {0};
		if (!at(P, T_RBRACK)) {
			do {
				dps_node *item = expr(P);
				if (!item || vec_push(P, &v, item, NULL, item->loc)) {
					vec_drop(&v);
					return NULL;
				}
			} while (accept(P, T_COMMA) && !at(P, T_RBRACK));
		}
		if (!expect(P, T_RBRACK)) {
			vec_drop(&v);
			return NULL;
		}
		return vec_finish(P, &v, n) ? NULL : n;
	}
	default:
		return unexpected(P, "an expression");
	}
}

/* postfix -> primary { '(' args ')' | '[' expr ']' | '.' NAME } */
static dps_node *postfix(parser *P)
{
	dps_node *n = primary(P);
	while (n) {
		const dps_token *t = peek(P);
		dps_loc loc = t->loc;
		if (t->kind == T_LPAREN) {
			next(P);
			dps_node *c = node_new(P, N_CALL, loc);
			if (!c)
				return NULL;
			c->a = n;
			if (call_args(P, c))
				return NULL;
			n = c;
		} else if (t->kind == T_LBRACK) {
			next(P);
			dps_node *ix = node_new(P, N_INDEX, loc);
			if (!ix)
				return NULL;
			ix->a = n;
			if (!(ix->b = expr(P)) || !expect(P, T_RBRACK))
				return NULL;
			n = ix;
		} else if (t->kind == T_DOT) {
			next(P);
			const dps_token *name = peek(P);
			if (name->kind != T_NAME)
				return unexpected(P, "a column name after '.'");
			dps_node *m = node_new(P, N_MEMBER, name->loc);
			if (!m || !(m->str = keep_str(P, name)))
				return NULL;
			next(P);
			m->a = n;
			n = m;
		} else {
			break;
		}
	}
	return n;
}

static dps_node *binop(parser *P, int op, dps_loc loc, dps_node *l, dps_node *r)
{
	if (!l || !r)
		return NULL;
	dps_node *n = node_new(P, op == T_AND ? N_AND : op == T_OR ? N_OR : N_BINOP, loc);
	if (!n)
		return NULL;
	n->op = op;
	n->a = l;
	n->b = r;
	return n;
}

static dps_node *unary(parser *P);

/* power -> postfix [ '^' unary ]      (right-associative; -2^2 is -4; '**' is '^') */
static dps_node *power(parser *P)
{
	dps_node *l = postfix(P);
	if (l && at(P, T_CARET)) {
		dps_loc loc = next(P)->loc;
		if (!enter(P))
			return NULL;
		dps_node *r = unary(P);
		P->depth--;
		return binop(P, T_CARET, loc, l, r);
	}
	return l;
}

/* unary -> '-' unary | '+' unary | power */
static dps_node *unary(parser *P)
{
	if (at(P, T_MINUS) || at(P, T_PLUS)) {
		const dps_token *t = next(P);
		dps_tok_kind k = t->kind;
		dps_loc loc = t->loc;
		if (!enter(P))
			return NULL;
		dps_node *x = unary(P);
		P->depth--;
		if (!x || k == T_PLUS)
			return x;
		dps_node *n = node_new(P, N_NEG, loc);
		if (n)
			n->a = x;
		return n;
	}
	return power(P);
}

static dps_node *negation(parser *P);

/* The left-associative binary levels, loosest first; the level after
 * 'and' is negation ('not' binds looser than comparisons). */
enum { LEVEL_OR, LEVEL_AND, LEVEL_NOT, LEVEL_CMP, LEVEL_SUM, LEVEL_TERM, NLEVELS };
static const dps_tok_kind level_ops[NLEVELS][7] = {
	[LEVEL_OR] = {T_OR},
	[LEVEL_AND] = {T_AND},
	[LEVEL_CMP] = {T_EQ, T_NE, T_LT, T_LE, T_GT, T_GE},
	[LEVEL_SUM] = {T_PLUS, T_MINUS},
	[LEVEL_TERM] = {T_STAR, T_SLASH, T_PERCENT},
};

static int at_level_op(parser *P, int level)
{
	for (const dps_tok_kind *k = level_ops[level]; *k != T_EOF; k++)
		if (at(P, *k))
			return 1;
	return 0;
}

/* disjunction  -> conjunction { 'or' conjunction }
 * conjunction  -> negation { 'and' negation }
 * comparison   -> sum { ('==' | '!=' | '<' | '<=' | '>' | '>=') sum }
 * sum          -> term { ('+' | '-') term }
 * term         -> unary { ('*' | '/' | '%') unary } */
static dps_node *binary(parser *P, int level)
{
	if (level == LEVEL_NOT)
		return negation(P);
	if (level == NLEVELS)
		return unary(P);
	dps_node *l = binary(P, level + 1);
	while (l && at_level_op(P, level)) {
		const dps_token *t = next(P);
		dps_tok_kind op = t->kind;
		dps_loc loc = t->loc;
		dps_node *r = binary(P, level + 1);
		l = binop(P, op, loc, l, r);
	}
	return l;
}

/* negation -> 'not' negation | comparison */
static dps_node *negation(parser *P)
{
	if (at(P, T_NOT)) {
		dps_loc loc = next(P)->loc;
		if (!enter(P))
			return NULL;
		dps_node *x = negation(P);
		P->depth--;
		if (!x)
			return NULL;
		dps_node *n = node_new(P, N_NOT, loc);
		if (n)
			n->a = x;
		return n;
	}
	return binary(P, LEVEL_CMP);
}

static dps_node *disjunction(parser *P)
{
	return binary(P, LEVEL_OR);
}

/* expr -> disjunction [ ':' disjunction [ ':' disjunction ] ]
 * a:b steps by 1; a:h:b by h (LANGUAGE.md). */
static dps_node *expr(parser *P)
{
	if (!enter(P))
		return NULL;
	dps_node *a = disjunction(P);
	if (a && at(P, T_COLON)) {
		dps_loc loc = next(P)->loc;
		dps_node *b = disjunction(P);
		if (!b)
			return NULL;
		dps_node *r = node_new(P, N_RANGE, loc);
		if (!r)
			return NULL;
		r->a = a;
		if (accept(P, T_COLON)) {
			r->b = b;   /* the step */
			if (!(r->c = disjunction(P)))
				return NULL;
		} else {
			r->c = b;
		}
		a = r;
	}
	P->depth--;
	return a;
}

static int at_statement_end(parser *P)
{
	dps_tok_kind k = peek(P)->kind;
	return k == T_NEWLINE || k == T_SEMI || k == T_RBRACE || k == T_EOF;
}

/* exprlist -> expr { ',' expr }   onto node n */
static int expr_list(parser *P, dps_node *n)
{
	nodevec v = {0};
	if (!at_statement_end(P)) {
		do {
			dps_node *x = expr(P);
			if (!x || vec_push(P, &v, x, NULL, x->loc)) {
				vec_drop(&v);
				return -1;
			}
		} while (accept(P, T_COMMA));
	}
	return vec_finish(P, &v, n);
}

/* command -> NAME { NAME '=' expr | expr } with optional ',' between */
static dps_node *command_statement(parser *P)
{
	const dps_token *t = peek(P);
	dps_node *n = node_new(P, N_COMMAND, t->loc);
	if (!n || !(n->str = keep_str(P, t)))
		return NULL;
	next(P);
	nodevec v = {0};
	while (!at_statement_end(P)) {
		if (argument(P, &v)) {
			vec_drop(&v);
			return NULL;
		}
		accept(P, T_COMMA);
	}
	return vec_finish(P, &v, n) ? NULL : n;
}

/* if -> 'if' expr block { 'else' 'if' expr block } [ 'else' block ] */
static dps_node *if_statement(parser *P)
{
	dps_loc loc = next(P)->loc;
	dps_node *n = node_new(P, N_IF, loc);
	if (!n || !(n->a = expr(P)) || !(n->b = block(P)))
		return NULL;
	/* 'else' may start the next line: look past the newline for it */
	size_t k = at(P, T_NEWLINE) ? 1 : 0;
	if (peek_at(P, k)->kind != T_ELSE)
		return n;
	if (k)
		next(P);
	next(P);
	if (at(P, T_IF)) {
		if (!enter(P))
			return NULL;
		n->c = if_statement(P);
		P->depth--;
		return n->c ? n : NULL;
	}
	return (n->c = block(P)) ? n : NULL;
}

/* def -> 'def' NAME '(' [ param { ',' param } ] ')' block ;  param -> NAME [ '=' expr ] */
static dps_node *def_statement(parser *P)
{
	dps_loc loc = next(P)->loc;
	const dps_token *name = peek(P);
	if (name->kind != T_NAME)
		return unexpected(P, "a function name after 'def'");
	dps_node *n = node_new(P, N_DEF, loc);
	if (!n || !(n->str = keep_str(P, name)))
		return NULL;
	if (dps_is_constant(n->str))
		return constant_bound(P, name->loc, n->str);
	next(P);
	if (!expect(P, T_LPAREN))
		return NULL;
	nodevec v = {0};
	int seen_default = 0;
	if (!at(P, T_RPAREN)) {
		do {
			const dps_token *p = peek(P);
			if (p->kind != T_NAME) {
				vec_drop(&v);
				return unexpected(P, "a parameter name");
			}
			dps_loc ploc = p->loc;
			const char *pname = keep_str(P, p);
			next(P);
			dps_node *def = NULL;
			if (!pname || dps_is_constant(pname)) {
				vec_drop(&v);
				return pname ? constant_bound(P, ploc, pname) : NULL;
			}
			if (accept(P, T_ASSIGN)) {
				if (!(def = expr(P))) {
					vec_drop(&v);
					return NULL;
				}
				seen_default = 1;
			} else if (seen_default) {
				vec_drop(&v);
				return fail_at(P, ploc, 0, "parameter '%s' without a default follows one with a default", pname);
			}
			if (vec_push(P, &v, def, pname, ploc)) {
				vec_drop(&v);
				return NULL;
			}
		} while (accept(P, T_COMMA));
	}
	if (!expect(P, T_RPAREN)) {
		vec_drop(&v);
		return NULL;
	}
	if (vec_finish(P, &v, n))
		return NULL;
	/* the parameters by name, for calls with named arguments; a name
	 * given twice is found as the index is made, in one pass */
	size_t dup;
	if (!(n->params = dps_name_index_new(P->arena, n->names, n->n, &dup)))
		return fail_at(P, loc, 0, "%s", "out of memory");
	if (dup < n->n)
		return fail_at(P, n->name_locs[dup], 0, "parameter '%s' appears twice", n->names[dup]);
	return (n->a = block(P)) ? n : NULL;
}

/* block -> '{' { statement } '}' */
static dps_node *block(parser *P)
{
	const dps_token *open = peek(P);
	dps_loc loc = open->loc;
	if (!expect(P, T_LBRACE))
		return NULL;
	if (!enter(P))
		return NULL;
	dps_node *n = node_new(P, N_BLOCK, loc);
	if (!n)
		return NULL;
	nodevec v = {0};
	for (;;) {
		while (accept(P, T_NEWLINE) || accept(P, T_SEMI))
			;
		if (at(P, T_RBRACE) || at(P, T_EOF))
			break;
		dps_node *s = statement(P);
		if (!s || vec_push(P, &v, s, NULL, s->loc)) {
			vec_drop(&v);
			return NULL;
		}
	}
	if (!at(P, T_RBRACE)) {
		vec_drop(&v);
		return fail_at(P, loc, 1, "%s", "'{' is never closed");
	}
	next(P);
	P->depth--;
	return vec_finish(P, &v, n) ? NULL : n;
}

static dps_node *simple(parser *P, dps_node_kind kind)
{
	return node_new(P, kind, next(P)->loc);
}

/* A name followed by arguments, as a command is: `nmm mode=1 A1=0.1`.
 * Told as an unknown command when it is near one, or a keyword (`pirnt 1`),
 * or looks like one (key=value follows), else as the syntax error it is. */
static void *unknown_command(parser *P, const dps_node *x)
{
	dps_near near;
	dps_near_init(&near, x->str);
	dps_builtins_offer(&near, 1);
	for (size_t i = 0; dps_keyword(i); i++)   /* pirnt 1 */
		dps_near_offer(&near, dps_keyword(i));
	char msg[400];
	if (near.best)
		snprintf(msg, sizeof msg, "unknown command '%s' (did you mean '%s'?)", x->str, near.best);
	else if (at(P, T_NAME) && peek_at(P, 1)->kind == T_ASSIGN)
		snprintf(msg, sizeof msg, "unknown command '%s' (help lists them)", x->str);
	else
		return unexpected(P, "the end of the statement");
	return fail_at(P, x->loc, 0, "%s", msg);
}

/* The operator of x += y, x -= y, x *= y, x /= y; T_EOF for another token. */
static dps_tok_kind compound_op(dps_tok_kind k)
{
	switch (k) {
	case T_PLUS_ASSIGN: return T_PLUS;
	case T_MINUS_ASSIGN: return T_MINUS;
	case T_STAR_ASSIGN: return T_STAR;
	case T_SLASH_ASSIGN: return T_SLASH;
	default: return T_EOF;
	}
}

/* statement -> if | for | while | def | 'break' | 'continue' | 'return' [expr]
 *   | 'print' exprlist | 'printf' exprlist | 'assert' expr [',' expr]
 *   | 'include' expr | 'help' [NAME] | ('quit' | 'exit') [expr]
 *   | 'save' expr [','] expr | command | target ('=' | '+=' | '-=' | '*=' | '/=') expr
 *   | expr */
static dps_node *statement(parser *P)
{
	const dps_token *t = peek(P);
	dps_tok_kind kind = t->kind;
	dps_loc loc = t->loc;
	dps_node *n = NULL;
	switch (kind) {
	case T_IF:
		n = if_statement(P);
		break;
	case T_FOR: {
		next(P);
		const dps_token *name = peek(P);
		if (name->kind != T_NAME)
			return unexpected(P, "a loop variable after 'for'");
		if (!(n = node_new(P, N_FOR, loc)) || !(n->str = keep_str(P, name)))
			return NULL;
		if (dps_is_constant(n->str))
			return constant_bound(P, name->loc, n->str);
		next(P);
		if (!expect(P, T_IN) || !(n->a = expr(P)) || !(n->b = block(P)))
			return NULL;
		break;
	}
	case T_WHILE:
		next(P);
		if (!(n = node_new(P, N_WHILE, loc)) || !(n->a = expr(P)) || !(n->b = block(P)))
			return NULL;
		break;
	case T_DEF:
		n = def_statement(P);
		break;
	case T_ELSE:
		return fail(P, t, "%s", "'else' without an 'if' before it");
	case T_BREAK:
		n = simple(P, N_BREAK);
		break;
	case T_CONTINUE:
		n = simple(P, N_CONTINUE);
		break;
	case T_RETURN:
		if (!(n = simple(P, N_RETURN)))
			return NULL;
		if (!at_statement_end(P) && !(n->a = expr(P)))
			return NULL;
		break;
	case T_PRINT:
	case T_PRINTF:
		if (!(n = simple(P, kind == T_PRINT ? N_PRINT : N_PRINTF)) || expr_list(P, n))
			return NULL;
		if (n->kind == N_PRINTF && n->n == 0)
			return fail_at(P, loc, 0, "%s", "printf needs a format string");
		break;
	case T_ASSERT:
		if (!(n = simple(P, N_ASSERT)) || !(n->a = expr(P)))
			return NULL;
		if (accept(P, T_COMMA) && !(n->b = expr(P)))
			return NULL;
		break;
	case T_INCLUDE:
		if (!(n = simple(P, N_INCLUDE)) || !(n->a = expr(P)))
			return NULL;
		break;
	case T_HELP:
		if (!(n = simple(P, N_HELP)))
			return NULL;
		if (!at_statement_end(P)) {
			const dps_token *topic = peek(P);
			if (topic->kind == T_NAME || topic->kind == T_STR) {
				if (!(n->str = keep_str(P, topic)))
					return NULL;
			} else if (is_keyword(topic->kind)) {
				n->str = keyword_text(P, topic->kind);   /* keywords have help topics too */
			} else {
				return unexpected(P, "a command or topic name after 'help'");
			}
			next(P);
		}
		break;
	case T_QUIT:
	case T_EXIT:
		if (!(n = simple(P, N_QUIT)))
			return NULL;
		if (at(P, T_LPAREN) && peek_at(P, 1)->kind == T_RPAREN)
			return fail(P, peek(P), "%s", kind == T_QUIT ? "quit takes no parentheses: write quit, or quit 1"
			                                             : "exit takes no parentheses: write exit, or exit 1");
		if (!at_statement_end(P) && !(n->a = expr(P)))
			return NULL;
		break;
	case T_SAVE:
		if (!(n = simple(P, N_SAVE)) || !(n->a = expr(P)))
			return NULL;
		accept(P, T_COMMA);
		if (!(n->b = expr(P)))
			return NULL;
		break;
	case T_NAME:
		/* a command word starts a command statement, unless it is assigned
		 * to, called or its member taken; `plot [1, 2]` passes a list */
		if (dps_command_find(t->str) && peek_at(P, 1)->kind != T_ASSIGN
		    && peek_at(P, 1)->kind != T_LPAREN && peek_at(P, 1)->kind != T_DOT) {
			n = command_statement(P);
			break;
		}
		/* fall through */
	default: {
		dps_node *x = expr(P);
		if (!x)
			return NULL;
		dps_tok_kind op = compound_op(peek(P)->kind);
		if (at(P, T_ASSIGN) || op != T_EOF) {
			dps_loc eq = peek(P)->loc;
			if (x->kind != N_NAME && x->kind != N_INDEX)
				return fail(P, peek(P), "%s", "only a name or an element x[i] can be assigned to");
			if (x->kind == N_NAME && dps_is_constant(x->str))
				return constant_bound(P, x->loc, x->str);
			next(P);
			if (!(n = node_new(P, N_ASSIGN, eq)) || !(n->b = expr(P)))
				return NULL;
			/* x += y is x = x + y: the target read as it is written */
			if (op != T_EOF && !(n->b = binop(P, op, eq, x, n->b)))
				return NULL;
			n->a = x;
		} else {
			if (x->kind == N_NAME && !at_statement_end(P))
				return unknown_command(P, x);
			if (!(n = node_new(P, N_EXPR, x->loc)))
				return NULL;
			n->a = x;
		}
	}
	}
	if (!n)
		return NULL;
	if (!at_statement_end(P))
		return unexpected(P, "the end of the statement");
	return n;
}

dps_parser *dps_parser_new(const dps_source *src, dps_error *e)
{
	dps_parser *P = calloc(1, sizeof *P);
	if (!P) {
		dps_error_set(e, (dps_loc){src, 1, 1, 0}, "out of memory");
		return NULL;
	}
	dps_lexer_init(&P->L, src, e);
	P->e = e;
	return P;
}

void dps_parser_free(dps_parser *P)
{
	if (!P)
		return;
	for (size_t i = 0; i < LOOKAHEAD; i++)
		dps_token_free(&P->ring[i]);
	free(P);
}

/* After a syntax error, an error the lexer finds further on is the one
 * told, as if the whole text had been lexed first: `x = (1 + 2` and then
 * more lines is "'(' is never closed", not a complaint about the next line.
 * Only the lexer's state is kept while it runs on: no tokens. */
static void prefer_lexer_error(parser *P)
{
	dps_error parse_error = *P->e;
	memset(P->e, 0, sizeof *P->e);
	dps_token t = {0};
	while (dps_lex_next(&P->L, &t) == 0 && t.kind != T_EOF)
		;
	dps_token_free(&t);
	P->lex_failed = 1;
	if (!P->e->msg[0])
		*P->e = parse_error;
}

/* program -> { statement ( NEWLINE | ';' ) } EOF */
int dps_parse_statement(dps_parser *P, dps_arena *a, dps_node **out)
{
	P->arena = a;
	P->depth = 0;
	P->nodes = 0;
	while (accept(P, T_NEWLINE) || accept(P, T_SEMI))
		;
	if (P->e->msg[0])
		return -1;
	if (at(P, T_EOF))
		return 0;
	if (at(P, T_RBRACE)) {
		unexpected(P, "a statement");
		return -1;
	}
	*out = statement(P);
	/* a lexer error reads as the end of the input: the statement before it
	 * may look whole */
	if (*out && !P->e->msg[0])
		return 1;
	if (!P->lex_failed)
		prefer_lexer_error(P);
	return -1;
}
