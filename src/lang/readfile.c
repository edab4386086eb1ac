/* readfile.c: file input and output for scripts. */
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "lang/print.h"
#include "lang/readfile.h"

int dps_file_access = 1;

static int access_off(char *why, size_t nwhy)
{
	snprintf(why, nwhy, "file access is off");
	return -1;
}

int dps_read_file(const char *path, char **text, size_t *len, char *why, size_t nwhy)
{
	if (!dps_file_access)
		return access_off(why, nwhy);
	FILE *f = fopen(path, "rb");
	if (!f) {
		snprintf(why, nwhy, "%s", strerror(errno));
		return -1;
	}
	struct stat st;
	if (fstat(fileno(f), &st) == 0 && S_ISDIR(st.st_mode)) {
		fclose(f);
		snprintf(why, nwhy, "it is a directory");
		return -1;
	}
	size_t cap = 4096, n = 0;
	char *buf = malloc(cap);
	while (buf) {
		if (n + 1 >= cap) {
			if (cap > DPS_MAX_SOURCE) {
				free(buf);
				fclose(f);
				snprintf(why, nwhy, "larger than %u MiB", DPS_MAX_SOURCE >> 20);
				return -1;
			}
			char *nb = realloc(buf, cap *= 2);
			if (!nb) {
				free(buf);
				buf = NULL;
				break;
			}
			buf = nb;
		}
		size_t got = fread(buf + n, 1, cap - n - 1, f);
		n += got;
		if (got == 0)
			break;
	}
	int err = ferror(f);
	fclose(f);
	if (!buf || err) {
		free(buf);
		snprintf(why, nwhy, "%s", buf ? "read error" : "out of memory");
		return -1;
	}
	buf[n] = '\0';
	*text = buf;
	*len = n;
	return 0;
}

void dps_resolve_path(const char *from, const char *name, char *out, size_t n)
{
	const char *slash = from ? strrchr(from, '/') : NULL;
	if (name[0] == '/' || !slash)
		snprintf(out, n, "%s", name);
	else
		snprintf(out, n, "%.*s/%s", (int)(slash - from), from, name);
}

char *dps_realpath(const char *path, char *out, size_t n)
{
	char buf[PATH_MAX];
	if (!realpath(path, buf))
		return NULL;
	snprintf(out, n, "%s", buf);
	return out;
}

/* A device, a pipe or a terminal is written in place: renaming a temp file
 * over /dev/stdout or /dev/full would replace the device itself (as root). */
static int save_in_place(const dps_table *t, const char *path, char *why, size_t nwhy)
{
	FILE *f = fopen(path, "w");
	if (!f) {
		snprintf(why, nwhy, "%s", strerror(errno));
		return -1;
	}
	table_print_tsv(f, t);
	int bad = fflush(f) != 0 || ferror(f);
	int saved = errno;
	if (fclose(f) != 0 && !bad) {
		bad = 1;
		saved = errno;
	}
	if (bad)
		snprintf(why, nwhy, "%s", strerror(saved));
	return bad ? -1 : 0;
}

int dps_save_tsv(const dps_table *t, const char *path, char *why, size_t nwhy)
{
	if (!dps_file_access)
		return access_off(why, nwhy);
	struct stat st;
	if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
		if (S_ISDIR(st.st_mode)) {
			snprintf(why, nwhy, "it is a directory");
			return -1;
		}
		return save_in_place(t, path, why, nwhy);
	}
	/* a symbolic link keeps pointing at the file: replace what it names */
	char target[PATH_MAX];
	if (lstat(path, &st) == 0 && S_ISLNK(st.st_mode) && realpath(path, target))
		path = target;
	char tmp[4096];
	if (snprintf(tmp, sizeof tmp, "%s.tmpXXXXXX", path) >= (int)sizeof tmp) {
		snprintf(why, nwhy, "file name too long");
		return -1;
	}
	int fd = mkstemp(tmp);
	if (fd < 0) {
		snprintf(why, nwhy, "%s", strerror(errno));
		return -1;
	}
	FILE *f = fdopen(fd, "w");
	if (!f) {
		snprintf(why, nwhy, "%s", strerror(errno));
		close(fd);
		unlink(tmp);
		return -1;
	}
	mode_t um = umask(0);
	umask(um);
	fchmod(fd, 0666 & ~um);   /* mkstemp made it 0600; give it the usual mode */
	table_print_tsv(f, t);
	int bad = fflush(f) != 0 || ferror(f) || fsync(fd) != 0;
	int saved = errno;
	bad |= fclose(f) != 0;
	if (bad || rename(tmp, path) != 0) {
		snprintf(why, nwhy, "%s", strerror(bad ? saved : errno));
		unlink(tmp);
		return -1;
	}
	return 0;
}

/* Split s in place at tabs into at most max fields. */
static size_t split_tabs(char *s, char **field, size_t max)
{
	size_t n = 0;
	for (;;) {
		if (n < max)
			field[n] = s;
		n++;
		char *t = strchr(s, '\t');
		if (!t)
			break;
		*t = '\0';
		s = t + 1;
	}
	return n;
}

int dps_load_tsv(const char *path, dps_table **out, char *why, size_t nwhy)
{
	char *text;
	size_t len;
	if (dps_read_file(path, &text, &len, why, nwhy))
		return -1;
	enum { MAXC = 256 };
	char *field[MAXC];
	char *line = text;
	int lineno = 0;
	dps_table *t = NULL;
	double row[MAXC];
	while (line && *line) {
		char *nl = strchr(line, '\n');
		if (nl)
			*nl = '\0';
		lineno++;
		size_t l = strlen(line);
		if (l && line[l - 1] == '\r')
			line[--l] = '\0';
		if (l == 0 && t) {   /* a blank line ends the first table */
			break;
		}
		size_t nf = split_tabs(line, field, MAXC);
		if (nf > MAXC) {
			snprintf(why, nwhy, "line %d has more than %d columns", lineno, MAXC);
			goto fail;
		}
		if (!t) {
			t = dps_table_new(nf, (const char *const *)field);
			if (!t) {
				snprintf(why, nwhy, "out of memory");
				goto fail;
			}
		} else {
			if (nf != t->ncols) {
				snprintf(why, nwhy, "line %d has %zu fields, the header %zu", lineno, nf, t->ncols);
				goto fail;
			}
			for (size_t j = 0; j < nf; j++) {
				char *end;
				row[j] = strtod(field[j], &end);
				if (end == field[j] || *end) {
					snprintf(why, nwhy, "line %d, column %zu: '%.40s' is not a number", lineno, j + 1, field[j]);
					goto fail;
				}
			}
			if (dps_table_add_row(t, row)) {
				snprintf(why, nwhy, "out of memory");
				goto fail;
			}
		}
		line = nl ? nl + 1 : NULL;
	}
	if (!t) {
		snprintf(why, nwhy, "the file is empty (no header line)");
		goto fail;
	}
	free(text);
	*out = t;
	return 0;
fail:
	dps_table_free(t);
	free(text);
	return -1;
}
