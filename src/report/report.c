/* src/report/report.c: `plenum report`, the paper's analyses as a PDF: for a design
 * its figs. 6-11, Table I and Appendix V; for a tracked run its figs. 3 and
 * 4, the histograms, and the measured radial distances against simulated
 * ones (two-sample Kolmogorov-Smirnov).  Independent runs go to threads;
 * every run writes only its own slot, so the thread count changes nothing. */
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <cairo.h>
#include "util/c_locale.h"
#include "plenum/common.h"
#include "plenum/design_io.h"
#include "plenum/evaluate.h"
#include "plenum/metrics.h"
#include "plenum/plot.h"
#include "plenum/report.h"
#include "plenum/sim.h"
#include "plenum/stats.h"
#include "plenum/units.h"

#define TRACK_ROWS_MAX 10000000   /* rows of a track table; more are refused */
#define SAMPLES_MAX 50000000      /* samples of one run kept in memory */
#define TABLE_ROWS_MAX 10000      /* cone entries kept per butterfly start */

/* ---- a tracked run ---- */

void plenum_tracked_run_free(plenum_tracked_run *t)
{
	free(t->frame);
	free(t->t);
	free(t->x);
	free(t->y);
	free(t->r);
	memset(t, 0, sizeof *t);
}

static int track_grow(plenum_tracked_run *t, size_t *cap)
{
	size_t c = *cap ? *cap * 2 : 1024;
	size_t *f = realloc(t->frame, c * sizeof *f);
	if (f)
		t->frame = f;
	double *a = f ? realloc(t->t, c * sizeof *a) : NULL;
	if (a)
		t->t = a;
	double *b = a ? realloc(t->x, c * sizeof *b) : NULL;
	if (b)
		t->x = b;
	double *d = b ? realloc(t->y, c * sizeof *d) : NULL;
	if (d)
		t->y = d;
	double *e = d ? realloc(t->r, c * sizeof *e) : NULL;
	if (e)
		t->r = e;
	if (!e)
		return plenum_error(PLENUM_ENOMEM, "out of memory");
	*cap = c;
	return 0;
}

enum { C_FRAME, C_T, C_XPX, C_YPX, C_RPX, C_XMM, C_YMM, C_RMM, C_STATUS, C_COUNT };
static const char *const track_columns[C_COUNT] = {"frame", "t",    "x_px", "y_px",  "r_px",
                                                   "x_mm",  "y_mm", "r_mm", "status"};

/* Splits line at sep into at most max fields (NUL-terminating them in
 * place); returns the number of fields, max + 1 when there are more. */
static size_t split(char *line, char sep, char **field, size_t max)
{
	size_t n = 0;
	char *p = line;
	for (;;) {
		if (n == max)
			return max + 1;
		field[n++] = p;
		char *q = strchr(p, sep);
		if (!q)
			break;
		*q = '\0';
		p = q + 1;
	}
	return n;
}

int plenum_tracked_run_parse(plenum_tracked_run *out, const char *data, size_t len,
                             const char *name)
{
	char *copy = NULL;
	char *field[64];
	int col[C_COUNT];
	size_t cap = 0, nf = 0, line_no = 0, first_frame = 0, last_frame = 0;
	double first_t = 0.0, last_t = 0.0;
	int rc = 0, header = 0;
	char sep = ',';
	memset(out, 0, sizeof *out);
	if (!name)
		name = "track";
	copy = malloc(len + 1);
	if (!copy)
		return plenum_error(PLENUM_ENOMEM, "out of memory");
	memcpy(copy, data, len);
	copy[len] = '\0';
	if (memchr(copy, '\0', len)) {
		rc = plenum_error(PLENUM_EINPUT, "%s: not a text table (a NUL byte)", name);
		goto done;
	}
	char *p = copy;
	while (*p) {
		char *nl = strchr(p, '\n');
		if (nl)
			*nl = '\0';
		char *line = p;
		p = nl ? nl + 1 : p + strlen(p);
		line_no++;
		size_t ll = strlen(line);
		if (ll && line[ll - 1] == '\r')
			line[--ll] = '\0';
		if (ll == 0)
			continue;
		if (!header) {
			sep = strchr(line, '\t') ? '\t' : ',';
			nf = split(line, sep, field, 64);
			if (nf > 64) {
				rc = plenum_error(PLENUM_EINPUT, "%s:%zu: more than 64 columns", name, line_no);
				goto done;
			}
			for (int c = 0; c < C_COUNT; c++) {
				col[c] = -1;
				for (size_t i = 0; i < nf; i++)
					if (!strcmp(field[i], track_columns[c]))
						col[c] = (int)i;
			}
			if (col[C_FRAME] < 0 || col[C_T] < 0 || col[C_STATUS] < 0 || col[C_XPX] < 0 ||
			    col[C_YPX] < 0 || col[C_RPX] < 0) {
				rc = plenum_error(PLENUM_EINPUT,
				                  "%s:%zu: not a table of `plenum track` (the header needs "
				                  "frame, t, x_px, y_px, r_px and status)",
				                  name, line_no);
				goto done;
			}
			out->metric = col[C_XMM] >= 0 && col[C_YMM] >= 0 && col[C_RMM] >= 0;
			header = 1;
			continue;
		}
		size_t n = split(line, sep, field, 64);
		if (n != nf) {
			rc = plenum_error(PLENUM_EINPUT, "%s:%zu: %zu fields, expected %zu as in the header",
			                  name, line_no, n > 64 ? (size_t)65 : n, nf);
			goto done;
		}
		if (out->rows >= TRACK_ROWS_MAX) {
			rc = plenum_error(PLENUM_EINPUT, "%s: more than %d rows", name, TRACK_ROWS_MAX);
			goto done;
		}
		unsigned long long frame;
		double t;
		if (plenum_parse_uint(&frame, field[col[C_FRAME]]) < 0 || frame > (1ull << 40)) {
			rc = plenum_error(PLENUM_EINPUT, "%s:%zu: frame '%s' is not a frame number", name,
			                  line_no, field[col[C_FRAME]]);
			goto done;
		}
		if (plenum_parse_number(&t, field[col[C_T]]) < 0 || t < 0.0 || t > 1e9) {
			rc = plenum_error(PLENUM_EINPUT, "%s:%zu: t '%s' is not a time in s", name, line_no,
			                  field[col[C_T]]);
			goto done;
		}
		if (out->rows && (frame <= last_frame || !(t > last_t))) {
			rc = plenum_error(PLENUM_EINPUT, "%s:%zu: frames and times must increase", name,
			                  line_no);
			goto done;
		}
		if (!out->rows) {
			first_frame = (size_t)frame;
			first_t = t;
		}
		last_frame = (size_t)frame;
		last_t = t;
		out->rows++;
		if (strcmp(field[col[C_STATUS]], "ok")) {
			out->missing++;
			continue;
		}
		/* Every position field must be a number, the ones not used too: a
		 * table that fails this is not what `plenum track` wrote. */
		static const int all[6] = {C_XMM, C_YMM, C_RMM, C_XPX, C_YPX, C_RPX};
		double v[6];
		for (int k = out->metric ? 0 : 3; k < 6; k++) {
			const char *text = field[col[all[k]]];
			if (plenum_parse_number(&v[k], text) < 0 || fabs(v[k]) > 1e9) {
				rc = plenum_error(PLENUM_EINPUT, "%s:%zu: %s '%s' is not a number", name, line_no,
				                  track_columns[all[k]], text);
				goto done;
			}
		}
		if (!out->metric)
			memcpy(v, v + 3, 3 * sizeof *v);
		if (out->n == cap && (rc = track_grow(out, &cap)) < 0)
			goto done;
		double f = out->metric ? 1e-3 : 1.0;
		out->frame[out->n] = (size_t)frame;
		out->t[out->n] = t;
		out->x[out->n] = v[0] * f;
		out->y[out->n] = v[1] * f;
		out->r[out->n] = v[2] * f;
		out->n++;
	}
	if (!header) {
		rc = plenum_error(PLENUM_EINPUT, "%s: empty (no header line)", name);
		goto done;
	}
	if (out->n < 2 || last_frame == first_frame) {
		rc = plenum_error(PLENUM_EINPUT, "%s: fewer than 2 tracked positions", name);
		goto done;
	}
	out->interval = (last_t - first_t) / (double)(last_frame - first_frame);
done:
	free(copy);
	return rc;
}

int plenum_tracked_run_load(plenum_tracked_run *out, const char *path)
{
	plenum_buf b = PLENUM_BUF_INIT;
	memset(out, 0, sizeof *out);
	int rc = plenum_read_file(&b, path, PLENUM_FILE_MAX);
	if (rc == 0)
		rc = plenum_tracked_run_parse(out, b.data ? b.data : "", b.len,
		                              strcmp(path, "-") ? path : "standard input");
	plenum_buf_free(&b);
	return rc;
}

static int tracked_copy(plenum_tracked_run *out, const plenum_tracked_run *in)
{
	size_t cap = 0;
	memset(out, 0, sizeof *out);
	while (cap < in->n)
		if (track_grow(out, &cap) < 0)
			return PLENUM_ENOMEM;
	out->n = in->n;
	out->rows = in->rows;
	out->missing = in->missing;
	out->metric = in->metric;
	out->interval = in->interval;
	if (in->n) {
		memcpy(out->frame, in->frame, in->n * sizeof *out->frame);
		memcpy(out->t, in->t, in->n * sizeof *out->t);
		memcpy(out->x, in->x, in->n * sizeof *out->x);
		memcpy(out->y, in->y, in->n * sizeof *out->y);
		memcpy(out->r, in->r, in->n * sizeof *out->r);
	}
	return 0;
}

/* ---- the report's state ---- */

typedef struct {
	double *t, *x, *y; /* s, m */
	size_t n, cap;
	double e0;         /* J, energy at the start */
	double drift;      /* largest |E - E0| / |E0| */
	int failed;
} sampled;

struct plenum_report {
	plenum_report_options o;
	char date[40];    /* the PDF's creation date, ISO 8601, or "" */
	char design_path[256], track_path[256]; /* as the caller named them, or "" */
	int full;         /* a design's whole report (not a track's comparison) */
	plenum_report_summary s;
	int has_design, has_track;
	plenum_design d;
	plenum_model *m;
	plenum_violations viol;
	double dt;        /* s, step of the figures' runs */
	double ss;        /* s, the short sample interval as integrated */
	double ls;        /* s, the long sample interval as integrated */
	plenum_eval_options eo;
	plenum_eval_release *rel; /* eo.releases */
	/* fig. 6 */
	double fx[PLENUM_REPORT_RELEASES], fy[PLENUM_REPORT_RELEASES];
	plenum_trajectory ft[PLENUM_REPORT_RELEASES];
	/* figs. 7, 8, 11 */
	plenum_trajectory run;
	double *r;        /* run.n radial distances */
	double *dr;       /* run.n - 1 steps of r */
	plenum_histogram hdr;
	plenum_ks_result ks_dr;
	plenum_spectrum spec[PLENUM_REPORT_PORTIONS];
	size_t plo[PLENUM_REPORT_PORTIONS], phi[PLENUM_REPORT_PORTIONS];
	/* fig. 9 */
	sampled lr;
	plenum_histogram hx, hy;
	plenum_ks_result ks_x, ks_y;
	/* fig. 10 */
	plenum_trajectory ba, bb;
	plenum_events ea, eb;
	/* the tracked run */
	plenum_tracked_run tr;
	double *tdr;      /* steps of r between consecutive frames */
	size_t ntdr;
	plenum_histogram thx, thy, thdr;
	/* measured against simulated */
	sampled cr;
	double *sr;       /* simulated radial distances */
	plenum_histogram hm, hs; /* on common bins */
};

static int check_options(const plenum_report_options *o)
{
	if (o->releases < 1 || o->releases > 1000000)
		return plenum_error(PLENUM_EINPUT, "releases must be between 1 and 1000000");
	if (!(o->dt >= 0.0) || o->dt > 0.05 || !isfinite(o->dt))
		return plenum_error(PLENUM_EINPUT, "time step %g s must be positive and at most 50 ms",
		                    o->dt);
	if (!(o->step_sample > 0.0) || o->step_sample > 1.0)
		return plenum_error(PLENUM_EINPUT, "the short sample interval must be in (0, 1] s");
	if (!(o->duration >= 20.0 * o->step_sample) || o->duration > 1e7)
		return plenum_error(PLENUM_EINPUT, "duration %g s must be at least %g s and at most 1e7 s",
		                    o->duration, 20.0 * o->step_sample);
	if (!(o->long_sample > 0.0) || !isfinite(o->long_sample))
		return plenum_error(PLENUM_EINPUT, "the long run's sample interval must be positive");
	if (!(o->long_duration >= 2.0 * o->long_sample) || o->long_duration > 1e9)
		return plenum_error(PLENUM_EINPUT,
		                    "long duration %g s must cover at least 2 samples of %g s and be at "
		                    "most 1e9 s",
		                    o->long_duration, o->long_sample);
	if (o->long_duration / o->long_sample > SAMPLES_MAX)
		return plenum_error(PLENUM_EINPUT, "the long run would keep more than %d samples",
		                    SAMPLES_MAX);
	if (o->duration / o->step_sample > SAMPLES_MAX)
		return plenum_error(PLENUM_EINPUT, "the run would keep more than %d samples", SAMPLES_MAX);
	if (!(o->butterfly >= 1.0) || o->butterfly > 1e5)
		return plenum_error(PLENUM_EINPUT, "the butterfly experiment must last 1 s to 1e5 s");
	if (!(o->offset > 0.0) || o->offset > 0.01 || !(o->diverge > o->offset) || o->diverge > 1.0)
		return plenum_error(PLENUM_EINPUT,
		                    "the butterfly offset must be in (0, 1 cm] and below the divergence "
		                    "distance (at most 1 m)");
	if (o->paper != PLENUM_PAPER_LETTER && o->paper != PLENUM_PAPER_A4)
		return plenum_error(PLENUM_EINPUT, "a report is printed on letter or a4 paper, not %s",
		                    plenum_paper_to_string(o->paper));
	if (o->model != PLENUM_MODEL_PHYSICAL && o->model != PLENUM_MODEL_PAPER)
		return plenum_error(PLENUM_EINPUT, "unknown model");
	return 0;
}

/* The interval as integrated: whole steps, at least one. */
static double whole_steps(double interval, double dt)
{
	long long k = llround(interval / dt);
	return (double)(k < 1 ? 1 : k) * dt;
}

/* ---- the runs ---- */

static int sampled_obs(const plenum_state *st, double e, void *payload)
{
	sampled *c = payload;
	if (st->t == 0.0) {
		c->e0 = e;
		return 0;
	}
	if (c->e0 != 0.0)
		c->drift = fmax(c->drift, fabs(e - c->e0) / fabs(c->e0));
	if (c->n == c->cap) {
		c->failed = 1;
		return 1;
	}
	c->t[c->n] = st->t;
	c->x[c->n] = st->x;
	c->y[c->n] = st->y;
	c->n++;
	return 0;
}

