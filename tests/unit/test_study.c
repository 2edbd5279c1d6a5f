/* tests/unit/test_study.c: the study's spec and seeds (study.h): cells in
 * order with their designs, seeds that follow a cell's values rather than
 * its place on the axes, fingerprints that change with what a cell depends
 * on, task results that are the same bytes on any thread count, records
 * that read back, the quantiles of the summary, and the named initialisers. */
#include "harness.h"
#include "plenum.h"
#include "study/study_internal.h"

static const char *spec_a =
	"<?xml version=\"1.0\"?>\n"
	"<study xmlns=\"urn:plenum:study:1\" name=\"a\" seed=\"9\">\n"
	"  <base design=\"designs/default.xml\"/>\n"
	"  <axes><holes values=\"6 10\"/><drills values=\"#40 #30-#25\"/>"
	"<supply values=\"102500Pa 3cfm\"/></axes>\n"
	"  <cell random=\"2\" seeds=\"1\" evaluations=\"4\"/>\n"
	"  <evaluation releases=\"3\" duration=\"10s\"/>\n"
	"</study>\n";
/* The same values, the hole counts in another order, one more value. */
static const char *spec_b =
	"<?xml version=\"1.0\"?>\n"
	"<study xmlns=\"urn:plenum:study:1\" name=\"b\" seed=\"9\">\n"
	"  <base design=\"designs/default.xml\"/>\n"
	"  <axes><holes values=\"10 8 6\"/><drills values=\"#30-#25 #40\"/>"
	"<supply values=\"3cfm 102500Pa\"/></axes>\n"
	"  <cell random=\"2\" seeds=\"1\" evaluations=\"4\"/>\n"
	"  <evaluation releases=\"3\" duration=\"10s\"/>\n"
	"</study>\n";

static plenum_study *parse(const char *text)
{
	plenum_study *s = NULL;
	if (plenum_study_parse(&s, text, strlen(text), "spec", ".", NULL) < 0)
		printf("#   %s\n", plenum_error_message());
	return s;
}

static void test_cells_and_designs(void)
{
	plenum_study *s = parse(spec_a);
	CHECK(s != NULL);
	if (!s)
		return;
	CHECK_EQ_INT(plenum_study_cell_count(s), 8);
	CHECK_EQ_INT(plenum_study_task_count(s), 3);
	char name[512];
	/* The last axis varies fastest. */
	CHECK_STR(plenum_study_cell_name(s, 0, name, sizeof name), "holes-6_drills-40_supply-102500Pa");
	CHECK_STR(plenum_study_cell_name(s, 1, name, sizeof name), "holes-6_drills-40_supply-3cfm");
	CHECK_STR(plenum_study_cell_name(s, 7, name, sizeof name), "holes-10_drills-30-25_supply-3cfm");
	CHECK_EQ_INT(plenum_study_cell_find(s, "holes-10_drills-30-25_supply-3cfm"), 7);
	CHECK_EQ_INT(plenum_study_cell_find(s, "holes-11"), -1);
	plenum_design d;
	CHECK_EQ_INT(plenum_study_cell_design(&d, s, 7), 0);
	CHECK_EQ_INT(d.nholes, 0);
	CHECK_EQ_INT(d.drills.count, 6); /* #30 to #25 */
	CHECK_EQ_INT(d.drills.code[0], 25);
	CHECK_EQ_INT(d.drills.code[5], 30);
	CHECK_EQ_INT(d.air.supply, PLENUM_SUPPLY_FLOW);
	CHECK_NEAR(d.air.flow, 3 * 0.3048 * 0.3048 * 0.3048 / 60, 1e-12);
	CHECK_EQ_INT(plenum_study_cell_holes(s, 7), 10);
	plenum_design_free(&d);
	CHECK_EQ_INT(plenum_study_cell_design(&d, s, 0), 0);
	CHECK_EQ_INT(d.air.supply, PLENUM_SUPPLY_PRESSURE);
	CHECK_NEAR(d.air.plenum_pressure, 102500, 0);
	CHECK_EQ_INT(d.drills.count, 1);
	CHECK_EQ_INT(d.drills.code[0], 40);
	plenum_design_free(&d);
	plenum_study_free(s);
}

