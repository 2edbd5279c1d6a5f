/* tests/unit/test_robust.c: the robust J over the prior of what a maker
 * cannot measure before building (docs/objective.md, "Over what is
 * unknown"), and the continuous jets that keep a regular swing regular. */
#include "harness.h"
#include "ranks.h"
#include "plenum.h"

static int load(plenum_design *d, const char *path)
{
	plenum_load_options lo = PLENUM_LOAD_OPTIONS_INIT;
	if (plenum_design_load(d, path, &lo) < 0) {
		printf("#   cannot load %s: %s\n", path, plenum_error_message());
		harness_failed_checks++;
		return 1;
	}
	return 0;
}


/* Over 24 random layouts of the built device, the robust J from two
 * independent seeds of the prior's draws ranks them alike (Spearman at
 * least 0.9); the draws only move where each valve stops, so the same
 * lattice serves both. */
static void test_robust_to_its_draws(void)
{
	enum { N = 24 };
	double a[N], b[N], lo = 1, hi = 0;
	for (int i = 0; i < N; i++) {
		plenum_design d;
		plenum_design_init(&d);
		plenum_rng g;
		plenum_rng_seed_stream(&g, 3000 + (uint64_t)i, 0);
		CHECK_EQ_INT(plenum_random_layout(&d, 20, &g, 0, NULL), 0);
		plenum_eval_options o = PLENUM_EVAL_OPTIONS_INIT;
		o.robust_only = 1;
		o.releases = 64; /* the draws, not the releases, are what is compared */
		plenum_eval_result r;
		CHECK_EQ_INT(plenum_evaluate(&r, &d, &o), 0);
		CHECK_EQ_INT(r.draws, PLENUM_EVAL_DRAWS);
		CHECK(r.robust_p10 <= r.robust_j && r.robust_j <= r.robust_p90);
		a[i] = r.objective;
		o.prior_seed = 2;
		CHECK_EQ_INT(plenum_evaluate(&r, &d, &o), 0);
		b[i] = r.objective;
		lo = fmin(lo, a[i]);
		hi = fmax(hi, a[i]);
		plenum_design_free(&d);
	}
	double rho = spearman(a, b, N);
	printf("#   robust J %.3f-%.3f over %d layouts; Spearman %.3f between prior seeds 1 and 2\n", lo,
	       hi, N, rho);
	CHECK_MSG(rho >= 0.9, "Spearman %.3f", rho);
	CHECK(hi > lo);
}

/* The robust J of a design is the mean of its draws' J, each draw's J a
 * banded J of the lattice: so it lies between the nominal-curve extremes
 * of what the lattice offers, and a design whose every draw reaches the
 * whole lattice (a strong regulated-like supply: 100 cfm) scores every
 * draw alike, with a spread of 0 and an ample share of 1. */
static void test_ample_supply(void)
{
	plenum_design d;
	if (load(&d, "designs/default.xml"))
		return;
	d.air.flow *= 33.3; /* 100 cfm: kappa reach far beyond 4 in every draw */
	plenum_eval_options o = PLENUM_EVAL_OPTIONS_INIT;
	o.releases = 32;
	plenum_eval_result r;
	CHECK_EQ_INT(plenum_evaluate(&r, &d, &o), 0);
	printf("#   100 cfm: robust J %.4f, p10 %.4f, p90 %.4f, ample %.2f, kappa reach %.1f-%.1f\n",
	       r.robust_j, r.robust_p10, r.robust_p90, r.ample, r.draw_kappa_lo, r.draw_kappa_hi);
	CHECK(r.draw_kappa_lo > 4.0);
	CHECK_NEAR(r.robust_p10, r.robust_p90, 0);
	CHECK_NEAR(r.ample, 1.0, 0);
	CHECK_EQ_INT(r.lattice_points, PLENUM_VALVE_TOP + 1);
	/* The nominal score is today's: the design's own curve, --nominal. */
	plenum_eval_result n;
	o.nominal = 1;
	CHECK_EQ_INT(plenum_evaluate(&n, &d, &o), 0);
	CHECK_EQ_INT(n.draws, 0);
	CHECK_NEAR(n.objective, r.nominal_j, 0);
	plenum_design_free(&d);
}

/* One #32 hole under the rest point of a calibrated designs/default.xml
 * at 13 mmH2O: the field is rotationally symmetric, so every release from
 * rest swings on a line through the hole, which is regular motion.  The
 * continuous jets read it so: the mean exponent lies well below the chaos
 * weight's floor of 0.2 /s, and J is near 0.  A few releases of nearly
 * the hill top's energy cross the floor over 30 s: near the separatrix a
 * regular orbit's finite-time exponent goes as ln(A T) / T with a large
 * shear A (docs/objective.md).  That is what tells them from chaos, whose
 * exponent keeps its value as T grows: run four times as long, every one
 * of them falls below the floor, and to at most half its 30 s value.  The
 * jets that flipped at the axis and stopped at the rim read 0.176 /s and
 * a chaotic fraction of 0.07 here. */
