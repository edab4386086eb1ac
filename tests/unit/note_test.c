/* note_test: the notes of dps_control (control.c) keep whole clauses.  A
 * note is 255 characters; one cut at its size ended in the middle of a
 * word (tester 7: branch's "...; fold in E at E = -0.95, A1 = -8.01e-07;
 * the e"), which read as a clause of its own.  Clauses now go in whole, or
 * as many of their own "; "-separated parts as fit, then "; ..." and
 * nothing after it. */
#include <stdio.h>
#include <string.h>

#include "core/control.h"
#include "check.h"

/* Whether note is prefix[0 .. k) + "; ..." for a k at a part boundary of
 * prefix (or the whole of prefix). */
static int cut_at_part(const char *note, const char *prefix)
{
	const size_t n = strlen(note);
	if (strcmp(note, prefix) == 0)
		return 1;
	if (n < 5 || strcmp(note + n - 5, "; ...") != 0)
		return 0;
	const size_t k = n - 5;
	return strncmp(note, prefix, k) == 0 && strncmp(prefix + k, "; ", 2) == 0;
}

int main(void)
{
	dps_control ctl = {0};
	dps_note_add(&ctl, "mode %d ends at E = %.6g", 1, -0.84949);
	dps_note_add(&ctl, "fold in A2 at A2 = %g", 0.793665);
	check(strcmp(ctl.note, "mode 1 ends at E = -0.84949; fold in A2 at A2 = 0.793665") == 0,
	      "two clauses joined by \"; \": \"%s\"", ctl.note);

	/* 40 clauses of 12 characters: the whole ones that fit, then "; ..." */
	char all[1024] = "";
	dps_note_clear(&ctl);
	for (int i = 0; i < 40; i++) {
		char c[32];
		snprintf(c, sizeof c, "clause %05d", i);
		dps_note_add(&ctl, "%s", c);
		if (i)
			strcat(all, "; ");
		strcat(all, c);
	}
	check(strlen(ctl.note) <= sizeof ctl.note - 1 && cut_at_part(ctl.note, all)
	          && strcmp(ctl.note + strlen(ctl.note) - 5, "; ...") == 0,
	      "40 clauses: %zu characters, whole clauses then \"; ...\"", strlen(ctl.note));
	char before[sizeof ctl.note];
	strcpy(before, ctl.note);
	dps_note_add(&ctl, "x");
	check(strcmp(before, ctl.note) == 0, "nothing goes after \"; ...\"");

	/* one clause of many parts (a copy of an earlier note): its parts that fit */
	dps_note_clear(&ctl);
	dps_note_add(&ctl, "first");
	dps_note_add(&ctl, "%s", all);
	char want[1100] = "first; ";
	strcat(want, all);
	check(cut_at_part(ctl.note, want) && strlen(ctl.note) < sizeof ctl.note,
	      "a clause of parts: cut between two (\"...%s\")", ctl.note + strlen(ctl.note) - 20);

	/* a first clause of 300 characters without "; ": cut at a space */
	char words[400] = "";
	for (int i = 0; i < 50; i++)
		strcat(words, "words ");
	dps_note_clear(&ctl);
	dps_note_add(&ctl, "%s", words);
	const size_t n = strlen(ctl.note);
	check(n < sizeof ctl.note && n > 200 && strcmp(ctl.note + n - 5, "; ...") == 0
	          && strncmp(ctl.note, words, n - 5) == 0 && words[n - 5] == ' ',
	      "one long clause: cut at a space (%zu characters)", n);

	/* a note a caller wrote whole, to the last byte: cut at a part when added to */
	dps_note_clear(&ctl);
	snprintf(ctl.note, sizeof ctl.note, "%s", all);
	dps_note_add(&ctl, "more");
	check(cut_at_part(ctl.note, all) && strlen(ctl.note) < sizeof ctl.note,
	      "a full note written whole: cut at a part (%zu characters)", strlen(ctl.note));
	return check_done();
}
