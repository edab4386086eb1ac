/* poincare.c: Poincare sections (Sec. 3.2, Fig. 3): orbits from rest at
 * energy E with phi0 from Eq. (8) as in the paper, from points on the
 * section dphi = 0, or from any states; a point at each crossing of the
 * section (the paper's: dphi = 0 from + to -), located by the integrator's
 * root finder. */
#include <float.h>
#include <math.h>
#include <stdlib.h>

#include "core/integrate.h"
#include "core/parallel.h"

/* The most time an orbit may take per requested point, in linear periods
 * of mode 1 (2 pi/omega1, Eq. 15).  Regular orbits cross every period or
 * so; an orbit that spins or lingers stops at crossings times this. */
#define POINCARE_PERIODS_PER_POINT 20.0

/* Why a seed does not start (seed_skip[i]). */
enum { SEED_STARTS, SEED_NO_PHI, SEED_WRONG_WAY };

/* The orbits of one section, the same for every worker, whose state is an
 * integrator (spec).  y0 holds 4 values per orbit, skip why one does not
 * start, psi0 the psi of each seed (its column). */
typedef struct {
	dps_integ_spec spec;
	const dps_seeds *seeds;
	dps_section sec;
	double tmax;
	const double *y0;
	const unsigned char *skip;
	size_t crossings;
	int wrap;
} poincare_job;
static const char *const poincare_cols[] = {"orbit", "psi", "dpsi", "t", "phi", "E", "dphi", "psi0"};
#define POINCARE_NCOLS 8
/* What an orbit tells besides its points: how many it found, and the time
 * it wound past DPS_ANGLE_MAX (NAN when it did not). */
enum { POINCARE_INFO_POINTS, POINCARE_INFO_WOUND, POINCARE_NINFO };

/* One orbit of a section, crossing by crossing: what the orbits of
 * dps_poincare_seeded and a dps_section_orbit share, so that both give
 * the same points from the same seed and crossings (the same calls of the
 * integrator, whatever the chunks they are asked for in). */
typedef struct {
	dps_integ *in;
	const dps_rods *r;
	double tmax, y[4];
	size_t crossings, k;   /* asked, found */
	int wrap, ended;       /* ended: all found, tmax reached or the integrator failed */
	double wound;   /* the time it wound past DPS_ANGLE_MAX, NAN when it did not */
} walk;

/* Each orbit is integrated at most to this time (see dps_poincare). */
static double walk_tmax(const dps_rods *r, size_t crossings)
{
	dps_linear lm;
	dps_linear_modes(r, &lm);
	return (double)crossings * POINCARE_PERIODS_PER_POINT * 2.0 * DPS_PI / lm.omega[0];
}

static dps_status walk_start(walk *w, dps_integ *in, const dps_rods *r, const double y0[4], dps_section sec,
                             size_t crossings, int wrap)
{
	*w = (walk){.in = in, .r = r, .tmax = walk_tmax(r, crossings), .crossings = crossings, .wrap = wrap,
	            .wound = NAN};
	for (int k = 0; k < 4; k++)
		w->y[k] = y0[k];
	return dps_integ_start_section(in, w->y, sec);
}

/* The next point as DPS_SECTION_NCOLS values (psi dpsi t phi E dphi):
 * *found 0 when the orbit has its crossings or reached tmax. */
static dps_status walk_next(walk *w, double row[DPS_SECTION_NCOLS], int *found, dps_control *ctl)
{
	*found = 0;
	if (w->ended)
		return DPS_OK;
	double tc;
	double *y = w->y;
	dps_status st = dps_integ_until_event(w->in, w->tmax, &tc, y, found, ctl);
	if (st != DPS_OK || !*found) {
		w->ended = 1;
		*found = 0;
		return st;
	}
	if (isnan(w->wound) && (fabs(y[DPS_PHI]) > DPS_ANGLE_MAX || fabs(y[DPS_PSI]) > DPS_ANGLE_MAX))
		w->wound = tc;
	row[0] = w->wrap ? dps_angle_wrap(y[DPS_PSI]) : y[DPS_PSI];
	row[1] = y[DPS_DPSI];
	row[2] = tc;
	row[3] = w->wrap ? dps_angle_wrap(y[DPS_PHI]) : y[DPS_PHI];
	row[4] = dps_energy(w->r, y);
	row[5] = y[DPS_DPHI];
	w->ended = ++w->k >= w->crossings;
	return DPS_OK;
}

