/* jobctl.c: stopping for job control (jobctl.h). */
#include <signal.h>
#include <string.h>

#include "ui/jobctl.h"

void jobctl_stop(void)
{
	struct sigaction dfl, mine;
	memset(&dfl, 0, sizeof dfl);
	dfl.sa_handler = SIG_DFL;
	sigemptyset(&dfl.sa_mask);
	sigaction(SIGTSTP, &dfl, &mine);
	sigset_t tstp, prev;
	sigemptyset(&tstp);
	sigaddset(&tstp, SIGTSTP);
	sigprocmask(SIG_UNBLOCK, &tstp, &prev);
	raise(SIGTSTP);
	sigprocmask(SIG_SETMASK, &prev, NULL);
	sigaction(SIGTSTP, &mine, NULL);
}
