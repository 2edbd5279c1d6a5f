/* plenum/optimise.h: searching hole positions and ANSI drills for the
 * highest chaotic coverage J (evaluate.h) with NLopt (S. G. Johnson, "The
 * NLopt nonlinear-optimization package"), and the random-search baseline
 * every algorithm is measured against.
 *
 *     plenum_opt_options oo = PLENUM_OPT_OPTIONS_INIT;
 *     oo.evaluations = 500;
 *     plenum_optimiser *opt = NULL;
 *     plenum_design best;
 *     if (plenum_optimiser_new(&opt, &design, &oo) < 0) ...   (says how many holes fit)
 *     if (plenum_optimiser_run(opt) < 0) ...
 *     plenum_optimiser_best(&best, opt);                       (valid, with provenance)
 *     ...
 *     plenum_design_free(&best);
 *     plenum_optimiser_free(opt);
 *
 * The search runs in two phases.  First every hole's position and a
 * continuous drill-size index are searched together (the drills relaxed);
 * the index rounds down to one of the design's allowed number drills, and
 * each centre keeps clear of the region's edge by the largest allowed
 * drill's radius, so rounding can never move a hole's circle out of the
 * region (the spacing rule is centre to centre, so rounding cannot break
 * it).  Then the positions are polished with the drills fixed.  Candidates
 * that break the spacing or the region are never simulated: ISRES and
 * COBYLA see the spacing as one vector inequality constraint and get a
 * penalty for such points; the others see the layout repaired (holes pushed
 * apart and into the region) before it is scored.
 *
 * Common random numbers: every candidate is scored on one fixed release set
 * (eval.seed, search_stream); the best design is re-scored at the end on a
 * held-out set (eval.seed, held_out_stream).  The search's own randomness
 * comes from seed alone, so a run is reproducible on any number of
 * threads.  NLopt's generator is global to the process: run one optimiser
 * at a time. */
#ifndef PLENUM_OPTIMISE_H
#define PLENUM_OPTIMISE_H

#include <stddef.h>
#include <stdint.h>
#include "design.h"
#include "evaluate.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
	PLENUM_OPT_ISRES,    /* global: evolution strategy, stochastic ranking (NLOPT_GN_ISRES) */
	PLENUM_OPT_CRS2_LM,  /* global: controlled random search, local mutation (NLOPT_GN_CRS2_LM) */
	PLENUM_OPT_ESCH,     /* global: evolutionary algorithm (NLOPT_GN_ESCH) */
	PLENUM_OPT_MLSL_LDS, /* global: multi-level single linkage, Sobol points, local searches
	                      * by the local optimiser (NLOPT_G_MLSL_LDS) */
	PLENUM_OPT_SBPLX,    /* local: subplex, Nelder-Mead on subspaces (NLOPT_LN_SBPLX) */
	PLENUM_OPT_COBYLA,   /* local: linear approximations, constraints (NLOPT_LN_COBYLA) */
	PLENUM_OPT_BOBYQA,   /* local: quadratic models in a box (NLOPT_LN_BOBYQA) */
	PLENUM_OPT_RANDOM    /* random valid layouts (random.h), the baseline */
} plenum_opt_algorithm;
#define PLENUM_OPT_ALGORITHMS 8
/* The algorithm that wins the benchmark of `make bench-optimise`. */
#define PLENUM_OPT_DEFAULT PLENUM_OPT_ESCH

/* "isres", "crs2-lm", "esch", "mlsl-lds", "sbplx", "cobyla", "bobyqa",
 * "random"; from_string ignores case and takes '_' for '-'. */
const char *plenum_opt_algorithm_to_string(plenum_opt_algorithm a);
int plenum_opt_algorithm_from_string(plenum_opt_algorithm *out, const char *s);
/* One line saying what the algorithm is, for --help. */
const char *plenum_opt_algorithm_describe(plenum_opt_algorithm a);
/* Is it a local optimiser (usable to polish and inside MLSL)? */
int plenum_opt_algorithm_is_local(plenum_opt_algorithm a);

/* Why a search ended. */
typedef enum {
	PLENUM_OPT_STOP_BUDGET,    /* the evaluations were used up */
	PLENUM_OPT_STOP_CONVERGED, /* the algorithm finished before the budget */
	PLENUM_OPT_STOP_REQUESTED, /* plenum_optimiser_stop or the progress callback */
	PLENUM_OPT_STOP_STALLED    /* too many candidates broke the rules in a row */
} plenum_opt_stop;
const char *plenum_opt_stop_to_string(plenum_opt_stop s);