/* Orbit i: its points until `crossings` of them or tmax. */
static dps_status poincare_orbit(const void *ud, void *state, size_t i, dps_table *rows, double *info,
                                 dps_control *wctl)
{
	const poincare_job *j = ud;
	info[POINCARE_INFO_POINTS] = 0;
	if (j->skip[i] != SEED_STARTS)
		return DPS_OK;
	walk w;
	dps_status st = walk_start(&w, state, j->spec.r, j->y0 + 4 * i, j->sec, j->crossings, j->wrap);
	int found = 1;
	while (st == DPS_OK && found) {
		double row[POINCARE_NCOLS] = {(double)(i + 1)};
		st = walk_next(&w, row + 1, &found, wctl);
		if (st != DPS_OK || !found)
			break;
		row[POINCARE_NCOLS - 1] = j->y0[4 * i + DPS_PSI];   /* the seed's psi */
		if (dps_table_add_row(rows, row) != 0)
			st = DPS_ENOMEM;
		if (wctl->progress)   /* a long orbit moves the bar crossing by crossing */
			wctl->progress(wctl->ud, w.k, j->crossings);
	}
	info[POINCARE_INFO_POINTS] = (double)w.k;
	info[POINCARE_INFO_WOUND] = w.wound;
	return st;
}

/* parallel.h's release, streaming: orbit i's points, whole and in orbit
 * order, handed to the caller's sink through the streamed table t. */
static int poincare_release(void *ud, size_t i, const double *rows, size_t nrows)
{
	dps_table *t = ud;
	(void)i;
	for (size_t k = 0; k < nrows; k++)
		if (dps_table_add_row(t, rows + k * POINCARE_NCOLS) != 0)
			return -1;
	return 0;
}

/* Whether y is an equilibrium of Eqs. (6)-(7) to the rounding of its
 * angles: at rest, each angle within 4 ulps of a multiple of pi, where the
 * sines of the forces vanish.  In exact arithmetic nothing moves from
 * there; what moves is rounding (sin(pi) = 1.2e-16 in doubles), and from
 * the upright equilibria it grows into a whole orbit (E = Emax, psi0 = pi:
 * 4 points from t = 18 on). */
static int at_equilibrium(const double y[4])
{
	if (y[DPS_DPHI] != 0 || y[DPS_DPSI] != 0)
		return 0;
	for (int k = 0; k < 2; k++) {
		const double a = y[k], m = nearbyint(a / DPS_PI);
		if (fabs(a - m * DPS_PI) > 4 * DBL_EPSILON * fmax(1.0, fabs(a)))
			return 0;
	}
	return 1;
}

/* How many of the n seeds are skipped for reason why, the first in *first. */
static size_t skipped(const unsigned char *skip, size_t n, int why, size_t *first)
{
	size_t k = 0;
	for (size_t i = n; i-- > 0;)
		if (skip[i] == why) {
			*first = i;
			k++;
		}
	return k;
}

/* What the caller should know of a finished section, info the orbits'
 * numbers: seeds skipped, orbits that stopped short, orbits that wound
 * past DPS_ANGLE_MAX. */
