/* section_test.c: Poincare sections seeded on the section (dphi = 0 at
 * (psi0, dpsi0) and energy E) and from any states, on the sections phi,
 * psi and dphi in each direction, against the independent long-double
 * integration of reference.h from the same seeds; the seeds against the
 * energy (1)-(2) and the equations of motion written out again there. */
#include <math.h>

#include "core/dps_core.h"
#include "check.h"
#include "integrator.h"
#include "reference.h"

/* Every point of table t (columns orbit psi dpsi t phi E dphi psi0) of
 * the orbits from seeds y0 (4 each), crossing component var with sign
 * dir, against the reference: the worst difference of t and of the state,
 * of the energy from each seed's, and of the section variable from 0. */
typedef struct {
	double t, y, E, g;
	int dir_ok;
	size_t rows;
} worst;

static worst compare(const dps_rods *r, const dps_table *t, const double *y0, size_t n, size_t crossings,
                     int var, int dir)
{
	worst w = {0, 0, 0, 0, 1, t ? t->nrows : 0};
	const int ev = REF_SECTION(var, dir);
	for (size_t i = 0, row = 0; i < n; i++) {
		ld y[4] = {y0[4 * i], y0[4 * i + 1], y0[4 * i + 2], y0[4 * i + 3]}, tr = 0;
		const ld E0 = ref_energy(r->mu, r->lambda, y);
		for (size_t k = 0; k < crossings && row < w.rows; k++, row++) {
			if (dps_table_get(t, row, 0) != (double)(i + 1))
				break;   /* this orbit stopped short; the test counts rows */
			const double p[4] = {dps_table_get(t, row, 4), dps_table_get(t, row, 1),
			                     dps_table_get(t, row, 6), dps_table_get(t, row, 2)};
			ref_until_event(r->mu, r->lambda, y, &tr, ev, 2.5e-4L, 1e3L);
			w.t = fmax(w.t, (double)fabsl(dps_table_get(t, row, 3) - tr));
			for (int c = 0; c < 4; c++)
				w.y = fmax(w.y, (double)fabsl(p[c] - y[c]));
			w.E = fmax(w.E, (double)fabsl(ref_energy(r->mu, r->lambda, y) - E0));
			w.E = fmax(w.E, fabs(dps_table_get(t, row, 5) - (double)E0));
			w.g = fmax(w.g, fabs(p[var]));
			ld d[4];
			ref_rhs(r->mu, r->lambda, y, d);
			if (dir != 0 && (d[var] > 0) != (dir > 0))
				w.dir_ok = 0;
		}
	}
	return w;
}

static void check_worst(const char *what, worst w, size_t want)
{
	check(w.rows == want, "%s: %zu points (want %zu)", what, w.rows, want);
	check(w.t < 1e-10 && w.y < 1e-10,
	      "%s: crossing times and states equal the long-double RK4 reference to 1e-10 (worst %.1e, %.1e)",
	      what, w.t, w.y);
	/* CVODE Adams cannot project and drifts about 10x more (simulate's help) */
	const double Etol = test_integrator() == DPS_INTEGRATOR_CVODE ? 1e-11 : 1e-12;
	check(w.E < Etol, "%s: each point's energy is its seed's to %.0e (worst %.1e)", what, Etol, w.E);
	check(w.g < 1e-12 && w.dir_ok, "%s: each point is on the section (worst %.1e) and crosses it its way",
	      what, w.g);
}

