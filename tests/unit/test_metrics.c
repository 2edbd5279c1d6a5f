/* tests/unit/test_metrics.c: the measures (include/plenum/metrics.h):
 * coverage grids and entropy on known visits, Benettin's exponent near 0
 * for the bare pendulum and positive over designs/default-regulated.xml, the 0-1
 * test on the logistic map and on a sine, free swing, the FFTW spectrum's
 * dominant period of a synthetic sine, and a histogram's normal fit
 * recovering the parameters of normal samples. */
#include "harness.h"
#include "plenum.h"

static void test_coverage(void)
{
	plenum_coverage c = PLENUM_COVERAGE_INIT;
	CHECK_EQ_INT(plenum_coverage_reset(&c, 0.05, 0.001), 0);
	/* Cells whose centre is in the disc: about pi R^2 / cell^2. */
	CHECK_NEAR((double)c.reachable, M_PI * 2500, 40);
	CHECK_NEAR(plenum_coverage_fraction(&c), 0, 0);
	CHECK_NEAR(plenum_coverage_entropy(&c), 0, 0);
	plenum_coverage_add(&c, 0.0001, 0.0001);
	plenum_coverage_add(&c, 0.0002, 0.0002); /* the same cell */
	plenum_coverage_add(&c, 0.2, 0.0);       /* off the grid: ignored */
	plenum_coverage_add(&c, 0.0499, 0.0499); /* in a corner cell outside the disc */
	plenum_coverage_add(&c, NAN, 0.0);
	CHECK_EQ_INT(c.visited, 1);
	CHECK_EQ_INT(c.samples, 2);
	CHECK_NEAR(plenum_coverage_entropy(&c), 0, 0);
	/* Every reachable cell once: coverage 1, entropy 1. */
	CHECK_EQ_INT(plenum_coverage_reset(&c, 0.01, 0.001), 0);
	for (int iy = 0; iy < c.side; iy++)
		for (int ix = 0; ix < c.side; ix++)
			plenum_coverage_add(&c, -0.01 + (ix + 0.5) * 0.001, -0.01 + (iy + 0.5) * 0.001);
	CHECK_NEAR(plenum_coverage_fraction(&c), 1.0, 0);
	CHECK_NEAR(plenum_coverage_entropy(&c), 1.0, 1e-12);
	/* Half the cells equally: entropy ln(n/2) / ln(n). */
	size_t n = c.reachable;
	CHECK_EQ_INT(plenum_coverage_reset(&c, 0.01, 0.001), 0);
	for (int iy = 0; iy < c.side; iy++)
		for (int ix = 0; ix < c.side / 2; ix++)
			plenum_coverage_add(&c, -0.01 + (ix + 0.5) * 0.001, -0.01 + (iy + 0.5) * 0.001);
	CHECK_NEAR(plenum_coverage_fraction(&c), 0.5, 1e-12);
	CHECK_NEAR(plenum_coverage_entropy(&c), log(n / 2.0) / log((double)n), 1e-12);
	CHECK(plenum_coverage_reset(&c, 1.0, 1e-6) == PLENUM_EINPUT);
	CHECK(plenum_coverage_reset(&c, 0.01, 0) == PLENUM_EINPUT);
	plenum_coverage_free(&c);
}

static double lyapunov_of(const plenum_design *d, double x, double y, double T)
{
	plenum_model *m = NULL;
	CHECK_EQ_INT(plenum_model_new(&m, d, NULL), 0);
	if (!m)
		return NAN;
	const plenum_integrator *in = plenum_integrator_find("verlet");
	plenum_state a, b;
	memset(&a, 0, sizeof a);
	a.x = x;
	a.y = y;
	in->start(&a, m);
	plenum_lyapunov l;
	plenum_lyapunov_start(&l, 1e-8, m, in, &a, &b);
	CHECK_NEAR(plenum_lyapunov_distance(&l, &a, &b), 1e-8, 1e-15);
	for (int k = 1; k <= (int)(T * 1000); k++) {
		in->step(&a, m, 1e-3, NULL, NULL);
		in->step(&b, m, 1e-3, NULL, NULL);
		if (k % 250 == 0)
			plenum_lyapunov_renormalise(&l, m, in, &a, &b, 0.25);
	}
	CHECK_NEAR(plenum_lyapunov_distance(&l, &a, &b), 1e-8, 1e-15);
	plenum_model_free(m);
	return plenum_lyapunov_exponent(&l);
}

static void test_lyapunov(void)
{
	plenum_design d;
	plenum_design_init(&d);
	/* The bare pendulum is regular: separations grow at most linearly. */
	double bare = lyapunov_of(&d, 0.03, 0.01, 60);
	CHECK_MSG(fabs(bare) < 0.05, "bare pendulum lambda %g 1/s", bare);
	plenum_design_free(&d);
	if (plenum_design_load(&d, "designs/default-regulated.xml", NULL) == 0) {
		double lam = lyapunov_of(&d, 0.02, -0.03, 60);
		CHECK_MSG(lam > 0.5, "default.xml lambda %g 1/s", lam);
	} else {
		CHECK_MSG(0, "%s", plenum_error_message());
	}
	plenum_design_free(&d);
}

