/* export_test.c: TSV and gnuplot files from the fixture plots: written
 * atomically (no temporary left, a failed write leaves nothing), TSV rows
 * as expected, and, when gnuplot is installed, every script renders with
 * exit status 0 and nothing on stderr, and the header's commands for a
 * gnuplot without a window (gnuplot-nox) work as written. */
#if !defined _XOPEN_SOURCE || _XOPEN_SOURCE < 700  /* mkdtemp */
#undef _XOPEN_SOURCE
#define _XOPEN_SOURCE 700
#endif
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "plot_fixtures.h"

#include "check.h"

static long count_lines(const char *path)
{
	FILE *f = fopen(path, "r");
	long n = 0;
	int c;
	while (f && (c = fgetc(f)) != EOF)
		n += c == '\n';
	if (f)
		fclose(f);
	return f ? n : -1;
}

static long file_size(const char *path)
{
	struct stat st;
	return stat(path, &st) == 0 ? (long)st.st_size : -1;
}

/* Files in dir other than those expected: a temporary left behind. */
static int entries(const char *dir)
{
	DIR *d = opendir(dir);
	int n = 0;
	for (struct dirent *e; d && (e = readdir(d));)
		n += e->d_name[0] != '.';
	if (d)
		closedir(d);
	return n;
}

static int have_gnuplot(void)
{
	return system("command -v gnuplot >/dev/null 2>&1") == 0;
}

/* gnuplot renders the script in the dumb terminal, silently. */
static void check_gnuplot(const char *dir, const char *gp)
{
	char cmd[1024], err[600];
	snprintf(err, sizeof err, "%s/gnuplot.err", dir);
	snprintf(cmd, sizeof cmd, "gnuplot -e 'set term dumb size 79,24' '%s' >/dev/null 2>'%s'", gp, err);
	int rc = system(cmd);
	CHECK(rc == 0, "gnuplot %s: exit status %d", gp, rc);
	CHECK(file_size(err) == 0, "gnuplot %s wrote to stderr (see %s)", gp, err);
	if (rc == 0 && file_size(err) == 0)
		unlink(err);
}

/* The header's advice for Debian's gnuplot-nox (no window terminal)
 * works as written: each command is in the header word for word, and run
 * on the script (FILE) in dir it exits 0, says nothing on stderr, and the
 * PNG is written. */
static void check_header_advice(const char *dir, const char *gp)
{
	static const char *const advice[] = {
		"gnuplot -e \"set term dumb\" FILE",
		"gnuplot -e \"set term pngcairo; set output 'fig.png'\" FILE",
	};
	char head[1024] = "";
	FILE *f = fopen(gp, "r");
	size_t n = f ? fread(head, 1, sizeof head - 1, f) : 0;
	head[n] = '\0';
	if (f)
		fclose(f);
	for (size_t k = 0; k < sizeof advice / sizeof advice[0]; k++) {
		CHECK(strstr(head, advice[k]) != NULL, "the header does not say: %s", advice[k]);
		char cmd[1400], err[600];
		snprintf(err, sizeof err, "%s/advice.err", dir);
		snprintf(cmd, sizeof cmd, "cd '%s' && %.*s'%s' >/dev/null 2>'%s'", dir,
		         (int)(strlen(advice[k]) - strlen("FILE")), advice[k], gp, err);
		int rc = system(cmd);
		CHECK(rc == 0 && file_size(err) == 0, "the header's advice failed (status %d, see %s): %s", rc, err,
		      advice[k]);
		if (rc == 0 && file_size(err) == 0)
			unlink(err);
	}
	char png[600];
	snprintf(png, sizeof png, "%s/fig.png", dir);
	CHECK(file_size(png) > 0, "the header's pngcairo advice wrote no %s", png);
	unlink(png);
}

int main(void)
{
	char dir[] = "/tmp/dps-export-XXXXXX";
	if (!mkdtemp(dir)) {
		perror("mkdtemp");
		return 1;
	}
	int gnuplot = have_gnuplot();
	static const char *names[FIX_COUNT] = {
		"time_history", "section", "section_dots", "section_nine", "energy_map", "energy_map_low", "rods", "fscan",
		"single_point", "all_equal"
	};
	for (int id = 0; id < FIX_COUNT; id++) {
		const dps_plot *p = plot_fixture((plot_fixture_id)id);
		char tsv[512], gp[512];
		snprintf(tsv, sizeof tsv, "%s/%s.tsv", dir, names[id]);
		snprintf(gp, sizeof gp, "%s/%s.gp", dir, names[id]);
		CHECK(dps_plot_write_tsv(p, tsv) == 0, "%s: write failed", tsv);
		CHECK(dps_plot_write_gnuplot(p, gp) == 0, "%s: write failed", gp);
		long rows = 0;
		for (size_t k = 0; k < p->nseries; k++)
			rows += (long)p->series[k].n;
		long want = p->heatmap ? 1 + (long)(p->heatmap->nx * p->heatmap->ny) + (rows ? 2 + rows : 0)
		                       : 1 + rows;
		CHECK(count_lines(tsv) == want, "%s: %ld lines, want %ld", tsv, count_lines(tsv), want);
		if (gnuplot)
			check_gnuplot(dir, gp);
	}
	CHECK(entries(dir) == 2 * FIX_COUNT, "a temporary file was left in %s", dir);

	/* A plot of nothing is still a script gnuplot accepts. */
	dps_plot empty;
	dps_plot_init(&empty);
	char path[512];
	snprintf(path, sizeof path, "%s/empty.gp", dir);
	CHECK(dps_plot_write_gnuplot(&empty, path) == 0, "empty plot");
	if (gnuplot) {
		check_gnuplot(dir, path);
		check_header_advice(dir, path);
	}
	unlink(path);

	/* An unwritable place fails and leaves nothing. */
	CHECK(dps_plot_write_tsv(&empty, "/nonexistent-dir/x.tsv") < 0, "write into a missing directory");

	for (int id = 0; id < FIX_COUNT; id++) {
		snprintf(path, sizeof path, "%s/%s.tsv", dir, names[id]);
		unlink(path);
		snprintf(path, sizeof path, "%s/%s.gp", dir, names[id]);
		unlink(path);
	}
	if (check_failures == 0)
		rmdir(dir);
	if (!gnuplot)
		fprintf(stderr, "gnuplot not installed: scripts not rendered\n");
	return check_done();
}
