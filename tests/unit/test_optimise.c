/* tests/unit/test_optimise.c: the optimiser of optimise.h on tiny budgets
 * (few releases, short durations): valid results, provenance, the same
 * bytes for the same seed on 1 and 2 threads, every algorithm, candidates
 * that break a rule never simulated, stop and resume, impossible counts. */
#include <time.h>
#include "harness.h"
#include "plenum.h"

static plenum_opt_options tiny(plenum_opt_algorithm a, long evals)
{
	plenum_opt_options oo = PLENUM_OPT_OPTIONS_INIT;
	oo.algorithm = a;
	oo.evaluations = evals;
	oo.eval.releases = 3;
	oo.eval.duration = 10.0;
	oo.eval.threads = 1;
	return oo;
}

static int load(plenum_design *d, const char *path)
{
	int rc = plenum_design_load(d, path, NULL);
	CHECK_MSG(rc == 0, "%s: %s", path, plenum_error_message());
	return rc;
}

static size_t violations(const plenum_design *d)
{
	plenum_violations v = PLENUM_VIOLATIONS_INIT;
	size_t n = 99;
	if (plenum_design_validate(d, &v) == 0)
		n = v.count;
	plenum_violations_free(&v);
	return n;
}

/* Runs oo on design d; fills best (caller frees) and res. */
static int optimise(plenum_design *best, plenum_opt_result *res, const plenum_design *d,
                    const plenum_opt_options *oo)
{
	plenum_optimiser *o = NULL;
	int rc = plenum_optimiser_new(&o, d, oo);
	plenum_design_init(best);
	if (rc == 0)
		rc = plenum_optimiser_run(o);
	if (rc == 0) {
		plenum_design_free(best);
		rc = plenum_optimiser_best(best, o);
		plenum_optimiser_result(res, o);
	}
	CHECK_MSG(rc == 0, "%s", plenum_error_message());
	plenum_optimiser_free(o);
	return rc;
}

static char *xml_of(const plenum_design *d)
{
	plenum_buf b = PLENUM_BUF_INIT;
	if (plenum_design_write_xml(d, &b) < 0) {
		plenum_buf_free(&b);
		return NULL;
	}
	return b.data;
}

static void test_names(void)
{
	for (int a = 0; a < PLENUM_OPT_ALGORITHMS; a++) {
		plenum_opt_algorithm back;
		const char *s = plenum_opt_algorithm_to_string((plenum_opt_algorithm)a);
		CHECK(plenum_opt_algorithm_from_string(&back, s) == 0);
		CHECK_EQ_INT(back, a);
		CHECK(strlen(plenum_opt_algorithm_describe((plenum_opt_algorithm)a)) > 10);
	}
	plenum_opt_algorithm a;
	CHECK(plenum_opt_algorithm_from_string(&a, "CRS2_LM") == 0 && a == PLENUM_OPT_CRS2_LM);
	CHECK(plenum_opt_algorithm_from_string(&a, "MLSL-LDS") == 0 && a == PLENUM_OPT_MLSL_LDS);
	CHECK(plenum_opt_algorithm_from_string(&a, "nelder") == PLENUM_EINPUT);
	CHECK_CONTAINS(plenum_error_message(), "sbplx");
	CHECK(plenum_opt_algorithm_from_string(&a, "sbplxx") == PLENUM_EINPUT);
	CHECK(plenum_opt_algorithm_is_local(PLENUM_OPT_BOBYQA));
	CHECK(!plenum_opt_algorithm_is_local(PLENUM_OPT_ESCH));
	CHECK(!plenum_opt_algorithm_is_local(PLENUM_OPT_RANDOM));
	CHECK_STR(plenum_opt_stop_to_string(PLENUM_OPT_STOP_REQUESTED), "requested");
}

/* A progress callback that checks every candidate keeps the rules, counts
 * the calls and stops after stop_after evaluations (0: never). */
typedef struct {
	long calls, bad, last_eval, stop_after;
	double first_j, best_seen;
	plenum_optimiser *o;
} watch;

static int watcher(const plenum_opt_progress *p, void *payload)
{
	watch *w = payload;
	if (w->calls == 0)
		w->first_j = p->j;
	w->calls++;
	if (violations(p->candidate) || violations(p->best))
		w->bad++;
	if (p->evaluations != w->last_eval + 1)
		w->bad++;
	w->last_eval = p->evaluations;
	if (p->best_j < w->best_seen || p->best_j < p->j)
		w->bad++;
	w->best_seen = p->best_j;
	if (w->stop_after && p->evaluations >= w->stop_after && w->o)
		plenum_optimiser_stop(w->o);
	return 0;
}

