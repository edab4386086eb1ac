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
static const char *escape_of(const unsigned char *s, int len, char buf[5])
{
	if (len == 0)
		goto hex;
	if (len == 1 && s[0] >= 0x20 && s[0] != 0x7f)
		return NULL;
	if (len == 1 && s[0] == '\n')
		return "\\n";
	if (len == 1 && s[0] == '\t')
		return "\\t";
	if (len == 1 && s[0] == '\r')
		return "\\r";
	if (len > 1 && !(len == 2 && s[0] == 0xC2 && s[1] < 0xA0))   /* U+0080-U+009F: C1 controls */
		return NULL;
hex:
	snprintf(buf, 5, "\\x%02x", s[0]);
	return buf;
}

size_t dps_escape(char *out, size_t n, const char *s, size_t len)
{
	const unsigned char *p = (const unsigned char *)s, *end = p + len;
	size_t need = 0;
	while (p < end) {
		int l = dps_utf8_len(p, end);
		char buf[5];
		const char *e = escape_of(p, l, buf);
		/* a byte that is not UTF-8, or a control: escaped one byte at a time */
		size_t k = e ? strlen(e) : (size_t)l;
		if (need + k < n)
			memcpy(out + need, e ? e : (const char *)p, k);
		else if (need < n)
			n = need + 1;   /* cut before the character, not inside it */
		need += k;
		p += e ? 1 : (size_t)l;
	}
	if (n)
		out[need < n ? need : n - 1] = '\0';
	return need;
}

int dps_needs_escape(const char *s, size_t len)
{
	const unsigned char *p = (const unsigned char *)s, *end = p + len;
	while (p < end) {
		int l = dps_utf8_len(p, end);
		char buf[5];
		if (escape_of(p, l, buf))
			return 1;
		p += l;
	}
	return 0;
}
