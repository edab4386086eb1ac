/* parallel_mpi.c: procs.h over MPI and the MPI backend of the parallel map
 * (parallel_mpi.h).  The protocol, on a communicator of its own: a rank
 * > 0 sends a request (tag ASK: a header, with the result of its last
 * item when it has one, then that item's info numbers, rows and note),
 * rank 0 answers with the next item (tag ITEM: its index, n for none;
 * while the window of rows waiting to leave is full, later, parallel.h),
 * and a rank told n frees its state and says goodbye (tag BYE, with what
 * the state spent).  A rank takes items in increasing order, as the
 * threads do, and rank 0 keeps each block as its item's until its turn
 * to leave, so the rows leave in item order whatever the schedule.
 * Messages are bytes: every rank runs the same program on the same kind
 * of machine.
 *
 * Out of memory, a rank > 0 tells its item failed (DPS_ENOMEM) without
 * rows, and rank 0 drops a message it has no room for and fails the item
 * it had handed out to that rank.
 *
 * Waiting is polling: for WAIT_SPIN_NS giving the core up between polls
 * (sched_yield), then with a sleep that grows to WAIT_MAX_NS.  MPI's
 * blocking calls spin, and a rank that waits on a busy core (rank 0's
 * server beside its own computing, ranks > 0 while rank 0 finishes its
 * last item) would take the core from the one computing; sleeping at
 * once would make every reply wait for the timer (50 us at least). */
#include <math.h>
#include <mpi.h>
#include <sched.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "core/control.h"
#include "core/parallel_mpi.h"
#include "core/procs.h"

/* 50 us: a reply on one machine comes in a few; a rank that waits for
 * one after every cell of 10 ms spends at most 0.5% so */
#define WAIT_SPIN_NS 50000L
/* 100 us: after the spin, an item waits for its rank to be told on
 * average half of it, 0.5% of a 10 ms cell, and a waiting rank wakes
 * 10000 times a second */
#define WAIT_MAX_NS 100000L

enum { TAG_ASK = 1, TAG_ITEM, TAG_BYE };

/* A rank's request that waits for the window (handed, in dps_procs_serve) */
#define WAITING UINT64_MAX

static MPI_Comm comm = MPI_COMM_NULL;
static int rank, size = 1;

/* What leaves a rank > 0 with each request. */
typedef struct {
	uint64_t item;       /* the item done, UINT64_MAX: none yet */
	int32_t st;
	uint32_t nnote;      /* the note's bytes, after the rows */
	uint64_t nrows;
	double t_reached;
	int64_t evals;
} ask_head;

/* A failure of MPI itself: every rank stops (MPI says why). */
static void check(int rc)
{
	if (rc != MPI_SUCCESS)
		MPI_Abort(MPI_COMM_WORLD, 1);
}

typedef struct {
	struct timespec since;   /* when the wait began */
	long ns;                 /* the next sleep */
} waiter;

static void wait_begin(waiter *w)
{
	clock_gettime(CLOCK_MONOTONIC, &w->since);
	w->ns = 1000;
}

/* Between two polls: the core given up, or after WAIT_SPIN_NS a sleep. */
static void wait_more(waiter *w)
{
	struct timespec now;
	clock_gettime(CLOCK_MONOTONIC, &now);
	if ((now.tv_sec - w->since.tv_sec) * 1000000000L + (now.tv_nsec - w->since.tv_nsec) < WAIT_SPIN_NS) {
		sched_yield();
		return;
	}
	struct timespec ts = {0, w->ns};
	nanosleep(&ts, NULL);
	if (w->ns < WAIT_MAX_NS)
		w->ns *= 2;
}

/* Request r done, polled. */
static void wait_for(MPI_Request *r)
{
	waiter w;
	wait_begin(&w);
	for (;;) {
		int flag = 0;
		check(MPI_Test(r, &flag, MPI_STATUS_IGNORE));
		if (flag)
			return;
		wait_more(&w);
	}
}