static void test_short_run_valid(void)
{
	plenum_design d, best;
	plenum_opt_result res;
	if (load(&d, "designs/default-regulated.xml"))
		return;
	plenum_opt_options oo = tiny(PLENUM_OPT_DEFAULT, 16);
	watch w = {0, 0, 0, 0, 0, -1, NULL};
	oo.progress = watcher;
	oo.payload = &w;
	if (optimise(&best, &res, &d, &oo) == 0) {
		CHECK_EQ_INT(violations(&best), 0);
		CHECK_EQ_INT(best.nholes, 20);
		CHECK_EQ_INT(res.evaluations, 16);
		CHECK_EQ_INT(w.calls, 16);
		CHECK_EQ_INT(w.bad, 0);
		CHECK_EQ_INT(res.stop, PLENUM_OPT_STOP_BUDGET);
		/* The start is the first evaluation, so the best is never worse. */
		CHECK(res.j_in_sample >= w.first_j);
		CHECK(res.j_in_sample >= 0 && res.j_in_sample <= 1);
		CHECK(res.j_held_out >= 0 && res.j_held_out <= 1);
		const plenum_provenance *p = &best.provenance;
		CHECK(p->present);
		CHECK_STR(p->algorithm, plenum_opt_algorithm_to_string(PLENUM_OPT_DEFAULT));
		CHECK_STR(p->version, PLENUM_VERSION);
		CHECK_EQ_INT(p->evaluations, 16);
		CHECK_EQ_INT(p->seed, 1);
		CHECK_EQ_INT(p->releases, 3);
		CHECK_NEAR(p->duration, 10.0, 0);
		CHECK_NEAR(p->j_in_sample, res.j_in_sample, 0);
		CHECK_NEAR(p->j_held_out, res.j_held_out, 0);
		/* Both J values are what evaluate gives on the two release sets. */
		plenum_eval_result r;
		plenum_eval_options eo = oo.eval;
		CHECK(plenum_evaluate(&r, &best, &eo) == 0);
		CHECK_NEAR(r.objective, res.j_in_sample, 0);
		eo.stream = 1;
		CHECK(plenum_evaluate(&r, &best, &eo) == 0);
		CHECK_NEAR(r.objective, res.j_held_out, 0);
		/* Every drill is one of the design's allowed drills. */
		for (size_t i = 0; i < best.nholes; i++)
			CHECK(best.holes[i].drill >= 25 && best.holes[i].drill <= 40);
	}
	plenum_design_free(&best);
	plenum_design_free(&d);
}

static void test_same_seed_same_bytes(void)
{
	plenum_design d, b1, b2, b3;
	plenum_opt_result r1, r2, r3;
	if (load(&d, "designs/default.xml"))
		return;
	plenum_opt_options oo = tiny(PLENUM_OPT_ESCH, 14);
	oo.seed = 7;
	optimise(&b1, &r1, &d, &oo);
	oo.eval.threads = 2;
	optimise(&b2, &r2, &d, &oo);
	oo.seed = 8;
	optimise(&b3, &r3, &d, &oo);
	char *x1 = xml_of(&b1), *x2 = xml_of(&b2), *x3 = xml_of(&b3);
	CHECK(x1 && x2 && x3);
	if (x1 && x2 && x3) {
		CHECK_MSG(!strcmp(x1, x2), "seed 7 differs between 1 and 2 threads");
		CHECK_MSG(strcmp(x1, x3), "seeds 7 and 8 gave the same design");
	}
	free(x1);
	free(x2);
	free(x3);
	plenum_design_free(&b1);
	plenum_design_free(&b2);
	plenum_design_free(&b3);
	plenum_design_free(&d);
}

static void test_every_algorithm(void)
{
	plenum_design d;
	if (load(&d, "designs/default-regulated.xml"))
		return;
	for (int a = 0; a < PLENUM_OPT_ALGORITHMS; a++) {
		plenum_design best;
		plenum_opt_result res;
		plenum_opt_options oo = tiny((plenum_opt_algorithm)a, 12);
		oo.eval.releases = 2;
		watch w = {0, 0, 0, 0, 0, -1, NULL};
		oo.progress = watcher;
		oo.payload = &w;
		if (optimise(&best, &res, &d, &oo) == 0) {
			CHECK_MSG(violations(&best) == 0, "%s", plenum_opt_algorithm_to_string(a));
			CHECK_MSG(res.evaluations == 12 && w.calls == 12, "%s: %ld evaluations",
			          plenum_opt_algorithm_to_string(a), res.evaluations);
			CHECK_MSG(w.bad == 0, "%s: a candidate broke a rule", plenum_opt_algorithm_to_string(a));
			CHECK_STR(best.provenance.algorithm, plenum_opt_algorithm_to_string(a));
		}
		plenum_design_free(&best);
	}
	plenum_design_free(&d);
}

