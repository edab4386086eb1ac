/* grid.c: the cell grid a plot renders into, and UTF-8 text put on it
 * (decoded here, not with mbstowcs, so the result does not depend on the
 * process locale; spelled out in ASCII plots). */
#include <stdio.h>
#include <stdlib.h>

#include "ui/grid.h"

int grid_alloc(dps_grid *g, int w, int h)
{
	g->w = w, g->h = h;
	g->cells = malloc(sizeof *g->cells * (size_t)w * (size_t)h + 1);
	if (!g->cells)
		return -1;
	for (int i = 0; i < w * h; i++) {
		dps_cell blank = {L' ', DPS_COLOUR_DEFAULT, DPS_COLOUR_DEFAULT, 0};
		g->cells[i] = blank;
	}
	return 0;
}

void dps_grid_free(dps_grid *g)
{
	free(g->cells);
	g->cells = NULL;
	g->w = g->h = 0;
}

void grid_put(dps_grid *g, int x, int y, wchar_t ch, unsigned char fg, unsigned char attr)
{
	if (x < 0 || y < 0 || x >= g->w || y >= g->h)
		return;
	dps_cell *c = &g->cells[y * g->w + x];
	c->ch = ch, c->fg = fg, c->bg = DPS_COLOUR_DEFAULT, c->attr = attr;
}

wchar_t grid_utf8_next(const unsigned char **s)
{
	static const unsigned least[4] = {0, 0x80, 0x800, 0x10000};   /* shorter forms are overlong */
	const unsigned char *p = *s;
	unsigned c = *p++;
	int more = c < 0x80 ? 0 : c >= 0xF0 && c < 0xF8 ? 3 : c >= 0xE0 ? 2 : c >= 0xC0 ? 1 : -1;
	if (more < 0) {
		*s = p;
		return 0xFFFD;
	}
	c &= more == 0 ? 0x7F : 0x3F >> more;
	for (int i = 0; i < more; i++, p++) {
		if ((*p & 0xC0) != 0x80) {
			*s = p;
			return 0xFFFD;
		}
		c = c << 6 | (*p & 0x3F);
	}
	*s = p;
	if (c < least[more] || c > 0x10FFFF || (c >= 0xD800 && c < 0xE000))
		return 0xFFFD;
	return (wchar_t)c;
}

int grid_utf8_put(FILE *f, wchar_t wc)
{
	unsigned long c = (unsigned long)wc;
	char b[4];
	int n;
	if (c < 0x80)
		b[0] = (char)c, n = 1;
	else if (c < 0x800)
		b[0] = (char)(0xC0 | c >> 6), b[1] = (char)(0x80 | (c & 0x3F)), n = 2;
	else if (c < 0x10000)
		b[0] = (char)(0xE0 | c >> 12), b[1] = (char)(0x80 | (c >> 6 & 0x3F)),
		b[2] = (char)(0x80 | (c & 0x3F)), n = 3;
	else
		b[0] = (char)(0xF0 | c >> 18), b[1] = (char)(0x80 | (c >> 12 & 0x3F)),
		b[2] = (char)(0x80 | (c >> 6 & 0x3F)), b[3] = (char)(0x80 | (c & 0x3F)), n = 4;
	return fwrite(b, 1, (size_t)n, f) == (size_t)n ? 0 : -1;
}

int grid_escape(wchar_t ch, char out[8])
{
	if (!((ch >= 0 && ch < 0x20) || (ch >= 0x7F && ch < 0xA0)))
		return 0;
	if (ch == L'\n' || ch == L'\t' || ch == L'\r')
		snprintf(out, 8, "\\%c", ch == L'\n' ? 'n' : ch == L'\t' ? 't' : 'r');
	else
		snprintf(out, 8, "\\x%02x", (unsigned)ch);
	return 1;
}

/* ASCII spellings of the symbols the paper's labels use, so an ASCII
 * plot reads "phi" rather than "?". */
static const char *ascii_spelling(wchar_t ch)
{
	static const struct { wchar_t ch; const char *ascii; } table[] = {
		{L'φ', "phi"}, {L'ψ', "psi"}, {L'τ', "tau"}, {L'μ', "mu"}, {L'λ', "lambda"},
		{L'ω', "omega"}, {L'θ', "theta"}, {L'π', "pi"}, {L'ε', "eps"}, {L'Δ', "D"},
		{L'é', "e"}, {L'è', "e"}, {L'·', "."}, {L'×', "x"}, {L'–', "-"}, {L'—', "-"},
		{L'≈', "~"}, {L'≤', "<="}, {L'≥', ">="}, {L'−', "-"}, {L'²', "^2"}, {L'̇', "'"},
	};
	/* U+00C0 .. U+00FF: the letter without its accent (Æ A, ß s, þ t), each
	 * followed by its NUL */
	static const char latin1[] = "A\0A\0A\0A\0A\0A\0A\0C\0E\0E\0E\0E\0I\0I\0I\0I\0"
	                             "D\0N\0O\0O\0O\0O\0O\0x\0O\0U\0U\0U\0U\0Y\0T\0s\0"
	                             "a\0a\0a\0a\0a\0a\0a\0c\0e\0e\0e\0e\0i\0i\0i\0i\0"
	                             "d\0n\0o\0o\0o\0o\0o\0/\0o\0u\0u\0u\0u\0y\0t\0y\0";
	for (size_t i = 0; i < sizeof table / sizeof table[0]; i++)
		if (table[i].ch == ch)
			return table[i].ascii;
	if (ch >= 0xC0 && ch <= 0xFF)
		return latin1 + 2 * (ch - 0xC0);
	return "?";
}

/* Walks s as it will be drawn: one cell per code point in UTF-8, the
 * ASCII spelling otherwise, control characters spelled out (grid_escape:
 * labels come from scripts and files, and an escape sequence must not
 * reach the terminal); g == NULL only measures. */
static int text_walk(dps_grid *g, int x, int y, const char *s, int utf8, unsigned char fg, unsigned char attr)
{
	int n = 0;
	for (const unsigned char *p = (const unsigned char *)s; p && *p;) {
		wchar_t ch = grid_utf8_next(&p);
		char esc[8];
		if (grid_escape(ch, esc)) {
			for (const char *e = esc; *e; e++, n++)
				if (g)
					grid_put(g, x + n, y, (wchar_t)*e, fg, attr);
			continue;
		}
		if (utf8 || ch < 0x80) {
			if (g)
				grid_put(g, x + n, y, ch, fg, attr);
			n++;
			continue;
		}
		for (const char *a = ascii_spelling(ch); *a; a++, n++)
			if (g)
				grid_put(g, x + n, y, (wchar_t)*a, fg, attr);
	}
	return n;
}

int grid_text_width(const char *s, int utf8)
{
	return text_walk(NULL, 0, 0, s, utf8, 0, 0);
}

int grid_text(dps_grid *g, int x, int y, const char *s, int utf8, unsigned char fg, unsigned char attr)
{
	return text_walk(g, x, y, s, utf8, fg, attr);
}