/* A damped pendulum that settles: the Lyapunov exponent over 120 s after a
 * 300 s settling, at Q 30 over designs/default-regulated.xml from (20, -30)
 * mm.  In the driven model the jets fade smoothly and the tip comes to rest
 * (below 0.1 /s, its speed below 1 um/s); in the physical model it settles
 * on a cone's rim, where the push jumps, and chatters across it. */
static double settled_lyapunov(plenum_model_kind k, double *speed)
{
	plenum_design d;
	if (plenum_design_load(&d, "designs/default-regulated.xml", NULL) < 0) {
		CHECK_MSG(0, "%s", plenum_error_message());
		return NAN;
	}
	plenum_model *m = NULL;
	plenum_model_options o = PLENUM_MODEL_OPTIONS_INIT;
	o.kind = k;
	o.damping_q = 30;
	CHECK_EQ_INT(plenum_model_new(&m, &d, &o), 0);
	plenum_design_free(&d);
	if (!m)
		return NAN;
	const plenum_integrator *in = plenum_integrator_find(plenum_model_kind_integrator(k));
	plenum_state a, b;
	memset(&a, 0, sizeof a);
	a.x = 0.02;
	a.y = -0.03;
	in->start(&a, m);
	for (int i = 0; i < 300000; i++)
		in->step(&a, m, 1e-3, NULL, NULL);
	plenum_lyapunov l;
	plenum_lyapunov_start(&l, 1e-8, m, in, &a, &b);
	for (int i = 1; i <= 120000; i++) {
		in->step(&a, m, 1e-3, NULL, NULL);
		in->step(&b, m, 1e-3, NULL, NULL);
		if (i % 250 == 0)
			plenum_lyapunov_renormalise(&l, m, in, &a, &b, 0.25);
	}
	*speed = hypot(a.vx, a.vy);
	plenum_model_free(m);
	return plenum_lyapunov_exponent(&l);
}

static void test_at_rest_means_at_rest(void)
{
	double vd, vp;
	double ld = settled_lyapunov(PLENUM_MODEL_DRIVEN, &vd);
	double lp = settled_lyapunov(PLENUM_MODEL_PHYSICAL, &vp);
	printf("#   settled at Q 30: driven lambda %.4f /s at %.2g m/s, physical %.4f /s at %.2g m/s\n",
	       ld, vd, lp, vp);
	CHECK_MSG(ld < 0.1, "driven: lambda %g /s at rest", ld);
	CHECK_MSG(vd < 1e-6, "driven: still moving at %g m/s", vd);
}

static void test_zero_one(void)
{
	enum { N = 2000 };
	double *v = malloc(N * sizeof *v);
	double x = 0.3;
	for (int i = 0; i < N; i++) {
		x = 3.97 * x * (1 - x);
		v[i] = x;
	}
	double k = plenum_zero_one_test(v, N, 0);
	CHECK_MSG(k > 0.8, "logistic map K = %g", k);
	for (int i = 0; i < N; i++)
		v[i] = sin(0.7 * i) + 0.5 * sin(0.31 * i);
	k = plenum_zero_one_test(v, N, 0);
	CHECK_MSG(fabs(k) < 0.2, "quasi-periodic K = %g", k);
	CHECK_NEAR(plenum_zero_one_test(v, 10, 0), 0, 0);
	for (int i = 0; i < N; i++)
		v[i] = 1.0;
	CHECK_NEAR(plenum_zero_one_test(v, N, 0), 0, 0);
	free(v);
}

/* At the evaluation's horizon: 30 s sampled every 0.5 s, 60 values.  The
 * free pendulum's sinusoid and a quasi-periodic swing give K near 0, a
 * chaotic release over designs/default-regulated.xml K near 1. */
static void test_zero_one_at_horizon(void)
{
	enum { N = 60 };
	double v[N], w = 2 * M_PI / 1.222239;
	for (int ph = 0; ph < 8; ph++) {
		for (int i = 0; i < N; i++)
			v[i] = cos(w * 0.5 * i + ph);
		double k = plenum_zero_one_test(v, N, 0);
		CHECK_MSG(k < 0.2, "sinusoid, phase %d: K = %g", ph, k);
		for (int i = 0; i < N; i++)
			v[i] = cos(w * 0.5 * i + ph) + 0.5 * cos(1.618 * w * 0.5 * i + 2 * ph);
		k = plenum_zero_one_test(v, N, 0);
		CHECK_MSG(k < 0.2, "quasi-periodic, phase %d: K = %g", ph, k);
	}
	plenum_design d;
	if (plenum_design_load(&d, "designs/default-regulated.xml", NULL) < 0) {
		CHECK_MSG(0, "%s", plenum_error_message());
		return;
	}
	plenum_model *m = NULL;
	CHECK_EQ_INT(plenum_model_new(&m, &d, NULL), 0);
	const double starts[][2] = {{0.02, -0.03}, {-0.03, 0.04}, {0.01, 0.04}};
	for (int s = 0; s < 3; s++) {
		plenum_run_options o = PLENUM_RUN_OPTIONS_INIT;
		o.x0 = starts[s][0];
		o.y0 = starts[s][1];
		o.duration = (N - 1) * 0.5;
		o.sample = 0.5;
		plenum_trajectory t = PLENUM_TRAJECTORY_INIT;
		plenum_stop why;
		CHECK_EQ_INT(plenum_run(&t, NULL, m, &o, &why), 0);
		CHECK_EQ_INT(t.n, N);
		double k = plenum_zero_one_test(t.x, t.n, 0);
		printf("#   chaotic release %d: K = %.3f over %zu samples\n", s, k, t.n);
		CHECK_MSG(k > 0.8, "chaotic release %d: K = %g", s, k);
		plenum_trajectory_free(&t);
	}
	plenum_model_free(m);
	plenum_design_free(&d);
}

