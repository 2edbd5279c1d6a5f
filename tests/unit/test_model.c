/* tests/unit/test_model.c: the physics (include/plenum/model.h): the
 * paper's jet force, its direction in both models, the zero force at a
 * hole's centre, the conservative potential, the canonical hole order, the
 * candidate grid against the all-holes loop, and the air supply: a fixed
 * pressure or a fixed flow through the orifice equation, where every added
 * or enlarged hole weakens every jet. */
#include "harness.h"
#include "sim/model_internal.h"
#include "plenum.h"

#define IN 0.0254

/* A regulated 1500 Pa and a point mass: the paper's Appendix V. */
static void device(plenum_design *d)
{
	plenum_design_init(d);
	d->air.supply = PLENUM_SUPPLY_PRESSURE;
	d->pendulum.rod_mass = 0.0;
	plenum_design_add_hole(d, 1, 0.0, 0.0, 30);
	plenum_design_add_hole(d, 2, 0.5 * IN, 0.0, 40);
	plenum_design_add_hole(d, 3, 0.0, -0.6 * IN, 25);
	plenum_design_add_hole(d, 4, -1.0 * IN, 0.7 * IN, 33);
}

static const plenum_model_hole *find(const plenum_model *m, int id, plenum_model_hole *h)
{
	for (size_t i = 0; i < plenum_model_nholes(m); i++) {
		*h = plenum_model_get_hole(m, i);
		if (h->id == id)
			return h;
	}
	return NULL;
}

/* The CFD study's profile, read here from data/jet-force.tsv (the #32,
 * 5 mm rows used_for fit at 130 and 1500 Pa, their values interpolated in
 * log dP to pressure p and held outside) and interpolated by the test's
 * own monotone cubic: Fritsch-Butland slopes, the three-point end at the
 * axis, flat at the last offset, the axis's and the last offset's values
 * 0 (src/sim/profile.c says why).  Returns F / (A dP) at s = rho / r_cone;
 * *ok is 0 when the table is not as expected.  Check rows (used_for
 * check) are returned in cs and cv, their count in *nc. */
enum { NK = 13 };
static double ref_s[NK], ref_g[NK];
static int ref_load(double p, double *cs, double *cv, int *nc)
{
	double g2[2][NK], w = log(p / 130) / log(1500 / 130.0);
	int n2[2] = {0, 0};
	w = w < 0 ? 0 : w > 1 ? 1 : w;
	FILE *f = fopen("data/jet-force.tsv", "r");
	if (!f)
		return 0;
	char line[512];
	int n, c = 0;
	while (fgets(line, sizeof line, f)) {
		int drill;
		double pr, gap, rm, s, fx;
		char use[16];
		if (line[0] == '#' || sscanf(line, "%d\t%lf\t%lf\t%lf\t%lf\t%lf\t%*f\t%*f\t%*f\t%*d\t%*f\t%15s",
		                             &drill, &pr, &gap, &rm, &s, &fx, use) != 7)
			continue;
		if (drill != 32 || (pr != 130 && pr != 1500) || fabs(gap - 0.005) > 1e-9)
			continue;
		int q = pr == 1500;
		if (!strcmp(use, "fit") && n2[q] < NK) {
			ref_s[n2[q]] = s;
			g2[q][n2[q]++] = fx;
		} else if (!strcmp(use, "check") && pr == p && cs && c < 8 && fabs(s - 0.39) > 1e-9) {
			cs[c] = s;
			cv[c++] = fx;
		}
	}
	fclose(f);
	if (nc)
		*nc = c;
	if (n2[0] != NK || n2[1] != NK)
		return 0;
	for (n = 0; n < NK; n++)
		ref_g[n] = (1 - w) * g2[0][n] + w * g2[1][n];
	ref_g[0] = 0.0;
	ref_g[NK - 1] = 0.0;
	return 1;
}

static double ref_profile(double s)
{
	double h[NK - 1], del[NK - 1], d[NK];
	for (int k = 0; k < NK - 1; k++) {
		h[k] = ref_s[k + 1] - ref_s[k];
		del[k] = (ref_g[k + 1] - ref_g[k]) / h[k];
	}
	for (int k = 1; k < NK - 1; k++)
		d[k] = del[k - 1] * del[k] <= 0 ? 0.0
		                                 : 3 * (h[k - 1] + h[k]) /
		                                       ((2 * h[k] + h[k - 1]) / del[k - 1] +
		                                        (h[k] + 2 * h[k - 1]) / del[k]);
	d[0] = ((2 * h[0] + h[1]) * del[0] - h[0] * del[1]) / (h[0] + h[1]);
	if (d[0] * del[0] <= 0)
		d[0] = 0;
	d[NK - 1] = 0;
	s = fabs(s);
	if (!(s < ref_s[NK - 1]))
		return 0.0;
	int k = 0;
	while (s >= ref_s[k + 1])
		k++;
	double x = (s - ref_s[k]) / h[k];
	double h00 = (1 + 2 * x) * (1 - x) * (1 - x), h10 = x * (1 - x) * (1 - x);
	double h01 = x * x * (3 - 2 * x), h11 = x * x * (x - 1);
	return h00 * ref_g[k] + h10 * h[k] * d[k] + h01 * ref_g[k + 1] + h11 * h[k] * d[k + 1];
}

