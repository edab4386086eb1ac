/* explore.c: the live section's state and keys (explore.h): seeds and
 * their orbits computed a few crossings at a time, the energy and the rods
 * turned by keys (the orbits started again from their seeds), the NNM
 * fixed points, the plot of it all with the cursor, labels and help drawn
 * over it.  No curses and no clock: explore_screen.c passes keys in. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/lyapunov.h"
#include "ui/explore.h"
#include "ui/view.h"

#define KEY_CTRL_C 3
#define KEY_CTRL_Z 26
#define KEY_ESCAPE 27
/* Energy steps: coarse a 40th of [Emin, Emax] (0.1 at mu = lambda = 1), fine a tenth of that. */
#define E_COARSE (1.0 / 40)
#define E_FINE (1.0 / 400)
#define ROD_FACTOR 1.1
#define BOUNDARY_POINTS 201
/* A selected orbit's lambda_max over lyapunov's default time, and the
 * history t shows: about 10 periods of the slow mode at mu = lambda = 1. */
#define LYAP_TEND 200.0
#define HISTORY_TEND 40.0
#define HISTORY_DT 0.05

/* The section's energy boundary at dpsi = 0: psi with a phi of potential
 * <= E (Eq. 8): cos(phi) = (-2V - lambda mu cos psi)/(2 mu + 1) <= 1,
 * i.e. cos psi >= q; all psi when q <= -1. */
static double psi_reach(const explore *x)
{
	const double mu = x->r.mu, la = x->r.lambda;
	const double q = -(2 * x->E + 2 * mu + 1) / (la * mu);
	return q <= -1 ? DPS_PI : q >= 1 ? 0 : acos(q);
}

/* dpsi on the outer boundary at psi: all of E - V(phi = 0, psi) kinetic,
 * mu lambda^2 dpsi^2/6 (Eqs. 1-2 with dphi = 0). */
static double dpsi_edge(const explore *x, double psi)
{
	const double mu = x->r.mu, la = x->r.lambda;
	const double k = x->E + ((2 * mu + 1) + la * mu * cos(psi)) / 2;
	return k > 0 ? sqrt(6 * k / (mu * la * la)) : 0;
}

/* The ranges and the boundary for the current E and rods. */
static void explore_frame(explore *x)
{
	dps_levels_of(&x->r, &x->lv);
	const double reach = psi_reach(x), top = dpsi_edge(x, 0);
	const double hx = fmax(1e-3, fmin(DPS_PI, 1.08 * reach)), hy = fmax(1e-3, 1.1 * top);
	x->x0 = -hx, x->x1 = hx, x->y0 = -hy, x->y1 = hy;
	size_t k = 0;
	for (int half = 0; half < 2; half++) {
		for (int i = 0; i < BOUNDARY_POINTS; i++) {
			const double f = (double)i / (BOUNDARY_POINTS - 1);
			const double psi = half == 0 ? -reach + 2 * reach * f : reach - 2 * reach * f;
			x->bx[k] = psi;
			x->by[k++] = (half == 0 ? 1 : -1) * dpsi_edge(x, psi);
		}
		if (half == 0 && reach >= DPS_PI) {   /* not a closed curve: two */
			x->bx[k] = x->by[k] = NAN;
			k++;
		}
	}
	x->nb = k;
}

void explore_init(explore *x, const dps_rods *r, const dps_tol *tol, int integrator, double E, size_t crossings,
                  int width, int height, int utf8, int colour)
{
	memset(x, 0, sizeof *x);
	x->r = *r;
	x->tol = *tol;
	x->integrator = integrator;
	x->E = E;
	x->crossings = crossings;
	x->width = width, x->height = height, x->utf8 = utf8, x->colour = colour;
	explore_frame(x);
}

static void orbit_clear(explore_orbit *o)
{
	dps_section_orbit_free(o->walk);
	free(o->pts);
	memset(o, 0, sizeof *o);
}

/* No orbit selected, no history shown: before the orbits change places. */
static void selection_clear(explore *x)
{
	dps_table_free(x->history);
	x->history = NULL;
	x->sel = 0;
}

void explore_free(explore *x)
{
	selection_clear(x);
	explore_nnm_cancel(&x->job);
	for (size_t i = 0; i < x->norb; i++)
		orbit_clear(&x->orb[i]);
	x->norb = 0;
}

