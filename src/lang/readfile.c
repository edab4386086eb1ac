/* readfile.c: reading the files scripts are made of, and their paths. */
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "lang/readfile.h"

int dps_file_access = 1;

static int access_off(char *why, size_t nwhy)
{
	snprintf(why, nwhy, "file access is off");
	return -1;
}

static int read_error(char *why, size_t nwhy, int e)
{
	snprintf(why, nwhy, "%s", e == EINTR ? "interrupted" : strerror(e));
	return -1;
}

int dps_read_file(const char *path, char **text, size_t *len, char *why, size_t nwhy)
{
	if (!dps_file_access)
		return access_off(why, nwhy);
	int fd = open(path, O_RDONLY | O_CLOEXEC);   /* a FIFO blocks here until a writer comes */
	if (fd < 0)
		return read_error(why, nwhy, errno);
	struct stat st;
	int regular = fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
	if (!regular && S_ISDIR(st.st_mode)) {
		close(fd);
		snprintf(why, nwhy, "it is a directory");
		return -1;
	}
	if (regular && st.st_size > (off_t)DPS_MAX_SOURCE) {
		close(fd);
		snprintf(why, nwhy, "larger than %u MiB", DPS_MAX_SOURCE >> 20);
		return -1;
	}
	/* a pipe or a device has no size: read until the end or past the limit */
	size_t cap = regular ? (size_t)st.st_size + 1 : 4096, n = 0;
	char *buf = malloc(cap + 1);
	int e = buf ? 0 : ENOMEM;
	while (!e) {
		if (n == cap) {
			size_t ncap = cap > DPS_MAX_SOURCE / 2 ? DPS_MAX_SOURCE + 1 : 2 * cap;
			char *nb = realloc(buf, ncap + 1);
			if (!nb) {
				e = ENOMEM;
				break;
			}
			buf = nb;
			cap = ncap;
		}
		ssize_t got = read(fd, buf + n, cap - n);
		if (got < 0) {
			e = errno;
			break;
		}
		if (got == 0)
			break;
		n += (size_t)got;
		if (n > DPS_MAX_SOURCE) {
			free(buf);
			close(fd);
			snprintf(why, nwhy, "larger than %u MiB", DPS_MAX_SOURCE >> 20);
			return -1;
		}
	}
	close(fd);
	if (e) {
		free(buf);
		return read_error(why, nwhy, e);
	}
	buf[n] = '\0';
	*text = buf;
	*len = n;
	return 0;
}

void dps_resolve_path(const char *from, const char *name, char *out, size_t n)
{
	/* ~/ is the home directory, as the shell would have it */
	const char *home = getenv("HOME");
	if (name[0] == '~' && (name[1] == '/' || name[1] == '\0') && home && home[0]) {
		snprintf(out, n, "%s%s", home, name + 1);
		return;
	}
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
