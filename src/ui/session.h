/* session.h: the signal handlers of a run of dps: Ctrl-C stops long
 * work, SIGHUP/SIGTERM end the session cleanly (the progress bar is
 * progress.h). */
#ifndef DPS_SESSION_H
#define DPS_SESSION_H

#include <signal.h>

#include "lang/interp.h"

/* The signal number, set by SIGHUP or SIGTERM: stop the statement, save,
 * and leave with status 128 + the number. */
extern volatile sig_atomic_t session_hangup;

/* Install the handlers; a third Ctrl-C while the first is still
 * unanswered exits at once with escape_status. */
void session_begin(int escape_status);
/* Clear the Ctrl-C flag before the next statement. */
void session_interrupt_reset(void);

#endif
