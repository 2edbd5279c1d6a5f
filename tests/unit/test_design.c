/* tests/unit/test_design.c: the design model (include/plenum/design.h): the
 * defaults of DESIGN.md, every validation rule with its hole ids and amounts,
 * spacing on 100 000 holes within a second (the requirement), the
 * capacity bounds and the flow-fed plenum pressure by the orifice equation. */
#define _GNU_SOURCE /* clock_gettime */
#include <stdint.h>
#include <time.h>
#include "harness.h"
#include "plenum.h"

#define PI 3.14159265358979323846
#define IN 0.0254

/* A valid starting point: the built device with a few holes well inside. */
static void base(plenum_design *d)
{
	plenum_design_init(d);
	plenum_design_add_hole(d, 1, 0, 0, 32);
	plenum_design_add_hole(d, 2, 1 * IN, 0, 40);
	plenum_design_add_hole(d, 3, 0, -1 * IN, 25);
}

static void validate(const plenum_design *d, plenum_violations *v)
{
	*v = (plenum_violations)PLENUM_VIOLATIONS_INIT;
	CHECK_EQ_INT(plenum_design_validate(d, v), 0);
}

/* The one violation of kind k in v (failing the test when there is not
 * exactly one such). */
static const plenum_violation *only(const plenum_violations *v, plenum_violation_kind k)
{
	const plenum_violation *found = NULL;
	int n = 0;
	for (size_t i = 0; i < v->count; i++)
		if (v->items[i].kind == k) {
			found = &v->items[i];
			n++;
		}
	CHECK_MSG(n == 1, "%d violations of kind %d, expected 1 (of %zu in all%s%s)", n, (int)k,
	          v->count, v->count ? "; first: " : "", v->count ? v->items[0].message : "");
	return n == 1 ? found : NULL;
}

static void test_defaults(void)
{
	plenum_design d;
	plenum_design_init(&d);
	CHECK_STR(d.name, "default");
	CHECK_NEAR(d.sheet.width, 9 * IN, 1e-15);
	CHECK_NEAR(d.sheet.height, 9 * IN, 1e-15);
	CHECK_NEAR(d.sheet.thickness, 0.125 * IN, 1e-15);
	CHECK_STR(d.sheet.material, "polycarbonate");
	CHECK(d.region.shape == PLENUM_REGION_RECTANGLE);
	CHECK_NEAR(d.region.width, 4 * IN, 1e-15);
	CHECK_NEAR(d.region.height, 4 * IN, 1e-15);
	CHECK_NEAR(d.min_spacing, 0.4 * IN, 1e-15);
	CHECK_EQ_INT((int)d.drills.count, 16);
	CHECK_EQ_INT(d.drills.code[0], 25);
	CHECK_EQ_INT(d.drills.code[15], 40);
	CHECK_EQ_INT(d.max_drills, 0);
	/* the paper's Appendix V */
	CHECK(d.pendulum.length == 0.445);
	CHECK(d.pendulum.mass == 0.009);
	CHECK(d.pendulum.cone_radius == 0.019);
	CHECK_NEAR(d.pendulum.cone_half_angle, PI / 6, 1e-15);
	/* the built device: the paper's 3 cfm compressor behind a valve, and a
	 * rigid rod carrying two thirds of the mass */
	CHECK(d.pendulum.rod_mass == 0.006);
	CHECK(d.air.supply == PLENUM_SUPPLY_FLOW);
	CHECK_NEAR(d.air.flow, 3 * 0.028316846592 / 60, 1e-18);
	CHECK(d.air.discharge == PLENUM_JET_CD_CFD); /* the CFD study's #32 hole's */
	CHECK(d.air.plenum_pressure == 102500);
	CHECK(d.air.ambient_pressure == 101000);
	CHECK(d.air.density == 1.225);
	CHECK(d.air.gravity == 9.8);
	CHECK_EQ_INT(d.nholes, 0);
	plenum_violations v;
	validate(&d, &v);
	CHECK_EQ_INT(v.count, 0);
	plenum_violations_free(&v);
	plenum_design_free(&d);

	plenum_design_init_paper_simulation(&d);
	CHECK(d.region.shape == PLENUM_REGION_DISC);
	CHECK(d.region.radius == 0.25);
	CHECK(d.pendulum.length == 0.445);
	validate(&d, &v);
	CHECK_EQ_INT(v.count, 0);
	plenum_violations_free(&v);
	plenum_design_free(&d);
}

static void test_enum_names(void)
{
	plenum_region_shape s;
	plenum_supply p;
	CHECK_STR(plenum_region_shape_to_string(PLENUM_REGION_DISC), "disc");
	CHECK_STR(plenum_region_shape_to_string(PLENUM_REGION_RECTANGLE), "rectangle");
	CHECK_EQ_INT(plenum_region_shape_from_string(&s, "disc"), 0);
	CHECK(s == PLENUM_REGION_DISC);
	CHECK_EQ_INT(plenum_region_shape_from_string(&s, "circle"), PLENUM_EINPUT);
	CHECK_CONTAINS(plenum_error_message(), "rectangle or disc");
	CHECK_STR(plenum_supply_to_string(PLENUM_SUPPLY_FLOW), "flow");
	CHECK_EQ_INT(plenum_supply_from_string(&p, "pressure"), 0);
	CHECK(p == PLENUM_SUPPLY_PRESSURE);
	CHECK_EQ_INT(plenum_supply_from_string(&p, "pump"), PLENUM_EINPUT);
}

