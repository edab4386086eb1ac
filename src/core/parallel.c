/* parallel.c: the parallel map (parallel.h) over pthreads, and over the
 * processes of an MPI run (parallel_mpi.h) when there are several.  The
 * queue is a counter under a mutex, so items are taken in order and the
 * first failure stops the handing out with every earlier item done.  A
 * worker's item appends its rows to the worker's table; once done, the
 * rows leave in item order (release): the item that is next to leave
 * leaves from that table at once, one done before its turn has its rows
 * moved (not copied) into a block of its own until then, as the rows
 * other ranks send are.  Leaving is the job's release hook, or the table
 * the map returns: each row is held once, in a block or in that table. */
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

/* What became of an item. */
enum { ITEM_RUNNING, ITEM_OK, ITEM_FAILED };

/* take's answer when the window is full: ask again once an item left */
#define TAKE_LATER SIZE_MAX

typedef struct {
	pthread_mutex_t mu;
	pthread_cond_t moved;   /* an item left, or the job stopped: take may hand out more */
	const dps_rows_job *job;
	const void *ud;
	dps_control *ctl;
	size_t next, done;
	size_t window;          /* items handed out at most past the first not yet left */
	size_t left;            /* items 0 .. left - 1 have left */
	int leaving;            /* a thread is releasing them (one at a time, in order) */
	size_t fail;            /* the smallest failing item so far, n when none */
	dps_status fail_st;
	dps_control fail_ctl;   /* its control: t_reached and note */
	int stop;               /* an item failed: hand out no more */
	size_t partial;         /* the steps told by the items running now (job->steps > 0) */
	size_t reported;        /* the last count given to ctl->progress */
	unsigned char *state;   /* per item: ITEM_* ... */
	double **block;         /* ... its rows, done and waiting for its turn (NULL: none, or in its worker's table) */
	uint32_t *count;        /* ... and how many */
	double *info;           /* per item: ninfo numbers */
	dps_table *out;         /* without job->release: the rows that left, in item order */
	long remote_evals;      /* the RHS evaluations other ranks spent */
} queue;

