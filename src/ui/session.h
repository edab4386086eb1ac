/* session.h: what a run of dps owns beyond the interpreter: signal
 * handlers (Ctrl-C stops long work, SIGHUP/SIGTERM end the session cleanly),
 * and the progress bar of long commands on stderr. */
#ifndef DPS_SESSION_H
#define DPS_SESSION_H

#include <signal.h>

#include "lang/interp.h"

/* The signal number, set by SIGHUP or SIGTERM: stop the statement, save,
 * and leave with status 128 + the number. */
extern volatile sig_atomic_t session_hangup;

/* Install the handlers and the progress bar; a third Ctrl-C while the
 * first is still unanswered exits at once with escape_status. */
void session_begin(dps_interp *in, int escape_status);
void session_end(dps_interp *in);
/* Clear the Ctrl-C flag before the next statement. */
void session_interrupt_reset(void);
/* Erase the progress bar if one is showing. */
void session_progress_clear(void);

#endif
