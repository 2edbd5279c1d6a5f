/* tests/unit/test_gcode.c: the G-code writer (include/plenum/gcode.h): hole
 * ordering (nearest neighbour checked against brute force, 2-opt never
 * longer and locally optimal), tools, depth, feeds and speeds, origins, the
 * dialects' words, and the refusals of issue 6; one program per tool, the
 * order the template numbers for every origin, the tool table, shop
 * practice and the speed warning of issue 15.  The real interpreters
 * (rs274, gcode-toolpath) run in tests/e2e/test_gcode.sh. */
#include "harness.h"
#include "plenum.h"
#include "plenum/gcode.h"

#define MM 1e-3

static void small_design(plenum_design *d)
{
	plenum_design_init(d);
	snprintf(d->name, sizeof d->name, "unit");
	/* drills in no particular order; #40 is the smallest, #25 the largest */
	plenum_design_add_hole(d, 1, 0.0, 0.0, 32);
	plenum_design_add_hole(d, 2, 0.03, 0.0, 40);
	plenum_design_add_hole(d, 3, -0.03, 0.02, 25);
	plenum_design_add_hole(d, 4, 0.04, -0.04, 32);
	plenum_design_add_hole(d, 5, -0.04, -0.04, 40);
	plenum_design_add_hole(d, 6, 0.0, 0.045, 32);
	plenum_design_add_hole(d, 7, -0.045, 0.045, 40);
}

static void random_points(double *xy, size_t n, uint64_t seed)
{
	plenum_rng r;
	plenum_rng_seed(&r, seed);
	for (size_t i = 0; i < 2 * n; i++)
		xy[i] = plenum_rng_uniform(&r) * 0.1 - 0.05;
}

static int is_permutation(const size_t *order, size_t n)
{
	unsigned char *seen = calloc(n ? n : 1, 1);
	int ok = 1;
	for (size_t i = 0; i < n && ok; i++) {
		if (order[i] >= n || seen[order[i]])
			ok = 0;
		else
			seen[order[i]] = 1;
	}
	free(seen);
	return ok;
}

/* The nearest-neighbour path by brute force, ties to the lower index. */
static double brute_nn_length(const double *xy, size_t n, double sx, double sy)
{
	unsigned char *used = calloc(n, 1);
	double len = 0, x = sx, y = sy;
	for (size_t k = 0; k < n; k++) {
		size_t best = 0;
		double bestd = INFINITY;
		for (size_t i = 0; i < n; i++) {
			double d = hypot(xy[2 * i] - x, xy[2 * i + 1] - y);
			if (!used[i] && d < bestd) {
				bestd = d;
				best = i;
			}
		}
		used[best] = 1;
		len += bestd;
		x = xy[2 * best];
		y = xy[2 * best + 1];
	}
	free(used);
	return len;
}

static void TEST_ordering_never_longer(void)
{
	static const size_t sizes[] = {1, 2, 3, 5, 10, 40, 150, 400, 1500};
	double gained = 0;
	for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; s++) {
		for (uint64_t seed = 1; seed <= 4; seed++) {
			size_t n = sizes[s];
			double *xy = malloc(2 * n * sizeof *xy);
			size_t *order = malloc(n * sizeof *order);
			random_points(xy, n, seed * 100 + n);
			double nn = -1, len = -1;
			CHECK_EQ_INT(plenum_order_points(order, xy, n, 0.07, -0.06, &nn, &len), 0);
			CHECK_MSG(is_permutation(order, n), "n=%zu seed=%llu: not every point exactly once", n,
			          (unsigned long long)seed);
			CHECK_MSG(len <= nn + 1e-12, "n=%zu: 2-opt %.9g longer than nearest neighbour %.9g", n, len, nn);
			CHECK_NEAR(len, plenum_order_path_length(xy, order, n, 0.07, -0.06), 1e-12);
			/* the grid search finds the same tour as brute force */
			CHECK_NEAR(nn, brute_nn_length(xy, n, 0.07, -0.06), 1e-12);
			gained += nn - len;
			/* 2-opt local optimum: no reversal shortens the path */
			if (n <= 400) {
				const double s0[2] = {0.07, -0.06};
				double worst = 0;
				for (size_t i = 0; i + 1 < n; i++)
					for (size_t j = i + 1; j < n; j++) {
						const double *a = i ? xy + 2 * order[i - 1] : s0;
						const double *b = xy + 2 * order[i], *c = xy + 2 * order[j];
						double delta = hypot(a[0] - c[0], a[1] - c[1]) - hypot(a[0] - b[0], a[1] - b[1]);
						if (j + 1 < n) {
							const double *e = xy + 2 * order[j + 1];
							delta += hypot(b[0] - e[0], b[1] - e[1]) - hypot(c[0] - e[0], c[1] - e[1]);
						}
						if (delta < worst)
							worst = delta;
					}
				CHECK_MSG(worst > -1e-9, "n=%zu: a 2-opt move would still save %g m", n, -worst);
			}
			free(xy);
			free(order);
		}
	}
	/* 2-opt does real work on random points */
	CHECK_MSG(gained > 0.05, "2-opt shortened the tours by only %g m in all", gained);
}

static void TEST_ordering_degenerate(void)
{
	/* all points at one place, and collinear points */
	double same[8] = {0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01};
	size_t order[4];
	double nn, len;
	CHECK_EQ_INT(plenum_order_points(order, same, 4, 0, 0, &nn, &len), 0);
	CHECK(is_permutation(order, 4));
	CHECK_NEAR(len, hypot(0.01, 0.01), 1e-15);
	double line[8] = {0.03, 0, 0.01, 0, 0.04, 0, 0.02, 0};
	CHECK_EQ_INT(plenum_order_points(order, line, 4, 0, 0, &nn, &len), 0);
	CHECK_EQ_INT(order[0], 1);
	CHECK_EQ_INT(order[1], 3);
	CHECK_EQ_INT(order[2], 0);
	CHECK_EQ_INT(order[3], 2);
	CHECK_NEAR(len, 0.04, 1e-15);
	CHECK_EQ_INT(plenum_order_points(order, line, 0, 0, 0, &nn, &len), 0);
	CHECK_NEAR(len, 0, 0);
}

