/* tests/unit/test_sim.c: integration (include/plenum/sim.h): the small-swing
 * period 2 pi sqrt(L/g) within 0.1 % and the paper scheme's sqrt(2) longer
 * within 0.5 %, energy drift over 1000 s below 1e-3 and shrinking with dt,
 * located cone crossings, the driver's stop reasons and observer, a tip at
 * rest or over a hole's centre, many jets at once, sensitivity to the start
 * (1e-7 m apart, parted by 1 cm within 60 s), and the energy budget: the
 * pendulum's own energy changes by the integral of p_jets - p_damping. */
#include "harness.h"
#include "plenum.h"

static int load(plenum_design *d, const char *path)
{
	if (plenum_design_load(d, path, NULL) < 0) {
		CHECK_MSG(0, "%s: %s", path, plenum_error_message());
		return -1;
	}
	return 0;
}

static plenum_model *model_of(const plenum_design *d, plenum_model_kind k)
{
	plenum_model *m = NULL;
	plenum_model_options o = PLENUM_MODEL_OPTIONS_INIT;
	o.kind = k;
	CHECK_EQ_INT(plenum_model_new(&m, d, &o), 0);
	return m;
}

static void test_table(void)
{
	CHECK_EQ_INT(plenum_integrator_count(), 2);
	CHECK(plenum_integrator_find("verlet") == plenum_integrator_at(0));
	CHECK_STR(plenum_integrator_find("paper")->name, "paper");
	CHECK(plenum_integrator_find("rk4") == NULL);
	CHECK(plenum_integrator_at(2) == NULL);
	plenum_design d;
	plenum_design_init(&d);
	plenum_model *m = model_of(&d, PLENUM_MODEL_PHYSICAL);
	plenum_sim *s = NULL;
	CHECK(plenum_sim_new(&s, m, "rk4", 0) == PLENUM_EINPUT);
	CHECK_CONTAINS(plenum_error_message(), "verlet, paper");
	CHECK(plenum_sim_new(&s, m, NULL, -1) == PLENUM_EINPUT);
	CHECK_EQ_INT(plenum_sim_new(&s, m, NULL, 0), 0);
	CHECK_NEAR(plenum_sim_dt(s), 1e-3, 0);
	CHECK_STR(plenum_stop_to_string(PLENUM_STOP_OBSERVER), "observer");
	plenum_sim_free(s);
	plenum_model_free(m);
	plenum_design_free(&d);
}

/* The period from the times x falls through zero, interpolated. */
static double period_of(const plenum_trajectory *t)
{
	double first = -1, last = -1;
	int count = 0;
	for (size_t i = 1; i < t->n; i++)
		if (t->x[i - 1] > 0 && t->x[i] <= 0) {
			double f = t->x[i - 1] / (t->x[i - 1] - t->x[i]);
			double tc = t->t[i - 1] + f * (t->t[i] - t->t[i - 1]);
			if (first < 0)
				first = tc;
			last = tc;
			count++;
		}
	return count > 1 ? (last - first) / (count - 1) : 0.0;
}

static void test_period(void)
{
	plenum_design d;
	plenum_design_init(&d);
	/* The point mass's period; the rigid pendulum of a 6 g rod and a 3 g
	 * tip swings faster, 2 pi sqrt(5 / 6 L / g) (k = 6 g g / L, m_eff =
	 * 5 g); the paper's program keeps the point mass. */
	double T0 = 2 * M_PI * sqrt(0.445 / 9.8), Tr = 2 * M_PI * sqrt(5.0 / 6.0 * 0.445 / 9.8);
	for (int k = 0; k < 2; k++) {
		plenum_model *m = model_of(&d, k ? PLENUM_MODEL_PAPER : PLENUM_MODEL_PHYSICAL);
		plenum_run_options o = PLENUM_RUN_OPTIONS_INIT;
		o.x0 = 0.002;
		o.y0 = 0.001;
		o.duration = 100 * T0 * (k ? 1.5 : 1.0);
		o.sample = k ? 0.05 : 5e-4;
		plenum_trajectory t = PLENUM_TRAJECTORY_INIT;
		plenum_stop why;
		CHECK_EQ_INT(plenum_run(&t, NULL, m, &o, &why), 0);
		CHECK_EQ_INT(why, PLENUM_STOP_DONE);
		double T = period_of(&t);
		if (k == 0)
			CHECK_MSG(fabs(T / Tr - 1) < 1e-3, "physical period %.6f s, expected %.6f s", T, Tr);
		else
			CHECK_MSG(fabs(T / (sqrt(2) * T0) - 1) < 5e-3, "paper period %.6f s, expected %.6f s",
			          T, sqrt(2) * T0);
		plenum_trajectory_free(&t);
		plenum_model_free(m);
	}
	plenum_design_free(&d);
}

