/* src/draw/plot.c: canvases and axes over cairo (PNG, SVG, PDF), drawn on the
 * one surface module (draw/surface.c), so written through memory and
 * committed atomically.  Ticks at 1, 2 or 5 times a power of ten (Heckbert,
 * "Nice numbers for graph labels", Graphics Gems, 1990). */
#include <cairo-pdf.h>
#include <cairo.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "plenum/common.h"
#include "plenum/plot.h"
#include "draw/surface_internal.h"

#define PNG_SCALE 2.0

struct plenum_canvas {
	plenum_surface_ s;
	double width, height;
	int saved;
};

const char *plenum_plot_format_to_string(plenum_plot_format f)
{
	return plenum_surface_format_to_string(f);
}

/* The names in lower case only, as a plot format always took them. */
int plenum_plot_format_from_string(plenum_plot_format *out, const char *s)
{
	plenum_surface_format f;
	if (s && plenum_surface_format_from_string(&f, s) == 0 &&
	    !strcmp(s, plenum_surface_format_to_string(f))) {
		*out = f;
		return 0;
	}
	return plenum_error(PLENUM_EINPUT, "unknown plot format '%s' (expected png, svg or pdf)",
	                    s ? s : "");
}

int plenum_canvas_new(plenum_canvas **out, plenum_plot_format fmt, double width, double height)
{
	*out = NULL;
	if (!(width >= 1.0 && width <= 14400.0 && height >= 1.0 && height <= 14400.0))
		return plenum_error(PLENUM_EINPUT, "canvas size %gx%g pt is out of range", width, height);
	plenum_canvas *c = calloc(1, sizeof *c);
	if (!c)
		return plenum_error(PLENUM_ENOMEM, "out of memory");
	c->width = width;
	c->height = height;
	double scale = fmt == PLENUM_PLOT_PNG ? PNG_SCALE : 1.0;
	int rc = plenum_surface_open_(&c->s, fmt, width * scale, height * scale);
	if (rc < 0) {
		plenum_canvas_free(c);
		return rc;
	}
	if (fmt == PLENUM_PLOT_PNG)
		cairo_scale(c->s.cr, PNG_SCALE, PNG_SCALE);
	/* cairo stamps a PDF with the clock's time unless told otherwise. */
	if (fmt == PLENUM_PLOT_PDF)
		cairo_pdf_surface_set_metadata(c->s.surface, CAIRO_PDF_METADATA_CREATE_DATE, "");
	/* A white page (PNG has no page colour of its own). */
	cairo_set_source_rgb(c->s.cr, 1, 1, 1);
	cairo_paint(c->s.cr);
	cairo_select_font_face(c->s.cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
	*out = c;
	return 0;
}

int plenum_canvas_next_page(plenum_canvas *c)
{
	if (c->s.format != PLENUM_PLOT_PDF)
		return plenum_error(PLENUM_EINPUT, "only a PDF has more than one page");
	cairo_show_page(c->s.cr);
	cairo_set_source_rgb(c->s.cr, 1, 1, 1);
	cairo_paint(c->s.cr);
	return 0;
}

/* A canvas is saved once. */
static int save_once(plenum_canvas *c)
{
	if (c->saved)
		return plenum_error(PLENUM_EINPUT, "the canvas was saved already");
	c->saved = 1;
	return 0;
}

int plenum_canvas_save(plenum_canvas *c, const char *path)
{
	int rc = save_once(c);
	return rc < 0 ? rc : plenum_surface_save_(&c->s, path);
}

int plenum_canvas_finish(plenum_canvas *c, plenum_buf *out)
{
	int rc = save_once(c);
	if (rc >= 0)
		rc = plenum_surface_finish_(&c->s);
	return rc < 0 ? rc : plenum_buf_append(out, c->s.data.data, c->s.data.len);
}

void plenum_canvas_free(plenum_canvas *c)
{
	if (!c)
		return;
	plenum_surface_close_(&c->s);
	free(c);
}

/* fontconfig's own teardown; cairo loads fontconfig, so the symbol is
 * there at run time without plenum linking it (weak: absent, skipped). */
extern void FcFini(void) __attribute__((weak));

void plenum_plot_release_caches(void)
{
	cairo_debug_reset_static_data();
	if (FcFini)
		FcFini();
}

double plenum_canvas_width(const plenum_canvas *c) { return c->width; }
double plenum_canvas_height(const plenum_canvas *c) { return c->height; }
void *plenum_canvas_cairo(plenum_canvas *c) { return c->s.cr; }

/* ---- document information ---- */

/* YYYY-MM-DD, optionally followed by Thh:mm[:ss] and Z or +hh:mm/-hh:mm. */
static int iso8601(const char *s)
{
	static const char *forms[] = {"dddd-dd-dd", "dddd-dd-ddTdd:dd", "dddd-dd-ddTdd:dd:dd"};
	size_t n = strlen(s), best = 0;
	for (size_t f = 0; f < 3; f++) {
		size_t k = strlen(forms[f]), i = 0;
		if (n < k)
			continue;
		for (; i < k; i++)
			if (forms[f][i] == 'd' ? !(s[i] >= '0' && s[i] <= '9') : s[i] != forms[f][i])
				break;
		if (i == k)
			best = k;
	}
	if (!best)
		return 0;
	const char *z = s + best;
	if (best == 10)
		return *z == '\0';
	if (!strcmp(z, "") || !strcmp(z, "Z"))
		return 1;
	return (z[0] == '+' || z[0] == '-') && strlen(z) == 6 && z[3] == ':' &&
	       z[1] >= '0' && z[1] <= '9' && z[2] >= '0' && z[2] <= '9' && z[4] >= '0' &&
	       z[4] <= '9' && z[5] >= '0' && z[5] <= '9';
}

int plenum_canvas_set_info(plenum_canvas *c, const char *title, const char *creator,
                           const char *date)
{
	if (date && *date && !iso8601(date))
		return plenum_error(PLENUM_EINPUT, "date '%s' is not ISO 8601 (YYYY-MM-DD[Thh:mm[:ss][Z]])",
		                    date);
	if (c->s.format != PLENUM_PLOT_PDF)
		return 0;
	cairo_pdf_surface_set_metadata(c->s.surface, CAIRO_PDF_METADATA_TITLE, title ? title : "");
	cairo_pdf_surface_set_metadata(c->s.surface, CAIRO_PDF_METADATA_CREATOR, creator ? creator : "");
	cairo_pdf_surface_set_metadata(c->s.surface, CAIRO_PDF_METADATA_CREATE_DATE, date ? date : "");
	return 0;
}

static void set_colour(cairo_t *cr, plenum_color col)
{
	cairo_set_source_rgba(cr, col.r, col.g, col.b, col.a);
}

void plenum_canvas_text(plenum_canvas *c, double x, double y, double size, plenum_align align,
                        int bold, plenum_color col, const char *text)
{
	cairo_t *cr = c->s.cr;
	if (!cr || !text)
		return;
	cairo_save(cr);
	cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
	                       bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
	cairo_set_font_size(cr, size);
	cairo_text_extents_t ext;
	cairo_text_extents(cr, text, &ext);
	double dx = align == PLENUM_ALIGN_LEFT ? 0.0
	            : align == PLENUM_ALIGN_CENTRE ? -0.5 * ext.x_advance : -ext.x_advance;
	set_colour(cr, col);
	cairo_move_to(cr, x + dx, y);
	cairo_show_text(cr, text);
	cairo_restore(cr);
}

double plenum_canvas_paragraph(plenum_canvas *c, double x, double y, double width, double size,
                               plenum_color col, const char *text)
{
	cairo_t *cr = c->s.cr;
	double lead = 1.3 * size;
	if (!cr || !text)
		return y;
	size_t n = strlen(text);
	char *line = malloc(n + 1);
	if (!line)
		return y;
	cairo_save(cr);
	cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
	cairo_set_font_size(cr, size);
	const char *p = text;
	while (*p) {
		while (*p == ' ')
			p++;
		if (!*p)
			break;
		/* Take words while the line fits; the first word always. */
		size_t len = 0, fit = 0;
		const char *q = p;
		while (*q) {
			const char *w = q;
			while (*w && *w != ' ')
				w++;
			size_t cand = (size_t)(w - p);
			memcpy(line, p, cand);
			line[cand] = '\0';
			cairo_text_extents_t ext;
			cairo_text_extents(cr, line, &ext);
			if (fit && ext.x_advance > width)
				break;
			fit = 1;
			len = cand;
			q = w;
			while (*q == ' ')
				q++;
		}
		memcpy(line, p, len);
		line[len] = '\0';
		plenum_canvas_text(c, x, y, size, PLENUM_ALIGN_LEFT, 0, col, line);
		y += lead;
		p += len;
	}
	cairo_restore(cr);
	free(line);
	return y;
}

/* ---- axes ---- */

void plenum_axes_fit(plenum_axes *a, const double *x, const double *y, size_t n)
{
	for (size_t i = 0; i < n; i++) {
		if (x && isfinite(x[i])) {
			double v = x[i] * a->xscale;
			if (a->x0 == a->x1 && a->x0 == 0.0)
				a->x0 = a->x1 = v;
			a->x0 = fmin(a->x0, v);
			a->x1 = fmax(a->x1, v);
		}
		if (y && isfinite(y[i])) {
			double v = y[i] * a->yscale;
			if (a->y0 == a->y1 && a->y0 == 0.0)
				a->y0 = a->y1 = v;
			a->y0 = fmin(a->y0, v);
			a->y1 = fmax(a->y1, v);
		}
	}
}

void plenum_axes_pad(plenum_axes *a, double frac)
{
	double sx = a->x1 - a->x0, sy = a->y1 - a->y0;
	a->x0 -= frac * sx;
	a->x1 += frac * sx;
	a->y0 -= frac * sy;
	a->y1 += frac * sy;
}

static double nice(double x, int round_it)
{
	double e = floor(log10(x));
	double f = x / pow(10.0, e), nf;
	if (round_it)
		nf = f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10;
	else
		nf = f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10;
	return nf * pow(10.0, e);
}

static double tick_step(double lo, double hi, double target)
{
	double range = nice(hi - lo, 0);
	return nice(range / target, 1);
}

static void format_tick(char *buf, size_t n, double v, double step)
{
	int dec = step >= 1.0 ? 0 : (int)ceil(-log10(step) - 1e-9);
	if (dec > 10)
		dec = 10;
	if (fabs(v) < step * 1e-9)
		v = 0.0;
	snprintf(buf, n, "%.*f", dec, v);
}

void plenum_axes_to_page(const plenum_axes *a, double x, double y, double *px, double *py)
{
	*px = a->fx0 + (x * a->xscale - a->x0) / (a->x1 - a->x0) * a->fw;
	*py = a->fy0 + a->fh - (y * a->yscale - a->y0) / (a->y1 - a->y0) * a->fh;
}

void plenum_axes_begin(plenum_canvas *c, plenum_axes *a)
{
	cairo_t *cr = c->s.cr;
	if (!(a->x1 > a->x0)) {
		a->x0 -= 0.5;
		a->x1 = a->x0 + 1.0;
	}
	if (!(a->y1 > a->y0)) {
		a->y0 -= 0.5;
		a->y1 = a->y0 + 1.0;
	}
	a->fx0 = a->left;
	a->fy0 = a->top;
	a->fw = a->width;
	a->fh = a->height;
	if (a->equal) {
		/* Widen the data range (not the frame) so one unit is as long on
		 * both axes. */
		double sx = (a->x1 - a->x0) / a->width, sy = (a->y1 - a->y0) / a->height;
		if (sx > sy) {
			double mid = 0.5 * (a->y0 + a->y1), half = 0.5 * sx * a->height;
			a->y0 = mid - half;
			a->y1 = mid + half;
		} else {
			double mid = 0.5 * (a->x0 + a->x1), half = 0.5 * sy * a->width;
			a->x0 = mid - half;
			a->x1 = mid + half;
		}
	}
	if (!cr)
		return;
	cairo_save(cr);
	cairo_set_font_size(cr, 9.0);
	char buf[64];
	double xs = tick_step(a->x0, a->x1, a->fw > 250 ? 8 : 5);
	double ys = tick_step(a->y0, a->y1, a->fh > 250 ? 8 : 5);
	cairo_set_line_width(cr, 0.6);
	for (double v = ceil(a->x0 / xs) * xs; v <= a->x1 + xs * 1e-9; v += xs) {
		double px = a->fx0 + (v - a->x0) / (a->x1 - a->x0) * a->fw;
		if (a->grid) {
			cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
			cairo_move_to(cr, px, a->fy0);
			cairo_line_to(cr, px, a->fy0 + a->fh);
			cairo_stroke(cr);
		}
		cairo_set_source_rgb(cr, 0, 0, 0);
		cairo_move_to(cr, px, a->fy0 + a->fh);
		cairo_line_to(cr, px, a->fy0 + a->fh + 4);
		cairo_stroke(cr);
		format_tick(buf, sizeof buf, v, xs);
		plenum_canvas_text(c, px, a->fy0 + a->fh + 14, 9.0, PLENUM_ALIGN_CENTRE, 0, PLENUM_BLACK,
		                   buf);
	}
	double widest = 0.0;
	for (double v = ceil(a->y0 / ys) * ys; v <= a->y1 + ys * 1e-9; v += ys) {
		double py = a->fy0 + a->fh - (v - a->y0) / (a->y1 - a->y0) * a->fh;
		if (a->grid) {
			cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
			cairo_move_to(cr, a->fx0, py);
			cairo_line_to(cr, a->fx0 + a->fw, py);
			cairo_stroke(cr);
		}
		cairo_set_source_rgb(cr, 0, 0, 0);
		cairo_move_to(cr, a->fx0 - 4, py);
		cairo_line_to(cr, a->fx0, py);
		cairo_stroke(cr);
		format_tick(buf, sizeof buf, v, ys);
		cairo_text_extents_t ext;
		cairo_text_extents(cr, buf, &ext);
		widest = fmax(widest, ext.x_advance);
		plenum_canvas_text(c, a->fx0 - 6, py + 3, 9.0, PLENUM_ALIGN_RIGHT, 0, PLENUM_BLACK, buf);
	}
	cairo_set_source_rgb(cr, 0, 0, 0);
	cairo_set_line_width(cr, 0.8);
	cairo_rectangle(cr, a->fx0, a->fy0, a->fw, a->fh);
	cairo_stroke(cr);
	if (a->title)
		plenum_canvas_text(c, a->fx0 + 0.5 * a->fw, a->fy0 - 8, 11.0, PLENUM_ALIGN_CENTRE, 1,
		                   PLENUM_BLACK, a->title);
	if (a->xlabel)
		plenum_canvas_text(c, a->fx0 + 0.5 * a->fw, a->fy0 + a->fh + 30, 10.0,
		                   PLENUM_ALIGN_CENTRE, 0, PLENUM_BLACK, a->xlabel);
	if (a->ylabel) {
		cairo_save(cr);
		cairo_translate(cr, a->fx0 - widest - 16, a->fy0 + 0.5 * a->fh);
		cairo_rotate(cr, -M_PI / 2);
		cairo_set_font_size(cr, 10.0);
		cairo_text_extents_t ext;
		cairo_text_extents(cr, a->ylabel, &ext);
		cairo_move_to(cr, -0.5 * ext.x_advance, 0);
		cairo_show_text(cr, a->ylabel);
		cairo_restore(cr);
	}
	cairo_restore(cr);
	cairo_save(cr);
	cairo_rectangle(cr, a->fx0, a->fy0, a->fw, a->fh);
	cairo_clip(cr);
}

void plenum_axes_end(plenum_canvas *c, plenum_axes *a)
{
	(void)a;
	if (c->s.cr)
		cairo_restore(c->s.cr);
}

void plenum_axes_line(plenum_canvas *c, const plenum_axes *a, const double *x, const double *y,
                      size_t n, plenum_color col, double width)
{
	cairo_t *cr = c->s.cr;
	if (!cr || n == 0)
		return;
	cairo_save(cr);
	set_colour(cr, col);
	cairo_set_line_width(cr, width);
	cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
	int pen = 0;
	for (size_t i = 0; i < n; i++) {
		if (!isfinite(x[i]) || !isfinite(y[i])) {
			pen = 0;
			continue;
		}
		double px, py;
		plenum_axes_to_page(a, x[i], y[i], &px, &py);
		if (pen)
			cairo_line_to(cr, px, py);
		else
			cairo_move_to(cr, px, py);
		pen = 1;
	}
	cairo_stroke(cr);
	cairo_restore(cr);
}

void plenum_axes_points(plenum_canvas *c, const plenum_axes *a, const double *x, const double *y,
                        size_t n, plenum_color col, double radius)
{
	cairo_t *cr = c->s.cr;
	if (!cr)
		return;
	cairo_save(cr);
	set_colour(cr, col);
	for (size_t i = 0; i < n; i++) {
		if (!isfinite(x[i]) || !isfinite(y[i]))
			continue;
		double px, py;
		plenum_axes_to_page(a, x[i], y[i], &px, &py);
		cairo_new_sub_path(cr);
		cairo_arc(cr, px, py, radius, 0, 2 * M_PI);
	}
	cairo_fill(cr);
	cairo_restore(cr);
}

void plenum_axes_circle(plenum_canvas *c, const plenum_axes *a, double x, double y, double r,
                        plenum_color col, int filled, double width)
{
	cairo_t *cr = c->s.cr;
	if (!cr)
		return;
	double px, py;
	plenum_axes_to_page(a, x, y, &px, &py);
	double rx = r * a->xscale / (a->x1 - a->x0) * a->fw;
	double ry = r * a->yscale / (a->y1 - a->y0) * a->fh;
	cairo_save(cr);
	set_colour(cr, col);
	cairo_translate(cr, px, py);
	cairo_scale(cr, rx > 0 ? rx : 1e-9, ry > 0 ? ry : 1e-9);
	cairo_arc(cr, 0, 0, 1, 0, 2 * M_PI);
	cairo_restore(cr);
	cairo_save(cr);
	set_colour(cr, col);
	if (filled)
		cairo_fill(cr);
	else {
		cairo_set_line_width(cr, width);
		cairo_stroke(cr);
	}
	cairo_restore(cr);
}

void plenum_axes_text(plenum_canvas *c, const plenum_axes *a, double x, double y, double size,
                      plenum_align align, plenum_color col, const char *text)
{
	double px, py;
	plenum_axes_to_page(a, x, y, &px, &py);
	plenum_canvas_text(c, px, py, size, align, 0, col, text);
}

void plenum_axes_bars(plenum_canvas *c, const plenum_axes *a, double lo, double width,
                      const double *v, size_t n, plenum_color col)
{
	cairo_t *cr = c->s.cr;
	if (!cr)
		return;
	cairo_save(cr);
	for (size_t i = 0; i < n; i++) {
		double x0, y0, x1, y1;
		plenum_axes_to_page(a, lo + (double)i * width, 0.0, &x0, &y0);
		plenum_axes_to_page(a, lo + (double)(i + 1) * width, v[i], &x1, &y1);
		cairo_rectangle(cr, x0, y1, x1 - x0, y0 - y1);
	}
	set_colour(cr, col);
	cairo_fill_preserve(cr);
	cairo_set_source_rgba(cr, 0, 0, 0, 0.6);
	cairo_set_line_width(cr, 0.3);
	cairo_stroke(cr);
	cairo_restore(cr);
}

void plenum_axes_histogram(plenum_canvas *c, const plenum_axes *a, double lo, double hi,
                           double width, const size_t *counts, size_t n, plenum_color col,
                           plenum_plot_curve fit, const void *payload, plenum_color fitcol)
{
	if (n == 0)
		return;
	double *v = malloc(n * sizeof *v);
	if (!v)
		return;
	for (size_t i = 0; i < n; i++)
		v[i] = (double)counts[i];
	plenum_axes_bars(c, a, lo, width, v, n, col);
	free(v);
	if (!fit)
		return;
	enum { N = 200 };
	double x[N], y[N];
	for (int i = 0; i < N; i++) {
		x[i] = lo + (hi - lo) * i / (N - 1);
		y[i] = fit(x[i], payload);
	}
	plenum_axes_line(c, a, x, y, N, fitcol, 1.2);
}

void plenum_axes_legend(plenum_canvas *c, const plenum_axes *a, const plenum_legend_entry *e,
                        size_t n)
{
	cairo_t *cr = c->s.cr;
	if (!cr || n == 0)
		return;
	cairo_save(cr);
	cairo_set_font_size(cr, 9.0);
	double w = 0.0;
	for (size_t i = 0; i < n; i++) {
		cairo_text_extents_t ext;
		cairo_text_extents(cr, e[i].label, &ext);
		w = fmax(w, ext.x_advance);
	}
	double bw = w + 34, bh = 14.0 * (double)n + 6;
	double x0 = a->fx0 + a->fw - bw - 6, y0 = a->fy0 + 6;
	cairo_rectangle(cr, x0, y0, bw, bh);
	cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
	cairo_fill_preserve(cr);
	cairo_set_source_rgb(cr, 0.4, 0.4, 0.4);
	cairo_set_line_width(cr, 0.5);
	cairo_stroke(cr);
	for (size_t i = 0; i < n; i++) {
		double yy = y0 + 13.0 + 14.0 * (double)i;
		set_colour(cr, e[i].col);
		if (e[i].kind == 1) {
			cairo_arc(cr, x0 + 14, yy - 3, 2.5, 0, 2 * M_PI);
			cairo_fill(cr);
		} else if (e[i].kind == 2) {
			cairo_rectangle(cr, x0 + 8, yy - 8, 12, 8);
			cairo_fill(cr);
		} else {
			cairo_set_line_width(cr, 1.5);
			cairo_move_to(cr, x0 + 6, yy - 3);
			cairo_line_to(cr, x0 + 22, yy - 3);
			cairo_stroke(cr);
		}
		plenum_canvas_text(c, x0 + 28, yy, 9.0, PLENUM_ALIGN_LEFT, 0, PLENUM_BLACK, e[i].label);
	}
	cairo_restore(cr);
}
