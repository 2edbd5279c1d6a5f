/* src/score/schedule_internal.h: the constants of J (docs/objective.md
 * explains each), a batch of releases and the score of one
 * (src/score/schedule.c), private to the library. */
#ifndef PLENUM_SCHEDULE_INTERNAL_H
#define PLENUM_SCHEDULE_INTERNAL_H

#include "score/metrics_internal.h"
#include "plenum/evaluate.h"
#include "plenum/metrics.h"

#define PLENUM_J_CELL 0.25        /* coverage cell, in cone radii */
#define PLENUM_J_SAMPLE 0.01      /* s, coverage sample interval */
#define PLENUM_J_SAMPLE_01 0.5    /* s, sample interval of the 0-1 test's series */
#define PLENUM_J_RENORM 0.25      /* s, Benettin renormalisation interval */
#define PLENUM_J_D0 1e-8          /* Benettin separation, scaled phase space */
#define PLENUM_J_LAMBDA_LO 0.2    /* 1/s, chaos weight 0 at and below */
#define PLENUM_J_LAMBDA_HI 1.0    /* 1/s, chaos weight 1 at and above */
#define PLENUM_J_LAMBDA_CHAOS 0.2 /* 1/s, "chaotic" needs a larger exponent */
#define PLENUM_J_K_CHAOS 0.5      /* and a 0-1 test K above this */

/* Releases integrated together: each with its shadow, in two groups of four
 * SIMD lanes. */
#define PLENUM_EVAL_BATCH 4

typedef struct {
	plenum_zero_one_table_ zot;
	plenum_coverage cov[PLENUM_EVAL_BATCH];
	double *phi[PLENUM_EVAL_BATCH];
	size_t phicap[PLENUM_EVAL_BATCH];
} plenum_eval_scratch;

void plenum_eval_scratch_init(plenum_eval_scratch *sc);
void plenum_eval_scratch_free(plenum_eval_scratch *sc);
/* Simulates releases rel[0 .. count-1] (count <= PLENUM_EVAL_BATCH, x0 and
 * y0 set) together and fills the rest of each; steps[i] gets the
 * integration steps each took.  Every release's result is the same as if
 * it ran alone. */
int plenum_eval_run_batch_(plenum_eval_release *rel, unsigned count, uint64_t *steps,
                           const plenum_model *m, const plenum_eval_options *o,
                           plenum_eval_scratch *sc);
void plenum_eval_finish_release_(plenum_eval_release *r);
double plenum_eval_chaos_weight_(double lyapunov, double zero_one);
int plenum_eval_chaotic_(double lyapunov, double zero_one);

#endif