typedef struct {
	double e0, worst;
	int seen;
} drift;

static int watch(const plenum_state *s, double e, void *payload)
{
	drift *d = payload;
	(void)s;
	if (!d->seen) {
		d->e0 = e;
		d->seen = 1;
	}
	double r = fabs(e - d->e0) / fabs(d->e0);
	d->worst = r > d->worst ? r : d->worst;
	return 0;
}

static double energy_drift(const plenum_model *m, const char *integ, double dt, double x,
                           double y, double duration)
{
	plenum_run_options o = PLENUM_RUN_OPTIONS_INIT;
	drift dr = {0, 0, 0};
	o.integrator = integ;
	o.dt = dt;
	o.x0 = x;
	o.y0 = y;
	o.duration = duration;
	o.sample = 0.01;
	o.observer = watch;
	o.payload = &dr;
	plenum_stop why;
	CHECK_EQ_INT(plenum_run(NULL, NULL, m, &o, &why), 0);
	CHECK_EQ_INT(why, PLENUM_STOP_DONE);
	return dr.worst;
}

/* Physical model, no damping, designs/default-regulated.xml, 1000 s at the default
 * dt: the relative energy drift stays below 1e-3, and halving dt reduces
 * it.  From the first three release points of evaluate's default set. */
static void test_energy(void)
{
	plenum_design d;
	if (load(&d, "designs/default-regulated.xml"))
		return;
	plenum_model *m = model_of(&d, PLENUM_MODEL_PHYSICAL);
	double dt = plenum_model_kind_dt(PLENUM_MODEL_PHYSICAL);
	for (unsigned k = 0; k < 3; k++) {
		double x, y;
		plenum_eval_release_point(&d.region, PLENUM_EVAL_SEED, 0, k, &x, &y);
		double a = energy_drift(m, "verlet", dt, x, y, 1000);
		double b = energy_drift(m, "verlet", dt / 2, x, y, 1000);
		CHECK_MSG(a < 1e-3, "release %u: drift %.3g at dt %g s", k, a, dt);
		CHECK_MSG(b < a, "release %u: drift %.3g at dt/2, %.3g at dt", k, b, a);
	}
	plenum_model_free(m);
	plenum_design_free(&d);
}

/* The push is continuous with a continuous slope, so plain velocity
 * Verlet keeps its second order through the fades: halving the step
 * divides the energy error by about four (three at least). */
static void test_second_order(void)
{
	plenum_design d;
	if (load(&d, "designs/default-regulated.xml"))
		return;
	plenum_model *m = model_of(&d, PLENUM_MODEL_PHYSICAL);
	double a = energy_drift(m, "verlet", 2e-3, 0.02, -0.03, 200);
	double b = energy_drift(m, "verlet", 1e-3, 0.02, -0.03, 200);
	double c = energy_drift(m, "verlet", 5e-4, 0.02, -0.03, 200);
	printf("#   energy drift over 200 s: %.3g at 2 ms, %.3g at 1 ms, %.3g at 0.5 ms\n", a, b, c);
	CHECK_MSG(b * 3 < a && c * 3 < b, "drift %.3g, %.3g, %.3g", a, b, c);
	plenum_model_free(m);
	plenum_design_free(&d);
}