static void test_valid_design(void)
{
	plenum_design d;
	plenum_violations v;
	base(&d);
	validate(&d, &v);
	CHECK_EQ_INT(v.count, 0);
	CHECK_EQ_INT(v.dropped, 0);
	plenum_violations_free(&v);
	/* a hole exactly touching the region's edge from inside is allowed */
	double r = plenum_drill_diameter(32) / 2;
	plenum_design_add_hole(&d, 4, -(2 * IN - r) + 1e-12, 2 * IN - r - 1e-12, 32);
	validate(&d, &v);
	CHECK_EQ_INT(v.count, 0);
	plenum_violations_free(&v);
	plenum_design_free(&d);
}

static void test_outside_region_is_whole_circle(void)
{
	plenum_design d;
	plenum_violations v;
	base(&d);
	/* centre 0.02 in inside the 2 in half-width, circle (#32, r = 0.058 in)
	 * 0.038 in outside */
	plenum_design_add_hole(&d, 17, 1.98 * IN, 0, 32);
	validate(&d, &v);
	const plenum_violation *x = only(&v, PLENUM_VIOLATION_OUTSIDE_REGION);
	CHECK_EQ_INT(v.count, 1);
	if (x) {
		CHECK_EQ_INT(x->hole_a, 17);
		CHECK_NEAR(x->amount, 0.038 * IN, 1e-12);
		CHECK_CONTAINS(x->message, "hole 17");
		CHECK_CONTAINS(x->message, "0.038 in");
		CHECK_CONTAINS(x->message, "0.97 mm");
		CHECK_CONTAINS(x->message, "#32");
	}
	plenum_violations_free(&v);
	/* a corner: over both edges, the amount is the diagonal move */
	plenum_design_clear_holes(&d);
	plenum_design_add_hole(&d, 5, -1.97 * IN, -1.97 * IN, 32);
	validate(&d, &v);
	x = only(&v, PLENUM_VIOLATION_OUTSIDE_REGION);
	if (x) {
		CHECK_EQ_INT(x->hole_a, 5);
		CHECK_NEAR(x->amount, hypot(0.028, 0.028) * IN, 1e-12);
		CHECK_CONTAINS(x->message, "0.040 in");
	}
	plenum_violations_free(&v);
	plenum_design_free(&d);

	/* a disc region: centre 1 mm inside a 0.25 m radius, circle over it */
	plenum_design_init_paper_simulation(&d);
	plenum_design_add_hole(&d, 9, 0.249 * cos(1), 0.249 * sin(1), 25);
	validate(&d, &v);
	x = only(&v, PLENUM_VIOLATION_OUTSIDE_REGION);
	if (x) {
		CHECK_EQ_INT(x->hole_a, 9);
		CHECK_NEAR(x->amount, plenum_drill_diameter(25) / 2 - 0.001, 1e-12);
		CHECK_CONTAINS(x->message, "hole 9");
		CHECK_CONTAINS(x->message, "disc");
	}
	plenum_violations_free(&v);
	plenum_design_free(&d);
}

static void test_outside_sheet(void)
{
	plenum_design d;
	plenum_violations v;
	plenum_design_init(&d);
	/* 4.48 in from the centre of a 9 in sheet: #40 (r = 0.049 in) leaves it
	 * by 0.029 in */
	plenum_design_add_hole(&d, 4, 0, 4.48 * IN, 40);
	validate(&d, &v);
	const plenum_violation *x = only(&v, PLENUM_VIOLATION_OUTSIDE_SHEET);
	if (x) {
		CHECK_EQ_INT(x->hole_a, 4);
		CHECK_NEAR(x->amount, 0.029 * IN, 1e-12);
		CHECK_CONTAINS(x->message, "hole 4");
		CHECK_CONTAINS(x->message, "sheet");
		CHECK_CONTAINS(x->message, "0.029 in");
	}
	plenum_violations_free(&v);
	/* far off: reported once, as off the sheet */
	plenum_design_clear_holes(&d);
	plenum_design_add_hole(&d, 8, -20 * IN, 3 * IN, 40);
	validate(&d, &v);
	only(&v, PLENUM_VIOLATION_OUTSIDE_SHEET);
	CHECK_EQ_INT(v.count, 1);
	plenum_violations_free(&v);
	plenum_design_free(&d);
}

static void test_spacing_pair(void)
{
	plenum_design d;
	plenum_violations v;
	plenum_design_init(&d);
	plenum_design_add_hole(&d, 3, 0.1 * IN, 0.2 * IN, 32);
	plenum_design_add_hole(&d, 7, 0.41 * IN, 0.2 * IN, 32); /* 0.31 in from hole 3 */
	plenum_design_add_hole(&d, 8, -1.5 * IN, 0, 32);
	validate(&d, &v);
	const plenum_violation *x = only(&v, PLENUM_VIOLATION_SPACING);
	CHECK_EQ_INT(v.count, 1);
	if (x) {
		CHECK_EQ_INT(x->hole_a, 3);
		CHECK_EQ_INT(x->hole_b, 7);
		CHECK_NEAR(x->amount, 0.09 * IN, 1e-12);
		CHECK_CONTAINS(x->message, "holes 3 and 7");
		CHECK_CONTAINS(x->message, "0.310 in");
		CHECK_CONTAINS(x->message, "0.400 in");
		CHECK_CONTAINS(x->message, "0.090 in");
	}
	plenum_violations_free(&v);
	/* two holes at the same place */
	plenum_design_clear_holes(&d);
	plenum_design_add_hole(&d, 1, 0.5 * IN, 0.5 * IN, 30);
	plenum_design_add_hole(&d, 2, 0.5 * IN, 0.5 * IN, 30);
	validate(&d, &v);
	x = only(&v, PLENUM_VIOLATION_SPACING);
	if (x) {
		CHECK_EQ_INT(x->hole_a, 1);
		CHECK_EQ_INT(x->hole_b, 2);
		CHECK_NEAR(x->amount, 0.4 * IN, 1e-12);
		CHECK_CONTAINS(x->message, "holes 1 and 2");
		CHECK_CONTAINS(x->message, "same place");
	}
	plenum_violations_free(&v);
	/* exactly at the spacing is allowed */
	plenum_design_clear_holes(&d);
	plenum_design_add_hole(&d, 1, 0, 0, 30);
	plenum_design_add_hole(&d, 2, 0.4 * IN, 0, 30);
	validate(&d, &v);
	CHECK_EQ_INT(v.count, 0);
	plenum_violations_free(&v);
	plenum_design_free(&d);
}

