/* src/study/study_task.c: one task of a study cell, a random layout scored or a
 * layout optimised (optimise.h), and the record that carries its result
 * from whichever thread or rank computed it to the one that writes. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "plenum/design_io.h"
#include "plenum/random.h"
#include "plenum/rng.h"
#include "study/study_internal.h"

/* The release set every layout is reported on: the optimiser's held-out
 * set, which no search has seen, so random and optimised layouts are
 * scored alike. */
#define REPORT_STREAM 1


int plenum_study_random_design_(plenum_design *out, const plenum_study *s, size_t cell,
                                unsigned task, int *placed_all)
{
	plenum_rng rng;
	size_t placed = 0, n = plenum_study_cell_holes(s, cell);
	int rc = plenum_study_cell_design(out, s, cell);
	if (rc < 0)
		return rc;
	plenum_rng_seed(&rng, plenum_study_task_seed(s, cell, task));
	rc = plenum_random_layout(out, n, &rng, 0, &placed);
	*placed_all = rc == 0;
	if (rc == PLENUM_EINPUT && placed < n) {
		plenum_error_clear();
		rc = 0;
	}
	return rc;
}

static void put_num(plenum_buf *b, double v, int *rc)
{
	if (*rc == 0)
		*rc = isfinite(v) ? plenum_buf_printf(b, "\t%.17g", v) : plenum_buf_puts(b, "\t-");
}

/* The row of the cell file for one layout. */
static int put_row(plenum_buf *b, const plenum_study_row_ *r)
{
	int rc = plenum_buf_printf(b, "%s\t%u\t%llu\t%s", r->optimised ? "optimised" : "random",
	                           r->index, (unsigned long long)r->seed, r->ok ? "ok" : "unplaced");
	put_num(b, r->j, &rc);
	put_num(b, r->coverage, &rc);
	put_num(b, r->lyapunov, &rc);
	put_num(b, r->chaotic_fraction, &rc);
	put_num(b, r->free_swing, &rc);
	put_num(b, r->valve_dp, &rc);
	put_num(b, r->j_in_sample, &rc);
	if (rc == 0)
		rc = plenum_buf_printf(b, "\t%ld", r->evaluations);
	return rc;
}

int plenum_study_row_parse_(plenum_study_row_ *out, const char *line, size_t len)
{
	char buf[1024], *f[16];
	int nf = 0;
	if (len >= sizeof buf)
		return plenum_error(PLENUM_EINPUT, "a row longer than %zu bytes", sizeof buf);
	memcpy(buf, line, len);
	buf[len] = '\0';
	for (char *p = buf; nf < 16;) {
		f[nf++] = p;
		char *t = strchr(p, '\t');
		if (!t)
			break;
		*t = '\0';
		p = t + 1;
	}
	if (nf != 12 || (strcmp(f[0], "random") && strcmp(f[0], "optimised")) ||
	    (strcmp(f[3], "ok") && strcmp(f[3], "unplaced")))
		return plenum_error(PLENUM_EINPUT, "not a row of a study cell");
	memset(out, 0, sizeof *out);
	out->optimised = !strcmp(f[0], "optimised");
	out->ok = !strcmp(f[3], "ok");
	char *e;
	out->index = (unsigned)strtoul(f[1], &e, 10);
	out->seed = (uint64_t)strtoull(f[2], &e, 10);
	double *num[7] = {&out->j, &out->coverage, &out->lyapunov, &out->chaotic_fraction,
	                  &out->free_swing, &out->valve_dp, &out->j_in_sample};
	for (int k = 0; k < 7; k++) {
		if (!strcmp(f[4 + k], "-")) {
			*num[k] = NAN;
			continue;
		}
		*num[k] = strtod(f[4 + k], &e);
		if (*e || e == f[4 + k])
			return plenum_error(PLENUM_EINPUT, "a study cell's row holds '%s', not a number", f[4 + k]);
	}
	out->evaluations = strtol(f[11], &e, 10);
	return 0;
}

typedef struct {
	const plenum_study_task_options *o;
} opt_state;

static int on_eval(const plenum_opt_progress *p, void *payload)
{
	const opt_state *st = payload;
	(void)p;
	if (st->o->evaluations)
		__atomic_add_fetch(st->o->evaluations, 1, __ATOMIC_RELAXED);
	return st->o->stop && *st->o->stop;
}

static int stopped(const plenum_study_task_options *o)
{
	return o->stop && *o->stop;
}

static int record(plenum_buf *out, size_t cell, unsigned task, const plenum_study_row_ *row,
                  const plenum_buf *xml)
{
	plenum_buf r = PLENUM_BUF_INIT;
	int rc = put_row(&r, row);
	size_t xl = xml ? xml->len : 0;
	if (rc == 0)
		rc = plenum_buf_printf(out, "R %zu %u %ld %zu %zu\n", cell, task, row->evaluations, r.len, xl);
	if (rc == 0)
		rc = plenum_buf_append(out, r.data, r.len);
	if (rc == 0 && xl)
		rc = plenum_buf_append(out, xml->data, xl);
	plenum_buf_free(&r);
	return rc;
}