/* Start orbit o from its seed at the current E: 0, or the status of the
 * seed (DPS_ENOPHI0: no phi gives E there; DPS_ENOROOT: none crosses + to -). */
static dps_status orbit_start(explore *x, explore_orbit *o)
{
	double y[4];
	dps_status st = dps_section_seed(&x->r, x->E, o->psi0, o->dpsi0, -1, y);
	if (st != DPS_OK)
		return st;
	o->phi0 = y[DPS_PHI];
	o->n = 0;
	o->st = DPS_OK;
	o->lyap = NAN;   /* of the orbit at other values */
	if (o->mode)   /* a fixed point is its marker, not an orbit to draw */
		return DPS_OK;
	const dps_control ctl = {.integrator = x->integrator};
	return dps_section_orbit_new(&x->r, y, (dps_section){DPS_DPHI, -1}, x->crossings, 1, &x->tol, &ctl, &o->walk);
}

static const char *seed_why(dps_status st)
{
	return st == DPS_ENOPHI0 ? "outside the allowed region: no phi gives E there"
	       : st == DPS_ENOROOT ? "no phi there crosses dphi = 0 from + to -"
	                           : dps_status_string(st);
}

int explore_seed(explore *x, double psi0, double dpsi0)
{
	if (x->norb == EXPLORE_MAX_ORBITS) {
		snprintf(x->message, sizeof x->message, "%d orbits already: u or x drops some", EXPLORE_MAX_ORBITS);
		return -1;
	}
	explore_orbit *o = &x->orb[x->norb];
	memset(o, 0, sizeof *o);
	o->psi0 = psi0, o->dpsi0 = dpsi0;
	dps_status st = orbit_start(x, o);
	if (st != DPS_OK) {
		snprintf(x->message, sizeof x->message, "no orbit at psi %.4g, dpsi %.4g: %s", psi0, dpsi0, seed_why(st));
		orbit_clear(o);
		return -1;
	}
	x->norb++;
	return 0;
}

/* Drop the NNM markers (and the job finding them). */
static void nnm_drop(explore *x)
{
	selection_clear(x);
	explore_nnm_cancel(&x->job);
	size_t k = 0;
	for (size_t i = 0; i < x->norb; i++) {
		if (x->orb[i].mode)
			orbit_clear(&x->orb[i]);
		else
			x->orb[k++] = x->orb[i];
	}
	x->norb = k;
}

static void nnm_find(explore *x)
{
	const double top = dps_levels_saddle(&x->lv);
	if (!(x->E > x->lv.Emin && x->E <= top)) {
		snprintf(x->message, sizeof x->message, "NNMs are followed for Emin < E <= %.6g (the lower separatrix)",
		         top);
		return;
	}
	if (explore_nnm_start(&x->job, &x->r, &x->tol, x->integrator, x->E) != 0)
		snprintf(x->message, sizeof x->message, "cannot start the NNM search (no thread)");
}

/* After E, the rods or the crossings changed: every seeded orbit again
 * from its seed, those with no start at the new values dropped (and said
 * so); the fixed points found again. */
static void explore_restart(explore *x, const char *what)
{
	nnm_drop(x);   /* the selection with it: its lambda_max was at the old values */
	explore_frame(x);
	size_t k = 0, dropped = 0;
	dps_status why = DPS_OK;
	for (size_t i = 0; i < x->norb; i++) {
		explore_orbit o = x->orb[i];
		dps_section_orbit_free(o.walk);
		o.walk = NULL;
		dps_status st = orbit_start(x, &o);
		if (st == DPS_OK) {
			x->orb[k++] = o;
		} else {
			free(o.pts);
			dropped++;
			why = st;
		}
	}
	x->norb = k;
	if (dropped) {
		snprintf(x->message, sizeof x->message, "%s: %zu seed%s dropped, %s", what, dropped, dropped > 1 ? "s" : "",
		         seed_why(why));
		x->dropped += dropped;
		x->dropped_last = dropped;
		x->dropped_drawn = 0;
	}
	if (x->nnm)
		nnm_find(x);
}

static void set_energy(explore *x, double E)
{
	E = fmin(fmax(E, x->lv.Emin), x->lv.Emax);
	if (E == x->E) {
		snprintf(x->message, sizeof x->message, "E is at its %s, %.6g", E == x->lv.Emin ? "lowest (Emin)" : "highest (Emax)", E);
		return;
	}
	x->E = E;
	char what[64];
	snprintf(what, sizeof what, "E = %.6g", E);
	explore_restart(x, what);
}

