/* tests/unit/test_random.c: random layouts (include/plenum/random.h), the
 * paper's Appendix II generator with its defects fixed: density uniform over
 * the area (chi-square over rings of equal area, and over sectors and grid
 * cells), the spacing always held, drills uniform, the same seed giving the
 * same layout, and an impossible count saying how many fitted. */
#include <stdint.h>
#include "harness.h"
#include "plenum.h"

#define PI 3.14159265358979323846
#define IN 0.0254

/* 0.999 quantiles of the chi-square distribution, by degrees of freedom
 * (the inverse of the regularised lower incomplete gamma function). */
#define CHI2_999_DF15 37.697
#define CHI2_999_DF19 43.820
#define CHI2_999_DF63 103.442

static double chi_square(const long *observed, int k, double expected)
{
	double x = 0;
	for (int i = 0; i < k; i++)
		x += (observed[i] - expected) * (observed[i] - expected) / expected;
	return x;
}

/* Counts of points (x, y) in K rings of equal area of a disc of radius R:
 * ring i holds R sqrt(i/K) <= r < R sqrt((i+1)/K), i.e. i = floor(K r^2/R^2). */
#define RINGS 20
#define SECTORS 16
static void ring_counts(const double *x, const double *y, size_t n, double R, long *rings,
                        long *sectors)
{
	memset(rings, 0, RINGS * sizeof *rings);
	memset(sectors, 0, SECTORS * sizeof *sectors);
	for (size_t i = 0; i < n; i++) {
		double u = (x[i] * x[i] + y[i] * y[i]) / (R * R);
		int k = (int)floor(u * RINGS);
		if (k >= RINGS)
			k = RINGS - 1;
		rings[k]++;
		double th = atan2(y[i], x[i]) + PI;
		int s = (int)floor(th / (2 * PI) * SECTORS);
		if (s >= SECTORS)
			s = SECTORS - 1;
		sectors[s]++;
	}
}

/* A disc design holding only #32, so that every centre lies in the same
 * disc of radius R - r, with a spacing too small to matter. */
static void disc_design(plenum_design *d)
{
	plenum_design_init_paper_simulation(d);
	plenum_drill_set_clear(&d->drills);
	plenum_drill_set_add(&d->drills, 32);
	d->min_spacing = 1e-6;
}

static void test_uniform_over_rings(void)
{
	const size_t n = 20000;
	double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y);
	long rings[RINGS], sectors[SECTORS];
	for (uint64_t seed = 1; seed <= 3; seed++) {
		plenum_design d;
		disc_design(&d);
		plenum_rng rng;
		plenum_rng_seed(&rng, seed);
		size_t placed = 0;
		CHECK_MSG(plenum_random_layout(&d, n, &rng, 0, &placed) == 0, "%s", plenum_error_message());
		CHECK_EQ_INT(placed, n);
		double R = d.region.radius - plenum_drill_diameter(32) / 2;
		for (size_t i = 0; i < d.nholes; i++) {
			x[i] = d.holes[i].x;
			y[i] = d.holes[i].y;
		}
		ring_counts(x, y, d.nholes, R, rings, sectors);
		double chi_r = chi_square(rings, RINGS, (double)n / RINGS);
		double chi_s = chi_square(sectors, SECTORS, (double)n / SECTORS);
		CHECK_MSG(chi_r < CHI2_999_DF19, "seed %llu: rings chi-square %.2f >= %.2f (19 df)",
		          (unsigned long long)seed, chi_r, CHI2_999_DF19);
		CHECK_MSG(chi_s < CHI2_999_DF15, "seed %llu: sectors chi-square %.2f >= %.2f (15 df)",
		          (unsigned long long)seed, chi_s, CHI2_999_DF15);
		plenum_design_free(&d);
	}

	/* The test has the power to see the paper's defect 6: a radius drawn
	 * uniform (not as sqrt of a uniform) crowds the centre. */
	plenum_rng rng;
	plenum_rng_seed(&rng, 1);
	for (size_t i = 0; i < n; i++) {
		double r = 0.25 * plenum_rng_uniform(&rng), th = 2 * PI * plenum_rng_uniform(&rng);
		x[i] = r * cos(th);
		y[i] = r * sin(th);
	}
	ring_counts(x, y, n, 0.25, rings, sectors);
	CHECK(chi_square(rings, RINGS, (double)n / RINGS) > 100 * CHI2_999_DF19);
	/* and uniform points over a disc 10 % too small: the outer rings empty */
	for (size_t i = 0; i < n; i++) {
		double r = 0.25 * sqrt(plenum_rng_uniform(&rng)), th = 2 * PI * plenum_rng_uniform(&rng);
		x[i] = r * cos(th) * 0.9;
		y[i] = r * sin(th) * 0.9;
	}
	ring_counts(x, y, n, 0.25, rings, sectors);
	CHECK(chi_square(rings, RINGS, (double)n / RINGS) > CHI2_999_DF19);
	free(x);
	free(y);
}

