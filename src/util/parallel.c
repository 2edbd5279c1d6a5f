/* src/util/parallel.c: the core count and the library's one thread pool
 * (util/parallel_internal.h), over POSIX threads. */
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>
#include "util/parallel_internal.h"
#include "plenum/common.h"

/* More threads than this only cost memory. */
#define PLENUM_THREADS_MAX 256u

unsigned plenum_cpu_count(void)
{
	long n = sysconf(_SC_NPROCESSORS_ONLN);
	return n > 0 ? (unsigned)n : 1u;
}

unsigned plenum_parallel_workers_(size_t n, unsigned threads)
{
	if (threads == 0)
		threads = plenum_cpu_count();
	if (threads > n)
		threads = (unsigned)n;
	if (threads > PLENUM_THREADS_MAX)
		threads = PLENUM_THREADS_MAX;
	return threads ? threads : 1u;
}

typedef struct {
	plenum_task_fn fn;
	void *ctx;
	size_t n;
	atomic_size_t next;
	atomic_int failed;
	pthread_mutex_t lock;
	size_t first;	/* the lowest failed index so far (n: none) */
	int rc;
	char msg[512];
} pool;

typedef struct {
	pool *p;
	unsigned worker;
} seat;

static void *work(void *arg)
{
	seat *s = arg;
	pool *p = s->p;
	for (;;) {
		if (atomic_load(&p->failed))
			break;
		size_t k = atomic_fetch_add(&p->next, 1);
		if (k >= p->n)
			break;
		int rc = p->fn(p->ctx, k, s->worker);
		if (rc < 0) {
			pthread_mutex_lock(&p->lock);
			if (k < p->first) {
				p->first = k;
				p->rc = rc;
				snprintf(p->msg, sizeof p->msg, "%s", plenum_error_message());
			}
			pthread_mutex_unlock(&p->lock);
			atomic_store(&p->failed, 1);
		}
	}
	return NULL;
}

int plenum_parallel_for_(size_t n, unsigned threads, plenum_task_fn fn, void *ctx)
{
	if (n == 0)
		return 0;
	unsigned nt = plenum_parallel_workers_(n, threads);
	pool p;
	p.fn = fn;
	p.ctx = ctx;
	p.n = n;
	atomic_init(&p.next, 0);
	atomic_init(&p.failed, 0);
	pthread_mutex_init(&p.lock, NULL);
	p.first = n;
	p.rc = 0;
	p.msg[0] = '\0';
	pthread_t *tids = nt > 1 ? calloc(nt - 1, sizeof *tids) : NULL;
	seat *seats = calloc(nt, sizeof *seats);
	if (!seats || (nt > 1 && !tids)) {
		free(tids);
		free(seats);
		pthread_mutex_destroy(&p.lock);
		return plenum_error(PLENUM_ENOMEM, "out of memory");
	}
	unsigned started = 0;
	for (unsigned w = 0; w < nt; w++) {
		seats[w].p = &p;
		seats[w].worker = w;
	}
	for (; started + 1 < nt; started++)
		if (pthread_create(&tids[started], NULL, work, &seats[started + 1]))
			break;
	work(&seats[0]);
	for (unsigned i = 0; i < started; i++)
		pthread_join(tids[i], NULL);
	free(tids);
	free(seats);
	pthread_mutex_destroy(&p.lock);
	if (p.first < n)
		return plenum_error(p.rc, "%s", p.msg);
	return 0;
}
