/* src/study/study_plot.c: the study's PDF over plot.h: J against each axis that
 * varies (medians and interquartile bands of random and optimised layouts,
 * pooled over the other axes), each cell's random median against its
 * optimised median, and a heat map of two axes. */
#include <cairo.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "plenum/drill.h"
#include "plenum/plot.h"
#include "study/study_internal.h"

#define PAGE_W 792.0 /* pt: letter, landscape */
#define PAGE_H 612.0

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

/* Where value k of axis a sits on a numeric x axis, and the axis' label. */
static double axis_x(const plenum_study *s, int a, size_t k, const char **label)
{
	const plenum_study_axis_ *ax = &s->axes[a];
	const plenum_study_value_ *v = &ax->values[k];
	switch ((plenum_study_axis)a) {
	case PLENUM_AXIS_HOLES: *label = "holes"; return v->v;
	case PLENUM_AXIS_DRILLS:
		*label = "drill diameter (mm; a range: the mean of its ends)";
		return 500.0 * (plenum_drill_diameter(v->small) + plenum_drill_diameter(v->large));
	case PLENUM_AXIS_SUPPLY: {
		int flows = 0;
		for (size_t i = 0; i < ax->n; i++)
			flows += ax->values[i].flow;
		if (flows == 0) {
			*label = "plenum pressure above ambient (Pa)";
			return v->v - s->base.air.ambient_pressure;
		}
		if ((size_t)flows == ax->n) {
			*label = "supply flow (l/min)";
			return v->v * 60000.0;
		}
		*label = "supply (the n-th value of the spec's axis)";
		return (double)(k + 1);
	}
	case PLENUM_AXIS_MIN_SPACING: *label = "minimum spacing (mm)"; return v->v * 1000.0;
	case PLENUM_AXIS_ARRAY_SIZE: *label = "array size (mm)"; return v->v * 1000.0;
	case PLENUM_AXIS_PENDULUM_LENGTH: *label = "pendulum length (mm)"; return v->v * 1000.0;
	case PLENUM_AXIS_CONE_RADIUS: *label = "cone radius (mm)"; return v->v * 1000.0;
	}
	*label = "";
	return (double)k;
}

/* The J values of every cell whose coordinate on axis a is k (or every
 * cell, a < 0), random or optimised, sorted into a new array. */
static double *pool(const plenum_study *s, const plenum_study_cell_summary_ *cs, int a, size_t k,
                    int optimised, size_t *n)
{
	size_t total = 0, idx[PLENUM_STUDY_AXES];
	for (size_t c = 0; c < s->cells; c++)
		total += optimised ? cs[c].no : cs[c].nr;
	double *v = malloc((total + 1) * sizeof *v);
	*n = 0;
	if (!v)
		return NULL;
	for (size_t c = 0; c < s->cells; c++) {
		plenum_study_cell_coords_(s, c, idx);
		if (a >= 0 && idx[a] != k)
			continue;
		size_t m = optimised ? cs[c].no : cs[c].nr;
		memcpy(v + *n, optimised ? cs[c].jo : cs[c].jr, m * sizeof *v);
		*n += m;
	}
	qsort(v, *n, sizeof *v, cmp_double);
	return v;
}

/* A median line and its interquartile band. */
static void band(plenum_canvas *c, const plenum_axes *ax, const double *x, const double *q25,
                 const double *q50, const double *q75, size_t n, plenum_color col)
{
	cairo_t *cr = plenum_canvas_cairo(c);
	int open = 0;
	double px, py;
	cairo_save(cr);
	cairo_new_path(cr);
	for (size_t i = 0; i < n; i++) {
		if (!isfinite(q75[i]))
			continue;
		plenum_axes_to_page(ax, x[i], q75[i], &px, &py);
		if (open++)
			cairo_line_to(cr, px, py);
		else
			cairo_move_to(cr, px, py);
	}
	for (size_t i = n; i-- > 0;) {
		if (!isfinite(q25[i]))
			continue;
		plenum_axes_to_page(ax, x[i], q25[i], &px, &py);
		cairo_line_to(cr, px, py);
	}
	if (open) {
		cairo_close_path(cr);
		cairo_set_source_rgba(cr, col.r, col.g, col.b, 0.22);
		cairo_fill(cr);
	}
	cairo_restore(cr);
	double *xs = malloc((n + 1) * sizeof *xs), *ys = malloc((n + 1) * sizeof *ys);
	size_t m = 0;
	for (size_t i = 0; xs && ys && i < n; i++)
		if (isfinite(q50[i])) {
			xs[m] = x[i];
			ys[m++] = q50[i];
		}
	if (xs && ys) {
		plenum_axes_line(c, ax, xs, ys, m, col, 1.4);
		plenum_axes_points(c, ax, xs, ys, m, col, 2.2);
	}
	free(xs);
	free(ys);
}