static void test_uniform_over_rectangle(void)
{
	/* The built device's patch with every drill #40-#25: within the square
	 * that the largest drill's centres can reach, the density is uniform
	 * for every drill, so an 8 x 8 grid over it sees equal counts. */
	const size_t n = 20000;
	plenum_design d;
	plenum_design_init(&d);
	d.min_spacing = 1e-6;
	plenum_rng rng;
	plenum_rng_seed(&rng, 42);
	CHECK_EQ_INT(plenum_random_layout(&d, n, &rng, 0, NULL), 0);
	double h = 2 * IN - plenum_drill_diameter(25) / 2;
	long cells[64] = {0}, drills[16] = {0};
	size_t inside = 0;
	for (size_t i = 0; i < d.nholes; i++) {
		const plenum_hole *p = &d.holes[i];
		drills[p->drill - 25]++;
		if (fabs(p->x) >= h || fabs(p->y) >= h)
			continue;
		int cx = (int)floor((p->x + h) / (2 * h) * 8), cy = (int)floor((p->y + h) / (2 * h) * 8);
		cells[cy * 8 + cx]++;
		inside++;
	}
	CHECK(inside > n * 9 / 10);
	double chi = chi_square(cells, 64, (double)inside / 64);
	CHECK_MSG(chi < CHI2_999_DF63, "grid chi-square %.2f >= %.2f (63 df)", chi, CHI2_999_DF63);
	/* drills uniform over the 16 sizes #40-#25 */
	chi = chi_square(drills, 16, (double)n / 16);
	CHECK_MSG(chi < CHI2_999_DF15, "drill chi-square %.2f >= %.2f (15 df)", chi, CHI2_999_DF15);
	plenum_design_free(&d);
}

/* Every rule of the layout, checked directly (all pairs) and through
 * plenum_design_validate. */
static void check_layout(const plenum_design *d, size_t count, const char *label)
{
	CHECK_EQ_INT(d->nholes, count);
	double s = d->min_spacing;
	for (size_t i = 0; i < d->nholes; i++) {
		const plenum_hole *a = &d->holes[i];
		CHECK_EQ_INT(a->id, (long long)i + 1);
		CHECK_MSG(plenum_drill_set_contains(&d->drills, a->drill), "%s: drill #%d", label, a->drill);
		CHECK_MSG(plenum_region_contains(&d->region, a->x, a->y, plenum_hole_diameter(a) / 2),
		          "%s: hole %d leaves the region", label, a->id);
		for (size_t j = i + 1; j < d->nholes; j++) {
			const plenum_hole *b = &d->holes[j];
			double dist = hypot(a->x - b->x, a->y - b->y);
			CHECK_MSG(dist >= s, "%s: holes %d and %d %.6g m apart, %.6g m needed", label, a->id,
			          b->id, dist, s);
		}
	}
	plenum_violations v = PLENUM_VIOLATIONS_INIT;
	CHECK_EQ_INT(plenum_design_validate(d, &v), 0);
	CHECK_MSG(v.count == 0, "%s: %s", label, v.count ? v.items[0].message : "");
	plenum_violations_free(&v);
}

