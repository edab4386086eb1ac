/* interp.h: the interpreter as the program sees it: its state, its
 * variables, the running of a source, and the errors and work of a run.
 * The evaluator itself is eval.h; calls are call.h. */
#ifndef DPS_INTERP_H
#define DPS_INTERP_H

#include <signal.h>
#include <stdio.h>

#include "lang/diag.h"
#include "lang/value.h"

/* Raised by the SIGINT handler, polled by the evaluator and the core. */
extern volatile sig_atomic_t dps_interrupt_flag;

typedef struct dps_scope dps_scope;

typedef enum { PLOT_AUTO, PLOT_TUI, PLOT_TEXT, PLOT_NONE } dps_plot_mode;

typedef struct dps_interp {
	dps_scope *globals;
	dps_scope *scope;         /* innermost: the globals or a function's locals */
	dps_scope *warned;        /* names already warned of as near a setting */
	int tsv;                  /* --tsv: tables to stdout as TSV, other text to stderr */
	int threads;              /* for the analyses' dps_control (0: the processors) */
	int integrator;           /* a dps_integrator (0: the default, DOP853) */
	int interactive;          /* the REPL: long tables elided */
	dps_plot_mode plot_mode;
	FILE *out;                /* tables */
	FILE *text;               /* print and printf */
	dps_error err;
	dps_warn_mode warnings;   /* what a warning becomes (main: --no-warnings, --strict) */
	int depth;                /* function calls in progress */
	int eval_depth;           /* expressions being evaluated, nested */
	int block_depth;          /* 0 at top level: expression statements print */
	struct dps_arena *arena;  /* the tree being run: a def made now holds it */
	const dps_source *includes[64];
	int ninclude;
	struct dps_included *included;   /* every file included so far, once */
	size_t nincluded;
	int quit, exit_code;      /* quit / exit seen */
	int kept_partial;         /* a command kept what it finished before Ctrl-C */
	int tables_written;       /* --tsv: a blank line goes between tables */
	/* Batch --tsv: the command being called is a statement of its own at
	 * top level, its table printed and not kept, so a command that can
	 * stream its rows (simulate) writes them as computed (stream_next,
	 * read and cleared by the command).  A streamed table is not kept as
	 * _: streamed_last makes a later read of _ an error that says so. */
	int stream_next;
	int streamed_last;
	/* progress of long commands (the ui sets it; may be NULL) */
	void (*progress)(void *ud, size_t done, size_t total);
	void *progress_ud;
	/* A cap on the work of the whole run, 0 for none.  dps runs uncapped;
	 * the fuzz harness sets a cap so that every input ends fast.  Work is
	 * counted in units: one per statement or loop pass, one per list
	 * element or string byte built, and DPS_WORK_PER_TAU per unit of time
	 * an analysis command is about to integrate (its own estimate). */
	double work_limit, work_used;
	/* What the ui keeps for the session (the plot commands' defaults and
	 * last plot), freed with the interpreter by ui_free; and the i-th
	 * setting of it for show (1 with its name and a borrowed value, 0
	 * past the last).  NULL until the ui makes it. */
	void *ui;
	void (*ui_free)(void *ui);
	int (*ui_setting)(const void *ui, size_t i, const char **name, value *v);
} dps_interp;

#define DPS_WORK_PER_TAU 1000.0

#define DPS_MAX_CALL_DEPTH 200
#define DPS_MAX_EVAL_DEPTH 1000

/* A new interpreter with the variables of vars.h (mu = lambda = 1 ...) and
 * args (the script arguments, each a number when it reads as one). */
dps_interp *dps_interp_new(int argc, char **argv);
void dps_interp_free(dps_interp *in);

/* Parse and run a source.  0 ok; 1 error (in->err set: syntax or runtime);
 * the caller prints the error.  With in->quit set, stop reading input. */
int dps_run_source(dps_interp *in, const dps_source *src);
/* Parse only: 0 ok, 1 error with e set (e->incomplete: more input needed). */
int dps_check_source(const dps_source *src, dps_error *e);

/* A source parsed whole and held, to be run once: the REPL's way, which
 * must know whether what was typed is complete before it runs any of it,
 * and so parses each statement once, not once to check and again to run. */
typedef struct dps_program dps_program;
/* 0 and *out; 1 with e set (e->incomplete: more input could complete it). */
int dps_program_parse(const dps_source *src, dps_error *e, dps_program **out);
/* Run it as dps_run_source would: 0, or 1 with in->err set. */
int dps_program_run(dps_interp *in, const dps_program *p);
void dps_program_free(dps_program *p);

/* Run the script that `include` names (found beside the including file,
 * else on the search path; the statement at stmt, the name given at at):
 * 0, or -1 with in->err set. */
int dps_include(dps_interp *in, dps_loc stmt, dps_loc at, const char *name);

/* Variables, for commands and the REPL. */
int dps_get_var(dps_interp *in, const char *name, value *out);   /* borrowed; 0 when found */
int dps_set_var(dps_interp *in, const char *name, value v);     /* takes v's reference */
/* The slot a variable is read from (a local, else the global), or NULL. */
value *dps_var_slot(dps_interp *in, const char *name);
/* Call visit for every variable name visible at top level (completion). */
void dps_each_var(dps_interp *in, void (*visit)(const char *name, void *ud), void *ud);

/* Did-you-mean for an unknown name: the nearest visible variable or
 * built-in, as " (did you mean 'NAME'?)" in buf, else "". */
const char *dps_suggest(dps_interp *in, const char *name, char *buf, size_t n);

/* Raise a runtime error at loc; returns -1. */
int dps_fail(dps_interp *in, dps_loc loc, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
/* The errors every part of the evaluator raises alike; each returns -1. */
int dps_fail_oom(dps_interp *in, dps_loc loc);
int dps_fail_too_big(dps_interp *in, dps_loc loc);    /* a list past DPS_MAX_LIST */
int dps_fail_too_deep(dps_interp *in, dps_loc loc);   /* lists past DPS_MAX_LIST_NESTING */
int dps_fail_interrupted(dps_interp *in, dps_loc loc);
int dps_fail_work_limit(dps_interp *in, dps_loc loc);
/* 1 after raising "interrupted" at loc when Ctrl-C is pending, else 0. */
static inline int dps_fail_if_interrupted(dps_interp *in, dps_loc loc)
{
	if (!dps_interrupt_flag)
		return 0;
	dps_fail_interrupted(in, loc);
	return 1;
}

/* Count units of work (see work_limit): 0, or -1 with an error at loc
 * when the cap is passed.  Both inline: the evaluator does them on every
 * statement and loop pass. */
static inline int dps_charge(dps_interp *in, dps_loc loc, double units)
{
	in->work_used += units;
	return in->work_limit > 0 && in->work_used > in->work_limit ? dps_fail_work_limit(in, loc) : 0;
}

#endif
