/* plenum/design_svg.h: hole layouts drawn in SVG, read as SVG 1.1
 * draws them (src/design/design_svg.c). */
#ifndef PLENUM_DESIGN_SVG_H
#define PLENUM_DESIGN_SVG_H

#include <stddef.h>
#include "design.h"
#include "design_read.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Reads the holes an SVG layout draws (docs/hand-made-layouts.md) into out,
 * the sheet, region and physics from opts->base; name is used in messages.
 * The caller frees out even on failure. */
int plenum_design_parse_svg(plenum_design *out, const char *data, size_t len,
                            const char *name, const plenum_load_options *opts);

#ifdef __cplusplus
}
#endif
#endif
