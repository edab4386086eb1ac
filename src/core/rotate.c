/* rotate.c: the rotations of one rod above its separatrix energy
 * (rotate.h): the shooting from the upright point to the hanging one at
 * T/2 as the follower's hook (family.h), seeded from the spinning rod
 * alone and followed both ways in E. */
#include <math.h>
#include <stdio.h>

#include "core/control.h"
#include "core/rotate.h"
#include "core/variational.h"

/* The orbit and its deviations by dphi(0) and dpsi(0). */
#define ROT_DIM (DPS_NSTATE + 8)

/* G's error (radians) at the default rtol.  Measured through the rows it
 * bounds: with 4e-12 (the brake condition's, branch_brake.c) the rows'
 * estimated error over their error against rtol = 1e-15 (rows of w1, w2,
 * omega, period relative to max(1, |x|), rtol 1e-10, where both are
 * large) was 56 to 3200 on psi and phi of mu = 1, lambda = 1, 4/3, 0.1
 * and mu = 3, lambda = 1/2 (the actual errors scale with rtol: 1.0e-10,
 * 9.9e-12, 1.1e-12, 1.2e-13 at 1e-10 .. 1e-13 for psi, equal rods).  A
 * tenth of it keeps the estimate above the error by 5.6 or more. */
#define ROT_ERR 4e-13

/* Quadrature points of the seed's period. */
#define ROT_SEED_POINTS 512

typedef struct {
	const dps_rods *r;
	int spin;
	double q0[2];        /* the upright point at t = 0 */
	double Tlin;         /* x[2] = T / Tlin */
	dps_integ *sys;      /* the orbit and its deviations (DOP853) */
	dps_control *ctl;
} rot;

/* Whether rod k (0 phi, 1 psi) turns in the rotations of `spin`. */
static int spins(int spin, int k)
{
	return spin == DPS_SPIN_BOTH || spin == (k == 0 ? DPS_SPIN_PHI : DPS_SPIN_PSI);
}

double dps_rotate_top_energy(const dps_rods *r, int spin)
{
	dps_levels lv;
	dps_levels_of(r, &lv);
	return spin == DPS_SPIN_BOTH ? lv.Emax + DPS_ROT_BOTH_SPAN * (lv.Emax - lv.Emin) : lv.Emax;
}

void dps_rotate_top(const dps_rods *r, int spin, double q[2], double *Etop)
{
	q[0] = spins(spin, 0) ? DPS_PI : 0;
	q[1] = spins(spin, 1) ? DPS_PI : 0;
	const double y[4] = {q[0], q[1], 0, 0};
	*Etop = dps_energy(r, y);
}

static void rot_start(void *ud, const double x[3], double y[4], double dy[8])
{
	const rot *o = ud;
	y[DPS_PHI] = o->q0[0];
	y[DPS_PSI] = o->q0[1];
	y[DPS_DPHI] = x[0];
	y[DPS_DPSI] = x[1];
	static const double d[8] = {0, 0, 0, 0, 1, 0, 0, 1};
	for (int i = 0; i < 8; i++)
		dy[i] = d[i];
}

/* From the upright point with velocities (x[0], x[1]) to t: Y. */
static dps_status rot_run(rot *o, const double x[3], double t, double Y[ROT_DIM])
{
	const double Y0[ROT_DIM] = {o->q0[0], o->q0[1], x[0], x[1], 0, 0, 1, 0, 0, 0, 0, 1};
	dps_status st = dps_integ_start(o->sys, Y0, DPS_EVENT_NONE);
	return st == DPS_OK ? dps_integ_advance(o->sys, t, t, Y, o->ctl) : st;
}

/* The hanging point half a turn on: q0 + pi along each spinning rod. */
static void rot_half(const rot *o, double q[2])
{
	q[0] = o->q0[0] + (spins(o->spin, 0) ? DPS_PI : 0);
	q[1] = o->q0[1] + (spins(o->spin, 1) ? DPS_PI : 0);
}

/* G = (phi, psi)(T/2) - the hanging point; d/dw1, d/dw2 from the
 * deviations, d/dx[2] = (Tlin/2) (dphi, dpsi)(T/2). */