static void test_kind_names(void)
{
	plenum_model_kind k;
	CHECK_EQ_INT(plenum_model_kind_from_string(&k, "paper"), 0);
	CHECK_EQ_INT(k, PLENUM_MODEL_PAPER);
	CHECK_EQ_INT(plenum_model_kind_from_string(&k, "physical"), 0);
	CHECK_EQ_INT(k, PLENUM_MODEL_PHYSICAL);
	CHECK_STR(plenum_model_kind_to_string(PLENUM_MODEL_PAPER), "paper");
	CHECK(plenum_model_kind_from_string(&k, "magnetic") == PLENUM_EINPUT);
	CHECK_CONTAINS(plenum_error_message(), "physical, paper or driven");
	CHECK_STR(plenum_model_kind_integrator(PLENUM_MODEL_PAPER), "paper");
	CHECK_NEAR(plenum_model_kind_dt(PLENUM_MODEL_PAPER), 0.05, 0);
}

/* F = C A (P_plenum - P_ambient) phi with the CFD study's C, 0.536 at its
 * #32 Cd of 0.7196, and each drill's Cd relative to #32's (docs/cfd.md);
 * the paper's model keeps its get_air_force, 2 A dP sin(a).  A #30 drill
 * (0.1285 in) lies between #32 (0.116 in, Cd 0.7196) and #25 (0.1495 in,
 * Cd 0.7295). */
static void test_jet_force(void)
{
	plenum_design d;
	plenum_model *m = NULL, *mp = NULL;
	device(&d);
	CHECK_EQ_INT(plenum_model_new(&m, &d, NULL), 0);
	plenum_model_options po = PLENUM_MODEL_OPTIONS_INIT;
	po.kind = PLENUM_MODEL_PAPER;
	CHECK_EQ_INT(plenum_model_new(&mp, &d, &po), 0);
	plenum_model_hole h, hp;
	CHECK(find(m, 1, &h) != NULL);
	CHECK(find(mp, 1, &hp) != NULL);
	double dia = 0.1285 * IN, area = M_PI * dia * dia / 4;
	CHECK_NEAR(h.diameter, dia, 1e-15);
	CHECK_NEAR(plenum_jet_coefficient(&d), 0.536, 1e-12);
	double ratio = (0.7196 + (0.7295 - 0.7196) * (0.1285 - 0.116) / (0.1495 - 0.116)) / 0.7196;
	CHECK_NEAR(plenum_jet_discharge_ratio(dia), ratio, 1e-12);
	CHECK_NEAR(h.force, 0.536 * ratio * area * 1500, 1e-12);
	/* A measured Cd scales the derived C as the momentum flux does. */
	d.air.discharge = 0.65;
	CHECK_NEAR(plenum_jet_coefficient(&d), 0.536 * 0.65 / 0.7196, 1e-12);
	d.air.discharge = PLENUM_JET_CD_CFD;
	CHECK_NEAR(hp.force, 2 * area * 1500 * 0.5, 1e-12);
	/* A point mass: the simple pendulum. */
	CHECK_NEAR(plenum_model_omega(m), sqrt(9.8 / 0.445), 1e-12);
	CHECK_NEAR(plenum_model_period(m), 2 * M_PI * sqrt(0.445 / 9.8), 1e-12);
	CHECK_NEAR(plenum_model_plenum_pressure(m), 102500, 0);
	plenum_model_free(m);
	plenum_model_free(mp);
	plenum_design_free(&d);
}

/* The rigid pendulum: a 6 g rod and a 3 g tip on 0.445 m give
 * k = (3 + 3) g * 9.8 / 0.445 = 0.13213 N/m, m_eff = 2 + 3 = 5 g and a
 * period of 2 pi sqrt(5 / 6 * 0.445 / 9.8) = 1.222239 s (the point mass:
 * 1.33890 s); the paper's model keeps the point mass. */
static void test_rigid_pendulum(void)
{
	plenum_design d;
	plenum_model *m = NULL, *mp = NULL;
	device(&d);
	d.pendulum.rod_mass = 0.006;
	CHECK_NEAR(plenum_pendulum_stiffness(&d.pendulum, 9.8), 0.006 * 9.8 / 0.445, 1e-15);
	CHECK_NEAR(plenum_pendulum_effective_mass(&d.pendulum), 0.005, 1e-15);
	CHECK_EQ_INT(plenum_model_new(&m, &d, NULL), 0);
	CHECK_NEAR(plenum_model_period(m), 1.222239, 1e-6);
	CHECK_NEAR(plenum_model_mass(m), 0.005, 1e-15);
	CHECK_NEAR(plenum_model_stiffness(m), 0.006 * 9.8 / 0.445, 1e-15);
	plenum_model_options po = PLENUM_MODEL_OPTIONS_INIT;
	po.kind = PLENUM_MODEL_PAPER;
	CHECK_EQ_INT(plenum_model_new(&mp, &d, &po), 0);
	CHECK_NEAR(plenum_model_period(mp), 2 * M_PI * sqrt(0.445 / 9.8), 1e-12);
	/* The valve's setting replaces the design's pressure. */
	plenum_model_free(m);
	plenum_model_options vo = PLENUM_MODEL_OPTIONS_INIT;
	vo.pressure = 60.0;
	CHECK_EQ_INT(plenum_model_new(&m, &d, &vo), 0);
	CHECK_NEAR(plenum_model_plenum_pressure(m), 101060, 1e-9);
	/* kappa of the mean hole at 60 Pa, by hand. */
	double area = 0;
	for (size_t i = 0; i < d.nholes; i++)
		area += M_PI * pow(plenum_hole_diameter(&d.holes[i]), 2) / 4;
	area /= (double)d.nholes;
	CHECK_NEAR(plenum_design_kappa(&d, 60.0),
	           plenum_jet_coefficient(&d) * area * 60.0 / (0.006 * 9.8 / 0.445 * 0.019), 1e-12);
	plenum_model_free(m);
	plenum_model_free(mp);
	plenum_design_free(&d);
}

