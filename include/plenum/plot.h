/* plenum/plot.h: a small plotting layer over cairo for plenum's figures:
 * a canvas (PNG, SVG or PDF, one or more pages) and axes on it with ticks,
 * units, titles, legends, and the marks the paper's figures use: lines,
 * points, circles at true size, bars and histograms.
 *
 *     plenum_canvas *c = NULL;
 *     plenum_canvas_new(&c, PLENUM_PLOT_PDF, 595, 842);
 *     plenum_axes a = PLENUM_AXES_INIT;
 *     a.left = 60; a.top = 60; a.width = 480; a.height = 300;
 *     a.title = "Radial distance"; a.xlabel = "t (s)"; a.ylabel = "r (mm)";
 *     plenum_axes_fit(&a, t, r, n);
 *     plenum_axes_begin(c, &a);
 *     plenum_axes_line(c, &a, t, r, n, PLENUM_BLUE, 0.8);
 *     plenum_axes_end(c, &a);
 *     plenum_canvas_save(c, "out.pdf");   (atomic: the old file or the new)
 *     plenum_canvas_free(c);
 *
 * Coordinates on the page are points (1/72 in), y down; data coordinates
 * are whatever the caller plots, times the axes' scale. */
#ifndef PLENUM_PLOT_H
#define PLENUM_PLOT_H

#include <stddef.h>
#include "common.h"
#include "surface.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A canvas's format: the one enum of surface.h, under the plot's names. */
typedef plenum_surface_format plenum_plot_format;
#define PLENUM_PLOT_PNG PLENUM_SURFACE_PNG
#define PLENUM_PLOT_SVG PLENUM_SURFACE_SVG
#define PLENUM_PLOT_PDF PLENUM_SURFACE_PDF
/* The names in lower case: "png", "svg", "pdf". */
const char *plenum_plot_format_to_string(plenum_plot_format f);
int plenum_plot_format_from_string(plenum_plot_format *out, const char *s);

typedef struct {
	double r, g, b, a; /* 0..1 */
} plenum_color;
#define PLENUM_BLACK ((plenum_color){0.0, 0.0, 0.0, 1.0})
#define PLENUM_GREY ((plenum_color){0.6, 0.6, 0.6, 1.0})
#define PLENUM_RED ((plenum_color){0.85, 0.1, 0.1, 1.0})
#define PLENUM_BLUE ((plenum_color){0.1, 0.25, 0.8, 1.0})
#define PLENUM_GREEN ((plenum_color){0.1, 0.55, 0.2, 1.0})
#define PLENUM_ORANGE ((plenum_color){0.95, 0.5, 0.05, 1.0})

typedef struct plenum_canvas plenum_canvas;

/* A canvas of width x height points.  PNG renders at 2 pixels a point.
 * The caller frees it with plenum_canvas_free. */
int plenum_canvas_new(plenum_canvas **out, plenum_plot_format fmt, double width, double height);
/* Ends the page and starts another (PDF only; others refuse). */
int plenum_canvas_next_page(plenum_canvas *c);
/* Finishes the drawing and writes it to path ("-": standard output)
 * atomically.  A canvas is saved once. */
int plenum_canvas_save(plenum_canvas *c, const char *path);
/* The same, appending the file's bytes to out instead. */
int plenum_canvas_finish(plenum_canvas *c, plenum_buf *out);
void plenum_canvas_free(plenum_canvas *c);
double plenum_canvas_width(const plenum_canvas *c);
double plenum_canvas_height(const plenum_canvas *c);
/* Frees cairo's process-wide caches (fonts found through fontconfig), which
 * otherwise outlive the program as leaks in a checker's eyes.  Call it only
 * when no canvas or other cairo object is alive, e.g. before a command
 * returns. */
void plenum_plot_release_caches(void);
/* The cairo context (a cairo_t *), for drawing beyond these helpers. */
void *plenum_canvas_cairo(plenum_canvas *c);

/* PDF document information: title, creator and creation date (ISO 8601,
 * "2026-12-14" or "2026-12-14T08:30:00Z").  A PDF canvas starts without a
 * creation date, so that its bytes never depend on the clock; NULL or ""
 * leaves a field out.  Other formats ignore this.  Returns 0, or
 * PLENUM_EINPUT for a date that is not ISO 8601. */
int plenum_canvas_set_info(plenum_canvas *c, const char *title, const char *creator,
                           const char *date);

