/* scriptpath.c: the script search path and the listing of the installed
 * scripts (scriptpath.h).  DPS_PATH and the files under it are untrusted:
 * names and first lines reach the terminal with their control characters
 * (and bytes that are not UTF-8) replaced by '?', and every walk, list and
 * message is bounded. */
#include <dirent.h>
#include <errno.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "lang/escape.h"
#include "lang/readfile.h"
#include "lang/scriptpath.h"

#ifndef DPS_PKGDATADIR
#error "DPS_PKGDATADIR (configure's $(pkgdatadir)) comes from Makefile.am"
#endif

#define LIST_MAX_DEPTH 3        /* subdirectories below a search directory */
#define LIST_MAX_NAMES 10000    /* scripts listed per directory */

/* A bounded message that ends in "..." when the rest did not fit. */
typedef struct {
	char *s;
	size_t n, len;
	int full;
} text;

static void text_init(text *t, char *buf, size_t n)
{
	t->s = buf;
	t->n = n;
	t->len = 0;
	t->full = n < 4;
	if (n)
		buf[0] = '\0';
}

/* Append k bytes of s, each character that could act on a terminal as
 * '?' (escape.h); a cut falls between characters. */
static void text_addn(text *t, const char *s, size_t k)
{
	const char *p = s, *end = s + k;
	while (p < end && !t->full) {
		char buf[5];
		const char *shown;
		size_t w;
		size_t used = dps_escape_char(p, end, DPS_ESC_MARK, buf, &shown, &w);
		if (t->len + w + 4 > t->n) {
			memcpy(t->s + t->len, "...", 4);
			t->len += 3;
			t->full = 1;
			return;
		}
		memcpy(t->s + t->len, shown, w);
		t->len += w;
		t->s[t->len] = '\0';
		p += used;
	}
}

static void text_add(text *t, const char *s)
{
	text_addn(t, s, strlen(s));
}

/* Only a plain relative name is searched for: not absolute, no "." or ".."
 * component (so "./x.dps" is only the working directory's, and a search
 * directory cannot be left with "paper/../../x"). */
static int searchable(const char *name)
{
	if (name[0] == '\0' || name[0] == '/')
		return 0;
	for (const char *p = name; *p;) {
		size_t k = strcspn(p, "/");
		if ((k == 1 && p[0] == '.') || (k == 2 && p[0] == '.' && p[1] == '.'))
			return 0;
		p += k;
		p += strspn(p, "/");
	}
	return 1;
}

typedef struct {
	const char *s;   /* not NUL-terminated: a piece of DPS_PATH */
	int len;
	int relative;    /* skipped: a relative entry would depend on the cwd */
} search_dir;

/* The directories of steps 2 and 3: the non-empty entries of DPS_PATH (at
 * most DPS_PATH_MAX_DIRS, trailing slashes dropped), then the installed
 * scripts.  d has room for DPS_PATH_MAX_DIRS + 1. */
static int search_dirs(search_dir *d)
{
	int nd = 0;
	const char *p = getenv("DPS_PATH");
	while (p && *p && nd < DPS_PATH_MAX_DIRS) {
		size_t k = strcspn(p, ":");
		size_t len = k;
		while (len > 1 && p[len - 1] == '/')
			len--;
		if (k > 0)   /* one too long for a path fails below, with ENAMETOOLONG */
			d[nd++] = (search_dir){p, (int)len, p[0] != '/'};
		p += k;
		if (*p == ':')
			p++;
	}
	d[nd++] = (search_dir){DPS_PKGDATADIR, (int)strlen(DPS_PKGDATADIR), 0};
	return nd;
}

/* 0 when path exists, else the errno of stat. */
static int probe(const char *path)
{
	struct stat st;
	return stat(path, &st) == 0 ? 0 : errno;
}

static int give(char *out, size_t n, const char *path, char *why, size_t nwhy)
{
	if ((size_t)snprintf(out, n, "%s", path) >= n) {
		snprintf(why, nwhy, "%s", strerror(ENAMETOOLONG));
		return -1;
	}
	return 0;
}

