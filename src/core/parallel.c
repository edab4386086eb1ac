/* parallel.c: the parallel map (parallel.h) over pthreads.  The queue is a
 * counter under a mutex, so items are taken in order and the first
 * failure stops the handing out with every earlier item done.  Each worker
 * appends its items' rows to a table of its own; as a worker takes its
 * items in increasing order, item i's block is the next unread one of the
 * worker that ran it, and the gathering needs only that worker and the
 * block's length per item. */
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "core/control.h"
#include "core/parallel.h"

int dps_threads_of(const dps_control *ctl)
{
	long n = ctl && ctl->threads > 0 ? ctl->threads : sysconf(_SC_NPROCESSORS_ONLN);
	return n < 1 ? 1 : n > DPS_THREADS_MAX ? DPS_THREADS_MAX : (int)n;
}

typedef struct {
	pthread_mutex_t mu;
	const dps_rows_job *job;
	const void *ud;
	dps_control *ctl;
	size_t next, done;
	size_t fail;            /* the smallest failing item so far, n when none */
	dps_status fail_st;
	dps_control fail_ctl;   /* its control: t_reached and note */
	int stop;               /* an item failed: hand out no more */
	size_t partial;         /* the steps told by the items running now (job->steps > 0) */
	size_t reported;        /* the last count given to ctl->progress */
	unsigned char *worker;  /* per item: the worker that ran it ... */
	uint32_t *count;        /* ... and the rows it appended */
	double *info;           /* per item: ninfo numbers */
} queue;

typedef struct {
	queue *q;
	int w;
	dps_table *rows;        /* the rows of this worker's items, in the order run */
	void *state;
	int have_state;
	dps_control acc;        /* what the worker's state spent, freed into it */
	long evals;
	size_t partial;         /* the steps its running item has told of */
} worker;

/* Of the whole job: every step of the items done, and those the running
 * items told of.  Under q->mu. */
static size_t steps_done(const queue *q)
{
	size_t steps = q->job->steps ? q->job->steps : 1;
	return q->done * steps + q->partial;
}

/* The calling thread tells the caller; counts only grow (a worker's item
 * that ends replaces its partial steps by all of them). */
static void report(queue *q, const worker *wk, size_t done)
{
	if (wk->w != 0 || !q->ctl || !q->ctl->progress || done <= q->reported)
		return;
	q->reported = done;
	q->ctl->progress(q->ctl->ud, done, q->job->n * (q->job->steps ? q->job->steps : 1));
}

/* wctl->progress of an item: done of the job's steps. */
static void item_progress(void *ud, size_t done, size_t total)
{
	(void)total;
	worker *wk = ud;
	queue *q = wk->q;
	if (done > q->job->steps)
		done = q->job->steps;
	pthread_mutex_lock(&q->mu);
	if (done > wk->partial) {   /* told again or less: nothing new */
		q->partial += done - wk->partial;
		wk->partial = done;
	}
	size_t all = steps_done(q);
	pthread_mutex_unlock(&q->mu);
	report(q, wk, all);
}

/* Item i on worker wk; its status. */
static dps_status run_item(worker *wk, size_t i, dps_control *wctl)
{
	const dps_rows_job *job = wk->q->job;
	double *info = wk->q->info ? wk->q->info + i * job->ninfo : NULL;
	wk->q->worker[i] = (unsigned char)wk->w;
	wk->q->count[i] = 0;
	for (size_t k = 0; info && k < job->ninfo; k++)
		info[k] = NAN;
	if (!wk->have_state) {
		dps_status st = job->worker_new ? job->worker_new(wk->q->ud, &wk->state) : DPS_OK;
		if (st != DPS_OK)
			return st;
		wk->have_state = 1;
	}
	const size_t before = wk->rows->nrows;
	dps_status st = job->item(wk->q->ud, wk->state, i, wk->rows, info, wctl);
	wk->q->count[i] = (uint32_t)(wk->rows->nrows - before);
	return st;
}

