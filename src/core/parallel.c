/* parallel.c: the parallel map (parallel.h) over pthreads, and over the
 * processes of an MPI run (parallel_mpi.h) when there are several.  The
 * queue is a counter under a mutex, so items are taken in order and the
 * first failure stops the handing out with every earlier item done.  Each
 * worker appends its items' rows to a table of its own, and the rows that
 * other ranks send to one more; per item the gathering needs the table,
 * the block's first row and its length. */
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "config.h"
#include "core/control.h"
#include "core/parallel.h"
#include "core/procs.h"
#ifdef DPS_MPI
#include "core/parallel_mpi.h"
#endif

/* Inside an item (of this thread): a map it calls runs on its threads,
 * in this process alone. */
static _Thread_local int in_item;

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
	unsigned char *src;     /* per item: the worker that ran it (nthreads: another rank) ... */
	size_t *first;          /* ... the first row of its block in that worker's table ... */
	uint32_t *count;        /* ... and the rows in it */
	double *info;           /* per item: ninfo numbers */
	int nthreads;
	dps_table *remote;      /* the rows other ranks sent, in the order they came */
	long remote_evals;      /* the RHS evaluations other ranks spent */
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
	wk->q->src[i] = (unsigned char)wk->w;
	wk->q->first[i] = wk->rows->nrows;
	wk->q->count[i] = 0;
	for (size_t k = 0; info && k < job->ninfo; k++)
		info[k] = NAN;
	if (!wk->have_state) {
		dps_status st = job->worker_new ? job->worker_new(wk->q->ud, &wk->state) : DPS_OK;
		if (st != DPS_OK)
			return st;
		wk->have_state = 1;
	}
	in_item = 1;
	dps_status st = job->item(wk->q->ud, wk->state, i, wk->rows, info, wctl);
	in_item = 0;
	wk->q->count[i] = (uint32_t)(wk->rows->nrows - wk->q->first[i]);
	return st;
}

/* Item i done with status st (its control wctl): counted, told to the
 * done hook, a failure recorded.  Under q->mu.  Its status after the
 * hook. */
/* Item i's rows in t, whose block starts at row first; NULL for a table
 * of no rows yet (its data NULL: an offset from it, even of 0, is not C). */
static const double *item_rows(const dps_table *t, size_t first, size_t ncols)
{
	return t->data ? t->data + first * ncols : NULL;
}

static dps_status finish(queue *q, size_t i, dps_status st, const dps_control *wctl, const double *rows)
{
	q->done++;
	if (st == DPS_OK && q->job->done && q->job->done(q->job->done_ud, i, rows, q->count[i]))
		st = DPS_EINTERRUPTED;
	if (st != DPS_OK) {
		q->stop = 1;
		if (i < q->fail) {
			q->fail = i;
			q->fail_st = st;
			q->fail_ctl = *wctl;
		}
	}
	return st;
}

/* The next item to hand out, n when no more. */
static size_t take(queue *q)
{
	pthread_mutex_lock(&q->mu);
	size_t i = q->stop ? q->job->n : q->next++;
	pthread_mutex_unlock(&q->mu);
	return i;
}

static void *queue_work(void *arg)
{
	worker *wk = arg;
	queue *q = wk->q;
	const size_t n = q->job->n;
	for (;;) {
		size_t i = take(q);
		if (i >= n)
			break;
		dps_control wctl = {.interrupt = q->ctl ? q->ctl->interrupt : NULL,
		                    .integrator = q->ctl ? q->ctl->integrator : 0, .threads = 1};
		if (q->job->steps && q->ctl && q->ctl->progress) {
			wctl.progress = item_progress;
			wctl.ud = wk;
		}
		dps_status st = run_item(wk, i, &wctl);
		wk->evals += wctl.rhs_evals;
		pthread_mutex_lock(&q->mu);
		q->partial -= wk->partial;
		wk->partial = 0;
		st = finish(q, i, st, &wctl, item_rows(wk->rows, q->first[i], q->job->ncols));
		size_t done = steps_done(q);
		pthread_mutex_unlock(&q->mu);
		if (st == DPS_OK)
			report(q, wk, done);
	}
	if (wk->have_state && q->job->worker_free)
		q->job->worker_free(wk->state, &wk->acc);
	return NULL;
}

/* The blocks of items 0 .. items - 1 in item order, each from where its
 * worker, or the rank that sent it, left it. */
static dps_table *gather(const queue *q, const worker *wk, size_t items)
{
	const dps_rows_job *job = q->job;
	dps_table *t = dps_table_new(job->ncols, job->names);
	for (size_t i = 0; t && i < items; i++) {
		const dps_table *from = q->src[i] == q->nthreads ? q->remote : wk[q->src[i]].rows;
		for (uint32_t r = 0; r < q->count[i]; r++)
			if (dps_table_add_row(t, from->data + (q->first[i] + r) * job->ncols) != 0) {
				dps_table_free(t);
				return NULL;
			}
	}
	return t;
}

#ifdef DPS_MPI
/* parallel_mpi.h's give: item i from another rank, its block appended to
 * q->remote. */
