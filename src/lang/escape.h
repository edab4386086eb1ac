/* escape.h: UTF-8 and the escaping of untrusted text (a TSV header, a file
 * name, a string in an error message) before it goes onto a terminal: a
 * control character, a C1 control or a byte that is not UTF-8 could move
 * the cursor, recolour or retitle the terminal.  Those become \n, \t, \r or
 * \xNN; everything else, backslashes too, is kept as it is. */
#ifndef DPS_ESCAPE_H
#define DPS_ESCAPE_H

#include <stddef.h>

/* Length of the UTF-8 sequence at p (before end), 0 when it is not valid
 * UTF-8 (overlong two-byte forms included). */
int dps_utf8_len(const unsigned char *p, const unsigned char *end);

/* Write the escaped form of s[0..len) into out (n bytes, NUL-terminated,
 * cut to fit); returns the length the whole of it needs. */
size_t dps_escape(char *out, size_t n, const char *s, size_t len);

/* 1 when dps_escape would change s. */
int dps_needs_escape(const char *s, size_t len);

#endif