static void TEST_enums(void)
{
	plenum_gcode_dialect d;
	for (int i = 0; i < 3; i++) {
		CHECK_EQ_INT(plenum_gcode_dialect_from_string(&d, plenum_gcode_dialect_to_string((plenum_gcode_dialect)i)), 0);
		CHECK_EQ_INT(d, i);
	}
	CHECK(plenum_gcode_dialect_from_string(&d, "mach3") < 0);
	CHECK_CONTAINS(plenum_error_message(), "linuxcnc, grbl or generic");
	plenum_gcode_units u;
	CHECK_EQ_INT(plenum_gcode_units_from_string(&u, "in"), 0);
	CHECK_EQ_INT(u, PLENUM_GCODE_INCH);
	CHECK_EQ_INT(plenum_gcode_units_from_string(&u, "mm"), 0);
	CHECK_EQ_INT(u, PLENUM_GCODE_MM);
	CHECK_STR(plenum_gcode_units_to_string(PLENUM_GCODE_INCH), "in");
	CHECK(plenum_gcode_units_from_string(&u, "cm") < 0);
	plenum_gcode_origin o;
	CHECK_EQ_INT(plenum_gcode_origin_from_string(&o, "corner"), 0);
	CHECK_EQ_INT(o, PLENUM_GCODE_ORIGIN_CORNER);
	CHECK_EQ_INT(plenum_gcode_origin_from_string(&o, plenum_gcode_origin_to_string(PLENUM_GCODE_ORIGIN_CENTER)), 0);
	CHECK_EQ_INT(o, PLENUM_GCODE_ORIGIN_CENTER);
	CHECK(plenum_gcode_origin_from_string(&o, "middle") < 0);
	plenum_gcode_material m;
	for (int i = 0; i < 3; i++) {
		CHECK_EQ_INT(plenum_gcode_material_from_string(&m, plenum_gcode_material_to_string((plenum_gcode_material)i)), 0);
		CHECK_EQ_INT(m, i);
	}
	CHECK(plenum_gcode_material_from_string(&m, "wood") < 0);
	plenum_gcode_tool_length t;
	for (int i = 0; i < 2; i++) {
		CHECK_EQ_INT(plenum_gcode_tool_length_from_string(&t, plenum_gcode_tool_length_to_string((plenum_gcode_tool_length)i)), 0);
		CHECK_EQ_INT(t, i);
	}
	CHECK(plenum_gcode_tool_length_from_string(&t, "long") < 0);
	plenum_gcode_park pk;
	for (int i = 0; i < 3; i++) {
		CHECK_EQ_INT(plenum_gcode_park_from_string(&pk, plenum_gcode_park_to_string((plenum_gcode_park)i)), 0);
		CHECK_EQ_INT(pk, i);
	}
	CHECK(plenum_gcode_park_from_string(&pk, "g28") < 0);
	plenum_gcode_coolant c;
	for (int i = 0; i < 4; i++) {
		CHECK_EQ_INT(plenum_gcode_coolant_from_string(&c, plenum_gcode_coolant_to_string((plenum_gcode_coolant)i)), 0);
		CHECK_EQ_INT(c, i);
	}
	CHECK_EQ_INT(plenum_gcode_coolant_from_string(&c, "M7"), 0);
	CHECK_EQ_INT(c, PLENUM_GCODE_COOLANT_MIST);
	CHECK(plenum_gcode_coolant_from_string(&c, "oil") < 0);
}

static void TEST_feed_parsing(void)
{
	double f;
	CHECK_EQ_INT(plenum_gcode_parse_feed(&f, "120mm/min"), 0);
	CHECK_NEAR(f, 0.002, 1e-15);
	CHECK_EQ_INT(plenum_gcode_parse_feed(&f, "5in/min"), 0);
	CHECK_NEAR(f, 5 * 0.0254 / 60, 1e-15);
	CHECK_EQ_INT(plenum_gcode_parse_feed(&f, "2mm/s"), 0);
	CHECK_NEAR(f, 0.002, 1e-15);
	CHECK(plenum_gcode_parse_feed(&f, "120") < 0);
	CHECK(plenum_gcode_parse_feed(&f, "120mm") < 0);
	CHECK(plenum_gcode_parse_feed(&f, "120/min") < 0);
	CHECK(plenum_gcode_parse_feed(&f, "120mm/h") < 0);
	CHECK(plenum_gcode_parse_feed(&f, "nanmm/min") < 0);
}

static void TEST_cutting_data(void)
{
	plenum_cutting_data c;
	CHECK_EQ_INT(plenum_gcode_cutting_data(&c, PLENUM_GCODE_MATERIAL_POLYCARBONATE), 0);
	/* the source's figures: a 1/8 in drill at 1750 rev/min, 0.001 in/rev */
	double d = 0.125 * PLENUM_INCH;
	CHECK_NEAR(c.surface_speed * 60 / (M_PI * d), 1750, 1e-9);
	CHECK_NEAR(c.chip_load * c.flutes, 0.001 * PLENUM_INCH, 1e-15);
	CHECK_NEAR(c.surface_speed * 60, 17.45, 0.01);
	CHECK_EQ_INT(plenum_gcode_cutting_data(&c, PLENUM_GCODE_MATERIAL_ACRYLIC), 0);
	CHECK_NEAR(c.surface_speed * 60, 20, 1e-12);
	CHECK_NEAR(c.chip_load * c.flutes, 0.1e-3, 1e-15);
	CHECK(plenum_gcode_cutting_data(&c, PLENUM_GCODE_MATERIAL_AUTO) < 0);
}

