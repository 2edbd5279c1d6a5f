/* src/make/render_internal.h: between the template's layout (render.c) and its
 * output back ends (template_out.c): the PDF, SVG and PNG files made on the
 * surfaces of draw/surface.c and the byte-level finishing cairo cannot do
 * (private to the library). */
#ifndef PLENUM_RENDER_INTERNAL_H
#define PLENUM_RENDER_INTERNAL_H

#include <stddef.h>
#include <cairo.h>
#include "plenum/common.h"

/* Draws page `page` on cr, whose user space is page metres, y down, with
 * the page's top-left corner at the origin. */
typedef void (*plenum_render_page_fn)(cairo_t *cr, size_t page, void *payload);

/* Font options every template surface uses: no hinting, so that text is
 * the same size on every back end and at every resolution. */
void plenum_render_font_options(cairo_t *cr);

typedef struct {
	const char *title;    /* PDF /Title, SVG <title>, PNG tEXt Title */
	const char *creator;  /* PDF /Creator, PNG Software */
	const char *iso_date; /* ISO 8601 date for cairo's CreationDate, or NULL for none */
	const char *pdf_date; /* the same as a PDF date string "D:...", or NULL */
	const char *design_xml; /* SVG: the design, embedded in <metadata> */
	size_t design_xml_len;
} plenum_render_meta;

/* PDF pages of the given sizes (m), then an incremental update that adds
 * /ViewerPreferences << /PrintScaling /None >> to the Catalog and gives the
 * creation date its "D:" prefix. */
int plenum_render_pdf(plenum_buf *out, size_t npages, const double *sizes,
                      const plenum_render_meta *meta, plenum_render_page_fn fn, void *payload);
/* One SVG page w x h (m): width, height and viewBox in mm, text as outlines,
 * the design in <metadata>. */
int plenum_render_svg(plenum_buf *out, double w, double h, const plenum_render_meta *meta,
                      plenum_render_page_fn fn, void *payload);
/* One PNG page w x h (m) at dpi, RGB, with pHYs, drawn in strips so that
 * memory stays small at any size. */
int plenum_render_png(plenum_buf *out, double w, double h, double dpi,
                      const plenum_render_meta *meta, plenum_render_page_fn fn, void *payload);

/* The incremental update alone, on a finished PDF (exposed for tests). */
int plenum_render_pdf_finish(plenum_buf *out, const char *pdf, size_t len, const char *pdf_date);

#endif