int main(void)
{
	const dps_tol tol = {DPS_RTOL_DEFAULT, DPS_ATOL_DEFAULT};
	dps_control ctl = {.integrator = test_integrator()};
	const dps_rods rods[] = {{1, 1}, {0.5, 2}, {3, 0.5}};

	/* seeds on dphi = 0: the energy, dphi = 0, phi'' of the section's sign */
	for (size_t k = 0; k < sizeof rods / sizeof rods[0]; k++) {
		const dps_rods *r = &rods[k];
		dps_levels lv;
		dps_levels_of(r, &lv);
		const double E = lv.Emin + 0.3 * (lv.Esep - lv.Emin);
		double wE = 0;
		int sign_ok = 1, found = 0;
		for (int dir = -1; dir <= 1; dir += 2)
			for (double psi0 = -0.4; psi0 <= 0.41; psi0 += 0.2)
				for (double dpsi0 = -0.3; dpsi0 <= 0.31; dpsi0 += 0.3) {
					double y[4];
					dps_status st = dps_section_seed(r, E, psi0, dpsi0, dir, y);
					if (st != DPS_OK)
						continue;
					found++;
					ld Y[4] = {y[0], y[1], y[2], y[3]}, d[4];
					ref_rhs(r->mu, r->lambda, Y, d);
					wE = fmax(wE, (double)fabsl(ref_energy(r->mu, r->lambda, Y) - E));
					sign_ok &= y[2] == 0 && y[1] == psi0 && y[3] == dpsi0 && (d[2] > 0) == (dir > 0);
				}
		check(found >= 20, "mu = %g, lambda = %g: %d seeds on dphi = 0 found", r->mu, r->lambda, found);
		check(wE < 1e-14, "mu = %g, lambda = %g: the seeds have energy E to 1e-14 (worst %.1e)", r->mu,
		      r->lambda, wE);
		check(sign_ok, "mu = %g, lambda = %g: dphi = 0 at (psi0, dpsi0), phi'' of the direction's sign",
		      r->mu, r->lambda);
	}
	double y[4];
	const dps_rods eq = {1, 1};
	check(dps_section_seed(&eq, -1.4, 0.1, 2.0, -1, y) == DPS_ENOPHI0,
	      "dpsi0 = 2 at E = -1.4 leaves no potential energy to reach: DPS_ENOPHI0");
	check(dps_section_seed(&eq, -2.5, 0.1, 0, -1, y) == DPS_EENERGY, "E below Emin: DPS_EENERGY");
	check(dps_section_seed(&eq, -1.4, NAN, 0, -1, y) == DPS_EPARAM
	          && dps_section_seed(&eq, -1.4, 0, 2e3, -1, y) == DPS_EPARAM
	          && dps_section_seed(&eq, -1.4, 0, 0, 2, y) == DPS_EPARAM,
	      "psi0 nan, dpsi0 past 1000, dir 2: DPS_EPARAM");
	/* psi0 = 0, dpsi0 = 0 at the bottom energy plus a little: phi = +-phi0
	 * with phi'' of opposite signs, so each direction has its root */
	double up[4], down[4];
	check(dps_section_seed(&eq, -1.9, 0, 0, 1, up) == DPS_OK && dps_section_seed(&eq, -1.9, 0, 0, -1, down) == DPS_OK
	          && up[0] == -down[0] && down[0] > 0,
	      "from rest at psi0 = 0 the + to - seed is +phi0 (as Eq. 8's), the - to + seed -phi0");

	/* the paper's section seeded on itself, against the reference */
	for (size_t k = 0; k < sizeof rods / sizeof rods[0]; k++) {
		const dps_rods *r = &rods[k];
		dps_levels lv;
		dps_levels_of(r, &lv);
		const double E = lv.Emin + 0.4 * (lv.Esep - lv.Emin);
		const double psi0[] = {0.05, 0.2, -0.1}, dpsi0[] = {0.1, -0.2, 0.0};
		const size_t n = 3, crossings = 6;
		const dps_seeds s = {.kind = DPS_SEED_SECTION, .n = n, .E = E, .psi0 = psi0, .dpsi0 = dpsi0};
		double y0[12];
		for (size_t i = 0; i < n; i++)
			check(dps_section_seed(r, E, psi0[i], dpsi0[i], -1, y0 + 4 * i) == DPS_OK, "seed %zu starts", i + 1);
		dps_table *t = NULL;
		dps_status st = dps_poincare_seeded(r, &s, (dps_section){DPS_DPHI, -1}, crossings, 0, &tol, &ctl, &t);
		char what[80];
		snprintf(what, sizeof what, "mu = %g, lambda = %g, E = %.4g: seeds on dphi = 0", r->mu, r->lambda, E);
		check(st == DPS_OK, "%s: status ok", what);
		check_worst(what, compare(r, t, y0, n, crossings, DPS_DPHI, -1), n * crossings);
		dps_table_free(t);
	}

	/* any states, on the sections phi (- to +), psi (either way) and dpsi (+ to -) */
	const double states[] = {0.3, -0.2, 0.1, 0.4, -0.1, 0.5, 0.0, -0.3, 0.2, 0.2, 0.3, 0.1};
	const struct { int var, dir; const char *name; } secs[] = {
		{DPS_PHI, 1, "phi = 0, - to +"}, {DPS_PSI, 0, "psi = 0, either way"}, {DPS_DPSI, -1, "dpsi = 0, + to -"},
		{DPS_DPHI, 1, "dphi = 0, - to +"},
	};
	for (size_t k = 0; k < sizeof secs / sizeof secs[0]; k++) {
		const dps_rods *r = &rods[k % 3];
		const size_t n = 3, crossings = 5;
		const dps_seeds s = {.kind = DPS_SEED_STATE, .n = n, .y0 = states};
		dps_table *t = NULL;
		dps_status st = dps_poincare_seeded(r, &s, (dps_section){secs[k].var, secs[k].dir}, crossings, 0, &tol,
		                                    &ctl, &t);
		char what[80];
		snprintf(what, sizeof what, "mu = %g, lambda = %g: states on %s", r->mu, r->lambda, secs[k].name);
		check(st == DPS_OK, "%s: status ok", what);
		check_worst(what, compare(r, t, states, n, crossings, secs[k].var, secs[k].dir), n * crossings);
		dps_table_free(t);
	}

	/* from rest is the same as seeded on the section with dpsi0 = 0 where
	 * Eq. (8)'s phi0 >= 0 crosses + to - (bit for bit: the same start) */
	{
		const double psi0[] = {0.1, 0.5, -0.3}, zero[] = {0, 0, 0};
		const dps_seeds s = {.kind = DPS_SEED_SECTION, .n = 3, .E = -1.5, .psi0 = psi0, .dpsi0 = zero};
		dps_table *a = NULL, *b = NULL;
		dps_status sa = dps_poincare(&eq, -1.5, psi0, 3, 5, 1, &tol, &ctl, &a);
		dps_status sb = dps_poincare_seeded(&eq, &s, (dps_section){DPS_DPHI, -1}, 5, 1, &tol, &ctl, &b);
		int same = sa == DPS_OK && sb == DPS_OK && a->nrows == b->nrows && a->ncols == b->ncols;
		for (size_t i = 0; same && i < a->nrows * a->ncols; i++)
			same = a->data[i] == b->data[i];
		check(same, "from rest = seeded on dphi = 0 with dpsi0 = 0, bit for bit");
		dps_table_free(a);
		dps_table_free(b);
	}

	/* an orbit followed crossing by crossing (explore's), in chunks of 1,
	 * 2, 3, ... points: the reference's points, and poincare's bit for bit */
	for (size_t k = 0; k < sizeof rods / sizeof rods[0]; k++) {
		const dps_rods *r = &rods[k];
		dps_levels lv;
		dps_levels_of(r, &lv);
		const double E = lv.Emin + 0.4 * (lv.Esep - lv.Emin), psi0 = 0.15, dpsi0 = -0.1;
		const size_t crossings = 6;
		double y0[4];
		check(dps_section_seed(r, E, psi0, dpsi0, -1, y0) == DPS_OK, "the walker's seed starts");
		dps_section_orbit *o = NULL;
		dps_status st = dps_section_orbit_new(r, y0, (dps_section){DPS_DPHI, -1}, crossings, 1, &tol, &ctl, &o);
		static const char *const cols[] = {"orbit", "psi", "dpsi", "t", "phi", "E", "dphi", "psi0"};
		dps_table *w = dps_table_new(8, cols);
		int ended = 0;
		for (size_t chunk = 1; st == DPS_OK && !ended && chunk < 100; chunk++) {
			double pts[DPS_SECTION_NCOLS * 100];
			size_t got;
			st = dps_section_orbit_next(o, chunk, pts, &got, &ended, &ctl);
			for (size_t i = 0; i < got; i++) {
				double row[8] = {1};
				for (int c = 0; c < DPS_SECTION_NCOLS; c++)
					row[1 + c] = pts[DPS_SECTION_NCOLS * i + (size_t)c];
				row[7] = psi0;
				dps_table_add_row(w, row);
			}
		}
		dps_section_orbit_free(o);
		char what[80];
		snprintf(what, sizeof what, "mu = %g, lambda = %g: an orbit point by point", r->mu, r->lambda);
		check(st == DPS_OK && ended, "%s: ends with its crossings", what);
		/* the reference compares angles as integrated: wrap = 0 there */
		dps_table *a = NULL, *b = NULL;
		const dps_seeds s = {.kind = DPS_SEED_SECTION, .n = 1, .E = E, .psi0 = &psi0, .dpsi0 = &dpsi0};
		dps_poincare_seeded(r, &s, (dps_section){DPS_DPHI, -1}, crossings, 1, &tol, &ctl, &a);
		int same = a && a->nrows == w->nrows;
		for (size_t i = 0; same && i < a->nrows * a->ncols; i++)
			same = a->data[i] == w->data[i];
		check(same, "%s: poincare's points bit for bit", what);
		dps_poincare_seeded(r, &s, (dps_section){DPS_DPHI, -1}, crossings, 0, &tol, &ctl, &b);
		check_worst(what, compare(r, b, y0, 1, crossings, DPS_DPHI, -1), crossings);
		dps_table_free(a);
		dps_table_free(b);
		dps_table_free(w);
	}
	{
		const double bad[4] = {0, 0, 0, NAN};
		dps_section_orbit *o = NULL;
		check(dps_section_orbit_new(&eq, bad, (dps_section){DPS_DPHI, -1}, 5, 1, &tol, &ctl, &o) == DPS_EPARAM
		          && !o,
		      "a walker from a state that is not finite: DPS_EPARAM");
	}

	/* seeds that do not start are skipped with a note; bad ones fail */
	{
		const double psi0[] = {0.1, 0.1}, dpsi0[] = {2.0, 0.1};
		const dps_seeds s = {.kind = DPS_SEED_SECTION, .n = 2, .E = -1.4, .psi0 = psi0, .dpsi0 = dpsi0};
		dps_table *t = NULL;
		dps_status st = dps_poincare_seeded(&eq, &s, (dps_section){DPS_DPHI, -1}, 3, 1, &tol, &ctl, &t);
		check(st == DPS_OK && t && t->nrows == 3 && dps_table_get(t, 0, 0) == 2 && ctl.note[0],
		      "a seed with no phi at E is skipped, the other's 3 points kept, a note: %s", ctl.note);
		dps_table_free(t);
		const dps_seeds one = {.kind = DPS_SEED_SECTION, .n = 1, .E = -1.4, .psi0 = psi0, .dpsi0 = dpsi0};
		check(dps_poincare_seeded(&eq, &one, (dps_section){DPS_DPHI, -1}, 3, 1, &tol, &ctl, &t) == DPS_ENOPHI0
		          && !t,
		      "no seed that starts, none with a phi at E: DPS_ENOPHI0, no table");
		const double far[] = {0, 0, 0, 2e3};
		const dps_seeds bad = {.kind = DPS_SEED_STATE, .n = 1, .y0 = far};
		check(dps_poincare_seeded(&eq, &bad, (dps_section){DPS_PHI, 0}, 3, 1, &tol, &ctl, &t) == DPS_EPARAM,
		      "a state with dpsi past 1000: DPS_EPARAM");
		const dps_seeds ok = {.kind = DPS_SEED_STATE, .n = 1, .y0 = states};
		check(dps_poincare_seeded(&eq, &ok, (dps_section){4, 0}, 3, 1, &tol, &ctl, &t) == DPS_EPARAM
		          && dps_poincare_seeded(&eq, &ok, (dps_section){DPS_PHI, -2}, 3, 1, &tol, &ctl, &t) == DPS_EPARAM,
		      "a section var past dpsi or a direction of -2: DPS_EPARAM");
	}
	return check_done();
}
