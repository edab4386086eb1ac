/* jobctl.h: stopping dps for job control (Ctrl-Z), for the REPL's prompt
 * and the plot viewer, which catch SIGTSTP themselves so that they can
 * give the terminal back first. */
#ifndef DPS_JOBCTL_H
#define DPS_JOBCTL_H

/* Stop the process as SIGTSTP's default action would, whatever its
 * handler and mask are now; returns after SIGCONT (fg) with both as they
 * were.  The caller restores its terminal before and takes it after. */
void jobctl_stop(void);

#endif
