/* src/make/order.c: the drilling order of a design's holes, one rule for the
 * G-code (gcode.c) and the template's hole numbers (template_layout.c): one
 * group per drill, smallest diameter first, each group a nearest-neighbour
 * tour from where the machine is, improved by 2-opt on the open path. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include "plenum/drill.h"
#include "plenum/order.h"
#include "make/order_internal.h"

/* ---- points ---- */

static double dist(const double *a, const double *b)
{
	return hypot(a[0] - b[0], a[1] - b[1]);
}

double plenum_order_path_length(const double *xy, const size_t *order, size_t n,
                                double start_x, double start_y)
{
	double at[2] = {start_x, start_y}, len = 0;
	for (size_t i = 0; i < n; i++) {
		const double *p = xy + 2 * (order ? order[i] : i);
		len += dist(at, p);
		at[0] = p[0];
		at[1] = p[1];
	}
	return len;
}

/* Nearest neighbour on a uniform grid of buckets, so that large designs
 * take O(n sqrt n) rather than O(n^2).  Ties go to the lower index. */
static int nearest_neighbour(size_t *order, const double *xy, size_t n, double sx, double sy)
{
	int rc = 0;
	size_t *start = NULL, *items = NULL, *live = NULL, *slot = NULL;
	double minx = xy[0], maxx = xy[0], miny = xy[1], maxy = xy[1];
	for (size_t i = 1; i < n; i++) {
		minx = fmin(minx, xy[2 * i]);
		maxx = fmax(maxx, xy[2 * i]);
		miny = fmin(miny, xy[2 * i + 1]);
		maxy = fmax(maxy, xy[2 * i + 1]);
	}
	size_t g = (size_t)ceil(sqrt((double)n / 2.0));
	if (g < 1)
		g = 1;
	if (g > 2048)
		g = 2048;
	double span = fmax(maxx - minx, maxy - miny);
	double h = span > 0 ? span / (double)g : 1.0;
	size_t ncell = g * g;
	start = calloc(ncell + 1, sizeof *start);
	live = calloc(ncell, sizeof *live);
	items = malloc(n * sizeof *items);
	slot = malloc(n * sizeof *slot);
	if (!start || !live || !items || !slot) {
		rc = plenum_error(PLENUM_ENOMEM, "out of memory ordering %zu holes", n);
		goto done;
	}
#define CELL_X(x) ((size_t)fmin((double)(g - 1), fmax(0.0, floor(((x) - minx) / h))))
#define CELL_Y(y) ((size_t)fmin((double)(g - 1), fmax(0.0, floor(((y) - miny) / h))))
	for (size_t i = 0; i < n; i++)
		start[CELL_Y(xy[2 * i + 1]) * g + CELL_X(xy[2 * i]) + 1]++;
	for (size_t c = 0; c < ncell; c++)
		start[c + 1] += start[c];
	for (size_t i = 0; i < n; i++) {
		size_t c = CELL_Y(xy[2 * i + 1]) * g + CELL_X(xy[2 * i]);
		slot[i] = start[c] + live[c];
		items[slot[i]] = i;
		live[c]++;
	}
	double at[2] = {sx, sy};
	for (size_t k = 0; k < n; k++) {
		size_t cx = CELL_X(at[0]), cy = CELL_Y(at[1]);
		size_t best = SIZE_MAX;
		double bestd = INFINITY;
		for (size_t r = 0; r <= g; r++) {
			/* the cells at Chebyshev distance r from (cx, cy) */
			size_t x0 = cx >= r ? cx - r : 0, x1 = cx + r < g ? cx + r : g - 1;
			size_t y0 = cy >= r ? cy - r : 0, y1 = cy + r < g ? cy + r : g - 1;
			for (size_t y = y0; y <= y1; y++)
				for (size_t x = x0; x <= x1; x++) {
					size_t ddx = x > cx ? x - cx : cx - x, ddy = y > cy ? y - cy : cy - y;
					if ((ddx > ddy ? ddx : ddy) != r)
						continue;
					size_t c = y * g + x;
					for (size_t s = start[c]; s < start[c] + live[c]; s++) {
						size_t i = items[s];
						double d = dist(at, xy + 2 * i);
						if (d < bestd || (d == bestd && i < best)) {
							bestd = d;
							best = i;
						}
					}
				}
			/* Every point in ring r + 1 is at least r h away (projection
			 * onto the grid's box only shortens distances). */
			if (best != SIZE_MAX && bestd < (double)r * h)
				break;
		}
		order[k] = best;
		at[0] = xy[2 * best];
		at[1] = xy[2 * best + 1];
		/* swap-remove best from its cell */
		size_t c = CELL_Y(at[1]) * g + CELL_X(at[0]);
		size_t last = start[c] + live[c] - 1, moved = items[last];
		items[slot[best]] = moved;
		slot[moved] = slot[best];
		live[c]--;
	}
#undef CELL_X
#undef CELL_Y
done:
	free(start);
	free(items);
	free(live);
	free(slot);
	return rc;
}

/* 2-opt on an open path whose start is fixed and whose end is free:
 * reversing order[i..j] replaces edges (a,b) and (c,d) by (a,c) and (b,d),
 * where a precedes i (the start point for i = 0) and d follows j (none at
 * the end).  Only strict improvements are taken, so the path never gets
 * longer.  The work is bounded (a window and a budget of evaluations,
 * counted, not timed) so that huge designs still finish. */
