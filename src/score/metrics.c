/* src/score/metrics.c: coverage grids, entropy, Benettin's Lyapunov exponent, the
 * Gottwald-Melbourne 0-1 test (the "modified" K_c of their 2009 paper,
 * eq. 3.4-3.6), FFTW spectra and histograms with a normal fit. */
#include <fftw3.h>
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include "score/metrics_internal.h"
#include "sim/model_internal.h"
#include "plenum/common.h"
#include "plenum/metrics.h"
#include "plenum/rng.h"

/* ---- coverage ---- */

int plenum_coverage_reset(plenum_coverage *c, double radius, double cell)
{
	if (!(cell > 0.0) || !isfinite(cell) || !(radius >= 0.0) || !isfinite(radius))
		return plenum_error(PLENUM_EINPUT, "coverage grid: cell and radius must be positive");
	double side = 2.0 * ceil(radius / cell);
	if (side < 1.0)
		side = 2.0;
	if (side * side > 16e6)
		return plenum_error(PLENUM_EINPUT, "coverage grid of %.0f cells is too large", side * side);
	size_t n = (size_t)side * (size_t)side;
	if (n > c->cap) {
		uint32_t *counts = realloc(c->counts, n * sizeof *counts);
		if (!counts)
			return plenum_error(PLENUM_ENOMEM, "out of memory");
		c->counts = counts;
		uint8_t *inside = realloc(c->inside, n);
		if (!inside)
			return plenum_error(PLENUM_ENOMEM, "out of memory");
		c->inside = inside;
		c->cap = n;
	}
	c->cell = cell;
	c->radius = radius;
	c->side = (int)side;
	c->visited = 0;
	c->samples = 0;
	c->reachable = 0;
	memset(c->counts, 0, n * sizeof *c->counts);
	double half = 0.5 * side * cell;
	double r2 = radius * radius;
	for (int iy = 0; iy < c->side; iy++)
		for (int ix = 0; ix < c->side; ix++) {
			double cx = -half + (ix + 0.5) * cell, cy = -half + (iy + 0.5) * cell;
			int in = cx * cx + cy * cy <= r2;
			c->inside[(size_t)iy * (size_t)c->side + (size_t)ix] = (uint8_t)in;
			c->reachable += (size_t)in;
		}
	return 0;
}

void plenum_coverage_add(plenum_coverage *c, double x, double y)
{
	plenum_coverage_add_n_(c, &x, &y, 1);
}

double plenum_coverage_fraction(const plenum_coverage *c)
{
	return c->reachable ? (double)c->visited / (double)c->reachable : 0.0;
}

double plenum_coverage_entropy(const plenum_coverage *c)
{
	if (c->reachable < 2 || c->samples == 0)
		return 0.0;
	double h = 0.0, n = (double)c->samples;
	size_t cells = (size_t)c->side * (size_t)c->side;
	for (size_t k = 0; k < cells; k++)
		if (c->counts[k]) {
			double p = c->counts[k] / n;
			h -= p * log(p);
		}
	return h / log((double)c->reachable);
}

void plenum_coverage_free(plenum_coverage *c)
{
	free(c->counts);
	free(c->inside);
	memset(c, 0, sizeof *c);
}

/* ---- Lyapunov ---- */

static void set_shadow(const plenum_lyapunov *l, const plenum_model *m,
                       const plenum_integrator *integ, const plenum_state *a, plenum_state *b,
                       double ex, double ey, double evx, double evy)
{
	/* (ex, ey, evx, evy) is a unit vector in scaled phase space. */
	double t = b->t;
	plenum_state s;
	memset(&s, 0, sizeof s);
	s.t = t;
	s.x = a->x + l->d0 * l->length * ex;
	s.y = a->y + l->d0 * l->length * ey;
	s.vx = a->vx + l->d0 * l->vscale * evx;
	s.vy = a->vy + l->d0 * l->vscale * evy;
	integ->start(&s, m);
	*b = s;
}

void plenum_lyapunov_start(plenum_lyapunov *l, double d0, const plenum_model *m,
                           const plenum_integrator *integ, const plenum_state *main,
                           plenum_state *shadow)
{
	l->d0 = d0;
	l->length = m->rc;
	l->vscale = m->rc * sqrt(m->w2);
	l->log_sum = 0.0;
	l->time = 0.0;
	l->count = 0;
	shadow->t = main->t;
	/* The first offset points along every axis alike. */
	set_shadow(l, m, integ, main, shadow, 0.5, 0.5, 0.5, 0.5);
}