/* Runs from rest at (x0, y0) for duration, keeping only the samples every
 * sample seconds after the start (the start itself gives E0). */
static int run_sampled(sampled *c, const plenum_model *m, double dt, double x0, double y0,
                       double duration, double sample)
{
	plenum_sim *sim = NULL;
	plenum_stop why;
	int rc;
	size_t cap = (size_t)(duration / sample) + 2;
	memset(c, 0, sizeof *c);
	c->t = malloc(cap * sizeof *c->t);
	c->x = malloc(cap * sizeof *c->x);
	c->y = malloc(cap * sizeof *c->y);
	if (!c->t || !c->x || !c->y)
		return plenum_error(PLENUM_ENOMEM, "out of memory");
	c->cap = cap;
	if ((rc = plenum_sim_new(&sim, m, NULL, dt)) < 0)
		return rc;
	plenum_sim_set_state(sim, x0, y0, 0.0, 0.0);
	rc = plenum_sim_run(sim, duration, sample, sampled_obs, c, &why);
	plenum_sim_free(sim);
	if (rc == 0 && c->failed)
		rc = plenum_error(PLENUM_ENOMEM, "more samples than planned");
	return rc;
}

static void sampled_free(sampled *c)
{
	free(c->t);
	free(c->x);
	free(c->y);
	memset(c, 0, sizeof *c);
}

static int run_long(plenum_report *r)
{
	return run_sampled(&r->lr, r->m, r->dt, r->s.x0, r->s.y0, r->o.long_duration, r->ls);
}

static int run_eval_with(plenum_report *r, const plenum_eval_options *eo)
{
	plenum_eval_result res;
	int rc = plenum_evaluate_releases(&res, r->rel, &r->d, eo);
	if (rc == 0)
		r->s.eval = res;
	return rc;
}

static int run_main(plenum_report *r)
{
	plenum_run_options ro = PLENUM_RUN_OPTIONS_INIT;
	plenum_stop why;
	ro.dt = r->dt;
	ro.duration = r->o.duration;
	ro.sample = r->ss;
	ro.x0 = r->s.x0;
	ro.y0 = r->s.y0;
	int rc = plenum_run(&r->run, NULL, r->m, &ro, &why);
	if (rc < 0)
		return rc;
	if (why == PLENUM_STOP_DIVERGED)
		return plenum_error(PLENUM_EINPUT, "the run diverged (a non-finite state) at t = %g s",
		                    r->run.n ? r->run.t[r->run.n - 1] : 0.0);
	size_t n = r->run.n;
	r->r = malloc((n ? n : 1) * sizeof *r->r);
	r->dr = malloc((n ? n : 1) * sizeof *r->dr);
	if (!r->r || !r->dr)
		return plenum_error(PLENUM_ENOMEM, "out of memory");
	for (size_t i = 0; i < n; i++)
		r->r[i] = plenum_trajectory_r(&r->run, i);
	for (size_t i = 0; i + 1 < n; i++)
		r->dr[i] = r->r[i + 1] - r->r[i];
	/* Fig. 11: the spectrum of r over consecutive portions of the run. */
	size_t len = n / PLENUM_REPORT_PORTIONS;
	for (size_t p = 0; p < PLENUM_REPORT_PORTIONS; p++) {
		r->plo[p] = p * len;
		r->phi[p] = (p + 1) * len;
		if (len >= 8 &&
		    (rc = plenum_spectrum_compute(&r->spec[p], r->r + r->plo[p], len, r->ss)) < 0)
			return rc;
		r->s.periods[p] = len >= 8 ? plenum_spectrum_dominant_period(&r->spec[p]) : 0.0;
	}
	plenum_spectrum whole = PLENUM_SPECTRUM_INIT;
	if ((rc = plenum_spectrum_compute(&whole, r->r, n, r->ss)) < 0)
		return rc;
	r->s.period = plenum_spectrum_dominant_period(&whole);
	plenum_spectrum_free(&whole);
	return 0;
}

static int run_butterfly(plenum_report *r, int second)
{
	plenum_run_options ro = PLENUM_RUN_OPTIONS_INIT;
	plenum_stop why;
	ro.dt = r->dt;
	ro.duration = r->o.butterfly;
	ro.sample = r->ss;
	ro.x0 = r->s.x0 + (second ? r->o.offset : 0.0);
	ro.y0 = r->s.y0;
	return plenum_run(second ? &r->bb : &r->ba, second ? &r->eb : &r->ea, r->m, &ro, &why);
}

/* Fig. 6: the trajectories J scores for its first releases. */
static int run_release(plenum_report *r, int k)
{
	plenum_run_options ro = PLENUM_RUN_OPTIONS_INIT;
	plenum_stop why;
	ro.dt = r->eo.dt;
	ro.duration = r->eo.duration;
	ro.sample = fmax(r->eo.dt, 0.01);
	ro.x0 = r->fx[k];
	ro.y0 = r->fy[k];
	return plenum_run(&r->ft[k], NULL, r->m, &ro, &why);
}

static int run_compare(plenum_report *r)
{
	return run_sampled(&r->cr, r->m, r->dt, r->s.sim_x0, r->s.sim_y0, r->o.duration,
	                   whole_steps(r->tr.interval, r->dt));
}

enum { T_LONG, T_MAIN, T_BFLY_A, T_BFLY_B, T_RELEASE, T_COMPARE = T_RELEASE + PLENUM_REPORT_RELEASES,
       T_COUNT };

typedef struct {
	int id;
	int rc;
	char msg[512];
} task;

typedef struct {
	plenum_report *r;
	task *tasks;
	size_t n;
	atomic_size_t next;
} pool;

static int run_task(plenum_report *r, int id)
{
	switch (id) {
	case T_LONG: return run_long(r);
	case T_MAIN: return run_main(r);
	case T_BFLY_A: return run_butterfly(r, 0);
	case T_BFLY_B: return run_butterfly(r, 1);
	case T_COMPARE: return run_compare(r);
	default: return run_release(r, id - T_RELEASE);
	}
}

static void *worker(void *arg)
{
	pool *p = arg;
	for (;;) {
		size_t k = atomic_fetch_add(&p->next, 1);
		if (k >= p->n)
			break;
		task *t = &p->tasks[k];
		t->rc = run_task(p->r, t->id);
		if (t->rc < 0)
			snprintf(t->msg, sizeof t->msg, "%s", plenum_error_message());
	}
	return NULL;
}

/* Runs the tasks on up to threads threads; the first failure in task order
 * is the result. */
static int run_tasks(plenum_report *r, task *tasks, size_t n, unsigned threads)
{
	pool p;
	pthread_t tids[64];
	unsigned started = 0;
	p.r = r;
	p.tasks = tasks;
	p.n = n;
	atomic_init(&p.next, 0);
	if (threads > n)
		threads = (unsigned)n;
	if (threads > 64)
		threads = 64;
	for (; started + 1 < threads; started++)
		if (pthread_create(&tids[started], NULL, worker, &p))
			break;
	worker(&p);
	for (unsigned i = 0; i < started; i++)
		pthread_join(tids[i], NULL);
	for (size_t k = 0; k < n; k++)
		if (tasks[k].rc < 0)
			return plenum_error(tasks[k].rc, "%s", tasks[k].msg);
	return 0;
}

/* Is a release from rest at (x, y) ever pushed by a jet within duration?
 * The same test J applies (a covering cone after any step). */
static int meets_jet_obs(const plenum_state *st, double e, void *payload)
{
	(void)e;
	(void)payload;
	return st->sig != 0;
}

static int meets_jet(const plenum_model *m, double dt, double x, double y, double duration,
                     int *out)
{
	plenum_sim *sim = NULL;
	plenum_stop why;
	int rc = plenum_sim_new(&sim, m, NULL, dt);
	if (rc < 0)
		return rc;
	plenum_sim_set_state(sim, x, y, 0.0, 0.0);
	rc = plenum_sim_run(sim, duration, dt, meets_jet_obs, NULL, &why);
	plenum_sim_free(sim);
	*out = why == PLENUM_STOP_OBSERVER;
	return rc;
}

/* ---- putting a report together ---- */

/* Bins for n samples: the Rice rule, 2 n^(1/3), kept readable. */
static size_t bins_for(size_t n)
{
	double b = ceil(2.0 * cbrt((double)n));
	return b < 8 ? 8 : b > 80 ? 80 : (size_t)b;
}

static double max_of(const double *v, size_t n)
{
	double m = 0.0;
	for (size_t i = 0; i < n; i++)
		m = fmax(m, v[i]);
	return m;
}

static int design_part(plenum_report *r, const plenum_design *d, task *tasks, size_t *nt)
{
	int rc;
	if ((rc = plenum_design_copy(&r->d, d)) < 0)
		return rc;
	r->has_design = r->s.has_design = 1;
	if ((rc = plenum_design_validate(&r->d, &r->viol)) < 0)
		return rc;
	r->s.violations = r->viol.count + r->viol.dropped;
	plenum_eval_options eo = PLENUM_EVAL_OPTIONS_INIT;
	eo.seed = r->o.seed;
	eo.releases = r->o.releases;
	eo.model = r->o.model;
	eo.dt = r->dt; /* evaluate's own default for each model, unless given */
	r->rel = calloc(eo.releases, sizeof *r->rel);
	if (!r->rel)
		return plenum_error(PLENUM_ENOMEM, "out of memory");
	/* J and its valve curve first, on every core: the figures then show the
	 * motion at the recommended setting, the one J was measured at. */
	if ((rc = run_eval_with(r, &eo)) < 0)
		return rc;
	eo.threads = 1; /* the report's own threads run whole tasks */
	r->eo = eo;
	plenum_model_options mo = PLENUM_MODEL_OPTIONS_INIT;
	mo.kind = r->o.model;
	mo.pressure = r->s.eval.recommended_pressure;
	if ((rc = plenum_model_new(&r->m, &r->d, &mo)) < 0)
		return rc;
	/* The long run first: it is the longest by far. */
	if (r->full)
		tasks[(*nt)++].id = T_LONG;
	if (!r->full)
		return 0;
	/* The representative release: the first of J's releases that meets a
	 * jet (a free swing shows nothing of the holes). */
	r->s.release = 0;
	for (unsigned k = 0; k < eo.releases; k++) {
		double x, y;
		int met = 0;
		plenum_eval_release_point(&r->d.region, eo.seed, eo.stream, k, &x, &y);
		if ((rc = meets_jet(r->m, r->dt, x, y, eo.duration, &met)) < 0)
			return rc;
		if (met) {
			r->s.release = k;
			break;
		}
	}
	plenum_eval_release_point(&r->d.region, eo.seed, eo.stream, r->s.release, &r->s.x0,
	                          &r->s.y0);
	for (int k = 0; k < PLENUM_REPORT_RELEASES; k++)
		plenum_eval_release_point(&r->d.region, eo.seed, eo.stream, (unsigned)k, &r->fx[k],
		                          &r->fy[k]);
	tasks[(*nt)++].id = T_MAIN;
	tasks[(*nt)++].id = T_BFLY_A;
	tasks[(*nt)++].id = T_BFLY_B;
	for (int k = 0; k < PLENUM_REPORT_RELEASES; k++)
		tasks[(*nt)++].id = T_RELEASE + k;
	return 0;
}

static void design_analysis(plenum_report *r, int *rc)
{
	plenum_report_summary *s = &r->s;
	size_t n = r->run.n;
	if (*rc == 0)
		*rc = plenum_histogram_compute(&r->hdr, r->dr, n ? n - 1 : 0, bins_for(n), 0.0, 0.0);
	if (*rc == 0 && r->hdr.sd > 0.0)
		*rc = plenum_ks_normal(&r->ks_dr, r->dr, n - 1, r->hdr.mean, r->hdr.sd);
	if (*rc == 0)
		*rc = plenum_histogram_compute(&r->hx, r->lr.x, r->lr.n, bins_for(r->lr.n), 0.0, 0.0);
	if (*rc == 0)
		*rc = plenum_histogram_compute(&r->hy, r->lr.y, r->lr.n, bins_for(r->lr.n), 0.0, 0.0);
	if (*rc == 0 && r->hx.sd > 0.0)
		*rc = plenum_ks_normal(&r->ks_x, r->lr.x, r->lr.n, r->hx.mean, r->hx.sd);
	if (*rc == 0 && r->hy.sd > 0.0)
		*rc = plenum_ks_normal(&r->ks_y, r->lr.y, r->lr.n, r->hy.mean, r->hy.sd);
	if (*rc < 0)
		return;
	s->dr_mean = r->hdr.mean;
	s->dr_sd = r->hdr.sd;
	s->x_mean = r->hx.mean;
	s->x_sd = r->hx.sd;
	s->y_mean = r->hy.mean;
	s->y_sd = r->hy.sd;
	s->long_samples = r->lr.n;
	s->drift = r->lr.drift;
	s->divergence = plenum_trajectory_divergence(&r->ba, &r->bb, r->o.diverge);
	double until = s->divergence >= 0.0 ? s->divergence : r->o.butterfly;
	for (size_t i = 0; i < r->ea.n; i++)
		s->entries_a += r->ea.items[i].kind == PLENUM_EVENT_ENTER && r->ea.items[i].t <= until;
	for (size_t i = 0; i < r->eb.n; i++)
		s->entries_b += r->eb.items[i].kind == PLENUM_EVENT_ENTER && r->eb.items[i].t <= until;
}

static int track_part(plenum_report *r, const plenum_tracked_run *tr, task *tasks, size_t *nt)
{
	int rc;
	if ((rc = tracked_copy(&r->tr, tr)) < 0)
		return rc;
	if (tr->n < 2 || !(tr->interval > 0.0))
		return plenum_error(PLENUM_EINPUT, "a tracked run needs at least 2 positions");
	r->has_track = r->s.has_track = 1;
	plenum_report_summary *s = &r->s;
	s->track_n = tr->n;
	s->track_missing = tr->missing;
	s->track_interval = tr->interval;
	double sum = 0.0;
	size_t far = 0;
	for (size_t i = 0; i < tr->n; i++) {
		sum += tr->r[i];
		if (tr->r[i] > tr->r[far])
			far = i;
	}
	s->track_mean_r = sum / (double)tr->n;
	s->track_max_r = tr->r[far];
	r->tdr = malloc(tr->n * sizeof *r->tdr);
	if (!r->tdr)
		return plenum_error(PLENUM_ENOMEM, "out of memory");
	for (size_t i = 0; i + 1 < tr->n; i++)
		if (tr->frame[i + 1] == tr->frame[i] + 1)
			r->tdr[r->ntdr++] = tr->r[i + 1] - tr->r[i];
	if (r->has_design) {
		if (!tr->metric)
			return plenum_error(PLENUM_EINPUT,
			                    "the track has positions in pixels only: track with --scale or "
			                    "--calibrate (the x_mm, y_mm, r_mm columns) to compare it with "
			                    "a design");
		/* The comparison run starts from rest where the tip went farthest,
		 * a turning point of the largest swing. */
		s->compared = 1;
		s->sim_x0 = tr->x[far];
		s->sim_y0 = tr->y[far];
		tasks[(*nt)++].id = T_COMPARE;
	}
	return 0;
}

