/* parallel.c: a tiny work queue over pthreads for the core's independent
 * items.  The queue is a counter under a mutex: items are taken in order,
 * so the first failure stops the handing out with every earlier item done. */
#include <pthread.h>
#include <unistd.h>

#include "core/parallel.h"

int dps_threads_of(const dps_control *ctl)
{
	long n = ctl && ctl->threads > 0 ? ctl->threads : sysconf(_SC_NPROCESSORS_ONLN);
	return n < 1 ? 1 : n > DPS_THREADS_MAX ? DPS_THREADS_MAX : (int)n;
}

typedef struct {
	pthread_mutex_t mu;
	size_t n, next, done;
	size_t fail;            /* the smallest failing item so far, n when none */
	dps_status fail_st;
	double fail_t;          /* its t_reached */
	int stop;               /* an item failed: hand out no more */
	size_t reported;        /* the last done count given to ctl->progress */
	dps_item_fn fn;
	void *ud;
	dps_control *ctl;
} queue;

typedef struct {
	queue *q;
	int w;
	long evals;
} worker;

static void *queue_work(void *arg)
{
	worker *wk = arg;
	queue *q = wk->q;
	for (;;) {
		pthread_mutex_lock(&q->mu);
		size_t i = q->stop ? q->n : q->next++;
		pthread_mutex_unlock(&q->mu);
		if (i >= q->n)
			break;
		dps_control wctl = {.interrupt = q->ctl ? q->ctl->interrupt : NULL};
		dps_status st = q->fn(q->ud, wk->w, i, &wctl);
		wk->evals += wctl.rhs_evals;
		pthread_mutex_lock(&q->mu);
		size_t done = ++q->done;
		if (st != DPS_OK) {
			q->stop = 1;
			if (i < q->fail) {
				q->fail = i;
				q->fail_st = st;
				q->fail_t = wctl.t_reached;
			}
		}
		pthread_mutex_unlock(&q->mu);
		if (wk->w == 0 && st == DPS_OK && q->ctl && q->ctl->progress) {
			q->reported = done;
			q->ctl->progress(q->ctl->ud, done, q->n);
		}
	}
	return NULL;
}

dps_status dps_parallel_for(size_t n, int threads, dps_item_fn fn, void *ud, dps_control *ctl,
                            size_t *first_fail)
{
	queue q = {.n = n, .fail = n, .fail_st = DPS_OK, .fn = fn, .ud = ud, .ctl = ctl};
	pthread_mutex_init(&q.mu, NULL);
	if (threads > DPS_THREADS_MAX)
		threads = DPS_THREADS_MAX;
	if ((size_t)threads > n)
		threads = (int)n;
	worker wk[DPS_THREADS_MAX];
	pthread_t th[DPS_THREADS_MAX];
	int started = 1;
	for (int w = 0; w < threads; w++)
		wk[w] = (worker){.q = &q, .w = w};
	for (int w = 1; w < threads; w++, started++)
		if (pthread_create(&th[w], NULL, queue_work, &wk[w]) != 0)
			break;
	queue_work(&wk[0]);
	for (int w = 1; w < started; w++)
		pthread_join(th[w], NULL);
	pthread_mutex_destroy(&q.mu);
	for (int w = 0; w < started; w++)
		if (ctl)
			ctl->rhs_evals += wk[w].evals;
	if (ctl && q.fail < n)
		ctl->t_reached = q.fail_t;
	if (ctl && ctl->progress && q.fail == n && n > 0 && q.reported != n)
		ctl->progress(ctl->ud, n, n);
	*first_fail = q.fail;
	return q.fail_st;
}
