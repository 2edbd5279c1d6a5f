/* src/score/schedule.c: the objective's workload, a batch of releases with
 * their Benettin shadows in the eight lanes of sim/lanes.c, and what the
 * batch samples between chunks of steps: the coverage grid, the 0-1 test's
 * series and the Benettin renormalisations; then each release's score. */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include "score/schedule_internal.h"
#include "sim/lanes_internal.h"
#include "sim/model_internal.h"
#include "plenum/common.h"

_Static_assert(PLENUM_EVAL_BATCH <= 8, "plenum_coverage_add_n_ takes at most 8 points");
_Static_assert(2 * PLENUM_EVAL_BATCH == PLENUM_LANES, "a release and its shadow each fill a lane");
#define ALL_LANES PLENUM_LANES

void plenum_eval_scratch_init(plenum_eval_scratch *sc)
{
	memset(sc, 0, sizeof *sc);
}

void plenum_eval_scratch_free(plenum_eval_scratch *sc)
{
	plenum_zero_one_table_free_(&sc->zot);
	for (int i = 0; i < PLENUM_EVAL_BATCH; i++) {
		plenum_coverage_free(&sc->cov[i]);
		free(sc->phi[i]);
	}
	memset(sc, 0, sizeof *sc);
}

/* The chaos weight of a release (docs/objective.md). */
double plenum_eval_chaos_weight_(double lyapunov, double zero_one)
{
	(void)zero_one;
	double w = (lyapunov - PLENUM_J_LAMBDA_LO) / (PLENUM_J_LAMBDA_HI - PLENUM_J_LAMBDA_LO);
	return w < 0.0 ? 0.0 : (w > 1.0 ? 1.0 : w);
}

int plenum_eval_chaotic_(double lyapunov, double zero_one)
{
	return lyapunov > PLENUM_J_LAMBDA_CHAOS && zero_one > PLENUM_J_K_CHAOS;
}

void plenum_eval_finish_release_(plenum_eval_release *r)
{
	r->chaos = plenum_eval_chaos_weight_(r->lyapunov, r->zero_one);
	r->chaotic = plenum_eval_chaotic_(r->lyapunov, r->zero_one);
	r->score = r->free_swing ? 0.0 : r->coverage * r->chaos;
}

/* A batch of releases in its lanes, and the samples it takes between
 * chunks of steps: the coverage grid's point every PLENUM_J_SAMPLE, the 0-1
 * test's every PLENUM_J_SAMPLE_01, a Benettin renormalisation every
 * PLENUM_J_RENORM.  The next step count at which each falls is kept as a
 * running multiple (a division per chunk costs as much as a step). */
typedef struct {
	plenum_state *st;
	plenum_eval_scratch *sc;
	plenum_lyapunov *ly;
	size_t *k01;
	const plenum_model *m;
	const plenum_integrator *integ;
	double dt;
	long long n, every_cov, every_01, every_renorm;
	long long at_cov, at_01, at_renorm;
} batch_plan;

/* The step count at which the chunk from k ends. */
static long long plan_next(void *ctx)
{
	const batch_plan *p = ctx;
	long long next = p->at_cov < p->at_01 ? p->at_cov : p->at_01;
	next = p->at_renorm < next ? p->at_renorm : next;
	return p->n < next ? p->n : next;
}

/* Does the chunk ending at k need whole states (a sample beyond the
 * releases' positions)? */
static int plan_whole(void *ctx, long long k)
{
	const batch_plan *p = ctx;
	return k == p->at_renorm;
}

/* The samples due at step count k, taken from the lanes' states. */
static void plan_sample(void *ctx, long long k)
{
	batch_plan *p = ctx;
	int cov = k == p->at_cov, s01 = k == p->at_01, renorm = k == p->at_renorm;
	p->at_cov += cov ? p->every_cov : 0;
	p->at_01 += s01 ? p->every_01 : 0;
	p->at_renorm += renorm ? p->every_renorm : 0;
	if (cov) {
		double x[PLENUM_EVAL_BATCH], y[PLENUM_EVAL_BATCH];
		for (unsigned r = 0; r < PLENUM_EVAL_BATCH; r++) {
			x[r] = p->st[2 * r].x;
			y[r] = p->st[2 * r].y;
		}
		plenum_coverage_add_n_(p->sc->cov, x, y, PLENUM_EVAL_BATCH);
	}
	for (unsigned r = 0; r < PLENUM_EVAL_BATCH; r++) {
		plenum_state *a = &p->st[2 * r], *b = &p->st[2 * r + 1];
		if (s01)
			p->sc->phi[r][p->k01[r]++] = a->x;
		if (renorm)
			plenum_lyapunov_renormalise(&p->ly[r], p->m, p->integ, a, b,
			                            (double)p->every_renorm * p->dt);
	}
}

