/* checkpoint.c: files of rows appended as they are done (checkpoint.h):
 * opened, checked against the arguments' key, read back, cut to their last
 * whole line, and appended to one checked write a row, flushed to the disk
 * at most once every DPS_CHECKPOINT_SYNC_S seconds and at the close. */
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "lang/checkpoint.h"
#include "lang/readfile.h"

struct dps_checkpoint {
	int fd;
	uint64_t key;
	size_t ncols;
	int err;        /* the errno of the first failed append, 0 when none */
	char *line;     /* room for one row */
	size_t nline;
	struct timespec synced;   /* the last fdatasync */
};

/* 1 s: a row's write alone survives a kill of the process (the kernel has
 * it); fdatasync, for a crash of the machine, takes 4 ms on the
 * development machine's disk, and the rows of an MPI run are appended by
 * rank 0's server thread, between its answers to the other ranks, so one
 * a row would keep rank 0 busy 4 ms a cell (HACKING: where rank 0 becomes
 * the bottleneck).  A crash loses at most the last second's rows, which
 * a rerun computes again. */
#define DPS_CHECKPOINT_SYNC_S 1

uint64_t dps_hash(uint64_t h, const void *p, size_t n)
{
	const unsigned char *b = p;
	for (size_t i = 0; i < n; i++) {
		h ^= b[i];
		h *= 1099511628211ull;
	}
	return h;
}

static void describe(char *why, size_t nwhy, int e)
{
	if (e == EISDIR)
		snprintf(why, nwhy, "it is a directory");
	else if (e == EWOULDBLOCK)
		snprintf(why, nwhy, "another run is using it");
	else
		snprintf(why, nwhy, "%s", strerror(e));
}

static int write_all(int fd, const char *p, size_t n)
{
	while (n > 0) {
		ssize_t w = write(fd, p, n);
		if (w < 0 && errno == EINTR)
			continue;
		if (w <= 0)
			return w < 0 ? errno : EIO;
		p += w;
		n -= (size_t)w;
	}
	return 0;
}

/* To the disk now: 0, or an errno. */
static int sync_now(dps_checkpoint *cp)
{
	clock_gettime(CLOCK_MONOTONIC, &cp->synced);
	return fdatasync(cp->fd) != 0 ? errno : 0;
}

/* To the disk when the last sync is DPS_CHECKPOINT_SYNC_S old: 0, or an
 * errno. */
static int sync_due(dps_checkpoint *cp)
{
	struct timespec now;
	clock_gettime(CLOCK_MONOTONIC, &now);
	const long long ns = (long long)(now.tv_sec - cp->synced.tv_sec) * 1000000000LL + (now.tv_nsec - cp->synced.tv_nsec);
	return ns >= DPS_CHECKPOINT_SYNC_S * 1000000000LL ? sync_now(cp) : 0;
}

/* The whole file open on fd, NUL-terminated: 0, or an errno. */
static int read_all(int fd, char **text, size_t *len)
{
	size_t cap = 4096, n = 0;
	char *t = malloc(cap);
	while (t) {
		if (n + 1 == cap) {
			char *u = cap < DPS_MAX_SOURCE ? realloc(t, cap * 2) : NULL;
			if (!u)
				break;
			t = u;
			cap *= 2;
		}
		ssize_t r = read(fd, t + n, cap - 1 - n);
		if (r < 0 && errno == EINTR)
			continue;
		if (r < 0) {
			int e = errno;
			free(t);
			return e;
		}
		if (r == 0) {
			t[n] = '\0';
			*text = t;
			*len = n;
			return 0;
		}
		n += (size_t)r;
	}
	free(t);
	return ENOMEM;
}

/* The first two lines a file of key has. */
static char *start_of(uint64_t key, const char *what, size_t ncols, const char *const *names)
{
	size_t n = 64 + strlen(what);
	for (size_t j = 0; j < ncols; j++)
		n += strlen(names[j]) + 1;
	char *s = malloc(n);
	if (!s)
		return NULL;
	size_t k = (size_t)snprintf(s, n, "# dps checkpoint %016llx: %s\n", (unsigned long long)key, what);
	for (size_t j = 0; j < ncols; j++)
		k += (size_t)snprintf(s + k, n - k, "%s\t", names[j]);
	snprintf(s + k, n - k, "check\n");
	return s;
}

/* A row's check: the hash of its text (the numbers and the tabs between
 * them) under the file's key, so that a row changed by hand, or copied
 * from another file, is told from one this program wrote. */
static uint64_t row_check(uint64_t key, const char *text, size_t n)
{
	return dps_hash(dps_hash(DPS_HASH_START, &key, sizeof key), text, n);
}

/* The rows after the first two lines, from p to end (whole lines): each
 * ncols numbers and its check, tab-separated. */
static int parse_rows(const char *p, const char *end, uint64_t key, size_t ncols, dps_table *t, char *why,
                      size_t nwhy)
{
	double row[64];
	for (int lineno = 3; p < end; lineno++) {
		const char *nl = memchr(p, '\n', (size_t)(end - p)), *f = p;
		int ok = ncols <= sizeof row / sizeof row[0];
		for (size_t j = 0; ok && j < ncols; j++) {
			char *e;
			row[j] = strtod(f, &e);
			ok = e != f && e < nl && *e == '\t';
			f = e + 1;
		}
		/* f: the check, 16 hex digits to the end of the line */
		char *e = NULL;
		const unsigned long long check = ok ? strtoull(f, &e, 16) : 0;
		if (!ok || e != nl || nl - f != 16) {
			snprintf(why, nwhy, "line %d is not a row of %zu numbers and its check", lineno, ncols);
			return -1;
		}
		if (check != row_check(key, p, (size_t)(f - 1 - p))) {
			snprintf(why, nwhy, "line %d was changed after dps wrote it (its check does not match)", lineno);
			return -1;
		}
		if (dps_table_add_row(t, row)) {
			snprintf(why, nwhy, "out of memory");
			return -1;
		}
		p = nl + 1;
	}
	return 0;
}