int dps_procs_init(int *argc, char ***argv)
{
	int provided = 0;
	/* SERIALIZED: rank 0's server thread makes the MPI calls while it
	 * runs, the main thread the others */
	if (MPI_Init_thread(argc, argv, MPI_THREAD_SERIALIZED, &provided) != MPI_SUCCESS)
		return -1;
	if (provided < MPI_THREAD_SERIALIZED || MPI_Comm_dup(MPI_COMM_WORLD, &comm) != MPI_SUCCESS) {
		MPI_Finalize();
		return -1;
	}
	MPI_Comm_set_errhandler(comm, MPI_ERRORS_RETURN);
	MPI_Comm_rank(comm, &rank);
	MPI_Comm_size(comm, &size);
	return 0;
}

void dps_procs_end(void)
{
	if (comm != MPI_COMM_NULL) {
		MPI_Comm_free(&comm);
		MPI_Finalize();
	}
}

int dps_procs_rank(void)
{
	return rank;
}

int dps_procs_size(void)
{
	return size;
}

_Noreturn void dps_procs_abort(int status)
{
	MPI_Abort(MPI_COMM_WORLD, status);
	exit(status);   /* MPI_Abort does not return; if it did, this process still ends */
}

/* Broadcasts go in pieces of this many bytes, the same on every rank
 * (their counts must match), so that a rank without the memory for the
 * whole takes part into a piece's room (share_drop). */
#define SHARE_PIECE 65536

/* n bytes from rank 0 to all, polled. */
static void share(void *buf, size_t n)
{
	for (size_t at = 0; at < n; at += SHARE_PIECE) {
		MPI_Request r;
		check(MPI_Ibcast((char *)buf + at, (int)(n - at < SHARE_PIECE ? n - at : SHARE_PIECE), MPI_BYTE, 0, comm,
		                 &r));
		wait_for(&r);
	}
}

/* share's part of a rank > 0 that has no room for the n bytes. */
static void share_drop(size_t n)
{
	static char piece[SHARE_PIECE];
	for (size_t at = 0; at < n; at += SHARE_PIECE)
		share(piece, n - at < SHARE_PIECE ? n - at : SHARE_PIECE);
}

/* Rank 0's rows into *t (NULL: none) on every rank; rows is its row
 * count, UINT64_MAX for no table. */
static int share_rows(dps_table **t, uint64_t rows, size_t ncols, const char *const *names)
{
	if (rows == UINT64_MAX)
		return 0;
	double *data = NULL;
	int ok = 1;
	if (rank == 0) {
		data = (*t)->data;
	} else {
		*t = dps_table_new(ncols, names);
		data = rows ? malloc(rows * ncols * sizeof *data) : NULL;
		ok = *t && (!rows || data);
	}
	if (ok)
		share(data, rows * ncols * sizeof *data);
	else
		share_drop(rows * ncols * sizeof *data);
	if (rank == 0)
		return 0;
	for (uint64_t i = 0; ok && i < rows; i++)
		ok = dps_table_add_row(*t, data + i * ncols) == 0;
	free(data);
	if (!ok) {
		dps_table_free(*t);
		*t = NULL;
		return -1;
	}
	return 0;
}

int dps_procs_share_table(dps_table **t, size_t ncols, const char *const *names)
{
	if (size == 1)
		return 0;
	uint64_t rows = rank == 0 && *t ? (*t)->nrows : UINT64_MAX;
	share(&rows, sizeof rows);
	return share_rows(t, rows, ncols, names);
}

int dps_procs_share_result(dps_procs_result *r, dps_table **t, double **info, const dps_rows_job *job)
{
	uint64_t rows = rank == 0 && *t ? (*t)->nrows : UINT64_MAX;
	if (rank == 0)
		r->has_info = info && *info && job->ninfo && job->n;
	share(r, sizeof *r);
	share(&rows, sizeof rows);
	int bad = share_rows(t, rows, job->ncols, job->names);
	if (!r->has_info)
		return bad;
	const size_t k = job->n * job->ninfo;
	double *v = rank == 0 ? *info : malloc(k * sizeof *v);
	if (v) {
		share(v, k * sizeof *v);
	} else {
		bad = -1;
		share_drop(k * sizeof *v);
	}
	if (rank != 0 && info)
		*info = v;
	else if (rank != 0)
		free(v);
	return bad;
}

