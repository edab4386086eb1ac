/* pager.h: long text on a terminal (`help`): wrapped at words to the
 * terminal's width and, when longer than the screen, paged through
 * $PAGER or a built-in pager.  Never in a pipe or a file: there the text
 * is written as it is. */
#ifndef DPS_PAGER_H
#define DPS_PAGER_H

#include <stddef.h>
#include <stdio.h>

/* Show text (len bytes of lines) on f: 0, or -1 on a write error. */
int pager_show(FILE *f, const char *text, size_t len);
/* The width of the terminal on standard output, in columns; 0 when it is
 * not one (a pipe, a file, TERM=dumb): then nothing is fitted to it. */
int pager_width(void);

/* text wrapped at words to width columns (UTF-8 characters count one
 * each), a continued line indented under the column its text began in
 * (a table's last column, else the line's own indent); its lines counted
 * in *lines.  The caller frees it; NULL when out of memory. */
char *pager_wrap(const char *text, size_t len, int width, size_t *lines);

#endif
