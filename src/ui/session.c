/* session.c: the signals of a run.  Handlers only set flags
 * (signal-safety(7)); the evaluator and the core poll them. */
#include <string.h>
#include <unistd.h>

#include "ui/session.h"

volatile sig_atomic_t session_hangup;

static volatile sig_atomic_t pending_interrupts;
static volatile sig_atomic_t escape_exit;   /* main's status for the escape hatch */

/* A third Ctrl-C while the first is still unanswered is an escape hatch. */
static void on_interrupt(int sig)
{
	(void)sig;
	if (dps_interrupt_flag && ++pending_interrupts >= 2)
		_exit(escape_exit);
	dps_interrupt_flag = 1;
}

void session_interrupt_reset(void)
{
	pending_interrupts = 0;
	dps_interrupt_flag = 0;
}

static void on_hangup(int sig)
{
	session_hangup = sig;
	dps_interrupt_flag = 1;   /* stop what runs, so the session can end */
}

void session_begin(int escape_status)
{
	escape_exit = escape_status;
	struct sigaction sa;
	memset(&sa, 0, sizeof sa);
	sigemptyset(&sa.sa_mask);
	sa.sa_handler = on_interrupt;
	sigaction(SIGINT, &sa, NULL);
	sa.sa_handler = on_hangup;
	sigaction(SIGHUP, &sa, NULL);
	sigaction(SIGTERM, &sa, NULL);
}