static void test_spacing_always_held(void)
{
	size_t near_centre = 0;
	for (uint64_t seed = 0; seed < 300; seed++) {
		char label[64];
		plenum_design d;
		plenum_rng rng;
		/* the built device: 20 holes, 0.4 in apart, in the 4 in patch */
		plenum_design_init(&d);
		plenum_rng_seed(&rng, seed);
		snprintf(label, sizeof label, "default, seed %llu", (unsigned long long)seed);
		CHECK_MSG(plenum_random_layout(&d, 20, &rng, 0, NULL) == 0, "%s: %s", label,
		          plenum_error_message());
		check_layout(&d, 20, label);
		for (size_t i = 0; i < d.nholes; i++)
			near_centre += hypot(d.holes[i].x, d.holes[i].y) < d.min_spacing;
		plenum_design_free(&d);
	}
	/* the paper's defect 6 tested every hole against an unplaced slot at
	 * (0, 0), so none came within the spacing of the centre */
	CHECK_MSG(near_centre > 50, "only %zu holes within the spacing of the centre", near_centre);

	for (uint64_t seed = 0; seed < 40; seed++) {
		char label[64];
		plenum_design d;
		plenum_rng rng;
		/* crowded: 45 holes in the patch (a hexagonal lattice holds 105) */
		plenum_design_init(&d);
		plenum_rng_seed(&rng, seed);
		snprintf(label, sizeof label, "crowded, seed %llu", (unsigned long long)seed);
		CHECK_MSG(plenum_random_layout(&d, 45, &rng, 0, NULL) == 0, "%s: %s", label,
		          plenum_error_message());
		check_layout(&d, 45, label);
		plenum_design_free(&d);
		/* the paper's disc, 45 holes 0.05 m apart */
		plenum_design_init_paper_simulation(&d);
		plenum_rng_seed(&rng, seed);
		snprintf(label, sizeof label, "disc, seed %llu", (unsigned long long)seed);
		CHECK_MSG(plenum_random_layout(&d, 45, &rng, 0, NULL) == 0, "%s: %s", label,
		          plenum_error_message());
		check_layout(&d, 45, label);
		plenum_design_free(&d);
	}
}

/* Bit for bit the same holes (field by field: a struct has padding). */
static int same_holes(const plenum_design *a, const plenum_design *b)
{
	if (a->nholes != b->nholes)
		return 0;
	for (size_t i = 0; i < a->nholes; i++) {
		const plenum_hole *p = &a->holes[i], *q = &b->holes[i];
		if (p->id != q->id || p->drill != q->drill || memcmp(&p->x, &q->x, sizeof p->x) ||
		    memcmp(&p->y, &q->y, sizeof p->y))
			return 0;
	}
	return 1;
}

static void test_same_seed_same_layout(void)
{
	plenum_design a, b, c;
	plenum_rng ra, rb, rc;
	plenum_design_init(&a);
	plenum_design_init(&b);
	plenum_design_init(&c);
	plenum_rng_seed(&ra, 2026);
	plenum_rng_seed(&rb, 2026);
	plenum_rng_seed(&rc, 2027);
	CHECK_EQ_INT(plenum_random_layout(&a, 20, &ra, 0, NULL), 0);
	CHECK_EQ_INT(plenum_random_layout(&b, 20, &rb, 0, NULL), 0);
	CHECK_EQ_INT(plenum_random_layout(&c, 20, &rc, 0, NULL), 0);
	CHECK_EQ_INT(a.nholes, 20);
	CHECK_EQ_INT(b.nholes, 20);
	CHECK(same_holes(&a, &b));
	/* a different seed moves every hole */
	size_t same = 0;
	for (size_t i = 0; i < a.nholes && i < c.nholes; i++)
		same += a.holes[i].x == c.holes[i].x || a.holes[i].y == c.holes[i].y;
	CHECK_EQ_INT(same, 0);
	/* the layout replaces whatever holes the design had */
	plenum_design_add_hole(&b, 99, 0, 0, 30);
	plenum_rng_seed(&rb, 2026);
	CHECK_EQ_INT(plenum_random_layout(&b, 20, &rb, 0, NULL), 0);
	CHECK(same_holes(&a, &b));
	/* the same in written form, byte for byte */
	plenum_buf wa = PLENUM_BUF_INIT, wb = PLENUM_BUF_INIT;
	CHECK_EQ_INT(plenum_design_write_xml(&a, &wa), 0);
	CHECK_EQ_INT(plenum_design_write_xml(&b, &wb), 0);
	CHECK(wa.len == wb.len && !memcmp(wa.data, wb.data, wa.len));
	plenum_buf_free(&wa);
	plenum_buf_free(&wb);
	plenum_design_free(&a);
	plenum_design_free(&b);
	plenum_design_free(&c);
	/* the generator itself: the same seed, the same numbers; streams differ */
	plenum_rng x, y;
	plenum_rng_seed(&x, 5);
	plenum_rng_seed(&y, 5);
	for (int i = 0; i < 1000; i++)
		CHECK(plenum_rng_next(&x) == plenum_rng_next(&y));
	plenum_rng_seed_stream(&x, 5, 0);
	plenum_rng_seed_stream(&y, 5, 1);
	CHECK(plenum_rng_next(&x) != plenum_rng_next(&y));
}

