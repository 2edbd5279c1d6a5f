/* src/sim/lanes_internal.h: eight trajectories stepped together
 * (src/sim/lanes.c), private to the library.  The caller's schedule says
 * how far each chunk of steps goes and takes its samples between chunks. */
#ifndef PLENUM_LANES_INTERNAL_H
#define PLENUM_LANES_INTERNAL_H

#include "plenum/model.h"
#include "plenum/sim.h"

#define PLENUM_LANES 8 /* trajectories stepped together */

/* Between chunks: next gives the step count at which the next chunk ends
 * (the lanes stop at n); whole says whether the sample at step count k
 * needs whole states (otherwise only x and y are current); sample takes
 * the samples due at k from the states. */
typedef struct {
	long long (*next)(void *ctx);
	int (*whole)(void *ctx, long long k);
	void (*sample)(void *ctx, long long k);
	void *ctx;
} plenum_lane_schedule_;

/* n steps of h of the trajectories st[0 .. PLENUM_LANES-1] of model m by
 * integ (the physical model's Verlet step through the grid, over every
 * hole with reference, or the model's own integrator), acted[l] set once
 * a jet has pushed lane l.  Every path gives the same states. */
void plenum_lanes_run_(plenum_state *st, int *acted, const plenum_model *m,
                       const plenum_integrator *integ, double h, long long n, int reference,
                       const plenum_lane_schedule_ *s);

#endif