typedef struct {
	queue *q;
	int w;
	dps_table *rows;        /* the rows of this worker's running item */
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

/* Item i on worker wk, its rows in wk->rows (empty on entry); its status. */
static dps_status run_item(worker *wk, size_t i, dps_control *wctl)
{
	const dps_rows_job *job = wk->q->job;
	double *info = wk->q->info ? wk->q->info + i * job->ninfo : NULL;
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
	return st;
}

/* Item i failed with st (its control wctl): no more handed out, the first
 * failure recorded.  Under q->mu. */
static void fail_item(queue *q, size_t i, dps_status st, const dps_control *wctl)
{
	q->stop = 1;
	if (i < q->fail) {
		q->fail = i;
		q->fail_st = st;
		q->fail_ctl = *wctl;
	}
	pthread_cond_broadcast(&q->moved);
}

/* Item i done with status st (its control wctl) and nrows rows: counted,
 * told to the done hook, a failure recorded.  Under q->mu.  Its status
 * after the hook. */
static dps_status finish(queue *q, size_t i, dps_status st, const dps_control *wctl, const double *rows,
                         size_t nrows)
{
	q->done++;
	q->count[i] = (uint32_t)nrows;
	if (st == DPS_OK && q->job->done && q->job->done(q->job->done_ud, i, rows, nrows))
		st = DPS_EINTERRUPTED;
	if (st != DPS_OK)
		fail_item(q, i, st, wctl);
	q->state[i] = st == DPS_OK ? ITEM_OK : ITEM_FAILED;
	return st;
}

/* The rows of t moved into a block of their own (t left empty, without
 * storage), trimmed to their size; NULL for none. */
static double *detach(dps_table *t)
{
	double *d = t->data;
	const size_t cells = t->nrows * t->ncols;
	t->data = NULL;
	t->nrows = t->cap = 0;
	if (!d || cells == 0) {
		free(d);
		return NULL;
	}
	double *fit = realloc(d, cells * sizeof *d);
	return fit ? fit : d;
}

/* Item i's rows, in from, leave: to the release hook, or appended to
 * q->out (taking from's storage when q->out has none yet, so that the
 * rows are not copied, else freeing it); from is left empty.  Outside q->mu, one call at
 * a time.  0, or the status that fails item i. */
static dps_status leave(queue *q, size_t i, dps_table *from)
{
	const dps_rows_job *job = q->job;
	dps_status st = DPS_OK;
	if (job->release) {
		if (job->release(job->release_ud, i, from->data, from->nrows))
			st = DPS_EINTERRUPTED;
	} else if (q->out->nrows == 0) {
		double *d = q->out->data;
		const size_t cap = q->out->cap;
		q->out->data = from->data;
		q->out->cap = from->cap;
		q->out->nrows = from->nrows;
		from->data = d;
		from->cap = cap;
	} else {
		for (size_t r = 0; r < from->nrows && st == DPS_OK; r++)
			if (dps_table_add_row(q->out, from->data + r * job->ncols) != 0)
				st = DPS_ENOMEM;
		/* copied: the worker's room for them goes too, or a long item's
		 * would stay beside its copy */
		free(from->data);
		from->data = NULL;
		from->cap = 0;
	}
	from->nrows = 0;
	return st;
}

/* Every item whose turn it is and that is done leaves, in item order, by
 * the one thread that finds none leaving (the others go back to work):
 * the item own_i of worker own (NULL: none) from its table, the others
 * from their blocks.  Only the items before the first failure leave.
 * Under q->mu, which it lets go while the rows leave. */
static void release(queue *q, worker *own, size_t own_i)
{
	if (q->leaving)
		return;
	q->leaving = 1;
	while (q->left < q->fail && q->state[q->left] == ITEM_OK) {
		const size_t i = q->left;
		dps_table view = {.ncols = q->job->ncols, .nrows = q->count[i], .cap = q->count[i], .data = q->block[i]};
		dps_table *from = own && i == own_i ? own->rows : &view;
		q->block[i] = NULL;
		pthread_mutex_unlock(&q->mu);
		const dps_status st = leave(q, i, from);
		free(view.data);
		pthread_mutex_lock(&q->mu);
		q->left++;
		if (st != DPS_OK) {
			fail_item(q, i, st, &(dps_control){0});
			break;
		}
		pthread_cond_broadcast(&q->moved);
	}
	q->leaving = 0;
}

/* The next item to hand out, n when no more, TAKE_LATER (when not wait)
 * while the window is full.  Under q->mu. */
static size_t take_locked(queue *q, int wait)
{
	for (;;) {
		if (q->stop || q->next >= q->job->n)
			return q->job->n;
		if (q->next - q->left < q->window)
			return q->next++;
		if (!wait)
			return TAKE_LATER;
		pthread_cond_wait(&q->moved, &q->mu);
	}
}

static void *queue_work(void *arg)
{
	worker *wk = arg;
	queue *q = wk->q;
	const size_t n = q->job->n;
	for (;;) {
		pthread_mutex_lock(&q->mu);
		size_t i = take_locked(q, 1);
		pthread_mutex_unlock(&q->mu);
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
		st = finish(q, i, st, &wctl, wk->rows->data, wk->rows->nrows);
		/* its turn and no one releasing: it leaves from here, else it waits in a block */
		if (st == DPS_OK && i == q->left && !q->leaving)
			release(q, wk, i);
		else {
			q->block[i] = detach(wk->rows);
			release(q, NULL, 0);
		}
		size_t done = steps_done(q);
		pthread_mutex_unlock(&q->mu);
		if (st == DPS_OK)
			report(q, wk, done);
	}
	if (wk->have_state && q->job->worker_free)
		q->job->worker_free(wk->state, &wk->acc);
	return NULL;
}

#ifdef DPS_MPI
/* parallel_mpi.h's give: item i from another rank, its rows copied into
 * its block. */
static void remote_give(void *ud, size_t i, dps_status st, const dps_control *wctl, const double *rows,
                        size_t nrows, const double *info)
{
	queue *q = ud;
	const dps_rows_job *job = q->job;
	double *b = NULL;
	if (nrows) {
		b = malloc(nrows * job->ncols * sizeof *b);
		if (b)
			memcpy(b, rows, nrows * job->ncols * sizeof *b);
		else
			st = DPS_ENOMEM;
	}
	pthread_mutex_lock(&q->mu);
	for (size_t k = 0; q->info && k < job->ninfo; k++)
		q->info[i * job->ninfo + k] = info ? info[k] : NAN;
	q->remote_evals += wctl->rhs_evals;
	q->block[i] = b;
	finish(q, i, st, wctl, b, b ? nrows : 0);
	release(q, NULL, 0);
	pthread_mutex_unlock(&q->mu);
}

static size_t remote_take(void *ud)
{
	queue *q = ud;
	pthread_mutex_lock(&q->mu);
	size_t i = take_locked(q, 0);
	pthread_mutex_unlock(&q->mu);
	return i == TAKE_LATER ? DPS_PROCS_LATER : i;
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

/* Whether the table of a map that ended with st is kept: the rows before
 * a failure that is not the map's own are worth having. */
static int keeps_rows(dps_status st)
{
	return st == DPS_OK || st == DPS_EINTERRUPTED || st == DPS_EINTEGRATOR;
}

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
	q.state = calloc(n ? n : 1, 1);
	q.block = calloc(n ? n : 1, sizeof *q.block);
	q.count = malloc((n ? n : 1) * sizeof *q.count);
	q.info = job->ninfo ? malloc((n ? n : 1) * job->ninfo * sizeof *q.info) : NULL;
	q.out = dps_table_new(job->ncols, job->names);
	int threads = procs ? 1 : dps_threads_of(ctl);
	if ((size_t)threads > n)
		threads = n ? (int)n : 1;
	const size_t workers = procs ? (size_t)dps_procs_size() : (size_t)threads;
	/* rows that leave as they come are held for at most window items;
	 * gathered, every row is held until the end anyway */
	q.window = job->release ? DPS_PARALLEL_WINDOW * workers : n;
	worker wk[DPS_THREADS_MAX];
	int ok = q.state && q.block && q.count && (!job->ninfo || q.info) && q.out;
	for (int w = 0; w < threads; w++) {
		wk[w] = (worker){.q = &q, .w = w, .rows = dps_table_new(job->ncols, job->names)};
		ok = ok && wk[w].rows;
	}
	dps_status st = DPS_ENOMEM;
	pthread_mutex_init(&q.mu, NULL);
	pthread_cond_init(&q.moved, NULL);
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
		/* gathered: the failing item's rows after those that left before it */
		if (!job->release && q.fail < n && q.left == q.fail && q.state[q.fail] == ITEM_FAILED) {
			dps_table view = {.ncols = job->ncols, .nrows = q.count[q.fail], .cap = q.count[q.fail],
			                  .data = q.block[q.fail]};
			q.block[q.fail] = NULL;
			if (leave(&q, q.fail, &view) != DPS_OK)
				st = DPS_ENOMEM;
			free(view.data);
		}
		if (keeps_rows(st)) {
			*out = q.out;
			q.out = NULL;
		}
	}
#ifdef DPS_MPI
	else if (served) {
		pthread_join(server, NULL);
	}
#endif
	pthread_cond_destroy(&q.moved);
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
	for (size_t i = 0; q.block && i < n; i++)
		free(q.block[i]);
	dps_table_free(q.out);
	free(q.state);
	free(q.block);
	free(q.count);
	free(q.info);
	return st;
}
