/* scriptpath.h: where a script named on the command line or by `include` is
 * found, and the listing of the installed scripts (dps --list-scripts,
 * help scripts).  The search order is the man page's (FILES AND ENVIRONMENT):
 *   1. beside the including file (for the command line, -e and standard
 *      input: the working directory);
 *   2. each directory of DPS_PATH (colon-separated, absolute ones only);
 *   3. the installed scripts, DPS_PKGDATADIR (configure's $(pkgdatadir)).
 * Steps 2 and 3 are taken only for a name that is relative and has no "."
 * or ".." component: "./x.dps", "../x.dps" and "/x.dps" mean only that. */
#ifndef DPS_SCRIPTPATH_H
#define DPS_SCRIPTPATH_H

#include <stddef.h>
#include <stdio.h>

/* DPS_PATH entries past this many are not looked at (nor listed). */
#define DPS_PATH_MAX_DIRS 64

/* Find name as `from` would (a script's name as shown in diagnostics, or
 * NULL for the working directory): 0 and the path to read in out (also the
 * name to show), or -1 and why: the error, then every place tried. */
int dps_script_find(const char *from, const char *name, char *out, size_t n, char *why, size_t nwhy);

/* Print every directory of the search (steps 2 and 3) and the .dps files
 * under it, each with its first comment line. */
void dps_script_list(FILE *f);

#endif
