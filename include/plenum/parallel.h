/* plenum/parallel.h: how many threads the machine offers (src/util/parallel.c).
 * Every command that takes --threads defaults to this count. */
#ifndef PLENUM_PARALLEL_H
#define PLENUM_PARALLEL_H

#ifdef __cplusplus
extern "C" {
#endif

/* The number of online cores (at least 1). */
unsigned plenum_cpu_count(void);

#ifdef __cplusplus
}
#endif
#endif