static void poincare_note(const poincare_job *j, const double *info, dps_control *ctl)
{
	const dps_seeds *s = j->seeds;
	const size_t n = s->n;
	size_t shorts = 0, first_short = 0, wound = 0, first_wound = 0, fn = 0, fw = 0, still = 0, first_still = 0;
	for (size_t i = 0; i < n; i++) {
		const double *in = info + i * POINCARE_NINFO;
		const int starts = j->skip[i] == SEED_STARTS;
		if (starts && in[POINCARE_INFO_POINTS] < (double)j->crossings && shorts++ == 0)
			first_short = i;
		if (starts && in[POINCARE_INFO_POINTS] > 0 && at_equilibrium(j->y0 + 4 * i) && still++ == 0)
			first_still = i;
		if (!isnan(in[POINCARE_INFO_WOUND]) && wound++ == 0)
			first_wound = i;
	}
	if (still)
		dps_note_add(ctl, "%zu orbits start at rest on an equilibrium to rounding, whose points come from the "
		             "rounding alone (first: orbit %zu, (phi0, psi0) = (%.8g, %.8g))", still, first_still + 1,
		             j->y0[4 * first_still + DPS_PHI], j->y0[4 * first_still + DPS_PSI]);
	const size_t no_phi = skipped(j->skip, n, SEED_NO_PHI, &fn), wrong = skipped(j->skip, n, SEED_WRONG_WAY, &fw);
	if (no_phi && s->kind == DPS_SEED_REST)
		dps_note_add(ctl, "%zu of %zu psi0 skipped, no phi0 gives E = %.8g at rest (Eq. 8) (first: orbit %zu, "
		             "psi0 = %.8g)", no_phi, n, s->E, fn + 1, s->psi0[fn]);
	else if (no_phi)
		dps_note_add(ctl, "%zu of %zu seeds skipped, no phi gives E = %.8g with dphi = 0 (first: orbit %zu, "
		             "psi0 = %.8g, dpsi0 = %.8g)", no_phi, n, s->E, fn + 1, s->psi0[fn], s->dpsi0[fn]);
	if (wrong)
		dps_note_add(ctl, "%zu of %zu seeds skipped, neither phi at E = %.8g crosses dphi = 0 in the "
		             "section's direction (first: orbit %zu, psi0 = %.8g, dpsi0 = %.8g)", wrong, n, s->E,
		             fw + 1, s->psi0[fw], s->dpsi0[fw]);
	if (shorts)
		dps_note_add(ctl, "%zu of %zu orbits stopped at t = %.6g before %zu crossings (first: orbit %zu%s)",
		             shorts, n - no_phi - wrong, j->tmax, j->crossings, first_short + 1,
		             at_equilibrium(j->y0 + 4 * first_short) ? ", at rest at an equilibrium" : "");
	if (wound)
		dps_note_add(ctl, "orbits that wind past %g rad: %zu (first: orbit %zu at t = %.6g), where the angles "
		             "carry errors of about rtol x |angle|", DPS_ANGLE_MAX, wound, first_wound + 1,
		             info[first_wound * POINCARE_NINFO + POINCARE_INFO_WOUND]);
}

dps_status dps_section_check(dps_section sec)
{
	if (sec.var < DPS_PHI || sec.var > DPS_DPSI || sec.dir < -1 || sec.dir > 1)
		return DPS_EPARAM;
	return DPS_OK;
}

dps_status dps_section_seed(const dps_rods *r, double E, double psi0, double dpsi0, int dir,
                            double y[4])
{
	if (dps_rods_check(r) != DPS_OK || !isfinite(E) || !isfinite(psi0) || !isfinite(dpsi0)
	    || fabs(psi0) > DPS_ANGLE_MAX || fabs(dpsi0) > DPS_VELOCITY_MAX || dir < -1 || dir > 1)
		return DPS_EPARAM;
	dps_levels lv;
	dps_levels_of(r, &lv);
	if (E < lv.Emin || E > lv.Emax)
		return DPS_EENERGY;
	/* E - T with dphi = 0 (Eqs. 1-2) is the potential, Eq. (8) */
	const double V = E - r->mu * r->lambda * r->lambda / 6.0 * dpsi0 * dpsi0;
	double c = (-2.0 * V - r->lambda * r->mu * cos(psi0)) / (2.0 * r->mu + 1.0);
	if (c > 1.0 || c < -1.0) {
		/* rounding at the very edge, as dps_phi0_from_energy allows */
		if (fabs(c) > 1.0 + 1e-14)
			return DPS_ENOPHI0;
		c = c > 0 ? 1.0 : -1.0;
	}
	const double phi = acos(c);
	for (int sign = 1; sign >= -1; sign -= 2) {
		double s[4] = {sign * phi, psi0, 0, dpsi0}, d[4];
		dps_rhs(r, s, d);
		/* the orbit crosses dphi = 0 at s in the sign of d^2phi/dtau^2 */
		if (dir == 0 || (dir < 0 && d[DPS_DPHI] < 0) || (dir > 0 && d[DPS_DPHI] > 0)) {
			for (int k = 0; k < 4; k++)
				y[k] = s[k];
			return DPS_OK;
		}
	}
	return DPS_ENOROOT;
}

/* The starting state of seed i in y (4 values), *why SEED_STARTS or why
 * not; another status fails the call. */
