/* parse.c: recursive-descent parser of the dps language.  Each function
 * carries its grammar rule; expressions follow LANGUAGE.md's precedence,
 * loosest first: range ':', or, and, not, comparisons, + -, * / %, unary -,
 * ^ (right), then call, index, member. */
#include <stdlib.h>
#include <string.h>

#include "lang/command.h"
#include "lang/lex.h"
#include "lang/parse.h"

#define MAX_NESTING 200

typedef struct {
	dps_tokens toks;
	size_t i;
	dps_arena *arena;
	dps_error *e;
	int depth;
} parser;

static const dps_token *peek(const parser *P)
{
	return &P->toks.tok[P->i];
}

static const dps_token *peek_at(const parser *P, size_t k)
{
	size_t j = P->i + k;
	return &P->toks.tok[j < P->toks.n ? j : P->toks.n - 1];
}

static int at(const parser *P, dps_tok_kind k)
{
	return peek(P)->kind == k;
}

static const dps_token *next(parser *P)
{
	const dps_token *t = peek(P);
	if (t->kind != T_EOF)
		P->i++;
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

static void *fail(parser *P, const dps_token *t, const char *fmt, const char *what)
{
	if (!P->e->msg[0]) {
		dps_error_set(P->e, t->loc, fmt, what);
		if (t->kind == T_EOF)
			P->e->incomplete = 1;
	}
	return NULL;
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
	return dps_arena_strdup(P->arena, t->str ? t->str : "", t->len);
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

/* argument -> [ NAME '=' ] expr   (of a call or a command statement) */
static int argument(parser *P, nodevec *v)
{
	const char *name = NULL;
	dps_loc nloc = peek(P)->loc;
	/* `save` is a statement's keyword, and also the name of plot's save= */
	if ((at(P, T_NAME) || at(P, T_SAVE)) && peek_at(P, 1)->kind == T_ASSIGN) {
		name = at(P, T_SAVE) ? dps_arena_strdup(P->arena, "save", 4) : keep_str(P, peek(P));
		next(P);
		next(P);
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
	dps_node *n;
	switch (t->kind) {
	case T_NUM:
		next(P);
		if (!(n = node_new(P, N_NUM, t->loc)))
			return NULL;
		n->num = t->num;
		return n;
	case T_TRUE:
	case T_FALSE:
		next(P);
		if (!(n = node_new(P, N_NUM, t->loc)))
			return NULL;
		n->num = t->kind == T_TRUE;
		return n;
	case T_NONE:
		next(P);
		return node_new(P, N_NONE, t->loc);
	case T_STR:
		next(P);
		if (!(n = node_new(P, N_STR, t->loc)))
			return NULL;
		n->str = keep_str(P, t);
		n->len = t->len;
		return n;
	case T_NAME:
		next(P);
		if (!(n = node_new(P, N_NAME, t->loc)))
			return NULL;
		n->str = keep_str(P, t);
		return n;
	case T_LPAREN:
		next(P);
		n = expr(P);
		if (!n || !expect(P, T_RPAREN))
			return NULL;
		return n;
	case T_LBRACK: {
		next(P);
		if (!(n = node_new(P, N_LIST, t->loc)))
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
		if (t->kind == T_LPAREN) {
			next(P);
			dps_node *c = node_new(P, N_CALL, t->loc);
			if (!c)
				return NULL;
			c->a = n;
			if (call_args(P, c))
				return NULL;
			n = c;
		} else if (t->kind == T_LBRACK) {
			next(P);
			dps_node *ix = node_new(P, N_INDEX, t->loc);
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
			next(P);
			dps_node *m = node_new(P, N_MEMBER, name->loc);
			if (!m)
				return NULL;
			m->a = n;
			m->str = keep_str(P, name);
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

/* power -> postfix [ '^' unary ]      (right-associative; -2^2 is -4) */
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
		if (!enter(P))
			return NULL;
		dps_node *x = unary(P);
		P->depth--;
		if (!x || t->kind == T_PLUS)
			return x;
		dps_node *n = node_new(P, N_NEG, t->loc);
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

static int at_level_op(const parser *P, int level)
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
		l = binop(P, t->kind, t->loc, l, binary(P, level + 1));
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

static int at_statement_end(const parser *P)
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
	const dps_token *t = next(P);
	dps_node *n = node_new(P, N_COMMAND, t->loc);
	if (!n)
		return NULL;
	n->str = keep_str(P, t);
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
	/* 'else' may start the next line: look past newlines for it */
	size_t k = 0;
	while (peek_at(P, k)->kind == T_NEWLINE)
		k++;
	if (peek_at(P, k)->kind != T_ELSE)
		return n;
	P->i += k;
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
	next(P);
	dps_node *n = node_new(P, N_DEF, loc);
	if (!n)
		return NULL;
	n->str = keep_str(P, name);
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
			next(P);
			const char *pname = keep_str(P, p);
			for (size_t j = 0; j < v.n; j++)
				if (strcmp(v.names[j], pname) == 0) {
					vec_drop(&v);
					return fail(P, p, "parameter '%s' appears twice", pname);
				}
			dps_node *def = NULL;
			if (accept(P, T_ASSIGN)) {
				if (!(def = expr(P))) {
					vec_drop(&v);
					return NULL;
				}
				seen_default = 1;
			} else if (seen_default) {
				vec_drop(&v);
				return fail(P, p, "parameter '%s' without a default follows one with a default", pname);
			}
			if (vec_push(P, &v, def, pname, p->loc)) {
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
	return (n->a = block(P)) ? n : NULL;
}

/* block -> '{' { statement } '}' */
static dps_node *block(parser *P)
{
	const dps_token *open = peek(P);
	if (!expect(P, T_LBRACE))
		return NULL;
	if (!enter(P))
		return NULL;
	dps_node *n = node_new(P, N_BLOCK, open->loc);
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
		fail(P, open, "%s", "'{' is never closed");
		P->e->incomplete = 1;
		return NULL;
	}
	next(P);
	P->depth--;
	return vec_finish(P, &v, n) ? NULL : n;
}

static dps_node *simple(parser *P, dps_node_kind kind)
{
	return node_new(P, kind, next(P)->loc);
}

/* statement -> if | for | while | def | 'break' | 'continue' | 'return' [expr]
 *   | 'print' exprlist | 'printf' exprlist | 'assert' expr [',' expr]
 *   | 'include' expr | 'help' [NAME] | ('quit' | 'exit') [expr]
 *   | 'save' expr [','] expr | command | target '=' expr | expr */
static dps_node *statement(parser *P)
{
	const dps_token *t = peek(P);
	dps_node *n = NULL;
	switch (t->kind) {
	case T_IF:
		n = if_statement(P);
		break;
	case T_FOR: {
		next(P);
		const dps_token *name = peek(P);
		if (name->kind != T_NAME)
			return unexpected(P, "a loop variable after 'for'");
		next(P);
		if (!(n = node_new(P, N_FOR, t->loc)))
			return NULL;
		n->str = keep_str(P, name);
		if (!expect(P, T_IN) || !(n->a = expr(P)) || !(n->b = block(P)))
			return NULL;
		break;
	}
	case T_WHILE:
		next(P);
		if (!(n = node_new(P, N_WHILE, t->loc)) || !(n->a = expr(P)) || !(n->b = block(P)))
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
		if (!(n = simple(P, t->kind == T_PRINT ? N_PRINT : N_PRINTF)) || expr_list(P, n))
			return NULL;
		if (n->kind == N_PRINTF && n->n == 0)
			return fail(P, t, "%s", "printf needs a format string");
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
			const dps_token *topic = next(P);
			if (topic->kind == T_NAME || topic->kind == T_STR) {
				n->str = keep_str(P, topic);
			} else if (topic->kind >= T_IF && topic->kind <= T_NONE) {
				/* keywords have help topics too: strip the quotes of "'if'" */
				const char *d = dps_tok_describe(topic->kind);
				n->str = dps_arena_strdup(P->arena, d + 1, strlen(d) - 2);
			} else {
				P->i--;
				return unexpected(P, "a command or topic name after 'help'");
			}
		}
		break;
	case T_QUIT:
	case T_EXIT:
		if (!(n = simple(P, N_QUIT)))
			return NULL;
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
		if (at(P, T_ASSIGN)) {
			const dps_token *eq = next(P);
			if (x->kind != N_NAME && x->kind != N_INDEX)
				return fail(P, eq, "%s", "only a name or an element x[i] can be assigned to");
			if (!(n = node_new(P, N_ASSIGN, eq->loc)) || !(n->b = expr(P)))
				return NULL;
			n->a = x;
		} else {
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

/* program -> { statement ( NEWLINE | ';' ) } EOF */
dps_node *dps_parse(const dps_source *src, dps_arena *a, dps_error *e)
{
	parser P = {.arena = a, .e = e};
	if (dps_lex(src, &P.toks, e)) {
		dps_tokens_free(&P.toks);
		return NULL;
	}
	dps_node *prog = node_new(&P, N_BLOCK, P.toks.tok[0].loc);
	nodevec v = {0};
	while (prog) {
		while (accept(&P, T_NEWLINE) || accept(&P, T_SEMI))
			;
		if (at(&P, T_EOF))
			break;
		if (at(&P, T_RBRACE)) {
			unexpected(&P, "a statement");
			prog = NULL;
			break;
		}
		dps_node *s = statement(&P);
		if (!s || vec_push(&P, &v, s, NULL, s->loc)) {
			prog = NULL;
			break;
		}
	}
	if (prog && vec_finish(&P, &v, prog))
		prog = NULL;
	if (!prog)
		vec_drop(&v);
	dps_tokens_free(&P.toks);
	return prog;
}