int dps_script_find(const char *from, const char *name, char *out, size_t n, char *why, size_t nwhy)
{
	if (!dps_file_access) {
		snprintf(why, nwhy, "file access is off");
		return -1;
	}
	char cand[PATH_MAX];
	dps_resolve_path(from, name, cand, sizeof cand);
	/* a full buffer may be a cut name: never look that up */
	int err = strlen(cand) + 1 >= sizeof cand ? ENAMETOOLONG : probe(cand);
	if (err == 0)
		return give(out, n, cand, why, nwhy);
	if (!searchable(name) || (err != ENOENT && err != ENOTDIR)) {
		char shown[PATH_MAX + 4];
		text t;
		text_init(&t, shown, sizeof shown);
		text_add(&t, cand);
		if (strcmp(cand, name) != 0)   /* beside an including file elsewhere */
			snprintf(why, nwhy, "%s (tried %s)", strerror(err), shown);
		else
			snprintf(why, nwhy, "%s", strerror(err));
		return -1;
	}
	/* not here: the search directories in order; a place that cannot be
	 * checked (other than "not there") ends the search with its error */
	char tried_buf[1024], skipped_buf[512];
	text tried, skipped;
	/* room in why for both lists, the error and the brackets, so that a
	 * long list ends in "..." rather than being cut by snprintf */
	text_init(&tried, tried_buf, nwhy * 3 / 5 < sizeof tried_buf ? nwhy * 3 / 5 : sizeof tried_buf);
	text_init(&skipped, skipped_buf, nwhy / 5 < sizeof skipped_buf ? nwhy / 5 : sizeof skipped_buf);
	text_add(&tried, cand);
	search_dir d[DPS_PATH_MAX_DIRS + 1];
	int nd = search_dirs(d);
	for (int i = 0; i < nd; i++) {
		if (d[i].relative) {
			text_add(&skipped, skipped.len ? ", '" : "; DPS_PATH entries not absolute, skipped: '");
			text_addn(&skipped, d[i].s, (size_t)d[i].len);
			text_add(&skipped, "'");
			continue;
		}
		int e;
		if ((size_t)snprintf(cand, sizeof cand, "%.*s/%s", d[i].len, d[i].s, name) >= sizeof cand)
			e = ENAMETOOLONG;
		else
			e = probe(cand);
		if (e == 0)
			return give(out, n, cand, why, nwhy);
		text_add(&tried, ", ");
		text_add(&tried, cand);
		if (e != ENOENT && e != ENOTDIR) {
			err = e;
			break;
		}
	}
	snprintf(why, nwhy, "%s (tried %s%s)", strerror(err), tried.s, skipped.s);
	return -1;
}

/* ------------------------------------------------------------------ */
/* The listing                                                          */

typedef struct {
	char **v;
	size_t n, cap;
	int more;        /* names past LIST_MAX_NAMES, or no memory for them */
} names;

static void names_add(names *l, const char *s)
{
	if (l->n == LIST_MAX_NAMES) {
		l->more = 1;
		return;
	}
	if (l->n == l->cap) {
		size_t cap = l->cap ? 2 * l->cap : 32;
		char **nv = realloc(l->v, cap * sizeof *nv);
		if (!nv) {
			l->more = 1;
			return;
		}
		l->v = nv;
		l->cap = cap;
	}
	char *p = strdup(s);
	if (!p) {
		l->more = 1;
		return;
	}
	l->v[l->n++] = p;
}

static void names_free(names *l)
{
	for (size_t i = 0; i < l->n; i++)
		free(l->v[i]);
	free(l->v);
}

static int cmp_name(const void *a, const void *b)
{
	return strcmp(*(char *const *)a, *(char *const *)b);
}

static int ends_with(const char *s, const char *tail)
{
	size_t a = strlen(s), b = strlen(tail);
	return a >= b && strcmp(s + a - b, tail) == 0;
}

/* The .dps files under root/rel, as names relative to root.  Hidden
 * entries are passed; symbolic links are followed to files, never to
 * directories (no loops). */
static void walk(const char *root, const char *rel, int depth, names *out)
{
	char path[PATH_MAX];
	if ((size_t)snprintf(path, sizeof path, "%s/%s", root, rel) >= sizeof path)
		return;
	DIR *dir = opendir(path);
	if (!dir)
		return;
	const struct dirent *e;
	while ((e = readdir(dir)) != NULL) {
		if (e->d_name[0] == '.')
			continue;
		char r[PATH_MAX];
		if ((size_t)snprintf(r, sizeof r, "%s%s%s", rel, rel[0] ? "/" : "", e->d_name) >= sizeof r
		    || (size_t)snprintf(path, sizeof path, "%s/%s", root, r) >= sizeof path)
			continue;
		struct stat st;
		if (lstat(path, &st) != 0)
			continue;
		if (S_ISDIR(st.st_mode)) {
			if (depth < LIST_MAX_DEPTH)
				walk(root, r, depth + 1, out);
		} else if (ends_with(r, ".dps") && stat(path, &st) == 0 && S_ISREG(st.st_mode)) {
			names_add(out, r);
		}
	}
	closedir(dir);
}

