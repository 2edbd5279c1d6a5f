/* plenum/design_xml.h: design files in XML (src/design/design_xml.c):
 * namespace urn:plenum:design:1, validated against designs/plenum-design.xsd
 * (compiled into the library) before they are read. */
#ifndef PLENUM_DESIGN_XML_H
#define PLENUM_DESIGN_XML_H

#include <stddef.h>
#include "common.h"
#include "design.h"
#include "design_read.h"

#ifdef __cplusplus
extern "C" {
#endif

#define PLENUM_DESIGN_NS "urn:plenum:design:1"

/* Reads a design file, validated against the schema first; name is used
 * in messages.  The caller frees out even on failure. */
int plenum_design_parse_xml(plenum_design *out, const char *data, size_t len,
                            const char *name, const plenum_load_options *opts);

/* Serialises a design; the same design always gives the same bytes, and
 * every length reads back exactly. */
int plenum_design_write_xml(const plenum_design *d, plenum_buf *out);

#ifdef __cplusplus
}
#endif
#endif