/* The calibration's jet coefficient is k d / (A dP phi(d)) and its Q
 * solves the halving count exactly; deflections the model cannot make
 * are refused. */
static void test_calibration(void)
{
	plenum_design d;
	device(&d);
	d.pendulum.rod_mass = 0.006;
	plenum_calibration c = {0};
	c.drill = 32;
	c.pressure = 13 * 9.80665;
	c.deflection = 0.006;
	c.halving = 40;
	CHECK_EQ_INT(plenum_design_calibrate(&d, &c), 0);
	CHECK(d.calibration.present);
	double dia = plenum_drill_diameter(32), area = M_PI * dia * dia / 4;
	double k = 0.006 * 9.8 / 0.445;
	/* 13 mmH2O lies below 130 Pa: the 130 Pa profile. */
	CHECK(ref_load(130, NULL, NULL, NULL));
	double phi6 = ref_profile(0.006 / 0.019) / 0.536;
	CHECK_NEAR(plenum_jet_coefficient(&d), k * 0.006 / (area * 13 * 9.80665 * phi6), 1e-6);
	printf("#   6 mm at 13 mmH2O: share %.4f of the jet, C %.4f\n", phi6, plenum_jet_coefficient(&d));
	double q = plenum_design_quality(&d);
	CHECK_NEAR(q, sqrt(pow(M_PI * 40 / M_LN2, 2) + 0.25), 1e-9);
	/* with Q, the damped period T_d = 2 pi / (w sqrt(1 - 1 / (4 Q^2))) and
	 * the amplitude's e-folding time 2 Q / w give exactly 40 swings to half */
	double w = 1.0, td = 2 * M_PI / (w * sqrt(1 - 1 / (4 * q * q)));
	CHECK_NEAR(2 * q / w * M_LN2 / td, 40, 1e-9);
	/* Toward the rim the spring balances the share phi(d) of the jet that
	 * reaches the cone: k d = C A P phi(d), 16 mm at 40 mmH2O (392 Pa,
	 * between the study's pressures: its points interpolated in log dP). */
	plenum_calibration fade = c;
	fade.deflection = 0.016;
	fade.pressure = 40 * 9.80665;
	CHECK(ref_load(fade.pressure, NULL, NULL, NULL));
	double phi = ref_profile(0.016 / 0.019) / 0.536;
	plenum_design e;
	CHECK_EQ_INT(plenum_design_copy(&e, &d), 0);
	CHECK_EQ_INT(plenum_design_calibrate(&e, &fade), 0);
	CHECK_NEAR(plenum_jet_coefficient(&e), k * 0.016 / (area * fade.pressure * phi), 1e-6);
	printf("#   16 mm at 40 mmH2O: share %.4f of the jet, C %.4f\n", phi, plenum_jet_coefficient(&e));
	plenum_design_free(&e);
	plenum_calibration bad = c;
	bad.deflection = 1.3 * 0.019 + 1e-5; /* past the jet's reach, the profile's last offset */
	CHECK(plenum_design_calibrate(&d, &bad) == PLENUM_EINPUT);
	CHECK_CONTAINS(plenum_error_message(), "reaches the cone only within");
	bad.deflection = 0.012;
	bad.pressure = 13000.0; /* 13 kPa, meant 13 mmH2O: C 0.008 */
	CHECK(plenum_design_calibrate(&d, &bad) == PLENUM_EINPUT);
	CHECK_CONTAINS(plenum_error_message(), "outside the 0.05-5");
	bad.pressure = 1.0; /* 1 Pa: C 110 */
	CHECK(plenum_design_calibrate(&d, &bad) == PLENUM_EINPUT);
	CHECK_CONTAINS(plenum_error_message(), "outside the 0.05-5");
	bad = c;
	bad.halving = 0.2;
	CHECK(plenum_design_calibrate(&d, &bad) == PLENUM_EINPUT);
	bad = c;
	bad.drill = 99;
	CHECK(plenum_design_calibrate(&d, &bad) == PLENUM_EINPUT);
	/* refused calibrations leave the good one in place */
	CHECK_NEAR(d.calibration.deflection, 0.006, 0);
	plenum_design_free(&d);
}

/* The physical jet pushes the cone away from the hole, the paper's pulls
 * it toward; at the centre the jet gives no force; outside the cone
 * radius (the paper's) or the profile's last offset (the physical
 * model's) only the restoring force acts.  Between, the physical push is
 * the CFD study's profile, here the test's own interpolation of
 * data/jet-force.tsv (1500 Pa). */
