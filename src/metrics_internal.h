/* src/metrics_internal.h: the 0-1 test's table of cosines and sines,
 * private to the library.  Its frequencies come from a fixed seed, so every
 * series of the same length needs the same values; the batched evaluation
 * builds them once per thread instead of once per release. */
#ifndef PLENUM_METRICS_INTERNAL_H
#define PLENUM_METRICS_INTERNAL_H

#include <stddef.h>

typedef struct {
	size_t n, ncs;  /* series length, frequencies */
	double *c;      /* the ncs frequencies */
	double *cs, *sn; /* cos((j + 1) c_i) and sin((j + 1) c_i), row i = frequency */
} plenum_zero_one_table_;

/* Builds (or keeps, when it already fits) the table for n samples and ncs
 * frequencies (0: 16). */
int plenum_zero_one_table_build_(plenum_zero_one_table_ *t, size_t n, size_t ncs);
void plenum_zero_one_table_free_(plenum_zero_one_table_ *t);
/* plenum_zero_one_test through a table built for n samples. */
double plenum_zero_one_test_with_(const double *phi, size_t n, const plenum_zero_one_table_ *t);

#endif