static void TEST_plan_tools_and_depth(void)
{
	plenum_design d;
	small_design(&d);
	plenum_gcode_options o = PLENUM_GCODE_OPTIONS_INIT;
	plenum_gcode_plan p;
	CHECK_EQ_INT(plenum_gcode_plan_make(&p, &d, &o), 0);
	CHECK_EQ_INT(p.ntools, 3);
	CHECK_EQ_INT(p.nholes, 7);
	CHECK(is_permutation(p.order, p.nholes));
	/* one tool per drill, smallest first */
	CHECK_EQ_INT(p.tools[0].drill, 40);
	CHECK_EQ_INT(p.tools[1].drill, 32);
	CHECK_EQ_INT(p.tools[2].drill, 25);
	CHECK_EQ_INT(p.tools[0].count, 3);
	CHECK_EQ_INT(p.tools[1].count, 3);
	CHECK_EQ_INT(p.tools[2].count, 1);
	size_t sum = 0;
	for (size_t t = 0; t < p.ntools; t++) {
		const plenum_gcode_tool *tl = &p.tools[t];
		CHECK_EQ_INT(tl->first, sum);
		for (size_t k = 0; k < tl->count; k++)
			CHECK_EQ_INT(d.holes[p.order[tl->first + k]].drill, tl->drill);
		sum += tl->count;
		/* through the 1/8 in stock + 0.3 d + 0.5 mm */
		CHECK_NEAR(tl->depth, 0.125 * PLENUM_INCH + 0.3 * tl->diameter + 0.5 * MM, 1e-15);
		/* polycarbonate (the design's sheet) */
		CHECK_NEAR(tl->rpm, floor(17.45 / (M_PI * tl->diameter) + 0.5), 1.0);
		CHECK_NEAR(tl->feed, tl->rpm / 60 * 0.001 * PLENUM_INCH, 1e-15);
	}
	CHECK_EQ_INT(sum, 7);
	CHECK_NEAR(p.tools[0].rpm, 2232, 0);
	CHECK(p.path_length <= p.nn_length + 1e-15);
	/* the design's own order within each tool, from the origin */
	const int seq[7] = {2, 5, 7, 1, 4, 6, 3};
	double at[2] = {0, 0}, len = 0;
	for (int i = 0; i < 7; i++) {
		const plenum_hole *h = plenum_design_find_hole(&d, seq[i]);
		len += hypot(h->x - at[0], h->y - at[1]);
		at[0] = h->x;
		at[1] = h->y;
	}
	CHECK_NEAR(p.design_length, len, 1e-15);
	CHECK_EQ_INT(p.blind, 0);
	plenum_gcode_plan_free(&p);

	/* overrides: depth, rpm, feed, material, thickness */
	o.depth = 2 * MM;
	o.rpm = 3000;
	o.feed = 100 * MM / 60;
	CHECK_EQ_INT(plenum_gcode_plan_make(&p, &d, &o), 0);
	for (size_t t = 0; t < p.ntools; t++) {
		CHECK_NEAR(p.tools[t].depth, 2 * MM, 0);
		CHECK_NEAR(p.tools[t].rpm, 3000, 0);
		CHECK_NEAR(p.tools[t].feed, 100 * MM / 60, 0);
	}
	CHECK_EQ_INT(p.blind, 1);
	plenum_gcode_plan_free(&p);
	o = (plenum_gcode_options)PLENUM_GCODE_OPTIONS_INIT;
	o.material = PLENUM_GCODE_MATERIAL_ACRYLIC;
	o.thickness = 6 * MM;
	o.rpm = 2000;
	CHECK_EQ_INT(plenum_gcode_plan_make(&p, &d, &o), 0);
	CHECK_EQ_INT(p.material, PLENUM_GCODE_MATERIAL_ACRYLIC);
	CHECK_NEAR(p.tools[0].depth, 6 * MM + 0.3 * p.tools[0].diameter + 0.5 * MM, 1e-15);
	CHECK_NEAR(p.tools[0].feed, 2000.0 / 60 * 0.1 * MM, 1e-15);
	plenum_gcode_plan_free(&p);
	plenum_design_free(&d);
}

static void TEST_origins(void)
{
	plenum_design d;
	small_design(&d);
	plenum_gcode_options o = PLENUM_GCODE_OPTIONS_INIT;
	plenum_gcode_plan p;
	o.origin = PLENUM_GCODE_ORIGIN_CORNER;
	CHECK_EQ_INT(plenum_gcode_plan_make(&p, &d, &o), 0);
	CHECK_NEAR(p.origin_x, -4.5 * PLENUM_INCH, 1e-15);
	CHECK_NEAR(p.origin_y, -4.5 * PLENUM_INCH, 1e-15);
	plenum_gcode_plan_free(&p);
	o.origin = PLENUM_GCODE_ORIGIN_POINT;
	o.origin_x = 0.01;
	o.origin_y = -0.02;
	CHECK_EQ_INT(plenum_gcode_plan_make(&p, &d, &o), 0);
	CHECK_NEAR(p.origin_x, 0.01, 0);
	CHECK_NEAR(p.origin_y, -0.02, 0);
	plenum_gcode_plan_free(&p);
	plenum_design_free(&d);
}

/* Expects plan_make to refuse with status and a message containing text. */
static void refuse(const plenum_design *d, const plenum_gcode_options *o, int status, const char *text)
{
	plenum_gcode_plan p;
	plenum_buf b = PLENUM_BUF_INIT;
	plenum_buf_puts(&b, "kept");
	CHECK_EQ_INT(plenum_gcode_plan_make(&p, d, o), status);
	CHECK_CONTAINS(plenum_error_message(), text);
	CHECK(p.tools == NULL && p.order == NULL);
	/* and write leaves the buffer as it was */
	CHECK_EQ_INT(plenum_gcode_write(&b, d, o, NULL), status);
	CHECK_STR(b.data, "kept");
	plenum_buf_free(&b);
}

