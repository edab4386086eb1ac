/* explore_nnm.c: the NNM fixed points of explore's section found beside
 * the screen (explore.h): dps_fep lands both families on the energy by
 * continuation and shooting (Sec. 3.2.1), with their Floquet stability,
 * in about 0.6 s at mu = lambda = 1, too long for the keys to wait; so it
 * runs on a thread of its own, which touches nothing but its job, and
 * hands the result back by `done` (release/acquire: what the thread
 * wrote is seen after the flag is).  The screen's loop polls it. */
#include <string.h>

#include "core/frequency_energy.h"
#include "ui/explore.h"

static void *nnm_thread(void *arg)
{
	explore_nnm_job *j = arg;
	dps_control ctl = {.interrupt = &j->stop, .integrator = j->integrator, .threads = 1};
	j->st = dps_fep(&j->r, &j->E, 1, 0, &j->tol, &ctl, &j->t, NULL, NULL);
	memcpy(j->note, ctl.note, sizeof j->note);
	j->note[sizeof j->note - 1] = '\0';
	atomic_store_explicit(&j->done, 1, memory_order_release);
	return NULL;
}

int explore_nnm_start(explore_nnm_job *j, const dps_rods *r, const dps_tol *tol, int integrator, double E)
{
	explore_nnm_cancel(j);
	j->r = *r;
	j->tol = *tol;
	j->integrator = integrator;
	j->E = E;
	j->t = NULL;
	j->note[0] = '\0';
	j->stop = 0;
	atomic_store(&j->done, 0);
	if (pthread_create(&j->thread, NULL, nnm_thread, j) != 0)
		return -1;
	j->running = 1;
	return 0;
}

int explore_nnm_poll(explore_nnm_job *j)
{
	if (!j->running || !atomic_load_explicit(&j->done, memory_order_acquire))
		return 0;
	pthread_join(j->thread, NULL);
	j->running = 0;
	return 1;
}

void explore_nnm_cancel(explore_nnm_job *j)
{
	if (j->running) {
		j->stop = 1;
		pthread_join(j->thread, NULL);
		j->running = 0;
	}
	dps_table_free(j->t);
	j->t = NULL;
}
