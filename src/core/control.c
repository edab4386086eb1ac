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
	ctl->z_err = 0;
}

int dps_interrupted(const dps_control *ctl)
{
	return ctl && ctl->interrupt && *ctl->interrupt;
}

/* A note ends with this when clauses were left out for room. */
static const char note_more[] = "; ...";

/* A clause is added whole when it leaves room for note_more, else as many
 * of its own "; "-separated parts as do, then note_more, and nothing after
 * that: a note cut at its size ended in the middle of a word (tester 7:
 * "...; the e"), which read as a clause of its own. */
void dps_note_add(dps_control *ctl, const char *fmt, ...)
{
	if (!ctl)
		return;
	const size_t more = sizeof note_more - 1, room = sizeof ctl->note - 1;
	size_t len = strlen(ctl->note);
	if (len >= more && strcmp(ctl->note + len - more, note_more) == 0)
		return;   /* full already */
	if (len + more > room) {
		/* written whole by a caller (a copy of an earlier note): cut at a part */
		char *p = NULL;
		for (char *q = strstr(ctl->note, "; "); q && (size_t)(q - ctl->note) + more <= room; q = strstr(q + 2, "; "))
			p = q;
		len = p ? (size_t)(p - ctl->note) : room - more;
		memcpy(ctl->note + len, note_more, more + 1);
		return;
	}
	char clause[2 * sizeof ctl->note];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(clause, sizeof clause, fmt, ap);
	va_end(ap);
	const size_t sep = len ? 2 : 0, whole = strlen(clause);
	size_t keep = whole;
	if (len + sep + keep + more > room) {
		keep = 0;
		for (const char *q = strstr(clause, "; "); q; q = strstr(q + 2, "; "))
			if (len + sep + (size_t)(q - clause) + more <= room)
				keep = (size_t)(q - clause);
		/* a first part too long alone: cut at its last space that fits */
		if (keep == 0 && len == 0) {
			for (size_t i = 0; i + more <= room && clause[i]; i++)
				if (clause[i] == ' ')
					keep = i;
			if (keep == 0)
				keep = room - more;
		}
	}
	if (keep > 0) {
		if (sep)
			memcpy(ctl->note + len, "; ", 2);
		memcpy(ctl->note + len + sep, clause, keep);
		len += sep + keep;
	}
	if (keep < whole)
		memcpy(ctl->note + len, note_more, more + 1);
	else
		ctl->note[len] = '\0';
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
