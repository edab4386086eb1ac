/* command.h: the one table of built-in functions and analysis commands.
 * Each entry names its parameters (type, default, help), its columns and
 * its help text; the table drives argument checking (call.c), `help`,
 * completion, dps --list-params and so the man page test. */
#ifndef DPS_COMMAND_H
#define DPS_COMMAND_H

#include <stddef.h>

#include "lang/diag.h"
#include "lang/value.h"

struct dps_interp;

typedef enum {
	P_ANY,       /* any value */
	P_NUM,       /* a number (finite unless the command says otherwise) */
	P_INT,       /* a whole number */
	P_NUMLIST,   /* a number or a list of numbers: always passed as a list */
	P_LIST,      /* a list */
	P_STR,       /* a string */
	P_TABLE,     /* a table */
	P_RANGE,     /* a list [low, high] of two finite numbers, low < high (no default) */
} dps_ptype;

typedef struct {
	const char *name;
	dps_ptype type;
	const char *def;     /* default as text ("0", "200"); NULL = required
	                      * (an option of a DPS_OPTIONS built-in: not set) */
	const char *help;    /* meaning and units, one line */
	/* P_NUM, P_INT, P_NUMLIST: the built-in checks the values itself, with
	 * its own message for its own limits, so non-finite or fractional
	 * numbers and empty lists reach it; the binder checks only that they
	 * are numbers */
	int own_check;
} dps_param;

/* How a built-in takes its arguments. */
typedef enum {
	/* its parameters, each by position (in order) or by name */
	DPS_FIXED = 0,
	/* any arguments, positional or named, all in extra[] as given: the
	 * built-in checks them itself (min(...), table(A1=..., ...)) */
	DPS_VARIADIC,
	/* any positional arguments, in extra[]; its parameters are key=value
	 * options, given only by name, each checked as its type says and never
	 * required (plot S1, S2, title="...", xrange=[0, 1]) */
	DPS_OPTIONS,
} dps_arity;

/* Parameters a built-in may have. */
#define DPS_MAX_PARAMS 32

/* One call, with its arguments bound to the parameters. */
typedef struct dps_call {
	struct dps_interp *in;
	const struct dps_builtin *b;
	dps_loc loc;              /* the command or function name */
	value *arg;               /* one per parameter; V_NONE when absent without default */
	dps_loc *arg_loc;         /* where each was given (loc when defaulted) */
	int *given;               /* 1 when the caller gave it */
	/* DPS_VARIADIC: every argument; DPS_OPTIONS: the positional ones */
	size_t nextra;
	value *extra;
	const char **extra_name;  /* NULL for positional */
	dps_loc *extra_loc;
	/* set by a command that returns what it finished before Ctrl-C (with
	 * a warning that says so): the result is kept, and the statement then
	 * fails as interrupted */
	int partial;
	/* settings given to this call only (nnm mode=1 A1=0.3 mu=2): they
	 * stand for the variables of the same names (cmd_shared.h), and one the
	 * built-in did not read (set_used) is an error after it */
	size_t nset;
	const char *set_name[4];
	value set_val[4];
	dps_loc set_loc[4];
	int set_used[4];
} dps_call;

typedef struct dps_builtin {
	const char *name;
	int is_command;           /* an analysis command: as a statement it prints its table */
	const dps_param *params;
	int nparams;
	dps_arity arity;
	/* returns 0 and sets *out, or -1 after call_error() */
	int (*fn)(dps_call *c, value *out);
	const char *summary;      /* one line */
	const char *columns;      /* "A1 A2 omega period", or NULL */
	const char *equations;    /* "Eqs. (6)-(7)", or NULL */
	const char *help;         /* a paragraph, or NULL */
	const char *example;      /* a statement that runs, or NULL */
} dps_builtin;

/* In a table entry: .params and .nparams from one array. */
#define DPS_PARAMS(p) .params = (p), .nparams = (int)(sizeof(p) / sizeof((p)[0]))

/* The groups of built-ins, in help order, NULL-terminated; each group ends
 * with an entry whose name is NULL.  The language's own groups are there
 * from the start; the program adds its own (plots) before parsing. */
#define DPS_MAX_GROUPS 16
extern const dps_builtin *dps_builtin_groups[DPS_MAX_GROUPS + 1];
int dps_builtins_register(const dps_builtin *group);

struct dps_near;
/* Offer every built-in's name (only the commands' when commands is set)
 * to a did-you-mean (vars.h). */
void dps_builtins_offer(struct dps_near *near, int commands);

const dps_builtin *dps_command_find(const char *name);   /* analysis commands only */
const dps_builtin *dps_builtin_find(const char *name);   /* any built-in */

/* Raise a located error "NAME: MESSAGE" at argument i (the call itself
 * when i < 0); returns -1. */
int call_error(dps_call *c, int i, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
/* The same as a warning, through dps_warn: 0, or -1 when --strict made it
 * the call's error. */
int call_warn(dps_call *c, int i, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

/* Argument i as a number / list / string, already type-checked. */
double call_num(const dps_call *c, int i);
dps_list *call_list(const dps_call *c, int i);
const char *call_str(const dps_call *c, int i);
/* P_RANGE argument i: low and high. */
void call_range(const dps_call *c, int i, double r[2]);

/* Modules' tables, joined in command.c. */
extern const dps_builtin dps_math_builtins[];
extern const dps_builtin dps_paper_commands[];
extern const dps_builtin dps_approx_commands[];
extern const dps_builtin dps_beyond_commands[];
extern const dps_builtin dps_session_commands[];
extern const dps_builtin dps_atlas_commands[];
extern const dps_builtin dps_branch_commands[];
extern const dps_builtin dps_rotate_commands[];

#endif