static void TEST_refusals(void)
{
	plenum_design d;
	small_design(&d);
	plenum_gcode_options o;
#define WITH(field, value)                                                     \
	do {                                                                   \
		o = (plenum_gcode_options)PLENUM_GCODE_OPTIONS_INIT;           \
		o.field = value;                                               \
	} while (0)
	WITH(safe_z, 0);
	refuse(&d, &o, PLENUM_EINPUT, "safe height 0.000mm is at or below the stock top");
	WITH(safe_z, -1 * MM);
	refuse(&d, &o, PLENUM_EINPUT, "at or below the stock top");
	WITH(retract_z, 0);
	refuse(&d, &o, PLENUM_EINPUT, "retract height 0.000mm is at or below the stock top");
	WITH(retract_z, 6 * MM);
	refuse(&d, &o, PLENUM_EINPUT, "above the safe height");
	WITH(change_z, 4 * MM);
	refuse(&d, &o, PLENUM_EINPUT, "tool change height 4.000mm is below the safe height");
	/* 3 x 3.175 mm = 9.525 mm */
	WITH(depth, 9.6 * MM);
	refuse(&d, &o, PLENUM_EINPUT, "more than 3 x the stock thickness");
	WITH(depth, 9.5 * MM);
	plenum_gcode_plan p;
	CHECK_EQ_INT(plenum_gcode_plan_make(&p, &d, &o), 0);
	plenum_gcode_plan_free(&p);
	/* the automatic depth on thin stock: 0.5 + 0.3 x 2.49 + 0.5 > 1.5 mm */
	WITH(thickness, 0.5 * MM);
	refuse(&d, &o, PLENUM_EINPUT, "more than 3 x the stock thickness");
	WITH(rpm, 99);
	refuse(&d, &o, PLENUM_EINPUT, "outside the sane range");
	WITH(rpm, 60001);
	refuse(&d, &o, PLENUM_EINPUT, "outside the sane range");
	WITH(feed, 6000 * MM / 60);
	refuse(&d, &o, PLENUM_EINPUT, "outside the sane range 1-5000 mm/min");
	WITH(feed, 0.5 * MM / 60);
	refuse(&d, &o, PLENUM_EINPUT, "outside the sane range 1-5000 mm/min");
	/* a computed feed out of range: 55000 rev/min x 0.1 mm/rev in acrylic */
	WITH(rpm, 55000);
	o.material = PLENUM_GCODE_MATERIAL_ACRYLIC;
	refuse(&d, &o, PLENUM_EINPUT, "feed 5500 mm/min for drill #40 is outside the sane range");
	WITH(peck, 0.05 * MM);
	refuse(&d, &o, PLENUM_EINPUT, "peck");
	WITH(spinup, 0);
	CHECK_EQ_INT(plenum_gcode_plan_make(&p, &d, &o), 0);
	plenum_gcode_plan_free(&p);
	WITH(exit_feed, 0);
	refuse(&d, &o, PLENUM_EINPUT, "breakthrough feed 0 is not a fraction");
	WITH(exit_feed, 1.5);
	refuse(&d, &o, PLENUM_EINPUT, "breakthrough feed 1.5 is not a fraction");
	WITH(spot, 3.2 * MM);
	refuse(&d, &o, PLENUM_EINPUT, "spot depth 3.200mm is not less than the stock thickness 3.175mm");
	WITH(spot, 6 * MM);
	refuse(&d, &o, PLENUM_EINPUT, "spot depth 6.000mm is not between 0 and 5mm");
	WITH(park_z, NAN);
	refuse(&d, &o, PLENUM_EINPUT, "the park position is absurd");
	WITH(park_xy, 1);
	o.park_x = 6;
	refuse(&d, &o, PLENUM_EINPUT, "the park position is absurd");
	WITH(rapid_rate, 0);
	refuse(&d, &o, PLENUM_EINPUT, "rapid rate 0 mm/min is outside");
	WITH(peck, -2 * MM);
	refuse(&d, &o, PLENUM_EINPUT, "peck");
	WITH(park, (plenum_gcode_park)7);
	refuse(&d, &o, PLENUM_EINPUT, "unknown tool length, park or coolant");

	o = (plenum_gcode_options)PLENUM_GCODE_OPTIONS_INIT;
	/* a material without figures needs both speeds */
	snprintf(d.sheet.material, sizeof d.sheet.material, "oak");
	refuse(&d, &o, PLENUM_EINPUT, "has no default feeds and speeds");
	o.rpm = 2000;
	refuse(&d, &o, PLENUM_EINPUT, "has no default feeds and speeds");
	o.feed = 50 * MM / 60;
	CHECK_EQ_INT(plenum_gcode_plan_make(&p, &d, &o), 0);
	CHECK_EQ_INT(p.material, PLENUM_GCODE_MATERIAL_AUTO);
	plenum_gcode_plan_free(&p);
	snprintf(d.sheet.material, sizeof d.sheet.material, "polycarbonate");
	o = (plenum_gcode_options)PLENUM_GCODE_OPTIONS_INIT;

	/* a hole outside the sheet */
	plenum_design_add_hole(&d, 8, 0.2, 0.0, 32);
	refuse(&d, &o, PLENUM_EINPUT, "hole 8 at (200.000mm, 0.000mm) with drill #32 lies outside the");
	d.nholes--;
	/* an invalid design: two holes closer than the minimum spacing */
	plenum_design_add_hole(&d, 8, 0.005, 0.0, 32);
	refuse(&d, &o, PLENUM_EINVALID, "is invalid");
	d.nholes--;
	/* a drill outside the design's range is invalid too */
	plenum_design_add_hole(&d, 8, 0.02, 0.03, 50);
	refuse(&d, &o, PLENUM_EINVALID, "is invalid");
	d.nholes--;
	plenum_design_clear_holes(&d);
	refuse(&d, &o, PLENUM_EINPUT, "has no holes");
	plenum_design_free(&d);
#undef WITH
}

static int count(const char *hay, const char *needle)
{
	int n = 0;
	for (const char *s = hay; (s = strstr(s, needle)); s++)
		n++;
	return n;
}

static char *program(const plenum_design *d, const plenum_gcode_options *o)
{
	plenum_buf b = PLENUM_BUF_INIT;
	if (plenum_gcode_write(&b, d, o, NULL) < 0) {
		printf("#   %s\n", plenum_error_message());
		return strdup("");
	}
	return b.data;
}