double plenum_lyapunov_distance(const plenum_lyapunov *l, const plenum_state *a,
                                const plenum_state *b)
{
	double dx = (b->x - a->x) / l->length, dy = (b->y - a->y) / l->length;
	double dvx = (b->vx - a->vx) / l->vscale, dvy = (b->vy - a->vy) / l->vscale;
	return sqrt(dx * dx + dy * dy + dvx * dvx + dvy * dvy);
}

void plenum_lyapunov_renormalise(plenum_lyapunov *l, const plenum_model *m,
                                 const plenum_integrator *integ, const plenum_state *main,
                                 plenum_state *shadow, double elapsed)
{
	double d = plenum_lyapunov_distance(l, main, shadow);
	l->time += elapsed;
	l->count++;
	if (!(d > 0.0) || !isfinite(d)) {
		/* The two coincide (or broke): start the shadow afresh. */
		set_shadow(l, m, integ, main, shadow, 0.5, 0.5, 0.5, 0.5);
		return;
	}
	l->log_sum += log(d / l->d0);
	double ex = (shadow->x - main->x) / l->length / d, ey = (shadow->y - main->y) / l->length / d;
	double evx = (shadow->vx - main->vx) / l->vscale / d;
	double evy = (shadow->vy - main->vy) / l->vscale / d;
	set_shadow(l, m, integ, main, shadow, ex, ey, evx, evy);
}

double plenum_lyapunov_exponent(const plenum_lyapunov *l)
{
	return l->time > 0.0 ? l->log_sum / l->time : 0.0;
}

/* ---- 0-1 test ---- */

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

static double correlation(const double *a, const double *b, size_t n)
{
	double ma = 0.0, mb = 0.0;
	for (size_t i = 0; i < n; i++) {
		ma += a[i];
		mb += b[i];
	}
	ma /= (double)n;
	mb /= (double)n;
	double sab = 0.0, saa = 0.0, sbb = 0.0;
	for (size_t i = 0; i < n; i++) {
		sab += (a[i] - ma) * (b[i] - mb);
		saa += (a[i] - ma) * (a[i] - ma);
		sbb += (b[i] - mb) * (b[i] - mb);
	}
	if (!(saa > 0.0) || !(sbb > 0.0))
		return 0.0;
	return sab / sqrt(saa * sbb);
}

int plenum_zero_one_table_build_(plenum_zero_one_table_ *t, size_t n, size_t ncs)
{
	if (ncs == 0)
		ncs = 16;
	if (t->cs && t->n == n && t->ncs == ncs)
		return 0;
	plenum_zero_one_table_free_(t);
	size_t cells = n * ncs;
	t->c = malloc(ncs * sizeof *t->c);
	t->cs = malloc((cells ? cells : 1) * sizeof *t->cs);
	t->sn = malloc((cells ? cells : 1) * sizeof *t->sn);
	if (!t->c || !t->cs || !t->sn) {
		plenum_zero_one_table_free_(t);
		return plenum_error(PLENUM_ENOMEM, "out of memory");
	}
	t->n = n;
	t->ncs = ncs;
	plenum_rng rng;
	plenum_rng_seed(&rng, 0x01234567u);
	for (size_t ic = 0; ic < ncs; ic++) {
		double c = M_PI / 5.0 + plenum_rng_uniform(&rng) * (3.0 * M_PI / 5.0);
		t->c[ic] = c;
		for (size_t j = 0; j < n; j++) {
			double a = (double)(j + 1) * c;
			t->cs[ic * n + j] = cos(a);
			t->sn[ic * n + j] = sin(a);
		}
	}
	return 0;
}

void plenum_zero_one_table_free_(plenum_zero_one_table_ *t)
{
	free(t->c);
	free(t->cs);
	free(t->sn);
	memset(t, 0, sizeof *t);
}

