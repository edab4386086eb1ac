/* help.h: `help` and `help NAME`, from the built-in table (command.h) and
 * a few topics about the language itself. */
#ifndef DPS_HELP_H
#define DPS_HELP_H

#include <stddef.h>
#include <stdio.h>

/* Write help for a topic (NULL: the list) to f; -1 when there is none. */
int dps_help(FILE *f, const char *topic);
/* When set, the whole help text for f goes through it instead (the ui on
 * a terminal wraps it at words and pages it); NULL: written as it is. */
extern int (*dps_help_show)(FILE *f, const char *text, size_t len);
/* Help topic names beyond the built-ins, for completion; NULL past the end. */
const char *dps_help_topic(size_t i);
/* For a topic there is no help for: "did you mean 'help NAME'? " (the
 * nearest command, function, topic, keyword or variable) in buf, else "". */
const char *dps_help_suggest(const char *topic, char *buf, size_t n);

#endif