/* The first comment line of a script (after a "#!" line), without the
 * "NAME:" it begins with when NAME is the file's own. */
static void first_comment(const char *path, text *t)
{
	FILE *f = fopen(path, "r");
	if (!f)
		return;
	char line[512];
	int ok = fgets(line, sizeof line, f) != NULL;
	if (ok && strncmp(line, "#!", 2) == 0)
		ok = fgets(line, sizeof line, f) != NULL;
	fclose(f);
	if (!ok || line[0] != '#')
		return;
	const char *s = line + strspn(line, "#");
	s += strspn(s, " \t");
	const char *slash = strrchr(path, '/');
	const char *base = slash ? slash + 1 : path;
	size_t b = strlen(base);
	if (strncmp(s, base, b) == 0 && s[b] == ':')
		s += b + 1 + strspn(s + b + 1, " \t");
	size_t k = strcspn(s, "\r\n");
	while (k > 0 && (s[k - 1] == ' ' || s[k - 1] == '\t'))
		k--;
	text_addn(t, s, k);
}

static void put_safe(FILE *f, const char *s, size_t k)
{
	char buf[PATH_MAX + 4];
	text t;
	text_init(&t, buf, sizeof buf);
	text_addn(&t, s, k);
	fputs(buf, f);
}

void dps_script_list(FILE *f)
{
	if (!dps_file_access) {
		fputs("scripts: file access is off\n", f);
		return;
	}
	fputs("Scripts that `dps NAME` and `include \"NAME\"` find from any directory, when\n"
	      "NAME is not in the working directory (for include: beside the including\n"
	      "file).  DPS_PATH's directories come first, then the installed scripts:\n", f);
	search_dir d[DPS_PATH_MAX_DIRS + 1];
	int nd = search_dirs(d);
	names lists[DPS_PATH_MAX_DIRS + 1];
	int width = 0;
	for (int i = 0; i < nd; i++) {
		lists[i] = (names){0};
		char root[PATH_MAX];
		snprintf(root, sizeof root, "%.*s", d[i].len, d[i].s);
		if (!d[i].relative)
			walk(root, "", 0, &lists[i]);
		if (lists[i].n)
			qsort(lists[i].v, lists[i].n, sizeof *lists[i].v, cmp_name);
		for (size_t j = 0; j < lists[i].n; j++) {
			int w = (int)strlen(lists[i].v[j]);
			width = w > width ? (w < 40 ? w : 40) : width;
		}
	}
	for (int i = 0; i < nd; i++) {
		char root[PATH_MAX];
		snprintf(root, sizeof root, "%.*s", d[i].len, d[i].s);
		struct stat st;
		const char *bad = d[i].relative ? "skipped, DPS_PATH entries must be absolute"
		                  : stat(root, &st) != 0 ? strerror(errno)
		                  : !S_ISDIR(st.st_mode) ? "not a directory" : NULL;
		fputc('\n', f);
		put_safe(f, root, strlen(root));
		if (bad) {
			fprintf(f, ": %s\n", bad);
			continue;
		}
		fputs(i == nd - 1 ? " (installed):\n" : ":\n", f);
		if (lists[i].n == 0)
			fputs("  (no scripts)\n", f);
		for (size_t j = 0; j < lists[i].n; j++) {
			const char *name = lists[i].v[j];
			int hidden = -1;
			for (int k = 0; k < i && hidden < 0; k++)
				if (lists[k].n && bsearch(&name, lists[k].v, lists[k].n, sizeof *lists[k].v, cmp_name))
					hidden = k;
			char buf[512];
			text t;
			text_init(&t, buf, sizeof buf);
			if (hidden >= 0) {
				text_add(&t, "(not reached: ");
				text_addn(&t, d[hidden].s, (size_t)d[hidden].len);
				text_add(&t, "/");
				text_add(&t, name);
				text_add(&t, " comes first)");
			} else {
				char path[PATH_MAX];
				if ((size_t)snprintf(path, sizeof path, "%s/%s", root, name) < sizeof path)
					first_comment(path, &t);
			}
			fputs("  ", f);
			put_safe(f, name, strlen(name));
			int pad = width - (int)strlen(name);
			if (buf[0])
				fprintf(f, "%*s  %s", pad > 0 ? pad : 0, "", buf);
			fputc('\n', f);
		}
		if (lists[i].more)
			fprintf(f, "  ... more not listed (at most %d per directory)\n", LIST_MAX_NAMES);
	}
	for (int i = 0; i < nd; i++)
		names_free(&lists[i]);
}
