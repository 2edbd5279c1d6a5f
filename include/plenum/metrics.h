/* plenum/metrics.h: measures of chaos and coverage for trajectories: visit
 * grids and their Shannon entropy, the largest Lyapunov exponent by
 * Benettin's method (Benettin, Galgani, Giorgilli and Strelcyn, Meccanica
 * 15, 1980), the Gottwald-Melbourne 0-1 test (SIAM J. Appl. Dyn. Syst. 8,
 * 2009), free swing, the radial-distance spectrum (FFTW) and histograms with
 * their normal fit (the paper's figs. 8, 9 and 11).  SI throughout. */
#ifndef PLENUM_METRICS_H
#define PLENUM_METRICS_H

#include <stddef.h>
#include <stdint.h>
#include "model.h"
#include "sim.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- coverage ---- */

/* Square cells of side cell over the disc of radius radius about the
 * origin; a cell counts as reachable when its centre lies in the disc.
 * The caller frees it with plenum_coverage_free. */
typedef struct {
	double cell;      /* m, side of a cell */
	double radius;    /* m, the reachable disc */
	int side;         /* cells per row */
	size_t reachable; /* cells whose centre is in the disc */
	size_t visited;   /* reachable cells visited at least once */
	size_t samples;   /* points added inside reachable cells */
	uint32_t *counts; /* side*side visit counts; unreachable cells stay 0 */
	uint8_t *inside;  /* side*side: 1 for a reachable cell */
	size_t cap;
} plenum_coverage;
#define PLENUM_COVERAGE_INIT                                                           \
	{.cell = 0.0, .radius = 0.0, .side = 0, .reachable = 0, .visited = 0, .samples = 0, \
	 .counts = NULL, .inside = NULL, .cap = 0}

/* (Re)starts c for a disc of radius radius (m) in cells of side cell (m),
 * reusing its memory.  Refuses more than 16 million cells. */
int plenum_coverage_reset(plenum_coverage *c, double radius, double cell);
/* Records the tip at (x, y); points outside reachable cells are ignored. */
void plenum_coverage_add(plenum_coverage *c, double x, double y);
/* Visited reachable cells over reachable cells, in [0, 1]. */
double plenum_coverage_fraction(const plenum_coverage *c);
/* Shannon entropy of the visit histogram over the reachable cells divided
 * by ln(reachable), in [0, 1]: 1 when every cell is visited equally. */
double plenum_coverage_entropy(const plenum_coverage *c);
void plenum_coverage_free(plenum_coverage *c);

/* ---- the largest Lyapunov exponent ---- */

/* Benettin's two-trajectory method: a shadow starts d0 away from the main
 * trajectory in scaled phase space (positions over length, velocities over
 * length * omega) and is pulled back to d0 after every interval. */
typedef struct {
	double d0;       /* scaled separation, 1e-8 */
	double length;   /* m, position scale: the cone radius */
	double vscale;   /* m/s, velocity scale: length * omega */
	double log_sum;  /* sum of ln(d / d0) over the renormalisations */
	double time;     /* s, time covered */
	size_t count;    /* renormalisations */
} plenum_lyapunov;

/* Sets up the estimator and places the shadow of main (both states of
 * model m, started by integ). */
void plenum_lyapunov_start(plenum_lyapunov *l, double d0, const plenum_model *m,
                           const plenum_integrator *integ, const plenum_state *main,
                           plenum_state *shadow);
/* The scaled distance between two states. */
double plenum_lyapunov_distance(const plenum_lyapunov *l, const plenum_state *a,
                                const plenum_state *b);
/* After elapsed seconds: accumulates ln(d / d0) and moves the shadow back
 * to distance d0 along the current separation. */
void plenum_lyapunov_renormalise(plenum_lyapunov *l, const plenum_model *m,
                                 const plenum_integrator *integ, const plenum_state *main,
                                 plenum_state *shadow, double elapsed);
/* The estimate (1/s): log_sum / time, 0 before any interval. */
double plenum_lyapunov_exponent(const plenum_lyapunov *l);

/* ---- the 0-1 test ---- */

/* Gottwald and Melbourne's 0-1 test for chaos, correlation form with the
 * oscillating term removed, on n samples phi: the median of K_c over
 * ncs frequencies c drawn (from a fixed seed) in (pi/5, 4pi/5), using lags
 * up to n/10.  Near 0 for regular, near 1 for chaotic series; 0 for fewer
 * than 20 samples or a constant series.  ncs 0 means 16. */
double plenum_zero_one_test(const double *phi, size_t n, size_t ncs);

/* ---- free swing ---- */

/* Does a trajectory never come within the cone radius of a hole (the
 * paper's fig. 6a)?  Judged on its samples. */
int plenum_trajectory_free_swing(const plenum_trajectory *t, const plenum_model *m);

/* ---- spectra ---- */

/* One-sided power spectrum of n samples spaced dt apart, mean removed (the
 * paper's "DC component removed"), via FFTW: bins k = 0..n/2 at frequency
 * k / (n dt).  The caller frees it with plenum_spectrum_free. */
typedef struct {
	size_t n;          /* bins */
	double *frequency; /* Hz */
	double *power;     /* squared magnitude of the DFT, (m)^2 */
} plenum_spectrum;
#define PLENUM_SPECTRUM_INIT {.n = 0, .frequency = NULL, .power = NULL}
int plenum_spectrum_compute(plenum_spectrum *out, const double *v, size_t n, double dt);
void plenum_spectrum_free(plenum_spectrum *s);
/* The period (s) of the strongest bin above zero frequency, refined by a
 * parabola through it and its neighbours; 0 when there is none. */
double plenum_spectrum_dominant_period(const plenum_spectrum *s);

/* ---- histograms ---- */

typedef struct {
	size_t bins;
	double lo, hi;    /* range; bin i covers [lo + i w, lo + (i+1) w) */
	double width;     /* bin width */
	size_t *counts;
	size_t total;     /* samples counted (inside the range) */
	double mean, sd;  /* of all samples: the normal fit (maximum likelihood) */
} plenum_histogram;
#define PLENUM_HISTOGRAM_INIT                                                        \
	{.bins = 0, .lo = 0.0, .hi = 0.0, .width = 0.0, .counts = NULL, .total = 0,      \
	 .mean = 0.0, .sd = 0.0}
/* Bins n samples into bins bins over [lo, hi]; lo == hi means the samples'
 * own range.  The caller frees it with plenum_histogram_free. */
int plenum_histogram_compute(plenum_histogram *out, const double *v, size_t n, size_t bins,
                             double lo, double hi);
void plenum_histogram_free(plenum_histogram *h);
/* The normal fit's expected count per bin at x: total * width * pdf(x). */
double plenum_histogram_normal(const plenum_histogram *h, double x);

#ifdef __cplusplus
}
#endif
#endif
