/* plenum/sim.h: integration of the pendulum, apart from its physics: a table
 * of integrators picked by name (in the manner of REBOUND's), a simulation
 * driver that says why it stopped, an observer that can stop it, and
 * trajectories with their hole interactions (the paper's Table I).
 *
 *     plenum_run_options ro = PLENUM_RUN_OPTIONS_INIT;
 *     ro.x0 = -0.08; ro.y0 = 0.09; ro.duration = 60; ro.sample = 0.05;
 *     plenum_trajectory tr = PLENUM_TRAJECTORY_INIT;
 *     plenum_events ev = PLENUM_EVENTS_INIT;
 *     plenum_stop why;
 *     if (plenum_run(&tr, &ev, model, &ro, &why) < 0) ...
 *     ... tr.t[i], tr.x[i], tr.energy[i], tr.p_jets[i], ev.items[k].hole_id ...
 *     plenum_trajectory_free(&tr);
 *     plenum_events_free(&ev);
 */
#ifndef PLENUM_SIM_H
#define PLENUM_SIM_H

#include <stddef.h>
#include <stdint.h>
#include "model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The state an integrator advances. */
typedef struct {
	double t;      /* s */
	double x, y;   /* m, tip position */
	double vx, vy; /* m/s */
	double ax, ay; /* m/s^2, the position-dependent acceleration at (x, y) */
	uint64_t sig;  /* which cones cover (x, y): a sum of per-hole keys */
	double md2;    /* m^2, squared distance from (x, y) to the nearest centre
	                  of a cone covering it; the cone radius squared if none */
	double g[3];   /* 1/s, the driven model's jets' drag at (x, y), the
	                  symmetric matrix (xx, xy, yy) of the acceleration -g v;
	                  0 for the other models */
} plenum_state;

/* A hole interaction: the tip entering or leaving a hole's jet (its
 * support, 1.3 cone radii, the computed push's last offset, in the physical model; the
 * cone radius in the others), seen at the end of the step that crosses. */
typedef enum { PLENUM_EVENT_ENTER, PLENUM_EVENT_LEAVE } plenum_event_kind;
const char *plenum_event_kind_to_string(plenum_event_kind k);

typedef struct {
	plenum_event_kind kind;
	double t;     /* s */
	int hole_id;  /* the design's hole id */
	size_t hole;  /* canonical index in the model */
	double x, y;  /* m, tip position at the end of that step */
} plenum_event;
typedef void (*plenum_event_fn)(const plenum_event *e, void *payload);

/* An integrator: start fills the acceleration and signature of a state
 * from its position and velocity; step advances it by dt (s->t included),
 * reporting each cone crossing to ev when ev is not NULL. */
typedef struct {
	const char *name;
	const char *summary;
	void (*start)(plenum_state *s, const plenum_model *m);
	void (*step)(plenum_state *s, const plenum_model *m, double dt, plenum_event_fn ev,
	             void *payload);
} plenum_integrator;

/* "verlet": velocity Verlet (kick-drift-kick), second order for the
 *           physical and driven models' continuous forces (their default);
 * "paper": the paper's scheme, accumulated acceleration and
 *           x += a_sum dt^2 / 2 (the default of model paper). */
const plenum_integrator *plenum_integrator_find(const char *name);
size_t plenum_integrator_count(void);
const plenum_integrator *plenum_integrator_at(size_t i);

/* Why a run stopped.  Outcomes, not errors. */
typedef enum {
	PLENUM_STOP_DONE,     /* the duration was simulated */
	PLENUM_STOP_OBSERVER, /* the observer asked to stop */
	PLENUM_STOP_DIVERGED  /* the state became non-finite */
} plenum_stop;
const char *plenum_stop_to_string(plenum_stop s);

/* Called at t = 0 and after every sample interval with the state and its
 * energy (J); a nonzero return stops the run. */
typedef int (*plenum_observer_fn)(const plenum_state *s, double energy, void *payload);

typedef struct plenum_sim plenum_sim;