double plenum_zero_one_test_with_(const double *phi, size_t n, const plenum_zero_one_table_ *t)
{
	if (n < 20 || t->n != n)
		return 0.0;
	size_t ncs = t->ncs;
	size_t ncut = n / 10;
	double *p = malloc((n + 1) * sizeof *p), *q = malloc((n + 1) * sizeof *q);
	double *dn = malloc(ncut * sizeof *dn), *lag = malloc(ncut * sizeof *lag);
	double *kc = malloc(ncs * sizeof *kc);
	double result = 0.0;
	if (!p || !q || !dn || !lag || !kc)
		goto done;
	double mean = 0.0;
	for (size_t j = 0; j < n; j++)
		mean += phi[j];
	mean /= (double)n;
	double var = 0.0;
	for (size_t j = 0; j < n; j++)
		var += (phi[j] - mean) * (phi[j] - mean);
	if (!(var > 0.0))
		goto done;
	for (size_t k = 1; k <= ncut; k++)
		lag[k - 1] = (double)k;
	for (size_t ic = 0; ic < ncs; ic++) {
		double c = t->c[ic];
		const double *cs = t->cs + ic * n, *sn = t->sn + ic * n;
		p[0] = q[0] = 0.0;
		for (size_t j = 0; j < n; j++) {
			p[j + 1] = p[j] + phi[j] * cs[j];
			q[j + 1] = q[j] + phi[j] * sn[j];
		}
		for (size_t k = 1; k <= ncut; k++) {
			double s = 0.0;
			size_t cnt = n - ncut;
			for (size_t j = 0; j < cnt; j++) {
				double dp = p[j + 1 + k] - p[j + 1], dq = q[j + 1 + k] - q[j + 1];
				s += dp * dp + dq * dq;
			}
			double mc = s / (double)cnt;
			double vosc = mean * mean * (1.0 - cos((double)k * c)) / (1.0 - cos(c));
			dn[k - 1] = mc - vosc;
		}
		kc[ic] = correlation(lag, dn, ncut);
	}
	qsort(kc, ncs, sizeof *kc, cmp_double);
	result = ncs % 2 ? kc[ncs / 2] : 0.5 * (kc[ncs / 2 - 1] + kc[ncs / 2]);
done:
	free(p);
	free(q);
	free(dn);
	free(lag);
	free(kc);
	return result;
}

double plenum_zero_one_test(const double *phi, size_t n, size_t ncs)
{
	if (n < 20)
		return 0.0;
	plenum_zero_one_table_ t = {0};
	double k = 0.0;
	if (plenum_zero_one_table_build_(&t, n, ncs) == 0)
		k = plenum_zero_one_test_with_(phi, n, &t);
	plenum_zero_one_table_free_(&t);
	return k;
}

/* ---- free swing ---- */

int plenum_trajectory_free_swing(const plenum_trajectory *t, const plenum_model *m)
{
	for (size_t i = 0; i < t->n; i++) {
		uint32_t cnt;
		const uint32_t *list = plenum_model_cell(m, t->x[i], t->y[i], &cnt);
		for (uint32_t k = 0; k < cnt; k++)
			if (plenum_model_hole_acts(m, list[k], t->x[i], t->y[i]))
				return 0;
	}
	return 1;
}

/* ---- spectra ---- */

/* FFTW's planner is not thread-safe; executing a plan is. */
static pthread_mutex_t fftw_lock = PTHREAD_MUTEX_INITIALIZER;

int plenum_spectrum_compute(plenum_spectrum *out, const double *v, size_t n, double dt)
{
	double *in = NULL;
	fftw_complex *spec = NULL;
	fftw_plan plan = NULL;
	int rc = 0;
	memset(out, 0, sizeof *out);
	if (n < 2 || n > ((size_t)1 << 28) || !(dt > 0.0))
		return plenum_error(PLENUM_EINPUT, "a spectrum needs at least 2 samples and a positive step");
	size_t bins = n / 2 + 1;
	in = fftw_malloc(n * sizeof *in);
	spec = fftw_malloc(bins * sizeof *spec);
	out->frequency = malloc(bins * sizeof *out->frequency);
	out->power = malloc(bins * sizeof *out->power);
	if (!in || !spec || !out->frequency || !out->power) {
		rc = plenum_error(PLENUM_ENOMEM, "out of memory");
		goto done;
	}
	double mean = 0.0;
	for (size_t i = 0; i < n; i++)
		mean += v[i];
	mean /= (double)n;
	pthread_mutex_lock(&fftw_lock);
	plan = fftw_plan_dft_r2c_1d((int)n, in, spec, FFTW_ESTIMATE);
	pthread_mutex_unlock(&fftw_lock);
	if (!plan) {
		rc = plenum_error(PLENUM_ENOMEM, "FFTW could not plan a transform of %zu samples", n);
		goto done;
	}
	for (size_t i = 0; i < n; i++)
		in[i] = v[i] - mean;
	fftw_execute(plan);
	for (size_t k = 0; k < bins; k++) {
		out->frequency[k] = (double)k / ((double)n * dt);
		out->power[k] = spec[k][0] * spec[k][0] + spec[k][1] * spec[k][1];
	}
	out->n = bins;
done:
	if (plan) {
		pthread_mutex_lock(&fftw_lock);
		fftw_destroy_plan(plan);
		pthread_mutex_unlock(&fftw_lock);
	}
	fftw_free(in);
	fftw_free(spec);
	if (rc < 0)
		plenum_spectrum_free(out);
	return rc;
}

