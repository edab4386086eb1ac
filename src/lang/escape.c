/* escape.c: UTF-8 sequences and the escaping of text shown on a terminal. */
#include <stdio.h>
#include <string.h>

#include "lang/escape.h"

int dps_utf8_len(const unsigned char *p, const unsigned char *end)
{
	if (p >= end)
		return 0;
	if (p[0] < 0x80)
		return 1;
	int n = (p[0] & 0xE0) == 0xC0 ? 2 : (p[0] & 0xF0) == 0xE0 ? 3 : (p[0] & 0xF8) == 0xF0 ? 4 : 0;
	if (n == 0 || (n == 2 && p[0] < 0xC2) || end - p < n)
		return 0;
	for (int i = 1; i < n; i++)
		if ((p[i] & 0xC0) != 0x80)
			return 0;
	return n;
}

/* The escape of the character at s (len bytes of it; 0: a byte that is not
 * UTF-8), or NULL to keep it. */
static const char *escape_of(const unsigned char *s, int len, dps_esc_style style, char buf[5])
{
	if (len == 1 && s[0] >= 0x20 && s[0] != 0x7f)
		return NULL;
	if (len > 1 && !(len == 2 && s[0] == 0xC2 && s[1] < 0xA0))   /* U+0080-U+009F: C1 controls */
		return NULL;
	if (style == DPS_ESC_MARK)
		return "?";
	if (len == 1 && s[0] == '\n')
		return "\\n";
	if (len == 1 && s[0] == '\t')
		return "\\t";
	if (len == 1 && s[0] == '\r')
		return "\\r";
	snprintf(buf, 5, "\\x%02x", s[0]);
	return buf;
}

size_t dps_escape_char(const char *p, const char *end, dps_esc_style style, char buf[5], const char **shown,
                       size_t *k)
{
	int l = dps_utf8_len((const unsigned char *)p, (const unsigned char *)end);
	const char *e = escape_of((const unsigned char *)p, l, style, buf);
	*shown = e ? e : p;
	*k = e ? strlen(e) : (size_t)l;
	/* a byte that is not UTF-8 stands for itself only; a C1 control is one
	 * '?', or the \xNN of each of its bytes */
	return e && (style == DPS_ESC_HEX || l == 0) ? 1 : (size_t)l;
}

size_t dps_escape(char *out, size_t n, const char *s, size_t len)
{
	const char *p = s, *end = s + len;
	size_t need = 0;
	while (p < end) {
		char buf[5];
		const char *shown;
		size_t k;
		size_t used = dps_escape_char(p, end, DPS_ESC_HEX, buf, &shown, &k);
		if (need + k < n)
			memcpy(out + need, shown, k);
		else if (need < n)
			n = need + 1;   /* cut before the character, not inside it */
		need += k;
		p += used;
	}
	if (n)
		out[need < n ? need : n - 1] = '\0';
	return need;
}

int dps_needs_escape(const char *s, size_t len)
{
	const char *p = s, *end = s + len;
	while (p < end) {
		char buf[5];
		const char *shown;
		size_t k;
		size_t used = dps_escape_char(p, end, DPS_ESC_HEX, buf, &shown, &k);
		if (shown != p)
			return 1;
		p += used;
	}
	return 0;
}