static void test_directions(void)
{
	plenum_design d;
	device(&d);
	plenum_design_clear_holes(&d);
	plenum_design_add_hole(&d, 1, 0.01, 0.0, 30);
	double w2 = 9.8 / 0.445, dia = 0.1285 * IN, area = M_PI * dia * dia / 4;
	CHECK(ref_load(1500, NULL, NULL, NULL));
	for (int k = 0; k < 2; k++) {
		/* The paper's whole force; the physical model's per unit of the
		 * profile's F / (A dP). */
		double F = k ? 2 * 0.5 * area * 1500 : plenum_jet_discharge_ratio(dia) * area * 1500;
		plenum_model_options o = PLENUM_MODEL_OPTIONS_INIT;
		o.kind = k ? PLENUM_MODEL_PAPER : PLENUM_MODEL_PHYSICAL;
		plenum_model *m = NULL;
		CHECK_EQ_INT(plenum_model_new(&m, &d, &o), 0);
		double ax, ay, sign = k ? -1.0 : 1.0;
		double g5 = k ? 1.0 : ref_profile(0.005 / 0.019), g10 = k ? 1.0 : ref_profile(0.010 / 0.019);
		/* 5 mm to the right of the hole: pushed right (physical). */
		plenum_model_accel(m, 0.015, 0.0, 0, 0, &ax, &ay);
		CHECK_NEAR(ax, sign * F * g5 / 0.009 - w2 * 0.015, 1e-7 * F / 0.009);
		CHECK_NEAR(ay, 0.0, 1e-15);
		/* Exactly over the centre: no jet force, no NaN. */
		plenum_model_accel(m, 0.01, 0.0, 0, 0, &ax, &ay);
		CHECK_NEAR(ax, -w2 * 0.01, 1e-15);
		CHECK(ay == 0.0);
		/* At the origin the hole 10 mm to the right pushes left
		 * (physical) or pulls right (paper). */
		plenum_model_accel(m, 0.0, 0.0, 0, 0, &ax, &ay);
		CHECK_NEAR(ax, -sign * F * g10 / 0.009, 1e-7 * F / 0.009);
		if (k) {
			/* 20 mm away (outside the 19 mm cone): the paper's jet stops. */
			plenum_model_accel(m, 0.01, 0.02, 0, 0, &ax, &ay);
			CHECK_NEAR(ax, -w2 * 0.01, 1e-15);
			CHECK_NEAR(ay, -w2 * 0.02, 1e-15);
		} else {
			/* Every 0.1 mm out to past the last offset, within 1e-5 of the
			 * jet's whole push (the model carries phi / rho by cells of
			 * 0.19 mm, src/sim/profile.c); 1 mm from the axis is in the
			 * first interval, 20 mm past the rim. */
			double worst = 0;
			for (int i = 1; i <= 260; i++) {
				double r = 1e-4 * i;
				plenum_model_accel(m, 0.01, r, 0, 0, &ax, &ay);
				worst = fmax(worst, fabs(ay + w2 * r - F * ref_profile(r / 0.019) / 0.009) / (F / 0.009));
				CHECK_NEAR(ax, -w2 * 0.01, 1e-15);
			}
			CHECK(worst < 1e-5);
			/* Past the support, 1.3 r_cone: only the restoring force. */
			double y = 1.3 * 0.019 + 1e-6;
			plenum_model_accel(m, 0.01, y, 0, 0, &ax, &ay);
			CHECK_NEAR(ay, -w2 * y, 1e-15);
			printf("#   #30 jet at 1500 Pa: 1, 10 and 20 mm from it %.3f, %.3f and %.3f of A dP; "
			       "the model against the test's interpolation within %.2g of the plateau\n",
			       ref_profile(1.0 / 19), g10, ref_profile(20.0 / 19), worst);
		}
		plenum_model_free(m);
	}
	plenum_design_free(&d);
}

/* The model's push at the study's check offsets, which the interpolation
 * does not use (data/jet-force.tsv, used_for check, at 0.33, 0.72 and
 * 1.10 r_cone; 0.39 is the mesh study's): within 0.06 A dP at both
 * pressures, the scatter of the computed points between neighbouring
 * offsets, each meshed apart (docs/cfd.md). */
static void test_profile_checks(void)
{
	plenum_design d;
	device(&d);
	plenum_design_clear_holes(&d);
	plenum_design_add_hole(&d, 1, 0.0, 0.0, 32);
	double ps[2] = {130, 1500};
	for (int k = 0; k < 2; k++) {
		double cs[8], cv[8];
		int nc = 0;
		CHECK(ref_load(ps[k], cs, cv, &nc));
		CHECK_EQ_INT(nc, 3);
		double worst = 0;
		for (int i = 0; i < nc; i++) {
			double g = plenum_jet_profile(ps[k], cs[i]) * PLENUM_JET_C_CFD;
			printf("#   %4.0f Pa, %.2f r_cone: computed %.4f, the model %.4f A dP (%+.4f)\n", ps[k],
			       cs[i], cv[i], g, g - cv[i]);
			worst = fmax(worst, fabs(g - cv[i]));
		}
		CHECK(worst < 0.06);
		/* At the fit points the model is the table. */
		for (int i = 1; i < NK - 1; i++)
			CHECK_NEAR(plenum_jet_profile(ps[k], ref_s[i]) * PLENUM_JET_C_CFD, ref_g[i], 1e-9);
		CHECK(plenum_jet_profile(ps[k], 0.0) == 0.0);
		CHECK(plenum_jet_profile(ps[k], 1.3) == 0.0);
	}
	/* PLENUM_JET_C_CFD is C as calibrate measures it on the built device:
	 * the 0.1322 N/m pendulum over a #32 hole at 130 Pa settles where
	 * k d = F(d), and there F / (A dP) is 0.536. */
	CHECK(ref_load(130, NULL, NULL, NULL));
	double area = M_PI * pow(plenum_drill_diameter(32), 2) / 4, k = 0.006 * 9.8 / 0.445 * 1.0;
	double lo = 1e-4, hi = 0.010;
	for (int i = 0; i < 100; i++) {
		double mid = 0.5 * (lo + hi);
		if (k * mid < ref_profile(mid / 0.019) * area * 130)
			lo = mid;
		else
			hi = mid;
	}
	printf("#   the built pendulum (%.4f N/m) settles %.2f mm off a #32 hole at 130 Pa: C %.4f\n", k,
	       lo * 1e3, ref_profile(lo / 0.019));
	CHECK_NEAR(ref_profile(lo / 0.019), PLENUM_JET_C_CFD, 5e-4);
	plenum_design_free(&d);
}

