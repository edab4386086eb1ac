/* escape.h: UTF-8 and the one escaper of untrusted text (a TSV header, a
 * file name, a string in an error message, a line of a script listed)
 * before it goes onto a terminal: a control character, a C1 control or a
 * byte that is not UTF-8 could move the cursor, recolour or retitle the
 * terminal.  Those become \n, \t, \r or \xNN (or each a '?');
 * everything else, backslashes too, is kept as it is. */
#ifndef DPS_ESCAPE_H
#define DPS_ESCAPE_H

#include <stddef.h>

/* Length of the UTF-8 sequence at p (before end), 0 when it is not valid
 * UTF-8 (overlong two-byte forms included). */
int dps_utf8_len(const unsigned char *p, const unsigned char *end);

/* How a character that must not reach the terminal is shown. */
typedef enum {
	DPS_ESC_HEX,    /* \n \t \r \xNN: what it was can be read back */
	DPS_ESC_MARK,   /* one '?' a byte: names and lines in a listing */
} dps_esc_style;

/* The character at p (before end) as it may be shown: *shown and *k are
 * what to write (p itself, or its escape in buf); returns the bytes of p
 * that it stands for. */
size_t dps_escape_char(const char *p, const char *end, dps_esc_style style, char buf[5], const char **shown,
                       size_t *k);

/* Write the escaped form (DPS_ESC_HEX) of s[0..len) into out (n bytes, NUL-terminated,
 * cut to fit); returns the length the whole of it needs. */
size_t dps_escape(char *out, size_t n, const char *s, size_t len);

/* 1 when dps_escape would change s. */
int dps_needs_escape(const char *s, size_t len);

#endif
