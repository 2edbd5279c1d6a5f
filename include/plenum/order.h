/* plenum/order.h: the order in which a design's holes are drilled, the one
 * rule behind every G-code program (gcode.h) and the template's hole numbers
 * (template.h): one tool per drill, smallest diameter first; within a tool a
 * nearest-neighbour tour from where the machine is, improved by 2-opt.
 *
 *     size_t *order = malloc(d->nholes * sizeof *order);
 *     if (order && plenum_order_holes(order, d, 0.0, 0.0) == 0)
 *         ... d->holes[order[0]] is drilled first ...
 *     free(order);
 *
 * Every function is deterministic: the same points give the same order. */
#ifndef PLENUM_ORDER_H
#define PLENUM_ORDER_H

#include <stddef.h>
#include "common.h"
#include "design.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The drilling order of d's holes, starting at (start_x, start_y) of the
 * design frame, for any design, valid or not.  From (0, 0), the sheet
 * centre, it is the order of every program whatever its origin, and the
 * numbering of the template.  order receives d->nholes hole indices. */
int plenum_order_holes(size_t *order, const plenum_design *d, double start_x, double start_y);

/* Orders points: nearest neighbour from (start_x, start_y), then 2-opt on
 * the open path (the start fixed, the end free), both deterministic.
 * xy holds n (x, y) pairs; order receives a permutation of 0..n-1.
 * nn_length and length (either may be NULL) receive the path lengths of the
 * nearest-neighbour order and of the final one, from the start point. */
int plenum_order_points(size_t *order, const double *xy, size_t n, double start_x,
                        double start_y, double *nn_length, double *length);
/* Length of the path from (start_x, start_y) through xy in the given order
 * (order NULL: 0..n-1). */
double plenum_order_path_length(const double *xy, const size_t *order, size_t n,
                                double start_x, double start_y);

#ifdef __cplusplus
}
#endif
#endif
