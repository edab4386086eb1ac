/* control.c: the results, interrupt flag and note of dps_control (control.h). */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "core/control.h"

void dps_control_begin(dps_control *ctl)
{
	if (!ctl)
		return;
	ctl->t_reached = 0;
	ctl->note[0] = '\0';
	ctl->row_err = ctl->row_err_A1 = 0;
}

int dps_interrupted(const dps_control *ctl)
{
	return ctl && ctl->interrupt && *ctl->interrupt;
}

void dps_note_add(dps_control *ctl, const char *fmt, ...)
{
	if (!ctl)
		return;
	size_t len = strlen(ctl->note);
	const size_t sep = len ? 2 : 0;
	if (len + sep + 1 >= sizeof ctl->note)
		return;
	if (sep) {
		memcpy(ctl->note + len, "; ", 3);
		len += sep;
	}
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(ctl->note + len, sizeof ctl->note - len, fmt, ap);
	va_end(ap);
}

void dps_note_clear(dps_control *ctl)
{
	if (ctl)
		ctl->note[0] = '\0';
}

void dps_num_pair(double v, double w, int min, char bv[DPS_NUM_CHARS], char bw[DPS_NUM_CHARS])
{
	for (int p = min < 1 ? 1 : min; p <= 17; p++) {
		snprintf(bv, DPS_NUM_CHARS, "%.*g", p, v);
		snprintf(bw, DPS_NUM_CHARS, "%.*g", p, w);
		if (strcmp(bv, bw) != 0)
			break;
	}
}