static void track_analysis(plenum_report *r, int *rc)
{
	plenum_tracked_run *tr = &r->tr;
	plenum_report_summary *s = &r->s;
	if (*rc == 0)
		*rc = plenum_histogram_compute(&r->thx, tr->x, tr->n, bins_for(tr->n), 0.0, 0.0);
	if (*rc == 0)
		*rc = plenum_histogram_compute(&r->thy, tr->y, tr->n, bins_for(tr->n), 0.0, 0.0);
	if (*rc == 0)
		*rc = plenum_histogram_compute(&r->thdr, r->tdr, r->ntdr, bins_for(r->ntdr), 0.0, 0.0);
	if (*rc < 0)
		return;
	s->tx_mean = r->thx.mean;
	s->tx_sd = r->thx.sd;
	s->ty_mean = r->thy.mean;
	s->ty_sd = r->thy.sd;
	s->tdr_mean = r->thdr.mean;
	s->tdr_sd = r->thdr.sd;
	if (!s->compared)
		return;
	size_t n = r->cr.n;
	r->sr = malloc((n ? n : 1) * sizeof *r->sr);
	if (!r->sr) {
		*rc = plenum_error(PLENUM_ENOMEM, "out of memory");
		return;
	}
	for (size_t i = 0; i < n; i++)
		r->sr[i] = hypot(r->cr.x[i], r->cr.y[i]);
	if ((*rc = plenum_ks_two_sample(&s->ks, tr->r, tr->n, r->sr, n)) < 0)
		return;
	double hi = fmax(max_of(tr->r, tr->n), max_of(r->sr, n));
	if (!(hi > 0.0))
		hi = 1e-3;
	size_t bins = bins_for(tr->n < n ? tr->n : n);
	if ((*rc = plenum_histogram_compute(&r->hm, tr->r, tr->n, bins, 0.0, hi)) == 0)
		*rc = plenum_histogram_compute(&r->hs, r->sr, n, bins, 0.0, hi);
}

static void report_date(plenum_report *r)
{
	r->date[0] = '\0';
	if (r->has_design && r->d.date[0]) {
		snprintf(r->date, sizeof r->date, "%s", r->d.date);
	} else if (r->o.source_date_epoch >= 0) {
		time_t t = (time_t)r->o.source_date_epoch;
		struct tm tm;
		if (gmtime_r(&t, &tm))
			strftime(r->date, sizeof r->date, "%Y-%m-%dT%H:%M:%SZ", &tm);
	}
}

int plenum_report_new(plenum_report **out, const plenum_design *d,
                      const plenum_tracked_run *track, const plenum_report_options *opts)
{
	plenum_report_options o = PLENUM_REPORT_OPTIONS_INIT;
	task tasks[T_COUNT];
	size_t nt = 0;
	int rc;
	*out = NULL;
	if (opts)
		o = *opts;
	if ((rc = check_options(&o)) < 0)
		return rc;
	if (!d && !track)
		return plenum_error(PLENUM_EINPUT, "a report needs a design, a tracked run or both");
	plenum_report *r = calloc(1, sizeof *r);
	if (!r)
		return plenum_error(PLENUM_ENOMEM, "out of memory");
	memset(tasks, 0, sizeof tasks);
	r->o = o;
	snprintf(r->design_path, sizeof r->design_path, "%s", o.design_path ? o.design_path : "");
	snprintf(r->track_path, sizeof r->track_path, "%s", o.track_path ? o.track_path : "");
	r->o.design_path = r->design_path;
	r->o.track_path = r->track_path;
	r->full = d && !track;
	r->dt = o.dt > 0.0 ? o.dt
	        : o.model == PLENUM_MODEL_PHYSICAL ? PLENUM_EVAL_DT
	                                           : plenum_model_kind_dt(o.model);
	r->ss = whole_steps(o.step_sample, r->dt);
	r->ls = whole_steps(o.long_sample, r->dt);
	r->s.dt = r->dt;
	r->s.divergence = -1.0;
	if (d && (rc = design_part(r, d, tasks, &nt)) < 0)
		goto done;
	if (track && (rc = track_part(r, track, tasks, &nt)) < 0)
		goto done;
	if ((rc = run_tasks(r, tasks, nt, o.threads ? o.threads : plenum_cpu_count())) < 0)
		goto done;
	if (r->full)
		design_analysis(r, &rc);
	if (r->has_track)
		track_analysis(r, &rc);
	if (rc < 0)
		goto done;
	r->s.pages = (r->has_design ? 1 : 0) + (r->has_track ? 4 + (r->s.compared ? 1 : 0) : 7);
	report_date(r);
	*out = r;
	r = NULL;
done:
	plenum_report_free(r);
	return rc;
}

void plenum_report_free(plenum_report *r)
{
	if (!r)
		return;
	if (r->has_design || r->d.holes)
		plenum_design_free(&r->d);
	plenum_model_free(r->m);
	plenum_violations_free(&r->viol);
	free(r->rel);
	for (int k = 0; k < PLENUM_REPORT_RELEASES; k++)
		plenum_trajectory_free(&r->ft[k]);
	plenum_trajectory_free(&r->run);
	free(r->r);
	free(r->dr);
	plenum_histogram_free(&r->hdr);
	for (int p = 0; p < PLENUM_REPORT_PORTIONS; p++)
		plenum_spectrum_free(&r->spec[p]);
	sampled_free(&r->lr);
	plenum_histogram_free(&r->hx);
	plenum_histogram_free(&r->hy);
	plenum_trajectory_free(&r->ba);
	plenum_trajectory_free(&r->bb);
	plenum_events_free(&r->ea);
	plenum_events_free(&r->eb);
	plenum_tracked_run_free(&r->tr);
	free(r->tdr);
	plenum_histogram_free(&r->thx);
	plenum_histogram_free(&r->thy);
	plenum_histogram_free(&r->thdr);
	sampled_free(&r->cr);
	free(r->sr);
	plenum_histogram_free(&r->hm);
	plenum_histogram_free(&r->hs);
	free(r);
}

const plenum_report_summary *plenum_report_get_summary(const plenum_report *r)
{
	return &r->s;
}

/* ---- the data of each figure, as TSV ---- */

typedef struct {
	const char *name;
	plenum_buf b;
} datafile;

typedef struct {
	datafile f[32];
	size_t n;
	int rc;
} datafiles;

static plenum_buf *df_new(datafiles *fs, const char *name, const char *header)
{
	datafile *f = &fs->f[fs->n++];
	f->name = name;
	memset(&f->b, 0, sizeof f->b);
	if (fs->rc == 0 && plenum_buf_puts(&f->b, header) < 0)
		fs->rc = PLENUM_ENOMEM;
	return &f->b;
}

/* Appends the numbers v[0..n) tab-separated, then a newline. */
static void df_row(datafiles *fs, plenum_buf *b, const double *v, size_t n)
{
	char num[40];
	for (size_t i = 0; i < n && fs->rc == 0; i++) {
		if (isnan(v[i]))
			snprintf(num, sizeof num, "nan");
		else
			plenum_format_number(num, sizeof num, v[i]);
		if (plenum_buf_printf(b, "%s%s", i ? "\t" : "", num) < 0)
			fs->rc = PLENUM_ENOMEM;
	}
	if (fs->rc == 0 && plenum_buf_puts(b, "\n") < 0)
		fs->rc = PLENUM_ENOMEM;
}

static void kv_num(datafiles *fs, plenum_buf *b, const char *key, double v, const char *unit)
{
	char num[40];
	if (isnan(v))
		snprintf(num, sizeof num, "nan");
	else
		plenum_format_number(num, sizeof num, v);
	if (fs->rc == 0 && plenum_buf_printf(b, "%s\t%s\t%s\n", key, num, unit) < 0)
		fs->rc = PLENUM_ENOMEM;
}

static void kv_str(datafiles *fs, plenum_buf *b, const char *key, const char *v, const char *unit)
{
	if (fs->rc == 0 && plenum_buf_printf(b, "%s\t%s\t%s\n", key, v, unit) < 0)
		fs->rc = PLENUM_ENOMEM;
}

static void df_histogram(datafiles *fs, const char *name, const char *unit,
                         const plenum_histogram *h)
{
	char header[128];
	snprintf(header, sizeof header, "bin_lo_%s\tbin_hi_%s\tcount\tnormal_fit\n", unit, unit);
	plenum_buf *b = df_new(fs, name, header);
	for (size_t i = 0; i < h->bins; i++) {
		double lo = h->lo + (double)i * h->width;
		double v[4] = {lo, lo + h->width, (double)h->counts[i],
		               plenum_histogram_normal(h, lo + 0.5 * h->width)};
		df_row(fs, b, v, 4);
	}
}

/* The samples of the run closest to each whole second. */
static size_t per_second(const plenum_report *r)
{
	long long k = llround(1.0 / r->ss);
	return k < 1 ? 1 : (size_t)k;
}

static void design_summary_rows(datafiles *fs, plenum_buf *b, const plenum_report *r)
{
	const plenum_design *d = &r->d;
	const plenum_eval_result *e = &r->s.eval;
	kv_str(fs, b, "design", d->name, "");
	kv_str(fs, b, "design_path", r->design_path, "");
	kv_num(fs, b, "holes", (double)d->nholes, "");
	kv_num(fs, b, "valid", r->s.violations ? 0 : 1, "");
	kv_num(fs, b, "violations", (double)r->s.violations, "");
	kv_num(fs, b, "objective", e->objective, "");
	kv_num(fs, b, "coverage", e->coverage, "");
	kv_num(fs, b, "entropy", e->entropy, "");
	kv_num(fs, b, "lyapunov", e->lyapunov, "1/s");
	kv_num(fs, b, "zero_one", e->zero_one, "");
	kv_num(fs, b, "chaotic_fraction", e->chaotic_fraction, "");
	kv_num(fs, b, "free_swing_fraction", e->free_swing_fraction, "");
	kv_num(fs, b, "plenum_pressure_pa", e->plenum_pressure, "Pa");
	kv_num(fs, b, "releases", e->releases, "");
	kv_num(fs, b, "eval_duration", e->duration, "s");
	kv_num(fs, b, "eval_dt", e->dt, "s");
	kv_num(fs, b, "seed", (double)e->seed, "");
	kv_str(fs, b, "model", plenum_model_kind_to_string(r->o.model), "");
	kv_str(fs, b, "integrator", plenum_model_kind_integrator(r->o.model), "");
	kv_num(fs, b, "dt", r->dt, "s");
	kv_num(fs, b, "pendulum_length", d->pendulum.length, "m");
	kv_num(fs, b, "pendulum_mass", d->pendulum.mass, "kg");
	kv_num(fs, b, "cone_radius", d->pendulum.cone_radius, "m");
	kv_num(fs, b, "cone_half_angle", d->pendulum.cone_half_angle, "rad");
	kv_num(fs, b, "gravity", d->air.gravity, "m/s^2");
	kv_str(fs, b, "supply", plenum_supply_to_string(d->air.supply), "");
	kv_num(fs, b, "plenum_pressure_given", d->air.plenum_pressure, "Pa");
	kv_num(fs, b, "ambient_pressure", d->air.ambient_pressure, "Pa");
	kv_num(fs, b, "air_density", d->air.density, "kg/m^3");
	if (d->air.supply == PLENUM_SUPPLY_FLOW) {
		kv_num(fs, b, "flow", d->air.flow, "m^3/s");
		kv_num(fs, b, "discharge", d->air.discharge, "");
	}
	kv_str(fs, b, "region", plenum_region_shape_to_string(d->region.shape), "");
	if (d->region.shape == PLENUM_REGION_DISC) {
		kv_num(fs, b, "region_radius", d->region.radius, "m");
	} else {
		kv_num(fs, b, "region_width", d->region.width, "m");
		kv_num(fs, b, "region_height", d->region.height, "m");
	}
	kv_num(fs, b, "sheet_width", d->sheet.width, "m");
	kv_num(fs, b, "sheet_height", d->sheet.height, "m");
	kv_num(fs, b, "min_spacing", d->min_spacing, "m");
	{
		/* the codes of the smallest and the largest listed drill (drill.h) */
		int by[PLENUM_DRILL_CODE_MAX];
		size_t nd = plenum_drill_set_by_diameter(&d->drills, by);
		kv_num(fs, b, "drill_small", nd ? by[0] : 0, "");
		kv_num(fs, b, "drill_large", nd ? by[nd - 1] : 0, "");
	}
	kv_num(fs, b, "small_swing_period", plenum_model_period(r->m), "s");
}

