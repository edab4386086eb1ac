/* explore_seed.c: how long explore takes from a seed to its first points
 * on the screen (make bench; the target is 50 ms).  What the screen's
 * loop does after Enter or a click, without the terminal: the seed
 * (explore_key: phi from E, a walker started), the first slice of
 * crossings (explore_work, SLICE crossings at a time as explore_screen.c
 * asks for them) and the frame drawn with them (explore_render), timed for
 * seeds spread over the allowed region at E = -1.9, -1.5, -1.0, -0.8 (mu =
 * lambda = 1), at 80x24 and 200x60.  The loop then goes on computing for
 * at most 15 ms before the next look at the keys, so a point shows at
 * most that later than measured here.  Also: a whole orbit of 200
 * crossings, and the NNM search of n (dps_fep on its thread).
 * Usage: explore_seed [-r reps] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "ui/explore.h"
#include "ui/view.h"

#define SLICE 20

static double now_ms(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return 1e3 * (double)ts.tv_sec + 1e-6 * (double)ts.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
	const double x = *(const double *)a, y = *(const double *)b;
	return x < y ? -1 : x > y;
}

int main(int argc, char **argv)
{
	int reps = 3;
	for (int i = 1; i < argc; i++)
		if (strcmp(argv[i], "-r") == 0 && i + 1 < argc)
			reps = atoi(argv[++i]);
	const dps_rods r = {1, 1};
	const dps_tol tol = {DPS_RTOL_DEFAULT, DPS_ATOL_DEFAULT};
	const double energies[] = {-1.9, -1.5, -1.0, -0.8};
	const int sizes[2][2] = {{80, 24}, {200, 60}};
	for (int z = 0; z < 2; z++) {
		double first[400], whole[400];
		size_t n = 0;
		for (int rep = 0; rep < reps; rep++)
			for (size_t e = 0; e < sizeof energies / sizeof energies[0]; e++) {
				explore *x = malloc(sizeof *x);
				if (!x)
					return 1;
				explore_init(x, &r, &tol, DPS_INTEGRATOR_DEFAULT, energies[e], 200, sizes[z][0], sizes[z][1], 1, 1);
				dps_grid g;
				explore_render(x, &g);   /* the frame as the screen shows it before the key */
				dps_grid_free(&g);
				/* seeds over the middle of the frame: a few cells apart */
				for (int s = 0; s < 8 && n < 400; s++) {
					for (int k = 0; k < 3; k++)
						explore_key(x, s % 2 ? VIEW_KEY_LEFT : VIEW_KEY_RIGHT, 0, 0);
					explore_key(x, VIEW_KEY_UP, 0, 0);
					const size_t before = x->norb;
					const double t0 = now_ms();
					explore_key(x, '\r', 0, 0);
					if (x->norb == before)
						continue;   /* no orbit there at this E */
					explore_work(x, SLICE);
					explore_render(x, &g);
					const double t1 = now_ms();
					dps_grid_free(&g);
					while (explore_work(x, SLICE) > 0) {
					}
					whole[n] = now_ms() - t0;
					first[n++] = t1 - t0;
				}
				explore_free(x);
				free(x);
			}
		qsort(first, n, sizeof first[0], cmp);
		qsort(whole, n, sizeof whole[0], cmp);
		printf("explore %dx%d: seed to the first %d points drawn: median %.2f ms, worst %.2f ms (%zu seeds, "
		       "target 50 ms); a whole orbit of 200 crossings: median %.1f ms, worst %.1f ms\n",
		       sizes[z][0], sizes[z][1], SLICE, first[n / 2], first[n - 1], n, whole[n / 2], whole[n - 1]);
	}
	/* the NNM search, on its thread */
	explore_nnm_job j;
	memset(&j, 0, sizeof j);
	const double t0 = now_ms();
	if (explore_nnm_start(&j, &r, &tol, DPS_INTEGRATOR_DEFAULT, -1.5) != 0)
		return 1;
	while (!explore_nnm_poll(&j)) {
		struct timespec ts = {0, 1000000};
		nanosleep(&ts, NULL);
	}
	printf("explore: the NNM fixed points at E = -1.5 (n): %.0f ms, %zu rows\n", now_ms() - t0, j.t ? j.t->nrows : 0);
	explore_nnm_cancel(&j);
	return 0;
}