static void test_events(void)
{
	plenum_design d;
	if (load(&d, "designs/default-regulated.xml"))
		return;
	plenum_model *m = model_of(&d, PLENUM_MODEL_PHYSICAL);
	plenum_run_options o = PLENUM_RUN_OPTIONS_INIT;
	o.x0 = 0.02;
	o.y0 = -0.03;
	o.duration = 20;
	plenum_events ev = PLENUM_EVENTS_INIT;
	plenum_trajectory t = PLENUM_TRAJECTORY_INIT;
	plenum_stop why;
	CHECK_EQ_INT(plenum_run(&t, &ev, m, &o, &why), 0);
	CHECK(ev.n > 50);
	size_t enters = 0;
	double rc = plenum_model_cone_radius(m), worst = 0, last = 0;
	for (size_t i = 0; i < ev.n; i++) {
		plenum_model_hole h = plenum_model_get_hole(m, ev.items[i].hole);
		CHECK_EQ_INT(h.id, ev.items[i].hole_id);
		/* The jet's support: the computed profile's last offset,
		 * 1.3 r_cone (docs/cfd.md). */
		double sup = 1.3 * rc;
		double off = fabs(hypot(ev.items[i].x - h.x, ev.items[i].y - h.y) - sup);
		worst = off > worst ? off : worst;
		CHECK(ev.items[i].t >= last);
		last = ev.items[i].t;
		enters += ev.items[i].kind == PLENUM_EVENT_ENTER;
	}
	/* Each event is seen at the end of the step that crosses the support's
	 * edge: within one step's travel of it (the tip moves well under
	 * 1 mm in 1 ms). */
	printf("#   %zu events, the farthest %.3g mm from the support's edge\n", ev.n, worst * 1e3);
	CHECK_MSG(worst < 1e-3, "an event %.3g m off the support's edge", worst);
	CHECK(enters * 2 >= ev.n - 20 && enters * 2 <= ev.n + 20);
	/* The same run without events follows the same path. */
	plenum_trajectory t2 = PLENUM_TRAJECTORY_INIT;
	CHECK_EQ_INT(plenum_run(&t2, NULL, m, &o, &why), 0);
	CHECK_EQ_INT(t.n, t2.n);
	CHECK(t.n == t2.n && !memcmp(t.x, t2.x, t.n * sizeof *t.x));
	plenum_trajectory_free(&t);
	plenum_trajectory_free(&t2);
	plenum_events_free(&ev);
	plenum_model_free(m);
	plenum_design_free(&d);
}

typedef struct {
	int calls, stop_at;
} counter;

static int count_stop(const plenum_state *s, double e, void *payload)
{
	counter *c = payload;
	(void)s;
	(void)e;
	return ++c->calls == c->stop_at;
}

static void test_driver(void)
{
	plenum_design d;
	plenum_design_init(&d);
	plenum_model *m = model_of(&d, PLENUM_MODEL_PHYSICAL);
	plenum_sim *s = NULL;
	CHECK_EQ_INT(plenum_sim_new(&s, m, "verlet", 1e-3), 0);
	plenum_sim_set_state(s, 0.01, 0, 0, 0);
	counter c = {0, 0};
	plenum_stop why;
	/* 1 s in samples of 0.1 s: the start and ten samples. */
	CHECK_EQ_INT(plenum_sim_run(s, 1.0, 0.1, count_stop, &c, &why), 0);
	CHECK_EQ_INT(why, PLENUM_STOP_DONE);
	CHECK_EQ_INT(c.calls, 11);
	CHECK_NEAR(plenum_sim_state(s)->t, 1.0, 1e-12);
	/* The observer stops it at its fourth call: t = 0.3 s into this run. */
	c.calls = 0;
	c.stop_at = 4;
	plenum_sim_set_state(s, 0.01, 0, 0, 0);
	CHECK_EQ_INT(plenum_sim_run(s, 10.0, 0.1, count_stop, &c, &why), 0);
	CHECK_EQ_INT(why, PLENUM_STOP_OBSERVER);
	CHECK_NEAR(plenum_sim_state(s)->t, 0.3, 1e-12);
	/* A broken state is reported, not integrated forever. */
	plenum_sim_set_state(s, NAN, 0, 0, 0);
	CHECK_EQ_INT(plenum_sim_run(s, 1.0, 0.1, NULL, NULL, &why), 0);
	CHECK_EQ_INT(why, PLENUM_STOP_DIVERGED);
	CHECK(plenum_sim_run(s, -1.0, 0.1, NULL, NULL, &why) == PLENUM_EINPUT);
	CHECK(plenum_sim_run(s, INFINITY, 0.1, NULL, NULL, &why) == PLENUM_EINPUT);
	/* At rest at the origin with no holes, the tip stays exactly there. */
	plenum_sim_set_state(s, 0, 0, 0, 0);
	CHECK_EQ_INT(plenum_sim_run(s, 5.0, 1.0, NULL, NULL, &why), 0);
	CHECK(plenum_sim_state(s)->x == 0 && plenum_sim_state(s)->y == 0);
	plenum_sim_free(s);
	plenum_run_options o = PLENUM_RUN_OPTIONS_INIT;
	o.x0 = NAN;
	CHECK(plenum_run(NULL, NULL, m, &o, &why) == PLENUM_EINPUT);
	plenum_model_free(m);
	plenum_design_free(&d);
}