static void design_data(datafiles *fs, const plenum_report *r)
{
	const plenum_report_summary *s = &r->s;
	plenum_buf *b = df_new(fs, "summary.tsv", "key\tvalue\tunit\n");
	design_summary_rows(fs, b, r);
	kv_num(fs, b, "release", s->release + 1, "");
	kv_num(fs, b, "release_x", s->x0, "m");
	kv_num(fs, b, "release_y", s->y0, "m");
	kv_num(fs, b, "duration", r->o.duration, "s");
	kv_num(fs, b, "sample", r->ss, "s");
	kv_num(fs, b, "period", s->period, "s");
	for (int p = 0; p < PLENUM_REPORT_PORTIONS; p++) {
		char key[32];
		snprintf(key, sizeof key, "period_%d", p + 1);
		kv_num(fs, b, key, s->periods[p], "s");
	}
	kv_num(fs, b, "radial_step_mean", s->dr_mean, "m");
	kv_num(fs, b, "radial_step_sd", s->dr_sd, "m");
	kv_num(fs, b, "long_duration", r->o.long_duration, "s");
	kv_num(fs, b, "long_sample", r->ls, "s");
	kv_num(fs, b, "long_samples", (double)s->long_samples, "");
	kv_num(fs, b, "energy_drift", s->drift, "");
	kv_num(fs, b, "x_mean", s->x_mean, "m");
	kv_num(fs, b, "x_sd", s->x_sd, "m");
	kv_num(fs, b, "y_mean", s->y_mean, "m");
	kv_num(fs, b, "y_sd", s->y_sd, "m");
	kv_num(fs, b, "butterfly_duration", r->o.butterfly, "s");
	kv_num(fs, b, "butterfly_offset", r->o.offset, "m");
	kv_num(fs, b, "diverge_distance", r->o.diverge, "m");
	kv_num(fs, b, "divergence", s->divergence, "s");
	kv_num(fs, b, "entries_a", (double)s->entries_a, "");
	kv_num(fs, b, "entries_b", (double)s->entries_b, "");

	b = df_new(fs, "fig06_layout.tsv", "id\tx_m\ty_m\tdrill\tdiameter_m\n");
	for (size_t i = 0; i < r->d.nholes; i++) {
		const plenum_hole *h = &r->d.holes[i];
		double v[5] = {h->id, h->x, h->y, h->drill, plenum_hole_diameter(h)};
		df_row(fs, b, v, 5);
	}
	b = df_new(fs, "releases.tsv",
	           "release\tx0_m\ty0_m\treach_m\tcoverage\tentropy\tlyapunov_per_s\tzero_one\t"
	           "chaos\tchaotic\tfree_swing\tscore\n");
	for (unsigned k = 0; k < r->eo.releases; k++) {
		const plenum_eval_release *e = &r->rel[k];
		double v[12] = {k + 1,      e->x0,    e->y0,    e->reach,   e->coverage,   e->entropy,
		                e->lyapunov, e->zero_one, e->chaos, e->chaotic, e->free_swing, e->score};
		df_row(fs, b, v, 12);
	}
	b = df_new(fs, "fig06_trajectories.tsv", "release\tt_s\tx_m\ty_m\n");
	for (int k = 0; k < PLENUM_REPORT_RELEASES; k++)
		for (size_t i = 0; i < r->ft[k].n; i++) {
			double v[4] = {k + 1, r->ft[k].t[i], r->ft[k].x[i], r->ft[k].y[i]};
			df_row(fs, b, v, 4);
		}
	b = df_new(fs, "fig07_radial.tsv", "t_s\tr_m\n");
	for (size_t i = 0; i < r->run.n; i += per_second(r)) {
		double v[2] = {r->run.t[i], r->r[i]};
		df_row(fs, b, v, 2);
	}
	df_histogram(fs, "fig08_radial_steps.tsv", "m", &r->hdr);
	b = df_new(fs, "fig09_positions.tsv", "t_s\tx_m\ty_m\n");
	for (size_t i = 0; i < r->lr.n; i++) {
		double v[3] = {r->lr.t[i], r->lr.x[i], r->lr.y[i]};
		df_row(fs, b, v, 3);
	}
	df_histogram(fs, "fig09_x_histogram.tsv", "m", &r->hx);
	df_histogram(fs, "fig09_y_histogram.tsv", "m", &r->hy);
	b = df_new(fs, "fig10_butterfly.tsv", "t_s\tr_a_m\tr_b_m\tdistance_m\n");
	size_t n = r->ba.n < r->bb.n ? r->ba.n : r->bb.n;
	for (size_t i = 0; i < n; i++) {
		double v[4] = {r->ba.t[i], plenum_trajectory_r(&r->ba, i), plenum_trajectory_r(&r->bb, i),
		               hypot(r->ba.x[i] - r->bb.x[i], r->ba.y[i] - r->bb.y[i])};
		df_row(fs, b, v, 4);
	}
	b = df_new(fs, "table1_interactions.tsv", "start\tevent\tt_s\thole\tx_m\ty_m\tbefore_divergence\n");
	double until = s->divergence >= 0.0 ? s->divergence : r->o.butterfly;
	for (int w = 0; w < 2; w++) {
		const plenum_events *ev = w ? &r->eb : &r->ea;
		for (size_t i = 0; i < ev->n && fs->rc == 0; i++) {
			const plenum_event *e = &ev->items[i];
			char num[4][40];
			if (plenum_buf_printf(b, "%c\t%s\t%s\t%d\t%s\t%s\t%d\n", w ? 'b' : 'a',
			                      plenum_event_kind_to_string(e->kind),
			                      plenum_format_number(num[0], 40, e->t), e->hole_id,
			                      plenum_format_number(num[1], 40, e->x),
			                      plenum_format_number(num[2], 40, e->y), e->t <= until) < 0)
				fs->rc = PLENUM_ENOMEM;
		}
	}
	b = df_new(fs, "fig11_spectra.tsv", "portion\tt_start_s\tt_end_s\tfrequency_hz\tpower_m2\n");
	for (int p = 0; p < PLENUM_REPORT_PORTIONS; p++) {
		const plenum_spectrum *sp = &r->spec[p];
		for (size_t k = 0; k < sp->n; k++) {
			double v[5] = {p + 1, r->run.t[r->plo[p]], r->run.t[r->phi[p] - 1], sp->frequency[k],
			               sp->power[k]};
			df_row(fs, b, v, 5);
		}
	}
}

static void track_data(datafiles *fs, const plenum_report *r)
{
	const plenum_tracked_run *tr = &r->tr;
	const plenum_report_summary *s = &r->s;
	const char *u = tr->metric ? "m" : "px";
	char header[128];
	plenum_buf *b = df_new(fs, "summary.tsv", "key\tvalue\tunit\n");
	kv_str(fs, b, "track_path", r->track_path, "");
	kv_num(fs, b, "rows", (double)tr->rows, "");
	kv_num(fs, b, "positions", (double)tr->n, "");
	kv_num(fs, b, "missing", (double)tr->missing, "");
	kv_num(fs, b, "interval", tr->interval, "s");
	kv_num(fs, b, "mean_r", s->track_mean_r, u);
	kv_num(fs, b, "max_r", s->track_max_r, u);
	kv_num(fs, b, "x_mean", s->tx_mean, u);
	kv_num(fs, b, "x_sd", s->tx_sd, u);
	kv_num(fs, b, "y_mean", s->ty_mean, u);
	kv_num(fs, b, "y_sd", s->ty_sd, u);
	kv_num(fs, b, "radial_step_mean", s->tdr_mean, u);
	kv_num(fs, b, "radial_step_sd", s->tdr_sd, u);
	if (r->has_design) {
		design_summary_rows(fs, b, r);
		kv_num(fs, b, "compare_x0", s->sim_x0, "m");
		kv_num(fs, b, "compare_y0", s->sim_y0, "m");
		kv_num(fs, b, "compare_duration", r->o.duration, "s");
		kv_num(fs, b, "compare_samples", (double)r->cr.n, "");
		kv_num(fs, b, "ks_d", s->ks.d, "");
		kv_num(fs, b, "ks_p", s->ks.p, "");
		kv_num(fs, b, "ks_at", s->ks.x, "m");
	}
	snprintf(header, sizeof header, "frame\tt_s\tx_%s\ty_%s\n", u, u);
	b = df_new(fs, "fig03_positions.tsv", header);
	for (size_t i = 0; i < tr->n; i++) {
		double v[4] = {(double)tr->frame[i], tr->t[i], tr->x[i], tr->y[i]};
		df_row(fs, b, v, 4);
	}
	snprintf(header, sizeof header, "frame\tt_s\tr_%s\n", u);
	b = df_new(fs, "fig04_radial.tsv", header);
	for (size_t i = 0; i < tr->n; i++) {
		double v[3] = {(double)tr->frame[i], tr->t[i], tr->r[i]};
		df_row(fs, b, v, 3);
	}
	df_histogram(fs, "track_x_histogram.tsv", u, &r->thx);
	df_histogram(fs, "track_y_histogram.tsv", u, &r->thy);
	df_histogram(fs, "track_radial_steps.tsv", u, &r->thdr);
	if (!s->compared)
		return;
	b = df_new(fs, "compare_radial.tsv",
	           "bin_lo_m\tbin_hi_m\tmeasured_count\tsimulated_count\tmeasured_density_per_m\t"
	           "simulated_density_per_m\n");
	for (size_t i = 0; i < r->hm.bins; i++) {
		double lo = r->hm.lo + (double)i * r->hm.width;
		double v[6] = {lo, lo + r->hm.width, (double)r->hm.counts[i], (double)r->hs.counts[i],
		               (double)r->hm.counts[i] / ((double)r->hm.total * r->hm.width),
		               (double)r->hs.counts[i] / ((double)r->hs.total * r->hs.width)};
		df_row(fs, b, v, 6);
	}
	b = df_new(fs, "compare_simulated.tsv", "t_s\tx_m\ty_m\tr_m\n");
	for (size_t i = 0; i < r->cr.n; i++) {
		double v[4] = {r->cr.t[i], r->cr.x[i], r->cr.y[i], r->sr[i]};
		df_row(fs, b, v, 4);
	}
}

int plenum_report_write_data(const plenum_report *r, const char *dir)
{
	datafiles fs;
	plenum_atomic_file af[32];
	size_t opened = 0;
	struct stat st;
	int rc = 0;
	memset(&fs, 0, sizeof fs);
	for (size_t i = 0; i < 32; i++)
		af[i] = (plenum_atomic_file)PLENUM_ATOMIC_FILE_INIT;
	locale_t old = plenum_c_locale_push();
	if (r->full)
		design_data(&fs, r);
	else
		track_data(&fs, r);
	plenum_c_locale_pop(old);
	if (fs.rc < 0) {
		rc = plenum_error(PLENUM_ENOMEM, "out of memory");
		goto done;
	}
	if (mkdir(dir, 0777) < 0 && errno != EEXIST) {
		rc = plenum_error(PLENUM_EIO, "%s: cannot make the folder: %s", dir, strerror(errno));
		goto done;
	}
	if (stat(dir, &st) < 0 || !S_ISDIR(st.st_mode)) {
		rc = plenum_error(PLENUM_EIO, "%s: not a folder", dir);
		goto done;
	}
	/* Every file goes to its temporary first; only when all are written
	 * are they renamed into place, so a failure changes none. */
	for (size_t i = 0; i < fs.n && rc == 0; i++) {
		plenum_buf path = PLENUM_BUF_INIT;
		if (plenum_buf_printf(&path, "%s/%s", dir, fs.f[i].name) < 0)
			rc = plenum_error(PLENUM_ENOMEM, "out of memory");
		else if ((rc = plenum_atomic_open(&af[i], path.data)) == 0) {
			opened = i + 1;
			if (fs.f[i].b.len && fwrite(fs.f[i].b.data, 1, fs.f[i].b.len, af[i].f) != fs.f[i].b.len)
				rc = plenum_error(PLENUM_EIO, "%s: %s", path.data, strerror(errno));
		}
		plenum_buf_free(&path);
	}
	for (size_t i = 0; i < opened && rc == 0; i++)
		rc = plenum_atomic_flush(&af[i]);
	for (size_t i = 0; i < opened; i++) {
		if (rc == 0)
			rc = plenum_atomic_commit(&af[i]);
		else
			plenum_atomic_abort(&af[i]);
	}
done:
	for (size_t i = 0; i < fs.n; i++)
		plenum_buf_free(&fs.f[i].b);
	return rc;
}

/* ---- the PDF: common parts ---- */

#define PT_PER_M (72.0 / 0.0254)
#define MM 1e3 /* axes in mm show metres times this */

static const plenum_color ZONE = {0.85, 0.1, 0.1, 0.10};
static const plenum_color FAINT = {0.45, 0.45, 0.45, 1.0};

typedef struct {
	plenum_canvas *c;
	cairo_t *cr;
	const plenum_report *r;
	int page, pages;
	double W, H; /* pt */
	double L, R; /* pt, the text column */
	char name[PLENUM_NAME_MAX + 128];
} pdf;

static const char *fmt(char *buf, size_t n, const char *f, ...) __attribute__((format(printf, 3, 4)));
static const char *fmt(char *buf, size_t n, const char *f, ...)
{
	va_list ap;
	va_start(ap, f);
	vsnprintf(buf, n, f, ap);
	va_end(ap);
	return buf;
}

/* %g without the exponent's leading zeros: 1e-7, not 1e-07. */
static const char *num(char *buf, size_t n, double v)
{
	char tmp[40];
	snprintf(tmp, sizeof tmp, "%g", v);
	char *e = strchr(tmp, 'e');
	if (e) {
		char *d = e + 1;
		if (*d == '+')
			memmove(d, d + 1, strlen(d));
		else if (*d == '-')
			d++;
		while (d[0] == '0' && d[1])
			memmove(d, d + 1, strlen(d));
	}
	snprintf(buf, n, "%s", tmp);
	return buf;
}

static void page_begin(pdf *p, const char *title)
{
	char buf[64];
	if (p->page++ > 0)
		plenum_canvas_next_page(p->c);
	plenum_canvas_text(p->c, p->L, 34, 8, PLENUM_ALIGN_LEFT, 0, FAINT, p->name);
	plenum_canvas_text(p->c, p->R, 34, 8, PLENUM_ALIGN_RIGHT, 0, FAINT,
	                   fmt(buf, sizeof buf, "page %d of %d", p->page, p->pages));
	plenum_canvas_text(p->c, p->L, 64, 14, PLENUM_ALIGN_LEFT, 1, PLENUM_BLACK, title);
}

static double caption(pdf *p, double y, const char *f, ...) __attribute__((format(printf, 3, 4)));
static double caption(pdf *p, double y, const char *f, ...)
{
	char buf[3000];
	va_list ap;
	va_start(ap, f);
	vsnprintf(buf, sizeof buf, f, ap);
	va_end(ap);
	return plenum_canvas_paragraph(p->c, p->L, y, p->R - p->L, 9, PLENUM_BLACK, buf);
}

static double heading(pdf *p, double y, const char *text)
{
	plenum_canvas_text(p->c, p->L, y, 11, PLENUM_ALIGN_LEFT, 1, PLENUM_BLACK, text);
	return y + 16;
}

/* A row of cells at the x positions given; returns the next baseline. */
static double row(pdf *p, double y, const double *x, int n, const char *const *cells, int bold,
                  double size, plenum_color col)
{
	for (int i = 0; i < n; i++)
		if (cells[i])
			plenum_canvas_text(p->c, x[i], y, size, PLENUM_ALIGN_LEFT, bold, col, cells[i]);
	return y + 1.4 * size;
}

static plenum_axes axes_at(double left, double top, double w, double h, const char *title,
                           const char *xlabel, const char *ylabel)
{
	plenum_axes a = PLENUM_AXES_INIT;
	a.left = left;
	a.top = top;
	a.width = w;
	a.height = h;
	a.title = title;
	a.xlabel = xlabel;
	a.ylabel = ylabel;
	return a;
}

/* A dashed line between two data points. */
static void dashed(pdf *p, const plenum_axes *a, double x0, double y0, double x1, double y1,
                   plenum_color col)
{
	static const double dash[2] = {4.0, 3.0};
	double xs[2] = {x0, x1}, ys[2] = {y0, y1};
	cairo_save(p->cr);
	cairo_set_dash(p->cr, dash, 2, 0.0);
	plenum_axes_line(p->c, a, xs, ys, 2, col, 0.8);
	cairo_restore(p->cr);
}