static void *queue_work(void *arg)
{
	worker *wk = arg;
	queue *q = wk->q;
	const size_t n = q->job->n;
	for (;;) {
		pthread_mutex_lock(&q->mu);
		size_t i = q->stop ? n : q->next++;
		pthread_mutex_unlock(&q->mu);
		if (i >= n)
			break;
		dps_control wctl = {.interrupt = q->ctl ? q->ctl->interrupt : NULL,
		                    .integrator = q->ctl ? q->ctl->integrator : 0, .threads = 1};
		if (q->job->steps && q->ctl && q->ctl->progress) {
			wctl.progress = item_progress;
			wctl.ud = wk;
		}
		const size_t before = wk->rows->nrows;
		dps_status st = run_item(wk, i, &wctl);
		wk->evals += wctl.rhs_evals;
		pthread_mutex_lock(&q->mu);
		q->done++;
		q->partial -= wk->partial;
		wk->partial = 0;
		size_t done = steps_done(q);
		if (st == DPS_OK && q->job->done
		    && q->job->done(q->job->done_ud, i, wk->rows->data + before * q->job->ncols, q->count[i]))
			st = DPS_EINTERRUPTED;
		if (st != DPS_OK) {
			q->stop = 1;
			if (i < q->fail) {
				q->fail = i;
				q->fail_st = st;
				q->fail_ctl = wctl;
			}
		}
		pthread_mutex_unlock(&q->mu);
		if (st == DPS_OK)
			report(q, wk, done);
	}
	if (wk->have_state && q->job->worker_free)
		q->job->worker_free(wk->state, &wk->acc);
	return NULL;
}

/* The blocks of items 0 .. items - 1 in item order, each from its
 * worker's next unread rows. */
static dps_table *gather(const queue *q, const worker *wk, size_t items)
{
	const dps_rows_job *job = q->job;
	dps_table *t = dps_table_new(job->ncols, job->names);
	size_t cursor[DPS_THREADS_MAX] = {0};
	for (size_t i = 0; t && i < items; i++) {
		const int w = q->worker[i];
		for (uint32_t r = 0; r < q->count[i]; r++)
			if (dps_table_add_row(t, wk[w].rows->data + (cursor[w] + r) * job->ncols) != 0) {
				dps_table_free(t);
				return NULL;
			}
		cursor[w] += q->count[i];
	}
	return t;
}

dps_status dps_parallel_rows(const dps_rows_job *job, const void *ud, dps_control *ctl,
                             dps_table **out, double **info, size_t *first_fail)
{
	const size_t n = job->n;
	*out = NULL;
	if (info)
		*info = NULL;
	*first_fail = n;
	queue q = {.job = job, .ud = ud, .ctl = ctl, .fail = n, .fail_st = DPS_OK};
	q.worker = malloc(n ? n : 1);
	q.count = malloc((n ? n : 1) * sizeof *q.count);
	q.info = job->ninfo ? malloc((n ? n : 1) * job->ninfo * sizeof *q.info) : NULL;
	int threads = dps_threads_of(ctl);
	if ((size_t)threads > n)
		threads = n ? (int)n : 1;
	worker wk[DPS_THREADS_MAX];
	int ok = q.worker && q.count && (!job->ninfo || q.info);
	for (int w = 0; w < threads; w++) {
		wk[w] = (worker){.q = &q, .w = w, .rows = dps_table_new(job->ncols, job->names)};
		ok = ok && wk[w].rows;
	}
	dps_status st = DPS_ENOMEM;
	if (ok) {
		pthread_mutex_init(&q.mu, NULL);
		pthread_t th[DPS_THREADS_MAX];
		int started = 1;
		for (int w = 1; w < threads; w++, started++)
			if (pthread_create(&th[w], NULL, queue_work, &wk[w]) != 0)
				break;
		queue_work(&wk[0]);
		for (int w = 1; w < started; w++)
			pthread_join(th[w], NULL);
		pthread_mutex_destroy(&q.mu);
		for (int w = 0; w < started; w++)
			if (ctl)
				ctl->rhs_evals += wk[w].evals + wk[w].acc.rhs_evals;
		st = q.fail_st;
		if (ctl && q.fail < n) {
			ctl->t_reached = q.fail_ctl.t_reached;
			if (q.fail_ctl.note[0])
				dps_note_add(ctl, "%s", q.fail_ctl.note);
		}
		const size_t total = n * (job->steps ? job->steps : 1);
		if (ctl && ctl->progress && q.fail == n && n > 0 && q.reported != total)
			ctl->progress(ctl->ud, total, total);
		*first_fail = q.fail;
		*out = gather(&q, wk, q.fail < n ? q.fail + 1 : n);
		if (!*out) {
			st = DPS_ENOMEM;
		} else if (info) {
			*info = q.info;
			q.info = NULL;
		}
	}
	for (int w = 0; w < threads; w++)
		dps_table_free(wk[w].rows);
	free(q.worker);
	free(q.count);
	free(q.info);
	return st;
}