/* A tip at rest exactly over a hole's centre, and a dozen jets acting at
 * once: finite, and the energy kept, in both models. */
static void test_centre_and_crowd(void)
{
	plenum_design d;
	plenum_design_init(&d);
	for (int i = 0; i < 12; i++)
		plenum_design_add_hole(&d, i + 1, 0.004 * cos(i * 0.5), 0.004 * sin(i * 0.5), 25 + i);
	for (int k = 0; k < 2; k++) {
		plenum_model *m = model_of(&d, k ? PLENUM_MODEL_PAPER : PLENUM_MODEL_PHYSICAL);
		plenum_model_hole h = plenum_model_get_hole(m, 3);
		double ax, ay;
		plenum_model_accel(m, 0.0, 0.0, 0, 0, &ax, &ay);
		CHECK(isfinite(ax) && isfinite(ay));
		plenum_run_options o = PLENUM_RUN_OPTIONS_INIT;
		o.x0 = h.x;
		o.y0 = h.y;
		o.duration = 50;
		plenum_trajectory t = PLENUM_TRAJECTORY_INIT;
		plenum_stop why;
		CHECK_EQ_INT(plenum_run(&t, NULL, m, &o, &why), 0);
		CHECK_EQ_INT(why, PLENUM_STOP_DONE);
		int finite = 1;
		for (size_t i = 0; i < t.n; i++)
			finite &= isfinite(t.x[i]) && isfinite(t.y[i]) && isfinite(t.energy[i]);
		CHECK(finite);
		if (k == 0)
			CHECK_NEAR(t.energy[t.n - 1] / t.energy[0], 1.0, 1e-2);
		plenum_trajectory_free(&t);
		plenum_model_free(m);
	}
	plenum_design_free(&d);
}

static void test_damping(void)
{
	plenum_design d;
	if (load(&d, "designs/default-regulated.xml"))
		return;
	plenum_model *m = NULL;
	plenum_model_options mo = PLENUM_MODEL_OPTIONS_INIT;
	mo.damping_q = 10;
	CHECK_EQ_INT(plenum_model_new(&m, &d, &mo), 0);
	plenum_run_options o = PLENUM_RUN_OPTIONS_INIT;
	o.x0 = 0.04;
	o.y0 = 0.03;
	o.duration = 60;
	o.sample = 1.0;
	plenum_trajectory t = PLENUM_TRAJECTORY_INIT;
	plenum_stop why;
	CHECK_EQ_INT(plenum_run(&t, NULL, m, &o, &why), 0);
	int falling = 1;
	for (size_t i = 1; i < t.n; i++)
		falling &= t.energy[i] <= t.energy[i - 1] * (1 + 1e-4);
	CHECK(falling);
	/* The tip comes to rest in a valley between the jets' hills. */
	CHECK(t.energy[t.n - 1] < 0.5 * t.energy[0]);
	double vmax = 0;
	for (size_t i = 0; i < t.n; i++)
		vmax = fmax(vmax, hypot(t.vx[i], t.vy[i]));
	CHECK(hypot(t.vx[t.n - 1], t.vy[t.n - 1]) < 0.01 * vmax);
	plenum_trajectory_free(&t);
	plenum_model_free(m);
	plenum_design_free(&d);
}