static int rot_residual(void *ud, const double x[3], double G[2], double DG[6], dps_status *st)
{
	rot *o = ud;
	double Y[ROT_DIM], h[2];
	dps_status s = rot_run(o, x, 0.5 * o->Tlin * x[2], Y);
	if (s != DPS_OK) {
		*st = s;
		return -1;
	}
	rot_half(o, h);
	for (int k = 0; k < 2; k++) {
		G[k] = Y[DPS_PHI + k] - h[k];
		DG[3 * k + 0] = Y[DPS_NSTATE + k];
		DG[3 * k + 1] = Y[2 * DPS_NSTATE + k];
		DG[3 * k + 2] = 0.5 * o->Tlin * Y[DPS_DPHI + k];
	}
	return 0;
}

/* The residual's run, then on over the whole period: G, return_err, dE. */
static int rot_check(void *ud, const double x[3], dps_fam_orbit *of, dps_status *st)
{
	rot *o = ud;
	const double T = o->Tlin * x[2];
	double Y[ROT_DIM], h[2], y0[4], dy[8];
	rot_start(o, x, y0, dy);
	rot_half(o, h);
	dps_status s = rot_run(o, x, 0.5 * T, Y);
	if (s == DPS_OK) {
		of->G[0] = Y[DPS_PHI] - h[0];
		of->G[1] = Y[DPS_PSI] - h[1];
		s = dps_integ_advance(o->sys, T, T, Y, o->ctl);
	}
	if (s != DPS_OK) {
		*st = s;
		return -1;
	}
	/* one turn of the spinning rod on: 2 (h - q0) */
	const double shift[4] = {2.0 * (h[0] - o->q0[0]), 2.0 * (h[1] - o->q0[1]), 0, 0};
	of->p1[0] = of->p1[1] = 1.0;   /* no fundamental to lose: not a normal mode */
	of->return_err = 0;
	for (int i = 0; i < DPS_NSTATE; i++)
		of->return_err = fmax(of->return_err, fabs(Y[i] - y0[i] - shift[i]));
	of->dE = fabs(dps_energy(o->r, Y) - dps_energy(o->r, y0));
	return 0;
}

/* The seed: the spinning rod alone at energy E, the other hanging at 0,
 * or both rods as one rigid rod (phi = psi, where the coupling of Eqs.
 * (6)-(7) through phi - psi is constant): a pendulum over the top, its
 * period by the midpoint rule in the angle (exact to rounding for the
 * smooth periodic integrand), and its upright velocity.  x[0..1] the
 * velocities, x[2] the period / Tlin. */
static void rot_seed(const rot *o, double E, double Etop, double x[3])
{
	double y[4] = {0, 0, spins(o->spin, 0), spins(o->spin, 1)};
	const double K = dps_energy(o->r, y) - dps_energy(o->r, (const double[4]){0, 0, 0, 0});
	double T = 0;
	for (int j = 0; j < ROT_SEED_POINTS; j++) {
		const double a = 2.0 * DPS_PI * (j + 0.5) / ROT_SEED_POINTS;
		const double q[4] = {spins(o->spin, 0) ? a : 0, spins(o->spin, 1) ? a : 0, 0, 0};
		T += 1.0 / sqrt((E - dps_energy(o->r, q)) / K);
	}
	T *= 2.0 * DPS_PI / ROT_SEED_POINTS;
	const double w = sqrt((E - Etop) / K);
	x[0] = spins(o->spin, 0) ? w : 0;
	x[1] = spins(o->spin, 1) ? w : 0;
	x[2] = T / o->Tlin;
}

/* The seed brought near the family, its period held: Newton on the two
 * velocities with each step cut to ROT_SEED_STEP (the pendulum's guess is
 * off by the swing the spinning rod drives in the other, which the
 * follower's first correction need not reach); 0 once G is below
 * ROT_SEED_TOL, -1 when not (o->ctl's status in *st when the integration
 * failed). */