/* mu or lambda times or over ROD_FACTOR, within the rods dps is checked on; E kept, or
 * moved into the new [Emin, Emax]. */
static void set_rod(explore *x, double *rod, int up, const char *name)
{
	/* divided on the way down, so that up then down gives the value back */
	const double v = up ? *rod * ROD_FACTOR : *rod / ROD_FACTOR;
	if (!(v >= DPS_RODS_MIN && v <= DPS_RODS_MAX)) {
		snprintf(x->message, sizeof x->message, "%s stays within [%g, %g]", name, DPS_RODS_MIN, DPS_RODS_MAX);
		return;
	}
	*rod = v;
	dps_levels_of(&x->r, &x->lv);
	x->E = fmin(fmax(x->E, x->lv.Emin), x->lv.Emax);
	char what[64];
	snprintf(what, sizeof what, "%s = %.6g", name, v);
	explore_restart(x, what);
}

static void set_crossings(explore *x, size_t c)
{
	if (c < EXPLORE_CROSSINGS_MIN || c > EXPLORE_CROSSINGS_MAX) {
		snprintf(x->message, sizeof x->message, "crossings stay within [%d, %d]", EXPLORE_CROSSINGS_MIN,
		         EXPLORE_CROSSINGS_MAX);
		return;
	}
	x->crossings = c;
	explore_restart(x, "crossings");
}

/* The cursor's step: one cell of the plot area. */
static void cursor_move(explore *x, int dx, int dy)
{
	x->cx += dx, x->cy += dy;
	if (x->map.w <= 0)
		return;
	/* kept inside the frame */
	const int l = -(x->map.w / 2), r = x->map.w - 1 - x->map.w / 2;
	const int b = -(x->map.h - 1 - x->map.h / 2), t = x->map.h / 2;
	x->cx = x->cx < l ? l : x->cx > r ? r : x->cx;
	x->cy = x->cy < b ? b : x->cy > t ? t : x->cy;
}

/* The cursor's cell: cx, cy cells right of and above the frame's middle one. */
static void cursor_cell(const explore *x, int *col, int *row)
{
	*col = x->map.left + x->map.w / 2 + x->cx;
	*row = x->map.top + x->map.h / 2 - x->cy;
}

/* The cursor in data coordinates: its cell's middle, as a click there. */
static void cursor_data(const explore *x, double *psi, double *dpsi)
{
	if (x->map.w <= 0) {
		*psi = 0.5 * (x->x0 + x->x1), *dpsi = 0.5 * (x->y0 + x->y1);
		return;
	}
	int col, row;
	cursor_cell(x, &col, &row);
	dps_map_data(&x->map, col, row, psi, dpsi);
}

/* A click at screen cell (col, row): the cursor there, and a seed. */
static void click(explore *x, int col, int row)
{
	const dps_plot_map *m = &x->map;
	if (m->w <= 0 || col < m->left || col >= m->left + m->w || row < m->top || row >= m->top + m->h) {
		snprintf(x->message, sizeof x->message, "click in the frame to seed");
		return;
	}
	x->cx = col - (m->left + m->w / 2);
	x->cy = (m->top + m->h / 2) - row;   /* the inverse of cursor_cell */
	double psi, dpsi;
	dps_map_data(m, col, row, &psi, &dpsi);
	explore_seed(x, psi, dpsi);
}

/* o: the orbit nearest the cursor (its seed or any of its points, in
 * fractions of the frame), selected, and its largest Lyapunov exponent
 * from its seed as lyapunov measures it (DPS_LYAP_RENORM, the deviation
 * kept on the energy surface), over LYAP_TEND. */