static void test_integrable_reads_regular(void)
{
	plenum_design d;
	if (load(&d, "designs/default.xml"))
		return;
	plenum_calibration c = {0};
	c.drill = 32;
	c.pressure = 13 * 9.80665;
	c.deflection = 0.006;
	c.halving = 40;
	CHECK_EQ_INT(plenum_design_calibrate(&d, &c), 0);
	plenum_design_clear_holes(&d);
	CHECK_EQ_INT(plenum_design_add_hole(&d, 1, 0.0, 0.0, 32), 0);
	plenum_eval_options o = PLENUM_EVAL_OPTIONS_INIT;
	o.pressure = 13 * 9.80665;
	plenum_eval_result r, r4;
	static plenum_eval_release rel[PLENUM_EVAL_RELEASES], rel4[PLENUM_EVAL_RELEASES];
	CHECK_EQ_INT(plenum_evaluate_releases(&r, rel, &d, &o), 0);
	o.duration *= 4;
	CHECK_EQ_INT(plenum_evaluate_releases(&r4, rel4, &d, &o), 0);
	double worst = -1, worst4 = -1, worst_ratio = 0;
	unsigned over = 0;
	plenum_model *m = NULL;
	plenum_model_options mo = PLENUM_MODEL_OPTIONS_INIT;
	mo.pressure = o.pressure;
	CHECK_EQ_INT(plenum_model_new(&m, &d, &mo), 0);
	double v0 = plenum_model_potential(m, 0, 0);
	for (unsigned k = 0; k < r.releases; k++) {
		double e = plenum_model_potential(m, rel[k].x0, rel[k].y0) / v0;
		worst = fmax(worst, rel[k].lyapunov);
		worst4 = fmax(worst4, rel4[k].lyapunov);
		if (rel[k].lyapunov > 0.2) {
			over++;
			worst_ratio = fmax(worst_ratio, rel4[k].lyapunov / rel[k].lyapunov);
			printf("#   release %u at (%.1f, %.1f) mm: lyapunov %.3f /s over 30 s, %.3f over 120 s; "
			       "energy %.4f of the hill top's\n",
			       k, rel[k].x0 * 1e3, rel[k].y0 * 1e3, rel[k].lyapunov, rel4[k].lyapunov, e);
		}
	}
	plenum_model_free(m);
	printf("#   one centred hole: J %.2g, chaotic fraction %.4f, mean lyapunov %.4f /s, largest %.4f /s; "
	       "over 120 s: mean %.4f, largest %.4f /s\n",
	       r.objective, r.chaotic_fraction, r.lyapunov, worst, r4.lyapunov, worst4);
	CHECK_MSG(over <= 4, "%u releases above the floor", over);
	CHECK_MSG(worst4 < 0.2, "a release's exponent over 120 s %.4f /s", worst4);
	CHECK_MSG(worst_ratio <= 0.5, "an exponent over 120 s is %.2f of its 30 s value", worst_ratio);
	CHECK_MSG(r.lyapunov < 0.12, "mean exponent %.4f /s", r.lyapunov);
	CHECK_MSG(r.objective < 1e-4, "J %.3g", r.objective);
	plenum_design_free(&d);
}

/* The built device's robust J needs the lattice only up to the first
 * setting at or beyond its strongest draw's reach: the whole lattice, kappa
 * 1/4 to 4, changes neither the robust J nor the ample share, and costs
 * three settings more. */
static void test_lattice_to_the_reach(void)
{
	/* As built, and with 1.5 times its air (kappa 2.25 times as far). */
	const double flow[] = {1.0, 1.5};
	for (int k = 0; k < 2; k++) {
		plenum_design d;
		if (load(&d, "designs/default.xml"))
			return;
		d.air.flow *= flow[k];
		plenum_eval_options o = PLENUM_EVAL_OPTIONS_INIT;
		o.releases = 32;
		plenum_eval_result r, w;
		CHECK_EQ_INT(plenum_evaluate(&r, &d, &o), 0);
		o.whole_lattice = 1;
		CHECK_EQ_INT(plenum_evaluate(&w, &d, &o), 0);
		int top = 0;
		while (plenum_valve_lattice_kappa(top) < r.draw_kappa_hi)
			top++;
		printf("#   %.1f times the flow: strongest draw's kappa %.3f, %u lattice settings (whole "
		       "lattice %u); robust J %.4f and %.4f, ample %.3f and %.3f\n",
		       flow[k], r.draw_kappa_hi, r.lattice_points, w.lattice_points, r.robust_j,
		       w.robust_j, r.ample, w.ample);
		CHECK(r.draw_kappa_hi > 0.5 && r.draw_kappa_hi < 3.5);
		CHECK_EQ_INT(r.lattice_points, (unsigned)top + 1);
		CHECK(r.lattice_points < PLENUM_VALVE_TOP + 1);
		CHECK_EQ_INT(r.lattice_full, 0);
		CHECK_EQ_INT(w.lattice_points, PLENUM_VALVE_TOP + 1);
		CHECK_EQ_INT(w.lattice_full, 1);
		CHECK_NEAR(r.robust_j, w.robust_j, 0);
		CHECK_NEAR(r.ample, w.ample, 0);
		CHECK_NEAR(r.nominal_j, w.nominal_j, 0);
		CHECK_EQ_INT(r.steps < w.steps, 1);
		plenum_design_free(&d);
	}
}

int main(void)
{
	RUN(test_robust_to_its_draws);
	RUN(test_ample_supply);
	RUN(test_lattice_to_the_reach);
	RUN(test_integrable_reads_regular);
	return HARNESS_END();
}