static void test_drill_unknown(void)
{
	plenum_design d;
	plenum_violations v;
	base(&d);
	plenum_design_add_hole(&d, 12, 1 * IN, 1 * IN, 99);
	plenum_design_add_hole(&d, 13, -1 * IN, 1 * IN, 0);
	validate(&d, &v);
	int seen = 0;
	for (size_t i = 0; i < v.count; i++) {
		const plenum_violation *x = &v.items[i];
		CHECK(x->kind == PLENUM_VIOLATION_DRILL_UNKNOWN);
		if (x->hole_a == 12) {
			seen |= 1;
			CHECK_CONTAINS(x->message, "hole 12");
			CHECK_CONTAINS(x->message, "#99");
		} else if (x->hole_a == 13) {
			seen |= 2;
			CHECK_CONTAINS(x->message, "hole 13");
			CHECK_CONTAINS(x->message, "#0");
		}
	}
	CHECK_EQ_INT(v.count, 2);
	CHECK_EQ_INT(seen, 3);
	plenum_violations_free(&v);
	plenum_design_free(&d);
}

static void test_drill_out_of_range(void)
{
	plenum_design d;
	plenum_violations v;
	plenum_design_init(&d);
	plenum_design_add_hole(&d, 12, 0, 0, 24);         /* larger than #25 */
	plenum_design_add_hole(&d, 14, 1 * IN, 0, 41);    /* smaller than #40 */
	plenum_design_add_hole(&d, 15, -1 * IN, 0, 25);   /* the ends are allowed */
	plenum_design_add_hole(&d, 16, 0, 1 * IN, 40);
	validate(&d, &v);
	CHECK_EQ_INT(v.count, 2);
	for (size_t i = 0; i < v.count; i++) {
		const plenum_violation *x = &v.items[i];
		CHECK(x->kind == PLENUM_VIOLATION_DRILL_RANGE);
		if (x->hole_a == 12) {
			CHECK_CONTAINS(x->message, "hole 12 (#24)");
			CHECK_CONTAINS(x->message, "#40-#25");
			CHECK_CONTAINS(x->message, "nearest allowed #25");
		} else {
			CHECK_EQ_INT(x->hole_a, 14);
			CHECK_CONTAINS(x->message, "hole 14 (#41)");
			CHECK_CONTAINS(x->message, "nearest allowed #40");
		}
	}
	plenum_violations_free(&v);
	plenum_design_free(&d);
}

/* One parameter broken: validation gives a PARAMETER violation whose message
 * contains what (and only parameter violations). */
typedef void (*breaker)(plenum_design *d, double x);
static void set_sheet_w(plenum_design *d, double x) { d->sheet.width = x; }
static void set_sheet_h(plenum_design *d, double x) { d->sheet.height = x; }
static void set_sheet_t(plenum_design *d, double x) { d->sheet.thickness = x; }
static void set_region_w(plenum_design *d, double x) { d->region.width = x; }
static void set_region_h(plenum_design *d, double x) { d->region.height = x; }
static void set_radius(plenum_design *d, double x) { d->region.shape = PLENUM_REGION_DISC; d->region.radius = x; }
static void set_length(plenum_design *d, double x) { d->pendulum.length = x; }
static void set_mass(plenum_design *d, double x) { d->pendulum.mass = x; }
static void set_cone_r(plenum_design *d, double x) { d->pendulum.cone_radius = x; }
static void set_angle(plenum_design *d, double x) { d->pendulum.cone_half_angle = x; }
static void set_ambient(plenum_design *d, double x) { d->air.ambient_pressure = x; }
static void set_plenum(plenum_design *d, double x) { d->air.supply = PLENUM_SUPPLY_PRESSURE; d->air.plenum_pressure = x; }
static void set_density(plenum_design *d, double x) { d->air.density = x; }
static void set_gravity(plenum_design *d, double x) { d->air.gravity = x; }
static void set_spacing(plenum_design *d, double x) { d->min_spacing = x; }
static void set_flow(plenum_design *d, double x) { d->air.supply = PLENUM_SUPPLY_FLOW; d->air.flow = x; }
static void set_cd(plenum_design *d, double x) { d->air.supply = PLENUM_SUPPLY_FLOW; d->air.discharge = x; }

static void expect_parameter(breaker f, double x, const char *what, const char *label)
{
	plenum_design d;
	plenum_violations v;
	plenum_design_init(&d); /* no holes: only the parameter can be at fault */
	if (f == set_radius)
		d.region.radius = 0.05;
	f(&d, x);
	validate(&d, &v);
	int found = 0;
	for (size_t i = 0; i < v.count; i++) {
		CHECK_MSG(v.items[i].kind == PLENUM_VIOLATION_PARAMETER, "%s: %s", label,
		          v.items[i].message);
		CHECK_MSG(!strchr(v.items[i].message, '\n'), "%s: a message of two lines", label);
		if (strstr(v.items[i].message, what))
			found = 1;
	}
	CHECK_MSG(found, "%s = %g: no violation naming '%s' (%zu violations%s%s)", label, x, what,
	          v.count, v.count ? ", first: " : "", v.count ? v.items[0].message : "");
	plenum_violations_free(&v);
	plenum_design_free(&d);
}