static long long steps_of(double t, double dt)
{
	long long k = llround(t / dt);
	return k < 1 ? 1 : k;
}

int plenum_eval_run_batch_(plenum_eval_release *rel, unsigned count, uint64_t *steps,
                           const plenum_model *m, const plenum_eval_options *o,
                           plenum_eval_scratch *sc)
{
	const plenum_integrator *integ =
		plenum_integrator_find(plenum_model_kind_integrator(m->kind));
	double dt = o->dt;
	long long n = llround(o->duration / dt);
	long long every_cov = steps_of(PLENUM_J_SAMPLE, dt);
	long long every_01 = steps_of(PLENUM_J_SAMPLE_01, dt);
	long long every_renorm = steps_of(PLENUM_J_RENORM, dt);
	size_t nphi = (size_t)(n / every_01) + 1;
	plenum_state st[ALL_LANES];
	plenum_lyapunov ly[PLENUM_EVAL_BATCH];
	int acted[ALL_LANES];
	size_t k01[PLENUM_EVAL_BATCH];
	memset(st, 0, sizeof st);
	for (unsigned r = 0; r < PLENUM_EVAL_BATCH; r++) {
		/* A batch short of releases repeats its first in the idle lanes. */
		const plenum_eval_release *src = &rel[r < count ? r : 0];
		if (nphi > sc->phicap[r]) {
			double *p = realloc(sc->phi[r], nphi * sizeof *p);
			if (!p)
				return plenum_error(PLENUM_ENOMEM, "out of memory");
			sc->phi[r] = p;
			sc->phicap[r] = nphi;
		}
		plenum_state *a = &st[2 * r], *b = &st[2 * r + 1];
		a->x = src->x0;
		a->y = src->y0;
		integ->start(a, m);
		double e = plenum_model_energy(m, a->x, a->y, 0.0, 0.0);
		rel[r < count ? r : 0].reach = plenum_model_reach(m, e);
		int rc = plenum_coverage_reset(&sc->cov[r], plenum_model_reach(m, e) +
		                                                0.5 * m->rc * PLENUM_J_CELL,
		                               m->rc * PLENUM_J_CELL);
		if (rc < 0)
			return rc;
		plenum_lyapunov_start(&ly[r], PLENUM_J_D0, m, integ, a, b);
		acted[2 * r] = a->sig != 0;
		acted[2 * r + 1] = b->sig != 0;
		k01[r] = 0;
		plenum_coverage_add(&sc->cov[r], a->x, a->y);
	}
	batch_plan plan = {.st = st, .sc = sc, .ly = ly, .k01 = k01, .m = m, .integ = integ,
	                   .dt = dt, .n = n, .every_cov = every_cov, .every_01 = every_01,
	                   .every_renorm = every_renorm, .at_cov = every_cov, .at_01 = every_01,
	                   .at_renorm = every_renorm};
	plenum_lane_schedule_ s = {plan_next, plan_whole, plan_sample, &plan};
	plenum_lanes_run_(st, acted, m, integ, dt, n, o->reference, &s);
	if (k01[0] >= 20) {
		int rc = plenum_zero_one_table_build_(&sc->zot, k01[0], 0);
		if (rc < 0)
			return rc;
	}
	for (unsigned r = 0; r < count; r++) {
		plenum_eval_release *x = &rel[r];
		x->coverage = plenum_coverage_fraction(&sc->cov[r]);
		x->entropy = plenum_coverage_entropy(&sc->cov[r]);
		x->lyapunov = plenum_lyapunov_exponent(&ly[r]);
		x->zero_one = plenum_zero_one_test_with_(sc->phi[r], k01[r], &sc->zot);
		x->free_swing = !acted[2 * r];
		plenum_eval_finish_release_(x);
		steps[r] = 2u * (uint64_t)n;
	}
	return 0;
}
