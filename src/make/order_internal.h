/* src/make/order_internal.h: the drilling order's groups, one per drill, for the
 * G-code writer's tools (gcode.c); private to the library.  The public part
 * is include/plenum/order.h. */
#ifndef PLENUM_ORDER_INTERNAL_H
#define PLENUM_ORDER_INTERNAL_H

#include <stddef.h>
#include "plenum/design.h"

/* The holes of one drill. */
typedef struct {
	int drill;           /* the drill number */
	double diameter;     /* m, plenum_drill_diameter: 0 outside #1-#80 (drawn with --force) */
	size_t first, count; /* its holes in the drilling order: order[first .. first + count - 1] */
} plenum_order_group_;

/* XY rapids of a tour, m. */
typedef struct {
	double nn;     /* of the nearest-neighbour order */
	double len;    /* of the final order, after 2-opt */
	double design; /* of the design's own order of holes */
} plenum_order_lengths_;

/* The design's drills, each once, smallest diameter first (the larger
 * number first on a tie), with the places of their holes in the order.
 * The caller frees *out. */
int plenum_order_groups_(plenum_order_group_ **out, size_t *n, const plenum_design *d);
/* The drilling order of d's holes (d->nholes indices into order): group
 * after group, each by plenum_order_points from where the last one ended,
 * the first from (at_x, at_y).  lengths (may be NULL) gets the rapids. */
int plenum_order_tour_(size_t *order, plenum_order_lengths_ *lengths, const plenum_design *d,
                       const plenum_order_group_ *g, size_t ng, double at_x, double at_y);

#endif