/* designs/default-regulated.xml: starts 1e-7 m apart part by more than 1 cm within
 * 60 s (the paper's fig. 10). */
static void test_sensitivity(void)
{
	plenum_design d;
	if (load(&d, "designs/default-regulated.xml"))
		return;
	plenum_model *m = model_of(&d, PLENUM_MODEL_PHYSICAL);
	/* Starts inside the 4 in patch; the paper's fig. 10 start (-0.08, 0.09) m
	 * lies outside it, and there the weaker derived jets part the runs
	 * only at 64 s. */
	const double starts[][2] = {{0.02, -0.03}, {-0.03, 0.04}, {0.01, 0.04}};
	for (int k = 0; k < 3; k++) {
		plenum_run_options o = PLENUM_RUN_OPTIONS_INIT;
		o.x0 = starts[k][0];
		o.y0 = starts[k][1];
		o.duration = 60;
		o.sample = 0.05;
		plenum_trajectory a = PLENUM_TRAJECTORY_INIT, b = PLENUM_TRAJECTORY_INIT;
		plenum_stop why;
		CHECK_EQ_INT(plenum_run(&a, NULL, m, &o, &why), 0);
		o.x0 += 1e-7;
		CHECK_EQ_INT(plenum_run(&b, NULL, m, &o, &why), 0);
		double t = plenum_trajectory_divergence(&a, &b, 0.01);
		CHECK_MSG(t > 0 && t <= 60, "start %d: parted at %g s", k, t);
		CHECK(plenum_trajectory_divergence(&a, &a, 0.01) < 0);
		plenum_trajectory_free(&a);
		plenum_trajectory_free(&b);
	}
	plenum_model_free(m);
	plenum_design_free(&d);
}

/* A calibrated design round-trips its bench measurements: one #32 hole
 * under the rest point at the manometer's 13 mmH2O, the pendulum released
 * 0.1 mm from rest with the calibrated damping, settles at the measured
 * deflection; with no holes, the amplitude halves in the measured number of
 * swings. */