static void test_bad_parameters(void)
{
	static const struct {
		breaker f;
		const char *what;
		const char *label;
	} lengths[] = {
		{set_sheet_w, "sheet width", "sheet width"},
		{set_sheet_h, "sheet height", "sheet height"},
		{set_sheet_t, "sheet thickness", "thickness"},
		{set_region_w, "array width", "array width"},
		{set_region_h, "array height", "array height"},
		{set_radius, "array radius", "disc radius"},
		{set_length, "pendulum length", "pendulum length"},
		{set_mass, "pendulum mass", "mass"},
		{set_cone_r, "cone radius", "cone radius"},
		{set_ambient, "ambient pressure", "ambient pressure"},
		{set_density, "air density", "density"},
		{set_gravity, "gravity", "gravity"},
		{set_flow, "air flow", "flow"},
	};
	for (size_t i = 0; i < sizeof lengths / sizeof *lengths; i++) {
		expect_parameter(lengths[i].f, 0, lengths[i].what, lengths[i].label);
		expect_parameter(lengths[i].f, -0.01, lengths[i].what, lengths[i].label);
		expect_parameter(lengths[i].f, NAN, lengths[i].what, lengths[i].label);
		expect_parameter(lengths[i].f, INFINITY, lengths[i].what, lengths[i].label);
		expect_parameter(lengths[i].f, -INFINITY, lengths[i].what, lengths[i].label);
	}
	/* non-positive values are named with the amount */
	plenum_design d;
	plenum_violations v;
	plenum_design_init(&d);
	d.pendulum.mass = -0.002;
	validate(&d, &v);
	CHECK_EQ_INT(v.count, 1);
	if (v.count) {
		CHECK_CONTAINS(v.items[0].message, "pendulum mass must be positive");
		CHECK_CONTAINS(v.items[0].message, "-0.002");
	}
	plenum_violations_free(&v);
	plenum_design_free(&d);

	/* plenum pressure not above ambient */
	expect_parameter(set_plenum, 101000, "plenum pressure", "plenum = ambient");
	expect_parameter(set_plenum, 100000, "plenum pressure", "plenum below ambient");
	expect_parameter(set_plenum, NAN, "plenum pressure", "plenum NaN");
	expect_parameter(set_plenum, INFINITY, "plenum pressure", "plenum inf");
	plenum_design_init(&d);
	d.air.supply = PLENUM_SUPPLY_PRESSURE;
	d.air.plenum_pressure = 100500;
	validate(&d, &v);
	CHECK_EQ_INT(v.count, 1);
	if (v.count) {
		CHECK_CONTAINS(v.items[0].message, "100500 Pa");
		CHECK_CONTAINS(v.items[0].message, "101000 Pa");
		CHECK_NEAR(v.items[0].amount, -500, 1e-9);
	}
	plenum_violations_free(&v);
	plenum_design_free(&d);

	/* the half-angle lies strictly inside (0, 90) deg */
	const double bad_angles[] = {0, -10 * PI / 180, PI / 2, 120 * PI / 180, NAN, INFINITY};
	for (size_t i = 0; i < sizeof bad_angles / sizeof *bad_angles; i++)
		expect_parameter(set_angle, bad_angles[i], "half-angle", "half-angle");
	plenum_design_init(&d);
	d.pendulum.cone_half_angle = 95 * PI / 180;
	validate(&d, &v);
	CHECK_EQ_INT(v.count, 1);
	if (v.count)
		CHECK_CONTAINS(v.items[0].message, "95 deg");
	plenum_violations_free(&v);
	d.pendulum.cone_half_angle = 89.9 * PI / 180;
	validate(&d, &v);
	CHECK_EQ_INT(v.count, 0);
	plenum_violations_free(&v);
	plenum_design_free(&d);

	/* spacing may be zero, not negative or NaN */
	expect_parameter(set_spacing, -0.001, "spacing", "negative spacing");
	expect_parameter(set_spacing, NAN, "spacing", "NaN spacing");
	expect_parameter(set_spacing, INFINITY, "spacing", "infinite spacing");
	plenum_design_init(&d);
	d.min_spacing = 0;
	validate(&d, &v);
	CHECK_EQ_INT(v.count, 0);
	plenum_violations_free(&v);
	plenum_design_free(&d);

	/* a flow supply needs a discharge coefficient in (0, 1] */
	expect_parameter(set_cd, 0, "discharge", "Cd 0");
	expect_parameter(set_cd, 1.5, "discharge", "Cd 1.5");
	expect_parameter(set_cd, NAN, "discharge", "Cd NaN");

	/* the region must fit on the sheet; the drill range within #1-#80 */
	plenum_design_init(&d);
	d.region.width = 10 * IN;
	validate(&d, &v);
	CHECK_EQ_INT(v.count, 1);
	if (v.count)
		CHECK_CONTAINS(v.items[0].message, "does not fit");
	plenum_violations_free(&v);
	plenum_design_init(&d);
	d.drills.code[15] = 90; /* a list filled by hand, not through drill.h */
	validate(&d, &v);
	CHECK_EQ_INT(v.count, 1);
	if (v.count)
		CHECK_CONTAINS(v.items[0].message, "code 90");
	plenum_violations_free(&v);
	plenum_design_free(&d);
}