static void remote_give(void *ud, size_t i, dps_status st, const dps_control *wctl, const double *rows,
                        size_t nrows, const double *info)
{
	queue *q = ud;
	const dps_rows_job *job = q->job;
	pthread_mutex_lock(&q->mu);
	q->src[i] = (unsigned char)q->nthreads;
	q->first[i] = q->remote->nrows;
	for (size_t r = 0; r < nrows; r++)
		if (dps_table_add_row(q->remote, rows + r * job->ncols) != 0) {
			st = DPS_ENOMEM;
			break;
		}
	q->count[i] = (uint32_t)(q->remote->nrows - q->first[i]);
	for (size_t k = 0; q->info && k < job->ninfo; k++)
		q->info[i * job->ninfo + k] = info ? info[k] : NAN;
	q->remote_evals += wctl->rhs_evals;
	finish(q, i, st, wctl, item_rows(q->remote, q->first[i], job->ncols));
	pthread_mutex_unlock(&q->mu);
}

static size_t remote_take(void *ud)
{
	return take(ud);
}

static void *serve(void *srv)
{
	dps_procs_serve(srv);
	return NULL;
}

/* A rank > 0: its share of the items, then rank 0's result. */
static dps_status other_rank(const dps_rows_job *job, const void *ud, dps_control *ctl, dps_table **out,
                             double **info, size_t *first_fail)
{
	in_item = 1;   /* a map inside an item stays in this process */
	dps_procs_work(job, ud, ctl);
	in_item = 0;
	dps_procs_result r;
	const int bad = dps_procs_share_result(&r, out, info, job);
	*first_fail = r.fail;
	if (ctl) {
		ctl->rhs_evals += r.evals;
		if (r.fail < job->n) {
			ctl->t_reached = r.t_reached;
			if (r.note[0])
				dps_note_add(ctl, "%s", r.note);
		}
	}
	if (bad) {
		dps_table_free(*out);
		*out = NULL;
		if (info) {
			free(*info);
			*info = NULL;
		}
		return DPS_ENOMEM;
	}
	return r.st;
}
#endif

dps_status dps_parallel_rows(const dps_rows_job *job, const void *ud, dps_control *ctl,
                             dps_table **out, double **info, size_t *first_fail)
{
	const size_t n = job->n;
	*out = NULL;
	if (info)
		*info = NULL;
	*first_fail = n;
	/* several processes: one thread each computes (one rank a core) */
	const int procs = !in_item && dps_procs_size() > 1;
#ifdef DPS_MPI
	if (procs && dps_procs_rank() > 0)
		return other_rank(job, ud, ctl, out, info, first_fail);
#endif
	queue q = {.job = job, .ud = ud, .ctl = ctl, .fail = n, .fail_st = DPS_OK};
	q.src = malloc(n ? n : 1);
	q.first = malloc((n ? n : 1) * sizeof *q.first);
	q.count = malloc((n ? n : 1) * sizeof *q.count);
	q.info = job->ninfo ? malloc((n ? n : 1) * job->ninfo * sizeof *q.info) : NULL;
	q.remote = procs ? dps_table_new(job->ncols, job->names) : NULL;
	int threads = procs ? 1 : dps_threads_of(ctl);
	if ((size_t)threads > n)
		threads = n ? (int)n : 1;
	q.nthreads = threads;
	worker wk[DPS_THREADS_MAX];
	int ok = q.src && q.first && q.count && (!job->ninfo || q.info) && (!procs || q.remote);
	for (int w = 0; w < threads; w++) {
		wk[w] = (worker){.q = &q, .w = w, .rows = dps_table_new(job->ncols, job->names)};
		ok = ok && wk[w].rows;
	}
	dps_status st = DPS_ENOMEM;
	pthread_mutex_init(&q.mu, NULL);
	q.stop = !ok;   /* the other ranks are told there is nothing */
#ifdef DPS_MPI
	dps_procs_server srv = {.job = job, .q = &q, .take = remote_take, .give = remote_give};
	pthread_t server;
	int served = 0;
	if (procs) {
		served = pthread_create(&server, NULL, serve, &srv) == 0;
		if (!served)
			dps_procs_serve(&srv);   /* no thread for it: the other ranks take every item */
	}
#endif
	if (ok) {
		pthread_t th[DPS_THREADS_MAX];
		int started = 1;
		for (int w = 1; w < threads; w++, started++)
			if (pthread_create(&th[w], NULL, queue_work, &wk[w]) != 0)
				break;
		queue_work(&wk[0]);
		for (int w = 1; w < started; w++)
			pthread_join(th[w], NULL);
#ifdef DPS_MPI
		if (served)
			pthread_join(server, NULL);
		q.remote_evals += srv.evals;
#endif
		long evals = q.remote_evals;
		for (int w = 0; w < started; w++)
			evals += wk[w].evals + wk[w].acc.rhs_evals;
		if (ctl)
			ctl->rhs_evals += evals;
		q.remote_evals = evals;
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
		if (!*out)
			st = DPS_ENOMEM;
	}
#ifdef DPS_MPI
	else if (served) {
		pthread_join(server, NULL);
	}
#endif
	pthread_mutex_destroy(&q.mu);
#ifdef DPS_MPI
	if (procs) {
		dps_procs_result r = {.st = st, .fail = *first_fail, .t_reached = q.fail_ctl.t_reached,
		                      .evals = q.remote_evals};
		memcpy(r.note, q.fail_ctl.note, sizeof r.note);
		if (dps_procs_share_result(&r, out, *out && info ? &q.info : NULL, job) != 0)
			st = DPS_ENOMEM;
	}
#endif
	if (*out && info) {
		*info = q.info;
		q.info = NULL;
	}
	for (int w = 0; w < threads; w++)
		dps_table_free(wk[w].rows);
	dps_table_free(q.remote);
	free(q.src);
	free(q.first);
	free(q.count);
	free(q.info);
	return st;
}
