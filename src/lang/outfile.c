/* outfile.c: the one writer of files a script names; the policy is in
 * outfile.h.  Regular files are never written in place (a reader, or a
 * crash, would see half a file), special files never replaced (as root a
 * rename over /dev/null would put a regular file there). */
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "lang/outfile.h"

int dps_outfile_discard;

typedef enum {
	OUT_REPLACE,    /* a temporary, renamed over target at the end */
	OUT_STREAM,     /* stdout or stderr, written through their FILE */
	OUT_IN_PLACE    /* a terminal, device or FIFO, opened as it is; /dev/null on ranks > 0 */
} out_kind;

struct dps_outfile {
	out_kind kind;
	FILE *f;
	char *tmp;      /* OUT_REPLACE */
	char *target;   /* OUT_REPLACE: what the temporary replaces */
};

static void describe(char *why, size_t nwhy, int e)
{
	if (e == EINTR)
		snprintf(why, nwhy, "interrupted");
	else if (e == EISDIR)
		snprintf(why, nwhy, "it is a directory");
	else
		snprintf(why, nwhy, "%s", strerror(e));
}

static dps_outfile *fail(dps_outfile *of, int e, char *why, size_t nwhy)
{
	if (of) {
		free(of->tmp);
		free(of->target);
		free(of);
	}
	describe(why, nwhy, e);
	errno = e;
	return NULL;
}

/* Whether st is the file open on descriptor fd. */
static int is_open_on(const struct stat *st, int fd)
{
	struct stat o;
	return fstat(fd, &o) == 0 && o.st_dev == st->st_dev && o.st_ino == st->st_ino;
}

/* The mode a new file gets from open(2): 0666 less the umask. */
static mode_t new_file_mode(void)
{
	mode_t mask = umask(0);
	umask(mask);
	return 0666 & ~mask;
}

/* A temporary in the directory of target ("DIR/.dps-XXXXXX": short, so that
 * a target name near NAME_MAX still has one), made like the file it will
 * replace: its mode, and its owner and group where we may set them. */
static int make_temp(dps_outfile *of, const struct stat *old)
{
	const char *slash = strrchr(of->target, '/');
	size_t dir = slash ? (size_t)(slash - of->target) + 1 : 0;
	of->tmp = malloc(dir + sizeof ".dps-XXXXXX");
	if (!of->tmp)
		return -1;
	memcpy(of->tmp, of->target, dir);
	memcpy(of->tmp + dir, ".dps-XXXXXX", sizeof ".dps-XXXXXX");
	int fd = mkostemp(of->tmp, O_CLOEXEC);
	if (fd < 0) {
		free(of->tmp);
		of->tmp = NULL;
		return -1;
	}
	/* another user's file becomes ours unless we may give it back (root),
	 * as with any rewrite; the group is kept when we are in it */
	if (old && (old->st_uid != geteuid() || old->st_gid != getegid())
	    && fchown(fd, old->st_uid, old->st_gid) != 0 && fchown(fd, (uid_t)-1, old->st_gid) != 0)
		errno = 0;
	/* after fchown, which may clear the set-id bits */
	if (fchmod(fd, old ? old->st_mode & 07777 : new_file_mode()) != 0 || !(of->f = fdopen(fd, "w"))) {
		int e = errno;
		close(fd);
		unlink(of->tmp);
		errno = e;
		return -1;
	}
	return 0;
}

dps_outfile *dps_outfile_open(const char *path, char *why, size_t nwhy)
{
	dps_outfile *of = calloc(1, sizeof *of);
	if (!of)
		return fail(NULL, ENOMEM, why, nwhy);
	if (dps_outfile_discard) {
		of->kind = OUT_IN_PLACE;
		return (of->f = fopen("/dev/null", "we")) ? of : fail(of, errno, why, nwhy);
	}
	struct stat st, lst;
	int exists = stat(path, &st) == 0;
	if (!exists && errno != ENOENT)
		return fail(of, errno, why, nwhy);
	if (!exists && lstat(path, &lst) == 0 && S_ISLNK(lst.st_mode)) {
		fail(of, ENOENT, why, nwhy);
		snprintf(why, nwhy, "it is a symbolic link to a missing file");
		return NULL;
	}
	if (exists && (is_open_on(&st, STDOUT_FILENO) || is_open_on(&st, STDERR_FILENO))) {
		of->kind = OUT_STREAM;
		of->f = is_open_on(&st, STDOUT_FILENO) ? stdout : stderr;
		return of;
	}
	if (exists && S_ISDIR(st.st_mode))
		return fail(of, EISDIR, why, nwhy);
	if (exists && !S_ISREG(st.st_mode)) {
		int fd = open(path, O_WRONLY | O_NOCTTY | O_CLOEXEC);
		if (fd < 0)
			return fail(of, errno, why, nwhy);
		of->kind = OUT_IN_PLACE;
		if (!(of->f = fdopen(fd, "w"))) {
			int e = errno;
			close(fd);
			return fail(of, e, why, nwhy);
		}
		return of;
	}
	/* a regular file or a new name; through a link, the file it names */
	char real[PATH_MAX];
	int link = exists && lstat(path, &lst) == 0 && S_ISLNK(lst.st_mode);
	if (link && !realpath(path, real))
		return fail(of, errno, why, nwhy);
	of->kind = OUT_REPLACE;
	of->target = strdup(link ? real : path);
	if (!of->target)
		return fail(of, ENOMEM, why, nwhy);
	if (make_temp(of, exists ? &st : NULL))
		return fail(of, errno ? errno : ENOMEM, why, nwhy);
	return of;
}

FILE *dps_outfile_stream(dps_outfile *of)
{
	return of->f;
}

/* The rename is on the disk only once the directory is. */
static void sync_directory(const char *target)
{
	const char *slash = strrchr(target, '/');
	char dir[PATH_MAX];
	if (!slash)
		snprintf(dir, sizeof dir, ".");
	else
		snprintf(dir, sizeof dir, "%.*s", (int)(slash - target) + 1, target);
	int fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
	if (fd >= 0) {
		fsync(fd);   /* some file systems refuse it: the file itself is synced */
		close(fd);
	}
}

int dps_outfile_close(dps_outfile *of, int ok, char *why, size_t nwhy)
{
	int e = 0;
	errno = 0;
	if (fflush(of->f) != 0 || ferror(of->f))
		e = errno ? errno : EIO;
	if (of->kind == OUT_REPLACE && ok && !e && fsync(fileno(of->f)) != 0)
		e = errno;
	if (of->kind != OUT_STREAM && fclose(of->f) != 0 && !e)
		e = errno ? errno : EIO;
	if (of->kind == OUT_REPLACE) {
		if (ok && !e && rename(of->tmp, of->target) != 0)
			e = errno;
		if (!ok || e)
			unlink(of->tmp);
		else
			sync_directory(of->target);
	}
	free(of->tmp);
	free(of->target);
	free(of);
	if (!e)
		return 0;
	describe(why, nwhy, e);
	errno = e;
	return -1;
}