/* The field is conservative: a = -grad V / m, checked by central
 * differences away from the kinks; V is continuous across the cone
 * boundary; the energy adds the kinetic part. */
static void test_potential(void)
{
	plenum_design d;
	plenum_model *m = NULL;
	device(&d);
	CHECK_EQ_INT(plenum_model_new(&m, &d, NULL), 0);
	plenum_rng r;
	plenum_rng_seed(&r, 7);
	double rc = plenum_model_cone_radius(m), mass = plenum_model_mass(m);
	int checked = 0;
	for (int i = 0; i < 2000 && checked < 300; i++) {
		double x = (plenum_rng_uniform(&r) - 0.5) * 0.1, y = (plenum_rng_uniform(&r) - 0.5) * 0.1;
		double h = 1e-7, near_kink = 0;
		for (size_t j = 0; j < plenum_model_nholes(m); j++) {
			plenum_model_hole ho = plenum_model_get_hole(m, j);
			double rho = hypot(x - ho.x, y - ho.y);
			if (fabs(rho - rc) < 1e-5 || rho < 1e-5)
				near_kink = 1;
		}
		if (near_kink)
			continue;
		double ax, ay;
		plenum_model_accel(m, x, y, 0, 0, &ax, &ay);
		double gx = (plenum_model_potential(m, x + h, y) - plenum_model_potential(m, x - h, y)) / (2 * h);
		double gy = (plenum_model_potential(m, x, y + h) - plenum_model_potential(m, x, y - h)) / (2 * h);
		CHECK_NEAR(ax, -gx / mass, 1e-5);
		CHECK_NEAR(ay, -gy / mass, 1e-5);
		checked++;
	}
	CHECK(checked >= 300);
	plenum_model_hole h1;
	find(m, 1, &h1);
	/* Continuous across the boundary of hole 1's cone: no jump beyond
	 * what 2e-12 m of slope gives. */
	double up_in = plenum_model_potential(m, h1.x - 1e-10, h1.y + rc - 1e-12);
	double up_out = plenum_model_potential(m, h1.x - 1e-10, h1.y + rc + 1e-12);
	CHECK_NEAR(up_in, up_out, 1e-12);
	double e = plenum_model_energy(m, 0.01, 0.02, 0.3, -0.4);
	CHECK_NEAR(e, plenum_model_potential(m, 0.01, 0.02) + 0.5 * mass * 0.25, 1e-15);
	/* The reachable disc holds every point of lower potential. */
	double R = plenum_model_reach(m, e);
	CHECK_NEAR(0.5 * plenum_model_stiffness(m) * R * R, e, 1e-15);
	plenum_model_free(m);
	plenum_design_free(&d);
}

/* The model keeps holes in a canonical order, whatever the design's. */
static void test_canonical_order(void)
{
	plenum_design a, b;
	device(&a);
	plenum_design_init(&b);
	b.air = a.air;
	b.pendulum = a.pendulum;
	for (size_t i = a.nholes; i-- > 0;)
		plenum_design_add_hole(&b, a.holes[i].id, a.holes[i].x, a.holes[i].y, a.holes[i].drill);
	plenum_model *ma = NULL, *mb = NULL;
	CHECK_EQ_INT(plenum_model_new(&ma, &a, NULL), 0);
	CHECK_EQ_INT(plenum_model_new(&mb, &b, NULL), 0);
	CHECK_EQ_INT(plenum_model_nholes(ma), 4);
	for (size_t i = 0; i < 4; i++) {
		plenum_model_hole p = plenum_model_get_hole(ma, i), q = plenum_model_get_hole(mb, i);
		CHECK_EQ_INT(p.id, q.id);
		CHECK(p.x == q.x && p.y == q.y && p.force == q.force);
		if (i)
			CHECK(plenum_model_get_hole(ma, i - 1).x <= p.x);
	}
	plenum_model_free(ma);
	plenum_model_free(mb);
	plenum_design_free(&a);
	plenum_design_free(&b);
}

/* The per-cell candidate lists give bit-identical accelerations and
 * signatures to the plain loop over all holes, everywhere, including on
 * cell edges, over centres and on cone boundaries. */
static void test_grid_matches_all(void)
{
	plenum_design d;
	plenum_design_init(&d);
	plenum_rng r;
	plenum_rng_seed(&r, 11);
	CHECK_EQ_INT(plenum_random_layout(&d, 20, &r, 0, NULL), 0);
	plenum_model *m = NULL;
	CHECK_EQ_INT(plenum_model_new(&m, &d, NULL), 0);
	long mismatches = 0, acting = 0;
	for (int i = 0; i < 200000; i++) {
		double x, y;
		if (i % 4 == 3) {
			/* On a cone boundary or a centre. */
			plenum_model_hole h = plenum_model_get_hole(m, (size_t)i % m->n);
			double a = plenum_rng_uniform(&r) * 2 * M_PI;
			double rho = i % 8 == 3 ? 0.0 : m->rc;
			x = h.x + rho * cos(a);
			y = h.y + rho * sin(a);
		} else if (i % 4 == 2) {
			/* On a grid line. */
			x = m->gx0 + (double)(plenum_rng_below(&r, (uint64_t)m->gnx)) / m->ginv;
			y = (plenum_rng_uniform(&r) - 0.5) * 0.16;
		} else {
			x = (plenum_rng_uniform(&r) - 0.5) * 0.2;
			y = (plenum_rng_uniform(&r) - 0.5) * 0.2;
		}
		double ax1, ay1, ax2, ay2, m1, m2;
		uint64_t s1, s2;
		plenum_model_accel_all(m, x, y, &ax1, &ay1, &s1, &m1);
		plenum_model_accel_grid(m, x, y, &ax2, &ay2, &s2, &m2);
		if (memcmp(&ax1, &ax2, sizeof ax1) || memcmp(&ay1, &ay2, sizeof ay1) || s1 != s2 ||
		    memcmp(&m1, &m2, sizeof m1))
			mismatches++;
		acting += s1 != 0;
	}
	CHECK_EQ_INT(mismatches, 0);
	CHECK(acting > 50000);
	plenum_model_free(m);
	plenum_design_free(&d);
}