/* The outline of the region (and optionally the sheet), in grey. */
static void draw_outline(pdf *p, const plenum_axes *a, int sheet)
{
	const plenum_design *d = &p->r->d;
	if (sheet) {
		double w = 0.5 * d->sheet.width, h = 0.5 * d->sheet.height;
		double xs[5] = {-w, w, w, -w, -w}, ys[5] = {-h, -h, h, h, -h};
		plenum_axes_line(p->c, a, xs, ys, 5, PLENUM_BLACK, 0.8);
	}
	if (d->region.shape == PLENUM_REGION_DISC) {
		enum { N = 181 };
		double xs[N], ys[N];
		for (int i = 0; i < N; i++) {
			xs[i] = d->region.radius * cos(2.0 * M_PI * i / (N - 1));
			ys[i] = d->region.radius * sin(2.0 * M_PI * i / (N - 1));
		}
		plenum_axes_line(p->c, a, xs, ys, N, PLENUM_GREY, 0.6);
	} else {
		double w = 0.5 * d->region.width, h = 0.5 * d->region.height;
		double xs[5] = {-w, w, w, -w, -w}, ys[5] = {-h, -h, h, h, -h};
		plenum_axes_line(p->c, a, xs, ys, 5, PLENUM_GREY, 0.6);
	}
}

/* Holes at their drills' true diameters; zones: the reach of each jet;
 * labels: "id #drill" beside each hole. */
static void draw_holes(pdf *p, const plenum_axes *a, int zones, int labels)
{
	const plenum_design *d = &p->r->d;
	char buf[32];
	if (zones)
		for (size_t i = 0; i < d->nholes; i++)
			plenum_axes_circle(p->c, a, d->holes[i].x, d->holes[i].y, d->pendulum.cone_radius,
			                   ZONE, 1, 0);
	for (size_t i = 0; i < d->nholes; i++)
		plenum_axes_circle(p->c, a, d->holes[i].x, d->holes[i].y,
		                   0.5 * plenum_hole_diameter(&d->holes[i]), PLENUM_RED, 1, 0);
	if (!labels)
		return;
	for (size_t i = 0; i < d->nholes; i++) {
		double px, py, qx, qy;
		const plenum_hole *h = &d->holes[i];
		plenum_axes_to_page(a, h->x, h->y, &px, &py);
		plenum_axes_to_page(a, h->x + 0.5 * plenum_hole_diameter(h), h->y, &qx, &qy);
		plenum_canvas_text(p->c, qx + 2.0, py - 2.0, 7, PLENUM_ALIGN_LEFT, 1, PLENUM_BLACK,
		                   fmt(buf, sizeof buf, "%d", h->id));
		plenum_canvas_text(p->c, qx + 2.0, py + 6.0, 6, PLENUM_ALIGN_LEFT, 0, FAINT,
		                   plenum_drill_name(buf, sizeof buf, h->drill));
	}
}

/* The data range of the region with a cone radius around it, in mm. */
static void region_range(const plenum_report *r, plenum_axes *a)
{
	double hx, hy, m = r->d.pendulum.cone_radius;
	plenum_region_half_extent(&r->d.region, &hx, &hy);
	a->x0 = -(hx + m) * MM;
	a->x1 = (hx + m) * MM;
	a->y0 = -(hy + m) * MM;
	a->y1 = (hy + m) * MM;
}

static void histogram_range(plenum_axes *a, const plenum_histogram *h)
{
	double top = 0.0;
	for (size_t i = 0; i < h->bins; i++)
		top = fmax(top, (double)h->counts[i]);
	top = fmax(top, plenum_histogram_normal(h, h->mean));
	a->x0 = h->lo * a->xscale;
	a->x1 = h->hi * a->xscale;
	a->y0 = 0.0;
	a->y1 = top > 0.0 ? 1.45 * top : 1.0; /* room for the legend */
}

/* The legend's fit label: the mean to the decimals of the sd's three
 * significant figures, so a mean of 1e-16 (a track's offsets from their own
 * mean) reads 0.0, not -1.39e-16; "fit:" when "normal fit:" would push the
 * legend (9 pt text, 34 pt of swatch and padding, 6 pt from the frame's
 * right edge) past the frame's left edge, where its swatch was clipped. */
static const char *fit_label(pdf *p, const plenum_axes *a, char *buf, size_t n,
                             const plenum_histogram *h, const char *unit, double scale)
{
	double mean = h->mean * scale, sd = h->sd * scale;
	int dec = sd > 0.0 && isfinite(sd) ? 2 - (int)floor(log10(sd)) : 3;
	dec = dec < 0 ? 0 : dec > 9 ? 9 : dec;
	if (fabs(mean) < 0.5 * pow(10.0, -dec))
		mean = 0.0; /* no "-0.0" */
	/* measured with a sign, so the x and y plots of a page word it alike */
	const char *what = "normal fit";
	fmt(buf, n, "normal fit: mean %.*f, sd %.3g %s", dec, -fabs(mean) - 1e-300, sd, unit);
	if (p->cr) {
		cairo_text_extents_t ext;
		cairo_save(p->cr);
		cairo_set_font_size(p->cr, 9.0);
		cairo_text_extents(p->cr, buf, &ext);
		cairo_restore(p->cr);
		if (ext.x_advance + 34.0 + 6.0 > a->fw)
			what = "fit";
	}
	fmt(buf, n, "%s: mean %.*f, sd %.3g %s", what, dec, mean, sd, unit);
	return buf;
}

/* The curve plenum_axes_histogram draws over a histogram: its normal fit. */
static double normal_fit(double x, const void *h)
{
	return plenum_histogram_normal(h, x);
}

/* A histogram with its normal fit and a legend. */
static void draw_histogram(pdf *p, plenum_axes *a, const plenum_histogram *h, const char *what,
                           const char *unit, double scale)
{
	char l1[96], l2[128];
	a->xscale = scale;
	histogram_range(a, h);
	plenum_axes_begin(p->c, a);
	plenum_axes_histogram(p->c, a, h->lo, h->hi, h->width, h->counts, h->bins,
	                      (plenum_color){0.55, 0.65, 0.9, 1.0}, h->sd > 0.0 ? normal_fit : NULL, h,
	                      PLENUM_RED);
	plenum_legend_entry le[2] = {
		{fmt(l1, sizeof l1, "%s (n = %zu)", what, h->total), (plenum_color){0.55, 0.65, 0.9, 1.0},
		 2},
		{fit_label(p, a, l2, sizeof l2, h, unit, scale), PLENUM_RED, 0}};
	plenum_axes_legend(p->c, a, le, 2);
	plenum_axes_end(p->c, a);
}

/* ---- the summary (the paper's Appendix V, with J) ---- */

static const char *exact(char *buf, size_t n, double v, plenum_quantity q)
{
	return plenum_format_exact(buf, n, v, q);
}

static void page_summary(pdf *p)
{
	const plenum_report *r = p->r;
	const plenum_design *d = &r->d;
	const plenum_eval_result *e = &r->s.eval;
	const plenum_report_summary *s = &r->s;
	char v[24][96], w[6][96];
	double y = 86;
	page_begin(p, "Summary: chaotic coverage and parameters");
	y = caption(p, y, "Design \"%s\"%s%s%s, %zu holes%s%s. %s", d->name,
	            r->design_path[0] ? " (" : "", r->design_path, r->design_path[0] ? ")" : "",
	            d->nholes, d->date[0] ? ", dated " : "", d->date,
	            r->full ? "Page 2 shows the layout; pages 3 to 7 repeat the paper's figures 6 to 11 "
	                      "and its Table I for this design."
	                    : "The pages after this one show the tracked run, and the last compares "
	                      "its radial distances with a simulation of this design.");
	y += 8;
	y = heading(p, y, "Chaotic coverage J");
	const double c3[3] = {p->L, p->L + 170, p->L + 250};
	const char *rows[][3] = {
		{"J (objective)", fmt(v[0], 96, "%.4f", e->objective),
		 "mean over releases of coverage times chaos weight"},
		{"coverage", fmt(v[1], 96, "%.4f", e->coverage),
		 "visited / reachable cells (cone radius / 4)"},
		{"entropy", fmt(v[2], 96, "%.4f", e->entropy), "of the visits, normalised"},
		{"largest Lyapunov exponent", fmt(v[3], 96, "%.4f 1/s", e->lyapunov),
		 "mean over releases (Benettin)"},
		{"0-1 test K", fmt(v[4], 96, "%.4f", e->zero_one), "Gottwald-Melbourne, mean"},
		{"chaotic fraction", fmt(v[5], 96, "%.4f", e->chaotic_fraction),
		 "releases judged chaotic by both tests"},
		{"free-swing fraction", fmt(v[6], 96, "%.4f", e->free_swing_fraction),
		 "releases that never meet a jet"},
		{"plenum pressure", fmt(v[7], 96, "%.1f Pa", e->plenum_pressure),
		 d->air.supply == PLENUM_SUPPLY_FLOW ? "derived from the flow and the holes"
		                                     : "as given (pressure supply)"},
		{"settings",
		 fmt(v[8], 96, "%u releases from rest, %g s each at dt %g ms, seed %llu, model %s",
		     e->releases, e->duration, e->dt * 1e3, (unsigned long long)e->seed,
		     plenum_model_kind_to_string(r->o.model)),
		 NULL},
	};
	for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++)
		y = row(p, y, c3, 3, rows[i], 0, 9, PLENUM_BLACK);
	y += 8;
	y = heading(p, y, "Validity");
	if (!s->violations) {
		y = caption(p, y, "Valid: every hole lies inside the array region and on the sheet, is "
		            "drilled with an allowed number drill, and keeps the minimum spacing.");
	} else {
		y = caption(p, y, "Invalid: %zu violation%s (scored all the same).", s->violations,
		            s->violations == 1 ? "" : "s");
		size_t shown = r->viol.count < 4 ? r->viol.count : 4;
		for (size_t i = 0; i < shown; i++)
			y = plenum_canvas_paragraph(p->c, p->L + 12, y, p->R - p->L - 12, 8, PLENUM_RED,
			                            r->viol.items[i].message);
		if (s->violations > shown)
			y = caption(p, y, "... and %zu more (plenum check lists them all).",
			            s->violations - shown);
	}
	y += 8;
	y = heading(p, y, "Parameters (as the paper's Appendix V)");
	const double c4[4] = {p->L, p->L + 170, p->L + 290, p->L + 340};
	const char *hdr[4] = {"Parameter", "Value", "Unit", "As given"};
	y = row(p, y, c4, 4, hdr, 1, 8.5, PLENUM_BLACK);
	char region[96], regionx[96], drills[96], supply[96];
	if (d->region.shape == PLENUM_REGION_DISC) {
		fmt(region, 96, "disc, radius %.7g", d->region.radius);
		exact(regionx, 96, d->region.radius, PLENUM_QTY_LENGTH);
	} else {
		fmt(region, 96, "%.7g x %.7g", d->region.width, d->region.height);
		char a[40], b[40];
		fmt(regionx, 96, "%s x %s", exact(a, 40, d->region.width, PLENUM_QTY_LENGTH),
		    exact(b, 40, d->region.height, PLENUM_QTY_LENGTH));
	}
	if (plenum_drill_set_format(drills, 96, &d->drills) < 0)
		fmt(drills, 96, "%zu drills", d->drills.count);
	if (d->air.supply == PLENUM_SUPPLY_FLOW)
		fmt(supply, 96, "flow %.4g m^3/s, Cd %.3g", d->air.flow, d->air.discharge);
	else
		fmt(supply, 96, "fixed plenum pressure");
	char sx[40], sy[40];
	const char *prm[][4] = {
		{"Number of apertures", fmt(v[10], 96, "%zu", d->nholes), "", ""},
		{"Pendulum length", fmt(v[11], 96, "%.7g", d->pendulum.length), "m",
		 exact(w[0], 96, d->pendulum.length, PLENUM_QTY_LENGTH)},
		{"Aperture array region", region, "m", regionx},
		{"Sheet", fmt(v[12], 96, "%.7g x %.7g", d->sheet.width, d->sheet.height), "m",
		 fmt(w[1], 96, "%s x %s", exact(sx, 40, d->sheet.width, PLENUM_QTY_LENGTH),
		     exact(sy, 40, d->sheet.height, PLENUM_QTY_LENGTH))},
		{"Minimum hole spacing", fmt(v[13], 96, "%.7g", d->min_spacing), "m",
		 exact(w[2], 96, d->min_spacing, PLENUM_QTY_LENGTH)},
		{"Drills (ANSI number)", drills, "", ""},
		{"Pendulum mass", fmt(v[14], 96, "%.7g", d->pendulum.mass), "kg",
		 exact(w[3], 96, d->pendulum.mass, PLENUM_QTY_MASS)},
		{"Cone radius", fmt(v[15], 96, "%.7g", d->pendulum.cone_radius), "m",
		 exact(w[4], 96, d->pendulum.cone_radius, PLENUM_QTY_LENGTH)},
		{"Cone apex half angle", fmt(v[16], 96, "%.7g", d->pendulum.cone_half_angle * 180.0 / M_PI),
		 "deg", exact(w[5], 96, d->pendulum.cone_half_angle, PLENUM_QTY_ANGLE)},
		{"Gravitational acceleration (g)", fmt(v[17], 96, "%.7g", d->air.gravity), "m/s^2", ""},
		{"Air supply", supply, "", ""},
		{"Plenum pressure", fmt(v[18], 96, "%.7g", e->plenum_pressure), "Pa", ""},
		{"Atmospheric pressure", fmt(v[19], 96, "%.7g", d->air.ambient_pressure), "Pa", ""},
		{"Air density", fmt(v[20], 96, "%.7g", d->air.density), "kg/m^3", ""},
		{"Model and integrator", plenum_model_kind_to_string(r->o.model), "",
		 plenum_model_kind_integrator(r->o.model)},
		{"Time step (every run, J's too)", fmt(v[21], 96, "%.7g", r->dt), "s", ""},
		{"Small-swing period 2 pi sqrt(L/g)", fmt(v[22], 96, "%.5g", plenum_model_period(r->m)),
		 "s", ""},
	};
	for (size_t i = 0; i < sizeof prm / sizeof prm[0]; i++)
		y = row(p, y, c4, 4, prm[i], 0, 8.5, PLENUM_BLACK);
	if (!r->full)
		return;
	y += 8;
	y = heading(p, y, "Runs of this report");
	char t[8][160];
	const char *runs[][2] = {
		{"Representative release", fmt(t[0], 160, "J's release %u, from rest at (%.2f, %.2f) mm "
		                               "(the first that meets a jet)",
		                               s->release + 1, s->x0 * MM, s->y0 * MM)},
		{"Figs. 7, 8 and 11", fmt(t[1], 160, "%g s sampled every %g s; dominant period of r %.4g s",
		                          r->o.duration, r->ss, s->period)},
		{"Fig. 9 (long run)", fmt(t[2], 160, "%g s sampled every %g s (%zu samples); energy drift "
		                          "%.2g",
		                          r->o.long_duration, r->ls, s->long_samples, s->drift)},
		{"Fig. 10 (butterfly)",
		 s->divergence >= 0.0
		     ? fmt(t[3], 160, "%g s, starts %s m apart; farther than %g mm apart at %.2f s",
		           r->o.butterfly, num(t[5], 160, r->o.offset), r->o.diverge * MM, s->divergence)
		     : fmt(t[3], 160, "%g s, starts %s m apart; never farther than %g mm apart",
		           r->o.butterfly, num(t[5], 160, r->o.offset), r->o.diverge * MM)},
		{"Fig. 6", fmt(t[4], 160, "J's first %d releases, %g s at dt %g ms each",
		               PLENUM_REPORT_RELEASES, e->duration, e->dt * 1e3)},
	};
	const double c2[2] = {p->L, p->L + 130};
	for (size_t i = 0; i < sizeof runs / sizeof runs[0]; i++)
		y = row(p, y, c2, 2, runs[i], 0, 8.5, PLENUM_BLACK);
}