int plenum_study_record_parse_(const char *data, size_t len, size_t *cell, unsigned *task,
                               const char **row, size_t *rowlen, const char **xml,
                               size_t *xmllen, size_t *used)
{
	const char *nl = memchr(data, '\n', len < 128 ? len : 128);
	unsigned long long c, rl, xl;
	unsigned t;
	long ev;
	char head[128];
	if (!nl)
		return plenum_error(PLENUM_EINPUT, "a study result without its header");
	memcpy(head, data, (size_t)(nl - data));
	head[nl - data] = '\0';
	if (sscanf(head, "R %llu %u %ld %llu %llu", &c, &t, &ev, &rl, &xl) != 5)
		return plenum_error(PLENUM_EINPUT, "a study result with a malformed header");
	size_t h = (size_t)(nl - data) + 1;
	if (rl > len - h || xl > len - h - rl)
		return plenum_error(PLENUM_EINPUT, "a study result cut short");
	*cell = (size_t)c;
	*task = t;
	*row = data + h;
	*rowlen = (size_t)rl;
	*xml = data + h + rl;
	*xmllen = (size_t)xl;
	*used = h + (size_t)rl + (size_t)xl;
	return 0;
}

/* Scores d on the held-out release set into row, counting evaluations
 * (the search's and this one) toward the progress line. */
static int score_row(plenum_study_row_ *row, const plenum_design *d, const plenum_study *s,
                     const plenum_study_task_options *o, long counted)
{
	plenum_eval_options eo = s->eval;
	plenum_eval_result r;
	eo.threads = o->threads;
	eo.stream = REPORT_STREAM;
	int rc = plenum_evaluate(&r, d, &eo);
	if (rc < 0)
		return rc;
	if (o->evaluations)
		__atomic_add_fetch(o->evaluations, counted, __ATOMIC_RELAXED);
	row->ok = 1;
	row->j = r.objective;
	row->coverage = r.coverage;
	row->lyapunov = r.lyapunov;
	row->chaotic_fraction = r.chaotic_fraction;
	row->free_swing = r.free_swing_fraction;
	/* the setting whose band scored best over the valve curve */
	row->valve_dp = r.recommended_pressure;
	return 0;
}

static int run_random(plenum_buf *out, const plenum_study *s, size_t cell, unsigned task,
                      const plenum_study_task_options *o)
{
	plenum_design d;
	plenum_study_row_ row = {0};
	int placed_all = 0;
	int rc = plenum_study_random_design_(&d, s, cell, task, &placed_all);
	row.index = task;
	row.seed = plenum_study_task_seed(s, cell, task);
	row.j = row.coverage = row.lyapunov = row.chaotic_fraction = row.free_swing = NAN;
	row.valve_dp = row.j_in_sample = NAN;
	if (rc < 0)
		goto done;
	if (stopped(o)) {
		rc = PLENUM_ESTOPPED;
		goto done;
	}
	if (placed_all) {
		if ((rc = score_row(&row, &d, s, o, 1)) < 0)
			goto done;
		row.evaluations = 1;
	}
	rc = record(out, cell, task, &row, NULL);
done:
	plenum_design_free(&d);
	return rc;
}

static int run_optimised(plenum_buf *out, const plenum_study *s, size_t cell, unsigned task,
                         const plenum_study_task_options *o)
{
	plenum_design d, best;
	plenum_optimiser *opt = NULL;
	plenum_buf xml = PLENUM_BUF_INIT;
	plenum_study_row_ row = {0};
	opt_state st = {o};
	int rc;
	plenum_design_init(&best);
	row.optimised = 1;
	row.index = task - s->random;
	row.seed = plenum_study_task_seed(s, cell, task);
	row.j = row.coverage = row.lyapunov = row.chaotic_fraction = row.free_swing = NAN;
	row.valve_dp = row.j_in_sample = NAN;
	if ((rc = plenum_study_cell_design(&d, s, cell)) < 0)
		goto done;
	plenum_opt_options oo = PLENUM_OPT_OPTIONS_INIT;
	oo.algorithm = s->algorithm;
	oo.count = plenum_study_cell_holes(s, cell);
	oo.evaluations = s->evaluations;
	oo.seed = row.seed;
	oo.eval = s->eval;
	oo.eval.threads = o->threads;
	oo.progress = on_eval;
	oo.payload = &st;
	rc = plenum_optimiser_new(&opt, &d, &oo);
	if (rc == PLENUM_EINPUT) {
		/* The count cannot keep the spacing in this region: the cell says
		 * so instead of stopping the study. */
		plenum_error_clear();
		rc = record(out, cell, task, &row, NULL);
		goto done;
	}
	if (rc < 0)
		goto done;
	if (stopped(o)) {
		rc = PLENUM_ESTOPPED;
		goto done;
	}
	if ((rc = plenum_optimiser_run(opt)) < 0)
		goto done;
	plenum_opt_result res;
	plenum_optimiser_result(&res, opt);
	if (stopped(o) || res.stop == PLENUM_OPT_STOP_REQUESTED) {
		rc = PLENUM_ESTOPPED;
		goto done;
	}
	if ((rc = plenum_optimiser_best(&best, opt)) < 0)
		goto done;
	if ((rc = score_row(&row, &best, s, o, 2)) < 0)
		goto done;
	row.j_in_sample = res.j_in_sample;
	row.evaluations = res.evaluations + 2;
	if ((rc = plenum_design_write_xml(&best, &xml)) < 0)
		goto done;
	rc = record(out, cell, task, &row, &xml);
done:
	plenum_buf_free(&xml);
	plenum_optimiser_free(opt);
	plenum_design_free(&best);
	plenum_design_free(&d);
	return rc;
}

int plenum_study_task_run(plenum_buf *out, const plenum_study *s, size_t cell, unsigned task,
                          const plenum_study_task_options *opts)
{
	plenum_study_task_options def = PLENUM_STUDY_TASK_OPTIONS_INIT;
	const plenum_study_task_options *o = opts ? opts : &def;
	if (cell >= s->cells || task >= plenum_study_task_count(s))
		return plenum_error(PLENUM_EINPUT, "task %u of cell %zu is not part of the study", task, cell);
	return task < s->random ? run_random(out, s, cell, task, o) : run_optimised(out, s, cell, task, o);
}