static dps_status seed_state(const dps_rods *r, const dps_seeds *s, dps_section sec, size_t i, double *y,
                             unsigned char *why)
{
	dps_status st = DPS_OK;
	*why = SEED_STARTS;
	switch (s->kind) {
	case DPS_SEED_REST:
		st = dps_phi0_from_energy(r, s->E, s->psi0[i], &y[DPS_PHI]);
		if (st == DPS_OK && fabs(s->psi0[i]) > DPS_ANGLE_MAX)
			st = DPS_EPARAM;
		y[DPS_PSI] = s->psi0[i];
		y[DPS_DPHI] = y[DPS_DPSI] = 0;
		break;
	case DPS_SEED_SECTION:
		st = dps_section_seed(r, s->E, s->psi0[i], s->dpsi0[i], sec.var == DPS_DPHI ? sec.dir : 0, y);
		break;
	case DPS_SEED_STATE:
		for (int k = 0; k < 4; k++) {
			y[k] = s->y0[4 * i + (size_t)k];
			if (!isfinite(y[k]) || fabs(y[k]) > (k < DPS_DPHI ? DPS_ANGLE_MAX : DPS_VELOCITY_MAX))
				st = DPS_EPARAM;
		}
		break;
	default:
		return DPS_EPARAM;
	}
	if (st == DPS_ENOPHI0 || st == DPS_ENOROOT) {
		*why = st == DPS_ENOPHI0 ? SEED_NO_PHI : SEED_WRONG_WAY;
		y[0] = y[1] = y[2] = y[3] = 0;
		return DPS_OK;
	}
	return st;
}

/* The note of a seed that fails the call. */
static void seed_failed(const dps_seeds *s, size_t i, dps_status st, dps_control *ctl)
{
	if (s->kind == DPS_SEED_STATE)
		dps_note_add(ctl, "orbit %zu: (phi0, psi0, dphi0, dpsi0) = (%.8g, %.8g, %.8g, %.8g): %s", i + 1,
		             s->y0[4 * i], s->y0[4 * i + 1], s->y0[4 * i + 2], s->y0[4 * i + 3], dps_status_string(st));
	else
		dps_note_add(ctl, "orbit %zu: psi0 = %.8g: %s", i + 1, s->psi0[i], dps_status_string(st));
}

dps_status dps_poincare_seeded(const dps_rods *r, const dps_seeds *s, dps_section sec,
                               size_t crossings, int wrap, const dps_tol *tol, dps_control *ctl,
                               dps_table **out)
{
	*out = NULL;
	dps_control_begin(ctl);
	const size_t n = s->n;
	if (dps_rods_check(r) != DPS_OK || dps_tol_check(tol) != DPS_OK || dps_section_check(sec) != DPS_OK
	    || n == 0 || crossings == 0 || (s->kind != DPS_SEED_STATE && !isfinite(s->E)))
		return DPS_EPARAM;
	const int stream = ctl && ctl->row_sink;
	if (stream ? (double)n * (double)crossings > DPS_TABLE_MAX_STREAMED
	           : (double)n * (double)crossings * POINCARE_NCOLS > (double)DPS_TABLE_MAX_CELLS)
		return DPS_ENOMEM;
	double *y0 = malloc(n * 4 * sizeof *y0);
	unsigned char *skip = malloc(n);
	if (!y0 || !skip) {
		free(y0);
		free(skip);
		return DPS_ENOMEM;
	}
	/* every seed first: one that cannot start is skipped, all of them or
	 * a bad value fail before any work */
	size_t started = 0;
	for (size_t i = 0; i < n; i++) {
		dps_status st = seed_state(r, s, sec, i, y0 + 4 * i, &skip[i]);
		if (st != DPS_OK) {
			seed_failed(s, i, st, ctl);
			free(y0);
			free(skip);
			return st;
		}
		started += skip[i] == SEED_STARTS;
	}
	if (started == 0) {
		if (s->kind == DPS_SEED_REST)
			dps_note_add(ctl, "no phi0 gives E = %.8g at rest with any of the %zu psi0 (Eq. 8)", s->E, n);
		size_t first;
		const int wrong = skipped(skip, n, SEED_WRONG_WAY, &first) > 0;
		if (s->kind != DPS_SEED_REST)
			dps_note_add(ctl, "none of the %zu seeds starts at E = %.8g: %s", n, s->E,
			             wrong ? "no phi there crosses dphi = 0 in the section's direction, or none gives E"
			                   : "no phi gives E with dphi = 0");
		free(y0);
		free(skip);
		return wrong ? DPS_ENOROOT : DPS_ENOPHI0;
	}
	poincare_job j = {.spec = {.r = r, .tol = tol, .kind = dps_integrator_of(ctl)}, .seeds = s, .sec = sec,
	                  .y0 = y0, .skip = skip, .crossings = crossings, .wrap = wrap,
	                  .tmax = walk_tmax(r, crossings)};
	/* streamed: the points of each orbit leave once it and those before
	 * it are whole, through sunk, a table of no rows with the sink */
	dps_table *sunk = stream ? dps_table_new(POINCARE_NCOLS, poincare_cols) : NULL;
	if (stream && !sunk) {
		free(y0);
		free(skip);
		return DPS_ENOMEM;
	}
	if (sunk) {
		sunk->sink = ctl->row_sink;
		sunk->sink_ud = ctl->row_sink_ud;
	}
	const dps_rows_job job = {.n = n, .ncols = POINCARE_NCOLS, .names = poincare_cols,
	                          .ninfo = POINCARE_NINFO, .worker_new = dps_integ_worker_new,
	                          .worker_free = dps_integ_worker_free, .item = poincare_orbit,
	                          .steps = crossings, .release = sunk ? poincare_release : NULL,
	                          .release_ud = sunk};
	/* the orbits up to the first that failed (its points kept), in order */
	dps_table *t;
	double *info;
	size_t fail;
	dps_status st = dps_parallel_rows(&job, &j, ctl, &t, &info, &fail);
	if (sunk && t) {
		/* the points streamed, counted from the orbits' numbers (which
		 * every process of a run has, the rows only the one that wrote
		 * them): those of the orbits before the first that failed */
		dps_table_free(t);
		t = sunk;
		sunk = NULL;
		t->streamed = 0;
		for (size_t i = 0; i < fail && i < n; i++)
			t->streamed += (size_t)info[i * POINCARE_NINFO + POINCARE_INFO_POINTS];
	}
	dps_table_free(sunk);
	if (st == DPS_OK)
		poincare_note(&j, info, ctl);
	if (st == DPS_EINTERRUPTED && t && fail < n) {
		/* the orbits before the stopped one are whole: they are kept, and
		 * the stopped one's points dropped, so that every orbit in the
		 * table has all its crossings */
		while (t->nrows > 0 && t->data[(t->nrows - 1) * t->ncols] == (double)(fail + 1))
			t->nrows--;
		ctl->note[0] = '\0';
		dps_note_add(ctl, "orbits 1 to %zu of %zu finished", fail, n);
	}
	free(info);
	free(y0);
	free(skip);
	*out = t;
	return st;
}