static void TEST_linuxcnc_words(void)
{
	plenum_design d;
	small_design(&d);
	plenum_gcode_options o = PLENUM_GCODE_OPTIONS_INIT;
#define PLAIN(o)                                                               \
	do {                                                                   \
		(o).tool_length = PLENUM_GCODE_SAME_STICKOUT;                  \
		(o).peck = 0;                                                  \
		(o).exit_feed = 1;                                             \
		(o).coolant = PLENUM_GCODE_COOLANT_NONE;                       \
	} while (0)
	PLAIN(o);
	char *s = program(&d, &o);
	CHECK(!strncmp(s, "%\n", 2));
	CHECK(strlen(s) > 3 && !strcmp(s + strlen(s) - 3, "\n%\n"));
	CHECK_CONTAINS(s, "\nG17 G90 G94 G21\n");
	CHECK_CONTAINS(s, "\nT40 M6\nG43 H40\n(MSG, tool 40 in the spindle and Z0 set on the stock top with it? "
	                  "Cycle start drills, if not, stop, touch off and run the program again)\nM0\nS2232 M3\n");
	CHECK_CONTAINS(s, "\nM5\nG53 G0 Z-2\n(MSG, tool change: load tool 32, drill #32, 2.9464 mm, at the same "
	                  "stick-out as the first drill, Z0 stays)\nT32 M6\nG43 H32\nS1886 M3\n");
	CHECK_CONTAINS(s, "(tool changes: 2 in this program, at the park position)");
	CHECK_CONTAINS(s, "(job extent X -45 to 40, Y -40 to 45 mm: the hole centres)");
	CHECK_EQ_INT(count(s, "M0\n"), 1);
	CHECK_CONTAINS(s, "(T40: drill #40, 2.4892 mm = 0.0980 in, 3 holes, depth 4.4218 mm");
	CHECK_CONTAINS(s, "(T25: drill #25, 3.7973 mm = 0.1495 in, 1 hole,");
	CHECK_CONTAINS(s, "(dialect linuxcnc, units mm)");
	CHECK_CONTAINS(s, "(origin X0 Y0 at the sheet centre, Z0 on the stock top)");
	CHECK_CONTAINS(s, "stock thickness 3.175 mm");
	CHECK_CONTAINS(s, "(rapid path ");
	CHECK_EQ_INT(count(s, " G81 "), 3);
	CHECK_EQ_INT(count(s, "G98 G81"), 3);
	CHECK_EQ_INT(count(s, "\nG80\n"), 3);
	CHECK_EQ_INT(count(s, " M6\n"), 3);
	CHECK_EQ_INT(count(s, "G83"), 0);
	CHECK_CONTAINS(s, " R2 F56.7\n");
	CHECK_CONTAINS(s, "\nM5\nG53 G0 Z-2\nM2\n%\n");
	/* the start is safe: spindle off and up before the first move sideways */
	CHECK_CONTAINS(s, "\nG17 G90 G94 G21\nG40 G49 G80\nM5\nG53 G0 Z-2\n");
	/* the T40 holes as cycle lines: positions of holes 2, 5 and 7 */
	CHECK_CONTAINS(s, "X30 Y0");
	CHECK_CONTAINS(s, "X-40 Y-40");
	CHECK_CONTAINS(s, "X-45 Y45");
	free(s);
	o.peck = 1 * MM;
	s = program(&d, &o);
	CHECK_EQ_INT(count(s, "G98 G83"), 3);
	CHECK_CONTAINS(s, " Q1 F");
	CHECK_EQ_INT(count(s, "G81"), 0);
	free(s);
	/* inches */
	o = (plenum_gcode_options)PLENUM_GCODE_OPTIONS_INIT;
	PLAIN(o);
	o.units = PLENUM_GCODE_INCH;
	s = program(&d, &o);
	CHECK_CONTAINS(s, "\nG17 G90 G94 G20\n");
	CHECK_CONTAINS(s, "X1.1811 Y0");      /* 30 mm */
	CHECK_CONTAINS(s, " R0.07874 F2.232\n"); /* 2 mm, 56.7 mm/min */
	free(s);
	/* a name that would close a comment or open another is made harmless */
	snprintf(d.name, sizeof d.name, "evil) M2 (x; %%");
	o = (plenum_gcode_options)PLENUM_GCODE_OPTIONS_INIT;
	PLAIN(o);
	s = program(&d, &o);
	CHECK_CONTAINS(s, "(plenum " PLENUM_VERSION " gcode: design evil_ M2 _x_ _, 7 holes)");
	CHECK_EQ_INT(count(s, "M2"), 2);
	free(s);
	/* polycarbonate's defaults: pecks of one diameter, M8, half the feed
	 * from 0.5 mm above the far face (Z-2.675) to the bottom */
	o = (plenum_gcode_options)PLENUM_GCODE_OPTIONS_INIT;
	o.tool_length = PLENUM_GCODE_SAME_STICKOUT;
	s = program(&d, &o);
	CHECK_CONTAINS(s, "\nG99 G83 X30 Y0 Z-2.675 R2 Q2.4892 F56.7\nG0 Z-2.421\nG1 Z-4.4218 F28.3\nG0 Z5\n");
	CHECK_EQ_INT(count(s, "G99 G83"), 7);
	CHECK_EQ_INT(count(s, "\nS2232 M3\nG4 P2\nM8\n"), 1);
	CHECK_EQ_INT(count(s, "\nM5 M9\n"), 4);
	CHECK_EQ_INT(count(s, "G80"), 1); /* the G40 G49 G80 line: each hole ends in G1 */
	CHECK_CONTAINS(s, "(backing board: clamp the sheet flat on a sacrificial board, MDF or plywood, the "
	                  "drills go 1.6392 mm into it)");
	free(s);
	plenum_design_free(&d);
}

