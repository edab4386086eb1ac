/* explore_test.c: explore's state and keys without a terminal (explore.c):
 * the energy boundary against the energy (1)-(2) of dps_energy, seeds
 * inside and outside it, an orbit's points against poincare's from the
 * same seed (bit for bit), the energy keys dropping the seeds that lose
 * their orbit, the table it returns, and the NNM fixed points: each is a
 * fixed point of the map (poincare from it returns there in one crossing
 * to 1e-8) and its A2 is nnm's at the same A1 to 1e-9. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "check.h"
#include "core/lyapunov.h"
#include "ui/explore.h"
#include "ui/view.h"

static void finish(explore *x)
{
	while (explore_work(x, 20) > 0) {
	}
}

int main(void)
{
	const dps_rods r = {1, 1};
	const dps_tol tol = {DPS_RTOL_DEFAULT, DPS_ATOL_DEFAULT};
	explore *x = malloc(sizeof *x);
	if (!x)
		return 1;
	explore_init(x, &r, &tol, DPS_INTEGRATOR_DEFAULT, -1.5, 50, 80, 24, 1, 0);

	/* the boundary: all of E - V(0, psi) kinetic, at dphi = 0 */
	double wE = 0;
	size_t finite = 0;
	for (size_t i = 0; i < x->nb; i++) {
		if (isnan(x->bx[i]))
			continue;
		const double y[4] = {0, x->bx[i], 0, x->by[i]};
		wE = fmax(wE, fabs(dps_energy(&r, y) - x->E));
		finite++;
		CHECK(x->bx[i] >= x->x0 && x->bx[i] <= x->x1 && x->by[i] >= x->y0 && x->by[i] <= x->y1,
		      "boundary point %zu inside the frame", i);
	}
	check(finite > 300 && wE < 1e-12, "the boundary's %zu points have energy E = -1.5 (Eqs. 1-2) to 1e-12 "
	      "(worst %.1e)", finite, wE);
	check(fabs(x->x1 - 1.08 * acos(0.0)) < 1e-12, "at E = -1.5 the frame reaches 1.08 pi/2 in psi");

	/* seeds: inside, outside */
	check(explore_seed(x, 0.3, 0.1) == 0 && x->norb == 1, "a seed inside the boundary starts an orbit");
	check(explore_seed(x, 0.3, 1.9) != 0 && x->norb == 1 && x->message[0],
	      "a seed beyond it does not, and says why: %s", x->message);
	finish(x);
	const dps_seeds s = {.kind = DPS_SEED_SECTION, .n = 1, .E = -1.5, .psi0 = &x->orb[0].psi0,
	                     .dpsi0 = &x->orb[0].dpsi0};
	dps_control ctl = {0};
	dps_table *p = NULL;
	dps_poincare_seeded(&r, &s, (dps_section){DPS_DPHI, -1}, 50, 1, &tol, &ctl, &p);
	int same = p && p->nrows == x->orb[0].n;
	for (size_t i = 0; same && i < p->nrows; i++)
		for (size_t c = 0; c < DPS_SECTION_NCOLS; c++)
			same &= dps_table_get(p, i, c + 1) == x->orb[0].pts[i * DPS_SECTION_NCOLS + c];
	check(same, "the orbit's 50 points are poincare's from the same seed, bit for bit");
	dps_table_free(p);

	/* the energy: a seed near the boundary loses its orbit as E falls */
	check(explore_seed(x, 1.45, 0) == 0, "a seed at psi = 1.45, near the edge of E = -1.5 (pi/2)");
	explore_key(x, '-', 0, 0);
	check(fabs(x->E - -1.6) < 1e-12 && x->norb == 1 && strstr(x->message, "1 seed dropped"),
	      "- lowers E by 0.1 and drops the seed with no orbit there: %s", x->message);
	explore_key(x, ']', 0, 0);
	check(fabs(x->E - -1.59) < 1e-12, "] raises E by 0.01");
	{
		/* ] came before a screen showed the drop: the screen still says it */
		dps_grid g;
		char top[200] = "";
		if (explore_render(x, &g) == 0) {
			for (int c = 0; c < g.w && c < (int)sizeof top - 1; c++)
				top[c] = g.cells[c].ch < 128 ? (char)g.cells[c].ch : '?';
			top[g.w < (int)sizeof top - 1 ? g.w : (int)sizeof top - 1] = 0;
			dps_grid_free(&g);
		}
		check(strstr(top, "1 seed dropped since the last screen") != NULL,
		      "a drop not yet drawn is said on the next screen: %s", top);
	}
	explore_key(x, 'C', 0, 0);
	check(x->crossings == 100, "C doubles the crossings");
	finish(x);
	check(x->orb[0].n == 100, "the orbit is computed again with 100 points");
	explore_key(x, 'M', 0, 0);
	explore_key(x, 'm', 0, 0);
	check(x->r.mu == 1, "M then m gives mu back exactly");

	/* the NNM fixed points at E = -1.5 */
	explore_key(x, '+', 0, 0);
	explore_key(x, '[', 0, 0);
	explore_key(x, 'c', 0, 0);
	check(fabs(x->E - -1.5) < 1e-12 && x->crossings == 50, "back at E = -1.5, 50 crossings");
	explore_key(x, 'n', 0, 0);
	for (int i = 0; i < 30000 && !explore_nnm_take(x); i++) {
		struct timespec ts = {0, 1000000};
		nanosleep(&ts, NULL);
	}
	dps_table *t = explore_seeds_table(x);
	check(t && t->nrows == 3, "the table: the seed and the two fixed points");
	for (size_t i = 1; t && i < t->nrows; i++) {
		const int mode = (int)dps_table_get(t, i, 8);
		const double psi0 = dps_table_get(t, i, 1), phi0 = dps_table_get(t, i, 3);
		dps_table *a = NULL, *q = NULL;
		dps_control c2 = {0};
		dps_nnm(&r, mode, &phi0, 1, &tol, &c2, &a);
		check(a && fabs(dps_table_get(a, 0, 1) - psi0) < 1e-9 && fabs(dps_table_get(a, 0, 4) - -1.5) < 1e-9,
		      "NNM%d: A2 = %.10f and E are nnm's at A1 = %.10f to 1e-9", mode, psi0, phi0);
		const double zero = 0;
		const dps_seeds f = {.kind = DPS_SEED_SECTION, .n = 1, .E = -1.5, .psi0 = &psi0, .dpsi0 = &zero};
		dps_poincare_seeded(&r, &f, (dps_section){DPS_DPHI, -1}, 1, 1, &tol, &c2, &q);
		check(q && q->nrows == 1 && fabs(dps_table_get(q, 0, 1) - psi0) < 1e-8 && fabs(dps_table_get(q, 0, 2)) < 1e-8,
		      "NNM%d: (%.10f, 0) is a fixed point of the map to 1e-8", mode, psi0);
		dps_table_free(a);
		dps_table_free(q);
	}
	dps_table_free(t);

	/* the keys' own ends */
	check(explore_key(x, 'q', 0, 0) == EXPLORE_QUIT && explore_key(x, 3, 0, 0) == EXPLORE_INTERRUPT
	          && explore_key(x, 's', 0, 0) == EXPLORE_SAVE && explore_key(x, 'e', 0, 0) == EXPLORE_EXPORT
	          && explore_key(x, 26, 0, 0) == EXPLORE_SUSPEND,
	      "q, Ctrl-C, s, e and Ctrl-Z are the shell's to carry out");
	explore_key(x, 'x', 0, 0);
	check(x->norb == 2, "x drops the seeded orbits, the fixed points stay");
	explore_key(x, 'n', 0, 0);
	check(x->norb == 0, "n again takes the fixed points off");

	/* o selects the orbit nearest the cursor and measures its lambda_max
	 * as lyapunov does; a seed with dpsi0 = 0 on dphi = 0 is at rest, a
	 * cell of lyapunov's own map when its phi0 is the same */
	check(explore_seed(x, 0.3, 0) == 0 && explore_seed(x, -0.9, 0.4) == 0, "two seeds");
	finish(x);
	dps_grid g = {0, 0, NULL};
	check(explore_render(x, &g) == 0, "the section renders (the cursor's map)");
	explore_key(x, 'o', 0, 0);
	const size_t sel = x->sel;
	check(sel == 1 && isfinite(x->orb[0].lyap) && strstr(x->message, "lambda_max"),
	      "o at the middle selects orbit 1 (psi0 0.3, the nearer) and says its lambda_max: %s", x->message);
	double y0[4], lam = NAN, dE = NAN;
	dps_control c3 = {0};
	dps_section_seed(&r, -1.5, 0.3, 0, -1, y0);
	dps_lyapunov_orbit(&r, y0, 200, &tol, &c3, &lam, &dE);
	check(lam == x->orb[0].lyap, "its lambda_max is dps_lyapunov_orbit's from its seed over t = 200, bit for bit");
	const double Es = -1.5, ps = 0.3;
	dps_table *ly = NULL;
	dps_lyapunov(&r, &Es, 1, &ps, 1, 200, &tol, &c3, &ly);
	const double lphi0 = ly ? dps_table_get(ly, 0, 2) : NAN;
	const double yr[4] = {lphi0, 0.3, 0, 0};
	dps_lyapunov_orbit(&r, yr, 200, &tol, &c3, &lam, &dE);
	check(ly && lam == dps_table_get(ly, 0, 3) && fabs(fabs(lphi0) - fabs(y0[0])) < 1e-14,
	      "from lyapunov's own start (E -1.5, psi0 0.3, phi0 %.6f) it is that cell's lambda_max bit for bit "
	      "(%.6g), and explore's seed is that rest state up to the sign of phi0", lphi0, lam);
	dps_table_free(ly);
	dps_table *st = explore_seeds_table(x);
	check(st && st->ncols == 11 && dps_table_get(st, 0, 10) == x->orb[0].lyap && isnan(dps_table_get(st, 1, 10)),
	      "the table's lambda_max: orbit 1's, nan for the orbit not selected");
	dps_table_free(st);

	/* t: its history from the seed, the energy held */
	explore_key(x, 't', 0, 0);
	const dps_table *h = x->history;
	double wH = 0;
	for (size_t i = 0; h && i < h->nrows; i++)
		wH = fmax(wH, fabs(dps_table_get(h, i, 5) - -1.5));
	check(h && h->nrows == 801 && dps_table_get(h, 0, 1) == x->orb[0].phi0 && dps_table_get(h, 0, 2) == 0.3
	          && wH < 1e-10,
	      "t shows 801 rows of psi(t), phi(t) from the seed over t = 40, E(t) = -1.5 to 1e-10 (worst %.1e)", wH);
	dps_grid_free(&g);
	check(explore_render(x, &g) == 0, "the history renders");
	explore_key(x, '+', 0, 0);
	check(x->E == -1.5 && x->history && strstr(x->message, "t goes back"),
	      "+ waits while the history is shown, and says how to go back");
	explore_key(x, 't', 0, 0);
	check(!x->history && x->sel == 1, "t again: the section, orbit 1 still selected");
	explore_key(x, 'u', 0, 0);
	check(x->sel == 0 && x->norb == 1, "u drops the last orbit and the selection");
	dps_grid_free(&g);
	explore_free(x);
	free(x);
	return check_done();
}