dps_status dps_poincare(const dps_rods *r, double E, const double *psi0, size_t n,
                        size_t crossings, int wrap, const dps_tol *tol, dps_control *ctl,
                        dps_table **out)
{
	const dps_seeds s = {.kind = DPS_SEED_REST, .n = n, .E = E, .psi0 = psi0};
	return dps_poincare_seeded(r, &s, (dps_section){DPS_DPHI, -1}, crossings, wrap, tol, ctl, out);
}

struct dps_section_orbit {
	dps_rods rods;
	walk w;
};

dps_status dps_section_orbit_new(const dps_rods *r, const double y0[4], dps_section sec, size_t crossings,
                                 int wrap, const dps_tol *tol, const dps_control *ctl, dps_section_orbit **out)
{
	*out = NULL;
	if (dps_rods_check(r) != DPS_OK || dps_tol_check(tol) != DPS_OK || dps_section_check(sec) != DPS_OK
	    || crossings == 0)
		return DPS_EPARAM;
	for (int k = 0; k < 4; k++)
		if (!isfinite(y0[k]) || fabs(y0[k]) > (k < DPS_DPHI ? DPS_ANGLE_MAX : DPS_VELOCITY_MAX))
			return DPS_EPARAM;
	dps_section_orbit *o = malloc(sizeof *o);
	if (!o)
		return DPS_ENOMEM;
	o->rods = *r;
	dps_integ *in;
	dps_status st = dps_integ_new_kind(&o->rods, tol, dps_integrator_of(ctl), &in);
	if (st != DPS_OK) {
		free(o);
		return st;
	}
	st = walk_start(&o->w, in, &o->rods, y0, sec, crossings, wrap);
	if (st != DPS_OK) {
		dps_section_orbit_free(o);
		return st;
	}
	*out = o;
	return DPS_OK;
}

dps_status dps_section_orbit_next(dps_section_orbit *o, size_t max, double *pts, size_t *got, int *ended,
                                  dps_control *ctl)
{
	*got = 0;
	dps_status st = DPS_OK;
	int found = 1;
	while (*got < max && found && st == DPS_OK) {
		st = walk_next(&o->w, pts + DPS_SECTION_NCOLS * *got, &found, ctl);
		*got += found;
	}
	*ended = o->w.ended;
	return st;
}

void dps_section_orbit_free(dps_section_orbit *o)
{
	if (!o)
		return;
	dps_integ_free(o->w.in, NULL);
	free(o);
}
