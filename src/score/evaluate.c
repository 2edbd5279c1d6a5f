/* src/score/evaluate.c: the chaotic coverage J (docs/objective.md): releases from
 * rest at seeded points of the array region, each simulated with a
 * Benettin shadow, scored by coverage weighted by chaos, averaged in a
 * fixed order.  The pool of util/parallel.c hands out batches of releases;
 * every release is computed alone, so the thread count changes nothing. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "score/schedule_internal.h"
#include "util/parallel_internal.h"
#include "plenum/common.h"
#include "plenum/metrics.h"
#include "plenum/rng.h"

void plenum_eval_release_point(const plenum_region *reg, uint64_t seed, uint64_t stream,
                               unsigned k, double *x, double *y)
{
	/* A randomly shifted R2 low-discrepancy sequence (Roberts 2018, from
	 * the plastic number): the points fill the region evenly, which takes
	 * the release position's share out of J's sampling noise, and the
	 * seeded shift makes each (seed, stream) an independent set. */
	const double g = 1.32471795724474602596;
	plenum_rng r;
	plenum_rng_seed_stream(&r, seed, stream);
	double u0 = plenum_rng_uniform(&r), v0 = plenum_rng_uniform(&r);
	double u = u0 + (double)(k + 1) / g, v = v0 + (double)(k + 1) / (g * g);
	u -= floor(u);
	v -= floor(v);
	if (reg->shape == PLENUM_REGION_DISC) {
		double rad = reg->radius * sqrt(u), a = 2.0 * M_PI * v;
		*x = rad * cos(a);
		*y = rad * sin(a);
	} else {
		*x = (u - 0.5) * reg->width;
		*y = (v - 0.5) * reg->height;
	}
}

typedef struct {
	const plenum_model *m;
	const plenum_region *reg;
	const plenum_eval_options *o;
	plenum_eval_release *rel;
	uint64_t *steps;
	plenum_eval_scratch *sc;	/* one per worker */
} job;

/* Task b: the releases of batch b, on the worker's own scratch. */
static int run_batch(void *arg, size_t b, unsigned worker)
{
	job *j = arg;
	unsigned k = (unsigned)b * PLENUM_EVAL_BATCH;
	unsigned count = j->o->releases - k < PLENUM_EVAL_BATCH ? j->o->releases - k
	                                                        : PLENUM_EVAL_BATCH;
	for (unsigned i = 0; i < count; i++)
		plenum_eval_release_point(j->reg, j->o->seed, j->o->stream, k + i, &j->rel[k + i].x0,
		                          &j->rel[k + i].y0);
	return plenum_eval_run_batch_(&j->rel[k], count, &j->steps[k], j->m, j->o, &j->sc[worker]);
}

/* J and its components at one setting, dp Pa above ambient (negative: the
 * design's own); o is checked. */