void plenum_spectrum_free(plenum_spectrum *s)
{
	free(s->frequency);
	free(s->power);
	memset(s, 0, sizeof *s);
}

double plenum_spectrum_dominant_period(const plenum_spectrum *s)
{
	size_t best = 0;
	for (size_t k = 1; k < s->n; k++)
		if (best == 0 || s->power[k] > s->power[best])
			best = k;
	if (best == 0 || !(s->power[best] > 0.0))
		return 0.0;
	double f = s->frequency[best];
	if (best + 1 < s->n) {
		double a = s->power[best - 1], b = s->power[best], c = s->power[best + 1];
		double den = a - 2.0 * b + c;
		if (den < 0.0) {
			double shift = 0.5 * (a - c) / den;
			f += shift * (s->frequency[1] - s->frequency[0]);
		}
	}
	return f > 0.0 ? 1.0 / f : 0.0;
}

/* ---- histograms ---- */

int plenum_histogram_compute(plenum_histogram *out, const double *v, size_t n, size_t bins,
                             double lo, double hi)
{
	memset(out, 0, sizeof *out);
	if (bins == 0 || bins > 10000000)
		return plenum_error(PLENUM_EINPUT, "a histogram needs 1 to 10 million bins");
	if (lo == hi) {
		lo = INFINITY;
		hi = -INFINITY;
		for (size_t i = 0; i < n; i++) {
			lo = fmin(lo, v[i]);
			hi = fmax(hi, v[i]);
		}
		if (n == 0) {
			lo = 0.0;
			hi = 1.0;
		}
		if (hi == lo) {
			lo -= 0.5;
			hi += 0.5;
		}
	}
	if (!isfinite(lo) || !isfinite(hi) || !(hi > lo))
		return plenum_error(PLENUM_EINPUT, "histogram range must be finite and increasing");
	out->counts = calloc(bins, sizeof *out->counts);
	if (!out->counts)
		return plenum_error(PLENUM_ENOMEM, "out of memory");
	out->bins = bins;
	out->lo = lo;
	out->hi = hi;
	out->width = (hi - lo) / (double)bins;
	double sum = 0.0;
	for (size_t i = 0; i < n; i++)
		sum += v[i];
	out->mean = n ? sum / (double)n : 0.0;
	double ss = 0.0;
	for (size_t i = 0; i < n; i++)
		ss += (v[i] - out->mean) * (v[i] - out->mean);
	out->sd = n ? sqrt(ss / (double)n) : 0.0;
	for (size_t i = 0; i < n; i++) {
		if (!(v[i] >= lo && v[i] <= hi))
			continue;
		size_t k = (size_t)((v[i] - lo) / out->width);
		if (k >= bins)
			k = bins - 1;
		out->counts[k]++;
		out->total++;
	}
	return 0;
}

void plenum_histogram_free(plenum_histogram *h)
{
	free(h->counts);
	memset(h, 0, sizeof *h);
}

double plenum_histogram_normal(const plenum_histogram *h, double x)
{
	if (!(h->sd > 0.0))
		return 0.0;
	double z = (x - h->mean) / h->sd;
	return (double)h->total * h->width * exp(-0.5 * z * z) / (h->sd * sqrt(2.0 * M_PI));
}
