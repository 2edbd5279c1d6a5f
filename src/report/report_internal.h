/* src/report/report_internal.h: the report's state, shared by its runner
 * (report.c), its data tables (report_data.c) and its PDF (report_pdf.c);
 * private to the library. */
#ifndef PLENUM_REPORT_INTERNAL_H
#define PLENUM_REPORT_INTERNAL_H

#include <math.h>
#include <stddef.h>
#include "plenum/design.h"
#include "plenum/evaluate.h"
#include "plenum/metrics.h"
#include "plenum/model.h"
#include "plenum/report.h"
#include "plenum/sim.h"
#include "plenum/stats.h"

/* A run kept as samples (figs. 9 and the comparison), with its energy drift. */
typedef struct {
	double *t, *x, *y; /* s, m */
	size_t n, cap;
	double e0;         /* J, energy at the start */
	double drift;      /* largest |E - E0| / |E0| */
	int failed;
} sampled;

/* The energy budget: the run of figs. 7, 8 and 11 once more, its powers
 * (plenum_model_power) integrated at every step, the energies and the work
 * so far kept at the short sample interval. */
typedef struct {
	const plenum_model *m;
	long long every;      /* steps between kept samples */
	long long calls;      /* steps seen, the start included */
	size_t n, cap;
	double *t;            /* s */
	double *e, *own;      /* J: plenum_model_energy, plenum_model_pendulum_energy */
	double *pj, *pd;      /* W: p_jets, p_damping */
	double *wj, *wd;      /* J: their integrals from the start */
	double jets, damping; /* J, the integrals so far */
	double t1, pj1, pd1;  /* the previous step's time and powers */
	double vj1;           /* J, the previous step's jets' potential */
	double own0, own1;    /* J, the pendulum's own energy at the start and the last step */
	int failed;
} energy_budget;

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
	/* the energy budget */
	energy_budget eb_run;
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

/* The interval as integrated: whole steps, at least one. */
static inline double whole_steps(double interval, double dt)
{
	long long k = llround(interval / dt);
	return (double)(k < 1 ? 1 : k) * dt;
}

static inline double max_of(const double *v, size_t n)
{
	double m = 0.0;
	for (size_t i = 0; i < n; i++)
		m = fmax(m, v[i]);
	return m;
}

/* The samples of the run closest to each whole second. */
static inline size_t per_second(const plenum_report *r)
{
	long long k = llround(1.0 / r->ss);
	return k < 1 ? 1 : (size_t)k;
}

#endif