static void select_orbit(explore *x)
{
	if (x->norb == 0) {
		snprintf(x->message, sizeof x->message, "no orbit to select: seed one first");
		return;
	}
	double psi, dpsi;
	cursor_data(x, &psi, &dpsi);
	const double sx = x->x1 - x->x0, sy = x->y1 - x->y0;
	size_t best = 0;
	double dbest = INFINITY;
	for (size_t i = 0; i < x->norb; i++) {
		const explore_orbit *o = &x->orb[i];
		for (size_t k = 0; k <= o->n; k++) {
			const double px = k < o->n ? o->pts[k * DPS_SECTION_NCOLS] : o->psi0;
			const double py = k < o->n ? o->pts[k * DPS_SECTION_NCOLS + 1] : o->dpsi0;
			const double d = hypot((px - psi) / sx, (py - dpsi) / sy);
			if (d < dbest)
				dbest = d, best = i;
		}
	}
	selection_clear(x);
	x->sel = best + 1;
	explore_orbit *o = &x->orb[best];
	double y[4], dE;
	dps_status st = dps_section_seed(&x->r, x->E, o->psi0, o->dpsi0, -1, y);
	if (st == DPS_OK && isnan(o->lyap)) {
		dps_control ctl = {.interrupt = x->interrupt, .integrator = x->integrator};
		st = dps_lyapunov_orbit(&x->r, y, LYAP_TEND, &x->tol, &ctl, &o->lyap, &dE);
	}
	if (st != DPS_OK)
		snprintf(x->message, sizeof x->message, "orbit %zu selected; no lambda_max: %s", best + 1,
		         dps_status_string(st));
	else if (dps_lyapunov_rel_err(o->lyap, LYAP_TEND, x->tol.rtol) > 5e-5)   /* fewer than the 4 digits shown */
		snprintf(x->message, sizeof x->message, "orbit %zu selected: lambda_max ~%.2g (over t = %g: chaotic, "
		         "a finite-time estimate); t its history", best + 1, o->lyap, LYAP_TEND);
	else
		snprintf(x->message, sizeof x->message, "orbit %zu selected: lambda_max %.4g (over t = %g); t its history",
		         best + 1, o->lyap, LYAP_TEND);
}

/* t: the selected orbit's psi(t), phi(t) from its seed over HISTORY_TEND
 * (simulate's, the energy held), shown instead of the section; t again
 * goes back. */
static void history_toggle(explore *x)
{
	if (x->history) {
		dps_table_free(x->history);
		x->history = NULL;
		return;
	}
	if (!x->sel)
		select_orbit(x);
	if (!x->sel)
		return;
	const explore_orbit *o = &x->orb[x->sel - 1];
	double y[4];
	dps_control ctl = {.interrupt = x->interrupt, .integrator = x->integrator};
	dps_table *t = NULL;
	dps_status st = dps_section_seed(&x->r, x->E, o->psi0, o->dpsi0, -1, y);
	if (st == DPS_OK)
		st = dps_simulate(&x->r, y, HISTORY_TEND, HISTORY_DT, 1, &x->tol, &ctl, &t);
	if (st != DPS_OK) {
		snprintf(x->message, sizeof x->message, "no history of orbit %zu: %s", x->sel, dps_status_string(st));
		dps_table_free(t);
		return;
	}
	x->history = t;
}