typedef enum { PLENUM_ALIGN_LEFT, PLENUM_ALIGN_CENTRE, PLENUM_ALIGN_RIGHT } plenum_align;
/* Text at (x, y) points (the baseline), size in points. */
void plenum_canvas_text(plenum_canvas *c, double x, double y, double size, plenum_align align,
                        int bold, plenum_color col, const char *text);
/* Text wrapped at spaces into lines at most width points wide (a longer
 * word stands alone), the first baseline at y, lines 1.3 size apart.
 * Returns the baseline after the last line. */
double plenum_canvas_paragraph(plenum_canvas *c, double x, double y, double width, double size,
                               plenum_color col, const char *text);

/* Axes: a frame on the page and the data range it shows. */
typedef struct {
	double left, top, width, height; /* pt: the plot frame on the page */
	double x0, x1, y0, y1;           /* data range shown (after scale) */
	double xscale, yscale;           /* data times scale is shown, 1 (e.g. 1000 for m -> mm) */
	const char *title;               /* above the frame, may be NULL */
	const char *xlabel, *ylabel;     /* with their units, may be NULL */
	int equal;                       /* same length per unit on both axes (for layouts), 0 */
	int grid;                        /* light grid lines at the ticks, 1 */
	/* set by plenum_axes_begin */
	double fx0, fy0, fw, fh;         /* pt: the frame actually used */
} plenum_axes;
#define PLENUM_AXES_INIT                                                               \
	{.left = 72.0, .top = 54.0, .width = 432.0, .height = 288.0, .x0 = 0.0, .x1 = 0.0, \
	 .y0 = 0.0, .y1 = 0.0, .xscale = 1.0, .yscale = 1.0, .title = NULL,              \
	 .xlabel = NULL, .ylabel = NULL, .equal = 0, .grid = 1, .fx0 = 0.0, .fy0 = 0.0,   \
	 .fw = 0.0, .fh = 0.0}

/* Widens the data range to take in n points (x, y times the scales); an
 * empty range starts from the first point.  NULL x or y leaves that axis. */
void plenum_axes_fit(plenum_axes *a, const double *x, const double *y, size_t n);
/* Widens the range by frac of its span on each side. */
void plenum_axes_pad(plenum_axes *a, double frac);
/* Draws the frame, ticks, tick labels, axis labels and title, and clips
 * what follows to the frame until plenum_axes_end. */
void plenum_axes_begin(plenum_canvas *c, plenum_axes *a);
void plenum_axes_end(plenum_canvas *c, plenum_axes *a);
/* Page position (pt) of a data point. */
void plenum_axes_to_page(const plenum_axes *a, double x, double y, double *px, double *py);

void plenum_axes_line(plenum_canvas *c, const plenum_axes *a, const double *x, const double *y,
                      size_t n, plenum_color col, double width);
void plenum_axes_points(plenum_canvas *c, const plenum_axes *a, const double *x, const double *y,
                        size_t n, plenum_color col, double radius);
/* A circle of data radius r (true size on the axes). */
void plenum_axes_circle(plenum_canvas *c, const plenum_axes *a, double x, double y, double r,
                        plenum_color col, int filled, double width);
/* Text at a data point, size in points. */
void plenum_axes_text(plenum_canvas *c, const plenum_axes *a, double x, double y, double size,
                      plenum_align align, plenum_color col, const char *text);
/* n bars from lo, each width wide, of heights v. */
void plenum_axes_bars(plenum_canvas *c, const plenum_axes *a, double lo, double width,
                      const double *v, size_t n, plenum_color col);
/* A curve to draw: its value at x; payload last. */
typedef double (*plenum_plot_curve)(double x, const void *payload);
/* A histogram: n bars from lo, each width wide, of heights counts, and when
 * fit is not NULL the curve fit(x, payload) over [lo, hi] as a line (a
 * fitted density, as a count per bar; for metrics.h's histograms,
 * plenum_histogram_normal). */
void plenum_axes_histogram(plenum_canvas *c, const plenum_axes *a, double lo, double hi,
                           double width, const size_t *counts, size_t n, plenum_color col,
                           plenum_plot_curve fit, const void *payload, plenum_color fitcol);

typedef struct {
	const char *label;
	plenum_color col;
	int kind; /* 0 line, 1 point, 2 filled box */
} plenum_legend_entry;
/* A legend box in the frame's top right corner. */
void plenum_axes_legend(plenum_canvas *c, const plenum_axes *a, const plenum_legend_entry *e,
                        size_t n);

#ifdef __cplusplus
}
#endif
#endif
