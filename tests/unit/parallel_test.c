/* parallel_test.c: the parallel map of core/parallel.h on a job written
 * here, whose answer is known: item i appends i % 4 rows (i, k) and the
 * numbers (i, 2i), the early items slowest so that they finish out of
 * order.  On 1, 2, 3 and 8 threads the blocks must come back in item
 * order; after a failing item, exactly the blocks up to it (its rows
 * before the failure kept), with its status, t_reached and note; a worker
 * state that cannot be made fails the item that needed it. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/control.h"
#include "core/parallel.h"
#include "check.h"

typedef struct {
	size_t fail_at;      /* the item that fails, or n */
	int state_fails;     /* worker_new fails */
} job_data;

static dps_status worker_new(const void *ud, void **state)
{
	static int token;
	const job_data *d = ud;
	*state = &token;
	return d->state_fails ? DPS_ENOMEM : DPS_OK;
}

static void worker_free(void *state, dps_control *wctl)
{
	wctl->rhs_evals += state ? 1000 : 0;
}

static dps_status item(const void *ud, void *state, size_t i, dps_table *rows, double *info,
                       dps_control *wctl)
{
	const job_data *d = ud;
	/* costs falling with i: item 0 the slowest */
	volatile double x = 0;
	for (size_t k = 0; k < (40 - i % 40) * 20000; k++)
		x += 1e-9;
	info[0] = (double)i;
	info[1] = 2.0 * (double)i;
	wctl->rhs_evals += 1;
	for (size_t k = 0; k < i % 4; k++) {
		const double row[2] = {(double)i, (double)k};
		if (dps_table_add_row(rows, row) != 0)
			return DPS_ENOMEM;
		if (i == d->fail_at && k == 0) {
			wctl->t_reached = 0.5 * (double)i;
			dps_note_add(wctl, "item %zu failed", i);
			return DPS_EINTEGRATOR;
		}
	}
	(void)state;
	return i == d->fail_at ? DPS_EINTEGRATOR : DPS_OK;
}

static const char *const names[] = {"i", "k"};

/* The rows items 0 .. last (inclusive) give, the last cut after its first
 * row when cut is set: (i, k) in order. */
static int rows_are(const dps_table *t, size_t last, int cut)
{
	size_t r = 0;
	for (size_t i = 0; i <= last; i++)
		for (size_t k = 0; k < i % 4 && !(cut && i == last && k > 0); k++, r++)
			if (r >= t->nrows || dps_table_get(t, r, 0) != (double)i || dps_table_get(t, r, 1) != (double)k)
				return 0;
	return r == t->nrows;
}

int main(void)
{
	const size_t n = 50;
	const int threads[] = {1, 2, 3, 8};
	for (int m = 0; m < 4; m++) {
		const job_data all = {.fail_at = n};
		const dps_rows_job job = {.n = n, .ncols = 2, .names = names, .ninfo = 2, .worker_new = worker_new,
		                          .worker_free = worker_free, .item = item};
		dps_control ctl = {.threads = threads[m]};
		dps_table *t;
		double *info;
		size_t fail;
		dps_status st = dps_parallel_rows(&job, &all, &ctl, &t, &info, &fail);
		int ok = st == DPS_OK && fail == n && t && rows_are(t, n - 1, 0) && info;
		for (size_t i = 0; ok && i < n; i++)
			ok = info[2 * i] == (double)i && info[2 * i + 1] == 2.0 * (double)i;
		/* one evaluation per item, 1000 per worker state made */
		const long workers = (ctl.rhs_evals - (long)n) / 1000;
		check(ok && (ctl.rhs_evals - (long)n) % 1000 == 0 && workers >= 1 && workers <= threads[m],
		      "%d threads: %zu items, their row blocks and numbers in item order (%ld worker states)",
		      threads[m], n, workers);
		dps_table_free(t);
		free(info);

		/* item 23 fails after the first of its 3 rows: the blocks of 0 .. 23, that row kept */
		const job_data one = {.fail_at = 23};
		ctl = (dps_control){.threads = threads[m]};
		st = dps_parallel_rows(&job, &one, &ctl, &t, &info, &fail);
		ok = st == DPS_EINTEGRATOR && fail == 23 && t && rows_are(t, 23, 1) && ctl.t_reached == 11.5
		     && strcmp(ctl.note, "item 23 failed") == 0 && info && info[2 * 23] == 23.0;
		check(ok, "%d threads: item 23 fails: the blocks of items 0 .. 23 (%zu rows), its status, t_reached "
		      "and note \"%s\"",
		      threads[m], t ? t->nrows : 0, ctl.note);
		dps_table_free(t);
		free(info);

		/* no worker state: the first item fails with its status, no rows */
		const job_data nostate = {.fail_at = n, .state_fails = 1};
		ctl = (dps_control){.threads = threads[m]};
		st = dps_parallel_rows(&job, &nostate, &ctl, &t, &info, &fail);
		check(st == DPS_ENOMEM && fail == 0 && t && t->nrows == 0 && info && isnan(info[0]),
		      "%d threads: a worker state that cannot be made fails item 0 (DPS_ENOMEM, no rows)", threads[m]);
		dps_table_free(t);
		free(info);
	}
	return check_done();
}