static int axis_page(plenum_canvas *c, const plenum_study *s, const plenum_study_cell_summary_ *cs,
                     int a, int first)
{
	size_t n = s->axes[a].n;
	double *x = calloc(n, sizeof *x), *q = calloc(6 * n, sizeof *q);
	const char *label = "";
	char title[160];
	int rc = 0;
	if (!x || !q) {
		rc = plenum_error(PLENUM_ENOMEM, "out of memory");
		goto done;
	}
	if (!first && (rc = plenum_canvas_next_page(c)) < 0)
		goto done;
	plenum_axes ax = PLENUM_AXES_INIT;
	ax.left = 90;
	ax.top = 70;
	ax.width = PAGE_W - 150;
	ax.height = PAGE_H - 160;
	for (size_t k = 0; k < n; k++) {
		x[k] = axis_x(s, a, k, &label);
		for (int opt = 0; opt < 2; opt++) {
			size_t m;
			double *v = pool(s, cs, a, k, opt, &m);
			if (!v) {
				rc = plenum_error(PLENUM_ENOMEM, "out of memory");
				goto done;
			}
			q[(3 * opt + 0) * n + k] = plenum_study_quantile_(v, m, 0.25);
			q[(3 * opt + 1) * n + k] = plenum_study_quantile_(v, m, 0.5);
			q[(3 * opt + 2) * n + k] = plenum_study_quantile_(v, m, 0.75);
			free(v);
		}
	}
	snprintf(title, sizeof title, "J against %s (median, interquartile band; pooled over the "
	         "other axes)", plenum_study_axis_to_string((plenum_study_axis)a));
	ax.title = title;
	ax.xlabel = label;
	ax.ylabel = "chaotic coverage J";
	plenum_axes_fit(&ax, x, NULL, n);
	plenum_axes_fit(&ax, NULL, q, 6 * n);
	plenum_axes_pad(&ax, 0.06);
	plenum_axes_begin(c, &ax);
	band(c, &ax, x, q, q + n, q + 2 * n, n, PLENUM_BLUE);
	band(c, &ax, x, q + 3 * n, q + 4 * n, q + 5 * n, n, PLENUM_RED);
	plenum_legend_entry le[2] = {{"random layouts", PLENUM_BLUE, 0},
	                             {"optimised layouts", PLENUM_RED, 0}};
	plenum_axes_legend(c, &ax, le, 2);
	plenum_axes_end(c, &ax);
done:
	free(x);
	free(q);
	return rc;
}

static int scatter_page(plenum_canvas *c, const plenum_study *s, const plenum_study_cell_summary_ *cs)
{
	double *x = calloc(s->cells + 2, sizeof *x), *y = calloc(s->cells + 2, sizeof *y);
	size_t m = 0;
	char line[512];
	if (!x || !y) {
		free(x);
		free(y);
		return plenum_error(PLENUM_ENOMEM, "out of memory");
	}
	for (size_t k = 0; k < s->cells; k++)
		if (isfinite(cs[k].rq[2]) && isfinite(cs[k].oq[2])) {
			x[m] = cs[k].rq[2];
			y[m++] = cs[k].oq[2];
		}
	snprintf(line, sizeof line, "plenum study %s: %zu cells; per cell %u random layouts and %u "
	         "optimisations (%s, %ld evaluations); every layout scored on %u releases x %gs "
	         "(release seed %llu, held-out set); study seed %llu", s->name, s->cells, s->random,
	         s->seeds, plenum_opt_algorithm_to_string(s->algorithm), s->evaluations,
	         s->eval.releases, s->eval.duration, (unsigned long long)s->eval.seed,
	         (unsigned long long)s->seed);
	plenum_canvas_paragraph(c, 60, 36, PAGE_W - 120, 10, PLENUM_BLACK, line);
	plenum_axes ax = PLENUM_AXES_INIT;
	ax.left = 200;
	ax.top = 90;
	ax.width = 400;
	ax.height = 400;
	ax.title = "Each cell: median J of its optimised layouts against its random ones";
	ax.xlabel = "median J, random layouts";
	ax.ylabel = "median J, optimised layouts";
	ax.equal = 1;
	plenum_axes_fit(&ax, x, y, m);
	plenum_axes_fit(&ax, y, x, m);
	plenum_axes_pad(&ax, 0.08);
	plenum_axes_begin(c, &ax);
	double d[2] = {-1, 2};
	plenum_axes_line(c, &ax, d, d, 2, PLENUM_GREY, 0.8);
	plenum_axes_points(c, &ax, x, y, m, PLENUM_RED, 2.6);
	plenum_axes_end(c, &ax);
	free(x);
	free(y);
	return 0;
}

