/* tests/bench/bench_report.c: the wall time of the default report of
 * designs/default-regulated.xml (what `plenum report designs/default-regulated.xml -o r.pdf`
 * does: every run, 100 000 s for fig. 9 among them, then the PDF), on the
 * machine's cores.  The target is under 10 s on 2 cores.  Best of two. */
#define _GNU_SOURCE /* clock_gettime */
#include <stdio.h>
#include <time.h>
#include "plenum.h"

static double now(void)
{
	struct timespec t;
	clock_gettime(CLOCK_MONOTONIC, &t);
	return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(void)
{
	plenum_design d;
	plenum_report_options o = PLENUM_REPORT_OPTIONS_INIT;
	double best = 1e30, best_runs = 0.0, best_pdf = 0.0;
	size_t bytes = 0, pages = 0;
	int rc = 1;
	if (plenum_design_load(&d, "designs/default-regulated.xml", NULL) < 0) {
		fprintf(stderr, "bench_report: %s\n", plenum_error_message());
		goto done;
	}
	for (int i = 0; i < 2; i++) {
		plenum_report *r = NULL;
		plenum_buf pdf = PLENUM_BUF_INIT;
		double t0 = now();
		if (plenum_report_new(&r, &d, NULL, &o) < 0) {
			fprintf(stderr, "bench_report: %s\n", plenum_error_message());
			goto done;
		}
		double t1 = now();
		if (plenum_report_pdf(r, &pdf) < 0) {
			fprintf(stderr, "bench_report: %s\n", plenum_error_message());
			plenum_report_free(r);
			goto done;
		}
		double t2 = now();
		if (t2 - t0 < best) {
			best = t2 - t0;
			best_runs = t1 - t0;
			best_pdf = t2 - t1;
		}
		bytes = pdf.len;
		pages = plenum_report_get_summary(r)->pages;
		plenum_buf_free(&pdf);
		plenum_report_free(r);
	}
	double steps = o.long_duration / PLENUM_EVAL_DT;
	printf("report of designs/default-regulated.xml, defaults (%g s run, %g s long run), %u cores:\n",
	       o.duration, o.long_duration, plenum_cpu_count());
	printf("  runs          %.2f s (the long run alone: %.3g steps, %.1f M steps/s at best)\n",
	       best_runs, steps, steps / best_runs / 1e6);
	printf("  PDF           %.2f s (%zu pages, %zu bytes)\n", best_pdf, pages, bytes);
	printf("  total         %.2f s (target: under 10 s on 2 cores)\n", best);
	rc = 0;
done:
	plenum_design_free(&d);
	return rc;
}
