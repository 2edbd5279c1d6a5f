/* plenum/random.h: random valid layouts, the paper's generator (Appendix II)
 * with its defects fixed: positions uniform over the region's area,
 * spacing checked only against placed holes, ANSI drills, a seeded
 * generator and a bound on attempts rather than on successes. */
#ifndef PLENUM_RANDOM_H
#define PLENUM_RANDOM_H

#include <stddef.h>
#include "design.h"
#include "rng.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Replaces d's holes by count holes placed uniformly in d's region by
 * rejection sampling under d's spacing rule (each hole's circle wholly in
 * the region), drills uniform over d's drill list, or, when d->max_drills
 * is less than the list, over that many drills of it chosen first by the
 * same generator.  At most attempts
 * candidate positions are tried in all (0: 1000 per hole).  *placed (may be
 * NULL) gets the number placed; if fewer than count fit, returns
 * PLENUM_EINPUT with a message saying how many did, and d keeps those. */
int plenum_random_layout(plenum_design *d, size_t count, plenum_rng *rng,
                         size_t attempts, size_t *placed);

#ifdef __cplusplus
}
#endif
#endif