/* A simulation of model m (which must outlive it) with the named integrator
 * (NULL: the model's) and step dt (s; 0: the model's, 1 ms or 0.05 s).
 * Starts at rest at the origin; the caller frees it with plenum_sim_free. */
int plenum_sim_new(plenum_sim **out, const plenum_model *m, const char *integrator, double dt);
void plenum_sim_free(plenum_sim *s);
/* Sets position (m) and velocity (m/s) and resets the time to 0. */
void plenum_sim_set_state(plenum_sim *s, double x, double y, double vx, double vy);
const plenum_state *plenum_sim_state(const plenum_sim *s);
double plenum_sim_dt(const plenum_sim *s);
/* Reports cone crossings to fn (NULL to stop reporting). */
void plenum_sim_set_events(plenum_sim *s, plenum_event_fn fn, void *payload);
/* Advances by duration (s, rounded to whole steps), calling obs (may be NULL)
 * at the start and every sample (s, rounded to whole steps, at least one).
 * Time is kept as a step count, so it never drifts.  *why says why it
 * stopped.  Returns 0, or PLENUM_EINPUT for a bad duration or sample. */
int plenum_sim_run(plenum_sim *s, double duration, double sample, plenum_observer_fn obs,
                   void *payload, plenum_stop *why);

/* ---- trajectories ---- */

/* Sampled arrays, n of each; the caller frees with plenum_trajectory_free. */
typedef struct {
	size_t n, cap;
	double *t;      /* s */
	double *x, *y;  /* m */
	double *vx, *vy; /* m/s */
	double *energy; /* J, plenum_model_energy */
	/* W, plenum_model_power: the jets' power on the tip, and the damping's
	 * loss (>= 0); p_jets - p_damping is the rate of change of the
	 * pendulum's own energy, plenum_model_pendulum_energy. */
	double *p_jets, *p_damping;
} plenum_trajectory;
#define PLENUM_TRAJECTORY_INIT                                                                \
	{.n = 0, .cap = 0, .t = NULL, .x = NULL, .y = NULL, .vx = NULL, .vy = NULL, .energy = NULL, \
	 .p_jets = NULL, .p_damping = NULL}
void plenum_trajectory_free(plenum_trajectory *t);
/* Radial distance |r| (m) of sample i. */
double plenum_trajectory_r(const plenum_trajectory *t, size_t i);

typedef struct {
	size_t n, cap;
	plenum_event *items;
} plenum_events;
#define PLENUM_EVENTS_INIT {.n = 0, .cap = 0, .items = NULL}
void plenum_events_free(plenum_events *e);

typedef struct {
	const char *integrator; /* NULL: the model's ("verlet" or "paper") */
	double dt;              /* s; 0: the model's (1 ms, or 0.05 s for paper) */
	double duration;        /* s, 100 */
	double sample;          /* s; 0: the larger of dt and 10 ms */
	double x0, y0;          /* m, start position, 0 */
	double vx0, vy0;        /* m/s, start velocity, 0 */
	plenum_observer_fn observer; /* called at each sample as well, may be NULL */
	void *payload;
} plenum_run_options;
#define PLENUM_RUN_OPTIONS_INIT                                                      \
	{.integrator = NULL, .dt = 0.0, .duration = 100.0, .sample = 0.0, .x0 = 0.0,     \
	 .y0 = 0.0, .vx0 = 0.0, .vy0 = 0.0, .observer = NULL, .payload = NULL}

/* Simulates one trajectory.  traj (may be NULL) gets every sample, events
 * (may be NULL) every cone entry and exit.  Both are reset first; the
 * caller frees them, even on failure. */
int plenum_run(plenum_trajectory *traj, plenum_events *events, const plenum_model *m,
               const plenum_run_options *opts, plenum_stop *why);

/* The first sample time (s) at which the tips of a and b (sampled at the
 * same times) are farther apart than distance (m); negative if never. */
double plenum_trajectory_divergence(const plenum_trajectory *a, const plenum_trajectory *b,
                                    double distance);

#ifdef __cplusplus
}
#endif
#endif
