/* plenum/design_io.h: reading and writing designs.  XML (namespace
 * urn:plenum:design:1, validated against designs/plenum-design.xsd, which is
 * compiled into the library), the paper's tab-separated hole file, and SVG
 * layouts drawn by hand.  Input is treated as hostile: no DTDs, no entities,
 * no external resources, bounded sizes. */
#ifndef PLENUM_DESIGN_IO_H
#define PLENUM_DESIGN_IO_H

#include "common.h"
#include "design.h"
#include "xml.h" /* the readers' hostile-input rules, plenum_xml_harden */

#ifdef __cplusplus
extern "C" {
#endif

#define PLENUM_DESIGN_NS "urn:plenum:design:1"

typedef enum {
	PLENUM_FORMAT_AUTO, /* from the file name's extension */
	PLENUM_FORMAT_XML,
	PLENUM_FORMAT_TSV,
	PLENUM_FORMAT_SVG
} plenum_format;
const char *plenum_format_to_string(plenum_format f);
int plenum_format_from_string(plenum_format *out, const char *s);
/* The format named by path's extension; PLENUM_FORMAT_AUTO if none fits. */
plenum_format plenum_format_from_path(const char *path);

typedef void (*plenum_warn_fn)(const char *message, void *payload);

typedef struct {
	plenum_format format;   /* PLENUM_FORMAT_AUTO */
	/* Parameters for formats that carry only holes (tsv, svg); NULL means
	 * the defaults of plenum_design_init. */
	const plenum_design *base;
	/* SVG only: the point of the drawing (in user units of the root, after
	 * the root's viewBox) that becomes the origin; used when has_svg_origin. */
	int has_svg_origin;
	double svg_origin_x, svg_origin_y; /* m, in page coordinates, y down */
	plenum_warn_fn warn;    /* called for each warning, may be NULL */
	void *payload;
} plenum_load_options;
#define PLENUM_LOAD_OPTIONS_INIT                                                        \
	{.format = PLENUM_FORMAT_AUTO, .base = NULL, .has_svg_origin = 0, .svg_origin_x = 0.0, \
	 .svg_origin_y = 0.0, .warn = NULL, .payload = NULL}

/* Reads a design from path ("-" for standard input, which needs a format).
 * out is initialised here; the caller frees it with plenum_design_free even
 * on failure.  Errors name the file, the line and the element. */
int plenum_design_load(plenum_design *out, const char *path, const plenum_load_options *opts);
/* The same from memory; name is used in messages. */
int plenum_design_parse(plenum_design *out, const char *data, size_t len,
                        const char *name, const plenum_load_options *opts);

/* Parsers for each format (plenum_design_parse dispatches to them). */
int plenum_design_parse_xml(plenum_design *out, const char *data, size_t len,
                            const char *name, const plenum_load_options *opts);
int plenum_design_parse_tsv(plenum_design *out, const char *data, size_t len,
                            const char *name, const plenum_load_options *opts);
int plenum_design_parse_svg(plenum_design *out, const char *data, size_t len,
                            const char *name, const plenum_load_options *opts);

/* Diameters read from files that give them (tsv, svg) snap to the nearest
 * number drill, or drill of the base design's list (opts->base): a warning past PLENUM_SNAP_WARN_IN, a refusal past
 * PLENUM_SNAP_REFUSE_IN, the tolerances of the paper's hole file. */
#define PLENUM_SNAP_WARN_IN 0.0005 /* in */
#define PLENUM_SNAP_REFUSE_IN 0.005 /* in */
/* The drill for diameter_m (m) into *out, warning through opts->warn (opts
 * may be NULL); a refusal names the two nearest drills.  where begins every
 * message ("holes.tsv:3", "layout.svg:12: <circle id=\"h3\">"). */
int plenum_drill_snap(int *out, double diameter_m, const char *where,
                      const plenum_load_options *opts);

/* Serialises a design; the same design always gives the same bytes, and
 * every length reads back exactly. */
int plenum_design_write_xml(const plenum_design *d, plenum_buf *out);
/* The paper's hole file: x, y, ANSI diameter, in metres, one hole a line. */
int plenum_design_write_tsv(const plenum_design *d, plenum_buf *out);
/* Writes d to path atomically in the given format (AUTO: from extension). */
int plenum_design_save(const plenum_design *d, const char *path, plenum_format fmt);

/* Names d after the file: "layouts/mine.svg" gives "mine". */
void plenum_design_name_from_path(plenum_design *d, const char *path);

#ifdef __cplusplus
}
#endif
#endif