/* Grows *buf to n bytes: 0, or -1 (no memory, *buf as it was). */
static int room(char **buf, size_t *cap, size_t n)
{
	if (n <= *cap)
		return 0;
	char *b = realloc(*buf, n);
	if (!b)
		return -1;
	*buf = b;
	*cap = n;
	return 0;
}

void dps_procs_serve(dps_procs_server *s)
{
	const dps_rows_job *job = s->job;
	char *buf = NULL;
	size_t cap = 0;
	waiter w;
	wait_begin(&w);
	/* per rank the item it was handed last, or WAITING for one; without
	 * room for that, rank 0 hands out nothing and computes every item
	 * itself */
	uint64_t *handed = malloc((size_t)size * sizeof *handed);
	for (int k = 0; handed && k < size; k++)
		handed[k] = job->n;
	for (int left = size - 1; left > 0;) {
		/* the ranks waiting for the window first, in rank order */
		for (int k = 1; handed && k < size; k++)
			if (handed[k] == WAITING) {
				const size_t next = s->take(s->q);
				if (next == DPS_PROCS_LATER)
					break;
				const uint64_t item = next;
				handed[k] = item;
				check(MPI_Send(&item, 1, MPI_UINT64_T, k, TAG_ITEM, comm));
			}
		int flag = 0, bytes = 0;
		MPI_Status ms;
		check(MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, comm, &flag, &ms));
		if (!flag) {
			wait_more(&w);
			continue;
		}
		wait_begin(&w);
		check(MPI_Get_count(&ms, MPI_BYTE, &bytes));
		if (room(&buf, &cap, (size_t)bytes) != 0) {
			/* received into nothing, the message is dropped (MPI_ERR_TRUNCATE,
			 * returned on this communicator); its item fails for memory */
			MPI_Recv(NULL, 0, MPI_BYTE, ms.MPI_SOURCE, ms.MPI_TAG, comm, MPI_STATUS_IGNORE);
			if (ms.MPI_TAG == TAG_BYE) {
				left--;
				continue;
			}
			if (ms.MPI_TAG == TAG_ASK && handed && handed[ms.MPI_SOURCE] < job->n)
				s->give(s->q, (size_t)handed[ms.MPI_SOURCE], DPS_ENOMEM, &(dps_control){0}, NULL, 0, NULL);
			const uint64_t none = job->n;
			check(MPI_Send(&none, 1, MPI_UINT64_T, ms.MPI_SOURCE, TAG_ITEM, comm));
			continue;
		}
		check(MPI_Recv(buf, bytes, MPI_BYTE, ms.MPI_SOURCE, ms.MPI_TAG, comm, MPI_STATUS_IGNORE));
		ask_head h;
		memcpy(&h, buf, sizeof h);
		if (ms.MPI_TAG == TAG_BYE) {
			s->evals += h.evals;
			left--;
			continue;
		}
		if (h.item != UINT64_MAX) {
			/* a header alone: a failure without rows, info or note */
			const int whole = (size_t)bytes > sizeof h;
			dps_control wctl = {.t_reached = h.t_reached, .rhs_evals = h.evals};
			const double *info = whole ? (const double *)(buf + sizeof h) : NULL;
			const double *rows = whole ? info + job->ninfo : NULL;
			if (whole)
				memcpy(wctl.note, rows + h.nrows * job->ncols,
				       h.nnote < sizeof wctl.note ? h.nnote : sizeof wctl.note - 1);
			s->give(s->q, (size_t)h.item, (dps_status)h.st, &wctl, rows, whole ? (size_t)h.nrows : 0, info);
		}
		const size_t next = handed ? s->take(s->q) : job->n;
		if (handed)
			handed[ms.MPI_SOURCE] = next == DPS_PROCS_LATER ? WAITING : next;
		if (next != DPS_PROCS_LATER) {
			const uint64_t item = next;
			check(MPI_Send(&item, 1, MPI_UINT64_T, ms.MPI_SOURCE, TAG_ITEM, comm));
		}
	}
	free(handed);
	free(buf);
}