static int evaluate_at(plenum_eval_result *out, plenum_eval_release *rel, const plenum_design *d,
                       const plenum_eval_options *opts, double dp)
{
	plenum_eval_options o = *opts;
	plenum_model *m = NULL;
	uint64_t *steps = NULL;
	plenum_eval_scratch *scr = NULL;
	int rc = 0;
	plenum_model_options mo = PLENUM_MODEL_OPTIONS_INIT;
	mo.kind = o.model;
	mo.damping_q = o.damping_q;
	mo.pressure = dp;
	rc = plenum_model_new(&m, d, &mo);
	if (rc < 0)
		goto done;
	steps = calloc(o.releases, sizeof *steps);
	if (!steps) {
		rc = plenum_error(PLENUM_ENOMEM, "out of memory");
		goto done;
	}
	unsigned batches = (o.releases + PLENUM_EVAL_BATCH - 1) / PLENUM_EVAL_BATCH;
	unsigned nt = plenum_parallel_workers_(batches, o.threads);
	scr = calloc(nt, sizeof *scr);
	if (!scr) {
		rc = plenum_error(PLENUM_ENOMEM, "out of memory");
		goto done;
	}
	for (unsigned w = 0; w < nt; w++)
		plenum_eval_scratch_init(&scr[w]);
	job j;
	j.m = m;
	j.reg = &d->region;
	j.o = &o;
	j.rel = rel;
	j.steps = steps;
	j.sc = scr;
	rc = plenum_parallel_for_(batches, nt, run_batch, &j);
	for (unsigned w = 0; w < nt; w++)
		plenum_eval_scratch_free(&scr[w]);
	if (rc < 0)
		goto done;
	/* The reduction, in release order. */
	double sj = 0, sc = 0, se = 0, sl = 0, sk = 0, nch = 0, nfree = 0;
	uint64_t st = 0;
	for (unsigned k = 0; k < o.releases; k++) {
		sj += rel[k].score;
		sc += rel[k].coverage;
		se += rel[k].entropy;
		sl += rel[k].lyapunov;
		sk += rel[k].zero_one;
		nch += rel[k].chaotic;
		nfree += rel[k].free_swing;
		st += steps[k];
	}
	double n = (double)o.releases;
	out->objective = sj / n;
	out->coverage = sc / n;
	out->entropy = se / n;
	out->lyapunov = sl / n;
	out->zero_one = sk / n;
	out->chaotic_fraction = nch / n;
	out->free_swing_fraction = nfree / n;
	out->plenum_pressure = plenum_model_plenum_pressure(m);
	out->releases = o.releases;
	out->duration = o.duration;
	out->dt = o.dt;
	out->seed = o.seed;
	out->stream = o.stream;
	out->steps = st;
done:
	free(scr);
	free(steps);
	plenum_model_free(m);
	return rc;
}

/* The settings of d's valve curve, ascending (docs/objective.md). */
static unsigned valve_settings(double *p, const plenum_design *d, double pmax)
{
	unsigned n = 0;
	double k1 = plenum_design_kappa(d, 1.0); /* kappa per Pa */
	if (k1 > 0.0 && isfinite(k1))
		for (int i = -4; i <= 4 && n < PLENUM_VALVE_MAX - 2; i++) {
			double kap = PLENUM_VALVE_KAPPA_LO * pow(PLENUM_VALVE_BAND, (double)(i + 4));
			double pi = kap / k1;
			/* A lattice setting within 10 % of the limit adds nothing that
			 * the limit's own does not. */
			if (pi < pmax / 1.1)
				p[n++] = pi;
		}
	/* A band reaches down from the valve's limit too: a setting within it
	 * below the limit, if the lattice has none. */
	if (n == 0 || p[n - 1] < pmax / PLENUM_VALVE_BAND * (1.0 - 1e-9))
		p[n++] = pmax / PLENUM_VALVE_BAND;
	p[n++] = pmax;
	return n;
}

