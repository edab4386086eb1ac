/* repl.h: the interactive loop on a terminal (GNU readline). */
#ifndef DPS_REPL_H
#define DPS_REPL_H

#include "lang/interp.h"

/* Run until quit (in->quit, in->exit_code), Ctrl-D, no memory or a
 * hangup (session_hangup): what it was, main tells by these. */
void repl_run(dps_interp *in, int quiet);

#endif