/* Dark blue to yellow through green, a perceptually ordered ramp. */
static plenum_color ramp(double t)
{
	static const double stops[5][3] = {{0.27, 0.00, 0.33}, {0.23, 0.32, 0.55}, {0.13, 0.57, 0.55},
	                                   {0.37, 0.79, 0.38}, {0.99, 0.91, 0.14}};
	if (!(t >= 0))
		t = 0;
	if (t > 1)
		t = 1;
	double f = t * 4;
	int i = (int)floor(f);
	if (i >= 4)
		i = 3;
	f -= i;
	plenum_color col = {stops[i][0] + f * (stops[i + 1][0] - stops[i][0]),
	                    stops[i][1] + f * (stops[i + 1][1] - stops[i][1]),
	                    stops[i][2] + f * (stops[i + 1][2] - stops[i][2]), 1.0};
	return col;
}

static int heat_page(plenum_canvas *c, const plenum_study *s, const plenum_study_cell_summary_ *cs,
                     int ax_, int ay_)
{
	size_t nx = s->axes[ax_].n, ny = s->axes[ay_].n;
	int opt = s->seeds > 0;
	double *v = calloc(nx * ny, sizeof *v);
	int rc = 0;
	char buf[200];
	if (!v)
		return plenum_error(PLENUM_ENOMEM, "out of memory");
	double lo = INFINITY, hi = -INFINITY;
	for (size_t i = 0; i < nx; i++)
		for (size_t j = 0; j < ny; j++) {
			/* Pool the cells at (i, j) over the other axes. */
			size_t total = 0, m = 0, idx[PLENUM_STUDY_AXES];
			for (size_t k = 0; k < s->cells; k++)
				total += opt ? cs[k].no : cs[k].nr;
			double *p = malloc((total + 1) * sizeof *p);
			if (!p) {
				rc = plenum_error(PLENUM_ENOMEM, "out of memory");
				goto done;
			}
			for (size_t k = 0; k < s->cells; k++) {
				plenum_study_cell_coords_(s, k, idx);
				if (idx[ax_] != i || idx[ay_] != j)
					continue;
				size_t n = opt ? cs[k].no : cs[k].nr;
				memcpy(p + m, opt ? cs[k].jo : cs[k].jr, n * sizeof *p);
				m += n;
			}
			qsort(p, m, sizeof *p, cmp_double);
			v[i * ny + j] = plenum_study_quantile_(p, m, 0.5);
			free(p);
			if (isfinite(v[i * ny + j])) {
				lo = fmin(lo, v[i * ny + j]);
				hi = fmax(hi, v[i * ny + j]);
			}
		}
	if ((rc = plenum_canvas_next_page(c)) < 0)
		goto done;
	int others = 0;
	for (int a = 0; a < PLENUM_STUDY_AXES; a++)
		others += a != ax_ && a != ay_ && s->axes[a].present && s->axes[a].n > 1;
	snprintf(buf, sizeof buf, "Median J of the %s layouts over %s and %s%s", opt ? "optimised" : "random",
	         plenum_study_axis_to_string((plenum_study_axis)ax_),
	         plenum_study_axis_to_string((plenum_study_axis)ay_),
	         others ? " (pooled over the other axes)" : "");
	plenum_canvas_text(c, PAGE_W / 2, 48, 12, PLENUM_ALIGN_CENTRE, 1, PLENUM_BLACK, buf);
	double left = 130, top = 80, w = PAGE_W - 230, h = PAGE_H - 170;
	double cw = w / (double)nx, ch = h / (double)ny;
	cairo_t *cr = plenum_canvas_cairo(c);
	for (size_t i = 0; i < nx; i++)
		for (size_t j = 0; j < ny; j++) {
			double x0 = left + cw * (double)i, y0 = top + h - ch * (double)(j + 1);
			double val = v[i * ny + j];
			plenum_color col = isfinite(val) ? ramp(hi > lo ? (val - lo) / (hi - lo) : 0.5)
			                                 : PLENUM_GREY;
			/* Overlap the next cell by half a point, so no seam shows
			 * between antialiased edges. */
			cairo_rectangle(cr, x0, y0 - (j + 1 < ny ? 0.5 : 0), cw + (i + 1 < nx ? 0.5 : 0),
			                ch + (j + 1 < ny ? 0.5 : 0));
			cairo_set_source_rgb(cr, col.r, col.g, col.b);
			cairo_fill(cr);
			if (isfinite(val))
				snprintf(buf, sizeof buf, "%.3f", val);
			else
				snprintf(buf, sizeof buf, "-");
			double lum = 0.3 * col.r + 0.59 * col.g + 0.11 * col.b;
			plenum_canvas_text(c, x0 + cw / 2, y0 + ch / 2 + 3, cw > 40 && ch > 14 ? 9 : 6,
			                   PLENUM_ALIGN_CENTRE, 0, lum > 0.5 ? PLENUM_BLACK : (plenum_color){1, 1, 1, 1},
			                   buf);
		}
	cairo_set_source_rgb(cr, 0, 0, 0);
	cairo_set_line_width(cr, 0.8);
	cairo_rectangle(cr, left, top, w, h);
	cairo_stroke(cr);
	for (size_t i = 0; i < nx; i++)
		plenum_canvas_text(c, left + cw * ((double)i + 0.5), top + h + 14, 9, PLENUM_ALIGN_CENTRE, 0,
		                   PLENUM_BLACK, s->axes[ax_].values[i].text);
	for (size_t j = 0; j < ny; j++)
		plenum_canvas_text(c, left - 6, top + h - ch * ((double)j + 0.5) + 3, 9, PLENUM_ALIGN_RIGHT,
		                   0, PLENUM_BLACK, s->axes[ay_].values[j].text);
	plenum_canvas_text(c, left + w / 2, top + h + 32, 10, PLENUM_ALIGN_CENTRE, 0, PLENUM_BLACK,
	                   plenum_study_axis_to_string((plenum_study_axis)ax_));
	plenum_canvas_text(c, left - 60, top - 10, 10, PLENUM_ALIGN_LEFT, 0, PLENUM_BLACK,
	                   plenum_study_axis_to_string((plenum_study_axis)ay_));
	/* The colour key. */
	for (int k = 0; k < 50; k++) {
		plenum_color col = ramp((k + 0.5) / 50.0);
		cairo_rectangle(cr, left + w + 30, top + h - h * (k + 1) / 50.0, 16, h / 50.0 + 0.3);
		cairo_set_source_rgb(cr, col.r, col.g, col.b);
		cairo_fill(cr);
	}
	if (isfinite(lo)) {
		snprintf(buf, sizeof buf, "%.3f", hi);
		plenum_canvas_text(c, left + w + 50, top + 8, 9, PLENUM_ALIGN_LEFT, 0, PLENUM_BLACK, buf);
		snprintf(buf, sizeof buf, "%.3f", lo);
		plenum_canvas_text(c, left + w + 50, top + h, 9, PLENUM_ALIGN_LEFT, 0, PLENUM_BLACK, buf);
	}
done:
	free(v);
	return rc;
}