static void TEST_split_programs(void)
{
	plenum_design d;
	small_design(&d);
	plenum_gcode_options o = PLENUM_GCODE_OPTIONS_INIT;
	plenum_gcode_plan p;
	plenum_buf b = PLENUM_BUF_INIT;
	/* touch-off per drill: no one program of three drills */
	CHECK_EQ_INT(plenum_gcode_write(&b, &d, &o, NULL), PLENUM_EINPUT);
	CHECK_CONTAINS(plenum_error_message(), "3 drills with a touch-off each cannot be one program");
	CHECK_EQ_INT(b.len, 0);
	CHECK_EQ_INT(plenum_gcode_plan_make(&p, &d, &o), 0);
	CHECK_EQ_INT(p.nparts, 3);
	CHECK_EQ_INT(plenum_gcode_one_program(&p, &o), 0);
	o.dialect = PLENUM_GCODE_GRBL;
	CHECK_EQ_INT(plenum_gcode_one_program(&p, &o), 0);
	o.keep_m6 = 1;
	CHECK_EQ_INT(plenum_gcode_one_program(&p, &o), 1);
	o = (plenum_gcode_options)PLENUM_GCODE_OPTIONS_INIT;
	o.dialect = PLENUM_GCODE_GENERIC;
	CHECK_EQ_INT(plenum_gcode_one_program(&p, &o), 1);
	o.no_m6 = 1;
	CHECK_EQ_INT(plenum_gcode_one_program(&p, &o), 0);
	o = (plenum_gcode_options)PLENUM_GCODE_OPTIONS_INIT;
	o.tool_length = PLENUM_GCODE_SAME_STICKOUT;
	CHECK_EQ_INT(plenum_gcode_one_program(&p, &o), 1);
	plenum_gcode_plan_free(&p);

	static const char *const starts[] = {"(program 1 of 3: tool 40, drill #40, 2.4892 mm, template holes 1 to 3)",
	                                     "(program 2 of 3: tool 32, drill #32, 2.9464 mm, template holes 4 to 6)",
	                                     "(program 3 of 3: tool 25, drill #25, 3.7973 mm, template hole 7)"};
	int next_hole = 1;
	for (int dialect = 0; dialect < 3; dialect++)
		for (size_t k = 0; k < 3; k++) {
			o = (plenum_gcode_options)PLENUM_GCODE_OPTIONS_INIT;
			o.dialect = (plenum_gcode_dialect)dialect;
			plenum_buf part = PLENUM_BUF_INIT;
			CHECK_EQ_INT(plenum_gcode_write_part(&part, &d, &o, k, NULL), 0);
			const char *t = part.data ? part.data : "";
			if (dialect == PLENUM_GCODE_LINUXCNC)
				CHECK_CONTAINS(t, starts[k]);
			CHECK_CONTAINS(t, "Before it runs: load it and set Z0 on the stock top with it");
			/* one tool, loaded at the start; up before anything else moves */
			CHECK_EQ_INT(count(t, "\nT"), 1);
			CHECK_CONTAINS(t, "\nM5 M9\nG53 G0 Z-2\n");
			CHECK(strstr(t, "G53 G0 Z-2") < strstr(t, "G0 X"));
			const char *tail = dialect == PLENUM_GCODE_LINUXCNC ? "\nM5 M9\nG53 G0 Z-2\nM2\n%\n"
			                                                    : "\nM5 M9\nG53 G0 Z-2\nM2\n";
			CHECK(part.len >= strlen(tail) && !strcmp(t + part.len - strlen(tail), tail));
			CHECK_EQ_INT(count(t, " M6\n"), dialect == PLENUM_GCODE_GRBL ? 0 : 1);
			CHECK_EQ_INT(count(t, "M0\n"), dialect == PLENUM_GCODE_LINUXCNC ? 1 : 0);
			/* the holes' template numbers run on from part to part */
			if (dialect == 0)
				for (const char *h = t; (h = strstr(h, "hole ")); h++) {
					int num = 0;
					if (sscanf(h, "hole %d:", &num) == 1 && h[-1] == '(') {
						CHECK_EQ_INT(num, next_hole);
						next_hole++;
					}
				}
			plenum_buf_free(&part);
		}
	CHECK_EQ_INT(next_hole, 8);
	o = (plenum_gcode_options)PLENUM_GCODE_OPTIONS_INIT;
	CHECK_EQ_INT(plenum_gcode_write_part(&b, &d, &o, 3, NULL), PLENUM_EINPUT);
	CHECK_EQ_INT(b.len, 0);
	/* a spot drill pass is a program of its own, first, over every hole */
	o.spot = 0.5 * MM;
	CHECK_EQ_INT(plenum_gcode_plan_make(&p, &d, &o), 0);
	CHECK_EQ_INT(p.nparts, 4);
	CHECK_EQ_INT(p.tools[0].number, PLENUM_GCODE_SPOT_TOOL);
	CHECK_EQ_INT(p.tools[0].count, 7);
	CHECK_NEAR(p.tools[0].depth, 0.5 * MM, 1e-15);
	plenum_gcode_plan_free(&p);
	CHECK_EQ_INT(plenum_gcode_write_part(&b, &d, &o, 0, NULL), 0);
	CHECK_EQ_INT(count(b.data, "G98 G81 "), 1);
	CHECK_EQ_INT(count(b.data, "\nX"), 6);
	CHECK_CONTAINS(b.data, " Z-0.5 R2 F");
	plenum_buf_free(&b);
	plenum_design_free(&d);
}

/* The template numbers its holes by plenum_order_holes from the
 * sheet centre (src/make/template_layout.c); every program drills in that
 * order. */
static void TEST_order_independent_of_origin(void)
{
	plenum_design d;
	small_design(&d);
	size_t want[7];
	CHECK_EQ_INT(plenum_order_holes(want, &d, 0.0, 0.0), 0);
	for (int origin = 0; origin < 3; origin++) {
		plenum_gcode_options o = PLENUM_GCODE_OPTIONS_INIT;
		o.origin = (plenum_gcode_origin)origin;
		o.origin_x = 0.04;
		o.origin_y = -0.03;
		plenum_gcode_plan p;
		CHECK_EQ_INT(plenum_gcode_plan_make(&p, &d, &o), 0);
		CHECK_EQ_INT(p.nholes, 7);
		for (size_t k = 0; k < 7; k++)
			CHECK_MSG(p.order[k] == want[k], "origin %d: place %zu drills hole %zu, not %zu", origin, k,
			          p.order[k], want[k]);
		plenum_gcode_plan_free(&p);
	}
	plenum_design_free(&d);
}