static void test_calibration_round_trip(void)
{
	const double defl[] = {0.006, 0.012};
	for (int k = 0; k < 2; k++) {
		plenum_design d;
		plenum_design_init(&d);
		plenum_design_add_hole(&d, 1, 0.0, 0.0, 32);
		plenum_calibration c = {0};
		c.drill = 32;
		c.pressure = 13 * 9.80665;
		c.deflection = defl[k];
		c.halving = 8;
		CHECK_EQ_INT(plenum_design_calibrate(&d, &c), 0);
		plenum_model *m = NULL;
		plenum_model_options mo = PLENUM_MODEL_OPTIONS_INIT;
		mo.pressure = c.pressure;
		mo.damping_q = plenum_design_quality(&d);
		CHECK_EQ_INT(plenum_model_new(&m, &d, &mo), 0);
		plenum_run_options o = PLENUM_RUN_OPTIONS_INIT;
		o.x0 = 1e-4;
		o.y0 = 0.0;
		o.duration = 300;
		o.sample = 0.1;
		plenum_trajectory t = PLENUM_TRAJECTORY_INIT;
		plenum_stop why;
		CHECK_EQ_INT(plenum_run(&t, NULL, m, &o, &why), 0);
		double r = hypot(t.x[t.n - 1], t.y[t.n - 1]);
		printf("#   deflection %.2f mm measured, settled at %.3f mm\n", defl[k] * 1e3, r * 1e3);
		CHECK_MSG(fabs(r - defl[k]) <= 0.3e-3, "settled at %.3f mm, measured %.3f mm", r * 1e3,
		          defl[k] * 1e3);
		plenum_trajectory_free(&t);
		plenum_model_free(m);
		plenum_design_free(&d);
	}
	const double halving[] = {10, 40};
	for (int k = 0; k < 2; k++) {
		plenum_design d;
		plenum_design_init(&d);
		plenum_calibration c = {0};
		c.drill = 32;
		c.pressure = 100;
		c.deflection = 0.005;
		c.halving = halving[k];
		CHECK_EQ_INT(plenum_design_calibrate(&d, &c), 0);
		plenum_model *m = NULL;
		plenum_model_options mo = PLENUM_MODEL_OPTIONS_INIT;
		mo.damping_q = plenum_design_quality(&d);
		CHECK_EQ_INT(plenum_model_new(&m, &d, &mo), 0);
		plenum_run_options o = PLENUM_RUN_OPTIONS_INIT;
		o.x0 = 0.02;
		o.duration = 3 * halving[k] * plenum_model_period(m);
		o.sample = 1e-3;
		plenum_trajectory t = PLENUM_TRAJECTORY_INIT;
		plenum_stop why;
		CHECK_EQ_INT(plenum_run(&t, NULL, m, &o, &why), 0);
		/* Count the swings (maxima of x) until a maximum falls to half the
		 * first, interpolating the halving between the two maxima about it. */
		double first = 0, prev_amp = 0, prev_t = 0, t_half = -1, t_first = -1;
		for (size_t i = 1; i + 1 < t.n && t_half < 0; i++) {
			if (!(t.x[i] > t.x[i - 1] && t.x[i] >= t.x[i + 1] && t.x[i] > 0))
				continue;
			double ti = t.t[i], a = t.x[i];
			if (t_first < 0) {
				t_first = ti;
				first = a;
			} else if (a <= first / 2) {
				t_half = prev_t + (ti - prev_t) * log(prev_amp / (first / 2)) / log(prev_amp / a);
			}
			prev_amp = a;
			prev_t = ti;
		}
		double td = plenum_model_period(m) / sqrt(1 - 1 / (4 * mo.damping_q * mo.damping_q));
		double swings = (t_half - t_first) / td;
		printf("#   halving in %g swings measured, %.3f simulated\n", halving[k], swings);
		CHECK_MSG(t_half > 0 && fabs(swings / halving[k] - 1) <= 0.05, "%.3f swings, measured %g",
		          swings, halving[k]);
		plenum_trajectory_free(&t);
		plenum_model_free(m);
		plenum_design_free(&d);
	}
}

/* The energy budget of one run: the trapezoid rule's integrals of the
 * sampled p_jets and p_damping, and the change of the pendulum's own
 * energy (kinetic plus gravity's) and of the energy column (which also
 * counts the jets' potential) from the first sample to the last. */
typedef struct {
	double jets, damping; /* J, the integrals of p_jets and p_damping */
	double own, energy;   /* J, the changes of the pendulum's energy and of energy */
} budget;

static int budget_of(budget *b, const char *path, plenum_model_kind kind, double q, double x0,
                     double y0, double duration)
{
	plenum_design d;
	memset(b, 0, sizeof *b);
	if (load(&d, path))
		return -1;
	plenum_model *m = NULL;
	plenum_model_options mo = PLENUM_MODEL_OPTIONS_INIT;
	mo.kind = kind;
	mo.damping_q = q;
	CHECK_EQ_INT(plenum_model_new(&m, &d, &mo), 0);
	plenum_run_options o = PLENUM_RUN_OPTIONS_INIT;
	o.x0 = x0;
	o.y0 = y0;
	o.duration = duration;
	o.sample = plenum_model_kind_dt(kind); /* every step */
	plenum_trajectory t = PLENUM_TRAJECTORY_INIT;
	plenum_stop why;
	int rc = m ? plenum_run(&t, NULL, m, &o, &why) : -1;
	CHECK_EQ_INT(rc, 0);
	if (rc == 0 && t.n > 1) {
		for (size_t i = 1; i < t.n; i++) {
			double h = t.t[i] - t.t[i - 1];
			b->jets += 0.5 * h * (t.p_jets[i - 1] + t.p_jets[i]);
			b->damping += 0.5 * h * (t.p_damping[i - 1] + t.p_damping[i]);
		}
		size_t n = t.n - 1;
		b->own = plenum_model_pendulum_energy(m, t.x[n], t.y[n], t.vx[n], t.vy[n]) -
		         plenum_model_pendulum_energy(m, t.x[0], t.y[0], t.vx[0], t.vy[0]);
		b->energy = t.energy[n] - t.energy[0];
	}
	plenum_trajectory_free(&t);
	plenum_model_free(m);
	plenum_design_free(&d);
	return rc;
}