/* ISRES and COBYLA see the spacing as a constraint: they propose layouts
 * that break it, which are rejected without a simulation. */
static void test_rejected_cost_nothing(void)
{
	plenum_design d, best;
	plenum_opt_result res;
	if (load(&d, "designs/default-regulated.xml"))
		return;
	plenum_opt_options oo = tiny(PLENUM_OPT_ISRES, 10);
	oo.eval.releases = 1;
	oo.polish_fraction = 0;
	watch w = {0, 0, 0, 0, 0, -1, NULL};
	oo.progress = watcher;
	oo.payload = &w;
	if (optimise(&best, &res, &d, &oo) == 0) {
		CHECK_MSG(res.rejected > 100, "%ld rejected", res.rejected);
		CHECK_EQ_INT(w.calls, 10);
		CHECK_EQ_INT(w.bad, 0);
	}
	plenum_design_free(&best);
	plenum_design_free(&d);
}

static void test_disc_region(void)
{
	plenum_design d;
	if (load(&d, "designs/paper-simulation.xml"))
		return;
	plenum_opt_algorithm algs[] = {PLENUM_OPT_ISRES, PLENUM_OPT_COBYLA, PLENUM_OPT_CRS2_LM};
	for (int k = 0; k < 3; k++) {
		plenum_design best;
		plenum_opt_result res;
		plenum_opt_options oo = tiny(algs[k], 10);
		oo.count = 12;
		oo.eval.releases = 2;
		watch w = {0, 0, 0, 0, 0, -1, NULL};
		oo.progress = watcher;
		oo.payload = &w;
		if (optimise(&best, &res, &d, &oo) == 0) {
			CHECK_EQ_INT(best.nholes, 12);
			CHECK_EQ_INT(violations(&best), 0);
			CHECK_EQ_INT(w.bad, 0);
			CHECK(res.start_random);
		}
		plenum_design_free(&best);
	}
	plenum_design_free(&d);
}

static void test_stop_and_resume(void)
{
	plenum_design d, best, again;
	plenum_opt_result res;
	plenum_optimiser *o = NULL;
	if (load(&d, "designs/default-regulated.xml"))
		return;
	plenum_opt_options oo = tiny(PLENUM_OPT_SBPLX, 1000);
	watch w = {0, 0, 0, 5, 0, -1, NULL};
	oo.progress = watcher;
	oo.payload = &w;
	plenum_design_init(&best);
	plenum_design_init(&again);
	CHECK(plenum_optimiser_new(&o, &d, &oo) == 0);
	if (!o)
		goto done;
	w.o = o;
	CHECK(plenum_optimiser_run(o) == 0);
	plenum_optimiser_result(&res, o);
	CHECK_EQ_INT(res.stop, PLENUM_OPT_STOP_REQUESTED);
	CHECK_EQ_INT(res.evaluations, 5);
	CHECK(isfinite(res.j_held_out));
	plenum_design_free(&best);
	CHECK(plenum_optimiser_best(&best, o) == 0);
	CHECK_EQ_INT(violations(&best), 0);
	CHECK_EQ_INT(best.provenance.evaluations, 5);
	/* Resume: the stopped design is the start and its count carries on. */
	plenum_opt_options ro = tiny(PLENUM_OPT_SBPLX, 9);
	watch w2 = {0, 0, 5, 0, 0, -1, NULL};
	ro.evaluations_done = best.provenance.evaluations;
	ro.progress = watcher;
	ro.payload = &w2;
	plenum_design_free(&again);
	if (optimise(&again, &res, &best, &ro) == 0) {
		CHECK_EQ_INT(res.evaluations, 9);
		CHECK_EQ_INT(w2.calls, 4);
		CHECK_EQ_INT(w2.bad, 0);
		CHECK_EQ_INT(again.provenance.evaluations, 9);
		/* The resumed start is scored first: the best cannot fall below it. */
		CHECK(res.j_in_sample >= best.provenance.j_in_sample);
		CHECK_NEAR(w2.first_j, best.provenance.j_in_sample, 0);
	}
	/* Nothing left to spend. */
	plenum_optimiser *none = NULL;
	ro.evaluations_done = 9;
	CHECK(plenum_optimiser_new(&none, &again, &ro) == PLENUM_EINPUT);
	CHECK_CONTAINS(plenum_error_message(), "spent already");
	CHECK(none == NULL);
done:
	plenum_optimiser_free(o);
	plenum_design_free(&again);
	plenum_design_free(&best);
	plenum_design_free(&d);
}

