/* control.h: what every analysis does with the caller's dps_control
 * (internal to the core): reset its results, poll its interrupt flag, and
 * say in its note what the caller should know.  Every function takes a
 * NULL ctl and then does nothing. */
#ifndef DPS_CONTROL_H
#define DPS_CONTROL_H

#include "core/dps_core.h"

/* Reset the fields an analysis fills on return. */
void dps_control_begin(dps_control *ctl);

/* 1 when the caller's interrupt flag is raised (the flag may be NULL). */
int dps_interrupted(const dps_control *ctl);

/* Append a clause to ctl->note, after "; " when the note already says
 * something; what does not fit in the note is cut (a clause is left out
 * when not even its separator and one character fit). */
void dps_note_add(dps_control *ctl, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* Empty ctl->note. */
void dps_note_clear(dps_control *ctl);

#endif
