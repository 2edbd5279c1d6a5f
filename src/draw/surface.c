/* src/draw/surface.c: one cairo surface for PDF, SVG or PNG, written through
 * memory so that a file is committed whole or not at all (plenum/output.h);
 * the plots' canvas and the template's back ends both draw on it. */
#include <math.h>
#include <strings.h>
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include "plenum/output.h"
#include "draw/surface_internal.h"
#include "util/names_internal.h"

static const char *const format_names[] = {"pdf", "svg", "png"};
static const char *const format_titles[] = {"PDF", "SVG", "PNG"}; /* for messages */

const char *plenum_surface_format_to_string(plenum_surface_format f)
{
	return PLENUM_NAME_OF_(format_names, (int)f, "unknown");
}

int plenum_surface_format_from_string(plenum_surface_format *out, const char *s)
{
	int f = PLENUM_NAME_INDEX_(format_names, s, PLENUM_NAME_ANY_CASE);
	if (f >= 0) {
		*out = (plenum_surface_format)f;
		return 0;
	}
	return plenum_error(PLENUM_EINPUT, "unknown format '%s': use pdf, svg or png", s ? s : "");
}

int plenum_surface_error_(const char *what, cairo_status_t st)
{
	if (st == CAIRO_STATUS_NO_MEMORY)
		return plenum_error(PLENUM_ENOMEM, "out of memory drawing the %s", what);
	return plenum_error(PLENUM_EIO, "cairo could not draw the %s: %s", what,
	                    cairo_status_to_string(st));
}

/* cairo's writer: into s->data, remembering a failure of memory, which
 * cairo itself reports only as a write error. */
static cairo_status_t sink_write(void *closure, const unsigned char *data, unsigned int len)
{
	plenum_surface_ *s = closure;
	if (s->failed || plenum_buf_append(&s->data, data, len) < 0) {
		s->failed = 1;
		return CAIRO_STATUS_WRITE_ERROR;
	}
	return CAIRO_STATUS_SUCCESS;
}

int plenum_surface_open_(plenum_surface_ *s, plenum_surface_format f, double width, double height)
{
	*s = (plenum_surface_)PLENUM_SURFACE_INIT_;
	s->format = f;
	switch (f) {
	case PLENUM_SURFACE_PDF:
		s->surface = cairo_pdf_surface_create_for_stream(sink_write, s, width, height);
		break;
	case PLENUM_SURFACE_SVG:
		s->surface = cairo_svg_surface_create_for_stream(sink_write, s, width, height);
		break;
	case PLENUM_SURFACE_PNG:
		s->surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, (int)ceil(width),
		                                        (int)ceil(height));
		break;
	default:
		return plenum_error(PLENUM_EINPUT, "unknown drawing format");
	}
	cairo_status_t st = cairo_surface_status(s->surface);
	if (st)
		return plenum_surface_error_(format_titles[f], st);
	s->cr = cairo_create(s->surface);
	if ((st = cairo_status(s->cr)))
		return plenum_surface_error_(format_titles[f], st);
	return 0;
}

int plenum_surface_finish_(plenum_surface_ *s)
{
	const char *what = format_titles[s->format];
	if (!s->cr)
		return plenum_error(PLENUM_EINPUT, "the %s is finished already", what);
	cairo_status_t st = cairo_status(s->cr);
	if (st)
		return plenum_surface_error_(what, st);
	cairo_destroy(s->cr);
	s->cr = NULL;
	if (s->format == PLENUM_SURFACE_PNG) {
		st = cairo_surface_write_to_png_stream(s->surface, sink_write, s);
	} else {
		cairo_surface_finish(s->surface);
		st = cairo_surface_status(s->surface);
	}
	if (s->failed)
		return plenum_error(PLENUM_ENOMEM, "out of memory writing the %s", what);
	return st ? plenum_surface_error_(what, st) : 0;
}

int plenum_surface_save_(plenum_surface_ *s, const char *path)
{
	int rc = plenum_surface_finish_(s);
	return rc < 0 ? rc : plenum_write_file_atomic(path, s->data.data, s->data.len);
}

void plenum_surface_close_(plenum_surface_ *s)
{
	if (s->cr)
		cairo_destroy(s->cr);
	if (s->surface)
		cairo_surface_destroy(s->surface);
	plenum_buf_free(&s->data);
	*s = (plenum_surface_)PLENUM_SURFACE_INIT_;
}