static void test_impossible_count(void)
{
	plenum_design d;
	plenum_design_init(&d);
	d.min_spacing = PLENUM_INCH;
	plenum_opt_options oo = tiny(PLENUM_OPT_DEFAULT, 100);
	oo.count = 60;
	plenum_optimiser *o = NULL;
	clock_t t0 = clock();
	int rc = plenum_optimiser_new(&o, &d, &oo);
	double cpu = (double)(clock() - t0) / CLOCKS_PER_SEC;
	CHECK_EQ_INT(rc, PLENUM_EINPUT);
	CHECK(o == NULL);
	CHECK_CONTAINS(plenum_error_message(), "60 holes");
	CHECK_CONTAINS(plenum_error_message(), "at most 27 fit");
	CHECK_MSG(cpu < 0.2, "took %g s", cpu);
	/* What the bound allows but no placement reaches is refused too,
	 * after a bounded search; what fits is accepted. */
	size_t upper, lattice;
	plenum_design_capacity(&d, &upper, &lattice);
	oo.count = lattice;
	CHECK(plenum_optimiser_new(&o, &d, &oo) == 0);
	plenum_optimiser_free(o);
	o = NULL;
	oo.count = upper;
	rc = plenum_optimiser_new(&o, &d, &oo);
	if (rc == 0) {
		plenum_design best;
		CHECK(plenum_optimiser_best(&best, o) == 0);
		CHECK_EQ_INT(violations(&best), 0);
		plenum_design_free(&best);
	} else {
		CHECK_CONTAINS(plenum_error_message(), "at most");
	}
	plenum_optimiser_free(o);
	plenum_design_free(&d);
}

static void test_bad_start_repaired(void)
{
	plenum_design d, best;
	plenum_opt_result res;
	if (load(&d, "designs/default-regulated.xml"))
		return;
	/* Two holes on top of each other and one hanging over the edge. */
	d.holes[1].x = d.holes[0].x;
	d.holes[1].y = d.holes[0].y;
	d.holes[2].x = 0.06;
	CHECK(violations(&d) > 0);
	plenum_opt_options oo = tiny(PLENUM_OPT_COBYLA, 6);
	if (optimise(&best, &res, &d, &oo) == 0) {
		CHECK(res.start_repaired);
		CHECK(!res.start_random);
		CHECK_EQ_INT(violations(&best), 0);
		CHECK_EQ_INT(best.nholes, 20);
	}
	plenum_design_free(&best);
	plenum_design_free(&d);
}

static void test_bad_options(void)
{
	plenum_design d;
	plenum_design_init(&d);
	plenum_optimiser *o = NULL;
	plenum_opt_options oo = tiny(PLENUM_OPT_ESCH, 10);
	oo.local = PLENUM_OPT_ISRES;
	CHECK(plenum_optimiser_new(&o, &d, &oo) == PLENUM_EINPUT);
	CHECK_CONTAINS(plenum_error_message(), "local");
	oo = tiny(PLENUM_OPT_ESCH, 0);
	CHECK(plenum_optimiser_new(&o, &d, &oo) == PLENUM_EINPUT);
	oo = tiny(PLENUM_OPT_ESCH, 10);
	d.pendulum.length = -1;
	CHECK(plenum_optimiser_new(&o, &d, &oo) == PLENUM_EINPUT);
	CHECK(o == NULL);
	plenum_design_free(&d);
}

int main(void)
{
	RUN(test_names);
	RUN(test_short_run_valid);
	RUN(test_same_seed_same_bytes);
	RUN(test_every_algorithm);
	RUN(test_rejected_cost_nothing);
	RUN(test_disc_region);
	RUN(test_stop_and_resume);
	RUN(test_impossible_count);
	RUN(test_bad_start_repaired);
	RUN(test_bad_options);
	return HARNESS_END();
}
