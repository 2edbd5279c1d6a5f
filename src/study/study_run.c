/* src/study/study_run.c: the runner of a study.  The unfinished cells' tasks go
 * in order to the runner's own thread and to a transport's workers (MPI
 * ranks, study_mpi.c) as they fall idle; results come back as bytes and a
 * cell is written the moment its last task is in.  Every task is a pure
 * function of the spec, so who computed it changes no byte of the output. */
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "study/study_internal.h"

#define PROGRESS_S 0.5 /* s between progress reports */
#define POLL_NS 1000000L /* ns between polls of the transport */

static double now_s(void)
{
	struct timespec t;
	clock_gettime(CLOCK_MONOTONIC, &t);
	return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

/* The runner's own worker: one task at a time, handed over under a lock. */
typedef struct {
	pthread_mutex_t lock;
	pthread_cond_t cond;
	const plenum_study *s;
	unsigned threads;
	volatile int halt;      /* stops the task under way */
	long evaluations;       /* counted live by the task */
	int quit, busy, done;
	size_t cell;
	unsigned task;
	int rc;
	char message[1024];
	plenum_buf result;
} local_worker;

static void *local_main(void *arg)
{
	local_worker *w = arg;
	pthread_mutex_lock(&w->lock);
	for (;;) {
		while (!w->quit && !(w->busy && !w->done))
			pthread_cond_wait(&w->cond, &w->lock);
		if (w->quit)
			break;
		size_t cell = w->cell;
		unsigned task = w->task;
		pthread_mutex_unlock(&w->lock);
		plenum_buf out = PLENUM_BUF_INIT;
		plenum_study_task_options to = PLENUM_STUDY_TASK_OPTIONS_INIT;
		to.threads = w->threads;
		to.stop = &w->halt;
		to.evaluations = &w->evaluations;
		int rc = plenum_study_task_run(&out, w->s, cell, task, &to);
		pthread_mutex_lock(&w->lock);
		w->rc = rc;
		if (rc < 0)
			snprintf(w->message, sizeof w->message, "%s", plenum_error_message());
		w->result = out;
		w->done = 1;
		pthread_cond_broadcast(&w->cond);
	}
	pthread_mutex_unlock(&w->lock);
	return NULL;
}

typedef struct {
	size_t cell;
	unsigned got;
	plenum_buf **records;
} pending_cell;

typedef struct {
	int busy;
	size_t slot;    /* pending cell */
	unsigned task;
} worker_state;

static int report(const plenum_study_run_options *o, size_t total, size_t kept, size_t written,
                  local_worker *lw, long remote_evals, long cost_total, double elapsed)
{
	plenum_study_progress p;
	p.cells_total = total;
	p.cells_kept = kept;
	p.cells_done = kept + written;
	p.evaluations = __atomic_load_n(&lw->evaluations, __ATOMIC_RELAXED) + remote_evals;
	p.evaluations_left = cost_total > p.evaluations ? cost_total - p.evaluations : 0;
	p.elapsed = elapsed;
	return o->progress(&p, o->payload);
}

/* Order of a cell's tasks: the optimisations, which take longest, first. */
static unsigned task_at(const plenum_study *s, unsigned k)
{
	return k < s->seeds ? s->random + k : k - s->seeds;
}

int plenum_study_run(const plenum_study *s, const char *dir, const plenum_study_run_options *opts)
{
	plenum_study_run_options def = PLENUM_STUDY_RUN_OPTIONS_INIT;
	const plenum_study_run_options *o = opts ? opts : &def;
	const plenum_study_transport *tr = o->transport;
	int nremote = tr ? tr->workers : 0;
	unsigned nt = plenum_study_task_count(s);
	pending_cell *pend = NULL;
	worker_state *ws = NULL;
	size_t npend = 0, kept = 0, total = 0, written = 0, next_slot = 0;
	unsigned next_k = 0;
	local_worker lw;
	pthread_t thread;
	int thread_started = 0, rc = 0;
	plenum_buf in = PLENUM_BUF_INIT;
	long remote_evals = 0, cost_total = 0;
	double start = now_s(), last = -1e9;
	memset(&lw, 0, sizeof lw);
	pthread_mutex_init(&lw.lock, NULL);
	pthread_cond_init(&lw.cond, NULL);
	lw.s = s;
	lw.threads = o->threads;
	if ((rc = plenum_study_make_dirs_(dir)) < 0)
		goto done;
	plenum_study_clean_stale_(dir);
	long only = -1;
	if (o->only && (only = plenum_study_cell_find(s, o->only)) < 0) {
		rc = plenum_error(PLENUM_EINPUT, "the study has no cell named '%s'", o->only);
		goto done;
	}
	pend = calloc(s->cells, sizeof *pend);
	ws = calloc((size_t)nremote + 1, sizeof *ws);
	if (!pend || !ws) {
		rc = plenum_error(PLENUM_ENOMEM, "out of memory");
		goto done;
	}
	for (size_t c = 0; c < s->cells; c++) {
		if (only >= 0 && (long)c != only)
			continue;
		total++;
		int d = plenum_study_cell_done_(s, dir, c);
		if (d < 0) {
			rc = d;
			goto done;
		}
		if (d) {
			kept++;
			continue;
		}
		pend[npend].cell = c;
		if (!(pend[npend].records = calloc(nt, sizeof *pend[npend].records))) {
			rc = plenum_error(PLENUM_ENOMEM, "out of memory");
			goto done;
		}
		npend++;
		for (unsigned t = 0; t < nt; t++)
			cost_total += plenum_study_task_cost(s, t);
	}
	if (npend) {
		if (pthread_create(&thread, NULL, local_main, &lw) != 0) {
			rc = plenum_error(PLENUM_ENOMEM, "cannot start the study's thread");
			goto done;
		}
		thread_started = 1;
	}
	while (written < npend) {
		int progressed = 0;
		if (o->stop && *o->stop) {
			rc = plenum_error(PLENUM_ESTOPPED, "stopped");
			goto done;
		}
		/* Hand the next tasks to idle workers: 0 is the runner's thread. */
		for (int w = 0; w <= nremote && next_slot < npend; w++) {
			if (ws[w].busy)
				continue;
			size_t cell = pend[next_slot].cell;
			unsigned task = task_at(s, next_k);
			if (w == 0) {
				pthread_mutex_lock(&lw.lock);
				lw.cell = cell;
				lw.task = task;
				lw.done = 0;
				lw.busy = 1;
				pthread_cond_broadcast(&lw.cond);
				pthread_mutex_unlock(&lw.lock);
			} else if ((rc = tr->send(tr->ctx, w, cell, task)) < 0) {
				goto done;
			}
			ws[w].busy = 1;
			ws[w].slot = next_slot;
			ws[w].task = task;
			if (++next_k == nt) {
				next_k = 0;
				next_slot++;
			}
			progressed = 1;
		}
		/* Collect what has come back. */
		int from = -1;
		pthread_mutex_lock(&lw.lock);
		if (lw.busy && lw.done) {
			lw.busy = 0;
			if (lw.rc < 0) {
				rc = plenum_error(lw.rc, "%s", lw.message);
				pthread_mutex_unlock(&lw.lock);
				goto done;
			}
			in = lw.result;
			memset(&lw.result, 0, sizeof lw.result);
			from = 0;
		} else if (!nremote && lw.busy) {
			/* Alone: sleep until the task ends or the next report is due. */
			struct timespec until;
			clock_gettime(CLOCK_REALTIME, &until);
			until.tv_nsec += 100000000L;
			if (until.tv_nsec >= 1000000000L) {
				until.tv_sec++;
				until.tv_nsec -= 1000000000L;
			}
			pthread_cond_timedwait(&lw.cond, &lw.lock, &until);
		}
		pthread_mutex_unlock(&lw.lock);
		if (from < 0 && nremote) {
			int got = tr->poll(tr->ctx, &from, &in);
			if (got < 0) {
				rc = got;
				goto done;
			}
			if (!got)
				from = -1;
			else if (from < 1 || from > nremote || !ws[from].busy) {
				rc = plenum_error(PLENUM_EINPUT, "a result from worker %d, which has no task", from);
				goto done;
			}
		}
		if (from >= 0) {
			size_t c, rl, xl, used;
			unsigned task;
			long ev = 0;
			const char *row, *x;
			progressed = 1;
			if ((rc = plenum_study_record_parse_(in.data, in.len, &c, &task, &row, &rl, &x, &xl,
			                                     &used)) < 0)
				goto done;
			pending_cell *pc = &pend[ws[from].slot];
			if (c != pc->cell || task != ws[from].task || used != in.len) {
				rc = plenum_error(PLENUM_EINPUT, "worker %d sent a result for task %u of cell %zu, "
				                  "not the one it was given", from, task, c);
				goto done;
			}
			if (from > 0 && sscanf(in.data, "R %*u %*u %ld", &ev) == 1)
				remote_evals += ev;
			ws[from].busy = 0;
			if (!(pc->records[task] = malloc(sizeof *pc->records[task]))) {
				rc = plenum_error(PLENUM_ENOMEM, "out of memory");
				goto done;
			}
			*pc->records[task] = in;
			memset(&in, 0, sizeof in);
			if (++pc->got == nt) {
				if ((rc = plenum_study_cell_write_(s, dir, pc->cell, pc->records)) < 0)
					goto done;
				for (unsigned t = 0; t < nt; t++) {
					plenum_buf_free(pc->records[t]);
					free(pc->records[t]);
					pc->records[t] = NULL;
				}
				written++;
				last = -1e9;
			}
		}
		double t = now_s();
		if (o->progress && t - last >= PROGRESS_S) {
			last = t;
			if (report(o, total, kept, written, &lw, remote_evals, cost_total, t - start)) {
				rc = plenum_error(PLENUM_ESTOPPED, "stopped");
				goto done;
			}
		}
		if (!progressed && nremote) {
			struct timespec ts = {0, POLL_NS};
			nanosleep(&ts, NULL);
		}
	}
	if (tr && tr->close && (rc = tr->close(tr->ctx)) < 0)
		goto done;
	tr = NULL;
	if (o->progress)
		report(o, total, kept, written, &lw, remote_evals, cost_total, now_s() - start);
	if (kept + written == total && only < 0)
		rc = plenum_study_write_summary(s, dir);
done:
	if (thread_started) {
		pthread_mutex_lock(&lw.lock);
		lw.halt = 1;
		lw.quit = 1;
		pthread_cond_broadcast(&lw.cond);
		pthread_mutex_unlock(&lw.lock);
		pthread_join(thread, NULL);
	}
	/* A failed or stopped run still tells the workers to go. */
	if (tr && tr->close) {
		char keep[1024];
		snprintf(keep, sizeof keep, "%s", plenum_error_message());
		tr->close(tr->ctx);
		if (rc < 0)
			plenum_error(rc, "%s", keep);
	}
	plenum_buf_free(&lw.result);
	plenum_buf_free(&in);
	for (size_t k = 0; pend && k < npend; k++) {
		for (unsigned t = 0; pend[k].records && t < nt; t++) {
			if (pend[k].records[t])
				plenum_buf_free(pend[k].records[t]);
			free(pend[k].records[t]);
		}
		free(pend[k].records);
	}
	free(pend);
	free(ws);
	pthread_cond_destroy(&lw.cond);
	pthread_mutex_destroy(&lw.lock);
	return rc;
}