/* Sends the request after item i (UINT64_MAX: none yet) to rank 0:
 * with its info numbers, rows and note when there is room for them in
 * *buf, else (and for the first) the header alone, an item that fails
 * for memory. */
static void ask(char **buf, size_t *cap, const dps_rows_job *job, uint64_t i, dps_status st,
                const dps_control *wctl, const dps_table *rows, const double *info)
{
	ask_head h = {.item = i, .st = st, .nnote = (uint32_t)strnlen(wctl->note, sizeof wctl->note),
	              .t_reached = wctl->t_reached, .evals = wctl->rhs_evals};
	const size_t nrows = rows ? rows->nrows : 0;
	const size_t n = sizeof h + (job->ninfo + nrows * job->ncols) * sizeof(double) + h.nnote;
	if (i == UINT64_MAX || !rows || !info || room(buf, cap, n) != 0) {
		if (i != UINT64_MAX)
			h = (ask_head){.item = i, .st = DPS_ENOMEM};
		h.nnote = 0;
		check(MPI_Send(&h, (int)sizeof h, MPI_BYTE, 0, TAG_ASK, comm));
		return;
	}
	h.nrows = nrows;
	char *p = *buf;
	memcpy(p, &h, sizeof h);
	p += sizeof h;
	memcpy(p, info, job->ninfo * sizeof(double));
	p += job->ninfo * sizeof(double);
	memcpy(p, rows->data, nrows * job->ncols * sizeof(double));
	p += nrows * job->ncols * sizeof(double);
	memcpy(p, wctl->note, h.nnote);
	check(MPI_Send(*buf, (int)n, MPI_BYTE, 0, TAG_ASK, comm));
}

void dps_procs_work(const dps_rows_job *job, const void *ud, const dps_control *ctl)
{
	dps_table *rows = dps_table_new(job->ncols, job->names);
	double *info = malloc((job->ninfo ? job->ninfo : 1) * sizeof *info);
	char *buf = NULL;
	size_t cap = 0;
	void *state = NULL;
	int have_state = 0;
	dps_control wctl = {0};
	ask(&buf, &cap, job, UINT64_MAX, DPS_OK, &wctl, rows, info);
	for (;;) {
		uint64_t i;
		MPI_Request r;
		check(MPI_Irecv(&i, 1, MPI_UINT64_T, 0, TAG_ITEM, comm, &r));
		wait_for(&r);
		if (i >= job->n)
			break;
		wctl = (dps_control){.interrupt = ctl ? ctl->interrupt : NULL, .integrator = ctl ? ctl->integrator : 0,
		                     .threads = 1};
		dps_status st = rows && info ? DPS_OK : DPS_ENOMEM;
		if (rows)
			rows->nrows = 0;
		for (size_t k = 0; info && k < job->ninfo; k++)
			info[k] = NAN;
		if (st == DPS_OK && !have_state) {
			st = job->worker_new ? job->worker_new(ud, &state) : DPS_OK;
			have_state = st == DPS_OK;
		}
		if (st == DPS_OK)
			st = job->item(ud, state, (size_t)i, rows, info, &wctl);
		ask(&buf, &cap, job, i, st, &wctl, rows, info);
	}
	dps_control acc = {0};
	if (have_state && job->worker_free)
		job->worker_free(state, &acc);
	ask_head bye = {.item = UINT64_MAX, .evals = acc.rhs_evals};
	check(MPI_Send(&bye, (int)sizeof bye, MPI_BYTE, 0, TAG_BYE, comm));
	free(buf);
	free(info);
	dps_table_free(rows);
}