#define ROT_SEED_STEP 0.25
#define ROT_SEED_TOL 1e-6
#define ROT_SEED_ITER 40
static int rot_seed_near(rot *o, double x[3], dps_status *st)
{
	for (int it = 0; it < ROT_SEED_ITER; it++) {
		double G[2], DG[6];
		if (rot_residual(o, x, G, DG, st))
			return -1;
		if (fmax(fabs(G[0]), fabs(G[1])) < ROT_SEED_TOL)
			return 0;
		const double det = DG[0] * DG[4] - DG[1] * DG[3];
		if (!(fabs(det) > 0))
			return -1;
		double d0 = -(DG[4] * G[0] - DG[1] * G[1]) / det, d1 = -(DG[0] * G[1] - DG[3] * G[0]) / det;
		const double big = fmax(fabs(d0), fabs(d1));
		if (big > ROT_SEED_STEP)
			d0 *= ROT_SEED_STEP / big, d1 *= ROT_SEED_STEP / big;
		x[0] += d0;
		x[1] += d1;
	}
	return -1;
}

static const char *const rot_cols[DPS_ROT_NCOLS] = {"spin", "E", "omega", "period", "w1", "w2",
                                                    "fold", "stable", "z", "return_err", "dE"};

/* The follower's rows of one way (reversed for the way down) into out. */
static int rot_rows(const rot *o, const dps_table *t, int down, dps_table *out)
{
	for (size_t i = 0; t && i < t->nrows; i++) {
		const size_t j = down ? t->nrows - 1 - i : i;
		const double row[DPS_ROT_NCOLS] = {
			o->spin, dps_table_get(t, j, DPS_FAM_E), dps_table_get(t, j, DPS_FAM_OMEGA),
			dps_table_get(t, j, DPS_FAM_PERIOD_COL), dps_table_get(t, j, DPS_FAM_A1),
			dps_table_get(t, j, DPS_FAM_A2), dps_table_get(t, j, DPS_FAM_FOLD),
			dps_table_get(t, j, DPS_FAM_STABLE), dps_table_get(t, j, DPS_FAM_Z),
			dps_table_get(t, j, DPS_FAM_RETURN_ERR), dps_table_get(t, j, DPS_FAM_DE)};
		if (dps_table_add_row(out, row) != 0)
			return -1;
	}
	return 0;
}