/* Q = Cd A sqrt(2 dP / rho): the flow-fed plenum pressure. */
static void test_flow_supply(void)
{
	plenum_design d;
	device(&d);
	CHECK_NEAR(plenum_design_plenum_pressure(&d), 102500, 0);
	d.air.supply = PLENUM_SUPPLY_FLOW;
	double cfm = 0.028316846592 / 60;
	CHECK_NEAR(d.air.flow, 3 * cfm, 1e-15);
	double area = 0;
	for (size_t i = 0; i < d.nholes; i++) {
		double dia = plenum_hole_diameter(&d.holes[i]);
		area += M_PI * dia * dia / 4 * plenum_jet_discharge_ratio(dia);
	}
	double v = d.air.flow / (d.air.discharge * area);
	double p = plenum_design_plenum_pressure(&d);
	CHECK_NEAR(p - d.air.ambient_pressure, 0.5 * d.air.density * v * v, 1e-9);
	/* Through that pressure the orifices pass the flow again. */
	CHECK_NEAR(d.air.discharge * area * sqrt(2 * (p - d.air.ambient_pressure) / d.air.density),
	           d.air.flow, 1e-15);
	/* Twice the flow, four times the pressure difference. */
	d.air.flow *= 2;
	CHECK_NEAR(plenum_design_plenum_pressure(&d) - d.air.ambient_pressure,
	           4 * (p - d.air.ambient_pressure), 1e-9);
	d.air.flow /= 2;
	/* Every added or enlarged hole weakens every jet. */
	plenum_model *m0 = NULL, *m1 = NULL, *m2 = NULL;
	CHECK_EQ_INT(plenum_model_new(&m0, &d, NULL), 0);
	plenum_design_add_hole(&d, 9, 1.5 * IN, 1.5 * IN, 40);
	CHECK(plenum_design_plenum_pressure(&d) < p);
	CHECK_EQ_INT(plenum_model_new(&m1, &d, NULL), 0);
	d.holes[0].drill = 25; /* #30 enlarged to #25 */
	CHECK_EQ_INT(plenum_model_new(&m2, &d, NULL), 0);
	plenum_model_hole a, b, c;
	find(m0, 2, &a);
	find(m1, 2, &b);
	find(m2, 2, &c);
	CHECK(b.force < a.force);
	CHECK(c.force < b.force);
	CHECK(plenum_model_plenum_pressure(m2) < plenum_model_plenum_pressure(m1));
	CHECK_NEAR(plenum_model_plenum_pressure(m2), plenum_design_plenum_pressure(&d), 1e-9);
	/* Reordering the holes does not move the flow-fed pressure by a bit. */
	plenum_design r;
	plenum_design_copy(&r, &d);
	for (size_t i = 0; i < r.nholes / 2; i++) {
		plenum_hole t = r.holes[i];
		r.holes[i] = r.holes[r.nholes - 1 - i];
		r.holes[r.nholes - 1 - i] = t;
	}
	plenum_model *m3 = NULL;
	CHECK_EQ_INT(plenum_model_new(&m3, &r, NULL), 0);
	double p2 = plenum_model_plenum_pressure(m2), p3 = plenum_model_plenum_pressure(m3);
	CHECK(memcmp(&p2, &p3, sizeof p2) == 0);
	/* No holes: nothing to feed, the plenum stays at ambient. */
	plenum_design_clear_holes(&r);
	CHECK_NEAR(plenum_design_plenum_pressure(&r), r.air.ambient_pressure, 0);
	plenum_model_free(m0);
	plenum_model_free(m1);
	plenum_model_free(m2);
	plenum_model_free(m3);
	plenum_design_free(&r);
	plenum_design_free(&d);
}

/* The bundled flow-fed twin: the paper's 3 cfm through 20 holes gives far
 * less than the pressure model's 1500 Pa. */
static void test_flow_design(void)
{
	plenum_design d;
	if (plenum_design_load(&d, "designs/default.xml", NULL) < 0) {
		CHECK_MSG(0, "%s", plenum_error_message());
		plenum_design_free(&d);
		return;
	}
	CHECK_EQ_INT(d.air.supply, PLENUM_SUPPLY_FLOW);
	double dp = plenum_design_plenum_pressure(&d) - d.air.ambient_pressure;
	CHECK(dp > 10 && dp < 1500);
	plenum_design_free(&d);
}

