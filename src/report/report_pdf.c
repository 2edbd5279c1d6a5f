/* src/report/report_pdf.c: the report as a PDF over plot.h's canvas: for a
 * design its summary (the paper's Appendix V, with J), the layout, figs.
 * 6-11, the valve curve, Table I and the energy budget; for a tracked run figs. 3 and 4, the
 * histograms and the measured radial distances against simulated ones. */
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <cairo.h>
#include "report/report_internal.h"
#include "util/common_internal.h"
#include "plenum/common.h"
#include "plenum/plot.h"
#include "plenum/units.h"

#define TABLE_ROWS_MAX 10000      /* cone entries kept per butterfly start */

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

/* ---- the energy budget ---- */

/* The SI prefix that shows magnitude v (>= 0) as 1 to 1000: its factor, and
 * the prefix in *prefix ("" for none; u for micro, the PDF's text being
 * ASCII). */
static double si_prefix(double v, const char **prefix)
{
	static const struct {
		double f;
		const char *p;
	} u[] = {{1.0, ""}, {1e3, "m"}, {1e6, "u"}, {1e9, "n"}, {1e12, "p"}, {1e15, "f"}};
	size_t k = 0;
	if (v > 0.0)
		while (k + 1 < sizeof u / sizeof u[0] && v * u[k].f < 1.0)
			k++;
	*prefix = u[k].p;
	return u[k].f;
}

static double max_abs(const double *v, size_t n)
{
	double m = 0.0;
	for (size_t i = 0; i < n; i++)
		m = fmax(m, fabs(v[i]));
	return m;
}