/* Over a run, the pendulum's own energy changes by the time integral of
 * p_jets - p_damping: to 1e-3 of the damping's integral, sampled every 1 ms
 * step.  The trapezoid rule is what limits it: the physical model's jet
 * power jumps where the tip crosses a cone's rim, and each crossing costs up
 * to half a step times the jump (measured 2.5e-4; sampled every 10 ms it
 * is 1e-2), while the driven model's smooth push leaves 6e-6.  The
 * physical model's jets are conservative, so its energy column, which
 * counts their potential, changes by the damping's integral alone. */
static void test_energy_budget(void)
{
	struct {
		const char *path;
		plenum_model_kind kind;
		double q, x0, y0, duration;
	} runs[] = {
		{"designs/default.xml", PLENUM_MODEL_PHYSICAL, 30, 0.02, -0.03, 60},
		{"designs/default.xml", PLENUM_MODEL_DRIVEN, 30, 0.02, -0.03, 60},
		/* From rest beside the rest point, at the driven model's own Q. */
		{"designs/default.xml", PLENUM_MODEL_DRIVEN, PLENUM_DRIVEN_Q, 5e-4, 3e-4, 120},
	};
	for (size_t k = 0; k < sizeof runs / sizeof runs[0]; k++) {
		budget b;
		if (budget_of(&b, runs[k].path, runs[k].kind, runs[k].q, runs[k].x0, runs[k].y0,
		              runs[k].duration) < 0)
			continue;
		double miss = b.own - (b.jets - b.damping);
		printf("#   %s Q %g: own energy %+.6e J, jets %+.6e J, damping %.6e J, miss %.2e\n",
		       plenum_model_kind_to_string(runs[k].kind), runs[k].q, b.own, b.jets, b.damping,
		       miss);
		CHECK_MSG(b.damping > 0.0 && fabs(miss) <= 1e-3 * b.damping,
		          "run %zu: own energy %.9e J, jets less damping %.9e J", k, b.own,
		          b.jets - b.damping);
		/* The jets did work: the budget is not the damping's alone. */
		CHECK_MSG(fabs(b.jets) > 100.0 * fabs(miss), "run %zu: jets %.3e J", k, b.jets);
		if (runs[k].kind == PLENUM_MODEL_PHYSICAL)
			CHECK_MSG(fabs(b.energy + b.damping) <= 1e-4 * b.damping,
			          "energy changed by %.9e J, the damping took %.9e J", b.energy, b.damping);
	}
}

/* With the air off p_jets is 0 at every sample (not -0), and p_damping is
 * m_eff (omega / Q) v^2; without damping it is 0. */
static void test_power_columns(void)
{
	plenum_design d;
	if (load(&d, "designs/default.xml"))
		return;
	for (int damped = 0; damped < 2; damped++) {
		plenum_model *m = NULL;
		plenum_model_options mo = PLENUM_MODEL_OPTIONS_INIT;
		mo.pressure = damped ? 0.0 : -1.0;
		mo.damping_q = damped ? 30.0 : 0.0;
		CHECK_EQ_INT(plenum_model_new(&m, &d, &mo), 0);
		if (!m)
			break;
		plenum_run_options o = PLENUM_RUN_OPTIONS_INIT;
		o.x0 = 0.02;
		o.y0 = -0.03;
		o.duration = 10;
		plenum_trajectory t = PLENUM_TRAJECTORY_INIT;
		plenum_stop why;
		CHECK_EQ_INT(plenum_run(&t, NULL, m, &o, &why), 0);
		int zero = 1, moving = 0;
		for (size_t i = 0; i < t.n; i++) {
			double *p = damped ? t.p_jets : t.p_damping;
			zero &= p[i] == 0.0 && !signbit(p[i]);
			moving |= !damped && t.p_jets[i] != 0.0;
		}
		CHECK_MSG(zero, "%s is not 0 throughout", damped ? "p_jets with the air off"
		                                                 : "p_damping without damping");
		if (!damped)
			CHECK(moving); /* the air on: the jets push */
		if (damped && t.n > 250) {
			size_t i = 250; /* 2.5 s in, mid-swing */
			double v2 = t.vx[i] * t.vx[i] + t.vy[i] * t.vy[i];
			double meff = plenum_pendulum_effective_mass(&d.pendulum);
			double w = sqrt(plenum_pendulum_stiffness(&d.pendulum, d.air.gravity) / meff);
			double want = meff * (w / 30.0) * v2;
			CHECK(v2 > 1e-4);
			CHECK_NEAR(t.p_damping[i], want, 1e-14 * want);
		}
		plenum_trajectory_free(&t);
		plenum_model_free(m);
	}
	plenum_design_free(&d);
}