dps_status dps_rotate(const dps_rods *r, int spin, const double *E, size_t n, const dps_tol *tol,
                      dps_control *ctl, dps_table **out, dps_table **events, dps_fam_result end[2])
{
	*out = NULL;
	if (events)
		*events = NULL;
	dps_control_begin(ctl);
	if (dps_rods_check(r) != DPS_OK || (spin != DPS_SPIN_PHI && spin != DPS_SPIN_PSI && spin != DPS_SPIN_BOTH)
	    || n == 0)
		return DPS_EPARAM;
	dps_levels lv;
	dps_levels_of(r, &lv);
	rot o = {.r = r, .spin = spin, .ctl = ctl};
	double Etop;
	dps_rotate_top(r, spin, o.q0, &Etop);
	const double Ehigh = dps_rotate_top_energy(r, spin);
	double Easked = -INFINITY;
	for (size_t i = 0; i < n; i++) {
		if (!(E[i] > Etop && E[i] <= Ehigh))
			return DPS_EPARAM;
		Easked = fmax(Easked, E[i]);
	}
	dps_linear lm;
	dps_linear_modes(r, &lm);
	o.Tlin = 2.0 * DPS_PI / lm.omega[0];
	dps_status st = dps_integ_new_system(r, tol, DPS_INTEGRATOR_DOP853, ROT_DIM, dps_tangent_rhs, &o.sys);
	dps_table *t = st == DPS_OK ? dps_table_new(DPS_ROT_NCOLS, rot_cols) : NULL;
	if (st == DPS_OK && !t)
		st = DPS_ENOMEM;
	const dps_fam_residual hook = {.ud = &o, .err = ROT_ERR * (tol ? tol->rtol : DPS_RTOL_DEFAULT) / DPS_RTOL_DEFAULT,
	                               .symmetric = 0, .residual = rot_residual, .check = rot_check,
	                               .overtone = NULL, .meets = NULL, .start = rot_start};
	/* the follower lands on E up to Emax, the end of the way up; for both
	 * rods (no such end) up to the highest E asked for or the seed's */
	dps_cont_opts oc = {.mode = spin == DPS_SPIN_PHI ? 1 : 2, .by = DPS_CONT_E, .at = E, .nat = n,
	                    .Eend = lv.Emax, .ds = 0.02, .maxsteps = 2000, .above_emax = spin == DPS_SPIN_BOTH};
	dps_fam_result e[2] = {{.why = DPS_FAM_LIMIT}, {.why = DPS_FAM_LIMIT}};
	dps_fam_seed seed = {.hold = 2};
	/* the seed's energy: half way up to Emax, or nearer Emax, where the
	 * spinning rod's rotation is faster and its own pendulum nearer the
	 * orbit, when Newton does not get there from half way */
	static const double seed_at[3] = {0.5, 0.75, 0.9};
	/* both rods: from Emax up by (Emax - Emin) times these, where the
	 * rigid rotation is nearer the orbit the faster it turns */
	static const double both_at[3] = {1, 2, 4};
	double Eseed[3];
	for (int k = 0; k < 3; k++)
		Eseed[k] = spin == DPS_SPIN_BOTH ? lv.Emax + both_at[k] * (lv.Emax - lv.Emin)
		                                 : Etop + seed_at[k] * (lv.Emax - Etop);
	int seeded = 0;
	for (int k = 0; k < 3 && st == DPS_OK && !seeded; k++) {
		rot_seed(&o, Eseed[k], Etop, seed.x);
		seeded = rot_seed_near(&o, seed.x, &st) == 0;
		if (seeded && spin == DPS_SPIN_BOTH)
			oc.Eend = fmax(Easked, Eseed[k]);
	}
	if (st == DPS_OK && !seeded) {
		st = DPS_ESOLVER;
		dps_note_add(ctl, "no rotation found from %s at E = %.6g, %.6g, %.6g",
		             spin == DPS_SPIN_BOTH ? "the rods as one rigid rod" : "the spinning rod alone", Eseed[0],
		             Eseed[1], Eseed[2]);
	}
	for (int way = 0; way < 2 && st == DPS_OK; way++) {
		/* down in E is up in the period */
		seed.t[0] = seed.t[1] = 0;
		seed.t[2] = way ? -1 : 1;
		dps_table *w = NULL, *ev = NULL;
		st = dps_cont_follow(r, &oc, 0, o.Tlin, &seed, &hook, tol, ctl, &w, events ? &ev : NULL, &e[way]);
		if (w && rot_rows(&o, w, !way, t) != 0)
			st = DPS_ENOMEM;
		if (ev && !*events) {
			*events = ev;
			ev = NULL;
		}
		for (size_t i = 0; ev && i < ev->nrows && st == DPS_OK; i++) {
			double row[DPS_CONT_EV_NCOLS];
			for (size_t j = 0; j < DPS_CONT_EV_NCOLS; j++)
				row[j] = dps_table_get(ev, i, j);
			if (dps_table_add_row(*events, row) != 0)
				st = DPS_ENOMEM;
		}
		dps_table_free(w);
		dps_table_free(ev);
	}
	dps_integ_free(o.sys, ctl);
	if (st != DPS_OK) {
		dps_table_free(t);
		if (events) {
			dps_table_free(*events);
			*events = NULL;
		}
		return st;
	}
	if (ctl) {
		static const char *const way[2] = {"down:", "up:"};
		dps_fam_note_ends(ctl, way, 10, e);
		ctl->row_err = fmax(e[0].worst, e[1].worst);
		ctl->row_err_A1 = NAN;   /* no A1 to name: the rows start at the upright point */
		ctl->z_err = fmax(e[0].worst_trivial, e[1].worst_trivial);
	}
	if (end) {
		end[0] = e[0];
		end[1] = e[1];
	}
	*out = t;
	return DPS_OK;
}