/* What the progress callback sees after each evaluation. */
typedef struct {
	long evaluations;           /* evaluations so far, earlier (resumed) ones included */
	long budget;                /* evaluations in all */
	double j;                   /* J of this candidate on the search's release set */
	double best_j;              /* the best J so far */
	int improved;               /* this candidate is the new best */
	const char *phase;          /* "search" (drills relaxed) or "polish" (drills fixed) */
	const plenum_design *candidate; /* the layout just scored (it keeps every rule) */
	const plenum_design *best;  /* the best design so far: valid, provenance filled
	                             * (j_held_out NaN); both valid until the callback returns */
} plenum_opt_progress;

/* Called after every evaluation; a nonzero return stops the search. */
typedef int (*plenum_opt_progress_fn)(const plenum_opt_progress *p, void *payload);

typedef struct {
	plenum_opt_algorithm algorithm; /* PLENUM_OPT_DEFAULT */
	/* Polishes positions after a global search and runs MLSL's local
	 * searches; must be local.  PLENUM_OPT_SBPLX */
	plenum_opt_algorithm local;
	size_t count;             /* holes; 0: the design's count, or 20 if it has none */
	long evaluations;         /* budget in all, evaluations_done included, 2000 */
	long evaluations_done;    /* spent by an earlier run this one resumes, 0 */
	uint64_t seed;            /* the search's seed, 1 */
	double polish_fraction;   /* share of the budget for the polish, 0.3; 0: none */
	/* Population of ISRES, CRS2-LM and ESCH (parents; ESCH breeds 1.5 times
	 * as many offspring) and MLSL's samples per round; 0: 20 for ESCH, one
	 * more than the variables for ISRES, two more for CRS2-LM (NLopt's
	 * least), 4 for MLSL, so that a population fits a budget of hundreds. */
	unsigned population;
	/* How a candidate is scored: releases, duration, dt, threads, model;
	 * seed is the release sets' seed, stream is ignored. */
	plenum_eval_options eval;
	uint64_t search_stream;   /* release set of the search, 0 */
	uint64_t held_out_stream; /* release set of the final re-score, 1 */
	plenum_opt_progress_fn progress; /* may be NULL */
	void *payload;
} plenum_opt_options;
#define PLENUM_OPT_EVALUATIONS 2000
#define PLENUM_OPT_OPTIONS_INIT                                                         \
	{.algorithm = PLENUM_OPT_DEFAULT, .local = PLENUM_OPT_SBPLX, .count = 0,            \
	 .evaluations = PLENUM_OPT_EVALUATIONS, .evaluations_done = 0, .seed = 1,           \
	 .polish_fraction = 0.3, .population = 0, .eval = PLENUM_EVAL_OPTIONS_INIT,         \
	 .search_stream = 0, .held_out_stream = 1, .progress = NULL, .payload = NULL}

typedef struct {
	long evaluations;       /* in all, earlier ones included */
	double j_in_sample;     /* the best design's J on the search's release set */
	double j_held_out;      /* its J on the held-out set; NaN before the re-score */
	plenum_opt_stop stop;
	int start_repaired;     /* the design's holes broke a rule and were repaired */
	int start_random;       /* the start was a seeded random layout */
	long rejected;          /* candidates that broke a rule (never simulated) */
} plenum_opt_result;

typedef struct plenum_optimiser plenum_optimiser;

/* Prepares a search over design d (sheet, region, spacing, drill range and
 * physics; its holes are the start when their count matches).  Fails at
 * once with PLENUM_EINPUT, saying how many holes fit, when the count cannot
 * keep the spacing in the region; also for senseless options.  *out
 * belongs to the caller (plenum_optimiser_free). */
int plenum_optimiser_new(plenum_optimiser **out, const plenum_design *d, const plenum_opt_options *opts);
/* Runs the search, then re-scores the best design on the held-out set.
 * A stop (plenum_optimiser_stop, the callback) is not an error: it returns
 * 0 with the best design so far re-scored.  Negative on failure. */
int plenum_optimiser_run(plenum_optimiser *o);
/* Asks a running search to stop after the current evaluation.  Safe to call
 * from a signal handler or another thread. */
void plenum_optimiser_stop(plenum_optimiser *o);
/* A copy of the best design so far (valid) with its provenance into out,
 * which the caller frees with plenum_design_free. */
int plenum_optimiser_best(plenum_design *out, const plenum_optimiser *o);
void plenum_optimiser_result(plenum_opt_result *out, const plenum_optimiser *o);
void plenum_optimiser_free(plenum_optimiser *o);

#ifdef __cplusplus
}
#endif
#endif