explore_action explore_key(explore *x, int key, int mx, int my)
{
	if (key != VIEW_KEY_RESIZE) {
		x->message[0] = 0;
		if (x->dropped_drawn)
			x->dropped = 0;
	}
	double psi, dpsi;
	const double span = x->lv.Emax - x->lv.Emin;
	/* the history is a view of one orbit: what would change the section waits for the section */
	if (x->history && !strchr("tqhse", key) && key != KEY_ESCAPE && key != KEY_CTRL_C && key != KEY_CTRL_Z
	    && key != VIEW_KEY_RESIZE) {
		snprintf(x->message, sizeof x->message, "the history of orbit %zu: t goes back to the section", x->sel);
		return EXPLORE_GO;
	}
	switch (key) {
	case 'q': case KEY_ESCAPE: return EXPLORE_QUIT;
	case KEY_CTRL_C: return EXPLORE_INTERRUPT;
	case KEY_CTRL_Z: return EXPLORE_SUSPEND;
	case 's': return EXPLORE_SAVE;
	case 'e': return EXPLORE_EXPORT;
	case VIEW_KEY_LEFT: cursor_move(x, -1, 0); break;
	case VIEW_KEY_RIGHT: cursor_move(x, 1, 0); break;
	case VIEW_KEY_UP: cursor_move(x, 0, 1); break;
	case VIEW_KEY_DOWN: cursor_move(x, 0, -1); break;
	case '\r': case '\n': case ' ':
		cursor_data(x, &psi, &dpsi);
		explore_seed(x, psi, dpsi);
		break;
	case VIEW_KEY_CLICK: click(x, mx, my); break;
	case '+': case '=': set_energy(x, x->E + E_COARSE * span); break;
	case '-': case '_': set_energy(x, x->E - E_COARSE * span); break;
	case ']': set_energy(x, x->E + E_FINE * span); break;
	case '[': set_energy(x, x->E - E_FINE * span); break;
	case 'M': set_rod(x, &x->r.mu, 1, "mu"); break;
	case 'm': set_rod(x, &x->r.mu, 0, "mu"); break;
	case 'L': set_rod(x, &x->r.lambda, 1, "lambda"); break;
	case 'l': set_rod(x, &x->r.lambda, 0, "lambda"); break;
	case 'C': set_crossings(x, 2 * x->crossings); break;
	case 'c': set_crossings(x, x->crossings / 2); break;
	case 'n':
		x->nnm = !x->nnm;
		if (x->nnm)
			nnm_find(x);
		else
			nnm_drop(x);
		break;
	case 'o': select_orbit(x); break;
	case 't': history_toggle(x); break;
	case 'u':
		selection_clear(x);
		for (size_t i = x->norb; i-- > 0;)
			if (x->orb[i].mode == 0) {
				orbit_clear(&x->orb[i]);
				memmove(&x->orb[i], &x->orb[i + 1], (x->norb - i - 1) * sizeof x->orb[0]);
				x->norb--;
				break;
			}
		break;
	case 'x':
		selection_clear(x);
		for (size_t i = 0; i < x->norb; i++)
			if (x->orb[i].mode == 0)
				orbit_clear(&x->orb[i]);
		{
			size_t k = 0;
			for (size_t i = 0; i < x->norb; i++)
				if (x->orb[i].mode)
					x->orb[k++] = x->orb[i];
			x->norb = k;
		}
		break;
	case 'h': x->help = !x->help; break;
	default: break;
	}
	return EXPLORE_GO;
}

static int orbit_grow(explore_orbit *o, size_t more)
{
	if (o->n + more <= o->cap)
		return 0;
	size_t cap = o->cap ? o->cap : 64;
	while (cap < o->n + more)
		cap *= 2;
	double *p = realloc(o->pts, cap * DPS_SECTION_NCOLS * sizeof *p);
	if (!p)
		return -1;
	o->pts = p;
	o->cap = cap;
	return 0;
}

size_t explore_work(explore *x, size_t budget)
{
	size_t done = 0;
	dps_control ctl = {.interrupt = x->interrupt, .integrator = x->integrator};
	for (size_t i = x->norb; i-- > 0 && done < budget;) {
		explore_orbit *o = &x->orb[i];
		while (o->walk && done < budget) {
			const size_t ask = budget - done;
			if (orbit_grow(o, ask) != 0) {
				snprintf(x->message, sizeof x->message, "out of memory: orbit %zu stopped", i + 1);
				dps_section_orbit_free(o->walk);
				o->walk = NULL;
				break;
			}
			size_t got = 0;
			int ended = 0;
			o->st = dps_section_orbit_next(o->walk, ask, o->pts + o->n * DPS_SECTION_NCOLS, &got, &ended, &ctl);
			o->n += got;
			done += got;
			if (o->st == DPS_EINTERRUPTED)
				return done;
			if (ended || o->st != DPS_OK) {
				dps_section_orbit_free(o->walk);
				o->walk = NULL;
			}
			if (!got)
				break;
		}
	}
	return done;
}

int explore_busy(const explore *x)
{
	for (size_t i = 0; i < x->norb; i++)
		if (x->orb[i].walk)
			return 1;
	return x->job.running;
}

/* The fixed point of the map on an NNM orbit: the orbit is at rest at
 * (A1, A2) and at -(A1, A2) (Sec. 3.2.1); the section dphi = 0 from + to -
 * is the one of them where phi turns back, phi'' < 0. */
static int nnm_point(const dps_rods *r, double A1, double A2, double *phi, double *psi)
{
	for (int s = 1; s >= -1; s -= 2) {
		const double y[4] = {s * A1, s * A2, 0, 0};
		double d[4];
		dps_rhs(r, y, d);
		if (d[DPS_DPHI] < 0) {
			*phi = y[DPS_PHI];
			*psi = y[DPS_PSI];
			return 1;
		}
	}
	return 0;
}

