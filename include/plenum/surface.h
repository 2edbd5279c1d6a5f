/* plenum/surface.h: the three file formats plenum draws in with cairo, one
 * enum for the plots (plot.h) and the drilling template (template.h): PDF
 * pages, an SVG drawing and a PNG image.
 *
 *     plenum_surface_format f;
 *     if (plenum_surface_format_from_string(&f, "svg") == 0)
 *         ... f == PLENUM_SURFACE_SVG ... */
#ifndef PLENUM_SURFACE_H
#define PLENUM_SURFACE_H

#include "common.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
	PLENUM_SURFACE_PDF, /* "pdf": one or more pages */
	PLENUM_SURFACE_SVG, /* "svg": one page */
	PLENUM_SURFACE_PNG  /* "png": one page, RGB */
} plenum_surface_format;
const char *plenum_surface_format_to_string(plenum_surface_format f);
/* Accepts the names above in any case. */
int plenum_surface_format_from_string(plenum_surface_format *out, const char *s);

#ifdef __cplusplus
}
#endif
#endif