static void page_energy(pdf *p)
{
	const plenum_report *r = p->r;
	const plenum_report_summary *s = &r->s;
	const energy_budget *b = &r->eb_run;
	const char *ep, *pp;
	char yl[48], cells[4][2][48];
	page_begin(p, "Energy budget: what the jets put in and the damping takes out");
	double emax = fmax(fmax(max_abs(b->e, b->n), max_abs(b->own, b->n)),
	                   fmax(max_abs(b->wj, b->n), max_abs(b->wd, b->n)));
	double ef = si_prefix(emax, &ep);
	plenum_axes a = axes_at(p->L + 45, 96, p->R - p->L - 50, 190,
	                        "Energy of the run of figs. 7, 8 and 11 against time", "t (s)",
	                        fmt(yl, sizeof yl, "energy (%sJ)", ep));
	a.yscale = ef;
	a.x0 = 0.0;
	a.x1 = r->o.duration;
	plenum_axes_fit(&a, NULL, b->e, b->n);
	plenum_axes_fit(&a, NULL, b->own, b->n);
	a.y0 = fmin(a.y0, 0.0); /* from 0, so that a drift looks its size */
	a.y1 = a.y1 > a.y0 ? a.y1 + 0.3 * (a.y1 - a.y0) : a.y0 + 1.0;
	plenum_axes_begin(p->c, &a);
	plenum_axes_line(p->c, &a, b->t, b->own, b->n, PLENUM_ORANGE, 0.4);
	plenum_axes_line(p->c, &a, b->t, b->e, b->n, PLENUM_BLUE, 0.6);
	plenum_legend_entry le[] = {{"energy, the jets' potential included", PLENUM_BLUE, 0},
	                            {"the pendulum's own: kinetic and gravity's", PLENUM_ORANGE, 0}};
	plenum_axes_legend(p->c, &a, le, 2);
	plenum_axes_end(p->c, &a);

	plenum_axes w = axes_at(p->L + 45, 96 + 190 + 62, p->R - p->L - 50, 170,
	                        "Work done on the pendulum since the start", "t (s)",
	                        fmt(yl, sizeof yl, "work (%sJ)", ep));
	w.yscale = ef;
	w.x0 = 0.0;
	w.x1 = r->o.duration;
	w.y0 = 0.0;
	plenum_axes_fit(&w, NULL, b->wj, b->n);
	plenum_axes_fit(&w, NULL, b->wd, b->n);
	if (!(w.y1 > w.y0))
		w.y1 = w.y0 + 1.0;
	double span = w.y1 - w.y0;
	w.y1 += 0.3 * span;
	w.y0 -= 0.05 * span;
	plenum_axes_begin(p->c, &w);
	double zx[2] = {0.0, r->o.duration}, zy[2] = {0.0, 0.0};
	plenum_axes_line(p->c, &w, zx, zy, 2, PLENUM_GREY, 0.5);
	plenum_axes_line(p->c, &w, b->t, b->wj, b->n, PLENUM_BLUE, 0.7);
	plenum_axes_line(p->c, &w, b->t, b->wd, b->n, PLENUM_RED, 0.7);
	plenum_legend_entry lw[] = {{"put in by the jets", PLENUM_BLUE, 0},
	                            {"taken out by the damping", PLENUM_RED, 0}};
	plenum_axes_legend(p->c, &w, lw, 2);
	plenum_axes_end(p->c, &w);

	/* The time-averaged balance. */
	double mj = s->mean_jet_power, md = s->mean_damping_power;
	double own = b->t1 > 0.0 ? (s->own_energy_end - s->own_energy_start) / b->t1 : 0.0;
	double pf = si_prefix(fmax(fmax(fabs(mj), fabs(md)), fabs(mj - md)), &pp);
	double y = 96 + 190 + 62 + 170 + 54;
	y = heading(p, y, fmt(cells[0][0], sizeof cells[0][0], "The balance over the %g s run",
	                      r->o.duration));
	const char *lab[4] = {"mean power of the jets", "mean power of the damping",
	                      "jets less damping", "change of the pendulum's own energy, a second"};
	double val[4] = {mj, md, mj - md, own};
	const double cx[2] = {p->L, p->L + 250};
	for (int k = 0; k < 4; k++) {
		const char *c[2] = {lab[k], fmt(cells[k][1], sizeof cells[k][1], "%.4g %sW",
		                                val[k] * pf, pp)};
		y = row(p, y, cx, 2, c, k == 2, 9.5, PLENUM_BLACK);
	}
	y += 6;
	double gamma = plenum_model_damping_rate(r->m), drift = 0.0;
	for (size_t i = 1; i < b->n; i++)
		drift = fmax(drift, fabs(b->e[i] - b->e[0]));
	char damp[200], jets[400];
	if (gamma > 0.0)
		fmt(damp, sizeof damp, "The damping, of quality factor %.4g, takes m (omega / Q) v^2.",
		    plenum_model_omega(r->m) / gamma);
	else
		fmt(damp, sizeof damp,
		    "The report's runs are undamped, as J is scored (docs/objective.md), so the "
		    "damping takes nothing.");
	if (r->o.model == PLENUM_MODEL_PAPER)
		fmt(jets, sizeof jets,
		    "The paper's scheme keeps neither balance to the step's accuracy: it applies half "
		    "the acceleration (its period is sqrt(2) too long), so the pendulum's energy does "
		    "not follow the forces' work, and the energy wanders up to %.3g %sJ from its "
		    "start.",
		    drift * ef, ep);
	else
		fmt(jets, sizeof jets,
		    "The physical model's jets are a conservative field: what they put in they take "
		    "back, so their work, integrated exactly, is the fall of their potential, and the "
		    "energy that counts it stays level, to the integrator's %.2g of its start.",
		    b->n && b->e[0] != 0.0 ? drift / fabs(b->e[0]) : 0.0);
	caption(p, y,
	        "The run of figs. 7, 8 and 11 (from rest at (%.2f, %.2f) mm, at the recommended "
	        "%.1f Pa above ambient, dt %g ms), its powers integrated over every step: the jets' "
	        "push on the tip dotted with its velocity, and the damping's m (omega / Q) v^2, as "
	        "`plenum simulate` gives them in its p_jets and p_damping columns. Their difference "
	        "is the rate of change of the pendulum's own energy, kinetic and gravity's, without "
	        "the jets' potential. %s %s energy.tsv with --data holds the series.",
	        s->x0 * MM, s->y0 * MM, s->eval.recommended_pressure, r->dt * 1e3, damp, jets);
}