/* ---- the layout and fig. 6 ---- */

static void release_marks(pdf *p, const plenum_axes *a, int numbered)
{
	const plenum_report *r = p->r;
	char buf[8];
	for (int k = 0; k < PLENUM_REPORT_RELEASES; k++) {
		plenum_axes_points(p->c, a, &r->fx[k], &r->fy[k], 1, PLENUM_GREEN, 3.0);
		if (numbered) {
			double px, py;
			plenum_axes_to_page(a, r->fx[k], r->fy[k], &px, &py);
			plenum_canvas_text(p->c, px - 4.0, py - 4.0, 8, PLENUM_ALIGN_RIGHT, 1, PLENUM_GREEN,
			                   fmt(buf, sizeof buf, "%c", 'a' + k));
		}
	}
	double px, py;
	plenum_axes_to_page(a, r->s.x0, r->s.y0, &px, &py);
	cairo_save(p->cr);
	cairo_set_source_rgb(p->cr, 0.1, 0.55, 0.2);
	cairo_set_line_width(p->cr, 0.8);
	cairo_new_path(p->cr);
	cairo_arc(p->cr, px, py, 6.0, 0, 2 * M_PI);
	cairo_stroke(p->cr);
	cairo_restore(p->cr);
}

static void page_layout(pdf *p)
{
	const plenum_report *r = p->r;
	const plenum_design *d = &r->d;
	char l[2][96];
	page_begin(p, "Layout: holes at true size, numbered, with drills");
	plenum_axes a = axes_at(p->L + 45, 96, p->R - p->L - 55, p->R - p->L - 55, NULL, "x (mm)",
	                        "y (mm)");
	a.xscale = a.yscale = MM;
	a.equal = 1;
	region_range(r, &a);
	plenum_axes_fit(&a, r->fx, r->fy, PLENUM_REPORT_RELEASES);
	a.y1 += 0.2 * (a.y1 - a.y0); /* room for the legend above the holes */
	plenum_axes_begin(p->c, &a);
	draw_outline(p, &a, 1);
	draw_holes(p, &a, 1, 1);
	release_marks(p, &a, 1);
	plenum_legend_entry le[4] = {
		{"hole at true size: id, #drill", PLENUM_RED, 2},
		{fmt(l[0], 96, "reach of its jet (cone radius %g mm)", d->pendulum.cone_radius * MM),
		 (plenum_color){0.85, 0.1, 0.1, 0.25}, 2},
		{"release points a-d of fig. 6 (ringed: figs. 7-11)", PLENUM_GREEN, 1},
		{"array region", PLENUM_GREY, 0}};
	plenum_axes_legend(p->c, &a, le, 4);
	plenum_axes_end(p->c, &a);
	double y = a.fy0 + a.fh + 52;
	double dmin = INFINITY, dmax = 0.0;
	for (size_t i = 0; i < d->nholes; i++) {
		dmin = fmin(dmin, plenum_hole_diameter(&d->holes[i]));
		dmax = fmax(dmax, plenum_hole_diameter(&d->holes[i]));
	}
	caption(p, y,
	        "The top sheet seen from above, from the drilled side (+x right, +y away from the "
	        "operator), origin at the centre of the array. Each hole is drawn at its drill's true "
	        "diameter (%s) and labelled with its id and ANSI number drill; the shaded discs show "
	        "where each jet reaches the cone. The green points are the release points of fig. 6 "
	        "(from rest); the ringed one starts figs. 7 to 11. Hole positions are listed in "
	        "fig06_layout.tsv with --data.",
	        d->nholes ? fmt(l[1], 96, "%.2f to %.2f mm", dmin * MM, dmax * MM) : "no holes");
}

static void page_fig6(pdf *p)
{
	const plenum_report *r = p->r;
	char title[96], note[160];
	page_begin(p, "Trajectories from four release points");
	double w = 195, gapx = 62, top0 = 100, gapy = 98;
	for (int k = 0; k < PLENUM_REPORT_RELEASES; k++) {
		double left = p->L + 45 + (k % 2) * (w + gapx);
		double top = top0 + (k / 2) * (w + gapy);
		plenum_axes a = axes_at(left, top, w, w,
		                        fmt(title, sizeof title, "(%c) release %d at (%.1f, %.1f) mm",
		                            'a' + k, k + 1, r->fx[k] * MM, r->fy[k] * MM),
		                        "x (mm)", "y (mm)");
		a.xscale = a.yscale = MM;
		a.equal = 1;
		region_range(r, &a);
		plenum_axes_fit(&a, r->ft[k].x, r->ft[k].y, r->ft[k].n);
		plenum_axes_pad(&a, 0.03);
		plenum_axes_begin(p->c, &a);
		draw_outline(p, &a, 0);
		draw_holes(p, &a, 0, 0);
		plenum_axes_line(p->c, &a, r->ft[k].x, r->ft[k].y, r->ft[k].n, PLENUM_BLUE, 0.3);
		plenum_axes_points(p->c, &a, &r->fx[k], &r->fy[k], 1, PLENUM_GREEN, 2.5);
		plenum_axes_end(p->c, &a);
		if ((unsigned)k < r->eo.releases) {
			const plenum_eval_release *e = &r->rel[k];
			if (e->free_swing)
				fmt(note, sizeof note, "free swing: never within %g mm of a hole",
				    r->d.pendulum.cone_radius * MM);
			else
				fmt(note, sizeof note, "coverage %.2f, lambda %.2f/s, K %.2f, score %.2f",
				    e->coverage, e->lyapunov, e->zero_one, e->score);
			plenum_canvas_text(p->c, a.fx0 + 0.5 * a.fw, a.fy0 + a.fh + 44, 8,
			                   PLENUM_ALIGN_CENTRE, 0, PLENUM_BLACK, note);
		}
	}
	caption(p, top0 + 2 * w + gapy + 66,
	        "Fig. 6. The pendulum's tip over %g s from rest at the first four of J's release points "
	        "(seed %llu), holes in red at true size: the trajectories J scores, integrated at dt "
	        "%g ms. Under each, that release's share of J: the fraction of its reachable disc "
	        "visited, its largest Lyapunov exponent, the 0-1 test's K and its score (coverage "
	        "times chaos weight). As in the paper, a release can swing free of every jet.",
	        r->eo.duration, (unsigned long long)r->eo.seed, r->eo.dt * 1e3);
}

/* J against the valve's setting, the band about the recommended one. */
static void page_valve(pdf *p)
{
	const plenum_report *r = p->r;
	const plenum_eval_result *e = &r->s.eval;
	char ttl[128];
	page_begin(p, "The valve: J against the plenum pressure");
	unsigned n = e->valve_points;
	plenum_axes a = axes_at(p->L + 45, 110, p->R - p->L - 50, 300,
	                        fmt(ttl, sizeof ttl, "J at each setting up to %.1f Pa (the valve open)",
	                            e->max_pressure),
	                        "plenum pressure above ambient (Pa)", "J");
	a.x0 = 0.0;
	a.x1 = e->max_pressure > 0 ? e->max_pressure * 1.05 : 1.0;
	a.y0 = 0.0;
	a.y1 = 1.0;
	plenum_axes_begin(p->c, &a);
	if (n > 1)
		plenum_axes_line(p->c, &a, e->valve_pressure, e->valve_j, n, PLENUM_BLUE, 0.8);
	plenum_axes_points(p->c, &a, e->valve_pressure, e->valve_j, n, PLENUM_BLUE, 2.5);
	double lo = e->recommended_pressure / PLENUM_VALVE_BAND;
	double hi = fmin(e->recommended_pressure * PLENUM_VALVE_BAND, e->max_pressure);
	double bx[2] = {lo, hi}, by[2] = {e->objective, e->objective};
	plenum_axes_line(p->c, &a, bx, by, 2, PLENUM_RED, 1.2);
	double rx = e->recommended_pressure, ry = 0.0;
	for (unsigned k = 0; k < n; k++)
		if (e->valve_pressure[k] == rx)
			ry = e->valve_j[k];
	plenum_axes_points(p->c, &a, &rx, &ry, 1, PLENUM_RED, 4.0);
	plenum_axes_end(p->c, &a);
	caption(p, 110 + 300 + 56,
	        "J of the design's releases (blue) at each setting of the valve the score tries: "
	        "settings where the mean hole's kappa, the jet's push over the spring's pull at one "
	        "cone radius, is a power of sqrt(2) from 1/4 to 4, and the valve open. The design's J, "
	        "%.4f, is the mean over the band of a factor sqrt(2) either side of the recommended "
	        "setting (red line): %.1f Pa above ambient, %.1f mm of water on a manometer, kappa "
	        "%.2f. The other figures of this report show the motion at that setting.",
	        e->objective, e->recommended_pressure, e->recommended_pressure / 9.80665, e->kappa);
}

/* ---- figs. 7 to 9 ---- */

static void page_fig7_8(pdf *p)
{
	const plenum_report *r = p->r;
	const plenum_report_summary *s = &r->s;
	char t8[96];
	page_begin(p, "Radial distance sampled each second");
	size_t step = per_second(r), n = (r->run.n + step - 1) / step;
	double *t = malloc((n ? n : 1) * sizeof *t), *rr = malloc((n ? n : 1) * sizeof *rr);
	if (t && rr) {
		for (size_t i = 0; i < n; i++) {
			t[i] = r->run.t[i * step];
			rr[i] = r->r[i * step];
		}
		plenum_axes a = axes_at(p->L + 45, 96, p->R - p->L - 50, 200,
		                        "Fig. 7: radial distance of the tip, sampled each second",
		                        "t (s)", "r (mm)");
		a.yscale = MM;
		a.x0 = 0.0;
		a.x1 = r->o.duration;
		a.y0 = 0.0;
		a.y1 = max_of(rr, n) * MM * 1.05;
		plenum_axes_begin(p->c, &a);
		plenum_axes_line(p->c, &a, t, rr, n, PLENUM_BLUE, 0.6);
		plenum_axes_points(p->c, &a, t, rr, n, PLENUM_BLUE, 0.9);
		plenum_axes_end(p->c, &a);
	}
	free(t);
	free(rr);
	caption(p, 96 + 200 + 50,
	        "Fig. 7. Distance r of the cone's tip from the rest position, sampled at one-second "
	        "intervals over %g s, from rest at (%.2f, %.2f) mm (release %u). The small-swing period "
	        "is %.4g s; r repeats twice a swing.",
	        r->o.duration, s->x0 * MM, s->y0 * MM, s->release + 1, plenum_model_period(r->m));
	plenum_axes b = axes_at(p->L + 45, 430, p->R - p->L - 50, 200,
	                        fmt(t8, sizeof t8, "Fig. 8: differences in radial position at %g s",
	                            r->ss),
	                        "change of r between samples (mm)", "count");
	draw_histogram(p, &b, &r->hdr, "steps of r", "mm", MM);
	caption(p, 430 + 200 + 50,
	        "Fig. 8. Histogram of the difference in radial position between samples %g s apart "
	        "over the same %g s run, with the normal distribution of the same mean and standard "
	        "deviation (%.3g mm and %.3g mm; Kolmogorov-Smirnov distance to it %.3f). The paper "
	        "reads its normal shape as a diminished probability of circular orbits about the rest "
	        "position.",
	        r->ss, r->o.duration, s->dr_mean * MM, s->dr_sd * MM, r->ks_dr.d);
}

static void page_fig9(pdf *p)
{
	const plenum_report *r = p->r;
	const plenum_report_summary *s = &r->s;
	char title[120];
	page_begin(p, fmt(title, sizeof title, "Positions sampled every %g s over a %g s run", r->ls,
	                  r->o.long_duration));
	double w = 195;
	plenum_axes ax = axes_at(p->L + 45, 100, w, 190, "Fig. 9: x-positions", "x (mm)", "count");
	draw_histogram(p, &ax, &r->hx, "x", "mm", MM);
	plenum_axes ay = axes_at(p->L + 45 + w + 62, 100, w, 190, "Fig. 9: y-positions", "y (mm)",
	                         "count");
	draw_histogram(p, &ay, &r->hy, "y", "mm", MM);
	double y = caption(p, 100 + 190 + 50,
	                   "Fig. 9. Left, histogram of x-positions, and right, of y-positions, taken "
	                   "every %g s over the course of a %g s simulation from rest at (%.2f, %.2f) mm "
	                   "(%zu samples). The lines are normal fits: x mean %.2f mm, sd %.2f mm "
	                   "(Kolmogorov-Smirnov distance %.3f); y mean %.2f mm, sd %.2f mm (%.3f). "
	                   "The run keeps only these samples; its energy drifted by at most %.2g of "
	                   "its start.",
	                   r->ls, r->o.long_duration, s->x0 * MM, s->y0 * MM, s->long_samples,
	                   s->x_mean * MM, s->x_sd * MM, r->ks_x.d, s->y_mean * MM, s->y_sd * MM,
	                   r->ks_y.d, s->drift);
	double side = 250;
	plenum_axes a = axes_at(p->L + 0.5 * (p->R - p->L - side) + 20, y + 24, side, side,
	                        "The same samples over the layout", "x (mm)", "y (mm)");
	a.xscale = a.yscale = MM;
	a.equal = 1;
	region_range(r, &a);
	plenum_axes_fit(&a, r->lr.x, r->lr.y, r->lr.n);
	plenum_axes_pad(&a, 0.03);
	plenum_axes_begin(p->c, &a);
	draw_outline(p, &a, 0);
	draw_holes(p, &a, 1, 0);
	plenum_axes_points(p->c, &a, r->lr.x, r->lr.y, r->lr.n, PLENUM_BLUE, 0.9);
	plenum_axes_end(p->c, &a);
}