int plenum_study_plot_(const plenum_study *s, const plenum_study_cell_summary_ *cs, const char *path)
{
	plenum_canvas *c = NULL;
	char title[200];
	int rc = plenum_canvas_new(&c, PLENUM_PLOT_PDF, PAGE_W, PAGE_H);
	if (rc < 0)
		return rc;
	snprintf(title, sizeof title, "plenum study %s", s->name);
	if ((rc = plenum_canvas_set_info(c, title, "plenum " PLENUM_VERSION, NULL)) < 0)
		goto done;
	if ((rc = scatter_page(c, s, cs)) < 0)
		goto done;
	int varied[PLENUM_STUDY_AXES], nv = 0;
	for (int a = 0; a < PLENUM_STUDY_AXES; a++)
		if (s->axes[a].present && s->axes[a].n > 1) {
			varied[nv++] = a;
			if ((rc = axis_page(c, s, cs, a, 0)) < 0)
				goto done;
		}
	int hx = s->heat_x, hy = s->heat_y;
	if (hx < 0 && nv >= 2) {
		hx = varied[0];
		hy = varied[1];
	}
	if (hx >= 0 && (rc = heat_page(c, s, cs, hx, hy)) < 0)
		goto done;
	rc = plenum_canvas_save(c, path);
done:
	plenum_canvas_free(c);
	return rc;
}
