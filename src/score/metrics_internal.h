/* src/score/metrics_internal.h: what the batched evaluation takes from the
 * metrics, private to the library: points added to several coverage grids
 * at once, and the 0-1 test's table of cosines and sines.  The test's
 * frequencies come from a fixed seed, so every series of the same length
 * needs the same values; the batched evaluation builds them once per
 * thread instead of once per release. */
#ifndef PLENUM_METRICS_INTERNAL_H
#define PLENUM_METRICS_INTERNAL_H

#include <stddef.h>
#include "plenum/metrics.h"

/* plenum_coverage_add of point k to grid c[k], for k < n (at most 8): the
 * divisions first, for all of them, so that they overlap.  The public
 * plenum_coverage_add is this with n = 1. */
static inline void plenum_coverage_add_n_(plenum_coverage *c, const double *x, const double *y,
                                          unsigned n)
{
	double fx[8], fy[8];
	for (unsigned k = 0; k < n; k++) {
		double half = 0.5 * c[k].side * c[k].cell;
		fx[k] = (x[k] + half) / c[k].cell;
		fy[k] = (y[k] + half) / c[k].cell;
	}
	for (unsigned k = 0; k < n; k++) {
		plenum_coverage *g = &c[k];
		if (!(fx[k] >= 0.0 && fy[k] >= 0.0 && fx[k] < g->side && fy[k] < g->side))
			continue;
		size_t i = (size_t)fy[k] * (size_t)g->side + (size_t)fx[k];
		if (!g->inside[i])
			continue;
		if (g->counts[i]++ == 0)
			g->visited++;
		g->samples++;
	}
}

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
