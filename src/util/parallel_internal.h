/* src/util/parallel_internal.h: the library's one thread pool, private to
 * the library (src/util/parallel.c).  Tasks 0..n-1 are handed out in order
 * from a shared counter to up to `threads` threads, the calling thread one
 * of them; the result is the first failure in task order, with that task's
 * own status and message, or 0. */
#ifndef PLENUM_PARALLEL_INTERNAL_H
#define PLENUM_PARALLEL_INTERNAL_H

#include <stddef.h>
#include "plenum/parallel.h"

/* One task: k is the task's index, worker the index (0 .. workers-1) of the
 * thread running it, for per-thread scratch.  Returns 0, or a negative
 * plenum_status with the thread's error set (plenum_error). */
typedef int (*plenum_task_fn)(void *ctx, size_t k, unsigned worker);

/* The number of threads plenum_parallel_for_ uses for n tasks on
 * `threads` threads (0: plenum_cpu_count()): at least 1, at most n. */
unsigned plenum_parallel_workers_(size_t n, unsigned threads);

/* Runs fn(ctx, k, worker) for every k below n.  After a failure no task is
 * started, but every task already started runs to its end; since tasks
 * start in order, the failure of the lowest index is always among those
 * that ran, and it is the one reported, whatever the thread count.  A
 * thread that cannot be created leaves its share to the others. */
int plenum_parallel_for_(size_t n, unsigned threads, plenum_task_fn fn, void *ctx);

#endif
