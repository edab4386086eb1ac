/* cmd_shared.h: what the analysis commands (cmd_*.c) share, each named
 * analysis_*: reading the rods and the tolerances from the script's
 * variables or the call, checking the arguments every command has, the
 * work charge, and turning core statuses into located errors and
 * warnings. */
#ifndef DPS_CMD_SHARED_H
#define DPS_CMD_SHARED_H

#include "core/dps_core.h"
#include "lang/command.h"

/* mu and lambda from the variables, checked (Eq. 5): 0, or -1 after an error. */
int analysis_rods(dps_call *c, dps_rods *r);
/* rtol and atol from the variables, checked. */
int analysis_tol(dps_call *c, dps_tol *tol);
/* A control block wired to Ctrl-C and the progress bar, with the run's
 * threads and integrator (DPS_THREADS, DPS_INTEGRATOR as main read them). */
void analysis_control(dps_call *c, dps_control *ctl);
/* Batch --tsv and a command statement of its own (dps_interp.stream_next,
 * consumed here): 1 after wiring ctl's row sink to write the rows to the
 * table stream as computed, through s (the command's, alive until the
 * analysis returns); else 0 and ctl as it was. */
typedef struct analysis_sink {
	struct dps_interp *in;
	int started;   /* the header is written */
} analysis_sink;
int analysis_stream(dps_call *c, dps_control *ctl, analysis_sink *s);
/* The end of a streamed analysis: analysis_finish's warnings and errors
 * alike (asked as there), the rows being already written (a table of
 * none: its header); its value is none and the run knows _ was not
 * kept. */
int analysis_finish_streamed(dps_call *c, dps_status st, const dps_control *ctl, dps_table *t, size_t asked,
                             value *out);
/* Whether a write of the table stream failed (a refused row stops the
 * analysis as if interrupted: analysis_finish_streamed says why). */
int analysis_stream_broken(const dps_call *c);
/* A streamed analysis that kept what it finished before Ctrl-C (call.h's
 * partial): those rows are written, t is freed, the value is none. */
int analysis_partial_streamed(dps_call *c, dps_table *t);
/* A located error for a core status (argument i, or the call when i < 0). */
int analysis_status_error(dps_call *c, int i, dps_status st, const dps_control *ctl);
/* Charge the work a command is about to do (see dps_interp.work_limit):
 * tau units of time integrated and cells of the table it builds. */
int analysis_work(dps_call *c, double tau, double cells);
/* Wrap a core table as the call's result. */
int analysis_result(dps_call *c, dps_table *t, value *out);
/* The end of every analysis: DPS_OK, and DPS_EBRANCH with rows (a branch
 * or an orbit ended early), give t as the result; DPS_EBRANCH before the
 * first row and any other status free t and raise a located error.  asked
 * is the number of rows the call asks for (0 when not known in advance): a
 * table with fewer, or with none, comes with a warning that says how many
 * and why (ctl->note), so that a short result is never silent.  A note
 * left with full rows is a doubt about them and is warned too: a command
 * whose core notes what is only information clears the note first. */
int analysis_finish(dps_call *c, dps_status st, const dps_control *ctl, dps_table *t, size_t asked,
                    value *out);
/* Argument i, Eend: where an NNM family is to end, in (Emin, Emax]
 * (Eqs. 9-10); NAN when not given (the lower separatrix energy,
 * dps_levels_saddle).  0, or -1 after a located error. */
int analysis_energy_end(dps_call *c, int i, const dps_rods *r, double *Eend);
/* Arguments i and i + 1, ds and maxsteps of an NNM family follower
 * (continuation.h): ds in (0, DPS_CONT_DS_MAX], maxsteps from 1 to
 * ANALYSIS_CONT_STEPS_MAX.  0, or -1 after a located error. */
#define ANALYSIS_CONT_STEPS_MAX 100000
int analysis_cont_steps(dps_call *c, int i, double *ds, size_t *maxsteps);
/* A Lyapunov map (lyapunov, atlas's chaos=): the grid times tend, in time
 * units integrated (about 0.15 ms each with the default tolerances: 1e6
 * is a few minutes, interruptible). */
#define ANALYSIS_LYAP_WORK_MAX 1e6
/* List argument i (numbers, checked) as a malloc'd array; NULL after an error. */
double *analysis_doubles(dps_call *c, int i, size_t *n);
/* Argument i is mode 1 (NNM1, in phase) or 2 (NNM2, out of phase). */
int analysis_mode(dps_call *c, int i);
/* Check every element of list argument i: nonzero when nonzero is set,
 * |x| < limit; -1 after a located error. */
int analysis_amplitudes(dps_call *c, int i, int nonzero, double limit);

/* Number or list argument i within |x| <= limit, else a located error
 * naming the range and why (appended to "|x| <= limit": " rad, where ..."):
 * 0 or -1. */
int analysis_bounded(dps_call *c, int i, double limit, const char *why);
/* An angle of a starting state (|x| <= DPS_ANGLE_MAX), a velocity
 * (|x| <= DPS_VELOCITY_MAX): analysis_bounded with the reason. */
int analysis_angles(dps_call *c, int i);
int analysis_velocities(dps_call *c, int i);
/* How many rows of t (may be NULL) have nan in column col: results the
 * command could not give, for its warning. */
size_t analysis_nans(const dps_table *t, size_t col);

#endif