static void test_bad_parameters(void)
{
	plenum_design d;
	plenum_model *m = NULL;
	device(&d);
	d.pendulum.mass = 0;
	CHECK(plenum_model_new(&m, &d, NULL) == PLENUM_EINPUT);
	CHECK(m == NULL);
	CHECK_CONTAINS(plenum_error_message(), "mass");
	d.pendulum.mass = 0.009;
	d.air.plenum_pressure = NAN;
	CHECK(plenum_model_new(&m, &d, NULL) == PLENUM_EINPUT);
	d.air.plenum_pressure = 100000; /* below ambient */
	CHECK(plenum_model_new(&m, &d, NULL) == PLENUM_EINPUT);
	CHECK_CONTAINS(plenum_error_message(), "ambient");
	d.air.plenum_pressure = 102500;
	plenum_model_options o = PLENUM_MODEL_OPTIONS_INIT;
	o.damping_q = -1;
	CHECK(plenum_model_new(&m, &d, &o) == PLENUM_EINPUT);
	o.damping_q = 10;
	CHECK_EQ_INT(plenum_model_new(&m, &d, &o), 0);
	CHECK_NEAR(plenum_model_damping_rate(m), sqrt(9.8 / 0.445) / 10, 1e-15);
	plenum_model_free(m);
	plenum_design_free(&d);
}

/* The driven model's jet has no jumps: its push fades across the rim and
 * the apex; with the tip at the rest point the cone does not lean and the
 * push inside the cone is the physical model's; the lean makes the field
 * not conservative, so a loop that is not centred on the rest point gets
 * work from it. */
static void test_driven_jet(void)
{
	plenum_design d;
	device(&d);
	plenum_design_clear_holes(&d);
	plenum_design_add_hole(&d, 1, 0.010, 0.0, 30);
	plenum_model *mp = NULL, *md = NULL;
	plenum_model_options o = PLENUM_MODEL_OPTIONS_INIT;
	CHECK_EQ_INT(plenum_model_new(&mp, &d, &o), 0);
	o.kind = PLENUM_MODEL_DRIVEN;
	CHECK_EQ_INT(plenum_model_new(&md, &d, &o), 0);
	CHECK_STR(plenum_model_kind_integrator(PLENUM_MODEL_DRIVEN), "verlet");
	CHECK_STR(plenum_model_kind_integrator(PLENUM_MODEL_PHYSICAL), "verlet");
	double ax, ay, bx, by;
	/* At the origin: 10 mm from the hole, no lean. */
	plenum_model_accel(mp, 0, 0, 0, 0, &ax, &ay);
	plenum_model_accel(md, 0, 0, 0, 0, &bx, &by);
	CHECK_NEAR(bx, ax, 1e-12);
	CHECK_NEAR(by, 0.0, 1e-15);
	/* Continuous everywhere: along a line through the hole's centre and
	 * across the rim, no step between neighbours 1 um apart exceeds what
	 * the steepest slope of the fade gives. */
	double F = fabs(ax), worst = 0, prev = 0;
	for (int i = 0; i <= 40000; i++) {
		double x = 0.010 + (i - 20000) * 1e-6, a;
		plenum_model_accel(md, x, 0.003, 0, 0, &a, &ay);
		a += 9.8 / 0.445 * x;
		if (i)
			worst = fmax(worst, fabs(a - prev));
		prev = a;
	}
	printf("#   largest step of the driven push over 1 um: %.3g of the jet's %.3g m/s^2\n", worst, F);
	CHECK(worst < 0.01 * F);
	/* The physical model's push has the same fades: no step either, on
	 * the same line through the apex and across the rim. */
	worst = 0;
	for (int i = 0; i <= 40000; i++) {
		double x = 0.010 + (i - 20000) * 1e-6, a;
		plenum_model_accel(mp, x, 0.0, 0, 0, &a, &ay);
		a += 9.8 / 0.445 * x;
		if (i)
			worst = fmax(worst, fabs(a - prev));
		prev = a;
	}
	printf("#   largest step of the physical push over 1 um: %.3g of the jet's %.3g m/s^2\n", worst, F);
	CHECK(worst < 0.01 * F);
	/* Work around a loop off the rest point: the field is not conservative. */
	/* (A loop symmetric about the line through the hole and the rest point
	 * gets none: the curl is odd across that line.) */
	double W = 0, Wc = 0, cx = 0.004, cy = 0.006, R = 0.012;
	for (int i = 0; i < 20000; i++) {
		double t = 2 * M_PI * (i + 0.5) / 20000, x = cx + R * cos(t), y = cy + 0.5 * R * sin(t);
		double tx = -R * sin(t), ty = 0.5 * R * cos(t);
		plenum_model_accel(md, x, y, 0, 0, &ax, &ay);
		W += (ax * tx + ay * ty) * 2 * M_PI / 20000;
		plenum_model_accel(mp, x, y, 0, 0, &ax, &ay);
		Wc += (ax * tx + ay * ty) * 2 * M_PI / 20000;
	}
	printf("#   work per unit mass around an off-centre ellipse: driven %.3g, physical %.3g J/kg\n", W, Wc);
	CHECK(fabs(W) > 1e-6);
	CHECK(fabs(Wc) < 1e-3 * fabs(W) || fabs(Wc) < 1e-9);
	plenum_model_free(mp);
	plenum_model_free(md);
	plenum_design_free(&d);
}

/* The driven model's jets drag the moving cone: the mass flux the cone
 * catches, grown by entrainment to the height where the jet meets it,
 * times cos^2 a, acting on the velocity along the line to the hole and not
 * across it (docs/driven.md); over the apex on every direction alike,
 * blended with the one-sided drag by the apex's share; and nothing with
 * the air off.  The hole sits off both axes, so the matrix's off-diagonal
 * term counts. */