static void test_nonfinite_positions(void)
{
	const double bad[] = {NAN, INFINITY, -INFINITY};
	for (size_t i = 0; i < 3; i++) {
		for (int axis = 0; axis < 2; axis++) {
			plenum_design d;
			plenum_violations v;
			base(&d);
			plenum_design_add_hole(&d, 21, axis ? 0 : bad[i], axis ? bad[i] : 0, 32);
			validate(&d, &v);
			CHECK_EQ_INT(v.count, 1);
			if (v.count) {
				CHECK_EQ_INT(v.items[0].hole_a, 21);
				CHECK_CONTAINS(v.items[0].message, "hole 21");
				CHECK_CONTAINS(v.items[0].message, "not a finite number");
			}
			plenum_violations_free(&v);
			plenum_design_free(&d);
		}
	}
}

static void test_ids(void)
{
	plenum_design d;
	plenum_violations v;
	base(&d);
	plenum_design_add_hole(&d, 2, -1 * IN, 1 * IN, 32); /* a second id 2 */
	validate(&d, &v);
	const plenum_violation *x = only(&v, PLENUM_VIOLATION_DUPLICATE_ID);
	if (x) {
		CHECK_EQ_INT(x->hole_a, 2);
		CHECK_CONTAINS(x->message, "id 2");
		CHECK_CONTAINS(x->message, "id 4"); /* the way out: the next free id */
	}
	plenum_violations_free(&v);
	plenum_design_free(&d);
	base(&d);
	plenum_design_add_hole(&d, -5, -1 * IN, 1 * IN, 32);
	validate(&d, &v);
	x = only(&v, PLENUM_VIOLATION_DUPLICATE_ID);
	if (x)
		CHECK_CONTAINS(x->message, "-5");
	CHECK(plenum_design_find_hole(&d, -5) != NULL);
	CHECK(plenum_design_find_hole(&d, 77) == NULL);
	CHECK_EQ_INT(plenum_design_next_id(&d), 4);
	plenum_violations_free(&v);
	plenum_design_free(&d);
}

static void test_every_violation_reported(void)
{
	/* several faults at once: each is its own entry on its own line */
	plenum_design d;
	plenum_violations v;
	plenum_design_init(&d);
	d.pendulum.length = 0;
	d.air.supply = PLENUM_SUPPLY_PRESSURE;
	d.air.plenum_pressure = 90000;
	plenum_design_add_hole(&d, 1, 0, 0, 32);
	plenum_design_add_hole(&d, 2, 0.1 * IN, 0, 32);  /* spacing with 1 */
	plenum_design_add_hole(&d, 3, 1.99 * IN, 0, 32); /* outside the region */
	plenum_design_add_hole(&d, 4, 1 * IN, 1 * IN, 10); /* drill out of range */
	plenum_design_add_hole(&d, 5, -1 * IN, 1 * IN, 85); /* drill unknown */
	validate(&d, &v);
	int kinds[8] = {0};
	for (size_t i = 0; i < v.count; i++) {
		kinds[v.items[i].kind]++;
		CHECK(!strchr(v.items[i].message, '\n'));
		CHECK(strlen(v.items[i].message) > 10);
	}
	CHECK_EQ_INT(v.count, 6);
	CHECK_EQ_INT(kinds[PLENUM_VIOLATION_PARAMETER], 2);
	CHECK_EQ_INT(kinds[PLENUM_VIOLATION_SPACING], 1);
	CHECK_EQ_INT(kinds[PLENUM_VIOLATION_OUTSIDE_REGION], 1);
	CHECK_EQ_INT(kinds[PLENUM_VIOLATION_DRILL_RANGE], 1);
	CHECK_EQ_INT(kinds[PLENUM_VIOLATION_DRILL_UNKNOWN], 1);
	plenum_violations_free(&v);
	plenum_design_free(&d);
}

/* splitmix64, the test's own generator */
static uint64_t mix(uint64_t *s)
{
	uint64_t z = (*s += 0x9e3779b97f4a7c15ull);
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
	return z ^ (z >> 31);
}

static double uniform(uint64_t *s)
{
	return (double)(mix(s) >> 11) * 0x1.0p-53;
}

static int pair_cmp(const void *a, const void *b)
{
	const long long *x = a, *y = b;
	return *x < *y ? -1 : *x > *y;
}

static void test_spacing_matches_all_pairs(void)
{
	/* 2000 holes at random over the patch (half of it negative coordinates)
	 * with a 0.1 in spacing: the grid finds exactly the pairs that a loop
	 * over all pairs finds */
	plenum_design d;
	plenum_violations v;
	plenum_design_init(&d);
	d.min_spacing = 0.1 * IN;
	uint64_t s = 99;
	const int n = 2000;
	for (int i = 0; i < n; i++)
		plenum_design_add_hole(&d, i + 1, (uniform(&s) * 3.8 - 1.9) * IN,
		                       (uniform(&s) * 3.8 - 1.9) * IN, 40);
	validate(&d, &v);
	long long *got = malloc(v.count * sizeof *got);
	size_t ngot = 0;
	for (size_t i = 0; i < v.count; i++)
		if (v.items[i].kind == PLENUM_VIOLATION_SPACING && v.items[i].hole_a > 0)
			got[ngot++] = (long long)v.items[i].hole_a * 100000 + v.items[i].hole_b;
	size_t cap = 8192, nwant = 0;
	long long *want = malloc(cap * sizeof *want);
	for (int i = 0; i < n; i++)
		for (int j = i + 1; j < n; j++)
			if (hypot(d.holes[i].x - d.holes[j].x, d.holes[i].y - d.holes[j].y) < d.min_spacing) {
				if (nwant == cap)
					want = realloc(want, (cap *= 2) * sizeof *want);
				want[nwant++] = (long long)(i + 1) * 100000 + (j + 1);
			}
	qsort(got, ngot, sizeof *got, pair_cmp);
	qsort(want, nwant, sizeof *want, pair_cmp);
	CHECK(nwant > 1000); /* the case is not vacuous */
	CHECK_EQ_INT(ngot, nwant);
	CHECK(ngot == nwant && !memcmp(got, want, ngot * sizeof *got));
	/* and there are more holes than fit: one line says so */
	int capacity_line = 0;
	for (size_t i = 0; i < v.count; i++)
		if (v.items[i].kind == PLENUM_VIOLATION_SPACING && v.items[i].hole_a == 0) {
			capacity_line++;
			CHECK_CONTAINS(v.items[i].message, "2000 holes");
		}
	CHECK_EQ_INT(capacity_line, 1);
	free(got);
	free(want);
	plenum_violations_free(&v);
	plenum_design_free(&d);
}