/* ---- fig. 10 and Table I ---- */

/* The cone entries of a butterfly start up to time until. */
static size_t entries(const plenum_events *ev, double until, const plenum_event **out, size_t max)
{
	size_t n = 0;
	for (size_t i = 0; i < ev->n && n < max; i++)
		if (ev->items[i].kind == PLENUM_EVENT_ENTER && ev->items[i].t <= until)
			out[n++] = &ev->items[i];
	return n;
}

static void page_fig10(pdf *p)
{
	const plenum_report *r = p->r;
	const plenum_report_summary *s = &r->s;
	char title[120], la[96], lb[96], cells[10][32], note[96];
	char off[40];
	num(off, sizeof off, r->o.offset);
	page_begin(p, fmt(title, sizeof title, "Butterfly experiment: two starts %s m apart", off));
	size_t n = r->ba.n < r->bb.n ? r->ba.n : r->bb.n;
	double *ra = malloc((n ? n : 1) * sizeof *ra), *rb = malloc((n ? n : 1) * sizeof *rb);
	const plenum_event **ea = malloc(TABLE_ROWS_MAX * sizeof *ea);
	const plenum_event **eb = malloc(TABLE_ROWS_MAX * sizeof *eb);
	if (!ra || !rb || !ea || !eb)
		goto done;
	for (size_t i = 0; i < n; i++) {
		ra[i] = plenum_trajectory_r(&r->ba, i);
		rb[i] = plenum_trajectory_r(&r->bb, i);
	}
	plenum_axes a = axes_at(p->L + 45, 96, p->R - p->L - 50, 180,
	                        "Fig. 10: radial distance of two starts against time", "t (s)",
	                        "r (mm)");
	a.yscale = MM;
	a.x0 = 0.0;
	a.x1 = r->o.butterfly;
	a.y0 = 0.0;
	a.y1 = fmax(max_of(ra, n), max_of(rb, n)) * MM * 1.18;
	plenum_axes_begin(p->c, &a);
	plenum_axes_line(p->c, &a, r->ba.t, ra, n, PLENUM_BLUE, 0.7);
	plenum_axes_line(p->c, &a, r->bb.t, rb, n, PLENUM_RED, 0.7);
	if (s->divergence >= 0.0) {
		dashed(p, &a, s->divergence, 0.0, s->divergence, a.y1 / MM, PLENUM_BLACK);
		char buf[64];
		plenum_axes_text(p->c, &a, s->divergence, 0.93 * a.y1 / MM, 8, PLENUM_ALIGN_RIGHT,
		                 PLENUM_BLACK, fmt(buf, sizeof buf, "%.2f s ", s->divergence));
	}
	plenum_legend_entry le[2] = {
		{fmt(la, sizeof la, "A: from (%.7f, %.7f) m", s->x0, s->y0), PLENUM_BLUE, 0},
		{fmt(lb, sizeof lb, "B: from (%.7f, %.7f) m", s->x0 + r->o.offset, s->y0), PLENUM_RED, 0}};
	plenum_axes_legend(p->c, &a, le, 2);
	plenum_axes_end(p->c, &a);

	double until = s->divergence >= 0.0 ? s->divergence : r->o.butterfly;
	size_t na = entries(&r->ea, until, ea, TABLE_ROWS_MAX);
	size_t nb = entries(&r->eb, until, eb, TABLE_ROWS_MAX);
	size_t rows = na > nb ? na : nb, first = rows;
	for (size_t i = 0; i < rows && first == rows; i++)
		if (i >= na || i >= nb || ea[i]->hole_id != eb[i]->hole_id)
			first = i;
	double y = a.fy0 + a.fh + 46;
	if (s->divergence >= 0.0)
		y = caption(p, y,
		            "Fig. 10. Distance of the tip from the rest position, sampled every %g s for "
		            "%g s, for two starts at rest %s m apart. They are first farther than %g mm "
		            "apart at %.2f s (a Lyapunov exponent lambda predicts about ln(%g / %s) / "
		            "lambda = %.3g s for lambda = %.3g/s, J's mean).",
		            r->ss, r->o.butterfly, off, r->o.diverge * MM, s->divergence,
		            r->o.diverge, off,
		            s->eval.lyapunov > 0.0 ? log(r->o.diverge / r->o.offset) / s->eval.lyapunov
		                                   : INFINITY,
		            s->eval.lyapunov);
	else
		y = caption(p, y,
		            "Fig. 10. Distance of the tip from the rest position, sampled every %g s for "
		            "%g s, for two starts at rest %s m apart. They never come farther than %g mm "
		            "apart in that time.",
		            r->ss, r->o.butterfly, off, r->o.diverge * MM);
	y += 10;
	plenum_canvas_text(p->c, p->L, y, 11, PLENUM_ALIGN_LEFT, 1, PLENUM_BLACK,
	                   "Table I: hole interactions before the divergence");
	y += 15;
	if (first < rows)
		y = caption(p, y,
		            "Each row is the tip entering a hole's cone radius. Before %.2f s, start A "
		            "meets a jet %zu times and start B %zu times; the sequences first part at "
		            "entry %zu (in red), %s.",
		            until, na, nb, first + 1,
		            first < na && first < nb
		                ? fmt(la, sizeof la, "hole %d against hole %d", ea[first]->hole_id,
		                      eb[first]->hole_id)
		                : fmt(la, sizeof la, "where only start %c meets hole %d",
		                      first < na ? 'A' : 'B',
		                      first < na ? ea[first]->hole_id : eb[first]->hole_id));
	else
		y = caption(p, y,
		            "Each row is the tip entering a hole's cone radius. Before %.2f s both starts "
		            "meet the same %zu jets in the same order; they part between entries, where "
		            "the jets' pushes differ slightly.",
		            until, na);
	y += 4;
	size_t budget = (size_t)fmax(4.0, floor((p->H - 50 - y) / 11.0) - 2);
	size_t start = 0;
	if (rows > budget) {
		size_t want = first < rows ? first + 4 : rows;
		start = want > budget ? want - budget : 0;
		if (start + budget > rows)
			start = rows - budget;
	}
	size_t end = rows < start + budget ? rows : start + budget;
	double cw = (p->R - p->L) / 10.0;
	double cx[10];
	for (int i = 0; i < 10; i++)
		cx[i] = p->L + cw * i + (i >= 5 ? 8 : 0);
	const char *top[2] = {"start A", "start B"};
	const double tx[2] = {cx[0], cx[5]};
	row(p, y, tx, 2, top, 1, 8.5, PLENUM_BLACK);
	y += 12;
	const char *hdr[10] = {"entry", "t (s)", "hole", "cone-x (m)", "cone-y (m)",
	                       "entry", "t (s)", "hole", "cone-x (m)", "cone-y (m)"};
	y = row(p, y, cx, 10, hdr, 1, 8, PLENUM_BLACK);
	if (start > 0)
		y = row(p, y, cx, 1,
		        (const char *[]){fmt(note, sizeof note,
		                             "(%zu earlier rows: table1_interactions.tsv with --data)",
		                             start)},
		        0, 8, FAINT);
	for (size_t i = start; i < end; i++) {
		const char *c[10] = {NULL};
		for (int w = 0; w < 2; w++) {
			const plenum_event *e = w ? (i < nb ? eb[i] : NULL) : (i < na ? ea[i] : NULL);
			if (!e)
				continue;
			c[5 * w + 0] = fmt(cells[5 * w + 0], 32, "%zu", i + 1);
			c[5 * w + 1] = fmt(cells[5 * w + 1], 32, "%.3f", e->t);
			c[5 * w + 2] = fmt(cells[5 * w + 2], 32, "%d", e->hole_id);
			c[5 * w + 3] = fmt(cells[5 * w + 3], 32, "%.6f", e->x);
			c[5 * w + 4] = fmt(cells[5 * w + 4], 32, "%.6f", e->y);
		}
		y = row(p, y, cx, 10, c, 0, 8, i == first ? PLENUM_RED : PLENUM_BLACK);
	}
done:
	free(ra);
	free(rb);
	free(ea);
	free(eb);
}

/* ---- fig. 11 ---- */

static void page_fig11(pdf *p)
{
	const plenum_report *r = p->r;
	const plenum_report_summary *s = &r->s;
	static const plenum_color cols[PLENUM_REPORT_PORTIONS] = {
		{0.1, 0.25, 0.8, 1.0}, {0.85, 0.1, 0.1, 1.0}, {0.1, 0.55, 0.2, 1.0}, {0.95, 0.5, 0.05, 1.0}};
	char labels[PLENUM_REPORT_PORTIONS][96];
	plenum_legend_entry le[PLENUM_REPORT_PORTIONS];
	size_t nle = 0;
	page_begin(p, "DFT of the radial distance");
	double f2 = 2.0 / plenum_model_period(r->m); /* r repeats twice a swing */
	double nyq = 0.5 / r->ss;
	double fmax_ = fmin(nyq, fmax(3.0, 2.0 * f2));
	plenum_axes a = axes_at(p->L + 45, 96, p->R - p->L - 50, 280,
	                        "Fig. 11: DFT of r over portions of the run, DC removed",
	                        "frequency (Hz)", "power (of each portion's peak)");
	a.x0 = 0.0;
	a.x1 = fmax_;
	a.y0 = 0.0;
	a.y1 = 1.08;
	plenum_axes_begin(p->c, &a);
	dashed(p, &a, f2, 0.0, f2, 1.08, PLENUM_GREY);
	plenum_axes_text(p->c, &a, f2, 0.62, 8, PLENUM_ALIGN_LEFT, FAINT, " 2/T: free swing");
	for (int k = 0; k < PLENUM_REPORT_PORTIONS; k++) {
		const plenum_spectrum *sp = &r->spec[k];
		if (sp->n < 2)
			continue;
		double peak = 0.0;
		for (size_t i = 1; i < sp->n; i++)
			peak = fmax(peak, sp->power[i]);
		double *y = malloc(sp->n * sizeof *y);
		if (!y)
			continue;
		for (size_t i = 0; i < sp->n; i++)
			y[i] = peak > 0.0 ? sp->power[i] / peak : 0.0;
		y[0] = 0.0;
		plenum_axes_line(p->c, &a, sp->frequency, y, sp->n, cols[k], 0.8);
		free(y);
		le[nle].label = fmt(labels[k], 96, "%.0f-%.0f s: period %.4g s", r->run.t[r->plo[k]],
		                    r->run.t[r->phi[k] - 1], s->periods[k]);
		le[nle].col = cols[k];
		le[nle].kind = 0;
		nle++;
	}
	plenum_axes_legend(p->c, &a, le, nle);
	plenum_axes_end(p->c, &a);
	caption(p, 96 + 280 + 50,
	        "Fig. 11. Discrete Fourier transform (FFTW), mean removed, of the distance r of the tip "
	        "from the rest position, sampled every %g s, over %d consecutive portions of the %g s "
	        "run of fig. 7, each scaled to its own peak. The dominant period of r is %.4g s over "
	        "the whole run, its peak refined by a parabola through the neighbouring bins. A swing "
	        "through the rest position repeats r twice a period, so a pendulum of small-swing "
	        "period T = %.4g s shows near 2/T = %.3g Hz; the jets spread and shift the peak.",
	        r->ss, PLENUM_REPORT_PORTIONS, r->o.duration, s->period, plenum_model_period(r->m),
	        f2);
}

/* ---- a tracked run: the paper's figs. 3 and 4, histograms, comparison ---- */

static void page_track_summary(pdf *p)
{
	const plenum_report *r = p->r;
	const plenum_tracked_run *tr = &r->tr;
	const plenum_report_summary *s = &r->s;
	const char *u = tr->metric ? "mm" : "px";
	double f = tr->metric ? MM : 1.0;
	char v[16][128];
	page_begin(p, "Tracked run: summary");
	double y = caption(p, 86,
	                   "The tip of a filmed pendulum, as `plenum track` found it frame by frame%s%s%s. "
	                   "Positions are offsets from the rest position, %s.",
	                   r->track_path[0] ? " (" : "", r->track_path, r->track_path[0] ? ")" : "",
	                   tr->metric ? "in millimetres (the table's _mm columns)"
	                              : "in pixels (the table has no _mm columns)");
	y += 8;
	y = heading(p, y, "The run");
	const double c2[2] = {p->L, p->L + 170};
	double span = tr->t[tr->n - 1] - tr->t[0];
	const char *rows[][2] = {
		{"frames in the table", fmt(v[0], 128, "%zu", tr->rows)},
		{"with a position", fmt(v[1], 128, "%zu", tr->n)},
		{"missing", fmt(v[2], 128, "%zu (%.1f %%)", tr->missing,
		                100.0 * (double)tr->missing / (double)tr->rows)},
		{"interval", fmt(v[3], 128, "%g s", tr->interval)},
		{"time covered", fmt(v[4], 128, "%.1f s to %.1f s (%.1f s)", tr->t[0], tr->t[tr->n - 1],
		                     span)},
		{"radial deviation", fmt(v[5], 128, "mean %.3g %s, largest %.3g %s",
		                         s->track_mean_r * f, u, s->track_max_r * f, u)},
		{"x normal fit", fmt(v[6], 128, "mean %.3g %s, sd %.3g %s", s->tx_mean * f, u,
		                     s->tx_sd * f, u)},
		{"y normal fit", fmt(v[7], 128, "mean %.3g %s, sd %.3g %s", s->ty_mean * f, u,
		                     s->ty_sd * f, u)},
		{"steps of r between frames", fmt(v[8], 128, "mean %.3g %s, sd %.3g %s (%zu steps)",
		                                  s->tdr_mean * f, u, s->tdr_sd * f, u, r->ntdr)},
	};
	for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++)
		y = row(p, y, c2, 2, rows[i], 0, 9, PLENUM_BLACK);
	if (!s->compared)
		return;
	y += 8;
	y = heading(p, y, "Measured against simulated");
	const char *cmp[][2] = {
		{"design", r->d.name},
		{"simulated run", fmt(v[9], 128, "%g s from rest at (%.2f, %.2f) mm, sampled every %g s",
		                      r->o.duration, s->sim_x0 * MM, s->sim_y0 * MM,
		                      whole_steps(tr->interval, r->dt))},
		{"", fmt(v[10], 128, "(the farthest tracked point; model %s, dt %g ms)",
		         plenum_model_kind_to_string(r->o.model), r->dt * 1e3)},
		{"Kolmogorov-Smirnov D", fmt(v[11], 128, "%.4f at r = %.2f mm", s->ks.d, s->ks.x * MM)},
		{"p-value (asymptotic)", fmt(v[12], 128, "%.3g (n = %zu measured, %zu simulated)", s->ks.p,
		                             s->ks.na, s->ks.nb)},
	};
	for (size_t i = 0; i < sizeof cmp / sizeof cmp[0]; i++)
		y = row(p, y, c2, 2, cmp[i], 0, 9, PLENUM_BLACK);
	y += 4;
	caption(p, y,
	        "Successive positions of a pendulum are not independent samples, so the p-value is "
	        "only a guide; D, the largest gap between the two distribution functions, is the "
	        "measure. The simulation knows nothing of the real device's friction and air supply "
	        "beyond the design's parameters (first page).");
}