int explore_nnm_take(explore *x)
{
	if (!x->job.running || !explore_nnm_poll(&x->job))
		return 0;
	explore_nnm_job *j = &x->job;
	const dps_table *t = j->t;
	int found[2] = {0, 0};
	for (size_t i = 0; t && i < t->nrows && x->norb < EXPLORE_MAX_ORBITS; i++) {
		const int mode = (int)dps_table_get(t, i, 0);
		double phi, psi;
		if (mode < 1 || mode > 2 || !nnm_point(&x->r, dps_table_get(t, i, 7), dps_table_get(t, i, 8), &phi, &psi))
			continue;
		explore_orbit *o = &x->orb[x->norb++];
		memset(o, 0, sizeof *o);
		o->mode = mode;
		o->stable = dps_table_get(t, i, 3) != 0;
		o->psi0 = psi, o->dpsi0 = 0, o->phi0 = phi;
		o->lyap = NAN;
		found[mode - 1]++;
	}
	if (j->st != DPS_OK && j->st != DPS_EINTERRUPTED)
		snprintf(x->message, sizeof x->message, "NNMs at E = %.6g: %s", j->E, dps_status_string(j->st));
	else if (!found[0] || !found[1])
		snprintf(x->message, sizeof x->message, "no NNM%s at E = %.6g: %.200s", !found[0] ? "1" : "2", j->E, j->note);
	dps_table_free(j->t);
	j->t = NULL;
	return 1;
}

void explore_resize(explore *x, int width, int height)
{
	x->width = width, x->height = height;
}

/* The selected orbit's psi(t) and phi(t) (simulate's columns t phi psi). */
static void history_plot(const explore *x, dps_plot *p, dps_series *s, char *title, size_t ntitle)
{
	const dps_table *t = x->history;
	const explore_orbit *o = &x->orb[x->sel - 1];
	s[0] = (dps_series){t->data + 0, t->data + 1, t->nrows, t->ncols, "phi", DPS_STYLE_LINES, DPS_COLOUR_DEFAULT, 0};
	s[1] = (dps_series){t->data + 0, t->data + 2, t->nrows, t->ncols, "psi", DPS_STYLE_LINES, DPS_COLOUR_DEFAULT, 0};
	snprintf(title, ntitle, "orbit %zu from psi0 %.4g, dpsi0 %.4g at E %.6g: lambda_max %.4g", x->sel, o->psi0,
	         o->dpsi0, x->E, o->lyap);
	p->title = title;
	p->xlabel = "t";
	p->ylabel = "rad";
	p->series = s;
	p->nseries = 2;
}

void explore_plot(const explore *x, dps_plot *p, dps_series *s, char *title, size_t ntitle)
{
	dps_plot_init(p);
	if (x->history) {
		history_plot(x, p, s, title, ntitle);
		return;
	}
	size_t n = 0;
	/* the boundary blue, the orbits in the other colours that show on dark and light backgrounds alike */
	static const dps_colour orbit_colours[] = {DPS_COLOUR_RED, DPS_COLOUR_GREEN, DPS_COLOUR_YELLOW,
	                                           DPS_COLOUR_MAGENTA, DPS_COLOUR_CYAN};
	s[n++] = (dps_series){x->bx, x->by, x->nb, 0, NULL, DPS_STYLE_LINES, DPS_COLOUR_BLUE, 0};
	for (size_t i = 0; i < x->norb; i++) {
		const explore_orbit *o = &x->orb[i];
		if (o->mode)
			s[n++] = (dps_series){&o->psi0, &o->dpsi0, 1, 0, NULL, DPS_STYLE_POINTS,
			                      o->stable ? DPS_COLOUR_GREEN : DPS_COLOUR_RED, 0};
		else if (o->n)
			s[n++] = (dps_series){o->pts, o->pts + 1, o->n, DPS_SECTION_NCOLS, NULL, DPS_STYLE_DOTS,
			                      orbit_colours[i % (sizeof orbit_colours / sizeof orbit_colours[0])], 0};
	}
	snprintf(title, ntitle, "Poincare section dphi = 0 (+ to -), %zu crossings an orbit", x->crossings);
	p->title = title;
	p->xlabel = "psi";
	p->ylabel = "dpsi";
	p->xmin = x->x0, p->xmax = x->x1, p->ymin = x->y0, p->ymax = x->y1;
	p->series = s;
	p->nseries = n;
}

