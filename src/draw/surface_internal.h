/* src/draw/surface_internal.h: one cairo surface for PDF, SVG or PNG, written
 * through memory, for the plots' canvas (plot.c) and the template's back ends
 * (make/template_out.c); private to the library.
 *
 *     plenum_surface_ s = PLENUM_SURFACE_INIT_;
 *     if (plenum_surface_open_(&s, PLENUM_SURFACE_PDF, 595, 842) == 0) {
 *         ... draw on s.cr ...
 *         rc = plenum_surface_save_(&s, "out.pdf");   (atomic: the old file or the new)
 *     }
 *     plenum_surface_close_(&s); */
#ifndef PLENUM_SURFACE_INTERNAL_H
#define PLENUM_SURFACE_INTERNAL_H

#include <cairo.h>
#include "plenum/common.h"
#include "plenum/surface.h"

typedef struct {
	plenum_surface_format format;
	cairo_surface_t *surface; /* a PDF or SVG stream into data, or an RGB24 image */
	cairo_t *cr;              /* the context to draw with; NULL once finished */
	plenum_buf data;          /* the file: as cairo writes it (PDF, SVG), or at finish (PNG) */
	int failed;               /* a write into data ran out of memory */
} plenum_surface_;
#define PLENUM_SURFACE_INIT_                                                       \
	{.format = PLENUM_SURFACE_PDF, .surface = NULL, .cr = NULL, .data = PLENUM_BUF_INIT, \
	 .failed = 0}

/* Opens a surface of width x height, points for PDF and SVG (cairo's user
 * unit), pixels (rounded up) for PNG, and a context on it.  cairo writes
 * through a pointer to s, so s stays where it is until closed; whatever
 * happens, it is closed with plenum_surface_close_. */
int plenum_surface_open_(plenum_surface_ *s, plenum_surface_format f, double width, double height);
/* Ends the drawing: checks the context and frees it, finishes the surface
 * and, for PNG, encodes the image with cairo.  The file is then in s->data.
 * Fails with the error of the drawing, of cairo's writing or of memory. */
int plenum_surface_finish_(plenum_surface_ *s);
/* Finishes and writes the file to path atomically ("-": standard output). */
int plenum_surface_save_(plenum_surface_ *s, const char *path);
void plenum_surface_close_(plenum_surface_ *s);
/* A cairo status as plenum's error: out of memory, or cairo's message,
 * naming what was drawn ("PDF", "SVG", "PNG"). */
int plenum_surface_error_(const char *what, cairo_status_t st);

#endif