/* The driven model's jets drag the moving cone (docs/driven.md).  Without
 * any other damping, released from (40, -30) mm over the regulated design,
 * they alone bring the pendulum to rest within 12.5 minutes; over the
 * first 3 minutes their drag is that of a quality factor under 200, more
 * than the cone's air drag at Q 400. */
static void test_jets_drag_to_rest(void)
{
	plenum_design d;
	if (load(&d, "designs/default-regulated.xml"))
		return;
	plenum_model *m = NULL;
	plenum_model_options mo = PLENUM_MODEL_OPTIONS_INIT;
	mo.kind = PLENUM_MODEL_DRIVEN;
	mo.damping_q = 0.0;
	CHECK_EQ_INT(plenum_model_new(&m, &d, &mo), 0);
	if (!m) {
		plenum_design_free(&d);
		return;
	}
	CHECK(plenum_model_damping_rate(m) == 0.0);
	plenum_run_options o = PLENUM_RUN_OPTIONS_INIT;
	o.x0 = 0.040;
	o.y0 = -0.030;
	o.duration = 750;
	plenum_trajectory t = PLENUM_TRAJECTORY_INIT;
	plenum_stop why;
	CHECK_EQ_INT(plenum_run(&t, NULL, m, &o, &why), 0);
	double kin = 0.0, loss = 0.0, early = 0.0, late = 0.0;
	size_t ne = 0, nl = 0;
	for (size_t i = 0; i < t.n; i++) {
		double v2 = t.vx[i] * t.vx[i] + t.vy[i] * t.vy[i];
		if (t.t[i] <= 180.0) {
			kin += plenum_model_mass(m) * v2;
			loss += t.p_damping[i];
		}
		if (t.t[i] >= 60.0 && t.t[i] < 180.0) {
			early += v2;
			ne++;
		} else if (t.t[i] >= 630.0) {
			late += v2;
			nl++;
		}
	}
	double q = plenum_model_omega(m) * kin / loss;
	early = sqrt(early / (double)(ne ? ne : 1));
	late = sqrt(late / (double)(nl ? nl : 1));
	printf("#   the jets' drag alone: Q %.0f over the first 3 minutes; rms speed %.3g m/s in minutes "
	       "1-3, %.3g m/s in the last 2\n", q, early, late);
	CHECK_MSG(loss > 0.0 && q < 200.0, "Q of the jets' drag %.1f", q);
	CHECK_MSG(late < 1e-4 * early, "rms speed %.3g m/s late against %.3g m/s early", late, early);
	plenum_trajectory_free(&t);
	plenum_model_free(m);
	plenum_design_free(&d);
}

int main(void)
{
	RUN(test_table);
	RUN(test_period);
	RUN(test_energy);
	RUN(test_second_order);
	RUN(test_events);
	RUN(test_driver);
	RUN(test_centre_and_crowd);
	RUN(test_damping);
	RUN(test_sensitivity);
	RUN(test_calibration_round_trip);
	RUN(test_energy_budget);
	RUN(test_power_columns);
	RUN(test_jets_drag_to_rest);
	return HARNESS_END();
}