/* Text onto g at (col, row), clipped; bold. */
static void paint_text(dps_grid *g, int col, int row, const char *s)
{
	if (row < 0 || row >= g->h)
		return;
	for (; *s; s++, col++)
		if (col >= 0 && col < g->w) {
			dps_cell *c = &g->cells[row * g->w + col];
			c->ch = (unsigned char)*s;
			c->attr = DPS_ATTR_BOLD;
			c->fg = c->bg = DPS_COLOUR_DEFAULT;
		}
}

/* Every key, for the help box (and the man page says the same). */
static const char *const help_lines[] = {
	"arrows        move the cursor",
	"Enter, space  seed an orbit at the cursor",
	"mouse click   seed an orbit there",
	"+ -           energy up, down (coarse)",
	"] [           energy up, down (fine)",
	"M m           mu up, down (x 1.1)",
	"L l           lambda up, down (x 1.1)",
	"C c           crossings an orbit x 2, / 2",
	"n             NNM1, NNM2 fixed points",
	"o             select the orbit nearest the cursor",
	"              (its lambda_max, as lyapunov's)",
	"t             its psi(t), phi(t); t: back",
	"u  x          drop the last orbit, all",
	"s             save the orbits (TSV)",
	"e             export the figure",
	"h             this help",
	"q, Esc        leave, the orbits returned",
	"Ctrl-C        leave and stop the script",
	"Ctrl-Z        suspend (fg comes back)",
};

static void paint_help(dps_grid *g)
{
	const int n = (int)(sizeof help_lines / sizeof help_lines[0]), w = 46;
	const int left = (g->w - w) / 2 > 0 ? (g->w - w) / 2 : 0, top = (g->h - n - 2) / 2 > 0 ? (g->h - n - 2) / 2 : 0;
	char line[64];
	for (int r = 0; r < n + 2; r++) {
		if (r == 0 || r == n + 1)
			snprintf(line, sizeof line, "+%.*s+", w - 2, "--------------------------------------------------");
		else
			snprintf(line, sizeof line, "| %-*s |", w - 4, help_lines[r - 1]);
		paint_text(g, left, top + r, line);
	}
}

/* A label beside the marker at (col, row): on its right where it fits. */
static void paint_label(dps_grid *g, int col, int row, const char *label)
{
	const int len = (int)strlen(label);
	paint_text(g, col + 2 + len <= g->w ? col + 2 : col - 1 - len, row, label);
}

/* Over the section: the NNMs' and the selection's labels, the cursor. */
static void paint_section_marks(explore *x, dps_grid *g)
{
	cursor_move(x, 0, 0);   /* inside the frame, should it have shrunk */
	/* the NNMs' labels beside their markers */
	for (size_t i = 0; i < x->norb; i++) {
		const explore_orbit *o = &x->orb[i];
		int col, row;
		if (!o->mode || !dps_map_cell(&x->map, o->psi0, o->dpsi0, &col, &row))
			continue;
		char label[32];
		snprintf(label, sizeof label, "NNM%d %s", o->mode, o->stable ? "stable" : "unstable");
		paint_label(g, col, row, label);
	}
	/* the selected orbit's number at its seed */
	if (x->sel) {
		const explore_orbit *o = &x->orb[x->sel - 1];
		int col, row;
		char label[32];
		snprintf(label, sizeof label, "orbit %zu", x->sel);
		if (!o->mode && dps_map_cell(&x->map, o->psi0, o->dpsi0, &col, &row))
			paint_label(g, col, row, label);
	}
	/* the cursor */
	int col, row;
	cursor_cell(x, &col, &row);
	if (col >= 0 && col < g->w && row >= 0 && row < g->h) {
		dps_cell *c = &g->cells[row * g->w + col];
		c->ch = x->utf8 ? L'\u254B' : L'#';   /* heavy cross: the markers' glyphs include + */
		c->attr = DPS_ATTR_BOLD;
		c->fg = x->colour ? DPS_COLOUR_YELLOW : DPS_COLOUR_DEFAULT;
	}
}