int plenum_evaluate_releases(plenum_eval_result *out, plenum_eval_release *per_release,
                             const plenum_design *d, const plenum_eval_options *opts)
{
	plenum_eval_options o = PLENUM_EVAL_OPTIONS_INIT;
	plenum_eval_release *rel = NULL;
	plenum_eval_result *at = NULL;
	double p[PLENUM_VALVE_MAX];
	int rc = 0;
	if (opts)
		o = *opts;
	memset(out, 0, sizeof *out);
	if (o.releases < 1 || o.releases > 1000000) {
		rc = plenum_error(PLENUM_EINPUT, "releases must be between 1 and 1000000");
		goto done;
	}
	if (o.dt == 0.0)
		o.dt = plenum_model_kind_dt(o.model);
	if (!isfinite(o.dt) || !(o.dt > 0.0) || o.dt > 0.1) {
		rc = plenum_error(PLENUM_EINPUT, "time step %g s must be positive and at most 0.1 s", o.dt);
		goto done;
	}
	if (!isfinite(o.duration) || !(o.duration >= PLENUM_J_SAMPLE_01 * 20) ||
	    o.duration / o.dt > 1e10) {
		rc = plenum_error(PLENUM_EINPUT, "duration %g s must be at least %g s and at most 1e10 steps",
		                  o.duration, PLENUM_J_SAMPLE_01 * 20);
		goto done;
	}
	if (o.model == PLENUM_MODEL_DRIVEN) {
		rc = plenum_error(PLENUM_EINPUT, "J scores releases from rest in a conservative field, and "
		                                 "the driven model is not one (docs/driven.md): score with "
		                                 "the physical model, simulate with the driven one");
		goto done;
	}
	if (isnan(o.pressure) || o.pressure > 1e7) {
		rc = plenum_error(PLENUM_EINPUT, "pressure setting %g Pa must be at most 10 MPa", o.pressure);
		goto done;
	}
	double pmax = plenum_design_max_pressure(d);
	unsigned np;
	if (o.pressure >= 0.0) {
		p[0] = o.pressure;
		np = 1;
	} else if (d->air.supply != PLENUM_SUPPLY_FLOW || o.model == PLENUM_MODEL_PAPER ||
	           !(pmax > 0.0) || !isfinite(pmax)) {
		/* A regulated supply has its one pressure, and so has the paper's
		 * program. */
		p[0] = -1.0;
		np = 1;
	} else {
		np = valve_settings(p, d, pmax);
	}
	rel = calloc((size_t)o.releases * np, sizeof *rel);
	at = calloc(np, sizeof *at);
	if (!rel || !at) {
		rc = plenum_error(PLENUM_ENOMEM, "out of memory");
		goto done;
	}
	uint64_t steps = 0;
	for (unsigned i = 0; i < np; i++) {
		if ((rc = evaluate_at(&at[i], rel + (size_t)i * o.releases, d, &o, p[i])) < 0)
			goto done;
		steps += at[i].steps;
		/* The setting itself, not the absolute pressure less ambient, so
		 * that 13 mmH2O reads back as 127.48645 Pa to the bit. */
		out->valve_pressure[i] = p[i] >= 0.0 ? p[i] : pmax;
		out->valve_j[i] = at[i].objective;
	}
	/* The band's mean at each setting; of equal bands the setting with the
	 * better J of its own wins, and then the lower pressure. */
	unsigned best = 0;
	double best_band = -1.0;
	for (unsigned i = 0; i < np; i++) {
		double lo = out->valve_pressure[i] / PLENUM_VALVE_BAND * (1.0 - 1e-9);
		double hi = out->valve_pressure[i] * PLENUM_VALVE_BAND * (1.0 + 1e-9);
		double sum = 0.0;
		unsigned cnt = 0;
		for (unsigned j = 0; j < np; j++)
			if (out->valve_pressure[j] >= lo && out->valve_pressure[j] <= hi) {
				sum += out->valve_j[j];
				cnt++;
			}
		double band = sum / (double)cnt;
		if (band > best_band || (band == best_band && out->valve_j[i] > out->valve_j[best])) {
			best_band = band;
			best = i;
		}
	}
	if (per_release)
		memcpy(per_release, rel + (size_t)best * o.releases, o.releases * sizeof *rel);
	double vp[PLENUM_VALVE_MAX], vj[PLENUM_VALVE_MAX];
	memcpy(vp, out->valve_pressure, sizeof vp);
	memcpy(vj, out->valve_j, sizeof vj);
	*out = at[best];
	memcpy(out->valve_pressure, vp, sizeof vp);
	memcpy(out->valve_j, vj, sizeof vj);
	out->valve_points = np;
	out->objective = best_band;
	out->max_pressure = pmax;
	out->recommended_pressure = vp[best];
	out->kappa = plenum_design_kappa(d, vp[best]);
	out->steps = steps;
done:
	free(rel);
	free(at);
	return rc;
}

int plenum_evaluate(plenum_eval_result *out, const plenum_design *d, const plenum_eval_options *opts)
{
	return plenum_evaluate_releases(out, NULL, d, opts);
}

static int cmp_double(const void *pa, const void *pb)
{
	double a = *(const double *)pa, b = *(const double *)pb;
	return a < b ? -1 : a > b;
}

