/* parallel_test.c: the parallel map of core/parallel.h on a job written
 * here, whose answer is known: item i appends i % 4 rows (i, k) and the
 * numbers (i, 2i), the early items slowest so that they finish out of
 * order.  On 1, 2, 3 and 8 threads the blocks must come back in item
 * order; after a failing item, exactly the blocks up to it (its rows
 * before the failure kept), with its status, t_reached and note; a worker
 * state that cannot be made fails the item that needed it.  With a
 * release hook, the blocks leave in item order and the items handed out
 * stay within the window. */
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

/* The release test: item 0 is 50 times as slow as the others, so that
 * without the window the other workers would run far ahead of it.  Each
 * item notes whether it started past the window (the items released so
 * far, plus DPS_PARALLEL_WINDOW per worker). */
typedef struct {
	size_t window;       /* DPS_PARALLEL_WINDOW x the workers */
	size_t refuse_at;    /* release refuses this item, or n */
	_Atomic size_t released;
	_Atomic int past_window;
	int out_of_order;    /* an item released before an earlier one, or with the wrong rows */
} release_data;

static dps_status slow_head(const void *ud, void *state, size_t i, dps_table *rows, double *info,
                            dps_control *wctl)
{
	release_data *d = (release_data *)ud;
	(void)state;
	(void)wctl;
	if (i >= d->released + d->window)
		d->past_window = 1;
	volatile double x = 0;
	for (size_t k = 0; k < (i == 0 ? 50 : 1) * 100000; k++)
		x += 1e-9;
	info[0] = (double)i;
	info[1] = 2.0 * (double)i;
	for (size_t k = 0; k < i % 4; k++) {
		const double row[2] = {(double)i, (double)k};
		if (dps_table_add_row(rows, row) != 0)
			return DPS_ENOMEM;
	}
	return DPS_OK;
}

static int release_rows(void *ud, size_t i, const double *rows, size_t nrows)
{
	release_data *d = ud;
	int ok = i == d->released && nrows == i % 4;
	for (size_t k = 0; ok && k < nrows; k++)
		ok = rows[2 * k] == (double)i && rows[2 * k + 1] == (double)k;
	d->out_of_order |= !ok;
	if (i == d->refuse_at)
		return -1;
	d->released++;
	return 0;
}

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
		check(st == DPS_ENOMEM && fail == 0 && !t && !info,
		      "%d threads: a worker state that cannot be made fails item 0 (DPS_ENOMEM, no table)", threads[m]);
		dps_table_free(t);
		free(info);
	}

	/* release: the rows leave in item order, none kept, and no item is
	 * handed out past the window; a refusal stops the job there */
	for (int m = 0; m < 4; m++) {
		const size_t nt = (size_t)threads[m];
		release_data d = {.window = DPS_PARALLEL_WINDOW * nt, .refuse_at = n};
		dps_rows_job job = {.n = n, .ncols = 2, .names = names, .ninfo = 2, .item = slow_head,
		                    .release = release_rows, .release_ud = &d};
		dps_control ctl = {.threads = threads[m]};
		dps_table *t;
		double *info;
		size_t fail;
		dps_status st = dps_parallel_rows(&job, &d, &ctl, &t, &info, &fail);
		int ok = st == DPS_OK && fail == n && t && t->nrows == 0 && info && info[2 * (n - 1)] == (double)(n - 1);
		check(ok && d.released == n && !d.out_of_order && !d.past_window,
		      "%d threads: %zu items released in order with their rows, none kept, none started past the window "
		      "of %zu", threads[m], d.released, d.window);
		dps_table_free(t);
		free(info);

		d = (release_data){.window = DPS_PARALLEL_WINDOW * nt, .refuse_at = 10};
		ctl = (dps_control){.threads = threads[m]};
		st = dps_parallel_rows(&job, &d, &ctl, &t, &info, &fail);
		check(st == DPS_EINTERRUPTED && fail == 10 && d.released == 10 && !d.out_of_order && t && t->nrows == 0,
		      "%d threads: release refuses item 10: DPS_EINTERRUPTED there, items 0 .. 9 released (%zu)",
		      threads[m], d.released);
		dps_table_free(t);
		free(info);
	}
	return check_done();
}
