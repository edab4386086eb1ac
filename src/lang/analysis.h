/* analysis.h: what the analysis commands share: reading the rods and the
 * tolerances from the script's variables, and turning core statuses into
 * located errors.  Used by commands.c and the other command files. */
#ifndef DPS_ANALYSIS_H
#define DPS_ANALYSIS_H

#include "core/dps_core.h"
#include "lang/command.h"

/* mu and lambda from the variables, checked (Eq. 5): 0, or -1 after an error. */
int analysis_rods(dps_call *c, dps_rods *r);
/* rtol and atol from the variables, checked. */
int analysis_tol(dps_call *c, dps_tol *tol);
/* A control block wired to Ctrl-C and the progress bar, with the run's
 * threads and integrator (DPS_THREADS, DPS_INTEGRATOR as main read them). */
void analysis_control(dps_call *c, dps_control *ctl);
/* A located error for a core status (argument i, or the call when i < 0). */
int analysis_status_error(dps_call *c, int i, dps_status st, const dps_control *ctl);
/* A warning on stderr, located at the call (when warnings are shown). */
void analysis_warn(dps_call *c, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* Charge the work a command is about to do (see dps_interp.work_limit):
 * tau units of time integrated and cells of the table it builds. */
int analysis_work(dps_call *c, double tau, double cells);
/* Wrap a core table as the call's result. */
int analysis_result(dps_call *c, dps_table *t, value *out);
/* The end of every analysis: DPS_OK gives t as the result; DPS_EBRANCH with
 * rows gives them after a warning with ctl->note (a branch or an orbit
 * ended early); DPS_EBRANCH before the first row and any other status free
 * t and raise a located error. */
int analysis_finish(dps_call *c, dps_status st, const dps_control *ctl, dps_table *t, value *out);
/* List argument i (numbers, checked) as a malloc'd array; NULL after an error. */
double *analysis_doubles(dps_call *c, int i, size_t *n);
/* Argument i is mode 1 (NNM1, in phase) or 2 (NNM2, out of phase). */
int analysis_mode(dps_call *c, int i);
/* Check every element of list argument i: nonzero when nonzero is set,
 * |x| < limit; -1 after a located error. */
int analysis_amplitudes(dps_call *c, int i, int nonzero, double limit);

#endif