/* The tracked series with NaN where frames are missing, so lines break. */
static size_t gapped(const plenum_tracked_run *tr, const double *v, double *t, double *out)
{
	size_t k = 0;
	for (size_t i = 0; i < tr->n; i++) {
		if (i && tr->frame[i] != tr->frame[i - 1] + 1) {
			t[k] = NAN;
			out[k++] = NAN;
		}
		t[k] = tr->t[i];
		out[k++] = v[i];
	}
	return k;
}

static void page_fig3(pdf *p)
{
	const plenum_tracked_run *tr = &p->r->tr;
	const char *u = tr->metric ? "mm" : "px";
	double f = tr->metric ? MM : 1.0;
	char xl[32], yl[32];
	page_begin(p, "Tip positions from the rest position");
	double side = p->R - p->L - 55;
	plenum_axes a = axes_at(p->L + 45, 96, side, side, "Fig. 3: the tip at each frame",
	                        fmt(xl, sizeof xl, "x (%s)", u), fmt(yl, sizeof yl, "y (%s)", u));
	a.xscale = a.yscale = f;
	a.equal = 1;
	plenum_axes_fit(&a, tr->x, tr->y, tr->n);
	plenum_axes_pad(&a, 0.05);
	plenum_axes_begin(p->c, &a);
	plenum_axes_points(p->c, &a, tr->x, tr->y, tr->n, PLENUM_BLUE, 1.0);
	double zero = 0.0;
	plenum_axes_points(p->c, &a, &zero, &zero, 1, PLENUM_RED, 2.5);
	plenum_legend_entry le[2] = {{"tip position", PLENUM_BLUE, 1}, {"rest position", PLENUM_RED, 1}};
	plenum_axes_legend(p->c, &a, le, 2);
	plenum_axes_end(p->c, &a);
	caption(p, a.fy0 + a.fh + 50,
	        "Fig. 3. The pendulum tip's position, as %s from the rest position, at %g s intervals "
	        "from %.1f s to %.1f s (%zu frames with a position, %zu missing). The shape of the "
	        "region the tip visits reflects the placement and sizes of the holes.",
	        tr->metric ? "millimetres" : "pixels", tr->interval, tr->t[0], tr->t[tr->n - 1], tr->n,
	        tr->missing);
}

static void page_fig4(pdf *p)
{
	const plenum_tracked_run *tr = &p->r->tr;
	const char *u = tr->metric ? "mm" : "px";
	double f = tr->metric ? MM : 1.0;
	char yl[48], title[96];
	page_begin(p, "Radial deviation against time");
	double *t = malloc(2 * tr->n * sizeof *t), *v = malloc(2 * tr->n * sizeof *v);
	if (!t || !v)
		goto done;
	size_t n = gapped(tr, tr->r, t, v);
	double t0 = tr->t[0], t1 = tr->t[tr->n - 1];
	double top = max_of(tr->r, tr->n) * f * 1.05;
	double wlo = t0, whi = t1;
	int zoom = t1 - t0 > 300.0;
	if (zoom) {
		double mid = 0.5 * (t0 + t1);
		wlo = mid - 100.0;
		whi = mid + 100.0;
	}
	for (int k = 0; k < 1 + zoom; k++) {
		double top_pt = 96 + k * 300;
		plenum_axes a = axes_at(p->L + 45, top_pt, p->R - p->L - 50, 190,
		                        k ? fmt(title, sizeof title,
		                                "Fig. 4: radial deviation from %.0f s to %.0f s", wlo, whi)
		                          : "Fig. 4: radial deviation over the whole run",
		                        "t (s)", fmt(yl, sizeof yl, "radial deviation (%s)", u));
		a.yscale = f;
		a.x0 = k ? wlo : t0;
		a.x1 = k ? whi : t1;
		a.y0 = 0.0;
		a.y1 = top > 0.0 ? top : 1.0;
		plenum_axes_begin(p->c, &a);
		plenum_axes_line(p->c, &a, t, v, n, PLENUM_BLUE, k ? 0.7 : 0.4);
		if (k)
			plenum_axes_points(p->c, &a, tr->t, tr->r, tr->n, PLENUM_BLUE, 1.0);
		plenum_axes_end(p->c, &a);
	}
	caption(p, 96 + (zoom ? 300 : 0) + 190 + 50,
	        "Fig. 4. Radial deviation of the tip from the rest position against time, every %g s; "
	        "the line breaks where frames are missing.%s",
	        tr->interval,
	        zoom ? " Below, a middle portion of 200 s, as the paper shows from 200 s to 400 s." : "");
done:
	free(t);
	free(v);
}

static void page_track_histograms(pdf *p)
{
	const plenum_report *r = p->r;
	const plenum_tracked_run *tr = &r->tr;
	const char *u = tr->metric ? "mm" : "px";
	double f = tr->metric ? MM : 1.0;
	char xl[32], yl[32], dl[64];
	page_begin(p, "Histograms of the tracked positions");
	double w = 195;
	plenum_axes ax = axes_at(p->L + 45, 100, w, 190, "x-positions",
	                         fmt(xl, sizeof xl, "x (%s)", u), "count");
	draw_histogram(p, &ax, &r->thx, "x", u, f);
	plenum_axes ay = axes_at(p->L + 45 + w + 62, 100, w, 190, "y-positions",
	                         fmt(yl, sizeof yl, "y (%s)", u), "count");
	draw_histogram(p, &ay, &r->thy, "y", u, f);
	double y = caption(p, 100 + 190 + 50,
	                   "Histograms of the tracked x- and y-offsets from the rest position, every "
	                   "frame, with normal fits (as the paper's fig. 9 for the simulation).");
	plenum_axes ad = axes_at(p->L + 45, y + 30, p->R - p->L - 50, 190,
	                         "Differences in radial position between frames",
	                         fmt(dl, sizeof dl, "change of r between frames (%s)", u), "count");
	draw_histogram(p, &ad, &r->thdr, "steps of r", u, f);
	caption(p, y + 30 + 190 + 50,
	        "Histogram of the change of radial deviation between consecutive frames (%g s apart; "
	        "pairs across a missing frame left out), with a normal fit (as the paper's fig. 8).",
	        tr->interval);
}

static int cmp_dbl(const void *pa, const void *pb)
{
	double a = *(const double *)pa, b = *(const double *)pb;
	return (a > b) - (a < b);
}

/* The empirical distribution function of v as a step line. */
static void draw_ecdf(pdf *p, const plenum_axes *a, const double *v, size_t n, plenum_color col)
{
	double *s = malloc((n ? n : 1) * sizeof *s), *x = malloc(2 * (n + 1) * sizeof *x),
	       *y = malloc(2 * (n + 1) * sizeof *y);
	if (s && x && y && n) {
		memcpy(s, v, n * sizeof *s);
		qsort(s, n, sizeof *s, cmp_dbl);
		size_t k = 0;
		x[k] = 0.0;
		y[k++] = 0.0;
		for (size_t i = 0; i < n; i++) {
			x[k] = s[i];
			y[k++] = (double)i / (double)n;
			x[k] = s[i];
			y[k++] = (double)(i + 1) / (double)n;
		}
		x[k] = a->x1 / a->xscale;
		y[k++] = 1.0;
		plenum_axes_line(p->c, a, x, y, k, col, 0.9);
	}
	free(s);
	free(x);
	free(y);
}

static void page_compare(pdf *p)
{
	const plenum_report *r = p->r;
	const plenum_report_summary *s = &r->s;
	const plenum_color meas = {0.55, 0.65, 0.9, 1.0}, sim = {0.95, 0.5, 0.05, 1.0};
	char l1[96], l2[96];
	page_begin(p, "Measured and simulated radial distance");
	size_t bins = r->hm.bins;
	double *dm = malloc((bins ? bins : 1) * sizeof *dm), *ds = malloc((bins ? bins : 1) * sizeof *ds);
	if (!dm || !ds)
		goto done;
	double top = 0.0;
	for (size_t i = 0; i < bins; i++) {
		dm[i] = (double)r->hm.counts[i] / ((double)r->hm.total * r->hm.width * MM);
		ds[i] = (double)r->hs.counts[i] / ((double)r->hs.total * r->hs.width * MM);
		top = fmax(top, fmax(dm[i], ds[i]));
	}
	plenum_axes a = axes_at(p->L + 45, 96, p->R - p->L - 50, 220,
	                        "Radial distance: the tracked run and the simulation", "r (mm)",
	                        "density (1/mm)");
	a.xscale = MM;
	a.x0 = r->hm.lo * MM;
	a.x1 = r->hm.hi * MM;
	a.y0 = 0.0;
	a.y1 = top > 0.0 ? 1.15 * top : 1.0;
	plenum_axes_begin(p->c, &a);
	plenum_axes_bars(p->c, &a, r->hm.lo, r->hm.width, dm, bins, meas);
	/* The simulation as an outline over the measured bars, so both show. */
	double *sx = malloc(2 * (bins ? bins : 1) * sizeof *sx), *sy = malloc(2 * (bins ? bins : 1) * sizeof *sy);
	if (sx && sy) {
		for (size_t i = 0; i < bins; i++) {
			sx[2 * i] = r->hs.lo + (double)i * r->hs.width;
			sx[2 * i + 1] = sx[2 * i] + r->hs.width;
			sy[2 * i] = sy[2 * i + 1] = ds[i];
		}
		plenum_axes_line(p->c, &a, sx, sy, 2 * bins, sim, 1.6);
	}
	free(sx);
	free(sy);
	plenum_legend_entry le[2] = {
		{fmt(l1, sizeof l1, "measured (n = %zu)", s->ks.na), meas, 2},
		{fmt(l2, sizeof l2, "simulated (n = %zu)", s->ks.nb), sim, 0}};
	plenum_axes_legend(p->c, &a, le, 2);
	plenum_axes_end(p->c, &a);
	plenum_axes b = axes_at(p->L + 45, 96 + 220 + 70, p->R - p->L - 50, 200,
	                        "Their distribution functions and the Kolmogorov-Smirnov gap",
	                        "r (mm)", "fraction at or below r");
	b.xscale = MM;
	b.x0 = a.x0;
	b.x1 = a.x1;
	b.y0 = 0.0;
	b.y1 = 1.02;
	plenum_axes_begin(p->c, &b);
	draw_ecdf(p, &b, r->tr.r, r->tr.n, PLENUM_BLUE);
	draw_ecdf(p, &b, r->sr, r->cr.n, PLENUM_ORANGE);
	/* The gap D at its place. */
	size_t cm = 0, cs = 0;
	for (size_t i = 0; i < r->tr.n; i++)
		cm += r->tr.r[i] <= s->ks.x;
	for (size_t i = 0; i < r->cr.n; i++)
		cs += r->sr[i] <= s->ks.x;
	double fm = (double)cm / (double)r->tr.n, fs = r->cr.n ? (double)cs / (double)r->cr.n : 0.0;
	double gx[2] = {s->ks.x, s->ks.x}, gy[2] = {fm, fs};
	plenum_axes_line(p->c, &b, gx, gy, 2, PLENUM_BLACK, 2.0);
	plenum_legend_entry le2[3] = {{"measured", PLENUM_BLUE, 0},
	                              {"simulated", PLENUM_ORANGE, 0},
	                              {fmt(l1, sizeof l1, "D = %.3f", s->ks.d), PLENUM_BLACK, 0}};
	plenum_axes_legend(p->c, &b, le2, 3);
	plenum_axes_end(p->c, &b);
	caption(p, 96 + 220 + 70 + 200 + 50,
	        "Top: histograms of the radial deviation of the tracked run (bars) and of a %g s "
	        "simulation (outline) "
	        "of design \"%s\" from rest at the farthest tracked point (%.2f, %.2f) mm, sampled "
	        "at the same %g s interval, as densities on common bins. Bottom: their empirical "
	        "distribution functions; the two-sample Kolmogorov-Smirnov statistic D = %.4f is the "
	        "largest gap between them (black, at r = %.2f mm), asymptotic p = %.3g.",
	        r->o.duration, r->d.name, s->sim_x0 * MM, s->sim_y0 * MM,
	        whole_steps(r->tr.interval, r->dt), s->ks.d, s->ks.x * MM, s->ks.p);
done:
	free(dm);
	free(ds);
}

/* ---- the document ---- */

int plenum_report_pdf(const plenum_report *r, plenum_buf *out)
{
	plenum_canvas *c = NULL;
	double wm, hm;
	int rc;
	pdf p;
	char title[PLENUM_NAME_MAX + 64];
	memset(&p, 0, sizeof p);
	if ((rc = plenum_paper_size(r->o.paper, &wm, &hm)) < 0)
		return rc;
	p.W = wm * PT_PER_M;
	p.H = hm * PT_PER_M;
	if ((rc = plenum_canvas_new(&c, PLENUM_PLOT_PDF, p.W, p.H)) < 0)
		return rc;
	if (r->has_design)
		snprintf(title, sizeof title, "plenum report: design %s%s", r->d.name,
		         r->has_track ? " and a tracked run" : "");
	else
		snprintf(title, sizeof title, "plenum report: a tracked run");
	if ((rc = plenum_canvas_set_info(c, title, "plenum " PLENUM_VERSION, r->date)) < 0)
		goto done;
	locale_t old = plenum_c_locale_push();
	p.c = c;
	p.cr = plenum_canvas_cairo(c);
	p.r = r;
	p.pages = (int)r->s.pages;
	p.L = 60;
	p.R = p.W - 50;
	snprintf(p.name, sizeof p.name, "%s%s%s", title, r->date[0] ? ", " : "", r->date);
	if (r->has_design)
		page_summary(&p);
	if (r->full) {
		page_layout(&p);
		page_fig6(&p);
		page_fig7_8(&p);
		page_fig9(&p);
		page_fig10(&p);
		page_fig11(&p);
		page_valve(&p);
	} else {
		page_track_summary(&p);
		page_fig3(&p);
		page_fig4(&p);
		page_track_histograms(&p);
		if (r->s.compared)
			page_compare(&p);
	}
	plenum_c_locale_pop(old);
	rc = plenum_canvas_finish(c, out);
done:
	plenum_canvas_free(c);
	return rc;
}