/* Quantile q of the n sorted values v (linear between order statistics). */
static double quantile(const double *v, unsigned n, double q)
{
	double h = q * (double)(n - 1);
	unsigned i = (unsigned)floor(h);
	if (i + 1 >= n)
		return v[n - 1];
	return v[i] + (h - (double)i) * (v[i + 1] - v[i]);
}

int plenum_evaluate_tolerances(plenum_tolerance_result *out, const plenum_design *d,
                               const plenum_eval_options *eo, const plenum_tolerance_options *to)
{
	plenum_tolerance_options t = PLENUM_TOLERANCE_OPTIONS_INIT;
	plenum_design b = {0};
	double *j = NULL;
	int rc = 0, have = 0;
	if (to)
		t = *to;
	memset(out, 0, sizeof *out);
	if (t.samples < 2 || t.samples > 100000) {
		rc = plenum_error(PLENUM_EINPUT, "tolerance samples must be between 2 and 100000");
		goto done;
	}
	if (!(t.hole_position >= 0) || !(t.length >= 0 && t.length < 1) || !(t.cone_radius >= 0) ||
	    !(t.mass >= 0 && t.mass < 1) || !(t.discharge_lo > 0) || !(t.discharge_hi <= 1) ||
	    !(t.discharge_lo <= t.discharge_hi)) {
		rc = plenum_error(PLENUM_EINPUT, "tolerances must be non-negative, fractions below 1, "
		                                 "and the discharge range within (0, 1]");
		goto done;
	}
	j = malloc(t.samples * sizeof *j);
	if (!j || plenum_design_copy(&b, d) < 0) {
		rc = plenum_error(PLENUM_ENOMEM, "out of memory");
		goto done;
	}
	have = 1;
	plenum_rng r;
	plenum_rng_seed(&r, t.seed);
	for (unsigned s = 0; s < t.samples; s++) {
		/* Sample s draws its numbers in a fixed order, so a device depends
		 * only on the seed and s. */
		for (size_t i = 0; i < d->nholes; i++) {
			b.holes[i].x = d->holes[i].x + t.hole_position * (2.0 * plenum_rng_uniform(&r) - 1.0);
			b.holes[i].y = d->holes[i].y + t.hole_position * (2.0 * plenum_rng_uniform(&r) - 1.0);
		}
		b.pendulum.length = d->pendulum.length * (1.0 + t.length * (2.0 * plenum_rng_uniform(&r) - 1.0));
		double fm = 1.0 + t.mass * (2.0 * plenum_rng_uniform(&r) - 1.0);
		b.pendulum.mass = d->pendulum.mass * fm;
		b.pendulum.rod_mass = d->pendulum.rod_mass * fm;
		b.pendulum.cone_radius = d->pendulum.cone_radius +
		                         t.cone_radius * (2.0 * plenum_rng_uniform(&r) - 1.0);
		b.air.discharge = t.discharge_lo + (t.discharge_hi - t.discharge_lo) * plenum_rng_uniform(&r);
		plenum_eval_result er;
		if ((rc = plenum_evaluate(&er, &b, eo)) < 0)
			goto done;
		j[s] = er.objective;
	}
	double sum = 0.0, ss = 0.0;
	for (unsigned s = 0; s < t.samples; s++)
		sum += j[s];
	out->mean = sum / t.samples;
	for (unsigned s = 0; s < t.samples; s++)
		ss += (j[s] - out->mean) * (j[s] - out->mean);
	out->sd = sqrt(ss / (t.samples - 1));
	qsort(j, t.samples, sizeof *j, cmp_double);
	out->samples = t.samples;
	out->min = j[0];
	out->q25 = quantile(j, t.samples, 0.25);
	out->median = quantile(j, t.samples, 0.5);
	out->q75 = quantile(j, t.samples, 0.75);
	out->max = j[t.samples - 1];
done:
	if (have)
		plenum_design_free(&b);
	free(j);
	return rc;
}