/* The file's text checked against start: its rows into t and the length
 * of its whole lines into *keep; -1 and why when it is not such a file. */
static int check_text(const char *text, size_t len, const char *start, uint64_t key, size_t ncols,
                      dps_table *t, size_t *keep, char *why, size_t nwhy)
{
	const char *last = len ? memrchr(text, '\n', len) : NULL;
	const size_t whole = last ? (size_t)(last - text) + 1 : 0, ns = strlen(start);
	*keep = whole;
	if (whole < ns && memcmp(text, start, len < ns ? len : ns) == 0) {
		*keep = 0;   /* the first lines were cut: start again */
		return 0;
	}
	static const char tag[] = "# dps checkpoint ";
	const char *nl1 = strchr(start, '\n');
	if (len < ns || memcmp(text, start, ns) != 0) {
		if (strncmp(text, tag, sizeof tag - 1) != 0)
			snprintf(why, nwhy, "it is not a checkpoint of dps (its first line)");
		else if (strncmp(text, start, (size_t)(nl1 - start)) == 0)
			snprintf(why, nwhy, "its columns (line 2) are not this command's");
		else
			snprintf(why, nwhy, "it was written for other arguments (its line 1 has another key)");
		return -1;
	}
	return parse_rows(text + ns, text + whole, key, ncols, t, why, nwhy);
}

int dps_checkpoint_open(const char *path, uint64_t key, const char *what, size_t ncols,
                        const char *const *names, dps_table **rows, dps_checkpoint **cp, char *why,
                        size_t nwhy)
{
	*rows = NULL;
	*cp = NULL;
	if (!dps_file_access) {
		snprintf(why, nwhy, "file access is off");
		return -1;
	}
	char *start = start_of(key, what, ncols, names), *text = NULL;
	dps_table *t = dps_table_new(ncols, names);
	dps_checkpoint *c = calloc(1, sizeof *c);
	if (!start || !t || !c) {
		snprintf(why, nwhy, "out of memory");
		goto fail_mem;
	}
	c->key = key;
	c->ncols = ncols;
	c->nline = ncols * 32 + 20;
	c->line = malloc(c->nline);
	/* as the writer of outfile.h: a link to nothing is refused, not
	 * followed to make a file where it points */
	struct stat lst;
	if (lstat(path, &lst) == 0 && S_ISLNK(lst.st_mode) && access(path, F_OK) != 0 && errno == ENOENT) {
		snprintf(why, nwhy, "it is a symbolic link to a missing file");
		c->fd = -1;
		goto fail;
	}
	c->fd = open(path, O_RDWR | O_APPEND | O_CREAT | O_CLOEXEC | O_NOCTTY, 0666);
	if (!c->line) {
		snprintf(why, nwhy, "out of memory");
		goto fail;
	}
	struct stat st;
	int e = c->fd < 0 ? errno : fstat(c->fd, &st) != 0 ? errno : 0;
	if (!e && !S_ISREG(st.st_mode)) {
		snprintf(why, nwhy, "it is not a regular file");
		goto fail;
	}
	if (!e && flock(c->fd, LOCK_EX | LOCK_NB) != 0)
		e = errno;
	size_t len = 0, keep = 0;
	if (!e)
		e = read_all(c->fd, &text, &len);
	if (e) {
		describe(why, nwhy, e);
		goto fail;
	}
	if (check_text(text, len, start, key, ncols, t, &keep, why, nwhy))
		goto fail;
	if (keep < len && ftruncate(c->fd, (off_t)keep) != 0) {
		describe(why, nwhy, errno);
		goto fail;
	}
	if ((keep == 0 && (e = write_all(c->fd, start, strlen(start))) != 0) || (e = sync_now(c)) != 0) {
		describe(why, nwhy, e);
		goto fail;
	}
	free(start);
	free(text);
	*rows = t;
	*cp = c;
	return 0;
fail:
	if (c->fd >= 0)
		close(c->fd);
	free(c->line);
fail_mem:
	free(c);
	free(start);
	free(text);
	dps_table_free(t);
	return -1;
}

int dps_checkpoint_append(dps_checkpoint *cp, const double *row)
{
	if (cp->err)
		return -1;
	size_t k = 0;
	for (size_t j = 0; j < cp->ncols && k < cp->nline; j++)
		k += (size_t)snprintf(cp->line + k, cp->nline - k, "%.17g\t", row[j]);
	if (k < cp->nline)
		k += (size_t)snprintf(cp->line + k, cp->nline - k, "%016llx\n",
		                      (unsigned long long)row_check(cp->key, cp->line, k - 1));
	cp->err = k < cp->nline ? write_all(cp->fd, cp->line, k) : ENOMEM;
	if (!cp->err)
		cp->err = sync_due(cp);
	return cp->err ? -1 : 0;
}

int dps_checkpoint_close(dps_checkpoint *cp, char *why, size_t nwhy)
{
	if (!cp)
		return 0;
	int e = cp->err;
	if (!e)
		e = sync_now(cp);
	if (close(cp->fd) != 0 && !e)
		e = errno;
	free(cp->line);
	free(cp);
	if (e)
		describe(why, nwhy, e);
	return e ? -1 : 0;
}