static void two_opt(size_t *order, const double *xy, size_t n, double sx, double sy)
{
	const double s[2] = {sx, sy};
	size_t window = n <= 3000 ? n : 3000000 / n + 8;
	long long budget = 200000000LL;
	int improved = 1;
	while (improved && budget > 0) {
		improved = 0;
		for (size_t i = 0; i + 1 < n && budget > 0; i++) {
			const double *a = i ? xy + 2 * order[i - 1] : s;
			size_t jmax = i + window < n ? i + window : n - 1;
			for (size_t j = i + 1; j <= jmax; j++) {
				budget--;
				const double *b = xy + 2 * order[i], *c = xy + 2 * order[j];
				double delta = dist(a, c) - dist(a, b);
				if (j + 1 < n) {
					const double *d = xy + 2 * order[j + 1];
					delta += dist(b, d) - dist(c, d);
				}
				if (delta < -1e-12) {
					for (size_t p = i, q = j; p < q; p++, q--) {
						size_t t = order[p];
						order[p] = order[q];
						order[q] = t;
					}
					improved = 1;
				}
			}
		}
	}
}

int plenum_order_points(size_t *order, const double *xy, size_t n,
                              double start_x, double start_y,
                              double *nn_length, double *length)
{
	if (n == 0) {
		if (nn_length)
			*nn_length = 0;
		if (length)
			*length = 0;
		return 0;
	}
	int rc = nearest_neighbour(order, xy, n, start_x, start_y);
	if (rc < 0)
		return rc;
	if (nn_length)
		*nn_length = plenum_order_path_length(xy, order, n, start_x, start_y);
	two_opt(order, xy, n, start_x, start_y);
	if (length)
		*length = plenum_order_path_length(xy, order, n, start_x, start_y);
	return 0;
}

/* ---- groups of one drill ---- */

static int cmp_group(const void *a, const void *b)
{
	const plenum_order_group_ *x = a, *y = b;
	if (x->diameter != y->diameter)
		return x->diameter < y->diameter ? -1 : 1;
	return (x->drill < y->drill) - (x->drill > y->drill);
}

int plenum_order_groups_(plenum_order_group_ **out, size_t *ng, const plenum_design *d)
{
	plenum_order_group_ *g = malloc((d->nholes ? d->nholes : 1) * sizeof *g);
	if (!g)
		return plenum_error(PLENUM_ENOMEM, "out of memory planning %zu holes", d->nholes);
	size_t n = 0;
	for (size_t i = 0; i < d->nholes; i++) {
		size_t k = 0;
		while (k < n && g[k].drill != d->holes[i].drill)
			k++;
		if (k == n) {
			g[n].drill = d->holes[i].drill;
			g[n].diameter = plenum_drill_diameter(d->holes[i].drill);
			g[n].count = 0;
			n++;
		}
		g[k].count++;
	}
	qsort(g, n, sizeof *g, cmp_group);
	for (size_t k = 0, first = 0; k < n; first += g[k].count, k++)
		g[k].first = first;
	*out = g;
	*ng = n;
	return 0;
}

int plenum_order_tour_(size_t *order, plenum_order_lengths_ *lengths, const plenum_design *d,
                       const plenum_order_group_ *g, size_t ng, double at_x, double at_y)
{
	int rc = 0;
	size_t n = d->nholes ? d->nholes : 1;
	double *xy = malloc(2 * n * sizeof *xy);
	size_t *idx = malloc(n * sizeof *idx), *local = malloc(n * sizeof *local);
	plenum_order_lengths_ L = {0, 0, 0};
	double design_at_x = at_x, design_at_y = at_y;
	if (!xy || !idx || !local) {
		rc = plenum_error(PLENUM_ENOMEM, "out of memory planning %zu holes", d->nholes);
		goto done;
	}
	for (size_t t = 0; t < ng; t++) {
		size_t m = 0;
		for (size_t i = 0; i < d->nholes; i++)
			if (d->holes[i].drill == g[t].drill) {
				idx[m] = i;
				xy[2 * m] = d->holes[i].x;
				xy[2 * m + 1] = d->holes[i].y;
				m++;
			}
		L.design += plenum_order_path_length(xy, NULL, m, design_at_x, design_at_y);
		design_at_x = xy[2 * (m - 1)];
		design_at_y = xy[2 * (m - 1) + 1];
		double nn, len;
		if ((rc = plenum_order_points(local, xy, m, at_x, at_y, &nn, &len)) < 0)
			goto done;
		L.nn += nn;
		L.len += len;
		for (size_t k = 0; k < m; k++)
			order[g[t].first + k] = idx[local[k]];
		at_x = xy[2 * local[m - 1]];
		at_y = xy[2 * local[m - 1] + 1];
	}
	if (lengths)
		*lengths = L;
done:
	free(xy);
	free(idx);
	free(local);
	return rc;
}

int plenum_order_holes(size_t *order, const plenum_design *d, double start_x, double start_y)
{
	plenum_order_group_ *g = NULL;
	size_t ng = 0;
	int rc = plenum_order_groups_(&g, &ng, d);
	if (rc == 0)
		rc = plenum_order_tour_(order, NULL, d, g, ng, start_x, start_y);
	free(g);
	return rc;
}
