/* plenum/xml.h: the hostile-input rules every XML reader of the library
 * keeps (designs, SVG layouts, study specs): no DOCTYPE and so no entity
 * declarations, no network, no external resources. */
#ifndef PLENUM_XML_H
#define PLENUM_XML_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Refuses documents that could reach outside themselves: any DOCTYPE
 * (and so every entity declaration).  Returns 0 or PLENUM_EINPUT naming
 * the line. */
int plenum_xml_refuse_doctype(const char *data, size_t len, const char *name);
/* Installs libxml2's settings for hostile input (no network, an entity
 * loader that refuses every external resource).  Idempotent. */
void plenum_xml_harden(void);

#ifdef __cplusplus
}
#endif
#endif
