/* reentrant_test.c: the core keeps no global state: two Poincare sections
 * and two NNM branches computed on two threads at once give exactly the
 * results of the same calls made one after the other. */
#include <string.h>
#include <threads.h>

#include "core/dps_core.h"
#include "check.h"
#include "integrator.h"

typedef struct {
	int nnm;             /* 1: an NNM branch, 0: a Poincare section */
	double x;            /* psi0 of the section, or mode of the branch */
	dps_status st;
	dps_table *t;
} job;

static int run(void *arg)
{
	job *j = arg;
	const dps_rods r = {1, 4.0 / 3.0};
	const dps_tol tol = {DPS_RTOL_DEFAULT, DPS_ATOL_DEFAULT};
	dps_control ctl = {.integrator = test_integrator()};
	if (j->nnm) {
		const double A1[] = {0.1, 0.2, 0.3, 0.4, 0.5};
		j->st = dps_nnm(&r, (int)j->x, A1, 5, &tol, &ctl, &j->t);
	} else
		j->st = dps_poincare(&r, -2.0, &j->x, 1, 40, 1, &tol, &ctl, &j->t);
	return 0;
}

static int same(const job *a, const job *b)
{
	return a->st == DPS_OK && b->st == DPS_OK && a->t->nrows == b->t->nrows
	       && memcmp(a->t->data, b->t->data, a->t->nrows * a->t->ncols * sizeof(double)) == 0;
}

int main(void)
{
	job seq[4] = {{0, 0.2, 0, 0}, {0, -0.4, 0, 0}, {1, 1, 0, 0}, {1, 2, 0, 0}};
	job par[4];
	memcpy(par, seq, sizeof par);
	for (int k = 0; k < 4; k++)
		run(&seq[k]);
	for (int k = 0; k < 4; k += 2) {
		thrd_t a, b;
		int ok = thrd_create(&a, run, &par[k]) == thrd_success
		         && thrd_create(&b, run, &par[k + 1]) == thrd_success;
		check(ok, "two threads started");
		if (!ok)
			return 1;
		thrd_join(a, NULL);
		thrd_join(b, NULL);
	}
	check(same(&seq[0], &par[0]) && same(&seq[1], &par[1]),
	      "two Poincare orbits on two threads equal the sequential ones bit for bit");
	check(same(&seq[2], &par[2]) && same(&seq[3], &par[3]),
	      "NNM1 and NNM2 on two threads equal the sequential ones bit for bit");
	for (int k = 0; k < 4; k++) {
		dps_table_free(seq[k].t);
		dps_table_free(par[k].t);
	}
	return check_done();
}