/* ---- a tracked run: the paper's figs. 3 and 4, histograms, comparison ---- */

static void page_track_summary(pdf *p)
{
	const plenum_report *r = p->r;
	const plenum_tracked_run *tr = &r->tr;
	const plenum_report_summary *s = &r->s;
	const char *u = tr->metric ? "mm" : "px";
	double f = tr->metric ? MM : 1.0;
	char v[17][128];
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
	y = caption(p, y,
	            "Successive positions of a pendulum are not independent samples, so the p-value is "
	            "only a guide; D, the largest gap between the two distribution functions, is the "
	            "measure. The simulation knows nothing of the real device's friction and air "
	            "supply beyond the design's parameters (first page).");
	y += 8;
	y = heading(p, y, "The drive that keeps it going");
	double period = plenum_model_period(r->m);
	if (!s->drive_resolved) {
		if (!(tr->interval <= period / 8.0))
			caption(p, y,
			        "Frames every %g s do not resolve the %.3g s swing, so the tip's speed and "
			        "the power that keeps it going are not measured. Track frames at %.0f per "
			        "second or more (ffmpeg's fps=) to measure them.",
			        tr->interval, period, ceil(8.0 / period));
		else
			caption(p, y,
			        "Fewer than 3 frames have tracked frames on both sides, so the tip's speed "
			        "and the power that keeps it going are not measured.");
		return;
	}
	const char *drv[][2] = {
		{"speed", fmt(v[13], 128, "rms %.3g mm/s (central differences over %zu frames)",
		              s->track_speed_rms * MM, s->track_speeds)},
		{"the pendulum's own energy", fmt(v[14], 128, "%.3g uJ over the first third, %.3g uJ "
		                                  "over the last", s->track_energy_first * 1e6,
		                                  s->track_energy_last * 1e6)},
		{"the air's damping", fmt(v[15], 128, "Q %.4g (%s)", s->track_q,
		                          s->track_q_measured ? "the design's measured ring-down"
		                                              : "the cone's air drag; no ring-down measured")},
		{"what it takes from the motion", fmt(v[16], 128, "%.3g nW", s->track_damping_power * 1e9)},
	};
	for (size_t i = 0; i < sizeof drv / sizeof drv[0]; i++)
		y = row(p, y, c2, 2, drv[i], 0, 9, PLENUM_BLACK);
	y += 4;
	double ratio = s->track_energy_last / s->track_energy_first;
	if (!(s->track_energy_first > 0.0) || !isfinite(ratio))
		caption(p, y,
		        "The tip did not move over the first third, so there is no motion to keep up "
		        "there. Where the energy holds, the damping's take is the power a model of the "
		        "device must reproduce (docs/driven.md).");
	else if (ratio > 0.8 && ratio < 1.25)
		caption(p, y,
		        "The energy holds (the last third has %.0f %% of the first's), so the jets put "
		        "in, net of their own drag, about what the air's damping takes. plenum's models "
		        "do not: the driven model comes to rest (docs/driven.md). This power is what a "
		        "model of the device must reproduce.",
		        100.0 * ratio);
	else
		caption(p, y,
		        "The energy %s to %.0f %% of the first third's, so the jets put in %s than the "
		        "air's damping takes: the motion is %s. Where it holds, the damping's take is "
		        "the power a model of the device must reproduce (docs/driven.md).",
		        ratio < 1.0 ? "falls" : "rises", 100.0 * ratio, ratio < 1.0 ? "less" : "more",
		        ratio < 1.0 ? "dying down" : "growing");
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
		page_energy(&p);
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
