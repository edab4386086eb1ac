/* repl.h: the interactive loop on a terminal (GNU readline). */
#ifndef DPS_REPL_H
#define DPS_REPL_H

#include "lang/interp.h"

/* Run until quit, Ctrl-D or a hangup; returns the exit status. */
int repl_run(dps_interp *in, int quiet);

#endif
