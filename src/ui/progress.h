/* progress.h: the progress bar of long commands (TERMINAL-NOTES.md §4):
 * on stderr, only when stderr is a terminal whose TERM is not dumb, never
 * in a pipe; redrawn at most 10 times a second with the time taken and an
 * estimate of the time left; erased when the work is done, before any
 * diagnostic (an error after Ctrl-C, a warning) and at the end. */
#ifndef DPS_PROGRESS_H
#define DPS_PROGRESS_H

#include "lang/interp.h"

/* Decide whether the bar shows and give it to in's long commands. */
void progress_begin(dps_interp *in);
/* Erase the bar if one is showing; the next report starts a new one. */
void progress_clear(void);

#endif