static void test_seeds_follow_values(void)
{
	plenum_study *a = parse(spec_a), *b = parse(spec_b);
	CHECK(a && b);
	if (!a || !b) {
		plenum_study_free(a);
		plenum_study_free(b);
		return;
	}
	char name[512];
	int matched = 0;
	/* Every cell of a is a cell of b, at another index, with the same seeds
	 * and fingerprint: a cell can be recomputed in any study that has it. */
	for (size_t c = 0; c < plenum_study_cell_count(a); c++) {
		long k = plenum_study_cell_find(b, plenum_study_cell_name(a, c, name, sizeof name));
		CHECK(k >= 0);
		if (k < 0)
			continue;
		matched++;
		CHECK(plenum_study_cell_seed(a, c) == plenum_study_cell_seed(b, (size_t)k));
		CHECK(plenum_study_task_seed(a, c, 2) == plenum_study_task_seed(b, (size_t)k, 2));
		CHECK(plenum_study_cell_fingerprint(a, c) == plenum_study_cell_fingerprint(b, (size_t)k));
	}
	CHECK_EQ_INT(matched, 8);
	/* Different cells and tasks have different seeds. */
	for (size_t c = 0; c < plenum_study_cell_count(b); c++)
		for (size_t e = c + 1; e < plenum_study_cell_count(b); e++)
			CHECK(plenum_study_cell_seed(b, c) != plenum_study_cell_seed(b, e));
	CHECK(plenum_study_task_seed(a, 0, 0) != plenum_study_task_seed(a, 0, 1));
	CHECK(plenum_study_task_seed(a, 0, 1) != plenum_study_task_seed(a, 0, 2));
	plenum_study_free(a);
	plenum_study_free(b);
}

static void test_fingerprint_changes(void)
{
	plenum_study *a = parse(spec_a);
	char other[2048];
	CHECK(a != NULL);
	if (!a)
		return;
	/* Another budget, release count or study seed is another cell. */
	static const char *const from[] = {"evaluations=\"4\"", "releases=\"3\"", "seed=\"9\""};
	static const char *const to[] = {"evaluations=\"5\"", "releases=\"4\"", "seed=\"8\""};
	for (int k = 0; k < 3; k++) {
		const char *p = strstr(spec_a, from[k]);
		CHECK(p != NULL);
		if (!p)
			continue;
		snprintf(other, sizeof other, "%.*s%s%s", (int)(p - spec_a), spec_a, to[k], p + strlen(from[k]));
		plenum_study *b = parse(other);
		CHECK(b != NULL);
		if (b)
			CHECK(plenum_study_cell_fingerprint(a, 3) != plenum_study_cell_fingerprint(b, 3));
		plenum_study_free(b);
	}
	plenum_study_free(a);
}

static void test_tasks_same_bytes_any_threads(void)
{
	plenum_study *s = parse(spec_a);
	CHECK(s != NULL);
	if (!s)
		return;
	for (unsigned t = 0; t < plenum_study_task_count(s); t++) {
		plenum_buf one = PLENUM_BUF_INIT, two = PLENUM_BUF_INIT;
		plenum_study_task_options o = PLENUM_STUDY_TASK_OPTIONS_INIT;
		long evals = 0;
		o.threads = 1;
		o.evaluations = &evals;
		CHECK_EQ_INT(plenum_study_task_run(&one, s, 2, t, &o), 0);
		o.threads = 2;
		CHECK_EQ_INT(plenum_study_task_run(&two, s, 2, t, &o), 0);
		CHECK(one.len == two.len && one.len > 0 && !memcmp(one.data, two.data, one.len));
		/* The record reads back: cell, task, a row, and a design for an
		 * optimisation only. */
		size_t c, rl, xl, used;
		unsigned task;
		const char *row, *xml;
		CHECK_EQ_INT(plenum_study_record_parse_(one.data, one.len, &c, &task, &row, &rl, &xml, &xl,
		                                        &used), 0);
		CHECK_EQ_INT(c, 2);
		CHECK_EQ_INT(task, t);
		CHECK_EQ_INT(used, one.len);
		plenum_study_row_ r;
		CHECK_EQ_INT(plenum_study_row_parse_(&r, row, rl), 0);
		CHECK_EQ_INT(r.optimised, t >= 2);
		CHECK_EQ_INT(r.ok, 1);
		CHECK(r.j >= 0 && r.j <= 1);
		CHECK_EQ_INT(r.evaluations, t >= 2 ? 4 + 2 : 1);
		CHECK_EQ_INT(evals, 2 * r.evaluations);
		CHECK_EQ_INT(xl > 0, t >= 2);
		/* Cut short, it is refused. */
		CHECK_EQ_INT(plenum_study_record_parse_(one.data, one.len - 1, &c, &task, &row, &rl, &xml,
		                                        &xl, &used), PLENUM_EINPUT);
		plenum_buf_free(&one);
		plenum_buf_free(&two);
	}
	/* A stopped task is dropped, not recorded. */
	plenum_buf out = PLENUM_BUF_INIT;
	volatile int stop = 1;
	plenum_study_task_options o = PLENUM_STUDY_TASK_OPTIONS_INIT;
	o.stop = &stop;
	CHECK_EQ_INT(plenum_study_task_run(&out, s, 0, 2, &o), PLENUM_ESTOPPED);
	CHECK_EQ_INT(out.len, 0);
	CHECK_EQ_INT(plenum_study_task_run(&out, s, 8, 0, NULL), PLENUM_EINPUT);
	plenum_buf_free(&out);
	plenum_study_free(s);
}