static void test_impossible_count(void)
{
	plenum_design d;
	plenum_rng rng;
	size_t placed = 12345;
	plenum_design_init(&d);
	plenum_rng_seed(&rng, 1);
	size_t upper;
	plenum_design_capacity(&d, &upper, NULL);
	CHECK(upper < 1000);
	plenum_error_clear();
	CHECK_EQ_INT(plenum_random_layout(&d, 1000, &rng, 0, &placed), PLENUM_EINPUT);
	CHECK(placed > 20 && placed <= upper);
	CHECK_EQ_INT(d.nholes, placed);
	char want[64];
	snprintf(want, sizeof want, "only %zu of 1000 holes", placed);
	CHECK_CONTAINS(plenum_error_message(), want);
	CHECK_CONTAINS(plenum_error_message(), "0.400 in");
	/* the holes that fitted are kept and valid */
	check_layout(&d, placed, "the holes that fitted");
	/* too few attempts for an easy count */
	plenum_rng_seed(&rng, 1);
	CHECK_EQ_INT(plenum_random_layout(&d, 20, &rng, 5, &placed), PLENUM_EINPUT);
	CHECK(placed <= 5);
	CHECK_CONTAINS(plenum_error_message(), "5 attempts");
	/* no holes at all is a layout too */
	CHECK_EQ_INT(plenum_random_layout(&d, 0, &rng, 0, &placed), 0);
	CHECK_EQ_INT(placed, 0);
	CHECK_EQ_INT(d.nholes, 0);
	/* more than the limit, a region without area, a drill range off the table */
	CHECK_EQ_INT(plenum_random_layout(&d, (size_t)PLENUM_HOLES_MAX + 1, &rng, 0, &placed),
	             PLENUM_EINPUT);
	d.region.width = 0;
	CHECK_EQ_INT(plenum_random_layout(&d, 3, &rng, 0, &placed), PLENUM_EINPUT);
	CHECK_CONTAINS(plenum_error_message(), "no area");
	plenum_design_free(&d);
	plenum_design_init(&d);
	d.drills.code[15] = 90; /* a list filled by hand, not through drill.h */
	CHECK_EQ_INT(plenum_random_layout(&d, 3, &rng, 0, &placed), PLENUM_EINPUT);
	CHECK_CONTAINS(plenum_error_message(), "code 90");
	/* a spacing that is no length is refused, not used (UBSan watches) */
	const double bad[] = {INFINITY, NAN, -0.001};
	for (int i = 0; i < 3; i++) {
		plenum_design_free(&d);
		plenum_design_init(&d);
		d.min_spacing = bad[i];
		CHECK_EQ_INT(plenum_random_layout(&d, 3, &rng, 0, &placed), PLENUM_EINPUT);
		CHECK_CONTAINS(plenum_error_message(), "spacing");
		CHECK_EQ_INT(d.nholes, 0);
	}
	/* absurd but finite sizes still give an answer */
	plenum_design_free(&d);
	plenum_design_init(&d);
	d.region.width = d.region.height = 1e300;
	d.min_spacing = 1e-300;
	CHECK_EQ_INT(plenum_random_layout(&d, 5, &rng, 0, &placed), 0);
	CHECK_EQ_INT(placed, 5);
	/* a region smaller than every allowed drill fits nothing */
	plenum_design_free(&d);
	plenum_design_init(&d);
	d.region.width = d.region.height = 0.001;
	CHECK_EQ_INT(plenum_random_layout(&d, 1, &rng, 1000, &placed), PLENUM_EINPUT);
	CHECK_EQ_INT(placed, 0);
	CHECK_CONTAINS(plenum_error_message(), "only 0 of 1 holes");
	plenum_design_free(&d);
}

int main(void)
{
	RUN(test_uniform_over_rings);
	RUN(test_uniform_over_rectangle);
	RUN(test_spacing_always_held);
	RUN(test_same_seed_same_layout);
	RUN(test_impossible_count);
	return HARNESS_END();
}