static void TEST_tool_table(void)
{
	plenum_design d;
	small_design(&d);
	plenum_gcode_options o = PLENUM_GCODE_OPTIONS_INIT;
	plenum_gcode_plan p;
	plenum_buf b = PLENUM_BUF_INIT;
	CHECK_EQ_INT(plenum_gcode_plan_make(&p, &d, &o), 0);
	CHECK_EQ_INT(plenum_gcode_tool_table(&b, &p, &o), 0);
	CHECK_CONTAINS(b.data, "\nT40 P40 Z0 D2.4892 ;drill #40 0.0980 in 2.4892 mm\n"
	                       "T32 P32 Z0 D2.9464 ;drill #32 0.1160 in 2.9464 mm\n"
	                       "T25 P25 Z0 D3.7973 ;drill #25 0.1495 in 3.7973 mm\n");
	CHECK_EQ_INT(count(b.data, "\nT"), 3);
	plenum_buf_free(&b);
	o.units = PLENUM_GCODE_INCH;
	CHECK_EQ_INT(plenum_gcode_tool_table(&b, &p, &o), 0);
	CHECK_CONTAINS(b.data, "\nT40 P40 Z0 D0.098 ;drill #40");
	CHECK_CONTAINS(b.data, ";diameters in in, the program's units");
	plenum_buf_free(&b);
	plenum_gcode_plan_free(&p);
	plenum_design_free(&d);
}

static void count_warning(const char *message, void *payload)
{
	char *last = payload;
	snprintf(last, 512, "%s", message);
	last[511]++;
}

static void TEST_speed_warning(void)
{
	plenum_design d;
	small_design(&d);
	plenum_gcode_options o = PLENUM_GCODE_OPTIONS_INIT;
	char last[512] = "";
	o.warn = count_warning;
	o.payload = last;
	o.rpm = 12000;
	plenum_gcode_plan p;
	CHECK_EQ_INT(plenum_gcode_plan_make(&p, &d, &o), 0);
	/* pi x 2.4892 mm x 12000 = 93.84 m/min against 17.46: 5.38 times */
	CHECK_NEAR(p.speed_ratio_min, M_PI * 2.4892e-3 * 12000 / (M_PI * 0.125 * 0.0254 * 1750), 1e-9);
	CHECK_NEAR(p.speed_ratio_max, M_PI * 3.7973e-3 * 12000 / (M_PI * 0.125 * 0.0254 * 1750), 1e-9);
	CHECK_CONTAINS(last, "at 12000 rev/min drills #40-#25 (2.49-3.80 mm) cut at 93.8-143.2 m/min");
	CHECK_CONTAINS(last, "5.4-8.2 times the 17.46 m/min of polycarbonate");
	plenum_gcode_plan_free(&p);
	last[0] = '\0';
	o.rpm = 2000;
	CHECK_EQ_INT(plenum_gcode_plan_make(&p, &d, &o), 0);
	CHECK_STR(last, "");
	plenum_gcode_plan_free(&p);
	/* too slow warns too: 500 rev/min is a quarter of polycarbonate's speed */
	o.rpm = 500;
	CHECK_EQ_INT(plenum_gcode_plan_make(&p, &d, &o), 0);
	CHECK_CONTAINS(last, "the drill rubs instead of cutting");
	plenum_gcode_plan_free(&p);
	plenum_design_free(&d);
}

/* A tiny interpreter of the expanded dialects: G0/G1 X Y Z in G20 or G21,
 * T words; records where each feed below Z0 happens. */
typedef struct {
	double x, y, z; /* mm */
	int tool;
} plunge;

static size_t interpret(const char *s, plunge *out, size_t max)
{
	double x = 0, y = 0, z = 0, scale = 1;
	int tool = 0, motion = 0;
	size_t n = 0;
	int inhole = 0;
	for (const char *line = s; *line;) {
		const char *end = strchr(line, '\n');
		size_t len = end ? (size_t)(end - line) : strlen(line);
		char buf[256];
		snprintf(buf, sizeof buf, "%.*s", (int)(len < 255 ? len : 255), line);
		char *semi = strchr(buf, ';');
		if (semi)
			*semi = '\0';
		char *paren = strchr(buf, '(');
		if (paren)
			*paren = '\0';
		double nx = x, ny = y, nz = z;
		int moved = 0;
		for (char *p = buf; *p;) {
			char c = *p++;
			double v = strtod(p, &p);
			switch (c) {
			case 'G':
				if (v == 20) scale = 25.4;
				if (v == 21) scale = 1;
				if (v == 0 || v == 1) motion = (int)v;
				break;
			case 'T': tool = (int)v; break;
			case 'X': nx = v * scale; moved = 1; break;
			case 'Y': ny = v * scale; moved = 1; break;
			case 'Z': nz = v * scale; moved = 1; break;
			default: break;
			}
			while (*p == ' ')
				p++;
		}
		if (moved) {
			if (nx != x || ny != y)
				inhole = 0;
			if (motion == 1 && nz < 0) {
				if (!inhole && n < max) {
					out[n].x = nx;
					out[n].y = ny;
					out[n].z = nz;
					out[n].tool = tool;
					n++;
					inhole = 1;
				} else if (inhole && nz < out[n - 1].z) {
					out[n - 1].z = nz;
				}
			}
			x = nx;
			y = ny;
			z = nz;
		}
		line += len + (end ? 1 : 0);
	}
	return n;
}

static void check_plunges(const plenum_design *d, const plenum_gcode_options *o, double ox, double oy,
                          double tol)
{
	plunge pl[16];
	char *s = program(d, o);
	size_t n = interpret(s, pl, 16);
	CHECK_EQ_INT(n, d->nholes);
	for (size_t i = 0; i < d->nholes; i++) {
		const plenum_hole *h = &d->holes[i];
		int found = 0;
		for (size_t k = 0; k < n; k++)
			if (fabs(pl[k].x - (h->x - ox) * 1e3) <= tol && fabs(pl[k].y - (h->y - oy) * 1e3) <= tol) {
				found++;
				double depth = 0.125 * 25.4 + 0.3 * plenum_hole_diameter(h) * 1e3 + 0.5;
				CHECK_NEAR(pl[k].z, -depth, tol);
				CHECK_EQ_INT(pl[k].tool, h->drill);
			}
		CHECK_MSG(found == 1, "hole %d plunged %d times", h->id, found);
	}
	free(s);
}