static void test_unplaceable_cell(void)
{
	/* 60 holes cannot keep 1 in apart in a 4 in patch: the tasks say so
	 * instead of failing the study. */
	const char *text = "<study xmlns=\"urn:plenum:study:1\"><base design=\"designs/default.xml\"/>"
	                   "<axes><holes values=\"60\"/><min-spacing values=\"1in\"/></axes>"
	                   "<cell random=\"1\" seeds=\"1\" evaluations=\"3\"/></study>";
	plenum_study *s = parse(text);
	CHECK(s != NULL);
	if (!s)
		return;
	for (unsigned t = 0; t < 2; t++) {
		plenum_buf out = PLENUM_BUF_INIT;
		CHECK_EQ_INT(plenum_study_task_run(&out, s, 0, t, NULL), 0);
		CHECK_CONTAINS(out.data, "\tunplaced\t");
		plenum_buf_free(&out);
	}
	plenum_study_free(s);
}

static void test_quantiles(void)
{
	double v[5] = {0.1, 0.2, 0.4, 0.8, 1.0};
	CHECK_NEAR(plenum_study_quantile_(v, 5, 0), 0.1, 0);
	CHECK_NEAR(plenum_study_quantile_(v, 5, 0.5), 0.4, 0);
	CHECK_NEAR(plenum_study_quantile_(v, 5, 0.25), 0.2, 0);
	CHECK_NEAR(plenum_study_quantile_(v, 5, 1), 1.0, 0);
	CHECK_NEAR(plenum_study_quantile_(v, 4, 0.5), 0.3, 1e-15);
	CHECK_NEAR(plenum_study_quantile_(v, 4, 0.25), 0.175, 1e-15);
	CHECK(isnan(plenum_study_quantile_(v, 0, 0.5)));
}

static void test_named_initialisers(void)
{
	plenum_study_run_options a = PLENUM_STUDY_RUN_OPTIONS_INIT;
	CHECK(a.threads == 0 && a.transport == NULL && a.only == NULL && a.stop == NULL &&
	      a.progress == NULL && a.payload == NULL);
	plenum_study_task_options c = PLENUM_STUDY_TASK_OPTIONS_INIT;
	CHECK(c.threads == 0 && c.stop == NULL && c.evaluations == NULL);
	plenum_study_load_options d = PLENUM_STUDY_LOAD_OPTIONS_INIT;
	CHECK(d.base == NULL);
	plenum_study_axis ax;
	for (int k = 0; k < PLENUM_STUDY_AXES; k++) {
		CHECK_EQ_INT(plenum_study_axis_from_string(&ax, plenum_study_axis_to_string((plenum_study_axis)k)), 0);
		CHECK_EQ_INT(ax, k);
	}
	CHECK_EQ_INT(plenum_study_axis_from_string(&ax, "colour"), PLENUM_EINPUT);
}

int main(void)
{
	RUN(test_cells_and_designs);
	RUN(test_seeds_follow_values);
	RUN(test_fingerprint_changes);
	RUN(test_tasks_same_bytes_any_threads);
	RUN(test_unplaceable_cell);
	RUN(test_quantiles);
	RUN(test_named_initialisers);
	return HARNESS_END();
}