static void test_jet_drag(void)
{
	plenum_design d;
	device(&d);
	plenum_design_clear_holes(&d);
	const double hx = 0.006, hy = 0.008; /* 10 mm from the rest point */
	plenum_design_add_hole(&d, 1, hx, hy, 30);
	plenum_model *md = NULL, *off = NULL;
	plenum_model_options o = PLENUM_MODEL_OPTIONS_INIT;
	o.kind = PLENUM_MODEL_DRIVEN;
	CHECK_EQ_INT(plenum_model_new(&md, &d, &o), 0);
	o.pressure = 0.0;
	CHECK_EQ_INT(plenum_model_new(&off, &d, &o), 0);
	if (!md || !off)
		goto done;
	double a = d.pendulum.cone_half_angle, dia = plenum_hole_diameter(&d.holes[0]);
	double de = dia * sqrt(d.air.discharge / PLENUM_JET_CV); /* the vena contracta */
	double dp = d.air.plenum_pressure - d.air.ambient_pressure;
	double u0 = PLENUM_JET_CV * sqrt(2.0 * dp / d.air.density);
	const double ux = hx / 0.010, uy = hy / 0.010; /* toward the hole */
	const double v = 0.01;
	/* At the rest point: past the apex's fade and inside the rim's, where
	 * the push is the whole jet's. */
	double ax, ay, bx, by, push;
	plenum_model_accel(md, 0, 0, 0, 0, &ax, &ay);
	/* The drag goes with the jet's whole strength, not the profile's
	 * share of it. */
	plenum_model_hole jh = plenum_model_get_hole(md, 0);
	push = jh.force / plenum_model_mass(md);
	double z = PLENUM_CONE_GAP + 0.010 / tan(a);
	double g = push / tan(a) / u0 * fmax(1.0, PLENUM_JET_ENTRAIN * z / de);
	printf("#   the jet's drag 10 mm from a #30 hole at %.0f Pa: %.4g /s (jet %.3g m/s, entrainment %.3g); "
	       "the air's at Q 400: %.4g /s\n",
	       dp, g, u0, PLENUM_JET_ENTRAIN * z / de, plenum_model_omega(md) / PLENUM_DRIVEN_Q);
	/* Along the line to the hole: -g v along it. */
	plenum_model_accel(md, 0, 0, v * ux, v * uy, &bx, &by);
	CHECK_NEAR(bx - ax, -g * v * ux, 1e-9 * g * v);
	CHECK_NEAR(by - ay, -g * v * uy, 1e-9 * g * v);
	/* Across it: nothing. */
	plenum_model_accel(md, 0, 0, -v * uy, v * ux, &bx, &by);
	CHECK_NEAR(bx - ax, 0.0, 1e-12 * g * v);
	CHECK_NEAR(by - ay, 0.0, 1e-12 * g * v);
	/* Over the hole's centre the jet meets the apex all round: half the
	 * drag on each direction, at the apex's height. */
	double g0 = push / tan(a) / u0 * fmax(1.0, PLENUM_JET_ENTRAIN * PLENUM_CONE_GAP / de);
	plenum_model_accel(md, hx, hy, 0, 0, &ax, &ay);
	plenum_model_accel(md, hx, hy, v, 0, &bx, &by);
	CHECK_NEAR((bx - ax) / v, -0.5 * g0, 1e-9 * g0);
	CHECK_NEAR(by - ay, 0.0, 1e-12 * g0 * v);
	plenum_model_accel(md, hx, hy, 0, v, &bx, &by);
	CHECK_NEAR((by - ay) / v, -0.5 * g0, 1e-9 * g0);
	/* Half-way through the apex's fade, t = 0.5 and the share q = 0.75:
	 * q + (1 - q) / 2 of the drag along the line, (1 - q) / 2 across. */
	double w_apex = 1.2 * (0.5 * dia + PLENUM_JET_SPREAD * PLENUM_CONE_GAP);
	double rho = 0.5 * w_apex, px = hx - rho * ux, py = hy - rho * uy;
	double gh = push / tan(a) / u0 *
	            fmax(1.0, PLENUM_JET_ENTRAIN * (PLENUM_CONE_GAP + rho / tan(a)) / de);
	plenum_model_accel(md, px, py, 0, 0, &ax, &ay);
	plenum_model_accel(md, px, py, v * ux, v * uy, &bx, &by);
	CHECK_NEAR((bx - ax) * ux + (by - ay) * uy, -(0.75 + 0.125) * gh * v, 1e-9 * gh * v);
	CHECK_NEAR((bx - ax) * -uy + (by - ay) * ux, 0.0, 1e-12 * gh * v);
	plenum_model_accel(md, px, py, -v * uy, v * ux, &bx, &by);
	CHECK_NEAR((bx - ax) * -uy + (by - ay) * ux, -0.125 * gh * v, 1e-9 * gh * v);
	/* With the air off the moving cone feels nothing but gravity. */
	plenum_model_accel(off, 0, 0, v, v, &bx, &by);
	CHECK(bx == 0.0 && by == 0.0);
done:
	plenum_model_free(md);
	plenum_model_free(off);
	plenum_design_free(&d);
}

int main(void)
{
	RUN(test_kind_names);
	RUN(test_jet_force);
	RUN(test_rigid_pendulum);
	RUN(test_calibration);
	RUN(test_driven_jet);
	RUN(test_jet_drag);
	RUN(test_directions);
	RUN(test_profile_checks);
	RUN(test_potential);
	RUN(test_canonical_order);
	RUN(test_grid_matches_all);
	RUN(test_flow_supply);
	RUN(test_flow_design);
	RUN(test_bad_parameters);
	return HARNESS_END();
}