int explore_render(explore *x, dps_grid *g)
{
	dps_series s[EXPLORE_MAX_ORBITS + 3];
	char title[120];
	dps_plot p;
	explore_plot(x, &p, s, title, sizeof title);
	dps_render_opts ro;
	dps_render_opts_init(&ro);
	ro.width = x->width;
	ro.height = x->height - 1;
	ro.utf8 = x->utf8;
	ro.colour = x->colour;
	ro.legend = x->history != NULL;
	ro.interrupt = x->interrupt;
	dps_plot_map map;
	int rc = dps_plot_render_map(&p, &ro, g, x->history ? &map : &x->map);
	if (rc != 0)
		return rc;
	if (!x->history)   /* one orbit's history has no cursor and no markers */
		paint_section_marks(x, g);
	if (x->help)
		paint_help(g);
	/* what the last key did, over the title (the status line holds the values) */
	char line[sizeof x->message + 64];
	if (x->dropped > (strstr(x->message, "dropped") ? x->dropped_last : 0))
		snprintf(line, sizeof line, "%s%s%zu seed%s dropped since the last screen", x->message,
		         x->message[0] ? "; " : "", x->dropped, x->dropped > 1 ? "s" : "");
	else
		snprintf(line, sizeof line, "%s", x->message);
	if (line[0] && g->h > 0) {
		for (int c = 0; c < g->w; c++)
			g->cells[c] = (dps_cell){L' ', 0, 0, 0};
		paint_text(g, 1, 0, line);
		x->dropped_drawn = x->dropped > 0;
	}
	return 0;
}

void explore_status(const explore *x, char *buf, size_t n)
{
	size_t coming = 0;
	for (size_t i = 0; i < x->norb; i++)
		coming += x->orb[i].walk != NULL;
	double psi, dpsi;
	cursor_data(x, &psi, &dpsi);
	if (x->history) {
		const explore_orbit *o = &x->orb[x->sel - 1];
		snprintf(buf, n, "orbit %zu: psi0 %.4g dpsi0 %.4g phi0 %.4g  lambda_max %.4g  t section  h help", x->sel,
		         o->psi0, o->dpsi0, o->phi0, o->lyap);
		return;
	}
	int k = snprintf(buf, n, "E %.6g (Emin %.4g Esep %.4g) mu %.4g lambda %.4g  %zu orbit%s", x->E, x->lv.Emin,
	                 x->lv.Esep, x->r.mu, x->r.lambda, x->norb, x->norb == 1 ? "" : "s");
	if (k < 0 || (size_t)k >= n)
		return;
	if (coming || x->job.running)
		k += snprintf(buf + k, n - (size_t)k, "%s%s", coming ? " (computing)" : "", x->job.running ? " NNMs..." : "");
	if (k < 0 || (size_t)k >= n)
		return;
	snprintf(buf + k, n - (size_t)k, "  psi %.3g dpsi %.3g  h help", psi, dpsi);
}

dps_table *explore_seeds_table(const explore *x)
{
	static const char *const cols[] = {"orbit", "psi0", "dpsi0", "phi0", "E", "mu", "lambda", "crossings", "mode",
	                                   "stable", "lambda_max"};
	dps_table *t = dps_table_new(11, cols);
	for (size_t i = 0; t && i < x->norb; i++) {
		const explore_orbit *o = &x->orb[i];
		const double row[11] = {(double)(i + 1), o->psi0, o->dpsi0, o->phi0, x->E, x->r.mu, x->r.lambda,
		                        (double)x->crossings, o->mode, o->mode ? o->stable : NAN, o->lyap};
		if (dps_table_add_row(t, row) != 0) {
			dps_table_free(t);
			return NULL;
		}
	}
	return t;
}

dps_table *explore_points_table(const explore *x)
{
	static const char *const cols[] = {"orbit", "psi", "dpsi", "t", "phi", "E", "dphi", "psi0", "dpsi0"};
	dps_table *t = dps_table_new(9, cols);
	for (size_t i = 0; t && i < x->norb; i++) {
		const explore_orbit *o = &x->orb[i];
		for (size_t k = 0; k < o->n; k++) {
			const double *q = o->pts + k * DPS_SECTION_NCOLS;
			const double row[9] = {(double)(i + 1), q[0], q[1], q[2], q[3], q[4], q[5], o->psi0, o->dpsi0};
			if (dps_table_add_row(t, row) != 0) {
				dps_table_free(t);
				return NULL;
			}
		}
	}
	return t;
}