static void test_spectrum(void)
{
	enum { N = 20000 };
	double *v = malloc(N * sizeof *v), dt = 0.05, period = 1.3386;
	for (int i = 0; i < N; i++)
		v[i] = 0.03 + 0.01 * sin(2 * M_PI * i * dt / period) + 0.002 * sin(2 * M_PI * i * dt / 7.1);
	plenum_spectrum s = PLENUM_SPECTRUM_INIT;
	CHECK_EQ_INT(plenum_spectrum_compute(&s, v, N, dt), 0);
	CHECK_EQ_INT(s.n, N / 2 + 1);
	CHECK_NEAR(s.frequency[1], 1.0 / (N * dt), 1e-15);
	/* The mean is removed: nothing at zero frequency. */
	CHECK(s.power[0] < 1e-12 * s.power[(int)(N * dt / period + 0.5)]);
	double p = plenum_spectrum_dominant_period(&s);
	CHECK_MSG(fabs(p / period - 1) < 0.01, "dominant period %g s, expected %g s", p, period);
	plenum_spectrum_free(&s);
	CHECK(plenum_spectrum_compute(&s, v, 1, dt) == PLENUM_EINPUT);
	free(v);
}

static void test_histogram(void)
{
	enum { N = 100000 };
	double *v = malloc(N * sizeof *v);
	plenum_rng r;
	plenum_rng_seed(&r, 5);
	for (int i = 0; i < N; i++)
		v[i] = 0.02 + 0.005 * plenum_rng_normal(&r);
	plenum_histogram h = PLENUM_HISTOGRAM_INIT;
	CHECK_EQ_INT(plenum_histogram_compute(&h, v, N, 50, 0, 0), 0);
	CHECK_NEAR(h.mean, 0.02, 1e-4);
	CHECK_NEAR(h.sd, 0.005, 1e-4);
	CHECK_EQ_INT(h.total, N);
	/* The fit's expected count at the peak bin matches the count. */
	size_t peak = 0;
	for (size_t i = 0; i < h.bins; i++)
		if (h.counts[i] > h.counts[peak])
			peak = i;
	double centre = h.lo + (peak + 0.5) * h.width;
	CHECK_NEAR(plenum_histogram_normal(&h, centre) / (double)h.counts[peak], 1.0, 0.05);
	plenum_histogram_free(&h);
	/* A fixed range drops what falls outside. */
	CHECK_EQ_INT(plenum_histogram_compute(&h, v, N, 10, 0.02, 0.03), 0);
	CHECK(h.total > N * 0.45 && h.total < N * 0.55);
	plenum_histogram_free(&h);
	CHECK(plenum_histogram_compute(&h, v, N, 0, 0, 0) == PLENUM_EINPUT);
	free(v);
}

static void test_free_swing(void)
{
	plenum_design d;
	plenum_design_init(&d);
	plenum_design_add_hole(&d, 1, 0.04, 0.04, 30);
	plenum_model *m = NULL;
	CHECK_EQ_INT(plenum_model_new(&m, &d, NULL), 0);
	plenum_run_options o = PLENUM_RUN_OPTIONS_INIT;
	plenum_trajectory t = PLENUM_TRAJECTORY_INIT;
	plenum_stop why;
	/* Swinging along x through the origin: never near (40, 40) mm. */
	o.x0 = 0.03;
	o.duration = 10;
	CHECK_EQ_INT(plenum_run(&t, NULL, m, &o, &why), 0);
	CHECK(plenum_trajectory_free_swing(&t, m));
	/* Along the diagonal it passes over the hole. */
	o.x0 = o.y0 = 0.045;
	CHECK_EQ_INT(plenum_run(&t, NULL, m, &o, &why), 0);
	CHECK(!plenum_trajectory_free_swing(&t, m));
	plenum_trajectory_free(&t);
	plenum_model_free(m);
	plenum_design_free(&d);
}

int main(void)
{
	RUN(test_coverage);
	RUN(test_lyapunov);
	RUN(test_at_rest_means_at_rest);
	RUN(test_zero_one);
	RUN(test_zero_one_at_horizon);
	RUN(test_spectrum);
	RUN(test_histogram);
	RUN(test_free_swing);
	return HARNESS_END();
}