static void TEST_expanded_dialects(void)
{
	plenum_design d;
	small_design(&d);
	plenum_gcode_options o = PLENUM_GCODE_OPTIONS_INIT;
	PLAIN(o);
	o.dialect = PLENUM_GCODE_GRBL;
	char *s = program(&d, &o);
	CHECK_EQ_INT(count(s, "G81"), 0);
	CHECK_EQ_INT(count(s, "G83"), 0);
	CHECK_EQ_INT(count(s, "M6"), 0);
	CHECK_EQ_INT(count(s, "%"), 0);
	CHECK_EQ_INT(count(s, "("), 0);
	CHECK_EQ_INT(count(s, "G43"), 0);
	CHECK_EQ_INT(count(s, "\nM0 ; load drill tool"), 2);
	/* the same stick-out: a pause to swap the drill, Z0 stays */
	CHECK_CONTAINS(s, "\nM5\nG53 G0 Z-2\n; tool change: load tool 32, drill #32, 2.9464 mm, at the same "
	                  "stick-out as the first drill, Z0 stays\nT32\nM0 ; load drill tool 32, drill #32, "
	                  "2.9464 mm, at the same stick-out as the first drill, then resume\n");
	CHECK(!strncmp(s, "; plenum", 8));
	CHECK_EQ_INT(count(s, "G1 Z"), 7);
	free(s);
	check_plunges(&d, &o, 0, 0, 1e-3);
	o.units = PLENUM_GCODE_INCH;
	check_plunges(&d, &o, 0, 0, 1e-3);
	o.origin = PLENUM_GCODE_ORIGIN_CORNER;
	check_plunges(&d, &o, -4.5 * 0.0254, -4.5 * 0.0254, 1e-3);
	o.units = PLENUM_GCODE_MM;
	o.origin = PLENUM_GCODE_ORIGIN_POINT;
	o.origin_x = -0.0123;
	o.origin_y = 0.0456;
	check_plunges(&d, &o, -0.0123, 0.0456, 1e-3);
	o.peck = 0.7 * MM;
	check_plunges(&d, &o, -0.0123, 0.0456, 1e-3);
	s = program(&d, &o);
	CHECK(count(s, "G1 Z") > 7 * 6);
	free(s);

	/* the defaults: pecks and the slow breakthrough, every plunge once */
	o = (plenum_gcode_options)PLENUM_GCODE_OPTIONS_INIT;
	o.dialect = PLENUM_GCODE_GRBL;
	o.tool_length = PLENUM_GCODE_SAME_STICKOUT;
	check_plunges(&d, &o, 0, 0, 1e-3);
	o.keep_m6 = 1;
	o.tool_length = PLENUM_GCODE_TOUCH_OFF;
	s = program(&d, &o);
	CHECK_EQ_INT(count(s, " M6\n"), 3);
	CHECK_EQ_INT(count(s, "M0"), 0);
	CHECK_CONTAINS(s, "\n; tool change: load tool 32, drill #32, 2.9464 mm, and set Z0 on the stock top "
	                  "with it\nT32 M6\n");
	free(s);

	o = (plenum_gcode_options)PLENUM_GCODE_OPTIONS_INIT;
	PLAIN(o);
	o.tool_length = PLENUM_GCODE_TOUCH_OFF;
	o.dialect = PLENUM_GCODE_GENERIC;
	s = program(&d, &o);
	CHECK_EQ_INT(count(s, "G81"), 0);
	CHECK_EQ_INT(count(s, "\nT40 M6\n"), 1);
	CHECK_EQ_INT(count(s, " M6\n"), 3);
	CHECK_EQ_INT(count(s, "M0"), 0);
	CHECK_EQ_INT(count(s, "G4 "), 0);
	free(s);
	check_plunges(&d, &o, 0, 0, 1e-3);
	o.no_m6 = 1;
	o.tool_length = PLENUM_GCODE_SAME_STICKOUT;
	s = program(&d, &o);
	CHECK_EQ_INT(count(s, "M6"), 0);
	CHECK_EQ_INT(count(s, "\nM0 (load drill tool"), 2);
	CHECK_EQ_INT(count(s, ", at the same stick-out as the first drill, then resume)\n"), 2);
	free(s);
	check_plunges(&d, &o, 0, 0, 1e-3);
	plenum_design_free(&d);
}

static void TEST_deterministic_and_random_designs(void)
{
	plenum_rng r;
	plenum_rng_seed(&r, 7);
	for (int k = 0; k < 5; k++) {
		plenum_design d;
		plenum_design_init(&d);
		size_t placed = 0;
		CHECK_EQ_INT(plenum_random_layout(&d, 20, &r, 100000, &placed), 0);
		CHECK_EQ_INT(placed, 20);
		plenum_gcode_options o = PLENUM_GCODE_OPTIONS_INIT;
		o.dialect = (plenum_gcode_dialect)(k % 3);
		o.tool_length = PLENUM_GCODE_SAME_STICKOUT;
		plenum_buf a = PLENUM_BUF_INIT, b = PLENUM_BUF_INIT;
		plenum_gcode_plan p;
		CHECK_EQ_INT(plenum_gcode_write(&a, &d, &o, &p), 0);
		CHECK_EQ_INT(plenum_gcode_write(&b, &d, &o, NULL), 0);
		CHECK(a.len == b.len && !memcmp(a.data, b.data, a.len));
		CHECK(is_permutation(p.order, p.nholes));
		CHECK(p.path_length <= p.nn_length + 1e-15);
		for (size_t t = 1; t < p.ntools; t++)
			CHECK(p.tools[t].diameter > p.tools[t - 1].diameter);
		plenum_gcode_plan_free(&p);
		plenum_buf_free(&a);
		plenum_buf_free(&b);
		plenum_design_free(&d);
	}
}

int main(void)
{
	RUN(TEST_ordering_never_longer);
	RUN(TEST_ordering_degenerate);
	RUN(TEST_enums);
	RUN(TEST_feed_parsing);
	RUN(TEST_cutting_data);
	RUN(TEST_plan_tools_and_depth);
	RUN(TEST_origins);
	RUN(TEST_refusals);
	RUN(TEST_linuxcnc_words);
	RUN(TEST_expanded_dialects);
	RUN(TEST_split_programs);
	RUN(TEST_order_independent_of_origin);
	RUN(TEST_tool_table);
	RUN(TEST_speed_warning);
	RUN(TEST_deterministic_and_random_designs);
	return HARNESS_END();
}
