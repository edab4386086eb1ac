/* explore.h: the live Poincare section (explore): its state and what
 * its keys do, without curses (explore.c), the NNM fixed points found
 * beside the screen (explore_nnm.c) and the curses loop (explore_screen.c).
 * The section is the paper's, dphi = 0 from + to - (Fig. 3), at one
 * energy; an orbit starts on it at a seed (psi0, dpsi0), phi from E as
 * dps_section_seed takes it, and its points come a few at a time
 * (explore_work) so that the keys stay live.  Internal to the ui. */
#ifndef DPS_EXPLORE_H
#define DPS_EXPLORE_H

#include <pthread.h>
#include <signal.h>
#include <stdatomic.h>
#include <stddef.h>

#include "core/dps_core.h"
#include "ui/plot.h"
#include "ui/viewer.h"

/* The NNM fixed points of the map at one energy: dps_fep on a thread of
 * its own (about 0.6 s at mu = lambda = 1), its result handed back
 * through `done`; stop raised ends it early. */
typedef struct {
	pthread_t thread;
	int running;                /* started and not yet joined */
	atomic_int done;            /* set by the thread as it ends */
	volatile sig_atomic_t stop; /* the thread's interrupt flag */
	dps_rods r;
	dps_tol tol;
	int integrator;
	double E;
	dps_status st;
	dps_table *t;               /* dps_fep's rows (mode E omega stable rho p q A1 A2 period) */
	char note[256];
} explore_nnm_job;

/* Start finding the NNMs at E (a job not running); 0, -1 when no thread. */
int explore_nnm_start(explore_nnm_job *j, const dps_rods *r, const dps_tol *tol, int integrator, double E);
/* Whether the job has ended (then it is joined: j->st, j->t are its). */
int explore_nnm_poll(explore_nnm_job *j);
/* Stop a running job and wait for it; free its table. */
void explore_nnm_cancel(explore_nnm_job *j);

/* One orbit: its seed, its points (DPS_SECTION_NCOLS each) and, while
 * they still come, its walker. */
typedef struct {
	double psi0, dpsi0, phi0;
	int mode;                   /* 0: seeded; 1, 2: the fixed point of NNM1, NNM2 */
	int stable;                 /* mode 1, 2: Floquet-stable (dps_fep) */
	double *pts;
	size_t n, cap;
	dps_section_orbit *walk;    /* NULL once ended */
	dps_status st;              /* how it ended */
	double lyap;                /* lambda_max once selected (o), else nan */
} explore_orbit;

#define EXPLORE_MAX_ORBITS 200
#define EXPLORE_CROSSINGS_MIN 10
#define EXPLORE_CROSSINGS_MAX 20000

typedef struct {
	dps_rods r;
	dps_tol tol;
	int integrator;
	double E;
	size_t crossings;
	dps_levels lv;
	explore_orbit orb[EXPLORE_MAX_ORBITS];
	size_t norb;
	/* the section's ranges for these E and rods, fixed while they hold */
	double x0, x1, y0, y1;
	/* the energy boundary of the allowed region (Eq. 8 with dphi = 0):
	 * the outer curve, and the inner one where E passes the top of phi's
	 * potential, as one series each broken at nan */
	double bx[2 * 402], by[2 * 402];
	size_t nb;
	/* the cursor: a cell of the plot area */
	int cx, cy;
	int nnm;                    /* the NNM overlay is on */
	size_t sel;                 /* the selected orbit (o), 1-based; 0: none */
	dps_table *history;         /* t: its psi(t), phi(t) (simulate's columns) shown, or NULL */
	explore_nnm_job job;
	int width, height, utf8, colour;
	int help;
	dps_plot_map map;           /* where the last render put the data */
	char message[300];
	/* orbits dropped by a change of E, the rods or the crossings: said
	 * beside the message until a key comes after it was drawn (a burst of
	 * keys would otherwise overwrite it unseen; tester 4's F17) */
	size_t dropped, dropped_last;   /* since the last screen; by the last change */
	int dropped_drawn;
	const volatile sig_atomic_t *interrupt;
} explore;

/* A section of energy E for rods r (E and r checked by the caller:
 * Emin <= E <= Emax); crossings per orbit. */
void explore_init(explore *x, const dps_rods *r, const dps_tol *tol, int integrator, double E, size_t crossings,
                  int width, int height, int utf8, int colour);
void explore_free(explore *x);

/* A seed at (psi0, dpsi0): 0, or -1 with x->message saying why not (no
 * phi gives E there, no room). */
int explore_seed(explore *x, double psi0, double dpsi0);

/* What the shell does after a key. */
typedef enum {
	EXPLORE_GO = 0,             /* draw and read on */
	EXPLORE_QUIT,               /* q, Esc */
	EXPLORE_INTERRUPT,          /* Ctrl-C */
	EXPLORE_SUSPEND,            /* Ctrl-Z */
	EXPLORE_SAVE,               /* s */
	EXPLORE_EXPORT              /* e */
} explore_action;

/* A key (a character or a VIEW_KEY_* of view.h; a click at screen cell
 * (mx, my)). */
explore_action explore_key(explore *x, int key, int mx, int my);

/* Up to `budget` crossings of the orbits still coming, the newest first:
 * how many came (0: nothing left to do). */
size_t explore_work(explore *x, size_t budget);
/* Whether orbits or the NNM job are still coming. */
int explore_busy(const explore *x);
/* Take the NNM job's result when it has ended: 1 when it did. */
int explore_nnm_take(explore *x);

void explore_resize(explore *x, int width, int height);
/* The screen above the status line; 0, or -1 on no memory (free g either way). */
int explore_render(explore *x, dps_grid *g);
void explore_status(const explore *x, char *buf, size_t n);

/* The orbits as a table, one row per orbit: orbit psi0 dpsi0 phi0 E mu
 * lambda crossings mode stable lambda_max (stable nan for mode 0,
 * lambda_max nan unless the orbit was selected); NULL on no memory. */
dps_table *explore_seeds_table(const explore *x);
/* The points, poincare's columns orbit psi dpsi t phi E dphi psi0 and
 * then dpsi0, orbit the row of the seeds table; NULL on no memory. */
dps_table *explore_points_table(const explore *x);
/* The plot of what is shown, the section or the selected orbit's history
 * (borrowing x; s holds up to norb + 3 series). */
void explore_plot(const explore *x, dps_plot *p, dps_series *s, char *title, size_t ntitle);

/* The section on the viewer's screen until q, Esc or Ctrl-C
 * (explore_screen.c): DPS_VIEW_OK (after Ctrl-C with SIGINT raised for
 * the caller's handler, as the viewer does, or with *interrupt raised by
 * SIGTERM or SIGHUP), DPS_VIEW_NOTERM without a terminal.  x's orbits are
 * those shown when it left.  ascii: no braille, whatever the locale
 * (--ascii, the setting ascii). */
dps_view_status explore_run(explore *x, const volatile sig_atomic_t *interrupt, int ascii);

#endif