static void test_tiny_spacing_far_from_centre(void)
{
	/* a 1 um spacing on a 3 m sheet: two holes 0.5 um apart 1.2 m from the
	 * centre are still found */
	plenum_design d;
	plenum_violations v;
	plenum_design_init(&d);
	d.sheet.width = d.sheet.height = 3;
	d.region.width = d.region.height = 2.8;
	d.min_spacing = 1e-6;
	plenum_design_add_hole(&d, 1, 1.2, 0.5, 40);
	plenum_design_add_hole(&d, 2, 1.2 + 5e-7, 0.5, 40);
	plenum_design_add_hole(&d, 3, -1.2, -0.5, 40);
	plenum_design_add_hole(&d, 4, -1.2, -0.5, 40);
	validate(&d, &v);
	CHECK_EQ_INT(v.count, 2);
	for (size_t i = 0; i < v.count; i++)
		CHECK(v.items[i].kind == PLENUM_VIOLATION_SPACING);
	plenum_violations_free(&v);
	plenum_design_free(&d);
}

static double now(void)
{
	struct timespec t;
	clock_gettime(CLOCK_MONOTONIC, &t);
	return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* 100 000 holes on a 400 x 250 lattice of 0.5 in pitch on a large sheet. */
static void lattice(plenum_design *d)
{
	plenum_design_init(d);
	const double pitch = 0.5 * IN;
	d->region.width = 400 * pitch;
	d->region.height = 250 * pitch;
	d->sheet.width = d->region.width + 0.2;
	d->sheet.height = d->region.height + 0.2;
	for (int j = 0; j < 250; j++)
		for (int i = 0; i < 400; i++)
			plenum_design_add_hole(d, j * 400 + i + 1, (i - 199.5) * pitch, (j - 124.5) * pitch,
			                       25 + (i + j) % 16);
}

static void test_100000_holes_under_a_second(void)
{
	plenum_design d;
	plenum_violations v = PLENUM_VIOLATIONS_INIT;
	lattice(&d);
	CHECK_EQ_INT(d.nholes, 100000);
	double t0 = now();
	CHECK_EQ_INT(plenum_design_validate(&d, &v), 0);
	double dt = now() - t0;
	CHECK_MSG(dt < 1.0, "validating 100 000 holes took %.3f s", dt);
	CHECK_EQ_INT(v.count, 0);
	printf("#   100 000 holes validated in %.3f s\n", dt);
	plenum_violations_free(&v);

	/* three holes nudged toward a neighbour: exactly those pairs, by id */
	const int nudged[] = {1, 50002, 99999}; /* none at a row's end */
	for (int k = 0; k < 3; k++)
		d.holes[nudged[k] - 1].x += 0.2 * IN; /* now 0.3 in from the next one */
	t0 = now();
	CHECK_EQ_INT(plenum_design_validate(&d, &v), 0);
	dt = now() - t0;
	CHECK_MSG(dt < 1.0, "validating 100 000 holes took %.3f s", dt);
	CHECK_EQ_INT(v.count, 3);
	for (size_t i = 0; i < v.count && i < 3; i++) {
		CHECK(v.items[i].kind == PLENUM_VIOLATION_SPACING);
		CHECK_EQ_INT(v.items[i].hole_a, nudged[i]);
		CHECK_EQ_INT(v.items[i].hole_b, nudged[i] + 1);
		CHECK_NEAR(v.items[i].amount, 0.1 * IN, 1e-12);
	}
	plenum_violations_free(&v);

	/* every hole at one place: the list is bounded and the rest counted */
	for (size_t i = 0; i < d.nholes; i++)
		d.holes[i].x = d.holes[i].y = 0;
	t0 = now();
	CHECK_EQ_INT(plenum_design_validate(&d, &v), 0);
	dt = now() - t0;
	CHECK_MSG(dt < 1.0, "100 000 coincident holes took %.3f s", dt);
	CHECK_EQ_INT(v.count, PLENUM_VIOLATIONS_MAX);
	CHECK(v.dropped > 0);
	plenum_violations_free(&v);
	plenum_design_free(&d);
}

/* A hexagonal lattice at the design's spacing, the way a person would lay
 * it out: rows sqrt(3)/2 s apart, odd rows shifted by s/2, centred. */
static size_t hex_fill(plenum_design *d)
{
	double s = d->min_spacing, r = plenum_drill_diameter(d->drills.code[d->drills.count - 1]) / 2;
	double hx, hy;
	plenum_region_half_extent(&d->region, &hx, &hy);
	double dy = s * sqrt(3.0) / 2;
	int id = 1;
	for (long j = -(long)(hy / s) - 2; j <= (long)(hy / s) + 2; j++)
		for (long i = -(long)(hx / s) - 2; i <= (long)(hx / s) + 2; i++) {
			double x = i * s + ((j & 1) ? s / 2 : 0), y = j * dy;
			if (plenum_region_contains(&d->region, x, y, r))
				plenum_design_add_hole(d, id++, x, y, d->drills.code[d->drills.count - 1]);
		}
	return d->nholes;
}

/* How many of v are spacing shortfalls of a rounding error. */
static size_t rounding_only(const plenum_violations *v)
{
	size_t n = 0;
	for (size_t i = 0; i < v->count; i++)
		n += v->items[i].kind == PLENUM_VIOLATION_SPACING && v->items[i].hole_a > 0 &&
		     v->items[i].amount < 1e-12;
	return n;
}

static void test_capacity(void)
{
	plenum_design d;
	plenum_violations v;
	size_t upper = 0, lat = 0;
	plenum_design_init(&d);
	plenum_design_capacity(&d, &upper, &lat);
	/* 4 in patch, 0.4 in spacing, #40: the hexagonal lattice holds 105
	 * (rows of 9 and 10 holes, 11 rows), Thue's bound over the patch
	 * grown by half a spacing allows 133 */
	CHECK_EQ_INT(lat, 105);
	CHECK_EQ_INT(upper, 133);
	CHECK(lat >= 20);
	/* the lattice count really fits (at exactly the spacing, so diagonal
	 * neighbours may come out short by a rounding error, no more) */
	CHECK_EQ_INT(hex_fill(&d), lat);
	validate(&d, &v);
	CHECK_EQ_INT(v.count - rounding_only(&v), 0);
	plenum_violations_free(&v);
	/* one more than the bound is reported */
	plenum_design_clear_holes(&d);
	for (size_t i = 0; i < upper + 1; i++)
		plenum_design_add_hole(&d, (int)i + 1, 0, 0, 40);
	validate(&d, &v);
	int said = 0;
	for (size_t i = 0; i < v.count; i++)
		if (v.items[i].hole_a == 0 && strstr(v.items[i].message, "at most 133 fit"))
			said = 1;
	CHECK(said);
	plenum_violations_free(&v);
	plenum_design_free(&d);

	/* a disc, and scaling: half the spacing holds about four times as many */
	size_t u2, l2;
	plenum_design_init_paper_simulation(&d);
	plenum_design_capacity(&d, &upper, &lat);
	CHECK(lat <= upper);
	CHECK(lat > 0);
	CHECK_EQ_INT(hex_fill(&d), lat);
	validate(&d, &v);
	CHECK_EQ_INT(v.count - rounding_only(&v), 0);
	plenum_violations_free(&v);
	/* area/(pi s^2/4) * pi/sqrt(12) for r = 0.25 + 0.025 - r40: about 109 */
	CHECK(upper >= 100 && upper <= 115);
	d.min_spacing /= 2;
	plenum_design_capacity(&d, &u2, &l2);
	CHECK(u2 > 3 * upper && u2 < 5 * upper);
	CHECK(l2 > 3 * lat && l2 < 5 * lat);
	/* no spacing: no limit; a region smaller than the drill: nothing fits */
	d.min_spacing = 0;
	plenum_design_capacity(&d, &u2, &l2);
	CHECK(u2 == (size_t)-1);
	d.min_spacing = 0.01;
	d.region.radius = 0.0005;
	plenum_design_capacity(&d, &u2, &l2);
	CHECK_EQ_INT(u2, 0);
	CHECK_EQ_INT(l2, 0);
	plenum_design_capacity(&d, NULL, NULL);
	/* absurd values give answers, not undefined casts (UBSan watches) */
	plenum_design_free(&d);
	const double odd[] = {NAN, INFINITY, -INFINITY, 1e-300, 1e300, -1};
	for (size_t i = 0; i < sizeof odd / sizeof *odd; i++) {
		for (int field = 0; field < 3; field++) {
			plenum_design_init(&d);
			if (field == 0)
				d.min_spacing = odd[i];
			else if (field == 1)
				d.region.width = odd[i];
			else
				d.region.height = odd[i];
			plenum_design_capacity(&d, &u2, &l2);
			d.region.shape = PLENUM_REGION_DISC;
			d.region.radius = odd[i];
			plenum_design_capacity(&d, &u2, &l2);
			plenum_violations_free(&v);
			validate(&d, &v);
		}
	}
	plenum_violations_free(&v);
	plenum_design_free(&d);
}

static void test_flow_supply_pressure(void)
{
	plenum_design d;
	plenum_design_init(&d);
	/* a pressure supply: the plenum pressure is the given one */
	d.air.supply = PLENUM_SUPPLY_PRESSURE;
	plenum_design_add_hole(&d, 1, 0, 0, 32);
	CHECK(plenum_design_plenum_pressure(&d) == 102500);
	plenum_design_clear_holes(&d);
	/* 20 holes of #32 fed 3 cfm, Cd 0.6, air 1.225 kg/m^3, by hand:
	 *   d = 0.116 in = 2.9464 mm, A = pi d^2 / 4 = 6.81826e-6 m^2 each,
	 *   A_total = 20 A = 1.363651e-4 m^2,
	 *   Q = 3 ft^3/min = 3 * 0.3048^3 / 60 = 1.4158423e-3 m^3/s,
	 *   v = Q / (Cd A_total) = 17.30455 m/s,
	 *   dP = rho v^2 / 2 = 0.6125 * 299.4475 = 183.41 Pa. */
	d.air.supply = PLENUM_SUPPLY_FLOW;
	d.air.flow = 3 * 0.3048 * 0.3048 * 0.3048 / 60;
	d.air.discharge = 0.6;
	d.air.density = 1.225;
	for (int i = 0; i < 20; i++)
		plenum_design_add_hole(&d, i + 1, 0, 0, 32);
	CHECK_NEAR(plenum_design_plenum_pressure(&d) - 101000, 183.41, 0.01);
	/* 10 of #40 and 10 of #25, 50 l/min, Cd 0.62 (for #32: #40's is
	 * 0.7030 / 0.7196 of it and #25's 0.7295 / 0.7196, the CFD study's),
	 * 1.2 kg/m^3:
	 *   Cd A_total = 0.62 (10 pi/4 (2.4892 mm)^2 0.976932 + 10 pi/4 (3.7973 mm)^2 1.013758)
	 *              = 0.62 (4.754183e-5 + 1.148083e-4) = 0.62 * 1.623501e-4 m^2,
	 *   v = 8.3333e-4 / (0.62 * 1.623501e-4) = 8.27892 m/s,
	 *   dP = 0.6 * 68.5405 = 41.124 Pa. */
	plenum_design_clear_holes(&d);
	for (int i = 0; i < 20; i++)
		plenum_design_add_hole(&d, i + 1, 0, 0, i < 10 ? 40 : 25);
	d.air.flow = 50.0 / 60000;
	d.air.discharge = 0.62;
	d.air.density = 1.2;
	CHECK_NEAR(plenum_design_plenum_pressure(&d) - 101000, 41.124, 0.005);
	/* twice the flow, four times the pressure difference */
	double dp1 = plenum_design_plenum_pressure(&d) - d.air.ambient_pressure;
	d.air.flow *= 2;
	CHECK_NEAR(plenum_design_plenum_pressure(&d) - d.air.ambient_pressure, 4 * dp1, 1e-9);
	/* no holes: nothing to push air through, the plenum is at ambient */
	plenum_design_clear_holes(&d);
	CHECK(plenum_design_plenum_pressure(&d) == d.air.ambient_pressure);
	plenum_design_free(&d);
}

static void test_copy_and_region(void)
{
	plenum_design a, b;
	base(&a);
	CHECK_EQ_INT(plenum_design_copy(&b, &a), 0);
	CHECK_EQ_INT(b.nholes, 3);
	CHECK(b.holes != a.holes);
	b.holes[0].x = 1;
	CHECK(a.holes[0].x == 0);
	plenum_design_free(&a);
	plenum_design_free(&b);
	plenum_region r = {PLENUM_REGION_DISC, 0, 0, 0.25};
	CHECK_NEAR(plenum_region_area(&r), PI * 0.0625, 1e-15);
	CHECK(plenum_region_contains(&r, 0.2, 0, 0.049));
	CHECK(!plenum_region_contains(&r, 0.2, 0, 0.0500001));
	CHECK(!plenum_region_contains(&r, 0.18, 0.18, 0)); /* 0.2546 from the centre */
	plenum_region q = {PLENUM_REGION_RECTANGLE, 0.1, 0.2, 0};
	CHECK_NEAR(plenum_region_area(&q), 0.02, 1e-15);
	CHECK(plenum_region_contains(&q, 0.039, 0.089, 0.01));
	CHECK(!plenum_region_contains(&q, 0.045, 0, 0.01));
	double hx, hy;
	plenum_region_half_extent(&q, &hx, &hy);
	CHECK(hx == 0.05 && hy == 0.1);
}

/* The one validity gate: a count, the first three problems, how many more,
 * and no command line's wording in the library's message. */
static void test_require_valid(void)
{
	plenum_design d;
	base(&d);
	plenum_violations v = PLENUM_VIOLATIONS_INIT;
	CHECK_EQ_INT(plenum_design_require_valid(&d, NULL), 0);
	CHECK_EQ_INT(plenum_design_require_valid(&d, &v), 0);
	CHECK_EQ_INT((int)v.count, 0);
	plenum_violations_free(&v);

	plenum_design_add_hole(&d, 4, 0.1 * IN, 0, 32); /* too close to hole 1 */
	CHECK_EQ_INT(plenum_design_require_valid(&d, NULL), PLENUM_EINVALID);
	CHECK_CONTAINS(plenum_error_message(), "design 'default' is invalid: holes 1 and 4 are");
	CHECK(!strstr(plenum_error_message(), "problems"));

	for (int k = 0; k < 4; k++) /* four more in a row 0.1 in apart: 6 pairs */
		plenum_design_add_hole(&d, 5 + k, -1 * IN - 0.1 * IN * k, 1 * IN, 32);
	CHECK_EQ_INT(plenum_design_require_valid(&d, &v), PLENUM_EINVALID);
	CHECK_EQ_INT((int)v.count, 7);
	const char *m = plenum_error_message();
	CHECK_CONTAINS(m, "design 'default' is invalid (7 problems): [1] ");
	CHECK_CONTAINS(m, "; [3] ");
	CHECK(!strstr(m, "[4]"));
	CHECK_CONTAINS(m, "; and 4 more problems (validating the design lists them all)");
	CHECK(!strstr(m, "plenum check") && !strchr(m, '`'));
	plenum_violations_free(&v);
	plenum_design_free(&d);
}

int main(void)
{
	RUN(test_defaults);
	RUN(test_enum_names);
	RUN(test_valid_design);
	RUN(test_outside_region_is_whole_circle);
	RUN(test_outside_sheet);
	RUN(test_spacing_pair);
	RUN(test_drill_unknown);
	RUN(test_drill_out_of_range);
	RUN(test_bad_parameters);
	RUN(test_nonfinite_positions);
	RUN(test_ids);
	RUN(test_every_violation_reported);
	RUN(test_spacing_matches_all_pairs);
	RUN(test_tiny_spacing_far_from_centre);
	RUN(test_100000_holes_under_a_second);
	RUN(test_capacity);
	RUN(test_flow_supply_pressure);
	RUN(test_copy_and_region);
	RUN(test_require_valid);
	return HARNESS_END();
}
